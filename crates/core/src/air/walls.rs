//! The ground too high to fly over (docs/MODEL.md §9b.2): every cell of
//! posts with a post above the ceiling less the floor is a wall, and the
//! cells are merged into rectangles (runs along each row, then runs of equal
//! rows). Outside every wall the bilinear ground is at most that height (a
//! cell's heights are convex combinations of its posts), so a UAV there can
//! keep its floor under the ceiling. A wall at the edge of the posts goes
//! on past it, as the ground does.

use crate::world::{Obstacle, PolygonError, Terrain};

/// How far a wall at the terrain's edge reaches past it, m.
pub const BEYOND_M: f64 = 10_000.0;

/// The walls of `terrain` where it rises above `limit` m, named `ground-K`.
pub(super) fn above(terrain: &Terrain, limit: f64) -> Result<Vec<Obstacle>, PolygonError> {
    let (nx, ny) = terrain.posts();
    let (o, s) = (terrain.origin(), terrain.spacing());
    let high = |i: usize, j: usize| {
        [(i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1)]
            .iter()
            .any(|&(a, b)| terrain.post(a, b) > limit)
    };
    // Runs (i0, i1) of each row of cells.
    let runs: Vec<Vec<(usize, usize)>> = (0..ny - 1)
        .map(|j| {
            let mut out = Vec::new();
            let mut i = 0;
            while i < nx - 1 {
                if high(i, j) {
                    let start = i;
                    while i < nx - 1 && high(i, j) {
                        i += 1;
                    }
                    out.push((start, i));
                } else {
                    i += 1;
                }
            }
            out
        })
        .collect();
    // Merge a run with the same run in the rows above it.
    let mut open: Vec<((usize, usize), usize)> = Vec::new();
    let mut rects = Vec::new();
    for (j, row) in runs.iter().enumerate() {
        let mut next = Vec::new();
        for &(run, from) in &open {
            if row.contains(&run) {
                next.push((run, from));
            } else {
                rects.push((run, from, j));
            }
        }
        for &run in row {
            if !open.iter().any(|&(r, _)| r == run) {
                next.push((run, j));
            }
        }
        open = next;
    }
    rects.extend(open.into_iter().map(|(run, from)| (run, from, ny - 1)));
    rects.sort_by_key(|&((i0, _), j0, _)| (j0, i0));
    rects
        .iter()
        .enumerate()
        .map(|(k, &((i0, i1), j0, j1))| {
            // Past the posts the edge heights go on (the terrain's clamp):
            // a wall at the edge goes on too, as far as anyone flies.
            let out = |at_edge: bool| if at_edge { BEYOND_M } else { 0.0 };
            let (x0, x1) = (
                o.x + i0 as f64 * s - out(i0 == 0),
                o.x + i1 as f64 * s + out(i1 == nx - 1),
            );
            let (y0, y1) = (
                o.y + j0 as f64 * s - out(j0 == 0),
                o.y + j1 as f64 * s + out(j1 == ny - 1),
            );
            Obstacle::new(
                format!("ground-{k}"),
                &[[x0, y0], [x1, y0], [x1, y1], [x0, y1]],
            )
        })
        .collect()
}
