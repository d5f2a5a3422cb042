//! Scenarios: the TOML file form ([`mod@file`]), its validation into a checked
//! [`Scenario`] (`check`, "parse, don't validate") with errors that name the
//! line (`error`), the start layouts (`starts`) and the built-in scenarios
//! ([`builtin`], [`stress`]). The model's parameter structs live beside the
//! code they configure (`swarm`, `metrics`); this module only reads a file
//! into them.

pub mod builtin;
mod check;
mod error;
pub mod file;
mod incident_file;
pub mod overrides;
pub mod place;
pub mod profile;

pub mod source;
pub mod starts;
pub mod stress;

use crate::metrics::{EventParams, MetricParams};
use crate::swarm::UavState;
use crate::swarm::cell_based::CellParams;
use crate::swarm::dynamics::DynamicsParams;
use crate::swarm::fields::FieldParams;
use crate::swarm::groups::Group;
use crate::swarm::incidents::{Incident, IncidentKind};
use crate::swarm::schedule::{Intervals, ScheduleParams, Scheme};
use crate::swarm::sensing::SensingParams;
use crate::world::World;
pub use error::ScenarioError;
pub use file::ScenarioFile;

/// Largest swarm a scenario may ask for.
pub const MAX_UAVS: usize = 100_000;
/// Largest coverage grid (cells) a scenario may ask for: 4 bytes a cell, so 200 MB.
pub const MAX_CELLS: usize = 50_000_000;
/// Most obstacles a scenario may hold.
pub const MAX_OBSTACLES: usize = 10_000;
/// Most vertices of one obstacle (its checks are quadratic in them).
pub const MAX_VERTICES: usize = 1_000;
/// Most integration steps of a run: the coverage bookkeeping counts steps in
/// 32 bits (4·10⁹ steps of 0.1 s are 12.7 years).
pub const MAX_STEPS: u64 = 4_000_000_000;
/// Shortest time step, s.
pub const MIN_DT: f64 = 1e-3;
/// The cruise speeds a scenario may fly, m/s: fixed-wing UAVs of the article's
/// class (it flies 5 to 20 m/s). The lower bound keeps the time-step rule's
/// step at 0.01 s or more.
pub const SPEED_RANGE: [f64; 2] = [1.0, 100.0];

