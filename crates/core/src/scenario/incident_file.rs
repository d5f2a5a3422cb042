//! `[[incidents]]` as a scenario file writes them: a tagged enum, so each
//! kind takes exactly its own keys.

use crate::shape;
use serde::{Deserialize, Serialize};

/// `[[incidents]]`: one thing that happens at `at_s`; `kind` says which,
/// and each kind takes its own keys (any other is refused by the parser).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
#[non_exhaustive]
pub enum IncidentFile {
    /// UAV `uav` leaves the mission at `at_s`.
    Lose {
        /// When, s.
        at_s: f64,
        /// The UAV lost.
        uav: u32,
    },
    /// UAV `uav` (a new id, or one lost before) enters at `at_s`.
    Join {
        /// When, s.
        at_s: f64,
        /// The UAV joining.
        uav: u32,
        /// Its start `[x_m, y_m, heading_deg]` (default: the entry side's
        /// midpoint, heading in).
        #[serde(
            default,
            skip_serializing_if = "Option::is_none",
            deserialize_with = "shape::opt_array::<_, 3>"
        )]
        start: Option<[f64; 3]>,
    },
    /// A no-fly zone appears at `at_s`, until `until_s` if given.
    NoFly {
        /// When, s.
        at_s: f64,
        /// Its polygon `[[x, y], ...]`, m.
        #[serde(deserialize_with = "shape::arrays::<_, 2>")]
        vertices: Vec<[f64; 2]>,
        /// When it goes away, s (default: never).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        until_s: Option<f64>,
        /// Its name (default `no-fly-K`).
        #[serde(default, skip_serializing_if = "String::is_empty")]
        name: String,
    },
}

impl IncidentFile {
    /// When it happens, s.
    pub fn at_s(&self) -> f64 {
        match self {
            IncidentFile::Lose { at_s, .. }
            | IncidentFile::Join { at_s, .. }
            | IncidentFile::NoFly { at_s, .. } => *at_s,
        }
    }
}
