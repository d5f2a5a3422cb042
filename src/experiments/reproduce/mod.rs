//! `surveil reproduce`: the article's experiments (MODEL.md §7–8) regenerated
//! as PNG figures (plotters), one CSV per figure and `REPORT.md`, which states
//! for each claim of MODEL.md §8 whether it holds in these runs.
//!
//! Composite draws random goals, so it is flown over several seeds and
//! reported as mean ± sd; the other schemes are deterministic. `--quick`
//! flies 300 s with one seed (for the tests), the full set 4800 s with five.

mod claims;
mod runs;

use super::plots::{Series, line_chart};
use crate::scenario::ScenarioError;
use crate::swarm::schedule::Scheme;
use crate::viz::colors;
use runs::{LAYOUTS, SCHEMES, fly, mean_sd};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Why a reproduction failed.
#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    /// A scenario did not validate.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A file could not be written.
    #[error("cannot write {0}: {1}")]
    Write(PathBuf, std::io::Error),
    /// A plot could not be drawn.
    #[error("plot: {0}")]
    Plot(String),
    /// Stopped by a signal.
    #[error("interrupted")]
    Interrupted,
}

/// The sizes of a reproduction.
#[derive(Debug, Clone, Copy)]
pub struct Plan {
    /// Simulated time of every run, s.
    pub duration: f64,
    /// Composite seeds.
    pub seeds: u64,
}

impl Plan {
    /// The article's runs: 4800 s, composite over five seeds.
    pub const FULL: Plan = Plan {
        duration: 4800.0,
        seeds: 5,
    };
    /// A smoke test: 300 s, one seed.
    pub const QUICK: Plan = Plan {
        duration: 300.0,
        seeds: 1,
    };
}

fn write(dir: &Path, name: &str, text: &str) -> Result<(), ReproduceError> {
    let path = dir.join(name);
    std::fs::write(&path, text).map_err(|e| ReproduceError::Write(path, e))
}

/// A scheme's colour, lighter for its 3-UAV series.
fn color(s: Scheme, uavs: u32) -> [u8; 4] {
    let c = colors::scheme(s);
    if uavs == 3 { colors::lighter(c) } else { c }
}

