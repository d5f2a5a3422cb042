//! A swarm in groups sorted by group, then by its [`NeighbourGrid`] cell,
//! then by index: the same-group UAVs of a grid query, visited in exactly
//! the order the grid itself visits them (cells row by row, ascending index
//! within a cell), without walking the other groups' UAVs.

use super::neighbours::NeighbourGrid;
use glam::DVec2;

/// Each group's UAVs in the grid's cell order.
#[derive(Debug, Clone, Default)]
pub struct GroupCells {
    /// `starts[g]..starts[g + 1]` indexes the arrays below for group `g`.
    starts: Vec<u32>,
    cells: Vec<u32>,
    items: Vec<u32>,
    sorted: Vec<DVec2>,
    fill: Vec<u32>,
}

impl GroupCells {
    /// Sorts the UAVs at `positions` (group `group_of[i]` of `groups`) by the
    /// cells `grid` was just built with.
    pub fn rebuild(
        &mut self,
        grid: &NeighbourGrid,
        positions: &[DVec2],
        group_of: &[usize],
        groups: usize,
    ) {
        let n = positions.len();
        self.starts.clear();
        self.starts.resize(groups + 1, 0);
        for &g in group_of {
            self.starts[g + 1] += 1;
        }
        for g in 0..groups {
            self.starts[g + 1] += self.starts[g];
        }
        self.fill.clear();
        self.fill.extend_from_slice(&self.starts[..groups]);
        self.items.clear();
        self.items.resize(n, 0);
        // Ascending index within each group (a stable counting sort) ...
        for (i, &g) in group_of.iter().enumerate() {
            let slot = &mut self.fill[g];
            self.items[*slot as usize] = i as u32;
            *slot += 1;
        }
        // ... then by cell, which keeps the index order within a cell.
        let cell = grid.cells();
        for g in 0..groups {
            let (a, b) = (self.starts[g] as usize, self.starts[g + 1] as usize);
            self.items[a..b].sort_by_key(|&i| cell[i as usize]);
        }
        self.cells.clear();
        self.cells
            .extend(self.items.iter().map(|&i| cell[i as usize]));
        self.sorted.clear();
        self.sorted
            .extend(self.items.iter().map(|&i| positions[i as usize]));
    }

    /// Calls `f(items, positions)` for each run of cells `grid` visits about
    /// `p` for `r`, with group `g`'s UAVs in it only, in the grid's order.
    #[inline]
    pub fn for_each_run(
        &self,
        grid: &NeighbourGrid,
        g: usize,
        p: DVec2,
        r: f64,
        mut f: impl FnMut(&[u32], &[DVec2]),
    ) {
        let (Some((lo, hi, nx)), Some(&a), Some(&b)) =
            (grid.runs(p, r), self.starts.get(g), self.starts.get(g + 1))
        else {
            return;
        };
        let (a, b) = (a as usize, b as usize);
        let cells = &self.cells[a..b];
        for cy in lo.1..=hi.1 {
            let (c0, c1) = ((cy * nx + lo.0) as u32, (cy * nx + hi.0) as u32);
            let s = cells.partition_point(|&c| c < c0);
            let e = s + cells[s..].partition_point(|&c| c <= c1);
            if e > s {
                f(&self.items[a + s..a + e], &self.sorted[a + s..a + e]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn a_groups_runs_are_the_grids_runs_filtered_in_the_same_order() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let pos: Vec<DVec2> = (0..500)
            .map(|_| DVec2::new(rng.random_range(0.0..3000.0), rng.random_range(0.0..2000.0)))
            .collect();
        let group_of: Vec<usize> = (0..500).map(|_| rng.random_range(0..7)).collect();
        let mut grid = NeighbourGrid::default();
        grid.rebuild(&pos, 150.0);
        let mut gc = GroupCells::default();
        gc.rebuild(&grid, &pos, &group_of, 7);
        for k in 0..60 {
            let (p, g) = (pos[k * 7], group_of[k * 7]);
            let mut want = Vec::new();
            grid.for_each_run(p, 400.0, |items, near| {
                for (&j, &q) in items.iter().zip(near) {
                    if group_of[j as usize] == g {
                        want.push((j, q));
                    }
                }
            });
            let mut got = Vec::new();
            gc.for_each_run(&grid, g, p, 400.0, |items, near| {
                got.extend(items.iter().copied().zip(near.iter().copied()));
            });
            assert_eq!(got, want);
            assert!(!want.is_empty());
        }
    }
}
