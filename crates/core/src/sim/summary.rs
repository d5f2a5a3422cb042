//! The run's [`Summary`]: the metrics JSON of a simulation so far.

use super::Simulation;
use crate::coverage::CoverageGrid;
use crate::metrics::summary::{CoverMetrics, RunId, SafetyMetrics, Timing, TurnMetrics};
use crate::metrics::summary::{GroupSummary, IncidentRecord, PhaseSummary};
use crate::metrics::{Summary, TimeSample, TurnCounter};
use crate::named::Named;
use crate::swarm::incidents::IncidentKind;
use std::collections::BTreeMap;

impl Simulation {
    /// The run's summary so far, with no wall time: a caller that timed the
    /// steps adds it with [`Summary::with_wall_time`].
    pub fn summary(&self) -> Summary {
        let sc = &self.sc;
        let mut turns = self.stats.turns.clone();
        turns.iter_mut().for_each(TurnCounter::finish);
        let steps = self.model.step.max(1) as f64;
        let ages = self.age_stats();
        let grid = self.stats.coverage.as_ref();
        let mut events = BTreeMap::new();
        for e in &self.log.events {
            *events.entry(e.kind.name().to_string()).or_insert(0) += 1;
        }
        let finite = |v: f64| v.is_finite().then_some(v);
        let bound = self
            .stats
            .cover
            .sweep
            .as_ref()
            .map_or_else(Default::default, |s| s.bound(sc.dt));
        let ratio = |v: f64, b: f64| (b > 0.0).then(|| v / b);
        let air = self.air.as_ref().map(|a| &a.monitor);
        let clearance = air.map_or(f64::INFINITY, |m| m.min_clearance);
        Summary {
            run: RunId {
                scenario: sc.name.clone(),
                scheme: sc.scheme.name().into(),
                uavs: sc.uavs(),
                seed: sc.seed,
                duration_s: self.time(),
                dt_s: sc.dt,
                rc_m: sc.sensing.rc_m,
                speed_mps: sc.dynamics.cruise_speed,
                wind_mps: sc.wind.map(|w| w.speed_mps),
                turbulence: sc.wind.map(|w| w.turbulence.name().to_string()),
                loss: sc.comms.map(|c| c.loss),
                latency_s: sc.comms.map(|c| c.latency_s),
            },
            cover: CoverMetrics {
                coverage_final: grid.map_or(0.0, CoverageGrid::coverage),
                time_to_90_s: self.stats.cover.time_to_90,
                sensed_area_mean_m2: self.stats.cover.sensed_area_sum / steps,
                age_mean_s: ages.mean,
                age_max_s: ages.max,
                age_mean_time_avg_s: self.stats.cover.age_mean_sum / steps,
                age_old_fraction: ages.old_fraction,
                revisit_gap_max_s: grid.map_or(0.0, |g| g.gap_max(sc.dt)),
                revisit_gap_p95_s: grid.map_or(0.0, |g| g.gap_p95(sc.dt)),
                unseen_max_s: self.stats.cover.age_peak,
                age_bound_s: bound.age_mean_s,
                age_vs_bound: ratio(self.stats.cover.age_mean_sum / steps, bound.age_mean_s),
                revisit_gap_bound_s: bound.unseen_max_s,
                revisit_gap_vs_bound: ratio(self.stats.cover.age_peak, bound.unseen_max_s),
            },
            turns: TurnMetrics {
                turns_90_per_uav: turns.iter().map(|c| c.turns_90).collect(),
                turns_180_per_uav: turns.iter().map(|c| c.turns_180).collect(),
            },
            safety: SafetyMetrics {
                min_separation_m: finite(self.stats.safety.separation.min),
                min_clearance_m: finite(self.stats.safety.clearance.min.min(clearance)),
                collisions: self.stats.safety.separation.collisions,
                incursions: self.stats.safety.clearance.incursions
                    + air.map_or(0, |m| m.incursions),
                bank_saturation_fraction: self.stats.safety.saturation_fraction(),
                max_turn_rate_ratio: self.stats.safety.max_turn_rate_ratio,
                max_step_turn_ratio: self.stats.safety.max_step_turn_ratio,
            },
            air: air.map(crate::metrics::AirMonitor::metrics),
            endurance: self
                .watch
                .as_ref()
                .map(|w| w.metrics(sc.dynamics.cruise_speed, sc.dynamics.gravity)),
            comms: self.comms_metrics(),
            events,
            uavs_lost: self.stats.lost,
            uavs_joined: self.stats.joined,
            incidents: self.incident_records(),
            phases: self
                .stats
                .cover
                .phases
                .all(self.time(), grid.map_or(0.0, CoverageGrid::coverage)),
            groups: self.group_summaries(),
            interrupted: !self.finished(),
            timing: Timing {
                uav_steps: self.model.step * self.model.states.len() as u64,
                wall_time_s: 0.0,
                uav_steps_per_s: 0.0,
            },
        }
    }
}

