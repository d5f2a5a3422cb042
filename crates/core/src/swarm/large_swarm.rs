//! The swarm fields of large swarms (above [`ALL_PAIRS_MAX`] UAVs): the
//! collision field from a Verlet list of close pairs, the formation field over
//! the neighbour grid. Both call the pair terms of [`super::fields`].

use super::dynamics::Split;
use super::fields::{FieldParams, Forces, capped, collision_pair, formation_pair};
use super::group_cells::GroupCells;
#[cfg(doc)]
use super::neighbours::ALL_PAIRS_MAX;
use super::neighbours::NeighbourGrid;
use glam::DVec2;

/// Every pair of UAVs within R_safe plus a skin, built from one set of
/// positions and used for the steps the skin covers: a UAV flies at most
/// `v_max · h` in a step (every RK4 stage included), so a pair within R_safe
/// at any stage of the next `steps` steps was within `R_safe + 2 steps v_max h`
/// when the list was built.
#[derive(Debug, Clone, Default)]
pub struct PairList {
    /// `(a, b)` with `a < b`, ascending: the all-pairs loop's order.
    pairs: Vec<(u32, u32)>,
    /// How many UAVs the list was built for.
    uavs: usize,
    /// The safe radius it was built for.
    radius: f64,
    /// Steps the list stays valid for, and steps it has served.
    valid: u64,
    used: u64,
    /// Each chunk's pairs of a rebuild.
    scratch: Vec<Vec<(usize, usize, f64)>>,
    /// For a split stage ([`pair_terms`], [`gather_collisions`]): whether
    /// `from`/`into` describe the pairs now, and each pair's collision term.
    by_uav: Option<ByUav>,
    terms: Vec<DVec2>,
}

/// Each UAV's pairs, for gathering its collision field alone: the pairs
/// `(u, b)` are `from[u]..from[u + 1]` (the list is sorted), the pairs
/// `(a, u)` the indices `into[into_at[u]..into_at[u + 1]]`, ascending.
#[derive(Debug, Clone, Default)]
struct ByUav {
    from: Vec<u32>,
    into_at: Vec<u32>,
    into: Vec<u32>,
}

impl ByUav {
    fn new(pairs: &[(u32, u32)], n: usize) -> Self {
        let (mut from, mut into_at) = (vec![0u32; n + 1], vec![0u32; n + 1]);
        for &(a, b) in pairs {
            from[a as usize + 1] += 1;
            into_at[b as usize + 1] += 1;
        }
        for u in 0..n {
            from[u + 1] += from[u];
            into_at[u + 1] += into_at[u];
        }
        let mut next = into_at.clone();
        let mut into = vec![0u32; pairs.len()];
        for (k, &(_, b)) in pairs.iter().enumerate() {
            into[next[b as usize] as usize] = k as u32;
            next[b as usize] += 1;
        }
        Self {
            from,
            into_at,
            into,
        }
    }
}

impl PairList {
    /// Makes the list valid for the step starting at `positions` (rebuilding it
    /// over `grid`, built on those positions, when it is older than its
    /// skin allows, was built for another swarm, or was invalidated), and counts the step.
    /// `valid_steps` steps of at most `per_step` metres each follow a rebuild.
    #[cfg(test)]
    pub fn prepare(
        &mut self,
        grid: &NeighbourGrid,
        positions: &[DVec2],
        safe_radius: f64,
        per_step: f64,
        valid_steps: u64,
    ) {
        let reach = (safe_radius, per_step, valid_steps);
        self.prepare_split(grid, positions, reach, Split::serial());
    }

