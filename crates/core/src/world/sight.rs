//! What a downward camera sees (docs/MODEL.md §9): its footprint on the
//! ground, and the line of sight over terrain and buildings, each building a
//! prism (an outline in plan between a floor and a top).
//!
//! A ground cell under a building is not surveyed (as a 2D obstacle's cells
//! are not): roofs are not surfaces the coverage counts.

use super::Terrain;
use glam::{DVec2, DVec3};

/// A volume standing on its outline: a building (floor below the ground,
/// top its roof) or a no-fly volume (a floor and a ceiling).
#[derive(Debug, Clone, PartialEq)]
pub struct Prism {
    outline: Vec<DVec2>,
    floor: f64,
    top: f64,
    /// The outline's box.
    lo: DVec2,
    hi: DVec2,
}

impl Prism {
    /// The prism over the simple polygon `outline` (either orientation, at
    /// least 3 vertices) between heights `floor` and `top` (m, `floor <
    /// top`; `f64::NEG_INFINITY` for a building's floor).
    pub fn new(outline: Vec<DVec2>, floor: f64, top: f64) -> Option<Self> {
        let (lo, hi) = outline.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), &v| (lo.min(v), hi.max(v)),
        );
        (outline.len() >= 3 && floor < top && top.is_finite()).then_some(Self {
            outline,
            floor,
            top,
            lo,
            hi,
        })
    }

    /// Its top, m.
    pub fn top(&self) -> f64 {
        self.top
    }
    /// Its floor, m (`−∞` for a building).
    pub fn floor(&self) -> f64 {
        self.floor
    }

    /// Whether `p` (in plan) lies inside the outline (even–odd rule).
    pub fn contains(&self, p: DVec2) -> bool {
        if p.cmplt(self.lo).any() || p.cmpgt(self.hi).any() {
            return false;
        }
        let mut inside = false;
        let n = self.outline.len();
        for k in 0..n {
            let (a, b) = (self.outline[k], self.outline[(k + 1) % n]);
            if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
                inside = !inside;
            }
        }
        inside
    }

    /// Whether the segment from `a` to `b` passes through the prism: its
    /// plan lies inside the outline somewhere that its height is between the
    /// floor and the top.
    pub fn blocks(&self, a: DVec3, b: DVec3) -> bool {
        let (pa, d) = (a.truncate(), (b - a).truncate());
        // Wholly above, below or beside it: no crossing to look for.
        let (plo, phi) = (pa.min(pa + d), pa.max(pa + d));
        if a.z.min(b.z) >= self.top
            || a.z.max(b.z) <= self.floor
            || phi.cmplt(self.lo).any()
            || plo.cmpgt(self.hi).any()
        {
            return false;
        }
        // The part of the segment between the floor and the top: t in (t0, t1).
        let dz = b.z - a.z;
        let (t0, t1) = if dz == 0.0 {
            (0.0, 1.0)
        } else {
            let (u, v) = ((self.floor - a.z) / dz, (self.top - a.z) / dz);
            (u.min(v).max(0.0), u.max(v).min(1.0))
        };
        if t0 >= t1 {
            return false;
        }
        // Between two crossings of the outline the plan is wholly in or out:
        // a crossing inside (t0, t1) enters the outline there; with none, the
        // part is one piece, in or out as its middle is.
        let n = self.outline.len();
        for k in 0..n {
            let (p, q) = (self.outline[k], self.outline[(k + 1) % n]);
            let e = q - p;
            let den = d.perp_dot(e);
            if den == 0.0 {
                continue;
            }
            let t = (p - pa).perp_dot(e) / den;
            let s = (p - pa).perp_dot(d) / den;
            if t > t0 && t < t1 && (0.0..1.0).contains(&s) {
                return true;
            }
        }
        self.contains(pa + d * (0.5 * (t0 + t1)))
    }
}

/// The radius of a downward camera's footprint on flat ground, m: the
/// height above ground times the tangent of its half-angle, capped at
/// `cap_m` (and 0 at or below the ground).
pub fn footprint_radius(agl_m: f64, half_angle_rad: f64, cap_m: f64) -> f64 {
    (agl_m.max(0.0) * half_angle_rad.tan()).min(cap_m)
}

/// The ground and what stands on it, for lines of sight.
#[derive(Debug, Clone)]
pub struct Scene<'a> {
    /// The ground.
    pub terrain: &'a Terrain,
    /// The buildings and volumes.
    pub prisms: &'a [Prism],
}

/// How far above its surface point a ground cell is sighted, m, so that the
/// ray's end does not graze the ground it ends on.
pub const SIGHT_LIFT_M: f64 = 0.01;

impl Scene<'_> {
    /// Whether the segment from `a` to `b` is clear of the ground and of
    /// every prism.
    pub fn clear(&self, a: DVec3, b: DVec3) -> bool {
        self.terrain.clear(a, b) && !self.prisms.iter().any(|p| p.blocks(a, b))
    }

    /// Whether a camera at `eye` (half-angle `half_angle_rad`, footprint
    /// capped at `cap_m`) sees the ground at `cell` (in plan): inside its
    /// footprint, not under a building, and in its line of sight.
    pub fn sees(&self, eye: DVec3, half_angle_rad: f64, cap_m: f64, cell: DVec2) -> bool {
        let ground = self.terrain.height_at(eye.truncate());
        let r = footprint_radius(eye.z - ground, half_angle_rad, cap_m);
        if cell.distance(eye.truncate()) > r || self.prisms.iter().any(|p| p.contains(cell)) {
            return false;
        }
        let target = cell.extend(self.terrain.height_at(cell) + SIGHT_LIFT_M);
        self.clear(eye, target)
    }
}

#[cfg(test)]
mod tests;
