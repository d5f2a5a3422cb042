//! Scenarios: the TOML file format ([`file`]), its validation into a checked
//! [`Scenario`] ("parse, don't validate"), and the built-in scenarios ([`builtin`]).

pub mod builtin;
pub mod file;
pub mod stress;
mod validate;

use crate::world::World;
pub use file::ScenarioFile;
use std::fmt;
use std::str::FromStr;

/// Largest swarm a scenario may ask for.
pub const MAX_UAVS: usize = 20_000;
/// Largest coverage grid (cells) a scenario may ask for: 4 bytes a cell, so 200 MB.
pub const MAX_CELLS: usize = 50_000_000;

/// How the attractive field's orientation is altered (MODEL.md §4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Scheme {
    /// The conventional field: one goal, the opposite side's midpoint.
    Fixed,
    /// Opposite side, entry side, opposite side, ...
    ToAndFro,
    /// b, c, d, a, b, ... (the four sides counter-clockwise from the entry side's neighbour).
    Quarter,
    /// b, c, d, a, c, a, repeated, with goal points drawn along each side.
    Composite,
    /// The baseline of MODEL.md §6: each UAV flies to the coarse cell with the
    /// best age-minus-distance score (Nigam-style; see [`crate::swarm::cells`]).
    CellBased,
}

impl Scheme {
    /// Every scheme, in the order the article presents them.
    pub const ALL: [Scheme; 5] = [
        Scheme::Fixed,
        Scheme::ToAndFro,
        Scheme::Quarter,
        Scheme::Composite,
        Scheme::CellBased,
    ];

    /// The name used in files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Scheme::Fixed => "fixed",
            Scheme::ToAndFro => "to-and-fro",
            Scheme::Quarter => "quarter",
            Scheme::Composite => "composite",
            Scheme::CellBased => "cell-based",
        }
    }
}

impl fmt::Display for Scheme {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Scheme {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Scheme::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown scheme `{s}` (expected fixed, to-and-fro, quarter, composite or cell-based)"
                )
            })
    }
}

/// Which obstacles the forward sensor sees.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObstacleSensing {
    /// The paper's sector: radius R_sensing, half angle α_s about the heading.
    Sector,
    /// A full disk of radius R_sensing, for comparison.
    Omni,
}

/// Fixed-wing bank-to-turn dynamics (MODEL.md §2), SI units, radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicsParams {
    /// Cruise speed v_c, m/s.
    pub cruise_speed: f64,
    /// Speed bounds, `[0.6, 1.4] · v_c`.
    pub min_speed: f64,
    /// See `min_speed`.
    pub max_speed: f64,
    /// tan γ_max.
    pub tan_bank_max: f64,
    /// Speed-hold gain k_v, 1/s.
    pub speed_gain: f64,
    /// g, m/s².
    pub gravity: f64,
}

impl DynamicsParams {
    /// The largest turn rate at speed `v`: g tan γ_max / v.
    pub fn max_turn_rate(&self, v: f64) -> f64 {
        self.gravity * self.tan_bank_max / v
    }
    /// Minimum turn radius at speed `v`: v² / (g tan γ_max).
    pub fn min_turn_radius(&self, v: f64) -> f64 {
        v * v / (self.gravity * self.tan_bank_max)
    }
}

/// Sensors (MODEL.md §3 and §5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensingParams {
    /// Downward disk radius Rc, m.
    pub rc: f64,
    /// Forward sensor radius R_sensing = ρ0, m.
    pub obstacle_range: f64,
    /// Forward sector half angle α_s, rad.
    pub half_angle: f64,
    /// Sector or omni.
    pub mode: ObstacleSensing,
}

/// Gains and radii of the four fields (MODEL.md §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldParams {
    /// k_a, m/s².
    pub goal_gain: f64,
    /// η, m³/s².
    pub obstacle_gain: f64,
    /// Cap of the summed obstacle field, m/s².
    pub obstacle_cap: f64,
    /// Floor of ρ, m.
    pub obstacle_min_distance: f64,
    /// B, m³/s².
    pub collision_gain: f64,
    /// R_safe, m.
    pub safe_radius: f64,
    /// Cap of the summed collision field, m/s².
    pub collision_cap: f64,
    /// k_f, 1/s².
    pub formation_gain: f64,
    /// R_f, m.
    pub formation_radius: f64,
    /// Reach of the formation field above
    /// [`ALL_PAIRS_MAX`](crate::swarm::neighbours::ALL_PAIRS_MAX) UAVs, m.
    pub formation_range: f64,
}

