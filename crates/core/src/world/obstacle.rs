//! Obstacles: simple polygons (convex or not) checked and decomposed into
//! convex pieces with parry2d, and the geometric queries the model asks of
//! them (inside, signed distance, nearest point, disk and sector overlap).

use super::angle::wrap_angle;
use glam::DVec2;
use parry2d_f64::query::PointQuery;
use parry2d_f64::shape::{ConvexPolygon, Polyline, TriMesh};
use parry2d_f64::transformation::hertel_mehlhorn;

/// Why a polygon cannot be an obstacle.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PolygonError {
    /// Fewer than three vertices.
    #[error("a polygon needs at least 3 vertices, this one has {0}")]
    TooFewVertices(usize),
    /// A coordinate is NaN or infinite.
    #[error("vertex {0} is not a finite number")]
    NotFinite(usize),
    /// Two consecutive vertices coincide.
    #[error("vertices {0} and {1} are the same point")]
    RepeatedVertex(usize, usize),
    /// Zero area.
    #[error("the polygon has zero area")]
    ZeroArea,
    /// Two edges cross.
    #[error("edges {0} and {1} cross: the polygon must be simple")]
    SelfIntersecting(usize, usize),
    /// The triangulation failed (should not happen for a simple polygon).
    #[error("the polygon could not be decomposed into convex pieces")]
    Decomposition,
}

/// An obstacle: a simple polygon (convex or not).
#[derive(Debug, Clone)]
pub struct Obstacle {
    /// Name from the scenario.
    pub name: String,
    /// Vertices, counter-clockwise.
    pub vertices: Vec<DVec2>,
    /// Convex decomposition (one piece for a convex polygon); the obstacle field acts per piece.
    pub pieces: Vec<ConvexPolygon>,
    outline: Polyline,
    /// Centre of the bounding circle (vertex mean).
    pub centre: DVec2,
    /// Radius of the bounding circle about `centre`.
    pub radius: f64,
    /// When it is there: `None` always (an obstacle), `Some((from, until))`
    /// for `from ≤ t < until` (a no-fly zone that appears mid-mission).
    pub window: Option<(f64, f64)>,
}

/// Twice the signed area (positive when counter-clockwise).
pub(super) fn twice_area(v: &[DVec2]) -> f64 {
    (0..v.len())
        .map(|i| v[i].perp_dot(v[(i + 1) % v.len()]))
        .sum()
}

