//! The scenario file as written: TOML sections, before validation.
//!
//! Every key but `name` is optional. The model's sections (`[sensing]`,
//! `[fields]`, `[schedule]`, `[cells]`, `[metrics]`, `[events]`) are the
//! model's own parameter structs, read by serde with the file's key names and
//! units (metres, seconds, degrees): each default is written once, in its
//! struct's `Default`. Unknown keys are rejected by serde. The checks live in
//! `check` (one function per section); [`super::Scenario`] is the checked form.

pub use super::incident_file::IncidentFile;
use crate::metrics::{EventParams, MetricParams};
use crate::scenario::place::PlaceFile;
use crate::scenario::starts::StartLayout;
use crate::shape;
use crate::swarm::cell_based::CellParams;
use crate::swarm::dynamics::{BANK_MAX_DEG, DynamicsParams, SPEED_FRACTIONS};
use crate::swarm::fields::FieldParams;
use crate::swarm::schedule::{ScheduleParams, Scheme};
use crate::swarm::sensing::SensingParams;
use crate::world::Side;
use serde::{Deserialize, Serialize};

/// One scenario file: a run's world and parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Short name, shown in the viewer and the metrics.
    pub name: String,
    /// Free text: what the scenario is for.
    #[serde(default)]
    pub description: String,
    /// The alterable field's scheme ([`Scheme`]'s names: `composite`,
    /// `to-and-fro`, `quarter`, `fixed`, `cell-based`, `age-seeking`, `external`).
    #[serde(default = "d_scheme")]
    pub scheme: Scheme,
    /// Simulated time, seconds.
    #[serde(default = "d_duration")]
    pub duration_s: f64,
    /// Integration step h, seconds (default: the time-step rule for the cruise
    /// speed, [`DynamicsParams::default_step`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dt_s: Option<f64>,
    /// Seed of the run's one random generator.
    #[serde(default = "d_seed")]
    pub seed: u64,
    /// Region of interest.
    #[serde(default)]
    pub roi: RoiFile,
    /// The UAVs and their dynamics.
    #[serde(default)]
    pub swarm: SwarmFile,
    /// Downward and forward sensors.
    #[serde(default)]
    pub sensing: SensingParams,
    /// Gains and radii of the four potential fields.
    #[serde(default)]
    pub fields: FieldParams,
    /// Intervals of the alterable field.
    #[serde(default)]
    pub schedule: ScheduleParams,
    /// The cell-based baseline's constants.
    #[serde(default)]
    pub cells: CellParams,
    /// How the planned patterns are laid and flown.
    #[serde(default)]
    pub pattern: crate::swarm::pattern::PatternParams,
    /// Thresholds of the coverage and safety metrics.
    #[serde(default)]
    pub metrics: MetricParams,
    /// Thresholds of the debugging events.
    #[serde(default)]
    pub events: EventParams,
    /// Obstacles: simple polygons.
    #[serde(default)]
    pub obstacles: Vec<ObstacleFile>,
    /// What happens mid-mission: UAVs lost or joining, no-fly zones.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub incidents: Vec<IncidentFile>,
    /// Groups, each with its own region and schedule (none: one swarm over
    /// the whole ROI).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub groups: Vec<GroupFile>,
    /// Groups made by tiling the ROI instead of declaring them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub split: Option<SplitFile>,
    /// Where on the Earth the scenario lies (its ROI and buildings from a
    /// GeoJSON file, or only its centre).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub place: Option<PlaceFile>,
    /// Flight at altitude (docs/MODEL.md §9b): its presence makes the
    /// scenario 3D.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub altitude: Option<crate::air::AltitudeParams>,
    /// The ground under a 3D scenario (default: level at 0 m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub terrain: Option<crate::air::TerrainParams>,
    /// A 3D scenario's downward camera (default: the 2D disk of Rc).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera: Option<crate::air::CameraParams>,
    /// Endurance (docs/MODEL.md §9d): its presence gives every UAV a store
    /// that runs down, flown home to a base of `bases` (default: UAVs fly
    /// forever, as in the article).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub energy: Option<crate::swarm::energy::EnergyParams>,
    /// Where UAVs land and turn around (with `[energy]`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub bases: Vec<crate::swarm::energy::BaseParams>,
    /// A steady wind (docs/MODEL.md §9e; default: still air, as in the
    /// article): the UAVs fly through the air and drift with it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind: Option<crate::swarm::wind::WindParams>,
    /// Links between the UAVs (docs/MODEL.md §9f; default: every UAV knows
    /// every other's exact position, as in the article).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub comms: Option<crate::swarm::comms::CommsParams>,
}

/// `[split]`: the ROI tiled into `groups` equal rectangles (rows × columns,
/// as square as the count allows), the UAVs shared among them as evenly as
/// they go, each group with the scenario's scheme, entry side and schedule
/// (docs/MODEL.md §4c).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SplitFile {
    /// How many groups.
    pub groups: u32,
}

