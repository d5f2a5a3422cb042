//! Where the UAVs start: the line abreast of docs/MODEL.md §7, a lattice over the
//! ROI for large swarms, or a file's explicit starts.

use crate::swarm::UavState;
use crate::world::{ObstacleIndex, Region, Side, World};
use glam::DVec2;

/// Where the UAVs start when the scenario lists no explicit starts.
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
#[non_exhaustive]
pub enum StartLayout {
    /// The line abreast of docs/MODEL.md §7 along the entry side.
    Line,
    /// The line abreast spread over the whole entry side: each UAV at the
    /// middle of its own 1/n of the side ("the UAVs tend to survey different
    /// regions").
    Spread,
    /// A square lattice over the whole ROI, lattice points within R_safe of an
    /// obstacle left out, heading into the ROI from the entry side.
    Grid,
}

impl crate::named::Named for StartLayout {
    const WHAT: &str = "layout";
}
crate::named::named_serde!(StartLayout);

/// The heading straight into the ROI from the entry side.
fn inward_heading(world: &World) -> f64 {
    let inward = world.entry.inward();
    inward.y.atan2(inward.x)
}

/// The line abreast (docs/MODEL.md §7): `n` UAVs centred on the entry side's
/// midpoint, `inset` inside the ROI, `spacing` apart along the side, UAV 0 at
/// the end that meets the next side counter-clockwise (the south end of the
/// west side), all at `speed` heading straight in.
pub fn line(world: &World, n: usize, spacing: f64, inset: f64, speed: f64) -> Vec<UavState> {
    let roi = world.roi;
    let (a, b) = roi.side_ends(world.entry);
    let along = (b - a).normalize(); // counter-clockwise along the side, toward side b
    let theta = inward_heading(world);
    let centre = roi.midpoint(world.entry) + world.entry.inward() * inset;
    (0..n)
        .map(|i| {
            // UAV 0 furthest toward the b end.
            let offset = ((n - 1) as f64 / 2.0 - i as f64) * spacing;
            let p = centre + along * offset;
            UavState {
                v: speed,
                theta,
                x: p.x,
                y: p.y,
            }
        })
        .collect()
}

/// The `spread` layout: [`fn@line`] with the spacing of the side's length over `n`.
pub fn spread(world: &World, n: usize, inset: f64, speed: f64) -> Vec<UavState> {
    line(world, n, spread_spacing(world, n), inset, speed)
}

/// The spacing of the `spread` layout: the entry side's length over `n`.
pub fn spread_spacing(world: &World, n: usize) -> f64 {
    let (a, b) = world.roi.side_ends(world.entry);
    a.distance(b) / n.max(1) as f64
}

/// Most lattice points tried per UAV before [`grid`] gives up.
const GRID_POINTS_PER_UAV: usize = 64;

/// The `grid` layout: a square lattice over the ROI, `inset` in from its
/// edges, without the lattice points within `clearance` of an obstacle, with
/// the spacing shrunk by 5 % at a time until at least `n` points are clear;
/// `n` of them are then taken evenly in row order. Every UAV heads into the
/// ROI from the entry side at `speed`.
///
/// Fails (with the reason) when the obstacles leave too little room: the
/// lattice stops growing at 64 points per UAV.
pub fn grid(
    world: &World,
    n: usize,
    inset: f64,
    clearance: f64,
    speed: f64,
) -> Result<Vec<UavState>, String> {
    let whole = Region::whole(world.roi);
    grid_in(world, whole, world.entry, n, inset, clearance, speed)
}

/// [`grid`] over `region` (a group's), heading into it from `entry`; the
/// obstacles are `world`'s.
pub fn grid_in(
    world: &World,
    region: Region,
    entry: Side,
    n: usize,
    inset: f64,
    clearance: f64,
    speed: f64,
) -> Result<Vec<UavState>, String> {
    let roi = region.roi;
    let inward = entry.inward();
    let theta = inward.y.atan2(inward.x);
    let index = ObstacleIndex::new(&world.obstacles);
    let margin = inset.max(1.0);
    let (w, h) = (
        (roi.width - 2.0 * margin).max(0.0),
        (roi.height - 2.0 * margin).max(0.0),
    );
    let mut near = Vec::new();
    let mut clear = |p: DVec2| {
        index.near(p, clearance, &mut near);
        near.iter().all(|&k| {
            let o = &world.obstacles[k];
            o.distance_lower_bound(p) >= clearance || o.signed_distance(p) >= clearance
        })
    };
    let mut spacing = (w * h / n as f64).sqrt().max(1e-3);
    let mut points = Vec::new();
    loop {
        let (cols, rows) = ((w / spacing) as usize + 1, (h / spacing) as usize + 1);
        if cols.saturating_mul(rows) > GRID_POINTS_PER_UAV * n + 64 {
            return Err(format!(
                "the obstacles leave no room for {n} UAVs on a lattice clear of them by {clearance} m \
                 ({} points found)",
                points.len()
            ));
        }
        points.clear();
        // Centre the lattice in the region.
        let x0 = region.origin.x + (margin + (w - (cols - 1) as f64 * spacing) / 2.0);
        let y0 = region.origin.y + (margin + (h - (rows - 1) as f64 * spacing) / 2.0);
        for r in 0..rows {
            for c in 0..cols {
                let p = DVec2::new(x0 + c as f64 * spacing, y0 + r as f64 * spacing);
                if clear(p) {
                    points.push(p);
                }
            }
        }
        if points.len() >= n {
            break;
        }
        spacing *= 0.95;
    }
    let m = points.len();
    Ok((0..n)
        .map(|k| {
            let p = points[k * m / n];
            UavState {
                v: speed,
                theta,
                x: p.x,
                y: p.y,
            }
        })
        .collect())
}

/// Explicit starts `[x, y, heading]` (heading in radians), all at `speed`.
pub fn explicit(starts: &[[f64; 3]], speed: f64) -> Vec<UavState> {
    starts
        .iter()
        .map(|&[x, y, theta]| UavState {
            v: speed,
            theta,
            x,
            y,
        })
        .collect()
}
