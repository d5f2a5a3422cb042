//! The experiment commands: `bench`, `compare` and `reproduce`.

use crate::cli::{BenchArgs, CompareArgs, ReproduceArgs};
use crate::commands::{Recording, Stop, load_scenario, positive, say_line};
use crate::output::write_atomic;
use anyhow::{Context, Result, bail};
use surveil::Scheme;
use surveil::experiments::reproduce::{Plan, ReproduceError};
use surveil::experiments::{bench, compare, reproduce as repro};
use surveil::viz::VizOptions;

/// `surveil compare`.
pub fn compare(args: &CompareArgs, stop: &Stop) -> Result<i32> {
    if args.overrides.scheme.is_some() {
        bail!("compare takes --schemes A,B,.. (it flies each of them), not --scheme");
    }
    let mut schemes = Vec::new();
    for name in &args.schemes {
        let s: Scheme = name
            .parse()
            .map_err(|e: String| anyhow::anyhow!("--schemes: {e}"))?;
        if schemes.contains(&s) {
            bail!("--schemes names `{name}` twice");
        }
        schemes.push(s);
    }
    if schemes.is_empty() {
        bail!("--schemes needs at least one scheme");
    }
    let sc = load_scenario(args.scenario.as_deref(), &args.overrides)?;
    let viz = VizOptions {
        log_every: positive("--log-every", args.log_every.unwrap_or(10.0))?,
        // Four small views: no force arrows, fewer heatmaps; a light recording.
        heatmap_every: 60.0,
        forces: false,
        ..VizOptions::default()
    };
    let recording = Recording::open(
        &args.sinks,
        "surveil-compare",
        "compare.rrd",
        &[&args.metrics],
    )?;
    let rec = recording.stream.as_ref();
    if !args.quiet {
        eprintln!(
            "flying {} schemes on {} ({} UAVs, {:.0} s) in parallel…",
            schemes.len(),
            sc.name,
            sc.uavs,
            sc.duration
        );
    }
    let rows =
        compare::compare(&sc, &schemes, rec, viz, &|| stop.any()).context("comparison failed")?;
    if let Some(rec) = rec {
        surveil::run::finish_stream(rec);
    }
    if let Some(path) = &args.metrics {
        let lines: String = rows.iter().map(|r| r.to_json_line() + "\n").collect();
        write_atomic(path, &lines)?;
    }
    if !args.quiet {
        say_line(format_args!(
            "{}",
            compare::summary_table(&sc, &rows).trim_end()
        ));
    }
    recording.report();
    Ok(if stop.any() { stop.code() } else { 0 })
}

/// `surveil bench`.
pub fn bench(args: &BenchArgs, stop: &Stop) -> Result<i32> {
    if args.sizes.is_empty() || args.sizes.contains(&0) {
        bail!("--sizes needs UAV counts of at least 1");
    }
    if !(args.seconds.is_finite() && args.seconds > 0.0) {
        bail!("--seconds must be positive, got {}", args.seconds);
    }
    let all = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut threads: Vec<usize> = if args.threads.is_empty() {
        vec![1, all]
    } else {
        args.threads
            .iter()
            .map(|&t| if t == 0 { all } else { t })
            .collect()
    };
    threads.dedup();
    let coverage: &[bool] = match args.coverage {
        Some(crate::cli::Switch::On) => &[true],
        Some(crate::cli::Switch::Off) => &[false],
        None => &[true, false],
    };
    say_line(format_args!(
        "surveil bench: {} cores; each row steps for at least {} s (at least 10 steps) after 5 untimed steps\n",
        all, args.seconds
    ));
    let mut rows = Vec::new();
    for &n in &args.sizes {
        let sc = bench::scenario(n as usize)?;
        for &cov in coverage {
            for &t in &threads {
                if stop.any() {
                    return Ok(stop.code());
                }
                bench::reset_peak_rss();
                let mut row = bench::measure(&sc, cov, t, args.seconds, 10);
                row.peak_rss = bench::peak_rss();
                if !args.quiet {
                    eprintln!(
                        "  N = {n}, coverage {}, {t} thread(s): {:.2} M UAV-steps/s",
                        if cov { "on" } else { "off" },
                        row.uav_steps_per_s() / 1e6
                    );
                }
                rows.push(row);
            }
        }
    }
    say_line(format_args!("{}", bench::table(&rows).trim_end()));
    Ok(0)
}

/// `surveil reproduce`.
pub fn reproduce(args: &ReproduceArgs, stop: &Stop) -> Result<i32> {
    let threads = match args.threads {
        Some(0) => bail!("--threads must be at least 1"),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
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
    match repro::reproduce(&args.out, plan, threads, &|| stop.any(), &progress) {
        Ok(_) => {}
        Err(ReproduceError::Interrupted) => {
            eprintln!("interrupted; nothing written to {}", args.out.display());
            return Ok(stop.code());
        }
        Err(e) => return Err(e).context("reproduce failed"),
    }
    say_line(format_args!(
        "wrote the figures, CSVs and REPORT.md to {} in {:.0} s",
        args.out.display(),
        started.elapsed().as_secs_f64()
    ));
    Ok(0)
}
