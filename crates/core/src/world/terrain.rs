//! Terrain (docs/MODEL.md §9, *beyond* the article): an elevation over the
//! ROI on a regular grid of posts, bilinear between them, and the exact line
//! of sight over it.
//!
//! Between four posts the surface is bilinear, so along a straight segment
//! inside one cell its height is a quadratic in the segment's parameter. The
//! line of sight walks the cells the segment crosses (in plan) and, in each,
//! compares the segment's height with the surface's at the ends of the piece
//! and at the quadratic's extremum: exact, with no sampling step to miss a
//! crest between samples.

use glam::{DVec2, DVec3};

/// An elevation grid: `nx × ny` posts `spacing` m apart, the first at
/// `origin`, row-major from the south-west. Outside the posts the edge
/// posts' heights continue (a clamp).
#[derive(Debug, Clone, PartialEq)]
pub struct Terrain {
    origin: DVec2,
    spacing: f64,
    nx: usize,
    ny: usize,
    heights: Vec<f64>,
}

/// Why a grid of posts cannot be a [`Terrain`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TerrainError {
    /// Fewer than 2 × 2 posts, or a count that does not match the heights.
    #[error(
        "{nx} × {ny} posts with {len} heights: a terrain needs at least 2 × 2 posts, one height each"
    )]
    Shape {
        /// Posts along x.
        nx: usize,
        /// Posts along y.
        ny: usize,
        /// Heights given.
        len: usize,
    },
    /// The post spacing is not a positive, finite number.
    #[error("the post spacing must be a positive number of metres, got {0}")]
    Spacing(f64),
    /// A height is not finite.
    #[error("the height of post ({i}, {j}) is {h}: every height must be a finite number")]
    Height {
        /// Column (from the west).
        i: usize,
        /// Row (from the south).
        j: usize,
        /// The height.
        h: f64,
    },
}

impl Terrain {
    /// The terrain of `heights` (m, row-major from the south-west) on
    /// `nx × ny` posts `spacing` m apart from `origin`.
    pub fn new(
        origin: DVec2,
        spacing: f64,
        nx: usize,
        ny: usize,
        heights: Vec<f64>,
    ) -> Result<Self, TerrainError> {
        if nx < 2 || ny < 2 || nx.checked_mul(ny) != Some(heights.len()) {
            return Err(TerrainError::Shape {
                nx,
                ny,
                len: heights.len(),
            });
        }
        if !(spacing.is_finite() && spacing > 0.0) {
            return Err(TerrainError::Spacing(spacing));
        }
        if let Some(k) = heights.iter().position(|h| !h.is_finite()) {
            return Err(TerrainError::Height {
                i: k % nx,
                j: k / nx,
                h: heights[k],
            });
        }
        Ok(Self {
            origin,
            spacing,
            nx,
            ny,
            heights,
        })
    }

    /// The south-west post.
    pub fn origin(&self) -> DVec2 {
        self.origin
    }
    /// The distance between neighbouring posts, m.
    pub fn spacing(&self) -> f64 {
        self.spacing
    }
    /// Posts along x and along y.
    pub fn posts(&self) -> (usize, usize) {
        (self.nx, self.ny)
    }
    /// The north-east post.
    pub fn far_corner(&self) -> DVec2 {
        self.origin + self.spacing * DVec2::new((self.nx - 1) as f64, (self.ny - 1) as f64)
    }
    /// The lowest post, m.
    pub fn min_height(&self) -> f64 {
        self.heights.iter().copied().fold(f64::INFINITY, f64::min)
    }
    /// The highest post, m.
    pub fn max_height(&self) -> f64 {
        self.heights
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }
    /// The highest ground over the rectangle `[lo, hi]`: the highest post of
    /// the cells of posts it meets (their bilinear ground is at most that;
    /// past the posts, the edge's).
    pub fn max_over(&self, lo: DVec2, hi: DVec2) -> f64 {
        let (i0, j0, _, _) = self.locate(lo);
        let (i1, j1, _, _) = self.locate(hi);
        let mut most = f64::NEG_INFINITY;
        for j in j0..=j1 + 1 {
            for i in i0..=i1 + 1 {
                most = most.max(self.post(i, j));
            }
        }
        most
    }

