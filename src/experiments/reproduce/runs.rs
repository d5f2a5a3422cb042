//! The runs of `surveil reproduce`: which configurations (the article's
//! Figures 8–12), their scenarios, and the statistics over seeds.

use super::{Plan, ReproduceError};
use crate::driver::{Drive, NoFrames, drive};
use crate::metrics::{Summary, TimeSample};
use crate::named::Named;
use crate::scenario::file::IncidentFile;
use crate::scenario::{Scenario, ScenarioError, ScenarioFile, builtin};
use crate::sim::Simulation;
use crate::swarm::schedule::Scheme;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The article's three schemes.
pub(super) const SCHEMES: [Scheme; 3] = [Scheme::ToAndFro, Scheme::Quarter, Scheme::Composite];
/// The two layouts: built-in name and label.
pub(super) const LAYOUTS: [(&str, &str); 2] = [
    ("paper-two-obstacles", "two obstacles"),
    ("paper-five-obstacles", "five obstacles"),
];
/// The downward sensor radii of Figures 8–9, m.
pub(super) const RCS: [f64; 2] = [70.0, 100.0];
/// The speeds of Figure 11, m/s.
pub(super) const SPEEDS: [f64; 4] = [5.0, 10.0, 15.0, 20.0];
/// The swarm sizes of Figure 12.
pub(super) const FIG12_UAVS: [u32; 4] = [3, 6, 9, 12];

/// One configuration: everything but the seed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct RunSpec {
    pub(super) layout: &'static str,
    pub(super) scheme: Scheme,
    pub(super) uavs: u32,
    pub(super) rc: f64,
    pub(super) speed: f64,
    /// UAVs lost at a quarter of the run (the robustness figure): UAV 2, then UAV 3.
    pub(super) lost: u32,
}

impl RunSpec {
    /// The two-obstacle layout, Rc 70 m, 10 m/s: the defaults of Figures 10–12.
    pub(super) fn base(scheme: Scheme, uavs: u32) -> Self {
        Self {
            layout: LAYOUTS[0].0,
            scheme,
            uavs,
            rc: 70.0,
            speed: 10.0,
            lost: 0,
        }
    }
}

/// The robustness figure's losses: none, one and two of 6 UAVs.
pub(super) const LOSSES: [u32; 3] = [0, 1, 2];

/// When the robustness runs lose their UAVs: a quarter of the run (1200 s of 4800).
pub(super) fn loss_time(plan: Plan) -> f64 {
    plan.duration / 4.0
}

/// One run of the plan: a configuration and a seed.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Key {
    pub(super) cfg: RunSpec,
    pub(super) seed: u64,
}

pub(super) struct Measured {
    pub(super) summary: Summary,
    pub(super) samples: Vec<TimeSample>,
}

/// The configurations of Figures 8–9: both layouts, both Rc, 3 and 6 UAVs, the three schemes.
pub(super) fn coverage_runs() -> Vec<RunSpec> {
    let mut out = Vec::new();
    for (layout, _) in LAYOUTS {
        for rc in RCS {
            for uavs in [3, 6] {
                for scheme in SCHEMES {
                    out.push(RunSpec {
                        layout,
                        scheme,
                        uavs,
                        rc,
                        speed: 10.0,
                        lost: 0,
                    });
                }
            }
        }
    }
    out
}

fn keys(plan: Plan) -> Vec<Key> {
    let mut out = Vec::new();
    let mut add = |cfg: RunSpec| {
        let seeds = if cfg.scheme == Scheme::Composite {
            plan.seeds
        } else {
            1
        };
        for seed in 1..=seeds {
            let k = Key { cfg, seed };
            if !out.contains(&k) {
                out.push(k);
            }
        }
    };
    coverage_runs().into_iter().for_each(&mut add);
    for speed in SPEEDS {
        for s in SCHEMES {
            add(RunSpec {
                speed,
                ..RunSpec::base(s, 6)
            });
        }
    }
    for uavs in FIG12_UAVS {
        for s in SCHEMES.iter().copied().chain([Scheme::CellBased]) {
            add(RunSpec::base(s, uavs));
        }
    }
    // Robustness: 6 composite UAVs losing 0, 1, 2, against 5 and 4 from the start.
    for lost in LOSSES {
        add(RunSpec {
            lost,
            ..RunSpec::base(Scheme::Composite, 6)
        });
        add(RunSpec::base(Scheme::Composite, 6 - lost));
    }
    out
}

fn scenario(k: &Key, plan: Plan) -> Result<Scenario, ScenarioError> {
    let mut f: ScenarioFile = builtin::file(k.cfg.layout)?;
    f.scheme = k.cfg.scheme.name().into();
    f.swarm.uavs = Some(k.cfg.uavs);
    f.sensing.rc_m = k.cfg.rc;
    f.swarm.speed_mps = k.cfg.speed;
    f.seed = k.seed;
    f.duration_s = plan.duration;
    for uav in (2..).take(k.cfg.lost as usize) {
        f.incidents.push(IncidentFile::Lose {
            at_s: loss_time(plan),
            uav,
        });
    }
    // The built-in layouts leave dt_s to the time-step rule (0.05 s at 5 m/s).
    Scenario::from_file(&f, k.cfg.layout)
}

pub(super) use crate::batch::stats::mean_sd;

/// The runs, by key.
pub(super) struct Results {
    pub(super) runs: Vec<(Key, Measured)>,
}

impl Results {
    /// The runs (every seed) of one configuration.
    pub(super) fn select(&self, cfg: RunSpec) -> Vec<&Measured> {
        self.runs
            .iter()
            .filter(|(k, _)| k.cfg == cfg)
            .map(|(_, o)| o)
            .collect()
    }
    /// Mean ± sd of `f` over the seeds of one configuration.
    pub(super) fn stat(&self, cfg: RunSpec, f: impl Fn(&Summary) -> f64) -> (f64, f64) {
        let v: Vec<f64> = self
            .select(cfg)
            .into_iter()
            .map(|o| f(&o.summary))
            .collect();
        mean_sd(&v)
    }
    /// The mean time series of `f` over the seeds: (t, mean, sd).
    pub(super) fn history(
        &self,
        cfg: RunSpec,
        f: impl Fn(&TimeSample) -> f64,
    ) -> Vec<(f64, f64, f64)> {
        let runs = self.select(cfg);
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

pub(super) fn fly(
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
    let done = AtomicUsize::new(0);
    let out: Mutex<Vec<Option<Measured>>> = Mutex::new((0..keys.len()).map(|_| None).collect());
    crate::experiments::queue::run_indexed(scenarios.len(), threads, stop, &|i| {
        let mut sim = Simulation::new(&scenarios[i]);
        let Ok(_) = drive(&mut sim, &mut Drive::headless(stop), &mut NoFrames);
        let o = Measured {
            summary: sim.summary(),
            samples: sim.samples().to_vec(),
        };
        if let Ok(mut v) = out.lock() {
            v[i] = Some(o);
        }
        progress(done.fetch_add(1, Ordering::SeqCst) + 1, scenarios.len());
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
