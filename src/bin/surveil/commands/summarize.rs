//! `surveil summarize`: a sweep's runs as a table a person can read.

use crate::cli::SummarizeArgs;
use crate::output::{say, write_atomic};
use anyhow::{Context, Result, bail};
use surveil::experiments::summarize;

/// The runs of a sweep's JSON-lines `files`, in order (at least one).
pub fn read_lines(files: &[std::path::PathBuf]) -> Result<Vec<serde_json::Value>> {
    let mut runs = Vec::new();
    for f in files {
        let text =
            std::fs::read_to_string(f).with_context(|| format!("cannot read {}", f.display()))?;
        for (i, l) in text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
        {
            let v: serde_json::Value = serde_json::from_str(l)
                .map_err(|e| anyhow::anyhow!("{}:{}: not a JSON line ({e})", f.display(), i + 1))?;
            runs.push(v);
        }
    }
    if runs.is_empty() {
        bail!("the files hold no runs");
    }
    Ok(runs)
}

/// `surveil summarize`.
pub fn summarize(args: &SummarizeArgs) -> Result<i32> {
    let runs = read_lines(&args.files)?;
    let groups = summarize::groups(&runs);
    say!("{}", summarize::markdown(&groups).trim_end());
    if let Some(path) = &args.csv {
        write_atomic(path, &summarize::csv(&groups))?;
    }
    for spec in &args.plot {
        std::fs::create_dir_all(&args.plot_dir)
            .with_context(|| format!("cannot create {}", args.plot_dir.display()))?;
        let file = args
            .plot_dir
            .join(format!("{}.png", spec.replace(':', "-vs-")));
        summarize::plot(&runs, spec, &file).map_err(|e| match e {
            summarize::PlotError::Spec(spec, why) => anyhow::anyhow!("--plot {spec}: {why}"),
            e => e.into(),
        })?;
        eprintln!("wrote {}", file.display());
    }
    Ok(0)
}
