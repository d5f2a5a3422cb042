//! The swarm core, the model of docs/MODEL.md §2–4 and §6: UAV state, the four
//! potential fields, bank-to-turn dynamics with a joint RK4 step, the
//! alterable-field schedule and its schemes, the forward sensor, the neighbour
//! grid and pair list of large swarms, the cell-based planner and the planned
//! patterns' geometry. Each file owns the
//! parameters of what it computes, with docs/MODEL.md's values as their `Default`.

pub(crate) mod age_seeking;
pub mod believed;
pub(crate) mod cell_based;
mod checks;
pub mod comms;
pub mod dynamics;
pub mod energy;
pub mod fields;
pub mod group_cells;
pub mod groups;
pub mod gust;
pub(crate) mod incidents;
pub(crate) mod large_swarm;
pub(crate) mod neighbours;
pub mod pattern;
pub mod schedule;
pub mod sensing;
#[cfg(test)]
mod tests;
pub mod turbulence;
pub mod wind;

pub use neighbours::ALL_PAIRS_MAX;

use glam::DVec2;

/// State of one UAV, `g = (v, θ, x, y)`: speed (m/s), heading (rad, 0 along +x,
/// counter-clockwise positive) and position (m).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct UavState {
    /// Speed v.
    pub v: f64,
    /// Heading θ.
    pub theta: f64,
    /// Position along the ROI's width (east), m.
    pub x: f64,
    /// Position along the ROI's height (north), m.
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
