//! The cells a disk covers, as one column span per grid row.

use glam::DVec2;

/// `⌈x⌉` for |x| < 2⁶³ without a libm call (baseline x86-64 has no SSE4.1 `roundsd`).
#[inline]
fn ceil_i64(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) < x { t + 1 } else { t }
}

/// `⌊x⌋` for |x| < 2⁶³.
#[inline]
fn floor_i64(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) > x { t - 1 } else { t }
}

/// One disk on one grid: its rows, and the formula of a row's span.
struct Geometry {
    p: DVec2,
    rc2: f64,
    cell: f64,
    inv: f64,
    last: i64,
    j0: i64,
    j1: i64,
}

impl Geometry {
    #[inline]
    fn new(p: DVec2, rc: f64, cell: f64, nx: usize, ny: usize) -> Self {
        let inv = 1.0 / cell;
        Self {
            p,
            rc2: rc * rc,
            cell,
            inv,
            last: nx as i64 - 1,
            j0: ceil_i64((p.y - rc) * inv - 0.5).max(0),
            j1: floor_i64((p.y + rc) * inv - 0.5).min(ny as i64 - 1),
        }
    }

    /// The inclusive column range of row `j` whose cell centres lie within the disk.
    #[inline]
    fn span(&self, j: i64) -> (i64, i64) {
        let dy = (j as f64 + 0.5) * self.cell - self.p.y;
        let half2 = self.rc2 - dy * dy;
        if half2 < 0.0 {
            return (1, 0);
        }
        let half = half2.sqrt();
        let i0 = ceil_i64((self.p.x - half) * self.inv - 0.5).max(0);
        let i1 = floor_i64((self.p.x + half) * self.inv - 0.5).min(self.last);
        (i0, i1)
    }
}

/// The cells whose centre lies within a disk: for rows `j0..j0 + spans.len()`,
/// the inclusive column range `spans[k]` (empty when `lo > hi`).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct DiskSpans {
    /// First row.
    pub j0: i64,
    /// Column range of each row from `j0` on.
    pub spans: Vec<(i64, i64)>,
    /// The rows whose span [`advance`](Self::advance) changed.
    changed: Vec<i64>,
}

impl DiskSpans {
    #[cfg(test)]
    /// Recomputes the spans of the disk of radius `rc` about `p` on a grid of
    /// `nx × ny` cells of side `cell` (cell centres at `(i + ½) cell`), in place.
    pub fn compute(&mut self, p: DVec2, rc: f64, cell: f64, nx: usize, ny: usize) {
        self.spans.clear();
        let g = Geometry::new(p, rc, cell, nx, ny);
        self.j0 = g.j0;
        for j in g.j0..=g.j1 {
            self.spans.push(g.span(j));
        }
    }

    /// The same spans as [`compute`](Self::compute) gives, found from `prev`
    /// (the same disk at its previous position) where that decides them: a
    /// row keeps its span when its end cells are clearly inside the disk and
    /// their outer neighbours clearly outside (squared distances beyond a
    /// margin of 10⁻⁶ Rc², far above the rounding of either formula), which
    /// needs no square root. Rows it does not decide take `compute`'s formula.
    /// Returns how many rows kept their span that way; [`changed`](Self::changed)
    /// lists the rows whose cells differ from `prev`'s.
    pub fn advance(
        &mut self,
        prev: &DiskSpans,
        p: DVec2,
        rc: f64,
        cell: f64,
        nx: usize,
        ny: usize,
    ) -> usize {
        self.spans.clear();
        let g = Geometry::new(p, rc, cell, nx, ny);
        self.j0 = g.j0;
        let margin = 1e-6 * g.rc2;
        let last = nx as i64 - 1;
        let mut dy = (g.j0 as f64 + 0.5) * cell - p.y;
        let mut kept = 0;
        self.changed.clear();
        self.changed.extend(
            prev.rows()
                .filter(|&j| (j < g.j0 || j > g.j1) && !is_empty(prev.row(j))),
        );
        let rows = (g.j1 - g.j0 + 1).max(0) as usize;
        self.spans.resize(rows, (1, 0));
        // Row j of `prev` is its span k = j − prev.j0 (empty outside).
        let offset = g.j0 - prev.j0;
        for (k, span) in self.spans.iter_mut().enumerate() {
            let j = g.j0 + k as i64;
            let (a, b) = usize::try_from(offset + k as i64)
                .ok()
                .and_then(|k| prev.spans.get(k).copied())
                .unwrap_or((1, 0));
            // Squared half-chord of the row: the end cells are inside when
            // their dx² is below it, their outer neighbours outside above it.
            // The tests are and-ed without branches: most rows keep.
            let half2 = g.rc2 - dy * dy;
            let (inside, outside) = (half2 - margin, half2 + margin);
            let xa = (a as f64 + 0.5) * cell - p.x;
            let xb = (b as f64 + 0.5) * cell - p.x;
            let (xl, xr) = (xa - cell, xb + cell);
            let keep = (a <= b)
                & (xa * xa <= inside)
                & (xb * xb <= inside)
                & ((a == 0) | (xl * xl >= outside))
                & ((b == last) | (xr * xr >= outside));
            *span = if keep { (a, b) } else { g.span(j) };
            if !keep && *span != (a, b) && !(is_empty(*span) && a > b) {
                self.changed.push(j);
            }
            kept += usize::from(keep);
            dy += cell;
        }
        kept
    }