    /// [`prepare`](Self::prepare) (`reach`: the safe radius, the metres of a
    /// step, the steps a list serves) with a rebuild's search cut into
    /// `split`'s chunks of first UAVs: the same list.
    pub fn prepare_split(
        &mut self,
        grid: &NeighbourGrid,
        positions: &[DVec2],
        (safe_radius, per_step, valid_steps): (f64, f64, u64),
        split: Split<'_>,
    ) {
        if self.used >= self.valid || self.uavs != positions.len() {
            let skin = 2.0 * per_step * valid_steps as f64;
            // A margin far above rounding: no pair is lost to the last bit.
            let reach = (safe_radius + skin) * (1.0 + 1e-9);
            let n = positions.len();
            let parts = split.parts.clamp(1, n.max(1));
            self.scratch.resize_with(parts, Vec::new);
            let len = n.div_ceil(parts).max(1);
            let mut jobs: Vec<_> = self
                .scratch
                .iter_mut()
                .enumerate()
                .map(|(k, out)| {
                    move || {
                        out.clear();
                        let from = (k * len).min(n)..((k + 1) * len).min(n);
                        grid.pairs_from(positions, reach, from, out);
                    }
                })
                .collect();
            crate::coverage::run_each(split.run, &mut jobs);
            self.pairs.clear();
            self.pairs.extend(
                self.scratch
                    .iter()
                    .flatten()
                    .map(|&(a, b, _)| (a as u32, b as u32)),
            );
            self.uavs = positions.len();
            self.radius = safe_radius;
            self.valid = valid_steps.max(1);
            self.used = 0;
            self.by_uav = None;
        }
        self.used += 1;
    }

    /// Forgets the list (the UAVs' slots changed): the next step rebuilds it.
    pub fn invalidate(&mut self) {
        self.uavs = usize::MAX;
        self.by_uav = None;
    }

    /// The pairs, `(a, b)` with `a < b`, ascending, and the distance `r`
    /// they cover, when the list was built for `uavs` UAVs and not
    /// invalidated since: through the end of the step it was last prepared
    /// for, every pair within `r` is among them.
    pub fn covering(&self, uavs: usize) -> Option<(&[(u32, u32)], f64)> {
        (self.uavs == uavs).then_some((&self.pairs, self.radius))
    }

    #[cfg(test)]
    /// The pairs in the list.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }
}

/// The collision field of every UAV at `positions` from the pairs of `list`
/// (valid for them): docs/MODEL.md §3's sum over the UAVs within R_safe, in the
/// order of the all-pairs loop, capped. Writes `out[i].collision`.
pub fn collision_from_pairs(
    positions: &[DVec2],
    list: &PairList,
    alts: &[f64],
    params: &FieldParams,
    out: &mut [Forces],
) {
    for f in out.iter_mut() {
        f.collision = DVec2::ZERO;
    }
    let r_safe2 = params.safe_radius_m * params.safe_radius_m;
    for &(a, b) in &list.pairs {
        let (a, b) = (a as usize, b as usize);
        if let Some(c) = pair_term(positions, alts, a, b, r_safe2, params) {
            out[a].collision += c;
            out[b].collision -= c;
        }
    }
    for f in out.iter_mut() {
        f.collision = capped(f.collision, params.collision_cap);
    }
}

/// The collision term of the pair `(a, b)` on `a` (its opposite on `b`),
/// when they are within R_safe (`r_safe2` = R_safe²); in 3D (`alts` not
/// empty) the distance counts the heights.
#[inline(always)]
fn pair_term(
    positions: &[DVec2],
    alts: &[f64],
    a: usize,
    b: usize,
    r_safe2: f64,
    params: &FieldParams,
) -> Option<DVec2> {
    let (pa, pb) = (positions[a], positions[b]);
    let d2 = pa.distance_squared(pb) + super::fields::lift2(alts, a, b);
    (d2 < r_safe2 && d2 > 1e-18).then(|| collision_pair(pa - pb, d2, params))
}

