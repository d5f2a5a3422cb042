//! The safety monitor: separation, clearance, collisions, incursions, bank
//! saturation and the turn-rate ratio (docs/MODEL.md §5).

use super::event_kind::EventKind;
use crate::swarm::neighbours::{ALL_PAIRS_MAX, NeighbourGrid, min_separation};
use crate::world::{ObstacleIndex, World};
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
    /// A UAV caught inside a zone when it appeared: (zone, grace ends, since).
    caught: Vec<Option<(usize, f64, f64)>>,
    grid: NeighbourGrid,
    pairs: Vec<(usize, usize, f64)>,
    near_obstacles: Vec<usize>,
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
            caught: vec![None; n],
            grid: NeighbourGrid::default(),
            pairs: Vec::new(),
            near_obstacles: Vec::new(),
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

    /// Forgets UAV `slot` (lost): the others keep their records, renumbered.
    pub fn remove_slot(&mut self, slot: usize) {
        self.inside.remove(slot);
        self.caught.remove(slot);
        let renumber = |list: &mut Vec<(usize, usize)>| {
            list.retain(|&(a, b)| a != slot && b != slot);
            for (a, b) in list.iter_mut() {
                *a -= usize::from(*a > slot);
                *b -= usize::from(*b > slot);
            }
        };
        renumber(&mut self.colliding);
        renumber(&mut self.near);
    }

    /// Adds a UAV (joined) as the last slot.
    pub fn add_slot(&mut self) {
        self.inside.push(None);
        self.caught.push(None);
    }

    /// Zone `zone` appeared at `t`: every UAV inside it has until `t + grace`
    /// to get out before it counts as an incursion. Returns how many were caught.
    pub fn zone_appeared(
        &mut self,
        zone: &crate::world::Obstacle,
        k: usize,
        positions: &[DVec2],
        t: f64,
        grace: f64,
    ) -> usize {
        let mut caught = 0;
        for (i, &p) in positions.iter().enumerate() {
            if zone.contains(p) {
                self.caught[i] = Some((k, t + grace, t));
                caught += 1;
            }
        }
        caught
    }

    /// Zone `k` went away: nobody is caught in it any more.
    pub fn zone_gone(&mut self, k: usize) {
        for c in &mut self.caught {
            if c.is_some_and(|(z, _, _)| z == k) {
                *c = None;
            }
        }
        for inside in &mut self.inside {
            if *inside == Some(k) {
                *inside = None;
            }
        }
    }

    /// Checks the swarm's positions after a step; appends new events to `events`.
    ///
    /// Up to [`ALL_PAIRS_MAX`] UAVs every pair is checked; above, the pairs
    /// within the near-miss distance come from a [`NeighbourGrid`] and the
    /// separation from its exact search, in the same order and with the same
    /// values as the double loop.
    ///
    /// `candidates`, above [`ALL_PAIRS_MAX`] UAVs, are pairs `(a, b)`,
    /// `a < b`, ascending, that include every pair within the distance given
    /// with them (a Verlet list of the collision field): when that covers the
    /// near-miss and collision distances they take the grid's place, with the
    /// same pairs in the same order.
    ///
    /// Only the obstacles with `active[k]` are there (all, when `active` is
    /// empty). A UAV caught inside a zone that appeared over it is neither an
    /// incursion nor a clearance until it gets out (a [`ZoneExit`] event) or
    /// its grace ends at time `t` (then an incursion).
    ///
    /// [`ZoneExit`]: EventKind::ZoneExit
    #[allow(clippy::too_many_arguments)]
    pub fn observe_positions(
        &mut self,
        positions: &[DVec2],
        candidates: Option<(&[(u32, u32)], f64)>,
        world: &World,
        index: &ObstacleIndex,
        active: &[bool],
        t: f64,
        events: &mut Vec<EventKind>,
    ) {
        let on = |k: usize| active.get(k).copied().unwrap_or(true);
        let n = positions.len();
        let d2c = self.collide_distance * self.collide_distance;
        let reach = self.near_miss_distance.max(self.collide_distance);
        self.colliding_next.clear();
        self.near_next.clear();
        let separation = if n <= ALL_PAIRS_MAX {
            self.pairs.clear();
            let mut min_d2 = f64::INFINITY;
            for a in 0..n {
                for b in a + 1..n {
                    let d2 = positions[a].distance_squared(positions[b]);
                    min_d2 = min_d2.min(d2);
                    if d2 <= reach * reach {
                        self.pairs.push((a, b, d2));
                    }
                }
            }
            min_d2.sqrt()
        } else {
            if let Some((list, _)) = candidates.filter(|&(_, within)| reach <= within) {
                let r2 = reach * reach;
                self.pairs.clear();
                self.pairs.extend(list.iter().filter_map(|&(a, b)| {
                    let (a, b) = (a as usize, b as usize);
                    let d2 = positions[a].distance_squared(positions[b]);
                    (d2 <= r2).then_some((a, b, d2))
                }));
            } else {
                self.grid.rebuild(positions, reach);
                self.grid.pairs_within(positions, reach, &mut self.pairs);
            }
            let near = self.pairs.iter().map(|p| p.2).fold(f64::INFINITY, f64::min);
            if near.is_finite() {
                near.sqrt()
            } else {
                // No pair within reach: the exact, widening search (it
                // builds its own grid).
                min_separation(&mut self.grid, positions, 2.0 * reach)
            }
        };
        let d2n = self.near_miss_distance * self.near_miss_distance;
        for &(a, b, d2) in &self.pairs {
            if d2 < d2n {
                self.near_next.push((a, b));
                if self.near.binary_search(&(a, b)).is_err() {
                    events.push(EventKind::NearMiss {
                        a,
                        b,
                        distance: d2.sqrt(),
                    });
                }
            }
            if d2 < d2c {
                self.colliding_next.push((a, b));
                if self.colliding.binary_search(&(a, b)).is_err() {
                    self.collisions += 1;
                    events.push(EventKind::Collision {
                        a,
                        b,
                        distance: d2.sqrt(),
                    });
                }
            }
        }
        // The pairs come in ascending order, so these lists stay sorted.
        std::mem::swap(&mut self.colliding, &mut self.colliding_next);
        std::mem::swap(&mut self.near, &mut self.near_next);
        self.separation_now = separation;
        self.min_separation = self.min_separation.min(self.separation_now);

        for (i, &p) in positions.iter().enumerate() {
            if let Some((z, until, since)) = self.caught[i] {
                if !world.obstacles[z].contains(p) {
                    events.push(EventKind::ZoneExit {
                        uav: i,
                        zone: z,
                        after: t - since,
                    });
                    self.caught[i] = None;
                } else if t >= until {
                    self.caught[i] = None;
                }
            }
            let excused = self.caught[i].map(|c| c.0);
            // Only obstacles nearer than the clearance so far can lower it.
            let r = if self.min_clearance.is_finite() {
                self.min_clearance.max(0.0)
            } else {
                f64::INFINITY
            };
            index.near(p, r, &mut self.near_obstacles);
            let mut now_inside = None;
            for &k in &self.near_obstacles {
                if !on(k) || excused == Some(k) {
                    continue;
                }
                let o = &world.obstacles[k];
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
