//! The run's [`Summary`]: the metrics JSON of a simulation so far.

use super::Simulation;
use crate::coverage::CoverageGrid;
use crate::metrics::{Summary, TurnCounter};
use std::collections::BTreeMap;

impl Simulation {
    /// The run's summary so far; `wall_time_s` is the wall-clock time the
    /// caller measured for the steps taken.
    pub fn summary(&self, wall_time_s: f64) -> Summary {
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
        let uav_steps = (self.model.step * self.model.states.len() as u64) as f64;
        let finite = |v: f64| v.is_finite().then_some(v);
        Summary {
            scenario: sc.name.clone(),
            scheme: sc.scheme.name().into(),
            uavs: sc.uavs(),
            seed: sc.seed,
            duration_s: self.time(),
            dt_s: sc.dt,
            rc_m: sc.sensing.rc,
            speed_mps: sc.dynamics.cruise_speed,
            coverage_final: grid.map_or(0.0, CoverageGrid::coverage),
            time_to_90_s: self.stats.time_to_90,
            sensed_area_mean_m2: self.stats.sensed_area_sum / steps,
            age_mean_s: ages.mean,
            age_max_s: ages.max,
            age_mean_time_avg_s: self.stats.age_mean_sum / steps,
            age_old_fraction: ages.old_fraction,
            revisit_gap_max_s: grid.map_or(0.0, |g| g.gap_max(sc.dt)),
            revisit_gap_p95_s: grid.map_or(0.0, |g| g.gap_p95(sc.dt)),
            turns_90_per_uav: turns.iter().map(|c| c.turns_90).collect(),
            turns_180_per_uav: turns.iter().map(|c| c.turns_180).collect(),
            min_separation_m: finite(self.stats.safety.min_separation),
            min_clearance_m: finite(self.stats.safety.min_clearance),
            collisions: self.stats.safety.collisions,
            incursions: self.stats.safety.incursions,
            bank_saturation_fraction: self.stats.safety.saturation_fraction(),
            max_turn_rate_ratio: self.stats.safety.max_turn_rate_ratio,
            max_step_turn_ratio: self.stats.safety.max_step_turn_ratio,
            events,
            wall_time_s,
            uav_steps_per_s: if wall_time_s > 0.0 {
                uav_steps / wall_time_s
            } else {
                0.0
            },
            interrupted: !self.finished(),
        }
    }
}
