//! Run metrics beyond coverage: the turn counter, the safety monitor (and a
//! 3D run's record of heights), and the run summary written as the metrics JSON.

mod bound;
mod checks;
pub mod clearance;
pub mod event_kind;
pub mod events;
pub mod heights;
pub mod safety;
pub mod separation;
pub mod summary;
pub mod turns;

pub use bound::{Bound, SweepLedger};
pub use event_kind::{EventKind, Sortie};
pub use events::EventParams;
pub use heights::{AirMetrics, AirMonitor};
pub use safety::SafetyMonitor;
pub use summary::{
    CommsMetrics, EnduranceMetrics, Summary, TIMING_KEYS, TimeSample, without_timing,
};
pub use turns::TurnCounter;

/// `[metrics]`: thresholds of the metrics (docs/MODEL.md §5), as the
/// scenario file writes them. `Default` is docs/MODEL.md's.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MetricParams {
    /// τ_age: cells older than this count as stale, s.
    pub age_threshold_s: f64,
    /// d_collide: closer than this is a UAV–UAV collision, m.
    pub collide_distance_m: f64,
    /// Interval of the time series (CSV rows, full age scans), s.
    pub sample_every_s: f64,
    /// A step turns when its rate exceeds this fraction of the largest
    /// ([`turns::TURNING_FRACTION`]).
    pub turn_rate_fraction: f64,
    /// A maneuver ends only after this long below the threshold (0: at
    /// once), so that a turn broken by a short straight counts once, s.
    pub turn_merge_s: f64,
    /// A UAV inside a no-fly zone when it appears has this long (s) to get
    /// out before it counts as an incursion.
    pub no_fly_grace_s: f64,
    /// The span before and after each incident that the metrics JSON compares, s.
    pub incident_window_s: f64,
}

impl Default for MetricParams {
    fn default() -> Self {
        Self {
            age_threshold_s: 600.0,
            collide_distance_m: 5.0,
            sample_every_s: 10.0,
            turn_rate_fraction: turns::TURNING_FRACTION,
            turn_merge_s: 0.0,
            no_fly_grace_s: 60.0,
            incident_window_s: 600.0,
        }
    }
}