impl Simulation {
    /// Each declared group's region and its cells now (none without `[[groups]]`).
    fn group_summaries(&self) -> Vec<GroupSummary> {
        let dt = self.sc.dt;
        self.sc
            .groups
            .iter()
            .map(|g| {
                let (coverage, age) = self
                    .stats
                    .coverage
                    .as_ref()
                    .map_or((0.0, 0.0), |grid| grid.region_stats(&g.region, dt));
                let (o, r) = (g.region.origin, g.region.roi);
                GroupSummary {
                    name: g.name.clone(),
                    uavs: g.uavs.len(),
                    region_m: [o.x, o.y, o.x + r.width, o.y + r.height],
                    coverage_final: coverage,
                    age_mean_s: age,
                }
            })
            .collect()
    }
}

/// The swarm's work over `[from, to]` from the time series (`None` with fewer
/// than two samples there): the mean of the samples, and the coverage growth
/// between the first and the last.
fn window(samples: &[TimeSample], from: f64, to: f64, uavs: usize) -> Option<PhaseSummary> {
    const EPS: f64 = 1e-9;
    let inside: Vec<&TimeSample> = samples
        .iter()
        .filter(|s| s.t_s >= from - EPS && s.t_s <= to + EPS)
        .collect();
    let (first, last) = (inside.first()?, inside.last()?);
    if inside.len() < 2 || last.t_s <= first.t_s {
        return None;
    }
    let n = inside.len() as f64;
    Some(PhaseSummary {
        from_s: first.t_s,
        to_s: last.t_s,
        uavs,
        coverage_growth_per_h: (last.coverage - first.coverage) / (last.t_s - first.t_s) * 3600.0,
        age_mean_s: inside.iter().map(|s| s.age_mean_s).sum::<f64>() / n,
        sensed_area_mean_m2: inside.iter().map(|s| s.sensed_area_m2).sum::<f64>() / n,
    })
}

impl Simulation {
    /// The incidents as they happened, each with the swarm's work in the
    /// `metrics.incident_window_s` before and after it.
    fn incident_records(&self) -> Vec<IncidentRecord> {
        let w = self.sc.metrics.incident_window_s;
        let samples = &self.stats.samples;
        let phases = self.stats.cover.phases.all(self.time(), 0.0);
        // UAVs flying just before and just after each incident, from the phases.
        let flying = |t: f64, after: bool| {
            phases
                .iter()
                .find(|p| {
                    if after {
                        p.from_s >= t - 1e-9
                    } else {
                        p.to_s >= t - 1e-9
                    }
                })
                .map_or(self.model.states.len(), |p| p.uavs)
        };
        self.stats
            .incidents
            .iter()
            .map(|&(t, kind)| {
                let zone = |k: usize| Some(self.sc.world.obstacles[k].name.clone());
                let (uav, zone) = match kind {
                    IncidentKind::Lose { uav } | IncidentKind::Join { uav, .. } => {
                        (Some(uav), None)
                    }
                    IncidentKind::ZoneOn { obstacle } | IncidentKind::ZoneOff { obstacle } => {
                        (None, zone(obstacle))
                    }
                };
                IncidentRecord {
                    at_s: t,
                    kind: kind.name().into(),
                    uav,
                    zone,
                    before: window(samples, t - w, t, flying(t, false)),
                    after: window(samples, t, t + w, flying(t, true)),
                }
            })
            .collect()
    }
}
