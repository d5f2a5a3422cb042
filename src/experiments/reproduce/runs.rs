//! The runs of `surveil reproduce`: which configurations (the article's
//! Figures 8–12), their scenarios, and the statistics over seeds.

use super::{Plan, ReproduceError};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use surveil_core::driver::{Drive, NoFrames, drive};
use surveil_core::metrics::{Summary, TimeSample};
use surveil_core::scenario::file::IncidentFile;
use surveil_core::scenario::profile::Profile;
use surveil_core::scenario::{Scenario, ScenarioError, ScenarioFile, builtin};
use surveil_core::sim::Simulation;
use surveil_core::swarm::schedule::Scheme;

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
/// The downward sensor radius of Figures 10 and 12, m: the radius the
/// article names for Figure 9 (l.78); at its stated 70 m six disks cover at
/// most 92,363 m², less than Figure 10's 124,450 m² (docs/MODEL.md §8).
pub(super) const RC_AREA: f64 = 100.0;
/// Figure 11's runs fly this many times the plan's duration, so that a
/// scheme has the time to reach 90 % (the article gives a time for every
/// scheme at every speed); a run that does not is reported as never, with
/// the coverage it reached.
pub(super) const FIG11_LENGTH: f64 = 4.0;

/// One configuration: everything but the seed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct RunSpec {
    pub(super) layout: &'static str,
    pub(super) scheme: Scheme,
    pub(super) uavs: u32,
    pub(super) rc: f64,
    /// Cruise speed, m/s: Figure 11's own; `None` for the profile's (the
    /// speed of the other figures is not stated, so a profile may set it).
    pub(super) speed: Option<f64>,
    /// UAVs lost at a quarter of the run (the robustness figure): UAV 2, then UAV 3.
    pub(super) lost: u32,
    /// Flown [`FIG11_LENGTH`] times the plan's duration (Figure 11).
    pub(super) long: bool,
}

impl RunSpec {
    /// The two-obstacle layout, Rc 70 m, at the profile's speed.
    pub(super) fn base(scheme: Scheme, uavs: u32) -> Self {
        Self {
            layout: LAYOUTS[0].0,
            scheme,
            uavs,
            rc: 70.0,
            speed: None,
            lost: 0,
            long: false,
        }
    }

    /// The same at Rc [`RC_AREA`] on `layout` (Figures 10 and 12).
    pub(super) fn area(layout: &'static str, scheme: Scheme, uavs: u32) -> Self {
        Self {
            layout,
            rc: RC_AREA,
            ..Self::base(scheme, uavs)
        }
    }

    /// A run of Figure 11: `layout`, Rc 70 m, at `speed`, long.
    pub(super) fn fig11(layout: &'static str, scheme: Scheme, uavs: u32, speed: f64) -> Self {
        Self {
            layout,
            speed: Some(speed),
            long: true,
            ..Self::base(scheme, uavs)
        }
    }
}

/// The swarm sizes of the section beyond the article (age-seeking).
pub(super) const BEYOND_UAVS: [u32; 2] = [3, 6];

/// The robustness figure's losses: none, one and two of 6 UAVs.
pub(super) const LOSSES: [u32; 3] = [0, 1, 2];

/// When the robustness runs lose their UAVs: a quarter of the run (1200 s of 4800).
pub(super) fn loss_time(plan: Plan) -> f64 {
    plan.duration / 4.0
}

/// One run of the plan: a profile (its index), a configuration and a seed.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Key {
    pub(super) profile: usize,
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
                        speed: None,
                        lost: 0,
                        long: false,
                    });
                }
            }
        }
    }
    out
}

/// Every configuration of the plan, each once.
pub(super) fn configs() -> Vec<RunSpec> {
    let mut out: Vec<RunSpec> = Vec::new();
    let mut add = |cfg: RunSpec| {
        if !out.contains(&cfg) {
            out.push(cfg);
        }
    };
    // Figures 8-9, and Figure 10 (their Rc 100 m runs).
    coverage_runs().into_iter().for_each(&mut add);
    for (layout, _) in LAYOUTS {
        for uavs in [3, 6] {
            for speed in SPEEDS {
                for s in SCHEMES {
                    add(RunSpec::fig11(layout, s, uavs, speed));
                }
            }
        }
        for uavs in FIG12_UAVS {
            for s in SCHEMES.iter().copied().chain([Scheme::CellBased]) {
                add(RunSpec::area(layout, s, uavs));
            }
        }
    }
    // Beyond the article: age-seeking beside the Figure 8 runs (Rc 70 m).
    for (layout, _) in LAYOUTS {
        for uavs in BEYOND_UAVS {
            add(RunSpec {
                layout,
                ..RunSpec::base(Scheme::AgeSeeking, uavs)
            });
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

fn keys(plan: Plan, profiles: usize) -> Vec<Key> {
    let mut out = Vec::new();
    for profile in 0..profiles {
        for cfg in configs() {
            let seeds = if cfg.scheme == Scheme::Composite {
                plan.seeds
            } else {
                1
            };
            for seed in 1..=seeds {
                out.push(Key { profile, cfg, seed });
            }
        }
    }
    out
}

fn scenario(k: &Key, plan: Plan, profiles: &[Profile]) -> Result<Scenario, ScenarioError> {
    let mut f: ScenarioFile = profiles[k.profile].apply(&builtin::file(k.cfg.layout)?)?;
    f.scheme = k.cfg.scheme;
    f.swarm.uavs = Some(k.cfg.uavs);
    f.sensing.rc_m = k.cfg.rc;
    if let Some(v) = k.cfg.speed {
        f.swarm.speed_mps = v;
    }
    f.seed = k.seed;
    f.duration_s = plan.duration * if k.cfg.long { FIG11_LENGTH } else { 1.0 };
    for uav in (2..).take(k.cfg.lost as usize) {
        f.incidents.push(IncidentFile::Lose {
            at_s: loss_time(plan),
            uav,
        });
    }
    // The built-in layouts leave dt_s to the time-step rule (0.05 s at 5 m/s).
    Scenario::from_file(&f, k.cfg.layout)
}

pub(super) use surveil_core::batch::stats::mean_sd;

/// The runs of one profile, by key.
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

/// Flies every run of the plan under each profile; the results per profile, in order.
pub(super) fn fly(
    plan: Plan,
    profiles: &[Profile],
    threads: usize,
    stop: &(dyn Fn() -> bool + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Vec<Results>, ReproduceError> {
    let keys = keys(plan, profiles.len());
    let scenarios = keys
        .iter()
        .map(|k| scenario(k, plan, profiles))
        .collect::<Result<Vec<_>, _>>()?;
    let done = AtomicUsize::new(0);
    let out: Mutex<Vec<Option<Measured>>> = Mutex::new((0..keys.len()).map(|_| None).collect());
    surveil_core::sim::exec::run_indexed(scenarios.len(), threads, stop, &|i| {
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
    let mut per: Vec<Results> = (0..profiles.len())
        .map(|_| Results { runs: Vec::new() })
        .collect();
    for (k, o) in keys.into_iter().zip(outcomes) {
        if let Some(o) = o {
            per[k.profile].runs.push((k, o));
        }
    }
    Ok(per)
}
