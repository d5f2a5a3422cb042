//! The swarm core: UAV state, the four potential fields, bank-to-turn dynamics
//! with a joint RK4 step, the alterable-field schedule and the forward sensor.

pub mod cells;
pub mod dynamics;
pub mod fields;
pub mod neighbours;
pub mod schedule;
pub mod sensing;

use crate::scenario::{Scenario, StartLayout};
use glam::DVec2;

/// State of one UAV, `g = (v, θ, x, y)`: speed (m/s), heading (rad, 0 along +x,
/// counter-clockwise positive) and position (m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct UavState {
    /// Speed v.
    pub v: f64,
    /// Heading θ.
    pub theta: f64,
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
}

impl UavState {
    /// Position as a vector.
    #[inline]
    pub fn pos(&self) -> DVec2 {
        DVec2::new(self.x, self.y)
    }

    /// `self + h · d`, component-wise (an RK4 stage).
    #[inline]
    pub fn add_scaled(&self, d: &UavState, h: f64) -> UavState {
        UavState {
            v: self.v + h * d.v,
            theta: self.theta + h * d.theta,
            x: self.x + h * d.x,
            y: self.y + h * d.y,
        }
    }
}

/// The initial line abreast (MODEL.md §7): centred on the entry side's midpoint,
/// `inset` inside the ROI, `spacing` apart along the side, UAV 0 at the end that
/// meets the next side counter-clockwise (the south end of the west side), all at
/// cruise speed heading straight in; or the scenario's explicit `starts`; or,
/// with `start = "grid"`, a lattice over the ROI (see [`grid_starts`]).
pub fn initial_states(s: &Scenario) -> Vec<UavState> {
    if let Some(starts) = &s.starts {
        return starts
            .iter()
            .map(|&[x, y, theta]| UavState {
                v: s.dynamics.cruise_speed,
                theta,
                x,
                y,
            })
            .collect();
    }
    if s.start == StartLayout::Grid {
        return grid_starts(s);
    }
    let roi = s.world.roi;
    let side = s.world.entry;
    let (a, b) = roi.side_ends(side);
    let along = (b - a).normalize(); // counter-clockwise along the side, toward side b
    let inward = side.inward();
    let heading = inward.y.atan2(inward.x);
    let centre = roi.midpoint(side) + inward * s.inset;
    let n = s.uavs;
    (0..n)
        .map(|i| {
            // UAV 0 furthest toward the b end.
            let offset = ((n - 1) as f64 / 2.0 - i as f64) * s.spacing;
            let p = centre + along * offset;
            UavState {
                v: s.dynamics.cruise_speed,
                theta: heading,
                x: p.x,
                y: p.y,
            }
        })
        .collect()
}

/// The `grid` start layout: a square lattice over the ROI, `inset` in from its
/// edges, without the lattice points within R_safe of an obstacle, with the
/// spacing shrunk by 5 % at a time until at least N points are clear; N of
/// them are then taken evenly in row order. Every UAV heads into the ROI from
/// the entry side at cruise speed.
pub fn grid_starts(s: &Scenario) -> Vec<UavState> {
    let roi = s.world.roi;
    let n = s.uavs;
    let inward = s.world.entry.inward();
    let heading = inward.y.atan2(inward.x);
    let margin = s.inset.max(1.0);
    let (w, h) = (
        (roi.width - 2.0 * margin).max(0.0),
        (roi.height - 2.0 * margin).max(0.0),
    );
    let clear = |p: DVec2| {
        s.world.obstacles.iter().all(|o| {
            o.distance_lower_bound(p) >= s.fields.safe_radius
                || o.signed_distance(p) >= s.fields.safe_radius
        })
    };
    let mut spacing = (w * h / n as f64).sqrt().max(1e-3);
    let mut points = Vec::new();
    for _ in 0..200 {
        points.clear();
        let (cols, rows) = ((w / spacing) as usize + 1, (h / spacing) as usize + 1);
        // Centre the lattice in the ROI.
        let x0 = margin + (w - (cols - 1) as f64 * spacing) / 2.0;
        let y0 = margin + (h - (rows - 1) as f64 * spacing) / 2.0;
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
    let m = points.len().max(1);
    (0..n)
        .map(|k| {
            let p = points.get(k * m / n).copied().unwrap_or(DVec2::ZERO);
            UavState {
                v: s.dynamics.cruise_speed,
                theta: heading,
                x: p.x,
                y: p.y,
            }
        })
        .collect()
}

/// Wraps an angle into `(-π, π]`.
///
/// ```
/// use surveil::swarm::wrap_angle;
/// use std::f64::consts::PI;
/// assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
/// assert_eq!(wrap_angle(-PI), PI);
/// assert!((wrap_angle(20.5 * PI) - PI / 2.0).abs() < 1e-9);
/// ```
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    // Headings move by far less than a turn per step: one add is the usual case.
    let r = if a > PI {
        a - TAU
    } else if a <= -PI {
        a + TAU
    } else {
        return a;
    };
    if r > PI || r <= -PI {
        let r = (a + PI).rem_euclid(TAU) - PI;
        if r <= -PI { r + TAU } else { r }
    } else {
        r
    }
}
