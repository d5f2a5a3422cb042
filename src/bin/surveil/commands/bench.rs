//! `surveil bench`: the step's throughput against swarm size.

use crate::cli::{BenchArgs, OnOff};
use crate::output::{Stop, say};
use anyhow::{Result, bail};
use surveil::driver::threads;
use surveil::experiments::bench;

/// `surveil bench`.
pub fn bench(args: &BenchArgs, stop: &Stop) -> Result<i32> {
    if args.sizes.is_empty() || args.sizes.contains(&0) {
        bail!("--sizes needs UAV counts of at least 1");
    }
    if !(args.seconds.is_finite() && args.seconds > 0.0) {
        bail!("--seconds must be positive, got {}", args.seconds);
    }
    let all = threads::available();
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
