//! The runs of `surveil reproduce`: which configurations (the article's
//! Figures 8–12), their scenarios, and the statistics over seeds.

use super::{Plan, ReproduceError};
use crate::driver::{Drive, NoFrames, drive};
use crate::metrics::{Summary, TimeSample};
use crate::scenario::{Scenario, ScenarioError, ScenarioFile, builtin};
use crate::sim::Simulation;
use crate::swarm::schedule::Scheme;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

pub(super) const SCHEMES: [Scheme; 3] = [Scheme::ToAndFro, Scheme::Quarter, Scheme::Composite];
pub(super) const LAYOUTS: [(&str, &str); 2] = [
    ("paper-two-obstacles", "two obstacles"),
    ("paper-five-obstacles", "five obstacles"),
];

/// One run of the plan.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Key {
    pub(super) layout: &'static str,
    pub(super) scheme: Scheme,
    pub(super) uavs: u32,
    pub(super) rc: f64,
    pub(super) speed: f64,
    pub(super) seed: u64,
}

pub(super) struct Outcome {
    pub(super) summary: Summary,
    pub(super) samples: Vec<TimeSample>,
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
    f.swarm.uavs = Some(k.uavs);
    f.sensing.rc_m = k.rc;
    f.swarm.speed_mps = k.speed;
    f.seed = k.seed;
    f.duration_s = plan.duration;
    // The built-in layouts leave dt_s to the time-step rule (0.05 s at 5 m/s).
    Scenario::from_file(&f, k.layout)
}

pub(super) fn mean_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len().max(1) as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
    (m, if v.len() > 1 { var.sqrt() } else { 0.0 })
}

/// The runs, by key without the seed.
pub(super) struct Results {
    pub(super) runs: Vec<(Key, Outcome)>,
}

impl Results {
    pub(super) fn select(
        &self,
        layout: &str,
        s: Scheme,
        uavs: u32,
        rc: f64,
        speed: f64,
    ) -> Vec<&Outcome> {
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
    pub(super) fn stat(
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
    pub(super) fn history(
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
    let out: Mutex<Vec<Option<Outcome>>> = Mutex::new((0..keys.len()).map(|_| None).collect());
    crate::experiments::queue::run_indexed(scenarios.len(), threads, stop, &|i| {
        let mut sim = Simulation::new(&scenarios[i]);
        let Ok(_) = drive(&mut sim, &mut Drive::headless(stop), &mut NoFrames);
        let o = Outcome {
            summary: sim.summary(0.0),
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