fn segments_cross(a: DVec2, b: DVec2, c: DVec2, d: DVec2) -> bool {
    let o = |p: DVec2, q: DVec2, r: DVec2| (q - p).perp_dot(r - p);
    let (d1, d2, d3, d4) = (o(c, d, a), o(c, d, b), o(a, b, c), o(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |p: DVec2, q: DVec2, r: DVec2, o: f64| {
        o == 0.0
            && r.x >= p.x.min(q.x)
            && r.x <= p.x.max(q.x)
            && r.y >= p.y.min(q.y)
            && r.y <= p.y.max(q.y)
    };
    on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4)
}

impl Obstacle {
    /// Checks a simple polygon (either orientation) and decomposes it into convex pieces.
    pub fn new(name: impl Into<String>, vertices: &[[f64; 2]]) -> Result<Self, PolygonError> {
        let n = vertices.len();
        if n < 3 {
            return Err(PolygonError::TooFewVertices(n));
        }
        let mut v: Vec<DVec2> = Vec::with_capacity(n);
        for (i, p) in vertices.iter().enumerate() {
            if !p[0].is_finite() || !p[1].is_finite() {
                return Err(PolygonError::NotFinite(i));
            }
            v.push(DVec2::new(p[0], p[1]));
        }
        for i in 0..n {
            let j = (i + 1) % n;
            if v[i].distance(v[j]) < 1e-9 {
                return Err(PolygonError::RepeatedVertex(i, j));
            }
        }
        for i in 0..n {
            for j in i + 1..n {
                // Adjacent edges share a vertex; only non-adjacent ones may not touch.
                if j == i + 1 || (i == 0 && j == n - 1) {
                    continue;
                }
                if segments_cross(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]) {
                    return Err(PolygonError::SelfIntersecting(i, j));
                }
            }
        }
        let area2 = twice_area(&v);
        let scale = v.iter().map(|p| p.length_squared()).fold(1.0, f64::max);
        if area2.abs() <= 1e-12 * scale {
            return Err(PolygonError::ZeroArea);
        }
        if area2 < 0.0 {
            v.reverse();
        }
        let pieces = Self::decompose(&v)?;
        let indices: Vec<[u32; 2]> = (0..n as u32).map(|i| [i, (i + 1) % n as u32]).collect();
        let outline = Polyline::new(v.clone(), Some(indices));
        let centre = v.iter().copied().sum::<DVec2>() / n as f64;
        let radius = v.iter().map(|p| p.distance(centre)).fold(0.0, f64::max);
        Ok(Self {
            name: name.into(),
            vertices: v,
            pieces,
            outline,
            centre,
            radius,
            window: None,
        })
    }

    /// The same polygon as a no-fly zone, there for `from ≤ t < until`.
    pub fn appearing(mut self, from: f64, until: f64) -> Self {
        self.window = Some((from, until));
        self
    }

    /// Whether it is there at time `t`.
    #[inline]
    pub fn active_at(&self, t: f64) -> bool {
        self.window
            .is_none_or(|(from, until)| from <= t && t < until)
    }

    /// Whether it is a no-fly zone (there for a while), not an obstacle.
    pub fn is_zone(&self) -> bool {
        self.window.is_some()
    }

    fn decompose(v: &[DVec2]) -> Result<Vec<ConvexPolygon>, PolygonError> {
        if let Some(convex) = ConvexPolygon::from_convex_polyline(v.to_vec())
            && convex.points().len() == v.len()
            && is_convex(v)
        {
            return Ok(vec![convex]);
        }
        let mesh = TriMesh::from_polygon(v.to_vec()).ok_or(PolygonError::Decomposition)?;
        hertel_mehlhorn(mesh.vertices(), mesh.indices())
            .into_iter()
            .map(|piece| {
                ConvexPolygon::from_convex_polyline(piece).ok_or(PolygonError::Decomposition)
            })
            .collect()
    }

    /// Whether `p` is inside the polygon (boundary included).
    pub fn contains(&self, p: DVec2) -> bool {
        if p.distance_squared(self.centre) > self.radius * self.radius {
            return false;
        }
        self.pieces.iter().any(|c| convex_contains(c.points(), p))
    }

    /// Distance from `p` to the polygon's boundary, negative inside.
    pub fn signed_distance(&self, p: DVec2) -> f64 {
        let d = self.outline.distance_to_local_point(p, false);
        if self.contains(p) { -d } else { d }
    }

    /// The nearest point of the polygon's boundary to `p`.
    pub fn nearest_boundary_point(&self, p: DVec2) -> DVec2 {
        self.outline.project_local_point(p, false).point
    }

    /// A lower bound of the distance from `p` to the polygon (bounding circle).
    #[inline]
    pub fn distance_lower_bound(&self, p: DVec2) -> f64 {
        p.distance(self.centre) - self.radius
    }

    /// Whether the polygon meets the disk of radius `r` about `apex`.
    pub fn intersects_disk(&self, apex: DVec2, r: f64) -> bool {
        self.distance_lower_bound(apex) <= r
            && self
                .pieces
                .iter()
                .any(|c| convex_within(c.points(), apex, r))
    }

    /// Whether the polygon meets the sector of radius `r` and half angle
    /// `half_angle` (≤ π) about `heading`, with its apex at `apex`.
    ///
    /// Exact: a vertex of the polygon in the sector, the apex in the polygon,
    /// or the outline crossing one of the sector's radial edges or its arc.
    pub fn intersects_sector(&self, apex: DVec2, heading: f64, r: f64, half_angle: f64) -> bool {
        if !self.intersects_disk(apex, r) {
            return false;
        }
        let dir = DVec2::from_angle(heading);
        let cos_half = half_angle.cos();
        let in_sector = |v: DVec2| {
            let d = v - apex;
            let len = d.length();
            len <= r && (len == 0.0 || d.dot(dir) >= cos_half * len)
        };
        // Quick accept: a vertex inside the sector.
        if self.vertices.iter().any(|&v| in_sector(v)) {
            return true;
        }
        // Quick reject: the bounding circle lies wholly outside the wedge's angles.
        let to_c = self.centre - apex;
        let dc = to_c.length();
        if dc > self.radius && half_angle < std::f64::consts::PI {
            let off = to_c.y.atan2(to_c.x) - heading;
            let off = wrap_angle(off).abs();
            if off - (self.radius / dc).asin() > half_angle {
                return false;
            }
        }
        // Neither holds a vertex of the other (the sector's are its apex and
        // the arc's ends, which lie on its boundary): they meet where the
        // outline crosses the sector's boundary, its radial edges or its arc.
        if self
            .pieces
            .iter()
            .any(|c| convex_contains(c.points(), apex))
        {
            return true;
        }
        let (u0, u1) = (
            DVec2::from_angle(heading - half_angle),
            DVec2::from_angle(heading + half_angle),
        );
        let (e0, e1) = (apex + r * u0, apex + r * u1);
        let n = self.vertices.len();
        (0..n).any(|k| {
            let (a, b) = (self.vertices[k], self.vertices[(k + 1) % n]);
            segments_cross(a, b, apex, e0)
                || segments_cross(a, b, apex, e1)
                || crosses_arc(a - apex, b - apex, r, |q| q.dot(dir) >= cos_half * r)
        })
    }
}

