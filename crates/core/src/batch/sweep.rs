//! `surveil sweep`: a grid of runs over scenarios, schemes, UAV counts, speeds,
//! Rc, the air and the links (wind, turbulence, loss, latency) and seeds, run
//! in parallel, one JSON line per run.
//!
//! The grid is expanded in a fixed nested order (scenario, scheme, uavs, speed,
//! rc, wind, turbulence, loss, latency, seed, the last varying fastest) and
//! each run has its index in it.
//! `--shard K/N` keeps the runs whose index is `K-1` modulo `N`, so shards are
//! disjoint and together make the whole grid. Lines are written in index
//! order whatever the thread count, and every run is the same simulation it
//! would be alone: results never depend on threads or shards (the timing keys
//! `wall_time_s` and `uav_steps_per_s` aside).

use crate::driver::{Drive, NoFrames, drive};
use crate::metrics::Summary;
use crate::scenario::{Scenario, ScenarioError, ScenarioFile};
use crate::sim::Simulation;
use crate::swarm::schedule::Scheme;
use itertools::iproduct;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The axes of a sweep; an empty axis keeps each scenario's own value.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Grid {
    /// Scenario files or built-in names (default: the built-in default).
    pub scenarios: Vec<String>,
    /// Schemes.
    pub schemes: Vec<Scheme>,
    /// UAV counts.
    pub uavs: Vec<u32>,
    /// Cruise speeds, m/s.
    pub speeds: Vec<f64>,
    /// Downward sensor radii, m.
    pub rc: Vec<f64>,
    /// Steady wind speeds, m/s (docs/MODEL.md §9e; the scenario's `[wind]`
    /// with this speed, or a west wind).
    pub wind: Vec<f64>,
    /// Turbulence severities (§9e; with `wind` or the scenario's own).
    pub turbulence: Vec<crate::swarm::turbulence::Severity>,
    /// Packet-loss probabilities of the links (docs/MODEL.md §9f; the
    /// scenario's `[comms]` with this loss, or a perfect link's).
    pub loss: Vec<f64>,
    /// Link latencies, s (§9f).
    pub latency: Vec<f64>,
    /// Seeds.
    pub seeds: Vec<u64>,
    /// Simulated time of every run, s (default: each scenario's).
    pub duration: Option<f64>,
    /// A parameter profile every run flies under (a file or a built-in
    /// name), applied by the caller's loader before the axes.
    pub params: Option<String>,
}

/// One run of the grid, before validation.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSpec {
    /// Index in the whole grid.
    pub index: usize,
    /// The scenario's name or path, as given.
    pub source: String,
    /// Its file form with this run's values.
    pub file: ScenarioFile,
}

/// A shard `K/N` (1-based K).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Which part, 1..=count.
    pub k: usize,
    /// How many parts.
    pub count: usize,
}

/// Text that is not a [`Shard`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{0}` is not a shard: write K/N with 1 ≤ K ≤ N, e.g. 2/8")]
pub struct NotAShard(pub String);

impl std::str::FromStr for Shard {
    type Err = NotAShard;
    fn from_str(s: &str) -> Result<Self, NotAShard> {
        let err = || NotAShard(s.to_string());
        let (k, n) = s.split_once('/').ok_or_else(err)?;
        let (k, count) = (
            k.trim().parse().map_err(|_| err())?,
            n.trim().parse().map_err(|_| err())?,
        );
        if k == 0 || count == 0 || k > count {
            return Err(err());
        }
        Ok(Shard { k, count })
    }
}

impl Shard {
    /// The whole grid.
    pub const ALL: Shard = Shard { k: 1, count: 1 };
    /// Whether run `index` belongs to this shard.
    pub fn holds(&self, index: usize) -> bool {
        index % self.count == self.k - 1
    }
}

fn axis<T: Clone>(values: &[T]) -> Vec<Option<T>> {
    if values.is_empty() {
        vec![None]
    } else {
        values.iter().cloned().map(Some).collect()
    }
}

/// The most runs a grid may hold (each one is a line of output and a run to fly).
pub const MAX_RUNS: usize = 1_000_000;

impl Grid {
    /// How many runs the grid holds (saturating), before any is built.
    pub fn count(&self) -> usize {
        [
            self.scenarios.len().max(1),
            self.schemes.len().max(1),
            self.uavs.len().max(1),
            self.speeds.len().max(1),
            self.rc.len().max(1),
            self.wind.len().max(1),
            self.turbulence.len().max(1),
            self.loss.len().max(1),
            self.latency.len().max(1),
            self.seeds.len().max(1),
        ]
        .iter()
        .fold(1usize, |a, &b| a.saturating_mul(b))
    }

