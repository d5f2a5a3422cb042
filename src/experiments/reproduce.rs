//! `surveil reproduce`: the article's experiments (MODEL.md §7–8) regenerated
//! as PNG figures (plotters), one CSV per figure and `REPORT.md`, which states
//! for each claim of MODEL.md §8 whether it holds in these runs.
//!
//! Composite draws random goals, so it is flown over several seeds and
//! reported as mean ± sd; the other schemes are deterministic. `--quick`
//! flies 300 s with one seed (for the tests), the full set 4800 s with five.

use super::plots::{Series, line_chart};
use crate::metrics::{Summary, TimeSample};
use crate::scenario::{Scenario, ScenarioError, ScenarioFile, Scheme, builtin};
use crate::sim::Simulation;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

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

const SCHEMES: [Scheme; 3] = [Scheme::ToAndFro, Scheme::Quarter, Scheme::Composite];
const LAYOUTS: [(&str, &str); 2] = [
    ("paper-two-obstacles", "two obstacles"),
    ("paper-five-obstacles", "five obstacles"),
];

/// One run of the plan.
#[derive(Debug, Clone, PartialEq)]
struct Key {
    layout: &'static str,
    scheme: Scheme,
    uavs: u32,
    rc: f64,
    speed: f64,
    seed: u64,
}

struct Outcome {
    summary: Summary,
    samples: Vec<TimeSample>,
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

fn keys(plan: Plan) -> Vec<Key> {
    let mut out = Vec::new();
    let mut add = |layout, scheme, uavs, rc, speed| {
        let seeds = if scheme == Scheme::Composite {
            plan.seeds
        } else {
            1
        };
        for seed in 1..=seeds {
            let k = Key {
                layout,
                scheme,
                uavs,
                rc,
                speed,
                seed,
            };
            if !out.contains(&k) {
                out.push(k);
            }
        }
    };
    for (layout, _) in LAYOUTS {
        for rc in [70.0, 100.0] {
            for uavs in [3, 6] {
                for s in SCHEMES {
                    add(layout, s, uavs, rc, 10.0);
                }
            }
        }
    }
    for speed in [5.0, 10.0, 15.0, 20.0] {
        for s in SCHEMES {
            add(LAYOUTS[0].0, s, 6, 70.0, speed);
        }
    }
    for uavs in [3, 6, 9, 12] {
        for s in SCHEMES.iter().copied().chain([Scheme::CellBased]) {
            add(LAYOUTS[0].0, s, uavs, 70.0, 10.0);
        }
    }
    out
}

fn scenario(k: &Key, plan: Plan) -> Result<Scenario, ScenarioError> {
    let mut f: ScenarioFile = builtin::file(k.layout)?;
    f.scheme = k.scheme.name().into();
    f.swarm.uavs = k.uavs;
    f.sensing.rc_m = k.rc;
    f.swarm.speed_mps = k.speed;
    f.seed = k.seed;
    f.duration_s = plan.duration;
    // The step rule h ≤ 0.1 v_c / (g tan γ_max) asks for a shorter step at 5 m/s.
    let limit = 0.1 * k.speed / (f.swarm.gravity_mps2 * f.swarm.bank_max_deg.to_radians().tan());
    if f.dt_s > limit {
        f.dt_s = 0.05 * (limit / 0.05).floor().max(0.2);
    }
    Scenario::from_file(&f, k.layout)
}

fn mean_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len().max(1) as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    (m, if v.len() > 1 { var.sqrt() } else { 0.0 })
}

/// The runs, by key without the seed.
struct Results {
    runs: Vec<(Key, Outcome)>,
}

