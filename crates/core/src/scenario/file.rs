//! The scenario file as written: TOML sections, before validation.
//!
//! Every key but `name` is optional, and its default is taken from the core's
//! parameter structs (`FieldParams::default()` and so on, docs/MODEL.md's values),
//! so there is one source of truth. Unknown keys are rejected by serde. Units
//! are those of the file: metres, seconds, degrees. [`super::Scenario`] is the
//! checked form.

pub use super::incident_file::IncidentFile;
use super::shape;
use crate::metrics::{EventParams, MetricParams};
use crate::named::Named;
use crate::swarm::cell_based::CellParams;
use crate::swarm::dynamics::{DynamicsParams, SPEED_FRACTIONS};
use crate::swarm::fields::FieldParams;
use crate::swarm::schedule::Scheme;
use crate::swarm::sensing::SensingParams;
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
    /// `fixed | to-and-fro | quarter | composite | cell-based`.
    #[serde(default = "d_scheme")]
    pub scheme: String,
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
    pub sensing: SensingFile,
    /// Gains and radii of the four potential fields.
    #[serde(default)]
    pub fields: FieldsFile,
    /// Intervals of the alterable field.
    #[serde(default)]
    pub schedule: ScheduleFile,
    /// The cell-based baseline's constants.
    #[serde(default)]
    pub cells: CellsFile,
    /// Thresholds of the coverage and safety metrics.
    #[serde(default)]
    pub metrics: MetricsFile,
    /// Thresholds of the debugging events.
    #[serde(default)]
    pub events: EventsFile,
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
    pub entry_side: Option<String>,
    /// Its scheme (default: the scenario's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scheme: Option<String>,
    /// Its own `[schedule]` section, whole (default: the scenario's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub schedule: Option<ScheduleFile>,
}

/// `[roi]`: the rectangle `[0, width] × [0, height]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RoiFile {
    /// W.
    pub width_m: f64,
    /// H.
    pub height_m: f64,
    /// `south | east | north | west`: where the UAVs start.
    pub entry_side: String,
    /// Side of a coverage cell.
    pub cell_m: f64,
}

impl Default for RoiFile {
    fn default() -> Self {
        Self {
            width_m: 2000.0,
            height_m: 2000.0,
            entry_side: "west".into(),
            cell_m: 10.0,
        }
    }
}

/// `[swarm]`: number of UAVs and their bank-to-turn dynamics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SwarmFile {
    /// Number of UAVs (default 6, or the number of `starts`).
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
    /// g.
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
    pub start: String,
}

impl Default for SwarmFile {
    fn default() -> Self {
        let d = DynamicsParams::default();
        Self {
            uavs: None,
            speed_mps: d.cruise_speed,
            min_speed_fraction: SPEED_FRACTIONS[0],
            max_speed_fraction: SPEED_FRACTIONS[1],
            bank_max_deg: 30.0,
            speed_gain_per_s: d.speed_gain,
            gravity_mps2: d.gravity,
            spacing_m: None,
            inset_m: 10.0,
            starts: None,
            start: "line".into(),
        }
    }
}

/// `[sensing]`: the downward disk and the forward obstacle sector.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensingFile {
    /// Downward sensor radius Rc.
    pub rc_m: f64,
    /// Forward sensor radius R_sensing (also the obstacle field's ρ0).
    pub obstacle_range_m: f64,
    /// When above 0: the forward sensor's reach follows the speed, ρ0 =
    /// max(`obstacle_range_m`, this many minimum turn radii at v_c), the
    /// obstacle gain η scaled by the cube of the ratio.
    pub obstacle_range_turn_radii: f64,
    /// Forward sector half angle α_s.
    pub obstacle_half_angle_deg: f64,
    /// `sector` (default) or `omni` (a full disk).
    pub obstacle_sensing: String,
}

impl Default for SensingFile {
    fn default() -> Self {
        let d = SensingParams::default();
        Self {
            rc_m: d.rc,
            obstacle_range_m: d.obstacle_range,
            obstacle_range_turn_radii: 0.0,
            obstacle_half_angle_deg: 60.0,
            obstacle_sensing: d.mode.name().into(),
        }
    }
}

