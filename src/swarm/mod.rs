//! The swarm core: UAV state, the four potential fields, bank-to-turn dynamics
//! with a joint RK4 step, the alterable-field schedule and the forward sensor.

pub mod dynamics;
pub mod fields;
pub mod schedule;
pub mod sensing;

use crate::scenario::Scenario;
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
/// cruise speed heading straight in; or the scenario's explicit `starts`.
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
