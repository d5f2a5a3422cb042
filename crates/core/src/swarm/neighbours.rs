//! A uniform grid over the swarm (a dense spatial hash) for finding every UAV
//! within a radius of another in time linear in the swarm's size.
//!
//! The grid is rebuilt from scratch for each set of positions (a counting sort
//! of the UAV indices into cells), so it holds no state between queries that
//! could drift. Within a cell the indices stay ascending, and cells are visited
//! in a fixed order, so every query's order depends only on the positions.

use glam::DVec2;

/// Up to this many UAVs the swarm's pair terms (collision and formation
/// fields, the safety monitor) loop over every pair, as docs/MODEL.md §3 writes
/// them; above it they go through a `NeighbourGrid`.
pub const ALL_PAIRS_MAX: usize = 64;

/// The cells a query visits: the lowest and highest (column, row), and the
/// grid's columns.
pub(crate) type Runs = ((usize, usize), (usize, usize), usize);

/// The swarm's positions sorted into square cells.
#[derive(Debug, Clone, Default)]
pub struct NeighbourGrid {
    cell: f64,
    origin: DVec2,
    nx: usize,
    ny: usize,
    /// `starts[c]..starts[c + 1]` indexes `items` for cell `c`.
    starts: Vec<u32>,
    items: Vec<u32>,
    /// `positions[items[k]]`: the positions in cell order, read contiguously.
    sorted: Vec<DVec2>,
    cell_of: Vec<u32>,
}

impl NeighbourGrid {
    /// Sorts `positions` into cells of side at least `cell` (m). The side grows
    /// when the swarm is spread so widely that the grid would have more than
    /// about four cells per UAV, which bounds its memory.
    pub fn rebuild(&mut self, positions: &[DVec2], cell: f64) {
        let n = positions.len();
        let (lo, hi) = positions.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), &p| (lo.min(p), hi.max(p)),
        );
        let (lo, hi) = if n == 0 || !lo.is_finite() || !hi.is_finite() {
            (DVec2::ZERO, DVec2::ZERO)
        } else {
            (lo, hi)
        };
        let span = hi - lo;
        let max_cells = (4 * n + 16) as f64;
        let mut side = cell.max(1e-6);
        if (span.x / side + 1.0) * (span.y / side + 1.0) > max_cells {
            side = side.max((span.x * span.y / max_cells).sqrt()).max(
                // long thin swarms: one axis alone may need the cells to grow
                span.x.max(span.y) / max_cells,
            );
        }
        self.cell = side;
        self.origin = lo;
        self.nx = (span.x / side) as usize + 1;
        self.ny = (span.y / side) as usize + 1;
        let cells = self.nx * self.ny;
        self.starts.clear();
        self.starts.resize(cells + 1, 0);
        self.cell_of.clear();
        for &p in positions {
            let c = self.cell_index(p);
            self.cell_of.push(c as u32);
            self.starts[c + 1] += 1;
        }
        for c in 0..cells {
            self.starts[c + 1] += self.starts[c];
        }
        self.items.clear();
        self.items.resize(n, 0);
        self.sorted.clear();
        self.sorted.resize(n, DVec2::ZERO);
        let mut fill: Vec<u32> = self.starts[..cells].to_vec();
        for (i, &c) in self.cell_of.iter().enumerate() {
            let slot = &mut fill[c as usize];
            self.items[*slot as usize] = i as u32;
            self.sorted[*slot as usize] = positions[i];
            *slot += 1;
        }
    }

    /// The cell of each UAV the grid was built from (row-major index).
    pub(crate) fn cells(&self) -> &[u32] {
        &self.cell_of
    }

    /// The cells [`for_each_run`](Self::for_each_run) visits about `p` for
    /// `r`: per row `cy` of `lo.1..=hi.1`, the cells `cy·nx + lo.0 ..= cy·nx
    /// + hi.0`; and `nx`. `None` for an empty grid.
    pub(crate) fn runs(&self, p: DVec2, r: f64) -> Option<Runs> {
        (self.nx > 0).then(|| {
            (
                self.coords(p - DVec2::splat(r)),
                self.coords(p + DVec2::splat(r)),
                self.nx,
            )
        })
    }

    #[inline]
    fn coords(&self, p: DVec2) -> (usize, usize) {
        let q = (p - self.origin) / self.cell;
        let cx = (q.x.max(0.0) as usize).min(self.nx - 1);
        let cy = (q.y.max(0.0) as usize).min(self.ny - 1);
        (cx, cy)
    }

    #[inline]
    fn cell_index(&self, p: DVec2) -> usize {
        let (cx, cy) = self.coords(p);
        cy * self.nx + cx
    }

    /// Calls `f(j, p_j, d²)` for every UAV `j` the grid was built from with
    /// `|p − p_j| ≤ r`, row by row of cells and in ascending index within a cell.
    #[inline]
    pub fn for_each_near(&self, p: DVec2, r: f64, mut f: impl FnMut(usize, DVec2, f64)) {
        let r2 = r * r;
        self.for_each_run(p, r, |items, near| {
            for (&j, &q) in items.iter().zip(near) {
                let d2 = p.distance_squared(q);
                if d2 <= r2 {
                    f(j as usize, q, d2);
                }
            }
        });
    }

    /// Calls `f(items, positions)` for each run of cells that may hold UAVs
    /// within `r` of `p` (one run per row of cells): the UAV indices and their
    /// positions, contiguous, for loops that test the distance themselves.
    #[inline]
    pub fn for_each_run(&self, p: DVec2, r: f64, mut f: impl FnMut(&[u32], &[DVec2])) {
        if self.nx == 0 {
            return;
        }
        let lo = self.coords(p - DVec2::splat(r));
        let hi = self.coords(p + DVec2::splat(r));
        for cy in lo.1..=hi.1 {
            let row = cy * self.nx;
            let (a, b) = (
                self.starts[row + lo.0] as usize,
                self.starts[row + hi.0 + 1] as usize,
            );
            f(&self.items[a..b], &self.sorted[a..b]);
        }
    }

    /// Every pair `(a, b)` with `a < b` and `|p_a − p_b| ≤ r`, in ascending
    /// order of `(a, b)`: the order of the brute-force double loop.
    pub fn pairs_within(&self, positions: &[DVec2], r: f64, out: &mut Vec<(usize, usize, f64)>) {
        out.clear();
        self.pairs_from(positions, r, 0..positions.len(), out);
    }

    /// The pairs of [`pairs_within`](Self::pairs_within) whose first UAV is
    /// in `from`, in the same order, appended to `out`.
    pub fn pairs_from(
        &self,
        positions: &[DVec2],
        r: f64,
        from: std::ops::Range<usize>,
        out: &mut Vec<(usize, usize, f64)>,
    ) {
        let mut row = Vec::new();
        for (a, &pa) in positions.iter().enumerate().take(from.end).skip(from.start) {
            row.clear();
            self.for_each_near(pa, r, |b, _, d2| {
                if b > a {
                    row.push((a, b, d2));
                }
            });
            row.sort_unstable_by_key(|&(_, b, _)| b);
            out.extend_from_slice(&row);
        }
    }
}