/// A checked scenario: every value finite and in range, obstacles decomposed,
/// start positions computed and clear. Build one with [`Scenario::from_toml`]
/// or [`Scenario::from_file`]; read it through its methods (it cannot be
/// changed once checked: change its [`ScenarioFile`] and check that).
#[derive(Debug, Clone)]
pub struct Scenario {
    // Each field is read through the method of its name, documented there.
    pub(crate) name: String,
    pub(crate) description: String,
    pub(crate) scheme: Scheme,
    pub(crate) duration: f64,
    pub(crate) dt: f64,
    pub(crate) seed: u64,
    pub(crate) world: World,
    pub(crate) starts: Vec<UavState>,
    pub(crate) dynamics: DynamicsParams,
    pub(crate) sensing: SensingParams,
    pub(crate) fields: FieldParams,
    pub(crate) schedule: ScheduleParams,
    pub(crate) cells: CellParams,
    pub(crate) pattern: crate::swarm::pattern::PatternParams,
    pub(crate) metrics: MetricParams,
    pub(crate) events: EventParams,
    pub(crate) incidents: Vec<Incident>,
    pub(crate) groups: Vec<Group>,
    pub(crate) place: Option<crate::world::geo::LocalFrame>,
    pub(crate) air: Option<crate::air::Air>,
    pub(crate) endurance: Option<crate::swarm::energy::Endurance>,
    pub(crate) wind: Option<crate::swarm::wind::WindParams>,
    pub(crate) comms: Option<crate::swarm::comms::CommsParams>,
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
        check::scenario(file, source_name)
    }

    /// Name, for the viewer and the metrics.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// What it is for.
    pub fn description(&self) -> &str {
        &self.description
    }

    /// The third dimension (docs/MODEL.md §9b), or none: a 2D scenario.
    pub fn air(&self) -> Option<&crate::air::Air> {
        self.air.as_ref()
    }

    /// Its steady wind (`[wind]`, docs/MODEL.md §9e), or none: still air.
    pub fn wind(&self) -> Option<&crate::swarm::wind::WindParams> {
        self.wind.as_ref()
    }

    /// Its links (`[comms]`, docs/MODEL.md §9f), or none: every UAV knows
    /// every other's exact position.
    pub fn comms(&self) -> Option<&crate::swarm::comms::CommsParams> {
        self.comms.as_ref()
    }

    /// Its endurance (`[energy]`, `[[bases]]`, docs/MODEL.md §9d), or none:
    /// UAVs that fly forever.
    pub fn endurance(&self) -> Option<&crate::swarm::energy::Endurance> {
        self.endurance.as_ref()
    }

    /// Where on the Earth its metres lie (`[place]`), if it says.
    pub fn place(&self) -> Option<&crate::world::geo::LocalFrame> {
        self.place.as_ref()
    }

    /// The alterable field's scheme.
    pub fn scheme(&self) -> Scheme {
        self.scheme
    }

    /// Simulated time T, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Step h, s.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Seed of the run's one RNG.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// ROI, entry side and obstacles (no-fly zones among them, with their windows).
    pub fn world(&self) -> &World {
        &self.world
    }

    /// Every UAV's state at t = 0.
    pub fn starts(&self) -> &[UavState] {
        &self.starts
    }

    /// The dynamics.
    pub fn dynamics(&self) -> &DynamicsParams {
        &self.dynamics
    }

    /// The sensors (the reach flown).
    pub fn sensing(&self) -> &SensingParams {
        &self.sensing
    }

    /// The fields (the reaches and gains flown).
    pub fn fields(&self) -> &FieldParams {
        &self.fields
    }

    /// The schedule as the file wrote it.
    pub fn schedule(&self) -> &ScheduleParams {
        &self.schedule
    }

    /// The schedule's intervals over the ROI, s.
    pub fn intervals(&self) -> Intervals {
        self.schedule
            .intervals(self.world.roi.width, self.dynamics.cruise_speed)
    }

    /// The cell-based planner.
    pub fn cells(&self) -> &CellParams {
        &self.cells
    }
    /// How the planned patterns are laid and flown (docs/MODEL.md §4d).
    pub fn pattern(&self) -> &crate::swarm::pattern::PatternParams {
        &self.pattern
    }

    /// Metrics thresholds.
    pub fn metrics(&self) -> &MetricParams {
        &self.metrics
    }

    /// Event thresholds (the near miss filled in).
    pub fn events(&self) -> &EventParams {
        &self.events
    }

    /// What happens mid-mission, in time order.
    pub fn incidents(&self) -> &[Incident] {
        &self.incidents
    }

    /// The groups the file declares (none: one swarm, see [`flown_groups`](Self::flown_groups)).
    pub fn groups(&self) -> &[Group] {
        &self.groups
    }

    /// The same scenario flown with `scheme` (every group's, where it has
    /// groups), checked as a file with that scheme would be: every interval
    /// the scheme uses at least one step, and a scheme that steers the whole
    /// swarm not given to one of several groups.
    pub fn with_scheme(&self, scheme: Scheme) -> Result<Self, ScenarioError> {
        let err = |key: &str, message: String| ScenarioError::Invalid {
            source_name: self.name.clone(),
            line: None,
            key: key.into(),
            message,
        };
        let mut s = self.clone();
        s.scheme = scheme;
        if s.groups.len() > 1 && matches!(scheme, Scheme::CellBased | Scheme::External) {
            return Err(err(
                "scheme",
                format!("`{scheme}` steers the whole swarm: it cannot fly several [[groups]]"),
            ));
        }
        for g in &mut s.groups {
            g.scheme = scheme;
        }
        let speed = s.dynamics.cruise_speed;
        let groups = s.groups.iter().map(|g| g.intervals(speed));
        for t in std::iter::once(s.intervals()).chain(groups) {
            let shortest = t.shortest(scheme);
            if shortest < s.dt {
                return Err(err(
                    "schedule",
                    format!(
                        "`{scheme}` switches every {shortest} s, more often than the step dt_s = {} s",
                        s.dt
                    ),
                ));
            }
        }
        Ok(s)
    }

    /// The same scenario flown for about `duration` s: the nearest whole
    /// number of steps, at least one, at most [`MAX_STEPS`]; incidents
    /// after the new end never happen.
    pub fn with_duration(&self, duration: f64) -> Self {
        let steps = (duration / self.dt).round().clamp(1.0, MAX_STEPS as f64);
        let mut s = self.clone();
        s.duration = steps * self.dt;
        s
    }

    /// Number of UAVs at the start.
    pub fn uavs(&self) -> usize {
        self.starts.len()
    }

    /// Number of UAV ids over the run: those that start and those that join.
    pub fn uav_ids(&self) -> usize {
        self.incidents
            .iter()
            .filter_map(|i| match i.kind {
                IncidentKind::Join { uav, .. } => Some(uav + 1),
                _ => None,
            })
            .fold(self.starts.len(), usize::max)
            .max(self.endurance.as_ref().map_or(0, |e| e.fleet))
    }

    /// The groups as flown: the declared ones, or one group of every UAV
    /// over the whole ROI with the scenario's scheme, entry and schedule.
    pub fn flown_groups(&self) -> Vec<Group> {
        if !self.groups.is_empty() {
            return self.groups.clone();
        }
        vec![Group {
            name: "swarm".into(),
            uavs: 0..self.uav_ids(),
            region: crate::world::Region::whole(self.world.roi),
            entry: self.world.entry,
            scheme: self.scheme,
            schedule: self.schedule.clone(),
        }]
    }

    /// Number of integration steps: `round(T / h)`.
    pub fn steps(&self) -> u64 {
        (self.duration / self.dt).round() as u64
    }
}

