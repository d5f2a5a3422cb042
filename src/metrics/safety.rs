//! The safety monitor: separation, clearance, collisions, incursions, bank
//! saturation and the turn-rate ratio (MODEL.md §5).

use super::event_kind::EventKind;
use crate::swarm::UavState;
use crate::world::World;
use glam::DVec2;

/// Running safety record of a run.
#[derive(Debug, Clone)]
pub struct SafetyMonitor {
    collide_distance: f64,
    near_miss_distance: f64,
    colliding: Vec<(usize, usize)>,
    colliding_next: Vec<(usize, usize)>,
    near: Vec<(usize, usize)>,
    near_next: Vec<(usize, usize)>,
    inside: Vec<Option<usize>>,
    /// Smallest UAV–UAV distance seen, m (∞ with one UAV).
    pub min_separation: f64,
    /// Smallest UAV–UAV distance after the last step, m (∞ with one UAV).
    pub separation_now: f64,
    /// Smallest signed obstacle clearance seen, m (∞ with no obstacle).
    pub min_clearance: f64,
    /// UAV–UAV collision events.
    pub collisions: u64,
    /// Obstacle incursion events.
    pub incursions: u64,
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
            collide_distance,
            near_miss_distance,
            colliding: Vec::new(),
            colliding_next: Vec::new(),
            near: Vec::new(),
            near_next: Vec::new(),
            inside: vec![None; n],
            min_separation: f64::INFINITY,
            separation_now: f64::INFINITY,
            min_clearance: f64::INFINITY,
            collisions: 0,
            incursions: 0,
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

    /// Checks the swarm's positions after a step; appends new events to `events`.
    pub fn observe_positions(
        &mut self,
        states: &[UavState],
        world: &World,
        events: &mut Vec<EventKind>,
    ) {
        let n = states.len();
        let d2c = self.collide_distance * self.collide_distance;
        let d2n = self.near_miss_distance * self.near_miss_distance;
        let mut min_d2 = f64::INFINITY;
        self.colliding_next.clear();
        self.near_next.clear();
        for a in 0..n {
            let pa = states[a].pos();
            for (b, sb) in states.iter().enumerate().skip(a + 1) {
                let d2 = pa.distance_squared(sb.pos());
                min_d2 = min_d2.min(d2);
                if d2 < d2n {
                    self.near_next.push((a, b));
                    if !self.near.contains(&(a, b)) {
                        events.push(EventKind::NearMiss {
                            a,
                            b,
                            distance: d2.sqrt(),
                        });
                    }
                }
                if d2 < d2c {
                    self.colliding_next.push((a, b));
                    if !self.colliding.contains(&(a, b)) {
                        self.collisions += 1;
                        events.push(EventKind::Collision {
                            a,
                            b,
                            distance: d2.sqrt(),
                        });
                    }
                }
            }
        }
        std::mem::swap(&mut self.colliding, &mut self.colliding_next);
        std::mem::swap(&mut self.near, &mut self.near_next);
        self.separation_now = min_d2.sqrt();
        self.min_separation = self.min_separation.min(self.separation_now);

        for (i, s) in states.iter().enumerate() {
            let p: DVec2 = s.pos();
            let mut now_inside = None;
            for (k, o) in world.obstacles.iter().enumerate() {
                let bound = o.distance_lower_bound(p);
                if bound < self.min_clearance {
                    self.min_clearance = self.min_clearance.min(o.signed_distance(p));
                }
                if bound <= 0.0 && now_inside.is_none() && o.contains(p) {
                    now_inside = Some(k);
                }
            }
            if let Some(k) = now_inside
                && self.inside[i].is_none()
            {
                self.incursions += 1;
                events.push(EventKind::Incursion {
                    uav: i,
                    obstacle: k,
                });
            }
            self.inside[i] = now_inside;
        }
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