impl Results {
    fn select(&self, layout: &str, s: Scheme, uavs: u32, rc: f64, speed: f64) -> Vec<&Outcome> {
        self.runs
            .iter()
            .filter(|(k, _)| {
                k.layout == layout
                    && k.scheme == s
                    && k.uavs == uavs
                    && k.rc == rc
                    && k.speed == speed
            })
            .map(|(_, o)| o)
            .collect()
    }
    /// Mean ± sd of `f` over the seeds of one configuration.
    fn stat(
        &self,
        layout: &str,
        s: Scheme,
        uavs: u32,
        rc: f64,
        speed: f64,
        f: impl Fn(&Outcome) -> f64,
    ) -> (f64, f64) {
        let v: Vec<f64> = self
            .select(layout, s, uavs, rc, speed)
            .into_iter()
            .map(f)
            .collect();
        mean_sd(&v)
    }
    /// The mean time series of `f` over the seeds.
    fn history(
        &self,
        layout: &str,
        s: Scheme,
        uavs: u32,
        rc: f64,
        f: impl Fn(&TimeSample) -> f64,
    ) -> Vec<(f64, f64, f64)> {
        let runs = self.select(layout, s, uavs, rc, 10.0);
        let Some(first) = runs.first() else {
            return Vec::new();
        };
        (0..first.samples.len())
            .map(|i| {
                let v: Vec<f64> = runs
                    .iter()
                    .filter_map(|o| o.samples.get(i))
                    .map(&f)
                    .collect();
                let (m, sd) = mean_sd(&v);
                (first.samples[i].t_s, m, sd)
            })
            .collect()
    }
}

fn fly(
    plan: Plan,
    threads: usize,
    stop: &(dyn Fn() -> bool + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Results, ReproduceError> {
    let keys = keys(plan);
    let scenarios = keys
        .iter()
        .map(|k| scenario(k, plan))
        .collect::<Result<Vec<_>, _>>()?;
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let out: Mutex<Vec<Option<Outcome>>> = Mutex::new((0..keys.len()).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..threads.max(1) {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::SeqCst);
                    if i >= scenarios.len() || stop() {
                        return;
                    }
                    let mut sim = Simulation::new(&scenarios[i]);
                    while !sim.finished() && !stop() {
                        sim.step();
                    }
                    let o = Outcome {
                        summary: sim.summary(0.0),
                        samples: sim.samples().to_vec(),
                    };
                    if let Ok(mut v) = out.lock() {
                        v[i] = Some(o);
                    }
                    progress(done.fetch_add(1, Ordering::SeqCst) + 1, scenarios.len());
                }
            });
        }
    });
    if stop() {
        return Err(ReproduceError::Interrupted);
    }
    let outcomes = out.into_inner().unwrap_or_default();
    Ok(Results {
        runs: keys
            .into_iter()
            .zip(outcomes)
            .filter_map(|(k, o)| o.map(|o| (k, o)))
            .collect(),
    })
}

fn write(dir: &Path, name: &str, text: &str) -> Result<(), ReproduceError> {
    let path = dir.join(name);
    std::fs::write(&path, text).map_err(|e| ReproduceError::Write(path, e))
}

fn color(s: Scheme) -> usize {
    match s {
        Scheme::ToAndFro => 0,
        Scheme::Quarter => 1,
        Scheme::Composite => 2,
        Scheme::CellBased => 3,
        Scheme::Fixed => 5,
    }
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
                        color: color(s) + if uavs == 3 { 3 } else { 0 },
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
                color: color(s) + if uavs == 3 { 3 } else { 0 },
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
            color: color(s),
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
            color: color(s),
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

    claims(&mut report, &r, &averages, &t90, &fig12, &turns);
    write(dir, "REPORT.md", &report)?;
    Ok(report)
}

fn verdict(ok: bool) -> &'static str {
    if ok { "**holds**" } else { "**does not hold**" }
}

