//! Flight in three dimensions (docs/MODEL.md §9b, *beyond* the article): the
//! ground under the ROI, obstacles with heights, the altitude band, the
//! vertical field, and which obstacles a UAV feels at its height. A scenario
//! with no `[altitude]` section has no [`Air`] and flies as in 2D, bit for bit.

mod camera;
pub mod params;
mod reach;
mod roofs;
mod walls;

pub use camera::{FootprintScratch, Look, Run, View};
pub use params::{Altitude, AltitudeParams, Camera, CameraParams, TerrainParams};

use crate::world::{Obstacle, Prism, Terrain};
use glam::DVec2;
use reach::Reach;
use roofs::Roofs;

/// The vertical extent of an obstacle: a wall (`floor = −∞`, `top = +∞`,
/// the 2D obstacle), a building (`floor = −∞`, its roof) or a no-fly
/// volume (a floor and a top).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Volume {
    /// Its lowest height, m.
    pub floor: f64,
    /// Its highest, m.
    pub top: f64,
}

impl Volume {
    /// An obstacle of any height.
    pub const WALL: Volume = Volume {
        floor: f64::NEG_INFINITY,
        top: f64::INFINITY,
    };

    /// Whether it stands on the ground up to a finite roof.
    pub fn is_building(&self) -> bool {
        self.floor == f64::NEG_INFINITY && self.top.is_finite()
    }

    /// How far `z` lies above or below it, m (0 within it).
    #[inline]
    pub fn vertical_gap(&self, z: f64) -> f64 {
        (z - self.top).max(self.floor - z).max(0.0)
    }
}

/// The height a wall of any height stands to in the line of sight, m.
pub const WALL_TOP_M: f64 = 1.0e6;

/// A scenario's third dimension, checked.
#[derive(Debug, Clone)]
pub struct Air {
    /// The ground.
    pub terrain: Terrain,
    /// The altitude band and the vertical field.
    pub altitude: Altitude,
    /// The downward camera, or none (the 2D disk of Rc).
    pub camera: Option<Camera>,
    /// Each obstacle's extent, in the world's order (walls for the ground
    /// above the ceiling and for obstacles given no height).
    pub volumes: Vec<Volume>,
    /// The obstacles with a finite extent, as prisms for the line of sight;
    /// `prism_of[k]` is obstacle k's, if any.
    pub prisms: Vec<Prism>,
    prism_of: Vec<Option<usize>>,
    roofs: Roofs,
    reach: Reach,
    /// The look-ahead flown, s, and its reach at the top speed, m.
    pub lookahead: f64,
    /// See `lookahead`.
    pub reach_m: f64,
    /// The steepest slope of the ground (|∇h| over every cell of posts).
    pub slope: f64,
    /// How many of the world's obstacles (the last ones) are the ground
    /// above the ceiling.
    pub walls: usize,
    /// Whether any obstacle has a finite extent (a building or a volume).
    pub volumes_given: bool,
}

impl Air {
    /// The third dimension over `obstacles` (with `volumes`, one each), the
    /// ground `terrain` and the band `altitude`, for UAVs of top speed
    /// `v_max`: the ground too high to fly over under the ceiling becomes
    /// walls appended to `obstacles`; roofs low enough to fly over become
    /// surface.
    pub fn new(
        terrain: Terrain,
        altitude: Altitude,
        camera: Option<Camera>,
        obstacles: &mut Vec<Obstacle>,
        mut volumes: Vec<Volume>,
        cell: f64,
        v_max: f64,
    ) -> Result<Self, crate::world::PolygonError> {
        let walls = walls::above(&terrain, altitude.max_alt - altitude.min_agl)?;
        let count = walls.len();
        volumes.extend(std::iter::repeat_n(Volume::WALL, count));
        obstacles.extend(walls);
        // Buildings and walls stand in the line of sight; no-fly zones are
        // air, and the ground above the ceiling is the terrain's own.
        let solid = obstacles.len() - count;
        let mut prisms = Vec::new();
        let prism_of = obstacles
            .iter()
            .zip(&volumes)
            .enumerate()
            .map(|(k, (o, v))| {
                (k < solid && !o.is_zone() && v.floor == f64::NEG_INFINITY).then(|| {
                    let top = if v.top.is_finite() { v.top } else { WALL_TOP_M };
                    prisms.push(
                        Prism::new(o.vertices.clone(), v.floor, top)
                            .expect("a checked obstacle has three vertices and floor < top"),
                    );
                    prisms.len() - 1
                })
            })
            .collect();
        let over = altitude.max_alt - altitude.min_agl;
        let roofs = Roofs::new(obstacles, &volumes, over, &terrain, cell);
        let slope = slope(&terrain);
        let volumes_given = volumes.iter().any(|v| v.top.is_finite());
        let (low, high) = (
            terrain.min_height(),
            terrain.max_height().max(roofs.highest()),
        );
        let lookahead = altitude.lookahead_over(low, high);
        let reach_m = v_max * lookahead;
        let reach = Reach::new(&terrain, &roofs, reach_m);
        Ok(Self {
            terrain,
            altitude,
            camera,
            volumes,
            prisms,
            prism_of,
            roofs,
            reach,
            lookahead,
            reach_m,
            slope,
            walls: count,
            volumes_given,
        })
    }

