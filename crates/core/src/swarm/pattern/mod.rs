//! Planned coverage patterns (docs/MODEL.md §4d): the passes a footprint
//! width apart, cut around the obstacles and joined by Dubins turns of a
//! radius the UAVs can fly, as one closed `loop` over the region or, for
//! the `lawnmower`, one back-and-forth sweep per strip of equal area; and
//! flying it ([`follow`]).

pub mod follow;
pub mod mission;
pub mod path;

use crate::world::{Obstacle, Region};
use dubins_paths::f64::{DubinsPath, PosRot};
pub use follow::{GroupPlan, PatternParams, PatternPlanner, is_planned};
use glam::DVec2;
pub use path::ClosedPath;

/// What a plan is built from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanParams {
    /// The distance between neighbouring passes, m (a footprint width less
    /// the overlap).
    pub spacing: f64,
    /// The radius of the turns joining passes, m (at least R_min).
    pub turn_radius: f64,
    /// How far from an obstacle a pass keeps, m.
    pub margin: f64,
    /// The points of a turn, every this many metres.
    pub step: f64,
}

/// An obstacle's convex hull grown by the margin (each edge moved out by
/// it, the corners mitred: every point of it at least the margin from the
/// obstacle), counter-clockwise, which a pass goes around.
#[derive(Debug, Clone)]
struct Hull {
    points: Vec<DVec2>,
    lo: DVec2,
    hi: DVec2,
}

