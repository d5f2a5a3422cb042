//! `surveil bench`: the step's throughput against swarm size, the speed
//! targets, how well a paced run keeps its pace; `--markdown FILE` measures
//! all three into one dated document (`docs/PERFORMANCE.md`).

use crate::cli::{BenchArgs, OnOff};
use crate::output::{Stop, say, write_atomic};
use anyhow::{Result, bail};
use surveil::experiments::bench;
use surveil::experiments::performance::{self as report, Target};
use surveil_core::Scheme;
use surveil_core::scenario::builtin;
use surveil_core::sim::exec;

/// `surveil bench`.
pub fn bench(args: &BenchArgs, stop: &Stop) -> Result<i32> {
    if !(args.seconds.is_finite() && args.seconds > 0.0 && args.seconds <= 3600.0) {
        bail!(
            "--seconds must be from more than 0 to 3600 (wall seconds per row), got {}",
            args.seconds
        );
    }
    let section = if let Some(path) = &args.markdown {
        let mut doc = report::document_head(&report::machine());
        for part in [targets(args, stop)?, sizes(args, stop)?, pace(args, stop)?] {
            let Some(part) = part else {
                return Ok(stop.code());
            };
            doc += &part;
        }
        // The Python package's section (python/benches/envs.py writes it)
        // and the profile (perf's, by hand) are kept.
        if let Ok(old) = std::fs::read_to_string(path) {
            for heading in [
                report::PYTHON_SECTION,
                report::PROFILE_SECTION,
                report::THREADS_SECTION,
            ] {
                doc += &report::kept_section(&old, heading);
            }
        }
        write_atomic(path, &doc)?;
        say!("wrote {}", path.display());
        return Ok(0);
    } else if !args.pace.is_empty() {
        pace(args, stop)?
    } else if args.targets {
        targets(args, stop)?
    } else {
        sizes(args, stop)?
    };
    match section {
        Some(text) => {
            say!("{}", text.trim_end());
            Ok(0)
        }
        None => Ok(stop.code()),
    }
}