/// The smallest distance between two of `positions` (∞ with fewer than two),
/// exactly: pairs within `r` by the grid, doubling `r` until one is found
/// (at most 2⁶⁴ times `r`: positions that are not finite give ∞, never a loop).
pub fn min_separation(grid: &mut NeighbourGrid, positions: &[DVec2], mut r: f64) -> f64 {
    if positions.len() < 2 {
        return f64::INFINITY;
    }
    for _ in 0..64 {
        grid.rebuild(positions, r);
        let mut best = f64::INFINITY;
        for (a, &pa) in positions.iter().enumerate() {
            grid.for_each_near(pa, r, |b, _, d2| {
                if b != a && d2 < best {
                    best = d2;
                }
            });
        }
        if best.is_finite() {
            return best.sqrt();
        }
        r *= 2.0;
    }
    f64::INFINITY
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn brute(positions: &[DVec2], r: f64) -> Vec<(usize, usize, f64)> {
        let mut out = Vec::new();
        for a in 0..positions.len() {
            for b in a + 1..positions.len() {
                let d2 = positions[a].distance_squared(positions[b]);
                if d2 <= r * r {
                    out.push((a, b, d2));
                }
            }
        }
        out
    }

    fn swarm(rng: &mut ChaCha8Rng, n: usize, w: f64, clustered: bool) -> Vec<DVec2> {
        (0..n)
            .map(|_| {
                let p = DVec2::new(rng.random_range(0.0..w), rng.random_range(0.0..w));
                if clustered && rng.random_bool(0.5) {
                    p * 0.01 // a dense knot in one corner
                } else {
                    p
                }
            })
            .collect()
    }

    #[test]
    fn grid_pairs_equal_brute_force_pairs_on_random_swarms() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let mut grid = NeighbourGrid::default();
        let mut got = Vec::new();
        for trial in 0..60 {
            let n = rng.random_range(0..400);
            let w = [100.0, 2000.0, 1.0e5][trial % 3];
            let pos = swarm(&mut rng, n, w, trial % 2 == 0);
            for (cell, r) in [(150.0, 150.0), (150.0, 620.0), (40.0, 75.0), (1.0e4, 10.0)] {
                grid.rebuild(&pos, cell);
                grid.pairs_within(&pos, r, &mut got);
                assert_eq!(
                    got,
                    brute(&pos, r),
                    "trial {trial}, n {n}, cell {cell}, r {r}"
                );
            }
        }
    }

    #[test]
    fn min_separation_is_exact_however_sparse() {
        let mut rng = ChaCha8Rng::seed_from_u64(8);
        let mut grid = NeighbourGrid::default();
        for trial in 0..40 {
            let n = rng.random_range(2..200);
            let pos = swarm(&mut rng, n, [50.0, 1.0e4, 1.0e6][trial % 3], false);
            let exact = brute(&pos, f64::INFINITY)
                .iter()
                .map(|p| p.2)
                .fold(f64::INFINITY, f64::min)
                .sqrt();
            assert_eq!(min_separation(&mut grid, &pos, 150.0), exact);
        }
        assert_eq!(min_separation(&mut grid, &[DVec2::ONE], 1.0), f64::INFINITY);
    }
}