/// `[fields]`: docs/MODEL.md §3.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FieldsFile {
    /// k_a, m/s².
    pub goal_gain: f64,
    /// η, m³/s².
    pub obstacle_gain: f64,
    /// F_obs_max, m/s².
    pub obstacle_cap: f64,
    /// Floor of ρ, m.
    pub obstacle_min_distance_m: f64,
    /// B, m³/s².
    pub collision_gain: f64,
    /// R_safe, m.
    pub safe_radius_m: f64,
    /// When above 0: the collision field's reach follows the speed, R_safe =
    /// max(`safe_radius_m`, this many minimum turn radii at v_c), its gain B
    /// scaled by the cube of the ratio (the same field in units of R_safe).
    pub safe_radius_turn_radii: f64,
    /// Cap of the summed collision field, m/s².
    pub collision_cap: f64,
    /// k_f, 1/s².
    pub formation_gain: f64,
    /// R_f, m.
    pub formation_radius_m: f64,
    /// Above 64 UAVs the formation field acts over the UAVs within this range
    /// only; default 2 R_f.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub formation_range_m: Option<f64>,
    /// Above 64 UAVs each UAV's formation field is recomputed once per this
    /// distance flown at the top speed, and held in between (0: every step), m.
    pub formation_refresh_m: f64,
    /// `pull` (attraction beyond R_f) or `spring` (rest length R_f).
    pub formation_law: String,
    /// Within this distance of its goal the goal field falls linearly to 0
    /// (0: constant everywhere), m.
    pub goal_near_m: f64,
}

impl Default for FieldsFile {
    fn default() -> Self {
        let d = FieldParams::default();
        Self {
            goal_gain: d.goal_gain,
            obstacle_gain: d.obstacle_gain,
            obstacle_cap: d.obstacle_cap,
            obstacle_min_distance_m: d.obstacle_min_distance,
            collision_gain: d.collision_gain,
            safe_radius_m: d.safe_radius,
            safe_radius_turn_radii: 0.0,
            collision_cap: d.collision_cap,
            formation_gain: d.formation_gain,
            formation_radius_m: d.formation_radius,
            formation_range_m: None,
            formation_refresh_m: d.formation_refresh,
            formation_law: d.formation_law.name().into(),
            goal_near_m: d.goal_near,
        }
    }
}

/// `[schedule]`: docs/MODEL.md §4. Unset intervals scale with the ROI width and the speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ScheduleFile {
    /// τ_tf, s; default `to_and_fro_crossings` · W / v_c.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub to_and_fro_s: Option<f64>,
    /// τ_q, s; default `quarter_crossings` · W / v_c.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quarter_s: Option<f64>,
    /// τ_tf in crossings of the ROI (W / v_c), when `to_and_fro_s` is unset.
    pub to_and_fro_crossings: f64,
    /// τ_q in crossings of the ROI (W / v_c), when `quarter_s` is unset.
    pub quarter_crossings: f64,
    /// The composite scheme's t1..t4 in crossings of the ROI, when
    /// `composite_s` is unset.
    pub composite_quarter_crossings: f64,
    /// The composite scheme's t5, t6 in crossings of the ROI, when
    /// `composite_s` is unset.
    pub composite_to_and_fro_crossings: f64,
    /// Where the to-and-fro goal lies on its side: `midpoint`, `lanes`,
    /// `per-uav`, `shared-random` or `sweep`.
    pub to_and_fro_goal: String,
    /// Where the quarter goal lies on its side.
    pub quarter_goal: String,
    /// Where the composite goal lies on its side.
    pub composite_goal: String,
    /// The quarter and composite schemes' first target: `neighbour` (side b)
    /// or `far` (side c).
    pub first_target: String,
    /// Lanes of the `sweep` goal rule: a leg's goal one lane over from the last.
    pub sweep_lanes: u32,
    /// t1..t6 of the composite scheme, s; default its crossings' parts
    /// `[composite_quarter ×4, composite_to_and_fro ×2]` · W / v_c.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub composite_s: Option<Vec<f64>>,
    /// Switch early when the centroid nears the target side.
    pub switch_on_arrival: bool,
    /// Distance to the target side that counts as arrival.
    pub arrive_distance_m: f64,
    /// Goal point `[x_m, y_m]` of the `fixed` scheme (default: the opposite side's midpoint).
    #[serde(
        skip_serializing_if = "Option::is_none",
        deserialize_with = "shape::opt_array::<_, 2>"
    )]
    pub fixed_goal: Option<[f64; 2]>,
}

impl Default for ScheduleFile {
    fn default() -> Self {
        let d = crate::swarm::schedule::ScheduleParams::default();
        let c = crate::swarm::schedule::Crossings::default();
        Self {
            to_and_fro_s: None,
            quarter_s: None,
            to_and_fro_crossings: c.to_and_fro,
            quarter_crossings: c.quarter,
            composite_quarter_crossings: c.composite_quarter,
            composite_to_and_fro_crossings: c.composite_to_and_fro,
            to_and_fro_goal: d.goal_rules[0].name().into(),
            quarter_goal: d.goal_rules[1].name().into(),
            composite_goal: d.goal_rules[2].name().into(),
            first_target: d.first_target.name().into(),
            composite_s: None,
            sweep_lanes: d.sweep_lanes,
            switch_on_arrival: d.switch_on_arrival,
            arrive_distance_m: d.arrive_distance,
            fixed_goal: None,
        }
    }
}

