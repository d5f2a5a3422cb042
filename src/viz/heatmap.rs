//! The coverage and age heatmaps: RGBA images of the grid, averaged over
//! square blocks of cells when the grid is larger than [`MAX_SIDE`] a side.

use super::colors;
use surveil_core::scenario::Scenario;
use surveil_core::sim::GridSnapshot;

/// Longest side of a heatmap image, pixels.
pub const MAX_SIDE: usize = 256;

/// Cells per heatmap pixel for `sc`'s grid: 1, or enough that the image's
/// longer side is at most [`MAX_SIDE`].
pub fn block(sc: &Scenario) -> usize {
    let cells = (sc.world().roi.width.max(sc.world().roi.height) / sc.world().cell).ceil() as usize;
    cells.div_ceil(MAX_SIDE).max(1)
}

/// `g` averaged over blocks of `k` × `k` cells: a block's age is the mean of
/// its surveyable cells' (NaN if it has none) and it counts as seen when at
/// least half of them were.
pub fn downsample(g: &GridSnapshot, k: usize) -> GridSnapshot {
    let (nx, ny) = (g.nx.div_ceil(k), g.ny.div_ceil(k));
    let mut ages = vec![f32::NAN; nx * ny];
    let mut seen = vec![false; nx * ny];
    for by in 0..ny {
        for bx in 0..nx {
            let (mut sum, mut cells, mut seen_cells) = (0.0f32, 0u32, 0u32);
            for j in by * k..((by + 1) * k).min(g.ny) {
                for i in bx * k..((bx + 1) * k).min(g.nx) {
                    let idx = j * g.nx + i;
                    if !g.ages[idx].is_nan() {
                        sum += g.ages[idx];
                        cells += 1;
                        seen_cells += u32::from(g.seen[idx]);
                    }
                }
            }
            if cells > 0 {
                ages[by * nx + bx] = sum / cells as f32;
                seen[by * nx + bx] = 2 * seen_cells >= cells;
            }
        }
    }
    GridSnapshot {
        nx,
        ny,
        cell: g.cell * k as f64,
        ages,
        seen,
    }
}

/// The age image and the coverage image (unseen cells tinted, the rest
/// transparent) of `g`, RGBA row by row; `age_full` is the age drawn darkest.
pub fn images(g: &GridSnapshot, age_full: f32) -> (Vec<u8>, Vec<u8>) {
    let mut age = Vec::with_capacity(g.ages.len() * 4);
    let mut cov = Vec::with_capacity(g.ages.len() * 4);
    for (a, seen) in g.ages.iter().zip(&g.seen) {
        age.extend_from_slice(&colors::age(*a, age_full));
        let c = if *seen || a.is_nan() {
            [0, 0, 0, 0]
        } else {
            colors::UNSEEN
        };
        cov.extend_from_slice(&c);
    }
    (age, cov)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_average_their_surveyable_cells() {
        let nan = f32::NAN;
        // 3 × 2 cells, blocks of 2: the right column is a block of its own.
        let g = GridSnapshot {
            nx: 3,
            ny: 2,
            cell: 10.0,
            ages: vec![1.0, 3.0, nan, 5.0, nan, nan],
            seen: vec![true, false, false, true, false, false],
        };
        let d = downsample(&g, 2);
        assert_eq!((d.nx, d.ny, d.cell), (2, 1, 20.0));
        assert_eq!(
            d.ages[0], 3.0,
            "mean of 1, 3 and 5; the blocked cell left out"
        );
        assert!(d.seen[0], "two of three seen");
        assert!(d.ages[1].is_nan() && !d.seen[1], "wholly blocked");
    }
}
