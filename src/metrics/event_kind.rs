//! [`EventKind`]: everything the event log reports, as the monitors find it.

use crate::swarm::schedule::GoalSwitch;

/// What happened, for the event log.
#[derive(Debug, Clone, PartialEq)]
pub enum EventKind {
    /// The goal switched to another side.
    SchemeSwitch(GoalSwitch),
    /// Two UAVs came within d_collide.
    Collision {
        /// First UAV.
        a: usize,
        /// Second UAV.
        b: usize,
        /// Their distance, m.
        distance: f64,
    },
    /// Two UAVs came within the near-miss distance.
    NearMiss {
        /// First UAV.
        a: usize,
        /// Second UAV.
        b: usize,
        /// Their distance, m.
        distance: f64,
    },
    /// A UAV made too little net progress over the stuck window.
    Stuck {
        /// The UAV.
        uav: usize,
        /// Net progress over the window, m.
        progress: f64,
    },
    /// A stuck UAV got free.
    Escape {
        /// The UAV.
        uav: usize,
        /// How long it was stuck, s.
        after: f64,
    },
    /// A UAV's bank command flipped side repeatedly.
    Oscillation {
        /// The UAV.
        uav: usize,
        /// Flips within the window.
        flips: usize,
    },
    /// A UAV entered an obstacle.
    Incursion {
        /// The UAV.
        uav: usize,
        /// The obstacle's index.
        obstacle: usize,
    },
}

impl EventKind {
    /// Short kind name, as counted in the metrics JSON's `events`.
    pub fn name(&self) -> &'static str {
        match self {
            EventKind::SchemeSwitch(_) => "scheme_switch",
            EventKind::Collision { .. } => "collision",
            EventKind::NearMiss { .. } => "near_miss",
            EventKind::Stuck { .. } => "stuck",
            EventKind::Escape { .. } => "escape",
            EventKind::Oscillation { .. } => "oscillation",
            EventKind::Incursion { .. } => "incursion",
        }
    }
}

impl EventKind {
    /// The UAVs the event is about: one, or a pair.
    pub fn uavs(&self) -> (Option<usize>, Option<usize>) {
        match *self {
            EventKind::SchemeSwitch(_) => (None, None),
            EventKind::Collision { a, b, .. } | EventKind::NearMiss { a, b, .. } => {
                (Some(a), Some(b))
            }
            EventKind::Stuck { uav, .. }
            | EventKind::Escape { uav, .. }
            | EventKind::Oscillation { uav, .. }
            | EventKind::Incursion { uav, .. } => (Some(uav), None),
        }
    }
}