fn hulls(obstacles: &[Obstacle], margin: f64) -> Vec<Hull> {
    obstacles
        .iter()
        .filter(|o| !o.is_zone())
        .map(|o| {
            let h = parry2d_f64::transformation::convex_hull(&o.vertices);
            let n = h.len();
            // The outward normal of edge k (from h[k] to h[k + 1]), ccw.
            let normal = |k: usize| {
                let d = (h[(k + 1) % n] - h[k]).normalize_or_zero();
                DVec2::new(d.y, -d.x)
            };
            let points: Vec<DVec2> = (0..n)
                .map(|k| {
                    // Vertex k between edges k − 1 and k, both moved out.
                    let (a, b) = (normal((k + n - 1) % n), normal(k));
                    let bis = (a + b).normalize_or_zero();
                    let cos = bis.dot(b).max(0.2);
                    h[k] + bis * (margin / cos)
                })
                .collect();
            let (lo, hi) = points.iter().fold(
                (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
                |(lo, hi), &v| (lo.min(v), hi.max(v)),
            );
            Hull { points, lo, hi }
        })
        .collect()
}

impl Hull {
    /// Where the line at height `y` enters and leaves the hull, west to
    /// east, and the hull's boundary between them on the side nearer `y`
    /// (below or above), west to east; `None` if the line misses it.
    fn detour(&self, y: f64) -> Option<Vec<DVec2>> {
        if !(self.lo.y < y && y < self.hi.y) {
            return None;
        }
        let p = &self.points;
        let n = p.len();
        // The two edges the line crosses, and where.
        let mut cuts: Vec<(usize, DVec2)> = (0..n)
            .filter_map(|k| {
                let (a, b) = (p[k], p[(k + 1) % n]);
                ((a.y - y) * (b.y - y) < 0.0).then(|| (k, a.lerp(b, (y - a.y) / (b.y - a.y))))
            })
            .collect();
        if cuts.len() != 2 {
            return None;
        }
        cuts.sort_by(|a, b| a.1.x.total_cmp(&b.1.x));
        let [(kw, west), (ke, east)] = [cuts[0], cuts[1]];
        let below = y - self.lo.y < self.hi.y - y;
        // Counter-clockwise from the west cut the boundary runs below (to
        // the east cut); from the east cut, above (to the west cut).
        let (from, to) = if below { (kw, ke) } else { (ke, kw) };
        let mut chain = vec![];
        let mut k = (from + 1) % n;
        loop {
            chain.push(p[k]);
            if k == to {
                break;
            }
            k = (k + 1) % n;
        }
        let mut pts = Vec::with_capacity(chain.len() + 2);
        if below {
            pts.push(west);
            pts.extend(chain);
            pts.push(east);
        } else {
            pts.push(west);
            pts.extend(chain.into_iter().rev());
            pts.push(east);
        }
        Some(pts)
    }
}

/// The passes' heights over `[y0, y1]`: `n = ⌈(y1 − y0) / spacing⌉` (made
/// even when `even`), evenly spaced with half a spacing at each edge.
pub fn pass_heights(y0: f64, y1: f64, spacing: f64, even: bool) -> Vec<f64> {
    let h = (y1 - y0).max(0.0);
    let mut n = ((h / spacing) - 1e-9).ceil().max(1.0) as usize;
    if even && !n.is_multiple_of(2) {
        n += 1;
    }
    let w = h / n as f64;
    (0..n).map(|i| y0 + (i as f64 + 0.5) * w).collect()
}

/// One pass at height `y` from `x_from` to `x_to` (either way), going
/// around every hull it crosses along the hull's side nearer `y` (below or
/// above it).
fn pass(y: f64, x_from: f64, x_to: f64, hulls: &[Hull]) -> Vec<DVec2> {
    let east = x_to >= x_from;
    let (lo, hi) = (x_from.min(x_to), x_from.max(x_to));
    let mut cut: Vec<Vec<DVec2>> = hulls
        .iter()
        .filter(|h| h.hi.x > lo && h.lo.x < hi)
        .filter_map(|h| h.detour(y))
        .collect();
    cut.sort_by(|a, b| a[0].x.total_cmp(&b[0].x));
    let mut pts = vec![DVec2::new(x_from, y)];
    if east {
        cut.into_iter().for_each(|d| pts.extend(d));
    } else {
        cut.into_iter()
            .rev()
            .for_each(|d| pts.extend(d.into_iter().rev()));
    }
    pts.push(DVec2::new(x_to, y));
    pts
}

/// The shortest Dubins path of radius `r` from `(a, heading ha)` to `(b,
/// heading hb)`, as points every `step` m (its end included), or the
/// straight chord if none exists.
pub fn turn(a: DVec2, ha: f64, b: DVec2, hb: f64, r: f64, step: f64) -> Vec<DVec2> {
    let q0 = PosRot::from_floats(a.x, a.y, ha);
    let q1 = PosRot::from_floats(b.x, b.y, hb);
    match DubinsPath::shortest_from(q0, q1, r) {
        Ok(path) => {
            let len = path.length();
            let n = (len / step).ceil().max(1.0) as usize;
            (0..=n)
                .map(|k| {
                    let q = path.sample(len * k as f64 / n as f64);
                    DVec2::new(q.x(), q.y())
                })
                .collect()
        }
        Err(_) => vec![a, b],
    }
}

/// The passes of `ys` flown in `order`, directions alternating (the first
/// east), each joined to the next by a turn beyond the region's edge, and
/// the last back to the first: a closed path.
fn join(
    region: &Region,
    ys: &[f64],
    order: &[usize],
    hulls: &[Hull],
    p: &PlanParams,
) -> ClosedPath {
    let (x0, x1) = (region.origin.x, region.origin.x + region.roi.width);
    let mut pts: Vec<DVec2> = Vec::new();
    let n = order.len();
    for (k, &i) in order.iter().enumerate() {
        let east = k.is_multiple_of(2);
        let (from, to) = if east { (x0, x1) } else { (x1, x0) };
        pts.extend(pass(ys[i], from, to, hulls));
        let next = order[(k + 1) % n];
        let heading = if east { 0.0 } else { std::f64::consts::PI };
        let next_east = ((k + 1) % n).is_multiple_of(2);
        let next_heading = if next_east { 0.0 } else { std::f64::consts::PI };
        let next_from = if next_east { x0 } else { x1 };
        let mut t = turn(
            DVec2::new(to, ys[i]),
            heading,
            DVec2::new(next_from, ys[next]),
            next_heading,
            p.turn_radius,
            p.step,
        );
        // The turn's ends are the passes' ends, already there or next.
        t.pop();
        pts.extend(t.into_iter().skip(1));
    }
    ClosedPath::new(pts)
}

/// The `loop` over `region`: an even number of passes flown in turn (0, 1,
/// 2, …, a boustrophedon whose turns span one spacing), the last ending on
/// the side the first begins from, and the leg back beyond that side's edge
/// (one Dubins path). UAVs a slot apart are then passes apart, never
/// meeting head-on on neighbouring passes.
pub fn loop_path(region: &Region, obstacles: &[Obstacle], p: &PlanParams) -> ClosedPath {
    let (y0, y1) = (region.origin.y, region.origin.y + region.roi.height);
    let ys = pass_heights(y0, y1, p.spacing, true);
    let order: Vec<usize> = (0..ys.len()).collect();
    join(region, &ys, &order, &hulls(obstacles, p.margin), p)
}

/// One UAV's lawnmower over `region`: its passes in turn (0, 1, 2, …, a
/// boustrophedon) and back again (…, 2, 1), so that the sweep repeats.
pub fn sweep_path(region: &Region, obstacles: &[Obstacle], p: &PlanParams) -> ClosedPath {
    let (y0, y1) = (region.origin.y, region.origin.y + region.roi.height);
    let ys = pass_heights(y0, y1, p.spacing, false);
    let n = ys.len();
    // There and back: each pass twice, once each way (one pass: east, west).
    let order: Vec<usize> = (0..n).chain((0..n).rev()).collect();
    join(region, &ys, &order, &hulls(obstacles, p.margin), p)
}

/// `region` cut into `n` strips across its height, each with as nearly the
/// same surveyable area as the cells of side `cell` allow (a cell whose
/// centre is inside an obstacle does not count, as on the coverage grid).
pub fn equal_strips(region: &Region, obstacles: &[Obstacle], cell: f64, n: usize) -> Vec<Region> {
    let (w, h) = (region.roi.width, region.roi.height);
    let (nx, ny) = (
        (w / cell).ceil().max(1.0) as usize,
        (h / cell).ceil().max(1.0) as usize,
    );
    let walls: Vec<&Obstacle> = obstacles.iter().filter(|o| !o.is_zone()).collect();
    let rows: Vec<usize> = (0..ny)
        .map(|j| {
            let y = region.origin.y + (j as f64 + 0.5) * cell;
            (0..nx)
                .filter(|&i| {
                    let c = DVec2::new(region.origin.x + (i as f64 + 0.5) * cell, y);
                    !walls.iter().any(|o| o.contains(c))
                })
                .count()
        })
        .collect();
    let total: usize = rows.iter().sum();
    let n = n.max(1);
    let mut cuts = vec![0usize];
    let mut acc = 0usize;
    for (j, &r) in rows.iter().enumerate() {
        acc += r;
        let k = cuts.len();
        // Cut after row j once the strips so far hold k/n of the area.
        if k < n && acc * n >= k * total && j + 1 < ny && ny - (j + 1) >= n - k {
            cuts.push(j + 1);
        }
    }
    while cuts.len() < n {
        let last = *cuts.last().unwrap_or(&0);
        cuts.push((last + 1).min(ny));
    }
    cuts.push(ny);
    cuts.windows(2)
        .map(|c| {
            let (a, b) = (c[0] as f64 * cell, (c[1] as f64 * cell).min(h));
            Region {
                origin: region.origin + DVec2::new(0.0, a),
                roi: crate::world::Roi {
                    width: w,
                    height: (b - a).max(0.0),
                },
            }
        })
        .collect()
}

#[cfg(test)]
mod tests;