    /// The height of post `(i, j)`.
    pub fn post(&self, i: usize, j: usize) -> f64 {
        self.heights[j * self.nx + i]
    }

    /// The cell holding `p` (clamped into the grid) and `p`'s fractions
    /// across it.
    fn locate(&self, p: DVec2) -> (usize, usize, f64, f64) {
        let g = (p - self.origin) / self.spacing;
        let cell = |v: f64, n: usize| -> (usize, f64) {
            let v = v.clamp(0.0, (n - 1) as f64);
            let i = (v.floor() as usize).min(n - 2);
            (i, v - i as f64)
        };
        let (i, u) = cell(g.x, self.nx);
        let (j, v) = cell(g.y, self.ny);
        (i, j, u, v)
    }

    /// The ground's height at `p`, m: bilinear between the four posts
    /// around it.
    pub fn height_at(&self, p: DVec2) -> f64 {
        let (i, j, u, v) = self.locate(p);
        let [a, b, c, d] = self.corners(i, j);
        a * (1.0 - u) * (1.0 - v) + b * u * (1.0 - v) + c * (1.0 - u) * v + d * u * v
    }

    /// Cell `(i, j)`'s posts: south-west, south-east, north-west, north-east.
    fn corners(&self, i: usize, j: usize) -> [f64; 4] {
        [
            self.post(i, j),
            self.post(i + 1, j),
            self.post(i, j + 1),
            self.post(i + 1, j + 1),
        ]
    }

    /// Whether the straight segment from `a` to `b` stays strictly above the
    /// ground (`z` up, m): the line of sight between them is clear of the
    /// terrain. Exact over the bilinear surface (see the module's doc).
    pub fn clear(&self, a: DVec3, b: DVec3) -> bool {
        self.min_clearance(a, b) > 0.0
    }

    /// The least height of the segment from `a` to `b` above the ground
    /// under it, m (negative where it passes below the surface).
    pub fn min_clearance(&self, a: DVec3, b: DVec3) -> f64 {
        let (pa, pb) = (a.truncate(), b.truncate());
        let mut least = f64::INFINITY;
        for (t0, t1) in self.pieces(pa, pb) {
            least = least.min(self.piece_clearance(a, b, t0, t1));
        }
        least
    }

    /// The parameters `[t0, t1]` of the segment `pa → pb` (in plan) that lie
    /// in one cell each, in order: cut where it crosses a grid line.
    fn pieces(&self, pa: DVec2, pb: DVec2) -> Vec<(f64, f64)> {
        let mut cuts = vec![0.0, 1.0];
        let d = pb - pa;
        for (from, step, along, n) in [
            (pa.x, d.x, self.origin.x, self.nx),
            (pa.y, d.y, self.origin.y, self.ny),
        ] {
            if step == 0.0 {
                continue;
            }
            // Every grid line, the edges too: past them the clamp holds the
            // edge's heights, a kink the quadratic of one piece cannot follow.
            for k in 0..n {
                let t = (along + k as f64 * self.spacing - from) / step;
                if t > 0.0 && t < 1.0 {
                    cuts.push(t);
                }
            }
        }
        cuts.sort_by(f64::total_cmp);
        cuts.windows(2)
            .filter(|w| w[1] > w[0])
            .map(|w| (w[0], w[1]))
            .collect()
    }

    /// The least clearance of the piece `[t0, t1]` of `a → b`, which lies in
    /// one cell: the height above ground is a quadratic in t there.
    fn piece_clearance(&self, a: DVec3, b: DVec3, t0: f64, t1: f64) -> f64 {
        let at = |t: f64| a + (b - a) * t;
        let gap = |t: f64| {
            let p = at(t);
            p.z - self.height_at(p.truncate())
        };
        let mut least = gap(t0).min(gap(t1));
        // The quadratic through three points of the piece; its extremum.
        let tm = 0.5 * (t0 + t1);
        let (g0, gm, g1) = (gap(t0), gap(tm), gap(t1));
        let h = 0.5 * (t1 - t0);
        let curvature = g0 - 2.0 * gm + g1;
        if curvature > 0.0 {
            let s = h * (g0 - g1) / (2.0 * curvature);
            let t = (tm + s).clamp(t0, t1);
            least = least.min(gap(t));
        }
        least
    }
}

#[cfg(test)]
mod tests;