/// Whether the segment from `a` to `b` (about the circle's centre) meets the
/// circle of radius `r` at a point `q` with `on_arc(q)`.
#[inline]
fn crosses_arc(a: DVec2, b: DVec2, r: f64, on_arc: impl Fn(DVec2) -> bool) -> bool {
    let d = b - a;
    let (qa, qb, qc) = (d.dot(d), 2.0 * a.dot(d), a.dot(a) - r * r);
    let disc = qb * qb - 4.0 * qa * qc;
    if qa == 0.0 || disc < 0.0 {
        return false;
    }
    let root = disc.sqrt();
    [(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)]
        .into_iter()
        .any(|t| (0.0..=1.0).contains(&t) && on_arc(a + d * t))
}

/// Whether the convex polygon `pts` holds `p` (on no edge's outer side,
/// either winding): what parry's `contains_local_point` answers through GJK.
#[inline]
fn convex_contains(pts: &[DVec2], p: DVec2) -> bool {
    let (mut lo, mut hi) = (0.0_f64, 0.0_f64);
    for (k, &a) in pts.iter().enumerate() {
        let side = (pts[(k + 1) % pts.len()] - a).perp_dot(p - a);
        lo = lo.min(side);
        hi = hi.max(side);
    }
    !pts.is_empty() && (lo >= 0.0 || hi <= 0.0)
}

/// Whether the convex polygon `pts` comes within `r` of `p`: `p` inside it
/// (on no edge's outer side, either winding), or an edge within `r`. Parry's
/// `distance_to_local_point(p, true) <= r` answers the same (the test
/// checks it away from exact ties) through GJK, several times slower on
/// these few edges; squared distances need no root.
#[inline]
fn convex_within(pts: &[DVec2], p: DVec2, r: f64) -> bool {
    let r2 = r * r;
    let (mut lo, mut hi) = (0.0_f64, 0.0_f64);
    for (k, &a) in pts.iter().enumerate() {
        let e = pts[(k + 1) % pts.len()] - a;
        let w = p - a;
        let side = e.perp_dot(w);
        lo = lo.min(side);
        hi = hi.max(side);
        let e2 = e.length_squared();
        let t = if e2 > 0.0 {
            (w.dot(e) / e2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        if (w - e * t).length_squared() <= r2 {
            return true;
        }
    }
    !pts.is_empty() && (lo >= 0.0 || hi <= 0.0)
}

/// Whether a counter-clockwise polygon is convex (no reflex vertex).
fn is_convex(v: &[DVec2]) -> bool {
    let n = v.len();
    (0..n).all(|i| {
        let (a, b, c) = (v[i], v[(i + 1) % n], v[(i + 2) % n]);
        (b - a).perp_dot(c - b) >= 0.0
    })
}
