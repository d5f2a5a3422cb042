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

/// The cells whose centre lies within a disk: for rows `j0..j0 + spans.len()`,
/// the inclusive column range `spans[k]` (empty when `lo > hi`).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct DiskSpans {
    /// First row.
    pub j0: i64,
    /// Column range of each row from `j0` on.
    pub spans: Vec<(i64, i64)>,
}

impl DiskSpans {
    /// Recomputes the spans of the disk of radius `rc` about `p` on a grid of
    /// `nx × ny` cells of side `cell` (cell centres at `(i + ½) cell`), in place.
    pub fn compute(&mut self, p: DVec2, rc: f64, cell: f64, nx: usize, ny: usize) {
        self.spans.clear();
        let inv = 1.0 / cell;
        let j0 = ceil_i64((p.y - rc) * inv - 0.5).max(0);
        let j1 = floor_i64((p.y + rc) * inv - 0.5).min(ny as i64 - 1);
        self.j0 = j0;
        let rc2 = rc * rc;
        for j in j0..=j1 {
            let dy = (j as f64 + 0.5) * cell - p.y;
            let half2 = rc2 - dy * dy;
            if half2 < 0.0 {
                self.spans.push((1, 0));
                continue;
            }
            let half = half2.sqrt();
            let i0 = ceil_i64((p.x - half) * inv - 0.5).max(0);
            let i1 = floor_i64((p.x + half) * inv - 0.5).min(nx as i64 - 1);
            self.spans.push((i0, i1));
        }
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

    /// Calls `f(row, i)` for every cell of `self` not in `other`.
    #[inline]
    pub fn for_each_not_in(&self, other: &DiskSpans, mut f: impl FnMut(i64, i64)) {
        for j in self.rows() {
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