    /// No cells at all, after `prev`: every row of `prev` changed.
    pub fn vacate(&mut self, prev: &DiskSpans) {
        self.spans.clear();
        self.changed.clear();
        self.changed
            .extend(prev.rows().filter(|&j| !is_empty(prev.row(j))));
    }

    /// The rows the last [`advance`](Self::advance) or [`vacate`](Self::vacate) changed.
    pub fn changed(&self) -> &[i64] {
        &self.changed
    }

    /// The span of row `j` (empty outside the disk's rows).
    #[inline]
    pub fn row(&self, j: i64) -> (i64, i64) {
        let k = j - self.j0;
        if k < 0 {
            return (1, 0);
        }
        self.spans.get(k as usize).copied().unwrap_or((1, 0))
    }

    /// Rows covered, as a range (possibly empty).
    pub fn rows(&self) -> std::ops::Range<i64> {
        self.j0..self.j0 + self.spans.len() as i64
    }

    #[cfg(test)]
    /// Calls `f(row, i)` for every cell of `self` not in `other`.
    pub fn for_each_not_in(&self, other: &DiskSpans, f: impl FnMut(i64, i64)) {
        self.for_each_in_rows_not_in(other, self.rows(), f);
    }

    /// Calls `f(row, i)` for every cell of `self` not in `other`, in the given rows only.
    #[inline]
    pub fn for_each_in_rows_not_in(
        &self,
        other: &DiskSpans,
        rows: impl IntoIterator<Item = i64>,
        mut f: impl FnMut(i64, i64),
    ) {
        for j in rows {
            let (a, b) = self.row(j);
            if a > b {
                continue;
            }
            let (c, d) = other.row(j);
            if c > d || d < a || c > b {
                (a..=b).for_each(|i| f(j, i));
            } else {
                (a..c).for_each(|i| f(j, i));
                (d + 1..=b).for_each(|i| f(j, i));
            }
        }
    }
}

/// Whether a span holds no cell.
#[inline]
fn is_empty((a, b): (i64, i64)) -> bool {
    a > b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spans_hold_exactly_the_cells_within_the_radius() {
        let mut s = DiskSpans::default();
        let p = DVec2::new(503.3, 497.1);
        s.compute(p, 70.0, 10.0, 100, 100);
        let mut n = 0;
        for j in 0..100i64 {
            for i in 0..100i64 {
                let c = DVec2::new((i as f64 + 0.5) * 10.0, (j as f64 + 0.5) * 10.0);
                let (a, b) = s.row(j);
                assert_eq!(c.distance(p) <= 70.0, a <= i && i <= b, "cell ({i}, {j})");
                n += usize::from(c.distance(p) <= 70.0);
            }
        }
        assert!(n > 140);
    }

    #[test]
    fn advancing_gives_the_spans_of_the_formula() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let (mut prev, mut next, mut fresh) = Default::default();
        let (mut p, mut kept) = (DVec2::new(300.0, 400.0), 0usize);
        for step in 0..20_000 {
            // Mostly small moves, some jumps, some off the grid's edges, and
            // a few onto a cell boundary exactly (the formula's ties).
            p += DVec2::new(rng.random_range(-1.5..1.5), rng.random_range(-1.5..1.5));
            if step % 997 == 0 {
                p = DVec2::new(
                    rng.random_range(-80.0..1080.0),
                    rng.random_range(-80.0..1080.0),
                );
            }
            if step % 101 == 0 {
                p = (p / 10.0).round() * 10.0 + DVec2::new(5.0, 0.0);
            }
            let rc = if step < 10_000 { 70.0 } else { 100.0 };
            kept += DiskSpans::advance(&mut next, &prev, p, rc, 10.0, 100, 100);
            DiskSpans::compute(&mut fresh, p, rc, 10.0, 100, 100);
            assert_eq!(
                (next.j0, &next.spans),
                (fresh.j0, &fresh.spans),
                "step {step} at {p}"
            );
            // The changed rows are exactly those whose cells differ.
            let lo = prev.j0.min(next.j0);
            let hi = (prev.j0 + prev.spans.len() as i64).max(next.j0 + next.spans.len() as i64);
            let differ = |j: i64| {
                let (a, b) = (prev.row(j), next.row(j));
                a != b && !(a.0 > a.1 && b.0 > b.1)
            };
            let mut changed = next.changed().to_vec();
            changed.sort_unstable();
            assert_eq!(changed, (lo..hi).filter(|&j| differ(j)).collect::<Vec<_>>());
            std::mem::swap(&mut prev, &mut next);
        }
        // Most rows are decided without the formula (about 13 of 15 per step).
        assert!(kept > 20_000 * 10, "{kept}");
    }

    #[test]
    fn difference_lists_cells_left_behind() {
        let (mut a, mut b) = (DiskSpans::default(), DiskSpans::default());
        a.compute(DVec2::new(500.0, 500.0), 30.0, 10.0, 100, 100);
        b.compute(DVec2::new(512.0, 500.0), 30.0, 10.0, 100, 100);
        let mut left = Vec::new();
        a.for_each_not_in(&b, |j, i| left.push((i, j)));
        assert!(!left.is_empty());
        for (i, j) in left {
            let (c, d) = b.row(j);
            assert!(i < c || i > d);
            let (e, f) = a.row(j);
            assert!(e <= i && i <= f);
        }
    }
}