/// [`collision_from_pairs`] cut in two, for a stage split between threads:
/// first every pair's term, in `parts` chunks of pairs handed to `run`
/// (this), then each UAV's sum of its own pairs' terms, in the same order
/// ([`gather_collisions`], over any chunks of UAVs): the same bits.
pub fn pair_terms(
    positions: &[DVec2],
    list: &mut PairList,
    alts: &[f64],
    params: &FieldParams,
    parts: usize,
    run: &dyn Fn(&mut [crate::coverage::Task<'_>]),
) {
    if list.by_uav.is_none() {
        list.by_uav = Some(ByUav::new(&list.pairs, list.uavs.min(positions.len())));
    }
    let r_safe2 = params.safe_radius_m * params.safe_radius_m;
    list.terms.resize(list.pairs.len(), DVec2::ZERO);
    let len = list.pairs.len().div_ceil(parts.max(1)).max(1);
    let mut jobs: Vec<_> = list
        .terms
        .chunks_mut(len)
        .zip(list.pairs.chunks(len))
        .map(|(terms, pairs)| {
            move || {
                for (t, &(a, b)) in terms.iter_mut().zip(pairs) {
                    // Zero: not within R_safe (a term within it never is).
                    *t = pair_term(positions, alts, a as usize, b as usize, r_safe2, params)
                        .unwrap_or(DVec2::ZERO);
                }
            }
        })
        .collect();
    crate::coverage::run_each(run, &mut jobs);
}

/// The collision field of UAVs `first..first + out.len()` from the terms
/// [`pair_terms`] left in `list`: each UAV's pairs in the list's order
/// (those where it is second, then those where it is first), capped, as
/// [`collision_from_pairs`] sums them. Writes `out[i].collision`.
pub fn gather_collisions(list: &PairList, params: &FieldParams, first: usize, out: &mut [Forces]) {
    let Some(by) = &list.by_uav else {
        return;
    };
    let terms = &list.terms;
    for (o, f) in out.iter_mut().enumerate() {
        let u = first + o;
        let mut c = DVec2::ZERO;
        for &k in &by.into[by.into_at[u] as usize..by.into_at[u + 1] as usize] {
            let t = terms[k as usize];
            if t != DVec2::ZERO {
                c -= t;
            }
        }
        for t in &terms[by.from[u] as usize..by.from[u + 1] as usize] {
            if *t != DVec2::ZERO {
                c += *t;
            }
        }
        f.collision = capped(c, params.collision_cap);
    }
}

/// The formation field of the UAVs `i` in `first..first + out.len()` with
/// `due(i)`, from `grid` built over `positions`; the others keep theirs.
///
/// docs/MODEL.md §3's sum taken over the `m_i` UAVs within `formation_range` of
/// UAV i and divided by `m_i` instead of N − 1: a local cohesion, equal to the
/// all-pairs field when the range spans the swarm. Each UAV's sum runs over
/// its neighbours in the grid's fixed order, so the result does not depend on
/// how the UAVs are split between threads.
pub fn formation_near(
    positions: &[DVec2],
    params: &FieldParams,
    grid: &NeighbourGrid,
    first: usize,
    out: &mut [Forces],
    due: impl Fn(usize) -> bool,
) {
    formation_near_within(positions, params, grid, first, out, due, |_, _| true);
}

/// [`formation_near`] over the UAVs `j` with `same(i, j)` only (UAV `i`'s
/// group, docs/MODEL.md §4c).
pub fn formation_near_within(
    positions: &[DVec2],
    params: &FieldParams,
    grid: &NeighbourGrid,
    first: usize,
    out: &mut [Forces],
    due: impl Fn(usize) -> bool,
    same: impl Fn(usize, usize) -> bool,
) {
    let range = params.formation_range();
    let runs = |_: usize, pi: DVec2, f: &mut dyn FnMut(&[u32], &[DVec2])| {
        grid.for_each_run(pi, range, |items, near| f(items, near));
    };
    formation_over_runs(positions, params, first, out, due, same, runs);
}

/// [`formation_near_within`] for a swarm in groups, same-group pairs only,
/// walking each group's UAVs alone (`cells`, built over `grid`): the same
/// pairs in the same order, so the same bits, without the other groups'.
#[allow(clippy::too_many_arguments)]
pub fn formation_near_grouped(
    positions: &[DVec2],
    params: &FieldParams,
    grid: &NeighbourGrid,
    cells: &GroupCells,
    group_of: &[usize],
    first: usize,
    out: &mut [Forces],
    due: impl Fn(usize) -> bool,
) {
    let range = params.formation_range();
    let runs = |i: usize, pi: DVec2, f: &mut dyn FnMut(&[u32], &[DVec2])| {
        cells.for_each_run(grid, group_of[i], pi, range, |items, near| f(items, near));
    };
    formation_over_runs(positions, params, first, out, due, |_, _| true, runs);
}

/// The formation field of each due UAV `i` of `out` (slot `first` on), from
/// the UAVs `j` with `same(i, j)` within the formation range among those
/// `runs(i, p_i, f)` hands to `f`, run by run, divided by their number.
fn formation_over_runs(
    positions: &[DVec2],
    params: &FieldParams,
    first: usize,
    out: &mut [Forces],
    due: impl Fn(usize) -> bool,
    same: impl Fn(usize, usize) -> bool,
    runs: impl Fn(usize, DVec2, &mut dyn FnMut(&[u32], &[DVec2])),
) {
    let r_f2 = params.formation_from2();
    let range2 = params.formation_range() * params.formation_range();
    for (offset, f) in out.iter_mut().enumerate() {
        let i = first + offset;
        if !due(i) {
            continue;
        }
        let pi = positions[i];
        let mut formation = DVec2::ZERO;
        // Counts UAV i itself (d = 0), taken off below.
        let mut m = 0u32;
        runs(i, pi, &mut |items, near| {
            for (&j, &pj) in items.iter().zip(near) {
                let d2 = pi.distance_squared(pj);
                if d2 <= range2 && same(i, j as usize) {
                    m += 1;
                    if d2 > r_f2 {
                        formation += formation_pair(pj - pi, d2, params);
                    }
                }
            }
        });
        let m = m.saturating_sub(1);
        f.formation = if m > 0 {
            formation / f64::from(m)
        } else {
            DVec2::ZERO
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::swarm::fields::swarm_fields;

    #[test]
    fn the_grouped_walk_gives_the_filtered_walks_bits() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let k = crate::scenario::profile::reconstruction().fields;
        let pos: Vec<DVec2> = (0..400)
            .map(|_| DVec2::new(rng.random_range(0.0..4000.0), rng.random_range(0.0..4000.0)))
            .collect();
        let group_of: Vec<usize> = (0..400).map(|i| (i * 7 + i / 13) % 9).collect();
        let mut grid = NeighbourGrid::default();
        grid.rebuild(&pos, k.safe_radius_m);
        let mut cells = GroupCells::default();
        cells.rebuild(&grid, &pos, &group_of, 9);
        let (mut a, mut b) = (vec![Forces::default(); 400], vec![Forces::default(); 400]);
        formation_near_within(
            &pos,
            &k,
            &grid,
            0,
            &mut a,
            |_| true,
            |i, j| group_of[i] == group_of[j],
        );
        formation_near_grouped(&pos, &k, &grid, &cells, &group_of, 0, &mut b, |_| true);
        assert_eq!(a, b);
        assert!(a.iter().filter(|f| f.formation != DVec2::ZERO).count() > 300);
    }

    fn close(a: DVec2, b: DVec2) -> bool {
        (a - b).length() <= 1e-9 * (1.0 + b.length())
    }

    #[test]
    fn grouped_near_formation_equals_the_grouped_all_pairs_sum() {
        use crate::swarm::fields::swarm_fields_grouped;
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let k = FieldParams {
            formation_range_m: Some(1.0e5),
            ..crate::scenario::profile::reconstruction().fields
        };
        let pos: Vec<DVec2> = (0..200)
            .map(|_| DVec2::new(rng.random_range(0.0..3000.0), rng.random_range(0.0..3000.0)))
            .collect();
        let group: Vec<usize> = (0..pos.len()).map(|i| (i * 7) % 3).collect();
        let sizes: Vec<usize> = (0..3)
            .map(|g| group.iter().filter(|&&x| x == g).count())
            .collect();
        let mut exact = vec![Forces::default(); pos.len()];
        swarm_fields_grouped(&pos, &group, &sizes, &k, &mut exact);
        let mut grid = NeighbourGrid::default();
        grid.rebuild(&pos, k.safe_radius_m);
        let mut near = vec![Forces::default(); pos.len()];
        formation_near_within(
            &pos,
            &k,
            &grid,
            0,
            &mut near,
            |_| true,
            |i, j| group[i] == group[j],
        );
        for (i, (a, b)) in near.iter().zip(&exact).enumerate() {
            assert!(
                close(a.formation, b.formation),
                "UAV {i}: {:?} vs {:?}",
                a.formation,
                b.formation
            );
        }
        // And the groups' sums differ from the whole swarm's.
        let mut whole = vec![Forces::default(); pos.len()];
        swarm_fields(&pos, &k, &mut whole);
        assert!(!close(whole[0].formation, exact[0].formation));
    }

    #[test]
    fn near_fields_equal_all_pairs_when_the_range_spans_the_swarm() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let k = FieldParams {
            formation_range_m: Some(1.0e5),
            ..crate::scenario::profile::reconstruction().fields
        };
        let pos: Vec<DVec2> = (0..300)
            .map(|_| DVec2::new(rng.random_range(0.0..3000.0), rng.random_range(0.0..3000.0)))
            .collect();
        let mut exact = vec![Forces::default(); pos.len()];
        swarm_fields(&pos, &k, &mut exact);
        let mut grid = NeighbourGrid::default();
        grid.rebuild(&pos, k.safe_radius_m);
        let mut list = PairList::default();
        list.prepare(&grid, &pos, k.safe_radius_m, 1.4, 5);
        let mut near = vec![Forces::default(); pos.len()];
        collision_from_pairs(&pos, &list, &[], &k, &mut near);
        let (a, b) = near.split_at_mut(120);
        formation_near(&pos, &k, &grid, 0, a, |_| true);
        formation_near(&pos, &k, &grid, 120, b, |_| true);
        for (e, n) in exact.iter().zip(&near) {
            // The collision sum runs in the all-pairs order: the same bits.
            assert_eq!(e.collision, n.collision);
            assert!(close(n.formation, e.formation));
        }
        // Only the due UAVs' formation fields change.
        let mut only = vec![Forces::default(); pos.len()];
        formation_near(&pos, &k, &grid, 0, &mut only, |i| i % 2 == 0);
        for (i, (e, n)) in exact.iter().zip(&only).enumerate() {
            if i % 2 == 0 {
                assert!(close(n.formation, e.formation));
            } else {
                assert_eq!(n.formation, DVec2::ZERO);
            }
        }
        // A short range: only neighbours within it pull, divided by their number.
        let k = FieldParams {
            formation_range_m: Some(600.0),
            ..crate::scenario::profile::reconstruction().fields
        };
        let pos = [DVec2::ZERO, DVec2::new(500.0, 0.0), DVec2::new(-700.0, 0.0)];
        let mut out = vec![Forces::default(); 3];
        grid.rebuild(&pos, k.safe_radius_m);
        formation_near(&pos, &k, &grid, 0, &mut out, |_| true);
        assert!(close(out[0].formation, DVec2::new(0.4, 0.0)));
        assert_eq!(out[2].formation, DVec2::ZERO);
    }

    #[test]
    fn the_split_list_and_sums_give_the_one_loops_bits() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let k = FieldParams::default();
        // 500 UAVs in 800 m: many pairs within R_safe.
        let pos: Vec<DVec2> = (0..500)
            .map(|_| DVec2::new(rng.random_range(0.0..800.0), rng.random_range(0.0..800.0)))
            .collect();
        let mut grid = NeighbourGrid::default();
        grid.rebuild(&pos, k.safe_radius_m);
        let (mut one, mut split) = (PairList::default(), PairList::default());
        one.prepare(&grid, &pos, k.safe_radius_m, 1.4, 5);
        // Seven chunks of first UAVs, run in reverse: the same list.
        let reversed = |jobs: &mut [crate::coverage::Task<'_>]| {
            jobs.iter_mut().rev().for_each(|job| job());
        };
        let cut = |parts| Split {
            parts,
            run: &reversed,
        };
        split.prepare_split(&grid, &pos, (k.safe_radius_m, 1.4, 5), cut(7));
        assert_eq!(one.pairs, split.pairs);
        let mut scattered = vec![Forces::default(); pos.len()];
        collision_from_pairs(&pos, &one, &[], &k, &mut scattered);
        let pushed = scattered
            .iter()
            .filter(|f| f.collision != DVec2::ZERO)
            .count();
        assert!(pushed > 100, "{pushed}");
        // The terms in five chunks, the sums in three uneven ones.
        pair_terms(&pos, &mut split, &[], &k, 5, &reversed);
        let mut gathered = vec![Forces::default(); pos.len()];
        let (a, rest) = gathered.split_at_mut(13);
        let (b, c) = rest.split_at_mut(300);
        gather_collisions(&split, &k, 313, c);
        gather_collisions(&split, &k, 0, a);
        gather_collisions(&split, &k, 13, b);
        for (s, g) in scattered.iter().zip(&gathered) {
            assert_eq!(
                s.collision.to_array().map(f64::to_bits),
                g.collision.to_array().map(f64::to_bits)
            );
        }
    }

    #[test]
    fn the_pair_list_holds_every_close_pair_for_the_steps_its_skin_covers() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let k = FieldParams::default();
        let (per_step, steps) = (1.4, 5);
        let mut pos: Vec<DVec2> = (0..400)
            .map(|_| DVec2::new(rng.random_range(0.0..2000.0), rng.random_range(0.0..2000.0)))
            .collect();
        let mut grid = NeighbourGrid::default();
        grid.rebuild(&pos, k.safe_radius_m);
        let mut list = PairList::default();
        list.prepare(&grid, &pos, k.safe_radius_m, per_step, steps);
        let built = list.len();
        // Every UAV flies the longest step in its own direction, five times:
        // the list still gives the exact collision field.
        let heading: Vec<DVec2> = (0..pos.len())
            .map(|_| DVec2::from_angle(rng.random_range(0.0..std::f64::consts::TAU)))
            .collect();
        for step in 1..steps {
            for (p, d) in pos.iter_mut().zip(&heading) {
                *p += *d * per_step;
            }
            list.prepare(&grid, &pos, k.safe_radius_m, per_step, steps);
            assert_eq!(
                (list.len(), list.used),
                (built, step + 1),
                "rebuilt within its skin"
            );
            let mut exact = vec![Forces::default(); pos.len()];
            swarm_fields(&pos, &k, &mut exact);
            let mut near = vec![Forces::default(); pos.len()];
            collision_from_pairs(&pos, &list, &[], &k, &mut near);
            for (e, n) in exact.iter().zip(&near) {
                assert_eq!(e.collision, n.collision, "step {step}");
            }
        }
        // The sixth step rebuilds it; so does a change of slots.
        grid.rebuild(&pos, k.safe_radius_m);
        list.prepare(&grid, &pos, k.safe_radius_m, per_step, steps);
        assert_eq!(list.used, 1);
        list.prepare(&grid, &pos, k.safe_radius_m, per_step, steps);
        list.invalidate();
        list.prepare(&grid, &pos, k.safe_radius_m, per_step, steps);
        assert_eq!(list.used, 1);
    }
}
