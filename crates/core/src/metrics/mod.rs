//! Run metrics beyond coverage: the turn counter, the safety monitor and the
//! run summary written as the metrics JSON.

pub mod clearance;
pub mod event_kind;
pub mod events;
pub mod safety;
pub mod separation;
pub mod summary;
pub mod turns;

pub use event_kind::EventKind;
pub use events::EventParams;
pub use safety::SafetyMonitor;
pub use summary::{Summary, TimeSample};
pub use turns::TurnCounter;

/// Thresholds of the metrics (docs/MODEL.md §5). `Default` is docs/MODEL.md's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MetricParams {
    /// τ_age, s.
    pub age_threshold: f64,
    /// d_collide, m.
    pub collide_distance: f64,
    /// Interval of the time-series samples, s.
    pub sample_every: f64,
    /// A step turns when its rate exceeds this fraction of the largest
    /// ([`turns::TURNING_FRACTION`]).
    pub turn_rate_fraction: f64,
    /// A maneuver ends after this long below the threshold, s (0: at once).
    pub turn_merge: f64,
    /// A UAV inside a no-fly zone when it appears has this long (s) to get
    /// out before it counts as an incursion.
    pub no_fly_grace: f64,
    /// The span before and after each incident that the metrics compare, s.
    pub incident_window: f64,
}

impl Default for MetricParams {
    fn default() -> Self {
        Self {
            age_threshold: 600.0,
            collide_distance: 5.0,
            sample_every: 10.0,
            turn_rate_fraction: turns::TURNING_FRACTION,
            turn_merge: 0.0,
            no_fly_grace: 60.0,
            incident_window: 600.0,
        }
    }
}
