//! UAV–UAV separation: the closest pair now and over the run, near misses
//! and collisions as events (docs/MODEL.md §5).

use super::event_kind::EventKind;
use crate::swarm::neighbours::{ALL_PAIRS_MAX, NeighbourGrid, min_separation};
use glam::DVec2;

/// Running separation record of a run.
#[derive(Debug, Clone)]
pub struct Separation {
    collide_distance: f64,
    near_miss_distance: f64,
    colliding: Vec<(usize, usize)>,
    colliding_next: Vec<(usize, usize)>,
    near: Vec<(usize, usize)>,
    near_next: Vec<(usize, usize)>,
    grid: NeighbourGrid,
    pairs: Vec<(usize, usize, f64)>,
    /// Smallest UAV–UAV distance seen, m (∞ with one UAV).
    pub min: f64,
    /// Smallest UAV–UAV distance after the last step, m (∞ with one UAV).
    pub now: f64,
    /// UAV–UAV collision events.
    pub collisions: u64,
}

impl Separation {
    /// A record that calls pairs closer than `collide_distance` a collision
    /// and closer than `near_miss_distance` a near miss.
    pub fn new(collide_distance: f64, near_miss_distance: f64) -> Self {
        Self {
            collide_distance,
            near_miss_distance,
            colliding: Vec::new(),
            colliding_next: Vec::new(),
            near: Vec::new(),
            near_next: Vec::new(),
            grid: NeighbourGrid::default(),
            pairs: Vec::new(),
            min: f64::INFINITY,
            now: f64::INFINITY,
            collisions: 0,
        }
    }

    /// Forgets UAV `slot` (lost): the other pairs keep their records, renumbered.
    pub fn remove_slot(&mut self, slot: usize) {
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

    /// Checks the swarm's positions after a step; appends new near misses
    /// and collisions to `events`.
    ///
    /// Up to [`ALL_PAIRS_MAX`] UAVs every pair is checked; above, the pairs
    /// within the near-miss distance come from a `NeighbourGrid` and the
    /// separation from its exact search, in the same order and with the same
    /// values as the double loop.
    ///
    /// `candidates`, above [`ALL_PAIRS_MAX`] UAVs, are pairs `(a, b)`,
    /// `a < b`, ascending, that include every pair within the distance given
    /// with them (a Verlet list of the collision field): when that covers the
    /// near-miss and collision distances they take the grid's place, with the
    /// same pairs in the same order.
    pub fn observe(
        &mut self,
        positions: &[DVec2],
        alts: &[f64],
        candidates: Option<(&[(u32, u32)], f64)>,
        events: &mut Vec<EventKind>,
    ) {
        let d3 = !alts.is_empty();
        let lift = |a: usize, b: usize| {
            if d3 {
                crate::swarm::fields::lift2(alts, a, b)
            } else {
                0.0
            }
        };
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
                    let mut d2 = positions[a].distance_squared(positions[b]);
                    if d3 {
                        d2 += lift(a, b);
                    }
                    min_d2 = min_d2.min(d2);
                    if d2 <= reach * reach {
                        self.pairs.push((a, b, d2));
                    }
                }
            }
            min_d2.sqrt()
        } else {
            // The closest pair of the list, when it is within the distance
            // the list covers: then no pair outside it is closer (2D; in 3D
            // the widening search below stays horizontal, as it was).
            let mut listed = f64::INFINITY;
            if let Some((list, within)) = candidates.filter(|&(_, within)| reach <= within) {
                let r2 = reach * reach;
                self.pairs.clear();
                let mut closest = f64::INFINITY;
                self.pairs.extend(list.iter().filter_map(|&(a, b)| {
                    let (a, b) = (a as usize, b as usize);
                    let mut d2 = positions[a].distance_squared(positions[b]);
                    if d3 {
                        d2 += lift(a, b);
                    }
                    closest = closest.min(d2);
                    (d2 <= r2).then_some((a, b, d2))
                }));
                if !d3 && closest <= within * within {
                    listed = closest;
                }
            } else {
                self.grid.rebuild(positions, reach);
                self.grid.pairs_within(positions, reach, &mut self.pairs);
                if d3 {
                    let r2 = reach * reach;
                    for p in &mut self.pairs {
                        p.2 += lift(p.0, p.1);
                    }
                    self.pairs.retain(|p| p.2 <= r2);
                }
            }
            let near = self.pairs.iter().map(|p| p.2).fold(f64::INFINITY, f64::min);
            if near.is_finite() {
                near.sqrt()
            } else if listed.is_finite() {
                listed.sqrt()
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
        self.now = separation;
        self.min = self.min.min(self.now);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_closest_pair_comes_from_the_list_only_within_the_distance_it_covers() {
        // 100 UAVs on a line 40 m apart, one pair 31.5 m apart: no pair within
        // the 10 m of a near miss, the closest within the list's 35 m.
        let mut positions: Vec<DVec2> =
            (0..100).map(|i| DVec2::new(40.0 * i as f64, 0.0)).collect();
        positions[51].x = positions[50].x + 31.5;
        let (mut grid, mut all) = (NeighbourGrid::default(), Vec::new());
        grid.rebuild(&positions, 35.0);
        grid.pairs_within(&positions, 35.0, &mut all);
        let list: Vec<(u32, u32)> = all.iter().map(|&(a, b, _)| (a as u32, b as u32)).collect();
        assert_eq!(list, [(50, 51)]);
        let exact = min_separation(&mut NeighbourGrid::default(), &positions, 20.0);
        let mut events = Vec::new();
        let mut s = Separation::new(2.0, 10.0);
        s.observe(&positions, &[], Some((&list, 35.0)), &mut events);
        assert_eq!(s.now.to_bits(), exact.to_bits());
        assert!((s.now - 31.5).abs() < 1e-9);
        // A list that misses the closest pair, claiming less than it: the
        // widening search still finds the 31.5 m (not the list's 40 m).
        let short = [(10u32, 11u32)];
        s.observe(&positions, &[], Some((&short, 30.0)), &mut events);
        assert_eq!(s.now.to_bits(), exact.to_bits());
        assert!(events.is_empty());
    }
}
