//! The scenario file as written: TOML sections with MODEL.md's defaults, before validation.
//!
//! Every key but `name` is optional; unknown keys are rejected by serde. Units are
//! those of the file: metres, seconds, degrees. [`super::Scenario`] is the checked form.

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
    /// `fixed | to-and-fro | quarter | composite`.
    #[serde(default = "d_scheme")]
    pub scheme: String,
    /// Simulated time, seconds.
    #[serde(default = "d_duration")]
    pub duration_s: f64,
    /// Integration step h, seconds.
    #[serde(default = "d_dt")]
    pub dt_s: f64,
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
    /// Thresholds of the coverage and safety metrics.
    #[serde(default)]
    pub metrics: MetricsFile,
    /// Thresholds of the debugging events.
    #[serde(default)]
    pub events: EventsFile,
    /// Obstacles: simple polygons.
    #[serde(default)]
    pub obstacles: Vec<ObstacleFile>,
}

/// `[events]`: when the event log reports a near miss, a stuck UAV or an oscillating one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EventsFile {
    /// A near miss: separation below this (default R_safe / 2).
    pub near_miss_m: Option<f64>,
    /// Stuck: less net progress than `stuck_progress_m` over this window.
    pub stuck_window_s: f64,
    /// See `stuck_window_s`.
    pub stuck_progress_m: f64,
    /// Oscillation: at least `oscillation_flips` sign flips of the bank command within this window.
    pub oscillation_window_s: f64,
    /// See `oscillation_window_s`.
    pub oscillation_flips: u32,
    /// Bank commands below this fraction of γ_max do not count as a side (noise around 0).
    pub oscillation_min_bank_fraction: f64,
}

impl Default for EventsFile {
    fn default() -> Self {
        Self {
            near_miss_m: None,
            stuck_window_s: 60.0,
            stuck_progress_m: 150.0,
            oscillation_window_s: 30.0,
            oscillation_flips: 4,
            oscillation_min_bank_fraction: 0.3,
        }
    }
}

/// `[roi]`: the rectangle `[0, width] × [0, height]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RoiFile {
    pub width_m: f64,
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
    pub uavs: u32,
    /// Cruise speed v_c.
    pub speed_mps: f64,
    /// Maximum bank angle γ_max.
    pub bank_max_deg: f64,
    /// Speed-hold gain k_v, 1/s.
    pub speed_gain_per_s: f64,
    /// g.
    pub gravity_mps2: f64,
    /// Spacing of the initial line abreast; default R_safe.
    pub spacing_m: Option<f64>,
    /// Distance of the initial line inside the entry side.
    pub inset_m: f64,
    /// Explicit starts `[x_m, y_m, heading_deg]`, one per UAV, instead of the
    /// line abreast (`uavs` is then their number).
    pub starts: Option<Vec<[f64; 3]>>,
    /// Start layout without `starts`: `line` (the line abreast, default) or
    /// `grid` (spread evenly over the ROI, clear of obstacles: large swarms).
    pub start: String,
}

impl Default for SwarmFile {
    fn default() -> Self {
        Self {
            uavs: 6,
            speed_mps: 10.0,
            bank_max_deg: 30.0,
            speed_gain_per_s: 4.0,
            gravity_mps2: 9.81,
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
    /// Forward sector half angle α_s.
    pub obstacle_half_angle_deg: f64,
    /// `sector` (default) or `omni` (a full disk).
    pub obstacle_sensing: String,
}

impl Default for SensingFile {
    fn default() -> Self {
        Self {
            rc_m: 70.0,
            obstacle_range_m: 150.0,
            obstacle_half_angle_deg: 60.0,
            obstacle_sensing: "sector".into(),
        }
    }
}

/// `[fields]`: MODEL.md §3.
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
    /// Cap of the summed collision field, m/s².
    pub collision_cap: f64,
    /// k_f, 1/s².
    pub formation_gain: f64,
    /// R_f, m.
    pub formation_radius_m: f64,
    /// Above 64 UAVs the formation field acts over the UAVs within this range
    /// only; default 2 R_f.
    pub formation_range_m: Option<f64>,
}

impl Default for FieldsFile {
    fn default() -> Self {
        Self {
            goal_gain: 2.0,
            obstacle_gain: 1.0e6,
            obstacle_cap: 50.0,
            obstacle_min_distance_m: 0.1,
            collision_gain: 2.0e6,
            safe_radius_m: 150.0,
            collision_cap: 50.0,
            formation_gain: 0.004,
            formation_radius_m: 400.0,
            formation_range_m: None,
        }
    }
}

/// `[schedule]`: MODEL.md §4. Unset intervals scale with the ROI width and the speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct ScheduleFile {
    /// τ_tf; default 0.925 · W / v_c.
    pub to_and_fro_s: Option<f64>,
    /// τ_q; default 0.65 · W / v_c.
    pub quarter_s: Option<f64>,
    /// t1..t6 of the composite scheme; default [τ_q ×4, τ_tf ×2].
    pub composite_s: Option<Vec<f64>>,
    /// Switch early when the centroid nears the target side.
    pub switch_on_arrival: bool,
    /// Distance to the target side that counts as arrival.
    pub arrive_distance_m: Option<f64>,
    /// Goal point `[x_m, y_m]` of the `fixed` scheme (default: the opposite side's midpoint).
    pub fixed_goal: Option<[f64; 2]>,
}

/// `[metrics]`: thresholds of MODEL.md §5.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MetricsFile {
    /// τ_age: cells older than this count as stale.
    pub age_threshold_s: f64,
    /// d_collide: a UAV–UAV collision.
    pub collide_distance_m: f64,
    /// Interval of the time series (CSV rows, full age scans).
    pub sample_every_s: f64,
}

impl Default for MetricsFile {
    fn default() -> Self {
        Self {
            age_threshold_s: 600.0,
            collide_distance_m: 5.0,
            sample_every_s: 10.0,
        }
    }
}

/// `[[obstacles]]`: one simple polygon, vertices in metres.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleFile {
    #[serde(default)]
    pub name: String,
    pub vertices: Vec<[f64; 2]>,
}

fn d_scheme() -> String {
    "composite".into()
}
fn d_duration() -> f64 {
    4800.0
}
fn d_dt() -> f64 {
    0.1
}
fn d_seed() -> u64 {
    1
}
