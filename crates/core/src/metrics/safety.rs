//! The safety monitor of a run (docs/MODEL.md §5): its [`Separation`] and
//! [`Clearance`] records, bank saturation and the turn-rate ratios.

use super::clearance::Clearance;
use super::event_kind::EventKind;
use super::separation::Separation;
use crate::world::{ObstacleIndex, World};
use glam::DVec2;

/// Running safety record of a run.
#[derive(Debug, Clone)]
pub struct SafetyMonitor {
    /// UAV–UAV separation, near misses, collisions.
    pub separation: Separation,
    /// Obstacle clearance, incursions, no-fly grace.
    pub clearance: Clearance,
    /// UAV-steps whose step-start bank command was saturated.
    pub saturated_steps: u64,
    /// UAV-steps observed.
    pub uav_steps: u64,
    /// Max over every RK4 stage of |θ̇| / (g tan γ_max / v_s).
    pub max_turn_rate_ratio: f64,
    /// Max over steps of the whole step's |Δθ| / h against the step-start speed's limit.
    pub max_step_turn_ratio: f64,
}

impl SafetyMonitor {
    /// A monitor for `n` UAVs.
    pub fn new(n: usize, collide_distance: f64, near_miss_distance: f64) -> Self {
        Self {
            separation: Separation::new(collide_distance, near_miss_distance),
            clearance: Clearance::new(n),
            saturated_steps: 0,
            uav_steps: 0,
            max_turn_rate_ratio: 0.0,
            max_step_turn_ratio: 0.0,
        }
    }

    /// Records one RK4 stage's turn-rate ratio.
    #[inline]
    pub fn observe_stage(&mut self, turn_ratio: f64) {
        self.max_turn_rate_ratio = self.max_turn_rate_ratio.max(turn_ratio);
    }

    /// Records one UAV-step: whether its bank command was saturated and the
    /// step's heading-change ratio.
    #[inline]
    pub fn observe_uav_step(&mut self, saturated: bool, step_turn_ratio: f64) {
        self.uav_steps += 1;
        self.saturated_steps += u64::from(saturated);
        self.max_step_turn_ratio = self.max_step_turn_ratio.max(step_turn_ratio);
    }

    /// Forgets UAV `slot` (lost): the others keep their records, renumbered.
    pub fn remove_slot(&mut self, slot: usize) {
        self.separation.remove_slot(slot);
        self.clearance.remove_slot(slot);
    }

    /// Checks the swarm's positions (at heights `alts` in 3D, else empty)
    /// after a step at time `t`: separation
    /// (see [`Separation::observe`] for `candidates`), then clearance (see
    /// [`Clearance::observe`] for `active`); appends new events to `events`.
    #[allow(clippy::too_many_arguments)]
    pub fn observe_positions(
        &mut self,
        positions: &[DVec2],
        alts: &[f64],
        candidates: Option<(&[(u32, u32)], f64)>,
        world: &World,
        index: &ObstacleIndex,
        active: &[bool],
        t: f64,
        events: &mut Vec<EventKind>,
    ) {
        self.separation.observe(positions, alts, candidates, events);
        self.clearance
            .observe(positions, world, index, active, t, events);
    }

    /// Fraction of UAV-steps at bank saturation.
    pub fn saturation_fraction(&self) -> f64 {
        if self.uav_steps == 0 {
            0.0
        } else {
            self.saturated_steps as f64 / self.uav_steps as f64
        }
    }
}
