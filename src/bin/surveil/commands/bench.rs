//! `surveil bench`: the step's throughput against swarm size.

use crate::cli::{BenchArgs, OnOff};
use crate::output::{Stop, say};
use anyhow::{Result, bail};
use surveil::driver::threads;
use surveil::experiments::bench;

/// `surveil bench`.
pub fn bench(args: &BenchArgs, stop: &Stop) -> Result<i32> {
    if !args.pace.is_empty() {
        return pace(args, stop);
    }
    if args.targets {
        return targets(args, stop);
    }
    let max = surveil::scenario::MAX_UAVS;
    if args.sizes.is_empty() {
        bail!("--sizes needs at least one UAV count");
    }
    // Every size is checked before any layout is built.
    if let Some(n) = args.sizes.iter().find(|&&n| n == 0 || n as usize > max) {
        bail!("--sizes: {n} is not a swarm size: from 1 to {max}");
    }
    if !(args.seconds.is_finite() && args.seconds > 0.0 && args.seconds <= 3600.0) {
        bail!(
            "--seconds must be from more than 0 to 3600 (wall seconds per row), got {}",
            args.seconds
        );
    }
    let all = threads::available();
    let mut threads: Vec<usize> = if args.threads.is_empty() {
        vec![1, all]
    } else {
        args.threads.iter().map(|&t| super::threads(t)).collect()
    };
    threads.dedup();
    let coverage: &[bool] = match args.coverage {
        Some(OnOff::On) => &[true],
        Some(OnOff::Off) => &[false],
        None => &[true, false],
    };
    say!(
        "surveil bench: {} cores; each row steps for at least {} s (at least 10 steps) after 5 untimed steps\n",
        all,
        args.seconds
    );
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
    say!("{}", bench::table(&rows).trim_end());
    Ok(0)
}

/// `surveil bench --pace X,..`.
fn pace(args: &BenchArgs, stop: &Stop) -> Result<i32> {
    let [lo, hi] = surveil::driver::PACE_RANGE;
    if let Some(x) = args.pace.iter().find(|x| !(lo..=hi).contains(*x)) {
        bail!("--pace {x}: a pace is from {lo} to {hi} sim seconds per wall second");
    }
    let sc = bench::scenario(6)?;
    say!(
        "surveil bench --pace: {} at each pace for {} s of wall time, a frame every 2 sim s\n",
        sc.name,
        args.seconds
    );
    let mut rows = Vec::new();
    for &x in &args.pace {
        if stop.any() {
            return Ok(stop.code());
        }
        let row = bench::pace(&sc, x, args.seconds, 2.0, &|| stop.any());
        if !args.quiet {
            eprintln!("  {x}×: reached {:.2}×", row.reached());
        }
        rows.push(row);
    }
    say!("{}", bench::pace_table(&rows).trim_end());
    Ok(0)
}

/// The numpy implementation of the same model the speed targets compare
/// with: 30.6 s for the paper run, measured on the project's 2-core machine.
const NUMPY_PAPER_RUN_S: f64 = 30.6;

/// `surveil bench --targets`.
fn targets(args: &BenchArgs, stop: &Stop) -> Result<i32> {
    if !(args.seconds.is_finite() && args.seconds > 0.0 && args.seconds <= 3600.0) {
        bail!(
            "--seconds must be from more than 0 to 3600 (wall seconds per row), got {}",
            args.seconds
        );
    }
    let all = threads::available();
    say!("surveil bench --targets: {all} cores\n");
    // The paper run, the whole process as a user starts it.
    let exe = std::env::current_exe()?;
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        if stop.any() {
            return Ok(stop.code());
        }
        let started = std::time::Instant::now();
        let status = std::process::Command::new(&exe)
            .args(["run", "--no-viz", "-q"])
            .stdout(std::process::Stdio::null())
            .status()?;
        if !status.success() {
            bail!("`surveil run --no-viz -q` failed: {status}");
        }
        best = best.min(started.elapsed().as_secs_f64());
    }
    let mut lines = vec![
        "| measure | figure | target |".to_string(),
        "|---|---|---|".to_string(),
        format!(
            "| paper run (6 UAVs, 4800 s), whole process, `surveil run --no-viz`, best of 5 | {best:.3} s: {:.0}× the numpy implementation's {NUMPY_PAPER_RUN_S} s | ≥ 300× (about 0.1 s) |",
            NUMPY_PAPER_RUN_S / best
        ),
    ];
    let stress = |uavs: Option<u32>| -> Result<surveil::Scenario> {
        let mut file = surveil::ScenarioFile::from_toml(
            surveil::scenario::builtin::text("stress-10k").unwrap_or_default(),
            "stress-10k",
        )?;
        if let Some(n) = uavs {
            file.swarm.uavs = Some(n);
        }
        Ok(surveil::Scenario::from_file(&file, "stress-10k")?)
    };
    let rows: [(Option<u32>, usize, &str); 3] = [
        (Some(1000), 1, "≥ 1 M UAV-steps/s"),
        (None, 1, "–"),
        (None, all, "≥ 10× real time"),
    ];
    for (uavs, t, target) in rows {
        if stop.any() {
            return Ok(stop.code());
        }
        let sc = stress(uavs)?;
        let row = bench::measure(&sc, true, t, args.seconds, 10);
        if !args.quiet {
            eprintln!(
                "  stress-10k, {} UAVs, {t} thread(s): {:.2} M UAV-steps/s",
                sc.uavs(),
                row.uav_steps_per_s() / 1e6
            );
        }
        let label = match uavs {
            Some(n) => format!("stress-10k with `--uavs {n}`, {t} thread(s), coverage on"),
            None => format!("stress-10k (10,000 UAVs), {t} thread(s), coverage on"),
        };
        lines.push(format!(
            "| {label} | {:.2} M UAV-steps/s, {:.1}× real time | {target} |",
            row.uav_steps_per_s() / 1e6,
            row.realtime()
        ));
    }
    say!("{}", lines.join("\n"));
    Ok(0)
}
