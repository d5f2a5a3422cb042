//! Obstacle clearance: the signed distance to the nearest obstacle over the
//! run, incursions as events, and the grace of a UAV a no-fly zone appears
//! over (docs/MODEL.md §5, §9).

use super::event_kind::EventKind;
use crate::world::{ObstacleIndex, World};
use glam::DVec2;

/// Running clearance record of a run.
#[derive(Debug, Clone)]
pub struct Clearance {
    inside: Vec<Option<usize>>,
    /// A UAV caught inside a zone when it appeared: (zone, grace ends, since).
    caught: Vec<Option<(usize, f64, f64)>>,
    near_obstacles: Vec<usize>,
    /// Smallest signed obstacle clearance seen, m (∞ with no obstacle).
    pub min: f64,
    /// Obstacle incursion events.
    pub incursions: u64,
}

impl Clearance {
    /// A record for `n` UAVs.
    pub fn new(n: usize) -> Self {
        Self {
            inside: vec![None; n],
            caught: vec![None; n],
            near_obstacles: Vec::new(),
            min: f64::INFINITY,
            incursions: 0,
        }
    }

    /// Forgets UAV `slot` (lost).
    pub fn remove_slot(&mut self, slot: usize) {
        self.inside.remove(slot);
        self.caught.remove(slot);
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

    /// Checks the swarm's positions after a step at time `t`; appends new
    /// incursions and zone exits to `events`.
    ///
    /// Only the obstacles with `active[k]` are there (all, when `active` is
    /// empty). A UAV caught inside a zone that appeared over it is neither an
    /// incursion nor a clearance until it gets out (a [`ZoneExit`] event) or
    /// its grace ends (then an incursion).
    ///
    /// [`ZoneExit`]: EventKind::ZoneExit
    pub fn observe(
        &mut self,
        positions: &[DVec2],
        world: &World,
        index: &ObstacleIndex,
        active: &[bool],
        t: f64,
        events: &mut Vec<EventKind>,
    ) {
        let on = |k: usize| active.get(k).copied().unwrap_or(true);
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
            let r = if self.min.is_finite() {
                self.min.max(0.0)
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
                if bound < self.min {
                    self.min = self.min.min(o.signed_distance(p));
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
}