/// Intervals of the alterable field (MODEL.md §4), seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct ScheduleParams {
    /// τ_tf.
    pub to_and_fro: f64,
    /// τ_q.
    pub quarter: f64,
    /// t1..t6.
    pub composite: [f64; 6],
    /// Switch early when the centroid comes within `arrive_distance` of the target side.
    pub switch_on_arrival: bool,
    /// m.
    pub arrive_distance: f64,
    /// Goal of the fixed scheme (`None`: the opposite side's midpoint).
    pub fixed_goal: Option<[f64; 2]>,
}

/// Where the UAVs start when the scenario lists no explicit starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StartLayout {
    /// The line abreast of MODEL.md §7 along the entry side.
    Line,
    /// A square lattice over the whole ROI, lattice points within R_safe of an
    /// obstacle left out, heading into the ROI from the entry side.
    Grid,
}

/// Thresholds of the metrics (MODEL.md §5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MetricParams {
    /// τ_age, s.
    pub age_threshold: f64,
    /// d_collide, m.
    pub collide_distance: f64,
    /// Interval of the time-series samples, s.
    pub sample_every: f64,
}

/// Thresholds of the debugging events (issue-level detail in [`crate::metrics::events`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventParams {
    /// Near-miss separation, m.
    pub near_miss: f64,
    /// Stuck window, s.
    pub stuck_window: f64,
    /// Least net progress over the window, m.
    pub stuck_progress: f64,
    /// Oscillation window, s.
    pub oscillation_window: f64,
    /// Bank sign flips within the window that make an oscillation.
    pub oscillation_flips: u32,
    /// Smallest |tan γ| / tan γ_max that counts as banking to a side.
    pub oscillation_min_bank: f64,
}

/// A checked scenario: every value finite and in range, obstacles decomposed,
/// start positions clear. Build one with [`Scenario::from_toml`] or
/// [`Scenario::from_file`].
#[derive(Debug, Clone)]
pub struct Scenario {
    /// Name, for the viewer and the metrics.
    pub name: String,
    /// What it is for.
    pub description: String,
    /// The alterable field's scheme.
    pub scheme: Scheme,
    /// Simulated time T, s.
    pub duration: f64,
    /// Step h, s.
    pub dt: f64,
    /// Seed of the run's one RNG.
    pub seed: u64,
    /// ROI, entry side and obstacles.
    pub world: World,
    /// Number of UAVs.
    pub uavs: usize,
    /// Spacing of the initial line abreast, m.
    pub spacing: f64,
    /// Explicit starts `(x, y, heading rad)`, replacing the line abreast.
    pub starts: Option<Vec<[f64; 3]>>,
    /// Start layout when there are no explicit starts.
    pub start: StartLayout,
    /// Inset of the initial line from the entry side, m.
    pub inset: f64,
    /// Dynamics.
    pub dynamics: DynamicsParams,
    /// Sensors.
    pub sensing: SensingParams,
    /// Fields.
    pub fields: FieldParams,
    /// Schedule.
    pub schedule: ScheduleParams,
    /// Metrics thresholds.
    pub metrics: MetricParams,
    /// Event thresholds.
    pub events: EventParams,
}

/// Why a scenario was rejected: where, which key, what is wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    /// The text is not TOML of the scenario's shape (the message names the line).
    #[error("{source_name}: {message}")]
    Parse {
        /// File name or built-in name.
        source_name: String,
        /// The parser's message, with line and column.
        message: String,
    },
    /// A value is out of range or inconsistent.
    #[error("{source_name}{}: `{key}`: {message}", .line.map(|l| format!(":{l}")).unwrap_or_default())]
    Invalid {
        /// File name or built-in name.
        source_name: String,
        /// Line of the key in the file, where it is written there.
        line: Option<usize>,
        /// Dotted key, e.g. `swarm.speed_mps` or `obstacles[2].vertices`.
        key: String,
        /// What is wrong, and what is allowed.
        message: String,
    },
    /// No built-in scenario of that name.
    #[error("no scenario file or built-in scenario named `{name}` (built-in: {known})")]
    Unknown {
        /// What was asked for.
        name: String,
        /// The built-in names, comma separated.
        known: String,
    },
}

impl Scenario {
    /// Parses and validates TOML text; `source_name` (a path or a built-in name)
    /// prefixes every error, and a rejected value names its line.
    pub fn from_toml(text: &str, source_name: &str) -> Result<Self, ScenarioError> {
        let file = ScenarioFile::from_toml(text, source_name)?;
        Self::from_file(&file, source_name).map_err(|e| e.with_line_from(text))
    }