impl ScenarioFile {
    /// Parses TOML text into the file form (types and unknown keys checked,
    /// values not yet). A key the text leaves out takes its section's
    /// `Default`: the values flown by default, the fitted ones of
    /// docs/MODEL.md §9a where the fit moved one.
    pub fn from_toml(text: &str, source_name: &str) -> Result<Self, ScenarioError> {
        if text.trim().is_empty() {
            return Err(ScenarioError::Parse {
                source_name: source_name.into(),
                message: "the file is empty (a scenario needs at least `name = \"...\"`)".into(),
            });
        }
        let parse_err = |e: toml::de::Error| ScenarioError::from_toml(&e, text, source_name);
        toml::from_str(text).map_err(parse_err)
    }

    /// Parses a JSON object (a Python dict's `json.dumps`) into the file
    /// form, the defaults under the keys it leaves out, as
    /// [`from_toml`](Self::from_toml) does for text.
    ///
    /// Its errors name the key they are at (`swarm.speed_mps`), never a
    /// place in the JSON text, which its writer never saw; an unknown key
    /// lists the keys its section takes, and names a key of the section that
    /// only adds a unit (`duration` → `duration_s`).
    pub fn from_json(json: &str, source_name: &str) -> Result<Self, ScenarioError> {
        let parse_err = |e: serde_json::Error| ScenarioError::Parse {
            source_name: source_name.into(),
            message: error::without_position(&e),
        };
        let mut de = serde_json::Deserializer::from_str(json);
        let file: Self = serde_path_to_error::deserialize(&mut de)
            .map_err(|e| error::at_json_path(&e, source_name))?;
        // Checked as JSON too: the deserializer above reads a value at a time.
        let _: serde_json::Value = serde_json::from_str(json).map_err(parse_err)?;
        Ok(file)
    }

    /// The file as TOML text.
    pub fn to_toml(&self) -> String {
        // Serialising plain data structs into TOML cannot fail: no maps with non-string keys.
        toml::to_string_pretty(self).unwrap_or_default()
    }
}
