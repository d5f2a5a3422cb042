//! The sections of a scenario file, each the model's own parameter struct
//! (serde with the file's key names and units; `Default` is docs/MODEL.md's),
//! and the names its values take.

pub use crate::metrics::{EventParams, MetricParams};
pub use crate::scenario::starts::StartLayout;
pub use crate::swarm::cell_based::CellParams;
pub use crate::swarm::dynamics::DynamicsParams;
pub use crate::swarm::fields::{FieldParams, FormationLaw, MAX_REACH};
pub use crate::swarm::pattern::PatternParams;
pub use crate::swarm::schedule::{FirstTarget, GoalRule, Intervals, ScheduleParams};
pub use crate::swarm::sensing::{ObstacleSensing, SensingParams};
