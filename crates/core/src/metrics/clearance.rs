//! Obstacle clearance: the signed distance to the nearest obstacle over the
//! run, incursions as events, and the grace of a UAV a no-fly zone appears
//! over (docs/MODEL.md §5, §9).

use super::event_kind::EventKind;
use crate::world::{ObstacleIndex, World};
use glam::DVec2;

/// How far (m, along each axis) a UAV may move from where its clearance
/// query met no obstacle before it asks again: a query reaches this much
/// beyond the clearance so far.
pub const CLEAR_MARGIN: f64 = 50.0;

/// Running clearance record of a run.
#[derive(Debug, Clone)]
pub struct Clearance {
    inside: Vec<Option<usize>>,
    /// A UAV caught inside a zone when it appeared: (zone, grace ends, since).
    caught: Vec<Option<(usize, f64, f64)>>,
    near_obstacles: Vec<usize>,
    /// Where each UAV's last query, of half side the clearance then plus
    /// [`CLEAR_MARGIN`], met no obstacle's box (`None`: it met one).
    clear_from: Vec<Option<DVec2>>,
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
            clear_from: vec![None; n],
            min: f64::INFINITY,
            incursions: 0,
        }
    }

    /// Forgets UAV `slot` (lost).
    pub fn remove_slot(&mut self, slot: usize) {
        self.inside.remove(slot);
        self.caught.remove(slot);
        self.clear_from.remove(slot);
    }

    /// Adds a UAV (joined) as the last slot.
    pub fn add_slot(&mut self) {
        self.inside.push(None);
        self.caught.push(None);
        self.clear_from.push(None);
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
            // No box within the clearance plus the margin of where the UAV
            // was, and it moved less than the margin since (along each
            // axis, as the boxes are squares): none within the clearance
            // now, which only shrinks. Nothing to look at.
            if let Some(p0) = self.clear_from[i]
                && (p - p0).abs().max_element() < CLEAR_MARGIN
            {
                self.inside[i] = None;
                continue;
            }
            let reach = if r.is_finite() { r + CLEAR_MARGIN } else { r };
            index.near(p, reach, &mut self.near_obstacles);
            // The boxes between r and r + margin change nothing below: their
            // obstacles lie farther than the clearance, and outside.
            self.clear_from[i] = (r.is_finite() && self.near_obstacles.is_empty()).then_some(p);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::{Roi, Side};
    use rand::{Rng, SeedableRng};

    /// UAVs on random walks through forty obstacles (the bucket index): the
    /// record's clearance and incursions equal a scan of every obstacle at
    /// every step, though most steps skip the query.
    #[test]
    fn the_record_equals_a_scan_of_every_obstacle_at_every_step() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
        let obstacles = crate::world::random_polygons(&mut rng, 40, 3000.0, 5..6, 30.0..120.0);
        let world = World {
            roi: Roi {
                width: 3000.0,
                height: 3000.0,
            },
            entry: Side::West,
            cell: 10.0,
            obstacles,
        };
        let index = ObstacleIndex::new(&world.obstacles);
        let n = 30;
        let mut pos: Vec<DVec2> = (0..n)
            .map(|_| DVec2::new(rng.random_range(0.0..3000.0), rng.random_range(0.0..3000.0)))
            .collect();
        let mut heading: Vec<f64> = (0..n).map(|_| rng.random_range(0.0..6.3)).collect();
        let mut record = Clearance::new(n);
        let (mut min, mut inside, mut incursions) = (f64::INFINITY, vec![false; n], 0);
        let mut events = Vec::new();
        for step in 0..6000 {
            for (p, h) in pos.iter_mut().zip(&mut heading) {
                *h += rng.random_range(-0.05..0.05);
                *p += 2.0 * DVec2::from_angle(*h);
                *p = p.clamp(DVec2::ZERO, DVec2::splat(3000.0));
            }
            record.observe(&pos, &world, &index, &[], step as f64, &mut events);
            for (i, &p) in pos.iter().enumerate() {
                let c = world.clearance(p);
                min = min.min(c);
                let now = world.obstacles.iter().any(|o| o.contains(p));
                incursions += usize::from(now && !inside[i]);
                inside[i] = now;
            }
            assert_eq!(record.min, min, "step {step}");
            assert_eq!(record.incursions as usize, incursions, "step {step}");
        }
        assert!(
            incursions > 5,
            "the walks went through obstacles: {incursions}"
        );
        assert!(min < 0.0);
    }
}
