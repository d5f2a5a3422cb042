//! A closed path flown again and again: a polyline with its arc lengths, a
//! point at any arc length, and the arc of the nearest point.

use glam::DVec2;

/// A closed polyline: the last vertex joins the first.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ClosedPath {
    points: Vec<DVec2>,
    /// Arc length at each vertex; `arc[n]` is the whole length.
    arc: Vec<f64>,
}

impl ClosedPath {
    /// The path through `points` and back to the first (repeats dropped).
    pub fn new(points: Vec<DVec2>) -> Self {
        let mut pts: Vec<DVec2> = Vec::with_capacity(points.len());
        for p in points {
            if pts.last().is_none_or(|q| q.distance(p) > 1e-9) {
                pts.push(p);
            }
        }
        while pts.len() > 1 && pts[0].distance(pts[pts.len() - 1]) <= 1e-9 {
            pts.pop();
        }
        let mut arc = Vec::with_capacity(pts.len() + 1);
        let mut acc = 0.0;
        for (k, p) in pts.iter().enumerate() {
            arc.push(acc);
            acc += p.distance(pts[(k + 1) % pts.len()]);
        }
        arc.push(acc);
        Self { points: pts, arc }
    }

    /// The vertices, in order.
    pub fn points(&self) -> &[DVec2] {
        &self.points
    }

    /// The arc length at vertex `k`, m.
    pub fn arc_at(&self, k: usize) -> f64 {
        self.arc[k]
    }

    /// The whole length, m.
    pub fn length(&self) -> f64 {
        self.arc.last().copied().unwrap_or(0.0)
    }

    /// The point at arc length `s` (taken modulo the length).
    pub fn at(&self, s: f64) -> DVec2 {
        let n = self.points.len();
        let len = self.length();
        if n == 0 {
            return DVec2::ZERO;
        }
        if n == 1 || len <= 0.0 {
            return self.points[0];
        }
        let s = s.rem_euclid(len);
        // The segment k with arc[k] ≤ s < arc[k + 1].
        let k = self
            .arc
            .partition_point(|&a| a <= s)
            .saturating_sub(1)
            .min(n - 1);
        let (a, b) = (self.points[k], self.points[(k + 1) % n]);
        let seg = self.arc[k + 1] - self.arc[k];
        if seg <= 0.0 {
            a
        } else {
            a.lerp(b, (s - self.arc[k]) / seg)
        }
    }

    /// The arc length of the point of the path nearest `p` among the
    /// segments whose arc lies within `window` of `near` (modulo the
    /// length; the whole path with `window` at least half of it).
    pub fn nearest_arc(&self, p: DVec2, near: f64, window: f64) -> f64 {
        let n = self.points.len();
        let len = self.length();
        if n < 2 || len <= 0.0 {
            return 0.0;
        }
        let (mut best, mut best_d) = (near, f64::INFINITY);
        // The segments whose arcs meet [near − window, near + window]
        // (around the loop), found by bisection: O(log n + those).
        let (one, two) = if window >= 0.5 * len {
            (0..n, 0..0)
        } else {
            let (lo, hi) = (
                (near - window).rem_euclid(len),
                (near + window).rem_euclid(len),
            );
            let first = |s: f64| {
                self.arc
                    .partition_point(|&a| a <= s)
                    .saturating_sub(1)
                    .min(n - 1)
            };
            let last = |s: f64| self.arc.partition_point(|&a| a < s).clamp(1, n);
            if lo <= hi {
                (first(lo)..last(hi), 0..0)
            } else {
                (first(lo)..n, 0..last(hi))
            }
        };
        for k in one.chain(two) {
            let (a0, a1) = (self.arc[k], self.arc[k + 1]);
            let (a, b) = (self.points[k], self.points[(k + 1) % n]);
            let ab = b - a;
            let u = if ab.length_squared() > 0.0 {
                ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let d = p.distance_squared(a + ab * u);
            if d < best_d {
                best_d = d;
                best = a0 + u * (a1 - a0);
            }
        }
        best
    }
}
