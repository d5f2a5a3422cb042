//! Run metrics beyond coverage: the turn counter, the safety monitor and the
//! run summary written as the metrics JSON.

pub mod event_kind;
pub mod events;
pub mod safety;
pub mod summary;
pub mod turns;

pub use safety::SafetyMonitor;
pub use summary::{Summary, TimeSample};
pub use turns::TurnCounter;
