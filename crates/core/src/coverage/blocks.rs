//! The age map in `k × k` blocks (the Python environments' observation):
//! each block the mean age of its surveyable cells, in one pass over rows
//! of contiguous cells.

use super::{BLOCKED, CoverageGrid};
use crate::world::Region;
use glam::DVec2;

impl CoverageGrid {
    /// The mean age (s) of the surveyable cells of each of `k × k` blocks,
    /// row-major from y = 0 (cell `(i, j)` lies in block `(i·k / nx, j·k / ny)`);
    /// 0 for a block with none.
    pub fn block_ages(&self, k: usize, dt: f64) -> Vec<f64> {
        self.block_stats(k, dt).0
    }

    /// [`block_ages`](Self::block_ages) and, beside them, the fraction of
    /// each block's surveyable cells never seen yet (0 for a block with
    /// none; where it is 1 the block's age is the run's time, the age a cell
    /// seen at t = 0 would have), in one pass over the grid.
    pub fn block_stats(&self, k: usize, dt: f64) -> (Vec<f64>, Vec<f64>) {
        let k = k.max(1);
        let (nx, ny) = (self.nx, self.ny);
        // Block b's columns: those with i·k / nx = b.
        let edge = |b: usize, n: usize| (b * n).div_ceil(k);
        let mut sum = vec![0_u64; k * k];
        let mut count = vec![0_u64; k * k];
        let mut unseen = vec![0_u64; k * k];
        let now = u64::from(self.last_step);
        for j in 0..ny {
            let row = &self.cells[j * nx..(j + 1) * nx];
            let bj = j * k / ny;
            for bi in 0..k {
                let (a, b) = (edge(bi, nx).min(nx), edge(bi + 1, nx).min(nx));
                let (mut s, mut c, mut u) = (0_u64, 0_u64, 0_u64);
                for cell in &row[a..b] {
                    if cell.last_seen != BLOCKED {
                        c += 1;
                        if cell.inside == 0 {
                            s += now.saturating_sub(u64::from(cell.last_seen));
                            // Never seen: no stamp yet, and in no disk now.
                            u += u64::from(cell.last_seen == 0);
                        }
                    }
                }
                sum[bj * k + bi] += s;
                count[bj * k + bi] += c;
                unseen[bj * k + bi] += u;
            }
        }
        let per = |v: &[u64], scale: f64| -> Vec<f64> {
            v.iter()
                .zip(&count)
                .map(|(&x, &c)| {
                    if c > 0 {
                        x as f64 * scale / c as f64
                    } else {
                        0.0
                    }
                })
                .collect()
        };
        (per(&sum, dt), per(&unseen, 1.0))
    }

    /// The coverage (fraction of surveyable cells ever seen) and the mean age
    /// (s) of the cells whose centres lie in `region` (0 and 0 with none).
    pub fn region_stats(&self, region: &Region, dt: f64) -> (f64, f64) {
        let (mut seen, mut n, mut age) = (0u64, 0u64, 0u64);
        for (idx, _) in region_cells(region, self.cell, self.nx, self.ny) {
            if let Some(a) = self.age_steps(idx) {
                n += 1;
                age += u64::from(a);
                seen += u64::from(self.was_seen(idx));
            }
        }
        if n == 0 {
            return (0.0, 0.0);
        }
        (seen as f64 / n as f64, age as f64 * dt / n as f64)
    }
}

/// The cells of an `nx × ny` grid of side `cell` whose centres lie in
/// `region`: each cell's index (row-major from y = 0) and centre, row by
/// row; only the rows and columns that can hold such a centre are visited.
pub fn region_cells(
    region: &Region,
    cell: f64,
    nx: usize,
    ny: usize,
) -> impl Iterator<Item = (usize, DVec2)> + '_ {
    let span = |from: f64, len: f64, count: usize| {
        let lo = ((from / cell).floor().max(0.0) as usize).min(count);
        let hi = (((from + len) / cell).ceil().max(0.0) as usize).min(count);
        lo..hi
    };
    let cols = span(region.origin.x, region.roi.width, nx);
    let rows = span(region.origin.y, region.roi.height, ny);
    rows.flat_map(move |j| cols.clone().map(move |i| (i, j)))
        .map(move |(i, j)| {
            let c = DVec2::new((i as f64 + 0.5) * cell, (j as f64 + 0.5) * cell);
            (j * nx + i, c)
        })
        .filter(move |(_, c)| region.contains(*c))
}