    /// Obstacle `k`'s prism, if it has a finite extent.
    pub fn prism(&self, k: usize) -> Option<&Prism> {
        self.prism_of
            .get(k)
            .copied()
            .flatten()
            .map(|i| &self.prisms[i])
    }

    /// The surface under `p`: the ground, or a roof the UAVs fly over.
    #[inline]
    pub fn surface_at(&self, p: DVec2) -> f64 {
        self.terrain.height_at(p).max(self.roofs.at(p))
    }

    /// Whether a UAV at height `z` feels obstacle `k`: its extent reaches
    /// within the floor's margin (`min_agl_m`) of `z`.
    #[inline]
    pub fn felt(&self, k: usize, z: f64) -> bool {
        self.volumes
            .get(k)
            .is_none_or(|v| v.vertical_gap(z) < self.altitude.min_agl)
    }

    /// The height a UAV at `p` is pulled to: the highest surface it can
    /// reach within the look-ahead (in any direction it may turn) plus the
    /// cruise height, under the ceiling; and its floor there (the surface
    /// under it plus `min_agl_m`).
    #[inline]
    pub fn targets(&self, p: DVec2) -> (f64, f64) {
        let a = &self.altitude;
        let here = self.surface_at(p);
        let high = self.reach.at(p).max(here);
        let target = (high + a.cruise_agl).min(a.max_alt);
        (target, (here + a.min_agl).min(a.max_alt))
    }

    /// The climb rate commanded at height `z` toward `target`, above
    /// `floor`: the vertical field k_z (target − z), stiffened twice below the
    /// floor, within the climb limit.
    #[inline]
    pub fn climb_rate(&self, z: f64, target: f64, floor: f64) -> f64 {
        let a = &self.altitude;
        let pull = a.gain * (target - z) + 2.0 * a.gain * (floor - z).max(0.0);
        pull.clamp(-a.max_climb, a.max_climb)
    }

    /// One RK4 step of `h` s of the climb from `z`, with `target` and
    /// `floor` held over the step.
    pub fn climb(&self, z: f64, target: f64, floor: f64, h: f64) -> f64 {
        let f = |z: f64| self.climb_rate(z, target, floor);
        let k1 = f(z);
        let k2 = f(z + 0.5 * h * k1);
        let k3 = f(z + 0.5 * h * k2);
        let k4 = f(z + h * k3);
        z + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    }

    /// Where a UAV starting at `p` flies: the cruise height above the
    /// surface, under the ceiling.
    pub fn start_height(&self, p: DVec2) -> f64 {
        (self.surface_at(p) + self.altitude.cruise_agl).min(self.altitude.max_alt)
    }
}

/// The steepest |∇h| of the bilinear ground: in each cell of posts the
/// gradient's largest size is at a corner.
fn slope(t: &Terrain) -> f64 {
    let (nx, ny) = t.posts();
    let s = t.spacing();
    let mut most: f64 = 0.0;
    for j in 0..ny - 1 {
        for i in 0..nx - 1 {
            let (a, b, c, d) = (
                t.post(i, j),
                t.post(i + 1, j),
                t.post(i, j + 1),
                t.post(i + 1, j + 1),
            );
            let gx = (b - a).abs().max((d - c).abs()) / s;
            let gy = (c - a).abs().max((d - b).abs()) / s;
            most = most.max(gx.hypot(gy));
        }
    }
    most
}

#[cfg(test)]
mod tests;