/// Runs the plan on `threads` threads and writes the figures, CSVs and
/// `REPORT.md` into `dir`; returns the report's text.
pub fn reproduce(
    dir: &Path,
    plan: Plan,
    threads: usize,
    stop: &(dyn Fn() -> bool + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<String, ReproduceError> {
    std::fs::create_dir_all(dir).map_err(|e| ReproduceError::Write(dir.to_path_buf(), e))?;
    let r = fly(plan, threads, stop, progress)?;
    let plot = |name: &str, title: &str, x: &str, y: &str, series: &[Series]| {
        line_chart(&dir.join(name), title, x, y, series).map_err(ReproduceError::Plot)
    };
    let mut report = String::new();
    let _ = writeln!(
        report,
        "# surveil reproduce: the article's experiments\n\n\
         {} s per run; composite over {} seed(s), as mean ± sd; Rc 70 m and v 10 m/s unless stated; \
         h = 0.1 s, or 0.05 s at 5 m/s (the step rule of the scenario validation). \
         Regenerate with `surveil reproduce{}`.\n",
        plan.duration,
        plan.seeds,
        if plan.seeds == 1 { " --quick" } else { "" }
    );

    // Figures 8 and 9: coverage histories.
    let mut csv = String::from("layout,rc_m,uavs,scheme,t_s,coverage_mean,coverage_sd\n");
    for (layout, label) in LAYOUTS {
        for rc in [70.0, 100.0] {
            let mut series = Vec::new();
            for uavs in [3, 6] {
                for s in SCHEMES {
                    let h = r.history(layout, s, uavs, rc, |x| x.coverage);
                    for (t, m, sd) in &h {
                        let _ = writeln!(csv, "{layout},{rc},{uavs},{s},{t},{m:.5},{sd:.5}");
                    }
                    series.push(Series {
                        label: format!("{s}, {uavs} UAVs"),
                        points: h.iter().map(|&(t, m, _)| (t, m)).collect(),
                        color: color(s, uavs),
                        markers: false,
                    });
                }
            }
            let fig = if layout == LAYOUTS[0].0 {
                "fig8"
            } else {
                "fig9"
            };
            plot(
                &format!(
                    "{fig}_coverage_{}_rc{rc}.png",
                    layout.trim_start_matches("paper-")
                ),
                &format!("Cumulative coverage, {label}, Rc = {rc} m"),
                "time (s)",
                "coverage (fraction)",
                &series,
            )?;
        }
    }
    write(dir, "fig8_9_coverage.csv", &csv)?;

    // Figure 10: real-time sensed area.
    let mut csv = String::from("uavs,scheme,t_s,sensed_area_m2_mean,sensed_area_m2_sd\n");
    let mut series = Vec::new();
    let mut averages = BTreeMap::new();
    for uavs in [3, 6] {
        for s in SCHEMES {
            let h = r.history(LAYOUTS[0].0, s, uavs, 70.0, |x| x.sensed_area_m2);
            for (t, m, sd) in &h {
                let _ = writeln!(csv, "{uavs},{s},{t},{m:.1},{sd:.1}");
            }
            averages.insert(
                (uavs, s.name()),
                r.stat(LAYOUTS[0].0, s, uavs, 70.0, 10.0, |o| {
                    o.summary.sensed_area_mean_m2
                }),
            );
            series.push(Series {
                label: format!("{s}, {uavs} UAVs"),
                points: h.iter().map(|&(t, m, _)| (t, m)).collect(),
                color: color(s, uavs),
                markers: false,
            });
        }
    }
    write(dir, "fig10_sensed_area.csv", &csv)?;
    plot(
        "fig10_sensed_area.png",
        "Real-time sensed area, two obstacles",
        "time (s)",
        "sensed area (m²)",
        &series,
    )?;

    // Figure 11: time to 90 % against speed.
    let mut csv = String::from("speed_mps,scheme,runs,reached,time_to_90_s_mean,time_to_90_s_sd\n");
    let mut series = Vec::new();
    let mut t90 = BTreeMap::new();
    for s in SCHEMES {
        let mut pts = Vec::new();
        for v in [5.0, 10.0, 15.0, 20.0] {
            let runs = r.select(LAYOUTS[0].0, s, 6, 70.0, v);
            let reached: Vec<f64> = runs.iter().filter_map(|o| o.summary.time_to_90_s).collect();
            let (m, sd) = if reached.len() == runs.len() && !runs.is_empty() {
                mean_sd(&reached)
            } else {
                (f64::NAN, f64::NAN)
            };
            let _ = writeln!(
                csv,
                "{v},{s},{},{},{m:.1},{sd:.1}",
                runs.len(),
                reached.len()
            );
            t90.insert((s.name(), v as u32), m);
            pts.push((v, m));
        }
        series.push(Series {
            label: s.name().into(),
            points: pts,
            color: color(s, 6),
            markers: true,
        });
    }
    write(dir, "fig11_time_to_90.csv", &csv)?;
    plot(
        "fig11_time_to_90.png",
        "Time to 90 % coverage, two obstacles, 6 UAVs (missing: never reached)",
        "speed (m/s)",
        "time to 90 % (s)",
        &series,
    )?;

    // Figure 12: average real-time covered area against the cell-based method.
    let mut csv = String::from("uavs,scheme,sensed_area_mean_m2,sd\n");
    let mut series = Vec::new();
    let mut fig12 = BTreeMap::new();
    for s in SCHEMES.iter().copied().chain([Scheme::CellBased]) {
        let mut pts = Vec::new();
        for uavs in [3u32, 6, 9, 12] {
            let (m, sd) = r.stat(LAYOUTS[0].0, s, uavs, 70.0, 10.0, |o| {
                o.summary.sensed_area_mean_m2
            });
            let _ = writeln!(csv, "{uavs},{s},{m:.1},{sd:.1}");
            fig12.insert((s.name(), uavs), m);
            pts.push((f64::from(uavs), m));
        }
        series.push(Series {
            label: s.name().into(),
            points: pts,
            color: color(s, 6),
            markers: true,
        });
    }
    write(dir, "fig12_vs_cell_based.csv", &csv)?;
    plot(
        "fig12_vs_cell_based.png",
        "Average real-time sensed area against the cell-based method",
        "UAVs",
        "mean sensed area (m²)",
        &series,
    )?;

    // Turns.
    let mut csv = String::from("scheme,turns_90_per_uav_mean,turns_180_per_uav_mean\n");
    let mut turns = BTreeMap::new();
    for s in SCHEMES {
        let per = |v: &[u32]| v.iter().map(|&x| f64::from(x)).sum::<f64>() / v.len().max(1) as f64;
        let t90 = r
            .stat(LAYOUTS[0].0, s, 6, 70.0, 10.0, |o| {
                per(&o.summary.turns_90_per_uav)
            })
            .0;
        let t180 = r
            .stat(LAYOUTS[0].0, s, 6, 70.0, 10.0, |o| {
                per(&o.summary.turns_180_per_uav)
            })
            .0;
        let _ = writeln!(csv, "{s},{t90:.1},{t180:.1}");
        turns.insert(s.name(), (t90, t180));
    }
    write(dir, "turns.csv", &csv)?;

    claims::claims(&mut report, &r, &averages, &t90, &fig12, &turns);
    write(dir, "REPORT.md", &report)?;
    Ok(report)
}
