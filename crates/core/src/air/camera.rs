//! What a downward camera sees (docs/MODEL.md §9b.3): the coverage cells of
//! its footprint whose centre's ground point is in its line of sight.
//!
//! The line of sight over the terrain is decided without a march where a
//! bound settles it: the ground rises at most `slope` m per m, so a ray
//! that climbs from the cell to the camera faster than that clears it. Else
//! the exact test of [`Terrain::clear`](crate::world::Terrain::clear). The
//! obstacles near the footprint (their prisms: buildings and walls) are
//! tested by their outline and height.

use super::Air;
use crate::world::{ObstacleIndex, SIGHT_LIFT_M, footprint_radius};
use glam::{DVec2, DVec3};

/// The coverage grid's cells, for a camera.
#[derive(Debug, Clone, Copy)]
pub struct View<'a> {
    /// The third dimension.
    pub air: &'a Air,
    /// The obstacles' index.
    pub index: &'a ObstacleIndex,
    /// Cell side, m.
    pub cell: f64,
    /// Cells along x and y.
    pub nx: usize,
    /// See `nx`.
    pub ny: usize,
}

/// Scratch of [`View::look`], kept between calls.
#[derive(Debug, Clone, Default)]
pub struct FootprintScratch {
    near: Vec<usize>,
    prisms: Vec<usize>,
}

/// What one camera saw in one step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Look {
    /// The footprint's radius, m.
    pub radius: f64,
    /// Cells whose centre lies in the footprint.
    pub cells: u32,
    /// Of them, those hidden by the ground or an obstacle.
    pub hidden: u32,
}

/// A run of seen cells of one grid row: row `j`, columns `i0..=i1`.
pub type Run = (u32, u32, u32);

impl View<'_> {
    /// Appends to `seen` (by row, then column) the runs of cells the camera
    /// at `p`, height `z`, sees; the cells are the grid's, centres at
    /// `(i + ½) cell`.
    ///
    /// When no building or wall stands near and the ray to the footprint's
    /// rim clears the highest ground under it by the slope bound, every
    /// cell is seen: the disk's rows, with no test per cell.
    pub fn look(
        &self,
        p: DVec2,
        z: f64,
        scratch: &mut FootprintScratch,
        seen: &mut Vec<Run>,
    ) -> Look {
        let air = self.air;
        let Some(cam) = air.camera else {
            return Look::default();
        };
        let ground = air.terrain.height_at(p);
        let r = footprint_radius(z - ground, cam.half_angle, cam.rc_max);
        let mut look = Look {
            radius: r,
            ..Look::default()
        };
        if r <= 0.0 {
            return look;
        }
        let eye = DVec3::new(p.x, p.y, z);
        self.index.near(p, r, &mut scratch.near);
        scratch.prisms.clear();
        scratch.prisms.extend(
            scratch
                .near
                .iter()
                .filter_map(|&k| air.prism_of.get(k).copied().flatten()),
        );
        let highest = air
            .terrain
            .max_over(p - DVec2::splat(r), p + DVec2::splat(r));
        let open = scratch.prisms.is_empty() && z - highest - SIGHT_LIFT_M > air.slope * r;
        let inv = 1.0 / self.cell;
        let j0 = ((p.y - r) * inv - 0.5).ceil().max(0.0) as usize;
        let j1 = ((p.y + r) * inv - 0.5).floor().min(self.ny as f64 - 1.0);
        if j1 < 0.0 {
            return look;
        }
        let r2 = r * r;
        for j in j0..=j1 as usize {
            let cy = (j as f64 + 0.5) * self.cell;
            let half2 = r2 - (cy - p.y) * (cy - p.y);
            if half2 < 0.0 {
                continue;
            }
            let half = half2.sqrt();
            let i0 = ((p.x - half) * inv - 0.5).ceil().max(0.0) as usize;
            let i1 = ((p.x + half) * inv - 0.5).floor().min(self.nx as f64 - 1.0);
            if i1 < 0.0 || (i1 as usize) < i0 {
                continue;
            }
            let i1 = i1 as usize;
            if open {
                look.cells += (i1 - i0 + 1) as u32;
                seen.push((j as u32, i0 as u32, i1 as u32));
                continue;
            }
            let mut run: Option<(u32, u32)> = None;
            for i in i0..=i1 {
                let c = DVec2::new((i as f64 + 0.5) * self.cell, cy);
                // Under a building: not a surface the coverage counts.
                let under = scratch.prisms.iter().any(|&k| air.prisms[k].contains(c));
                let visible = !under && self.sees(eye, c, &scratch.prisms);
                if !under {
                    look.cells += 1;
                    look.hidden += u32::from(!visible);
                }
                run = match (run, visible) {
                    (Some((a, _)), true) => Some((a, i as u32)),
                    (None, true) => Some((i as u32, i as u32)),
                    (Some((a, b)), false) => {
                        seen.push((j as u32, a, b));
                        None
                    }
                    (None, false) => None,
                };
            }
            if let Some((a, b)) = run {
                seen.push((j as u32, a, b));
            }
        }
        look
    }

    /// Whether the ground point under `c` is in the line of sight from `eye`.
    #[inline]
    fn sees(&self, eye: DVec3, c: DVec2, prisms: &[usize]) -> bool {
        let air = self.air;
        let target = c.extend(air.terrain.height_at(c) + SIGHT_LIFT_M);
        let d = eye.truncate().distance(c);
        let rise = eye.z - target.z;
        let by_bound = if d < 1e-9 {
            rise > 0.0
        } else {
            rise > air.slope * d
        };
        if !by_bound && !air.terrain.clear(eye, target) {
            return false;
        }
        !prisms.iter().any(|&k| air.prisms[k].blocks(eye, target))
    }
}
