//! The age map in `k × k` blocks (the Python environments' observation):
//! each block the mean age of its surveyable cells, in one pass over rows
//! of contiguous cells.

use super::{BLOCKED, CoverageGrid};

impl CoverageGrid {
    /// The mean age (s) of the surveyable cells of each of `k × k` blocks,
    /// row-major from y = 0 (cell `(i, j)` lies in block `(i·k / nx, j·k / ny)`);
    /// 0 for a block with none.
    pub fn block_ages(&self, k: usize, dt: f64) -> Vec<f64> {
        let k = k.max(1);
        let (nx, ny) = (self.nx, self.ny);
        // Block b's columns: those with i·k / nx = b.
        let edge = |b: usize, n: usize| (b * n).div_ceil(k);
        let mut sum = vec![0_u64; k * k];
        let mut count = vec![0_u64; k * k];
        let now = u64::from(self.last_step);
        for j in 0..ny {
            let row = &self.cells[j * nx..(j + 1) * nx];
            let bj = j * k / ny;
            for bi in 0..k {
                let (a, b) = (edge(bi, nx).min(nx), edge(bi + 1, nx).min(nx));
                let (mut s, mut c) = (0_u64, 0_u64);
                for cell in &row[a..b] {
                    if cell.last_seen != BLOCKED {
                        c += 1;
                        if cell.inside == 0 {
                            s += now.saturating_sub(u64::from(cell.last_seen));
                        }
                    }
                }
                sum[bj * k + bi] += s;
                count[bj * k + bi] += c;
            }
        }
        sum.iter()
            .zip(&count)
            .map(|(&s, &c)| if c > 0 { s as f64 * dt / c as f64 } else { 0.0 })
            .collect()
    }
}