/// `[[groups]]`: a group of UAVs with its own region and schedule
/// (docs/MODEL.md §4c).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GroupFile {
    /// Its name (default `group K`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// How many UAVs start in it.
    pub uavs: u32,
    /// Its rectangle `[x0, y0, x1, y1]` in m, inside the ROI (default: the whole ROI).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub region: Option<[f64; 4]>,
    /// The side of its region it enters from (default: `roi.entry_side`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub entry_side: Option<Side>,
    /// Its scheme (default: the scenario's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scheme: Option<Scheme>,
    /// Its own `[schedule]` section, whole (default: the scenario's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub schedule: Option<ScheduleParams>,
}

/// docs/MODEL.md's ROI: a square this many metres on a side.
pub const ROI_SIDE_M: f64 = 2000.0;
/// docs/MODEL.md's swarm: this many UAVs, where neither `swarm.uavs` nor
/// `swarm.starts` says.
pub const DEFAULT_UAVS: u32 = 6;

/// `[roi]`: the rectangle `[0, width] × [0, height]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RoiFile {
    /// The ROI's width W along x, m.
    pub width_m: f64,
    /// The ROI's height H along y, m.
    pub height_m: f64,
    /// `south | east | north | west`: where the UAVs start.
    pub entry_side: Side,
    /// Side of a coverage cell.
    pub cell_m: f64,
}

impl Default for RoiFile {
    fn default() -> Self {
        Self {
            width_m: ROI_SIDE_M,
            height_m: ROI_SIDE_M,
            entry_side: Side::West,
            cell_m: 10.0,
        }
    }
}

impl RoiFile {
    /// Checks the section: the ROI and its cell, of at most
    /// [`MAX_CELLS`](super::MAX_CELLS) cells (4 bytes each).
    pub fn validate(&self) -> Result<(crate::world::Roi, Side, f64), crate::rules::Invalid> {
        use crate::rules::{Invalid, positive};
        let width = positive("width_m", self.width_m)?;
        let height = positive("height_m", self.height_m)?;
        let cell = positive("cell_m", self.cell_m)?;
        let cells = (width / cell).ceil() * (height / cell).ceil();
        if cells > super::MAX_CELLS as f64 {
            return Err(Invalid::new(
                "cell_m",
                format!(
                    "the coverage grid would have {cells:.0} cells, more than the limit of {} \
                     (4 bytes each): use larger cells or a smaller ROI",
                    super::MAX_CELLS
                ),
            ));
        }
        Ok((crate::world::Roi { width, height }, self.entry_side, cell))
    }
}

/// `[swarm]`: number of UAVs and their bank-to-turn dynamics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SwarmFile {
    /// Number of UAVs (default [`DEFAULT_UAVS`], or the number of `starts`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub uavs: Option<u32>,
    /// Cruise speed v_c.
    pub speed_mps: f64,
    /// The speed bounds as fractions of v_c: speed stays in `[min, max] · v_c`.
    pub min_speed_fraction: f64,
    /// See `min_speed_fraction`.
    pub max_speed_fraction: f64,
    /// Maximum bank angle γ_max.
    pub bank_max_deg: f64,
    /// Speed-hold gain k_v, 1/s.
    pub speed_gain_per_s: f64,
    /// Gravity g, m/s².
    pub gravity_mps2: f64,
    /// Spacing of the initial line abreast; default R_safe.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spacing_m: Option<f64>,
    /// Distance of the initial line inside the entry side.
    pub inset_m: f64,
    /// Explicit starts `[x_m, y_m, heading_deg]`, one per UAV, instead of the
    /// line abreast.
    #[serde(
        skip_serializing_if = "Option::is_none",
        deserialize_with = "shape::opt_arrays::<_, 3>"
    )]
    pub starts: Option<Vec<[f64; 3]>>,
    /// Start layout without `starts`: `line` (the line abreast, default) or
    /// `grid` (spread evenly over the ROI, clear of obstacles: large swarms).
    pub start: StartLayout,
}

impl Default for SwarmFile {
    fn default() -> Self {
        let d = DynamicsParams::default();
        Self {
            uavs: None,
            speed_mps: d.cruise_speed,
            min_speed_fraction: SPEED_FRACTIONS[0],
            max_speed_fraction: SPEED_FRACTIONS[1],
            bank_max_deg: BANK_MAX_DEG,
            speed_gain_per_s: d.speed_gain,
            gravity_mps2: d.gravity,
            spacing_m: None,
            inset_m: 10.0,
            starts: None,
            start: StartLayout::Line,
        }
    }
}

/// `[[obstacles]]`: one simple polygon, vertices in metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleFile {
    /// Name, shown in the viewer (default `obstacle-K`).
    #[serde(default)]
    pub name: String,
    /// Vertices `[[x, y], ...]`, either orientation.
    #[serde(deserialize_with = "shape::arrays::<_, 2>")]
    pub vertices: Vec<[f64; 2]>,
    /// 3D only: its height above the ground at its centre, m (a building).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height_m: Option<f64>,
    /// 3D only: its top above the datum, m (instead of `height_m`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub top_m: Option<f64>,
    /// 3D only: the floor of a no-fly volume above the datum, m (with `top_m`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub floor_m: Option<f64>,
}

fn d_scheme() -> Scheme {
    Scheme::Composite
}
fn d_duration() -> f64 {
    4800.0
}
fn d_seed() -> u64 {
    1
}