/// The throughput table over `--sizes` (`None`: stopped).
fn sizes(args: &BenchArgs, stop: &Stop) -> Result<Option<String>> {
    let max = surveil_core::scenario::MAX_UAVS;
    if args.sizes.is_empty() {
        bail!("--sizes needs at least one UAV count");
    }
    // Every size is checked before any layout is built.
    if let Some(n) = args.sizes.iter().find(|&&n| n == 0 || n as usize > max) {
        bail!("--sizes: {n} is not a swarm size: from 1 to {max}");
    }
    let all = exec::available();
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
    let mut rows = Vec::new();
    for &n in &args.sizes {
        let sc = bench::scenario(n as usize)?;
        for &cov in coverage {
            for &t in &threads {
                if stop.any() {
                    return Ok(None);
                }
                bench::reset_peak_rss();
                let exec: std::sync::Arc<dyn surveil_core::sim::Executor> = match args.executor {
                    crate::cli::BenchExecutor::Threads => {
                        std::sync::Arc::new(surveil_core::sim::exec::Threads::new(t))
                    }
                    crate::cli::BenchExecutor::Scoped => {
                        std::sync::Arc::new(surveil_core::sim::exec::Threads::new(t).scoped())
                    }
                    crate::cli::BenchExecutor::Rayon => {
                        std::sync::Arc::new(surveil::experiments::pool::Pool::new(t)?)
                    }
                };
                let mut row = bench::measure_on(&sc, cov, exec, args.seconds, 10);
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
    Ok(Some(report::sizes_section(&rows, args.seconds, all)))
}

/// The pacing table over `--pace` (the document's default paces when none).
fn pace(args: &BenchArgs, stop: &Stop) -> Result<Option<String>> {
    let [lo, hi] = surveil_core::driver::PACE_RANGE;
    if let Some(x) = args.pace.iter().find(|x| !(lo..=hi).contains(*x)) {
        bail!("--pace {x}: a pace is from {lo} to {hi} sim seconds per wall second");
    }
    let paces = if args.pace.is_empty() {
        report::DOCUMENT_PACES.to_vec()
    } else {
        args.pace.clone()
    };
    let sc = bench::scenario(6)?;
    let mut rows = Vec::new();
    for &x in &paces {
        if stop.any() {
            return Ok(None);
        }
        let row = bench::pace(&sc, x, args.seconds, 2.0, &|| stop.any());
        if !args.quiet {
            eprintln!("  {x}×: reached {:.2}×", row.reached());
        }
        rows.push(row);
    }
    Ok(Some(report::pace_section(&rows, sc.name(), args.seconds)))
}

/// The speed targets, each measured (`None`: stopped).
fn targets(args: &BenchArgs, stop: &Stop) -> Result<Option<String>> {
    // The paper run, the whole process as a user starts it.
    let exe = std::env::current_exe()?;
    let process = |args: &[&str], tries: usize| -> Result<Option<f64>> {
        let mut best = f64::INFINITY;
        for _ in 0..tries {
            if stop.any() {
                return Ok(None);
            }
            let started = std::time::Instant::now();
            let status = std::process::Command::new(&exe)
                .args(args)
                .stdout(std::process::Stdio::null())
                .status()?;
            if !status.success() {
                bail!("`surveil {}` failed: {status}", args.join(" "));
            }
            best = best.min(started.elapsed().as_secs_f64());
        }
        Ok(Some(best))
    };
    let Some(best) = process(&["run", "--no-viz", "-q"], report::PAPER_RUN_TRIES)? else {
        return Ok(None);
    };
    let mut measured = vec![(Target::PaperRun, best)];
    // A day's watch with endurance (docs/MODEL.md §9d), once.
    let Some(day) = process(&["run", "watch-24h", "--no-viz", "-q"], 1)? else {
        return Ok(None);
    };
    measured.push((Target::WatchDay, day));
    // Laying the plans: both patterns on both paper layouts, then
    // stress-10k's hundred groups as lawnmowers.
    let mut paper = Vec::new();
    for name in ["paper-two-obstacles", "paper-five-obstacles"] {
        for scheme in [Scheme::Loop, Scheme::Lawnmower] {
            paper.push(builtin::scenario(name)?.with_scheme(scheme)?);
        }
    }
    measured.push((Target::PlanPaper, report::plan_time(&paper)));
    let stress = report::stress(None)?.with_scheme(Scheme::Lawnmower)?;
    measured.push((Target::PlanStress, report::plan_time(&[stress])));
    // Wind, turbulence and lossy, delayed links against still air and exact
    // neighbours, the same paper run on one thread.
    let still = builtin::scenario("paper-two-obstacles")?;
    let mut file = builtin::file("paper-two-obstacles")?;
    file.wind = Some(surveil_core::swarm::wind::WindParams {
        speed_mps: 5.0,
        turbulence: surveil_core::swarm::turbulence::Severity::Moderate,
        ..Default::default()
    });
    file.comms = Some(surveil_core::swarm::comms::CommsParams {
        loss: 0.1,
        latency_s: 0.2,
        ..Default::default()
    });
    let windy = surveil_core::Scenario::from_file(&file, "paper-two-obstacles in wind, linked")?;
    let cost = |sc| bench::measure(sc, true, 1, args.seconds, 10).us_per_uav_step();
    measured.push((Target::WindCost, cost(&windy) / cost(&still)));
    let mut cost = Vec::new();
    for target in Target::STRESS {
        if stop.any() {
            return Ok(None);
        }
        let Some((sc, t)) = target.swarm() else {
            continue;
        };
        let t = t.unwrap_or_else(exec::available);
        // The memory mark covers building the simulation too.
        bench::reset_peak_rss();
        let sc = sc?;
        let row = bench::measure(&sc, true, t, args.seconds, 10);
        if !args.quiet {
            eprintln!(
                "  {}, {} UAVs, {t} thread(s): {:.2} M UAV-steps/s",
                sc.name(),
                sc.uavs(),
                row.uav_steps_per_s() / 1e6
            );
        }
        measured.push((target, target.figure(&row)));
        cost.push(row.us_per_uav_step());
        if target == Target::HillsThousand {
            // The same 1,000-UAV swarm in 3D against 2D, both on one thread.
            measured.push((Target::AirCostRatio, cost[1] / cost[0]));
        }
        if target == Target::HundredThousand {
            if let Some(rss) = bench::peak_rss() {
                measured.push((Target::HundredThousandMemory, rss as f64));
            }
            // The 10,000- and the 100,000-UAV rows, both on every core.
            measured.push((Target::CostRatio, cost[3] / cost[2]));
        }
    }
    // A second core's gain at 10,000 and 100,000 UAVs: one thread, then
    // every core, one after the other on the same simulation's scenario.
    for target in [Target::GainTenThousand, Target::GainHundredThousand] {
        let Some(n) = target.gain_uavs() else {
            continue;
        };
        let sc = bench::scenario(n)?;
        let mut rate = [0.0; 2];
        for (r, t) in rate.iter_mut().zip([1, exec::available()]) {
            if stop.any() {
                return Ok(None);
            }
            *r = bench::measure(&sc, true, t, args.seconds, 10).uav_steps_per_s();
            if !args.quiet {
                eprintln!("  {n} UAVs, {t} thread(s): {:.2} M UAV-steps/s", *r / 1e6);
            }
        }
        measured.push((target, rate[1] / rate[0]));
    }
    Ok(Some(report::targets_section(&measured, args.seconds)))
}
