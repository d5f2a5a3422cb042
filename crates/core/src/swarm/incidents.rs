//! Incidents: what happens to the swarm mid-mission (the article's
//! robustness argument: "the loss or damage of individual UAV does not
//! affect the performance of the system"). A UAV is lost, a replacement
//! joins, a no-fly zone appears over the region or goes away.

use super::UavState;

/// What happens.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum IncidentKind {
    /// UAV `uav` leaves (shot down, battery, link loss): it no longer flies,
    /// senses, stamps coverage or acts in the others' fields.
    Lose {
        /// Its id.
        uav: usize,
    },
    /// UAV `uav` joins at `start` (a replacement, or a returning UAV).
    Join {
        /// Its id: a new one, or that of a UAV lost before.
        uav: usize,
        /// Where, heading where, how fast.
        start: UavState,
    },
    /// Obstacle `obstacle` (a no-fly zone) appears: sensed and repelled from now on.
    ZoneOn {
        /// Its index in the world's obstacles.
        obstacle: usize,
    },
    /// The zone goes away.
    ZoneOff {
        /// Its index in the world's obstacles.
        obstacle: usize,
    },
}

/// An incident at its time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Incident {
    /// Simulated time, s.
    pub t: f64,
    /// What happens.
    pub kind: IncidentKind,
}

impl IncidentKind {
    /// The kind's name, as scenario files and the metrics JSON spell it.
    pub fn name(&self) -> &'static str {
        match self {
            IncidentKind::Lose { .. } => "lose",
            IncidentKind::Join { .. } => "join",
            IncidentKind::ZoneOn { .. } => "no_fly",
            IncidentKind::ZoneOff { .. } => "no_fly_end",
        }
    }
}