    /// Every run of the grid, in index order; `load` turns a scenario name
    /// into its file form. The caller checks [`count`](Self::count) against
    /// [`MAX_RUNS`] first.
    pub fn expand<E>(
        &self,
        mut load: impl FnMut(&str) -> Result<ScenarioFile, E>,
        default_scenario: &str,
    ) -> Result<Vec<RunSpec>, E> {
        let scenarios = if self.scenarios.is_empty() {
            vec![default_scenario.to_string()]
        } else {
            self.scenarios.clone()
        };
        let mut runs = Vec::new();
        for source in &scenarios {
            let base = load(source)?;
            let air = iproduct!(
                axis(&self.wind),
                axis(&self.turbulence),
                axis(&self.loss),
                axis(&self.latency)
            )
            .collect::<Vec<_>>();
            let axes = iproduct!(
                axis(&self.schemes),
                axis(&self.uavs),
                axis(&self.speeds),
                axis(&self.rc),
                air.iter().copied(),
                axis(&self.seeds)
            );
            for (scheme, uavs, speed, rc, (wind, turbulence, loss, latency), seed) in axes {
                let mut file = base.clone();
                if wind.is_some() || turbulence.is_some() {
                    let w = file.wind.get_or_insert_with(Default::default);
                    w.speed_mps = wind.unwrap_or(w.speed_mps);
                    w.turbulence = turbulence.unwrap_or(w.turbulence);
                }
                if loss.is_some() || latency.is_some() {
                    let c = file.comms.get_or_insert_with(Default::default);
                    c.loss = loss.unwrap_or(c.loss);
                    c.latency_s = latency.unwrap_or(c.latency_s);
                }
                if let Some(s) = scheme {
                    file.scheme = s;
                }
                if let Some(n) = uavs {
                    file.swarm.uavs = Some(n);
                }
                if let Some(v) = speed {
                    file.swarm.speed_mps = v;
                }
                if let Some(r) = rc {
                    file.sensing.rc_m = r;
                }
                if let Some(s) = seed {
                    file.seed = s;
                }
                if let Some(d) = self.duration {
                    file.duration_s = d;
                }
                runs.push(RunSpec {
                    index: runs.len(),
                    source: source.clone(),
                    file,
                });
            }
        }
        Ok(runs)
    }
}

/// One line of the output: the run's place in the grid and its metrics.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepLine {
    /// Index in the whole grid.
    pub run: usize,
    /// The scenario as given (file or built-in name).
    pub scenario_source: String,
    /// The metrics (flattened: the keys of the metrics JSON).
    #[serde(flatten)]
    pub summary: Summary,
}

/// Checks every run of `runs` into its scenario (all before any is flown).
pub fn check_all(runs: &[RunSpec]) -> Result<Vec<(usize, String, Scenario)>, ScenarioError> {
    runs.iter()
        .map(|r| {
            Scenario::from_file(&r.file, &format!("{} (run {})", r.source, r.index))
                .map(|s| (r.index, r.source.clone(), s))
        })
        .collect()
}