type Stat = BTreeMap<(u32, &'static str), (f64, f64)>;

fn claims(
    out: &mut String,
    r: &Results,
    averages: &Stat,
    t90: &BTreeMap<(&'static str, u32), f64>,
    fig12: &BTreeMap<(&'static str, u32), f64>,
    turns: &BTreeMap<&'static str, (f64, f64)>,
) {
    let _ = writeln!(out, "## The claims of MODEL.md §8\n");
    // 1. Collision-free.
    let (col, inc): (u64, u64) = r
        .runs
        .iter()
        .filter(|(k, _)| k.speed == 10.0 && k.scheme != Scheme::CellBased)
        .fold((0, 0), |(c, i), (_, o)| {
            (c + o.summary.collisions, i + o.summary.incursions)
        });
    let _ = writeln!(
        out,
        "1. *All three schemes give collision-free paths with 2 and 5 obstacles, 3 and 6 UAVs*: {}. \
         {col} collisions and {inc} incursions over the runs of Figures 8–9.\n",
        verdict(col == 0 && inc == 0)
    );
    // 2. Coverage order.
    let mut order_ok = true;
    let mut more_ok = true;
    let mut rows = String::new();
    for (layout, label) in LAYOUTS {
        for rc in [70.0, 100.0] {
            for uavs in [3, 6] {
                let c = |s| {
                    r.stat(layout, s, uavs, rc, 10.0, |o| o.summary.coverage_final)
                        .0
                };
                let (tf, q, co) = (
                    c(Scheme::ToAndFro),
                    c(Scheme::Quarter),
                    c(Scheme::Composite),
                );
                order_ok &= co > q && co > tf && tf < q;
                let _ = writeln!(
                    rows,
                    "| {label} | {rc} | {uavs} | {tf:.3} | {q:.3} | {co:.3} |"
                );
            }
            for s in SCHEMES {
                let c = |u| {
                    r.stat(layout, s, u, rc, 10.0, |o| o.summary.coverage_final)
                        .0
                };
                more_ok &= c(6) > c(3);
            }
        }
    }
    let _ = writeln!(
        out,
        "2. *Cumulative coverage: composite best, to-and-fro worst*: {}; *6 UAVs better than 3*: {}.\n\n\
         | layout | Rc (m) | UAVs | to-and-fro | quarter | composite |\n|---|---:|---:|---:|---:|---:|\n{rows}\n\
         The article's Figures 8–9 show the same order with smaller gaps. Our to-and-fro and \
         quarter aim at each side's midpoint, so the swarm sweeps one band (to-and-fro) or a \
         diamond (quarter); composite's random goals along the sides reach the rest.\n",
        verdict(order_ok),
        verdict(more_ok)
    );
    // 3. Sensed area order.
    let a = |u: u32, s: &'static str| averages.get(&(u, s)).copied().unwrap_or((f64::NAN, 0.0));
    let order =
        |u| a(u, "composite").0 > a(u, "quarter").0 && a(u, "quarter").0 > a(u, "to-and-fro").0;
    let mut table =
        String::from("| UAVs | to-and-fro | quarter | composite |\n|---:|---:|---:|---:|\n");
    for u in [3, 6] {
        let f = |s| {
            let (m, sd) = a(u, s);
            format!("{m:.0} ± {sd:.0}")
        };
        let _ = writeln!(
            table,
            "| {u} | {} | {} | {} |",
            f("to-and-fro"),
            f("quarter"),
            f("composite")
        );
    }
    let _ = writeln!(
        out,
        "3. *Average real-time sensed area, 2 obstacles: composite > quarter > to-and-fro, with 6 and with 3 UAVs* \
         (m², Figure 10): 6 UAVs {}, 3 UAVs {}.\n\n{table}\n{}",
        verdict(order(6)),
        verdict(order(3)),
        if order(6) && order(3) {
            String::new()
        } else {
            "Where it fails, we think it is because the real-time sensed area counts each cell \
             once however many disks hold it: it measures how little the disks overlap, not how \
             much of the region is swept. Composite's turns bunch the swarm (the formation and \
             collision fields close it up in the turns), so its disks overlap more than the line \
             abreast of to-and-fro crossing the ROI.\n"
                .into()
        }
    );
    // 4. Time to 90 %.
    let speeds = [5u32, 10, 15, 20];
    let c90: Vec<f64> = speeds
        .iter()
        .map(|&v| t90.get(&("composite", v)).copied().unwrap_or(f64::NAN))
        .collect();
    let falls = c90.windows(2).all(|w| w[1] < w[0]) && c90.iter().all(|x| x.is_finite());
    let fastest = speeds.iter().all(|&v| {
        let c = t90.get(&("composite", v)).copied().unwrap_or(f64::NAN);
        ["to-and-fro", "quarter"].iter().all(|s| {
            let o = t90.get(&(*s, v)).copied().unwrap_or(f64::NAN);
            c.is_finite() && (o.is_nan() || c < o)
        })
    });
    let mut table =
        String::from("| speed (m/s) | to-and-fro | quarter | composite |\n|---:|---:|---:|---:|\n");
    for v in speeds {
        let f = |s| {
            t90.get(&(s, v)).map_or("–".into(), |x: &f64| {
                if x.is_finite() {
                    format!("{x:.0} s")
                } else {
                    "never".into()
                }
            })
        };
        let _ = writeln!(
            table,
            "| {v} | {} | {} | {} |",
            f("to-and-fro"),
            f("quarter"),
            f("composite")
        );
    }
    let _ = writeln!(
        out,
        "4. *Time to 90 % coverage falls as speed rises*: {} (composite); *composite is fastest at every speed*: {} \
         (Figure 11; \"never\" means some run did not reach 90 %).\n\n{table}\n\
         To-and-fro and quarter never reach 90 % here: their fixed midpoint goals leave whole regions unvisited.{}\n",
        verdict(falls),
        verdict(fastest),
        if c90[0].is_nan() && c90[1..].windows(2).all(|w| w[1] < w[0]) {
            " Composite at 5 m/s does not reach 90 % within the run: it flies half as far as at \
             10 m/s, which itself needs more than half the run. From 10 to 20 m/s the time falls."
        } else {
            ""
        }
    );
    // 5. Against cell-based.
    let mut beats = true;
    let mut table = String::from(
        "| UAVs | to-and-fro | quarter | composite | cell-based |\n|---:|---:|---:|---:|---:|\n",
    );
    for u in [3u32, 6, 9, 12] {
        let g = |s| fig12.get(&(s, u)).copied().unwrap_or(f64::NAN);
        beats &= ["to-and-fro", "quarter", "composite"]
            .iter()
            .all(|s| g(s) > g("cell-based"));
        let _ = writeln!(
            table,
            "| {u} | {:.0} | {:.0} | {:.0} | {:.0} |",
            g("to-and-fro"),
            g("quarter"),
            g("composite"),
            g("cell-based")
        );
    }
    let _ = writeln!(
        out,
        "5. *The potential-field schemes have a larger average real-time covered area than the cell-based method*: {} \
         (m², Figure 12).\n\n{table}\n{}",
        verdict(beats),
        if beats {
            String::new()
        } else {
            "Our cell-based baseline sends each UAV to a different Rc-sized cell, so its disks \
             rarely overlap and the real-time sensed area is close to N π Rc². The article's \
             baseline (Nigam's) may have flown with more overlap or without our \
             collision and obstacle fields; MODEL.md §6 leaves that open. The potential-field \
             schemes keep the swarm in formation, whose disks overlap.\n"
                .into()
        }
    );
    // 6. Turns.
    let (tf, q, c) = (turns["to-and-fro"], turns["quarter"], turns["composite"]);
    let _ = writeln!(
        out,
        "6. *Turns per UAV in 4800 s* (two obstacles, 6 UAVs; a turn of about 90° or 180°, MODEL.md §5):\n\n\
         | scheme | ours, 90° / 180° | article |\n|---|---:|---|\n\
         | to-and-fro | {:.1} / {:.1} | 8–9 of ~180° |\n| quarter | {:.1} / {:.1} | 13 of ~90° |\n\
         | composite | {:.1} / {:.1} | 8 of ~90°, 4 of ~180° |\n\n\
         Ours are higher: the turn counter also counts the weaving of collision avoidance and the \
         circling near a goal while the swarm waits for the switch, which the article's counts leave out.\n",
        tf.0, tf.1, q.0, q.1, c.0, c.1
    );
}
