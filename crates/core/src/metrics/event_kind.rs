//! [`EventKind`]: everything the event log reports, as the monitors find it.

use crate::swarm::schedule::GoalSwitch;

/// A step in a UAV's sortie (docs/MODEL.md §9d): from the warning that its
/// store runs low to its next launch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Sortie {
    /// Its time left on station fell to what a spare needs to replace it:
    /// the spare is called.
    LowEnergy,
    /// Its store fell to what flying home needs plus the reserve: it turns
    /// for its base.
    Returning,
    /// It reached a full base and loiters over it for a charger.
    Holding,
    /// It landed (it leaves the flying swarm).
    Landed,
    /// Its turnaround (recharge or swap) is done: it is ready.
    TurnedAround,
    /// It took off from its base toward the ROI.
    Launched,
    /// It reached the ROI: it counts on station.
    OnStation,
    /// Its store ran out in the air: a failure, it is lost.
    Exhausted,
}

impl Sortie {
    /// The event's name in the log and the metrics JSON.
    pub fn name(self) -> &'static str {
        match self {
            Sortie::LowEnergy => "low_energy",
            Sortie::Returning => "returning",
            Sortie::Holding => "holding",
            Sortie::Landed => "landed",
            Sortie::TurnedAround => "turned_around",
            Sortie::Launched => "launched",
            Sortie::OnStation => "on_station",
            Sortie::Exhausted => "energy_exhausted",
        }
    }
}

/// What happened, for the event log.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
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
    /// A UAV touched the ground (3D, docs/MODEL.md §9b.4): a collision.
    TerrainContact {
        /// The UAV.
        uav: usize,
        /// Its height above the ground then, m (at most 0).
        agl: f64,
    },
    /// A UAV was lost (an incident).
    UavLost {
        /// The UAV.
        uav: usize,
    },
    /// A UAV joined (an incident).
    UavJoined {
        /// The UAV.
        uav: usize,
    },
    /// A no-fly zone appeared (an incident).
    ZoneOn {
        /// The zone's index among the obstacles.
        zone: usize,
        /// UAVs inside it when it appeared.
        caught: usize,
    },
    /// A no-fly zone went away (an incident).
    ZoneOff {
        /// The zone's index among the obstacles.
        zone: usize,
    },
    /// A UAV caught inside a zone that appeared over it got out.
    ZoneExit {
        /// The UAV.
        uav: usize,
        /// The zone's index among the obstacles.
        zone: usize,
        /// How long it took, s.
        after: f64,
    },
    /// A step of a UAV's sortie (`[energy]`, docs/MODEL.md §9d).
    Sortie {
        /// The UAV.
        uav: usize,
        /// Which step.
        what: Sortie,
    },
    /// A UAV lost its link with a neighbour, or regained it (`[comms]`,
    /// docs/MODEL.md §9f).
    Link {
        /// The UAV that stopped (or started again) hearing.
        a: usize,
        /// The neighbour it hears from.
        b: usize,
        /// Lost (false: regained).
        lost: bool,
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
            EventKind::TerrainContact { .. } => "terrain_contact",
            EventKind::UavLost { .. } => "uav_lost",
            EventKind::UavJoined { .. } => "uav_joined",
            EventKind::ZoneOn { .. } => "no_fly_on",
            EventKind::ZoneOff { .. } => "no_fly_off",
            EventKind::ZoneExit { .. } => "no_fly_exit",
            EventKind::Sortie { what, .. } => what.name(),
            EventKind::Link { lost: true, .. } => "link_lost",
            EventKind::Link { lost: false, .. } => "link_regained",
        }
    }
}

impl EventKind {
    /// Whether it is an incident of the scenario (loss, join, zone), not something a monitor found.
    pub fn is_incident(&self) -> bool {
        matches!(
            self,
            EventKind::UavLost { .. }
                | EventKind::UavJoined { .. }
                | EventKind::ZoneOn { .. }
                | EventKind::ZoneOff { .. }
        )
    }

    /// The same event with every UAV number passed through `f` (the monitors
    /// number UAVs by their place in the flying swarm; the log by their id).
    pub fn map_uavs(self, f: impl Fn(usize) -> usize) -> Self {
        match self {
            EventKind::Collision { a, b, distance } => EventKind::Collision {
                a: f(a),
                b: f(b),
                distance,
            },
            EventKind::NearMiss { a, b, distance } => EventKind::NearMiss {
                a: f(a),
                b: f(b),
                distance,
            },
            EventKind::Stuck { uav, progress } => EventKind::Stuck {
                uav: f(uav),
                progress,
            },
            EventKind::Escape { uav, after } => EventKind::Escape { uav: f(uav), after },
            EventKind::Oscillation { uav, flips } => EventKind::Oscillation { uav: f(uav), flips },
            EventKind::Incursion { uav, obstacle } => EventKind::Incursion {
                uav: f(uav),
                obstacle,
            },
            EventKind::TerrainContact { uav, agl } => {
                EventKind::TerrainContact { uav: f(uav), agl }
            }
            EventKind::ZoneExit { uav, zone, after } => EventKind::ZoneExit {
                uav: f(uav),
                zone,
                after,
            },
            other => other,
        }
    }

    /// The UAVs the event is about: one, or a pair.
    pub fn uavs(&self) -> (Option<usize>, Option<usize>) {
        match *self {
            EventKind::SchemeSwitch(_) | EventKind::ZoneOn { .. } | EventKind::ZoneOff { .. } => {
                (None, None)
            }
            EventKind::Collision { a, b, .. }
            | EventKind::NearMiss { a, b, .. }
            | EventKind::Link { a, b, .. } => (Some(a), Some(b)),
            EventKind::Stuck { uav, .. }
            | EventKind::Escape { uav, .. }
            | EventKind::Oscillation { uav, .. }
            | EventKind::Incursion { uav, .. }
            | EventKind::TerrainContact { uav, .. }
            | EventKind::UavLost { uav }
            | EventKind::UavJoined { uav }
            | EventKind::ZoneExit { uav, .. }
            | EventKind::Sortie { uav, .. } => (Some(uav), None),
        }
    }
}