/// Flies `runs` on `threads` worker threads; `on_line` gets every finished
/// line in index order; stops taking new runs once `stop()` says so.
/// Returns how many runs finished.
pub fn fly(
    runs: &[(usize, String, Scenario)],
    threads: usize,
    stop: &(dyn Fn() -> bool + Sync),
    on_line: &mut (dyn FnMut(&SweepLine) + Send),
) -> usize {
    let done: Mutex<(BTreeMap<usize, SweepLine>, usize)> = Mutex::new((BTreeMap::new(), 0));
    let on_line = Mutex::new(on_line);
    let written = AtomicUsize::new(0);
    crate::sim::exec::run_indexed(runs.len(), threads, stop, &|k| {
        let (index, source, sc) = &runs[k];
        let mut sim = Simulation::new(sc);
        let Ok(outcome) = drive(&mut sim, &mut Drive::headless(stop), &mut NoFrames);
        let line = SweepLine {
            run: *index,
            scenario_source: source.clone(),
            summary: sim.summary().with_wall_time(outcome.busy_s),
        };
        if line.summary.interrupted {
            return;
        }
        // Hand over in order: lines wait until every earlier one is written.
        let Ok(mut guard) = done.lock() else { return };
        let (pending, next_out) = &mut *guard;
        pending.insert(k, line);
        while let Some(line) = pending.remove(next_out) {
            if let Ok(mut f) = on_line.lock() {
                f(&line);
            }
            *next_out += 1;
            written.fetch_add(1, Ordering::SeqCst);
        }
    });
    written.load(Ordering::SeqCst)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::named::Named;
    use crate::scenario::builtin;

    fn grid() -> Grid {
        Grid {
            scenarios: vec!["paper-two-obstacles".into(), "paper-five-obstacles".into()],
            schemes: vec![Scheme::Quarter, Scheme::Composite],
            uavs: vec![3, 6],
            speeds: vec![],
            rc: vec![70.0, 100.0],
            seeds: vec![1, 2, 3],
            duration: Some(60.0),
            params: None,
            ..Grid::default()
        }
    }

    #[test]
    fn the_air_and_link_axes_set_each_runs_wind_and_comms() {
        use crate::swarm::turbulence::Severity;
        let g = Grid {
            scenarios: vec!["paper-two-obstacles".into()],
            wind: vec![0.0, 6.0],
            turbulence: vec![Severity::Light, Severity::Severe],
            loss: vec![0.5],
            latency: vec![0.0, 2.0],
            seeds: vec![1, 2],
            ..Grid::default()
        };
        let runs = g.expand(builtin::file, builtin::DEFAULT).unwrap();
        assert_eq!((runs.len(), g.count()), (16, 16));
        let at = |k: usize| {
            let f = &runs[k].file;
            let (w, c) = (f.wind.unwrap(), f.comms.unwrap());
            (w.speed_mps, w.turbulence, c.loss, c.latency_s, f.seed)
        };
        assert_eq!(at(0), (0.0, Severity::Light, 0.5, 0.0, 1));
        assert_eq!(at(1), (0.0, Severity::Light, 0.5, 0.0, 2));
        assert_eq!(at(2), (0.0, Severity::Light, 0.5, 2.0, 1));
        assert_eq!(at(4), (0.0, Severity::Severe, 0.5, 0.0, 1));
        assert_eq!(at(15), (6.0, Severity::Severe, 0.5, 2.0, 2));
        // Without those axes a scenario keeps its still air and exact links.
        let plain = grid().expand(builtin::file, builtin::DEFAULT).unwrap();
        assert!(
            plain
                .iter()
                .all(|r| r.file.wind.is_none() && r.file.comms.is_none())
        );
    }

    #[test]
    fn the_grid_expands_in_nested_order() {
        let runs = grid().expand(builtin::file, builtin::DEFAULT).unwrap();
        assert_eq!(runs.len(), 2 * 2 * 2 * 2 * 3);
        assert!(runs.iter().enumerate().all(|(i, r)| r.index == i));
        let r = &runs[0];
        assert_eq!(
            (
                r.source.as_str(),
                r.file.scheme.name(),
                r.file.swarm.uavs.unwrap_or(0),
                r.file.sensing.rc_m,
                r.file.seed
            ),
            ("paper-two-obstacles", "quarter", 3, 70.0, 1)
        );
        let r = &runs[1];
        assert_eq!(r.file.seed, 2, "the seed varies fastest");
        let r = &runs[47];
        assert_eq!(
            (
                r.source.as_str(),
                r.file.scheme.name(),
                r.file.swarm.uavs.unwrap_or(0),
                r.file.sensing.rc_m,
                r.file.seed
            ),
            ("paper-five-obstacles", "composite", 6, 100.0, 3)
        );
        assert!(runs.iter().all(|r| r.file.duration_s == 60.0));
        assert_eq!(
            runs[5].file.swarm.speed_mps,
            crate::scenario::builtin::file("paper-five-obstacles")
                .unwrap()
                .swarm
                .speed_mps,
            "an empty axis keeps the scenario's value"
        );
    }

    #[test]
    fn shards_are_disjoint_and_cover_the_grid() {
        let n = 48;
        for count in [1usize, 2, 5, 7, 48, 60] {
            let mut seen = vec![0; n];
            for k in 1..=count {
                let shard: Shard = format!("{k}/{count}").parse().unwrap();
                (0..n)
                    .filter(|&i| shard.holds(i))
                    .for_each(|i| seen[i] += 1);
            }
            assert!(seen.iter().all(|&c| c == 1), "count {count}");
        }
        for bad in ["0/3", "4/3", "3", "a/b", "1/0"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
    }
}