/// `[cells]`: the cell-based baseline of docs/MODEL.md §6.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CellsFile {
    /// Side of a coarse cell (default about Rc: `W / round(W / Rc)`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub size_m: Option<f64>,
    /// w_d of the score `age − w_d · d / v_c`.
    pub distance_weight: f64,
    /// Fraction of a target's cells seen in one step that makes it done.
    pub cover_fraction: f64,
    /// A target not done within `timeout_factor · d / v_c + timeout_slack_s` is dropped.
    pub timeout_factor: f64,
    /// See `timeout_factor`.
    pub timeout_slack_s: f64,
    /// The UAVs repel each other.
    pub uav_repulsion: bool,
    /// Every UAV picks its target anew at every step.
    pub repick_every_step: bool,
    /// A UAV may pick a cell another UAV already targets.
    pub shared_targets: bool,
    /// The obstacle field acts on the planner's UAVs.
    pub obstacle_avoidance: bool,
}

impl Default for CellsFile {
    fn default() -> Self {
        let d = CellParams::default();
        Self {
            size_m: d.size,
            distance_weight: d.distance_weight,
            cover_fraction: d.cover_fraction,
            timeout_factor: d.timeout_factor,
            timeout_slack_s: d.timeout_slack,
            uav_repulsion: d.uav_repulsion,
            repick_every_step: d.repick_every_step,
            shared_targets: d.shared_targets,
            obstacle_avoidance: d.obstacle_avoidance,
        }
    }
}

/// `[metrics]`: thresholds of docs/MODEL.md §5.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MetricsFile {
    /// τ_age: cells older than this count as stale.
    pub age_threshold_s: f64,
    /// d_collide: a UAV–UAV collision.
    pub collide_distance_m: f64,
    /// Interval of the time series (CSV rows, full age scans).
    pub sample_every_s: f64,
    /// A step turns when its rate exceeds this fraction of the largest.
    pub turn_rate_fraction: f64,
    /// A maneuver ends only after this long below the threshold (0: at once),
    /// so that a turn broken by a short straight counts once.
    pub turn_merge_s: f64,
    /// A UAV inside a no-fly zone when it appears has this long to get out
    /// before it counts as an incursion.
    pub no_fly_grace_s: f64,
    /// The metrics JSON compares the swarm this long before and after each incident.
    pub incident_window_s: f64,
}

impl Default for MetricsFile {
    fn default() -> Self {
        let d = MetricParams::default();
        Self {
            age_threshold_s: d.age_threshold,
            collide_distance_m: d.collide_distance,
            sample_every_s: d.sample_every,
            turn_rate_fraction: d.turn_rate_fraction,
            turn_merge_s: d.turn_merge,
            no_fly_grace_s: d.no_fly_grace,
            incident_window_s: d.incident_window,
        }
    }
}

/// `[events]`: when the event log reports a near miss, a stuck UAV or an oscillating one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EventsFile {
    /// A near miss: separation below this (default R_safe / 4).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub near_miss_m: Option<f64>,
    /// Stuck: less net progress than `stuck_progress_m` over this window.
    pub stuck_window_s: f64,
    /// See `stuck_window_s`.
    pub stuck_progress_m: f64,
    /// Never stuck within this distance of the goal (of its side).
    pub stuck_arrived_m: f64,
    /// Oscillation: at least `oscillation_flips` sign flips of the bank command within this window.
    pub oscillation_window_s: f64,
    /// See `oscillation_window_s`.
    pub oscillation_flips: u32,
    /// Bank commands below this fraction of γ_max do not count as a side (noise around 0).
    pub oscillation_min_bank_fraction: f64,
    /// A flip counts only from a side held this long (not the field-behind rule's chatter).
    pub oscillation_min_hold_s: f64,
}

impl Default for EventsFile {
    fn default() -> Self {
        let d = EventParams::default();
        Self {
            near_miss_m: None,
            stuck_window_s: d.stuck_window,
            stuck_progress_m: d.stuck_progress,
            stuck_arrived_m: d.stuck_arrived,
            oscillation_window_s: d.oscillation_window,
            oscillation_flips: d.oscillation_flips,
            oscillation_min_bank_fraction: d.oscillation_min_bank,
            oscillation_min_hold_s: d.oscillation_min_hold,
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
}

fn d_scheme() -> String {
    Scheme::Composite.name().into()
}
fn d_duration() -> f64 {
    4800.0
}
fn d_seed() -> u64 {
    1
}
