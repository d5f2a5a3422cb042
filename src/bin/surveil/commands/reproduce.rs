//! `surveil reproduce`: the article's experiments as figures, CSVs and REPORT.md.

use crate::cli::ReproduceArgs;
use crate::output::{Stop, say};
use anyhow::{Context, Result, bail};
use surveil::experiments::reproduce::{self as repro, Flown, Plan, ReproduceError};

/// `surveil reproduce`.
pub fn reproduce(args: &ReproduceArgs, stop: &Stop) -> Result<i32> {
    if args.threads == Some(0) {
        bail!("--threads must be at least 1");
    }
    let threads = super::threads(args.threads.unwrap_or(0));
    let plan = if args.quick { Plan::QUICK } else { Plan::FULL };
    let started = std::time::Instant::now();
    let quiet = args.quiet;
    let progress = move |done: usize, total: usize| {
        if !quiet && (done.is_multiple_of(10) || done == total) {
            eprintln!(
                "  {done} of {total} runs ({:.0} s)",
                started.elapsed().as_secs_f64()
            );
        }
    };
    let other = crate::load::profile(&args.params)?;
    // A file's profile is named by its stem (best.toml: `best`), a built-in by its name.
    let path = std::path::Path::new(&args.params);
    let name = match path.file_stem().and_then(|s| s.to_str()) {
        Some(stem) if path.is_file() => stem.to_string(),
        _ => args.params.clone(),
    };
    if name == "reconstruction" {
        bail!(
            "--params {}: reconstruction is flown anyway; name another profile",
            args.params
        );
    }
    let flown = [
        Flown {
            name: "reconstruction".into(),
            profile: crate::load::profile("reconstruction")?,
        },
        Flown {
            name,
            profile: other,
        },
    ];
    match repro::reproduce(&args.out, plan, &flown, threads, &|| stop.any(), &progress) {
        Ok(_) => {}
        Err(ReproduceError::Interrupted) => {
            eprintln!("interrupted; nothing written to {}", args.out.display());
            return Ok(stop.code());
        }
        Err(e) => return Err(e).context("reproduce failed"),
    }
    say!(
        "wrote the figures, CSVs and REPORT.md to {} in {:.0} s",
        args.out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(0)
}
