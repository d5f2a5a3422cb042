//! The highest surface within reach (docs/MODEL.md §9b.2): for every cell
//! of a coarse grid, the highest ground or low roof within `reach` m of any
//! point of the cell (a square about it, so never less). What the vertical
//! field pulls over: a UAV that may turn anywhere within its look-ahead
//! climbs before any ground it could meet, not into it.

use super::roofs::Roofs;
use crate::world::Terrain;
use glam::DVec2;

/// Cells of the grid along the reach: finer is closer to the disk, coarser
/// cheaper to build.
const CELLS_PER_REACH: f64 = 8.0;

/// The most cells the grid has along a side.
const MAX_SIDE: usize = 1024;

/// A post and its eight neighbours, in posts.
const NEIGHBOURS: [(f64, f64); 9] = [
    (-1.0, -1.0),
    (0.0, -1.0),
    (1.0, -1.0),
    (-1.0, 0.0),
    (0.0, 0.0),
    (1.0, 0.0),
    (-1.0, 1.0),
    (0.0, 1.0),
    (1.0, 1.0),
];

/// The highest surface within reach, on a coarse grid over the terrain.
#[derive(Debug, Clone)]
pub(super) struct Reach {
    origin: DVec2,
    cell: f64,
    nx: usize,
    ny: usize,
    highest: Vec<f64>,
}

impl Reach {
    /// The grid over `terrain` (and `roofs`) for a reach of `reach` m.
    pub(super) fn new(terrain: &Terrain, roofs: &Roofs, reach: f64) -> Self {
        let origin = terrain.origin();
        let size = terrain.far_corner() - origin;
        let cell = (reach / CELLS_PER_REACH)
            .max(terrain.spacing())
            .max(size.max_element() / MAX_SIDE as f64)
            .max(1.0);
        let nx = (size.x / cell).floor() as usize + 1;
        let ny = (size.y / cell).floor() as usize + 1;
        // Each cell's own highest surface: its posts (the bilinear ground
        // lies between them) and the roofs sampled at the roofs' cells.
        let mut own = vec![f64::NEG_INFINITY; nx * ny];
        let (px, py) = terrain.posts();
        let at = |p: DVec2| {
            let g = (p - origin) / cell;
            let i = (g.x.max(0.0) as usize).min(nx - 1);
            let j = (g.y.max(0.0) as usize).min(ny - 1);
            j * nx + i
        };
        for j in 0..py {
            for i in 0..px {
                let p = origin + terrain.spacing() * DVec2::new(i as f64, j as f64);
                let h = terrain.post(i, j);
                // The ground of the four cells of posts about a post is at
                // most their posts' highest: each post counts for the
                // coarse cells of its eight neighbours and its own.
                for (di, dj) in NEIGHBOURS {
                    let q = p + terrain.spacing() * DVec2::new(di, dj);
                    let k = at(q);
                    own[k] = own[k].max(h);
                }
            }
        }
        roofs.each(|p, top| {
            let k = at(p);
            own[k] = own[k].max(top);
        });
        // The maximum over the cells within reach: rows, then columns.
        let k = (reach / cell).ceil() as usize + 1;
        let rows = max_filter(&own, nx, ny, k, 1, nx);
        let highest = max_filter(&rows, ny, nx, k, nx, 1);
        Self {
            origin,
            cell,
            nx,
            ny,
            highest,
        }
    }

    /// The highest surface within reach of `p`.
    #[inline]
    pub(super) fn at(&self, p: DVec2) -> f64 {
        let g = (p - self.origin) / self.cell;
        let i = (g.x.max(0.0) as usize).min(self.nx - 1);
        let j = (g.y.max(0.0) as usize).min(self.ny - 1);
        self.highest[j * self.nx + i]
    }
}

/// The running maximum over `±k` along one axis of a grid: `n` cells along
/// it (stride `along`), `m` lines (stride `across`).
fn max_filter(v: &[f64], n: usize, m: usize, k: usize, along: usize, across: usize) -> Vec<f64> {
    let mut out = vec![f64::NEG_INFINITY; v.len()];
    for line in 0..m {
        let base = line * across;
        for i in 0..n {
            let (a, b) = (i.saturating_sub(k), (i + k).min(n - 1));
            out[base + i * along] = (a..=b)
                .map(|c| v[base + c * along])
                .fold(f64::NEG_INFINITY, f64::max);
        }
    }
    out
}
