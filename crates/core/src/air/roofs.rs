//! The roofs the UAVs fly over, on a grid: each cell holds the highest roof
//! of a building low enough to fly over that overlaps it (conservatively:
//! the building's box), so the surface is never below a roof.

use super::Volume;
use crate::world::{Obstacle, Terrain};
use glam::DVec2;

/// Roof heights on cells of the coverage grid's size (`−∞` where there is none).
#[derive(Debug, Clone)]
pub(super) struct Roofs {
    cell: f64,
    nx: usize,
    ny: usize,
    tops: Vec<f64>,
}

impl Roofs {
    /// The roofs of the buildings among `obstacles` whose top is at most
    /// `over` m, on cells `cell` m wide over the terrain's extent.
    pub(super) fn new(
        obstacles: &[Obstacle],
        volumes: &[Volume],
        over: f64,
        terrain: &Terrain,
        cell: f64,
    ) -> Self {
        let far = terrain.far_corner().max(DVec2::ONE);
        let low: Vec<(&Obstacle, f64)> = obstacles
            .iter()
            .zip(volumes)
            .filter(|(_, v)| v.is_building() && v.top <= over)
            .map(|(o, v)| (o, v.top))
            .collect();
        if low.is_empty() {
            return Self {
                cell,
                nx: 0,
                ny: 0,
                tops: Vec::new(),
            };
        }
        let nx = (far.x / cell).ceil() as usize + 1;
        let ny = (far.y / cell).ceil() as usize + 1;
        let mut tops = vec![f64::NEG_INFINITY; nx * ny];
        for (o, top) in low {
            let (lo, hi) = o.vertices.iter().fold(
                (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
                |(lo, hi), &v| (lo.min(v), hi.max(v)),
            );
            let at = |x: f64, n: usize| ((x / cell).floor().max(0.0) as usize).min(n - 1);
            for j in at(lo.y, ny)..=at(hi.y, ny) {
                for i in at(lo.x, nx)..=at(hi.x, nx) {
                    let t = &mut tops[j * nx + i];
                    *t = t.max(top);
                }
            }
        }
        Self { cell, nx, ny, tops }
    }

    /// The highest roof (`−∞` with none).
    pub(super) fn highest(&self) -> f64 {
        self.tops.iter().copied().fold(f64::NEG_INFINITY, f64::max)
    }

    /// Calls `f` with the centre and roof of every cell that has one.
    pub(super) fn each(&self, mut f: impl FnMut(DVec2, f64)) {
        for (k, &top) in self.tops.iter().enumerate() {
            if top.is_finite() {
                let (i, j) = (k % self.nx, k / self.nx);
                f(
                    DVec2::new((i as f64 + 0.5) * self.cell, (j as f64 + 0.5) * self.cell),
                    top,
                );
            }
        }
    }

    /// The highest low roof over `p`'s cell (`−∞` with none).
    #[inline]
    pub(super) fn at(&self, p: DVec2) -> f64 {
        if self.tops.is_empty() || p.x < 0.0 || p.y < 0.0 {
            return f64::NEG_INFINITY;
        }
        let (i, j) = ((p.x / self.cell) as usize, (p.y / self.cell) as usize);
        if i >= self.nx || j >= self.ny {
            return f64::NEG_INFINITY;
        }
        self.tops[j * self.nx + i]
    }
}