    /// Validates a parsed file.
    pub fn from_file(file: &ScenarioFile, source_name: &str) -> Result<Self, ScenarioError> {
        validate::validate(file, source_name)
    }

    /// Number of integration steps: `round(T / h)`.
    pub fn steps(&self) -> u64 {
        (self.duration / self.dt).round() as u64
    }
}

impl ScenarioError {
    /// Adds the line of the rejected key, found in the file's `text`, to an `Invalid` error.
    pub fn with_line_from(self, text: &str) -> Self {
        match self {
            ScenarioError::Invalid {
                source_name,
                line: None,
                key,
                message,
            } => {
                let line = locate(text, &key);
                ScenarioError::Invalid {
                    source_name,
                    line,
                    key,
                    message,
                }
            }
            other => other,
        }
    }
}

/// The 1-based line where a dotted key (`swarm.speed_mps`, `obstacles[2].vertices`,
/// `schedule.composite_s[1]`) is set in TOML text, if it is written there.
fn locate(text: &str, key: &str) -> Option<usize> {
    let strip_index = |s: &str| s.split('[').next().unwrap_or(s).to_string();
    let parts: Vec<&str> = key.split('.').collect();
    let (section, name) = match parts.as_slice() {
        // `obstacles[2]`: the table itself.
        [table] if table.contains('[') => (Some(*table), String::new()),
        [name] => (None, strip_index(name)),
        [section, name, ..] => (Some(*section), strip_index(name)),
        [] => return None,
    };
    // `obstacles[2]` is the third `[[obstacles]]` table.
    let (table, nth) = match section {
        Some(sec) if sec.contains('[') => {
            let t = strip_index(sec);
            let n = sec
                .split('[')
                .nth(1)?
                .trim_end_matches(']')
                .parse::<usize>()
                .ok()?;
            (Some(t), n)
        }
        Some(sec) => (Some(sec.to_string()), 0),
        None => (None, 0),
    };
    let mut current: Option<String> = None;
    let mut seen = 0usize;
    let mut in_target = table.is_none();
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        if l.starts_with('[') {
            let header = l.trim_matches(|c| c == '[' || c == ']').trim().to_string();
            let array = l.starts_with("[[");
            if current.as_deref() == Some(header.as_str()) && array {
                seen += 1;
            } else {
                seen = 0;
            }
            current = Some(header);
            in_target = table.as_deref() == current.as_deref() && seen == nth;
            if in_target && table.is_some() && name.is_empty() {
                return Some(i + 1);
            }
            continue;
        }
        if !in_target {
            continue;
        }
        let Some((k, _)) = l.split_once('=') else {
            continue;
        };
        if k.trim() == name {
            return Some(i + 1);
        }
    }
    // The key is not written (a default, or the whole section): point at the section.
    let table = table?;
    text.lines()
        .position(|l| l.trim().trim_matches(|c| c == '[' || c == ']').trim() == table)
        .map(|i| i + 1)
}

impl ScenarioFile {
    /// Parses TOML text into the file form (types and unknown keys checked, values not yet).
    pub fn from_toml(text: &str, source_name: &str) -> Result<Self, ScenarioError> {
        if text.trim().is_empty() {
            return Err(ScenarioError::Parse {
                source_name: source_name.into(),
                message: "the file is empty (a scenario needs at least `name = \"...\"`)".into(),
            });
        }
        toml::from_str(text).map_err(|e| ScenarioError::Parse {
            source_name: source_name.into(),
            message: one_paragraph(&e.to_string()),
        })
    }

    /// The file as TOML text.
    pub fn to_toml(&self) -> String {
        // Serialising plain data structs into TOML cannot fail: no maps with non-string keys.
        toml::to_string_pretty(self).unwrap_or_default()
    }
}

/// Folds the TOML crate's multi-line report (with its source excerpt) into a short message.
fn one_paragraph(msg: &str) -> String {
    let mut lines = msg.lines().filter(|l| !l.trim().is_empty());
    let head = lines.next().unwrap_or("").trim().to_string();
    let tail: Vec<&str> = lines
        .filter(|l| !l.trim_start().starts_with('|') && !l.contains('^'))
        .filter(|l| !l.trim_start().starts_with(char::is_numeric))
        .map(str::trim)
        .collect();
    if tail.is_empty() {
        head
    } else {
        format!("{head}: {}", tail.join(" "))
    }
}
