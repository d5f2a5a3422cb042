//! The world: the region of interest with its named sides, and obstacles as
//! parry2d polygons (convex pieces for the fields, the outline for clearance).

mod angle;
pub mod dem;
pub mod geo;
mod index;
mod obstacle;
pub mod relief;
mod sight;
mod terrain;
pub use angle::wrap_angle;
pub use index::ObstacleIndex;
pub use obstacle::{Obstacle, PolygonError};
pub use sight::{Prism, SIGHT_LIFT_M, Scene, footprint_radius};
pub use terrain::{Terrain, TerrainError};

use glam::DVec2;

/// A side of the ROI. Counter-clockwise order: south, east, north, west.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    strum::Display,
    strum::IntoStaticStr,
    strum::VariantArray,
)]
#[strum(serialize_all = "kebab-case")]
pub enum Side {
    /// y = 0.
    South,
    /// x = W.
    East,
    /// y = H.
    North,
    /// x = 0.
    West,
}

impl crate::named::Named for Side {
    const WHAT: &str = "side";
}
crate::named::named_serde!(Side);

impl Side {
    /// The next side counter-clockwise (west → south).
    pub fn ccw_next(self) -> Side {
        match self {
            Side::South => Side::East,
            Side::East => Side::North,
            Side::North => Side::West,
            Side::West => Side::South,
        }
    }

    /// The side across the ROI.
    pub fn opposite(self) -> Side {
        self.ccw_next().ccw_next()
    }

    /// Unit normal pointing into the ROI.
    pub fn inward(self) -> DVec2 {
        match self {
            Side::South => DVec2::Y,
            Side::East => -DVec2::X,
            Side::North => -DVec2::Y,
            Side::West => DVec2::X,
        }
    }
}

/// The region of interest `[0, width] × [0, height]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Roi {
    /// W, m.
    pub width: f64,
    /// H, m.
    pub height: f64,
}

impl Roi {
    /// The side's two ends, in counter-clockwise order around the ROI.
    pub fn side_ends(&self, side: Side) -> (DVec2, DVec2) {
        let (w, h) = (self.width, self.height);
        match side {
            Side::South => (DVec2::new(0.0, 0.0), DVec2::new(w, 0.0)),
            Side::East => (DVec2::new(w, 0.0), DVec2::new(w, h)),
            Side::North => (DVec2::new(w, h), DVec2::new(0.0, h)),
            Side::West => (DVec2::new(0.0, h), DVec2::new(0.0, 0.0)),
        }
    }

    /// The point a fraction `s ∈ [0, 1]` along the side (counter-clockwise).
    pub fn point_on_side(&self, side: Side, s: f64) -> DVec2 {
        let (a, b) = self.side_ends(side);
        a.lerp(b, s)
    }

    /// The side's midpoint.
    pub fn midpoint(&self, side: Side) -> DVec2 {
        self.point_on_side(side, 0.5)
    }

    /// The point of the side nearest `p`: its foot on the side's line, kept
    /// within the side's ends.
    pub fn project_to_side(&self, side: Side, p: DVec2) -> DVec2 {
        let (x, y) = (p.x.clamp(0.0, self.width), p.y.clamp(0.0, self.height));
        match side {
            Side::South => DVec2::new(x, 0.0),
            Side::East => DVec2::new(self.width, y),
            Side::North => DVec2::new(x, self.height),
            Side::West => DVec2::new(0.0, y),
        }
    }

    /// Distance from `p` to the line of the side (positive inside the ROI).
    pub fn distance_to_side(&self, side: Side, p: DVec2) -> f64 {
        match side {
            Side::South => p.y,
            Side::East => self.width - p.x,
            Side::North => self.height - p.y,
            Side::West => p.x,
        }
    }

    /// Whether `p` lies in the closed rectangle.
    pub fn contains(&self, p: DVec2) -> bool {
        p.x >= 0.0 && p.y >= 0.0 && p.x <= self.width && p.y <= self.height
    }

    /// The distance from `p` to the rectangle, m (0 inside it).
    pub fn distance(&self, p: DVec2) -> f64 {
        let dx = (-p.x).max(p.x - self.width).max(0.0);
        let dy = (-p.y).max(p.y - self.height).max(0.0);
        dx.hypot(dy)
    }
}

/// A rectangle of the ROI that a group of UAVs keeps under watch
/// (docs/MODEL.md §4c): its own sides, in its own coordinates from `origin`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    /// The corner nearest (0, 0), in the ROI's coordinates.
    pub origin: DVec2,
    /// Its width and height; its sides are named as the ROI's.
    pub roi: Roi,
}

impl Region {
    /// The whole ROI.
    pub fn whole(roi: Roi) -> Self {
        Self {
            origin: DVec2::ZERO,
            roi,
        }
    }
    /// `p` (ROI coordinates) in the region's own.
    #[inline]
    pub fn local(&self, p: DVec2) -> DVec2 {
        p - self.origin
    }
    /// `p` (the region's coordinates) in the ROI's.
    #[inline]
    pub fn global(&self, p: DVec2) -> DVec2 {
        p + self.origin
    }
    /// Whether `p` (ROI coordinates) lies in the closed rectangle.
    pub fn contains(&self, p: DVec2) -> bool {
        self.roi.contains(self.local(p))
    }
}

/// ROI, entry side and obstacles.
#[derive(Debug, Clone)]
pub struct World {
    /// The rectangle.
    pub roi: Roi,
    /// Where the UAVs start (side *a*).
    pub entry: Side,
    /// Coverage cell side, m.
    pub cell: f64,
    /// Obstacles, in file order.
    pub obstacles: Vec<Obstacle>,
}

impl World {
    /// Signed clearance of `p` from the nearest obstacle (`f64::INFINITY` with none).
    pub fn clearance(&self, p: DVec2) -> f64 {
        self.obstacles
            .iter()
            .map(|o| o.signed_distance(p))
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests;

/// `count` random polygons for the tests: centres over `[0, area]²`, each
/// `sides` vertices (jittered in angle, so convex or not quite regular) at
/// a radius drawn from `size`, named `o0`, `o1`, ….
#[cfg(test)]
pub(crate) fn random_polygons(
    rng: &mut impl rand::Rng,
    count: usize,
    area: f64,
    sides: std::ops::Range<usize>,
    size: std::ops::Range<f64>,
) -> Vec<Obstacle> {
    (0..count)
        .map(|k| {
            let c = DVec2::new(rng.random_range(0.0..area), rng.random_range(0.0..area));
            let n = rng.random_range(sides.clone());
            let r = rng.random_range(size.clone());
            let v: Vec<[f64; 2]> = (0..n)
                .map(|i| {
                    let a =
                        std::f64::consts::TAU * (i as f64 + rng.random_range(-0.3..0.3)) / n as f64;
                    [c.x + r * a.cos(), c.y + r * a.sin()]
                })
                .collect();
            Obstacle::new(format!("o{k}"), &v).unwrap_or_else(|e| panic!("{e}"))
        })
        .collect()
}
