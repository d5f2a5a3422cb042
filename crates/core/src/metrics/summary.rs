//! The run summary (the `--metrics` JSON) and the time-series rows
//! (the `--timeseries` CSV): the contracts of docs/ARCHITECTURE.md §5.1 and
//! §5.2, which scripts read.

use serde::Serialize;
use std::collections::BTreeMap;

/// What a run measured. Serialises to the metrics JSON that scripts read: one flat
/// object, SI units, fractions in 0..1; the groups are flattened into it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct Summary {
    /// Which run: the scenario, the scheme and the values that set it up.
    #[serde(flatten)]
    pub run: RunId,
    /// What the swarm saw: coverage, sensed area, the age map, revisit gaps (docs/MODEL.md §5).
    #[serde(flatten)]
    pub cover: CoverMetrics,
    /// The ~90° and ~180° turns of each UAV (docs/MODEL.md §5).
    #[serde(flatten)]
    pub turns: TurnMetrics,
    /// How safely it flew: separation, clearance, collisions, incursions, the bank and turn-rate records (docs/MODEL.md §5).
    #[serde(flatten)]
    pub safety: SafetyMetrics,
    /// A 3D run's heights, ground contacts and hidden footprint (docs/MODEL.md
    /// §9b.4; absent for a 2D scenario).
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub air: Option<crate::metrics::AirMetrics>,
    /// A fleet's watch with endurance (docs/MODEL.md §9d; absent without
    /// `[energy]`).
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub endurance: Option<EnduranceMetrics>,
    /// What the links between the UAVs did (docs/MODEL.md §9f; absent
    /// without `[comms]`).
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub comms: Option<CommsMetrics>,
    /// Events by kind.
    pub events: BTreeMap<String, u64>,
    /// UAVs lost during the run (incidents).
    pub uavs_lost: u64,
    /// UAVs that joined during the run (incidents).
    pub uavs_joined: u64,
    /// The incidents, in the order they happened.
    pub incidents: Vec<IncidentRecord>,
    /// The run cut at its incidents (one phase when there is none).
    pub phases: Vec<PhaseSummary>,
    /// Each declared group's region and what it saw there (absent for a
    /// scenario without `[[groups]]`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub groups: Vec<GroupSummary>,
    /// How long it took (the only keys that differ between runs of the same model).
    #[serde(flatten)]
    pub timing: Timing,
    /// The run was stopped before its end (Ctrl-C).
    pub interrupted: bool,
}

/// What a fleet with endurance kept up (docs/MODEL.md §9d).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct EnduranceMetrics {
    /// Airframes in all.
    pub fleet: usize,
    /// UAVs wanted over the ROI.
    pub on_station_target: usize,
    /// The share of the steps with at least `on_station_target` UAVs on
    /// mission over the ROI.
    pub on_station_fraction: f64,
    /// The fewest UAVs on mission over the ROI after any step.
    pub on_station_min: usize,
    /// Launches from the bases.
    pub sorties: u64,
    /// The energy drawn by every airframe, Wh.
    pub energy_used_wh: f64,
    /// UAVs whose store ran out in the air (a failure).
    pub energy_exhausted: u64,
    /// UAVs that turned home and were replaced on station.
    pub handovers: u64,
    /// The map's mean age when a replacement came on station less when the
    /// UAV it replaced turned home, averaged over the handovers, s.
    pub handover_age_cost_s: Option<f64>,
    /// A full store's flight at cruise down to the reserve, s (E of the bound).
    pub endurance_s: f64,
    /// The analytic least fleet, `on_station (E + t_turn) / (E − 2 t_transit)`.
    pub fleet_bound: Option<f64>,
}

/// What the links between the UAVs did (docs/MODEL.md §9f).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[non_exhaustive]
pub struct CommsMetrics {
    /// Messages sent to a receiver in range (lost ones too).
    pub messages_sent: u64,
    /// Messages received.
    pub messages_received: u64,
    /// Links lost (a neighbour silent past the timeout), and regained.
    pub links_lost: u64,
    /// See `links_lost`.
    pub links_regained: u64,
    /// The mean distance between where a UAV believed a neighbour was and
    /// where it was, over every step and linked pair, m.
    pub estimate_error_mean_m: Option<f64>,
    /// The largest such distance, m.
    pub estimate_error_max_m: f64,
    /// At each near miss, the age of the staler of the two messages its UAVs
    /// held of each other: the mean and the largest, s (none without a near
    /// miss between linked UAVs).
    pub near_miss_message_age_mean_s: Option<f64>,
    /// See `near_miss_message_age_mean_s`.
    pub near_miss_message_age_max_s: Option<f64>,
    /// Near misses where one of the two had no link to the other.
    pub near_misses_unlinked: u64,
}

/// One group's region and its cells at the end (docs/MODEL.md §4c).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GroupSummary {
    /// Its name.
    pub name: String,
    /// UAVs that started in it.
    pub uavs: usize,
    /// Its region `[x0, y0, x1, y1]`, m.
    pub region_m: [f64; 4],
    /// Fraction of the region's surveyable cells ever seen (by any UAV).
    pub coverage_final: f64,
    /// Mean age of the region's surveyable cells at the end, s.
    pub age_mean_s: f64,
}

/// Which run: the scenario, the scheme and the values that set it up.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunId {
    /// Scenario name.
    pub scenario: String,
    /// Scheme name.
    pub scheme: String,
    /// Number of UAVs.
    pub uavs: usize,
    /// RNG seed.
    pub seed: u64,
    /// Simulated time reached, s (the scenario's duration unless interrupted).
    pub duration_s: f64,
    /// Step h, s.
    pub dt_s: f64,
    /// Downward sensor radius, m.
    pub rc_m: f64,
    /// Cruise speed, m/s.
    pub speed_mps: f64,
    /// The steady wind's speed, m/s (with `[wind]` only, docs/MODEL.md §9e).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wind_mps: Option<f64>,
    /// The turbulence's severity (with `[wind]` only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub turbulence: Option<String>,
    /// The links' packet loss (with `[comms]` only, docs/MODEL.md §9f).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub loss: Option<f64>,
    /// The links' latency, s (with `[comms]` only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub latency_s: Option<f64>,
}

/// What the swarm saw: coverage, sensed area, the age map, revisit gaps (docs/MODEL.md §5).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CoverMetrics {
    /// Cumulative coverage at the end.
    pub coverage_final: f64,
    /// First time with coverage ≥ 90 %, s; `null` if never.
    pub time_to_90_s: Option<f64>,
    /// Time average of the real-time sensed area over all steps, m².
    pub sensed_area_mean_m2: f64,
    /// Mean cell age at the end, s.
    pub age_mean_s: f64,
    /// Max cell age at the end, s.
    pub age_max_s: f64,
    /// Time average over all steps of the mean cell age, s.
    pub age_mean_time_avg_s: f64,
    /// Fraction of cells older than τ_age at the end.
    pub age_old_fraction: f64,
    /// Largest revisit gap, s (0 with none).
    pub revisit_gap_max_s: f64,
    /// 95th percentile of the revisit gaps, s (0 with none).
    pub revisit_gap_p95_s: f64,
    /// The longest any surveyable cell went unseen, the open gaps (before
    /// its first visit, after its last) counted: the age map's peak over
    /// the steps, s.
    pub unseen_max_s: f64,
    /// The least time-averaged mean age any strategy could reach flying
    /// the paths flown (docs/MODEL.md §9c), s.
    pub age_bound_s: f64,
    /// `age_mean_time_avg_s / age_bound_s` (≥ 1; `null` with no bound).
    pub age_vs_bound: Option<f64>,
    /// The least [`unseen_max_s`](Self::unseen_max_s) any strategy could
    /// reach flying the paths flown (docs/MODEL.md §9c), s.
    pub revisit_gap_bound_s: f64,
    /// `unseen_max_s / revisit_gap_bound_s` (≥ 1; `null` with no bound).
    pub revisit_gap_vs_bound: Option<f64>,
}

/// The ~90° and ~180° turns of each UAV (docs/MODEL.md §5).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TurnMetrics {
    /// ~90° maneuvers per UAV.
    pub turns_90_per_uav: Vec<u32>,
    /// ~180° maneuvers per UAV.
    pub turns_180_per_uav: Vec<u32>,
}

/// How safely it flew: separation, clearance, collisions, incursions, the bank and turn-rate records (docs/MODEL.md §5).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SafetyMetrics {
    /// Smallest UAV–UAV distance (3D in a 3D run), m; `null` with one UAV.
    pub min_separation_m: Option<f64>,
    /// Smallest signed obstacle clearance (negative inside), m; `null` with no obstacle.
    pub min_clearance_m: Option<f64>,
    /// UAV–UAV collision events (entries into d < d_collide).
    pub collisions: u64,
    /// Obstacle incursion events (entries into a polygon).
    pub incursions: u64,
    /// Fraction of UAV-steps at bank saturation.
    pub bank_saturation_fraction: f64,
    /// Max |θ̇| / (g tan γ_max / v) over every RK4 stage (≤ 1).
    pub max_turn_rate_ratio: f64,
    /// Max over steps of the whole step's heading change against the step-start speed's limit.
    pub max_step_turn_ratio: f64,
}

/// The metrics JSON's keys that measure the machine, not the run: the only
/// ones that differ between two runs of the same scenario and seed. Every
/// comparison of runs leaves them out ([`without_timing`]); they are
/// [`Timing`]'s fields.
pub const TIMING_KEYS: [&str; 2] = ["wall_time_s", "uav_steps_per_s"];

/// A metrics JSON value without its [`TIMING_KEYS`]: an object's, or each
/// object's of an array (a sweep's lines, read as one array).
pub fn without_timing(mut v: serde_json::Value) -> serde_json::Value {
    fn strip(v: &mut serde_json::Value) {
        match v {
            serde_json::Value::Object(m) => {
                for k in TIMING_KEYS {
                    m.remove(k);
                }
            }
            serde_json::Value::Array(items) => items.iter_mut().for_each(strip),
            _ => {}
        }
    }
    strip(&mut v);
    v
}

/// How long it took (the only keys that differ between runs of the same
/// model: [`TIMING_KEYS`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Timing {
    /// UAV-steps simulated (not in the JSON: it gives `uav_steps_per_s`).
    #[serde(skip)]
    pub uav_steps: u64,
    /// Wall-clock time of the simulation, s (0 until [`Summary::with_wall_time`]).
    pub wall_time_s: f64,
    /// UAV-steps per wall-clock second.
    pub uav_steps_per_s: f64,
}

impl Summary {
    /// The metrics JSON without its [`TIMING_KEYS`]: what two runs of the
    /// same scenario and seed share, bit for bit.
    pub fn results(&self) -> serde_json::Value {
        without_timing(serde_json::to_value(self).unwrap_or_default())
    }

    /// The summary with the wall-clock time the caller measured for its
    /// steps, and the throughput that follows from it.
    pub fn with_wall_time(mut self, wall_time_s: f64) -> Self {
        let t = &mut self.timing;
        t.wall_time_s = wall_time_s;
        t.uav_steps_per_s = if wall_time_s > 0.0 {
            t.uav_steps as f64 / wall_time_s
        } else {
            0.0
        };
        self
    }
}

/// The swarm's work over a span of the run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PhaseSummary {
    /// Start, s.
    pub from_s: f64,
    /// End, s.
    pub to_s: f64,
    /// UAVs flying.
    pub uavs: usize,
    /// Cumulative coverage gained per hour.
    pub coverage_growth_per_h: f64,
    /// Time average of the mean cell age, s.
    pub age_mean_s: f64,
    /// Time average of the real-time sensed area, m².
    pub sensed_area_mean_m2: f64,
}

/// One incident as it happened, with the swarm's work just before and after it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IncidentRecord {
    /// When it took effect, s (the first step end at or after its `at_s`).
    pub at_s: f64,
    /// `lose`, `join`, `no_fly` or `no_fly_end`.
    pub kind: String,
    /// The UAV lost or joining.
    pub uav: Option<usize>,
    /// The zone's name, for the no-fly kinds.
    pub zone: Option<String>,
    /// The `metrics.incident_window_s` before it (from the time series), if the run had them.
    pub before: Option<PhaseSummary>,
    /// The same span after it.
    pub after: Option<PhaseSummary>,
}

/// One row of the time series.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TimeSample {
    /// Time, s.
    pub t_s: f64,
    /// Cumulative coverage.
    pub coverage: f64,
    /// Real-time sensed area, m².
    pub sensed_area_m2: f64,
    /// Mean cell age, s.
    pub age_mean_s: f64,
    /// Max cell age, s.
    pub age_max_s: f64,
    /// Smallest UAV–UAV distance at this moment, m (∞ with one UAV).
    pub min_separation_m: f64,
    /// Smallest signed obstacle clearance at this moment, m (∞ with none).
    pub min_clearance_m: f64,
    /// The least mean age any strategy could have now, on the paths flown
    /// so far (docs/MODEL.md §9c), s.
    pub age_bound_s: f64,
}

impl TimeSample {
    /// The columns of the `--timeseries` CSV, in order.
    pub const COLUMNS: [&'static str; 8] = [
        "t_s",
        "coverage",
        "sensed_area_m2",
        "age_mean_s",
        "age_max_s",
        "min_separation_m",
        "min_clearance_m",
        "age_bound_s",
    ];

    /// The values of [`Self::COLUMNS`], in order.
    pub fn values(&self) -> [f64; 8] {
        [
            self.t_s,
            self.coverage,
            self.sensed_area_m2,
            self.age_mean_s,
            self.age_max_s,
            self.min_separation_m,
            self.min_clearance_m,
            self.age_bound_s,
        ]
    }

    /// The `--timeseries` CSV of `samples` (docs/ARCHITECTURE.md §5.2): the
    /// header of [`Self::COLUMNS`], then a row per sample; infinities (no
    /// pair, no obstacle) are empty fields. The binary and Python write it.
    pub fn csv(samples: &[TimeSample]) -> String {
        use std::fmt::Write;
        let mut out = Self::COLUMNS.join(",");
        out.push('\n');
        for s in samples {
            for (k, v) in s.values().iter().enumerate() {
                if k > 0 {
                    out.push(',');
                }
                if v.is_finite() {
                    // Writing into a String cannot fail.
                    let _ = write!(out, "{v}");
                }
            }
            out.push('\n');
        }
        out
    }
}

impl Summary {
    /// The summary as the metrics JSON text (pretty-printed).
    pub fn to_json(&self) -> String {
        // Plain data with string keys and finite-or-null numbers: serialisation cannot fail.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// The summary as one line of JSON (for JSON-lines files).
    pub fn to_json_line(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }
}

#[cfg(test)]
mod timing_tests {
    use super::*;

    #[test]
    fn the_timing_keys_are_the_timing_fields_and_only_they_are_stripped() {
        let t = Timing {
            uav_steps: 10,
            wall_time_s: 2.0,
            uav_steps_per_s: 5.0,
        };
        let v = serde_json::to_value(&t).unwrap();
        let mut keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
        let mut want = TIMING_KEYS.to_vec();
        keys.sort_unstable();
        want.sort_unstable();
        assert_eq!(keys, want);
        let line = serde_json::json!({"wall_time_s": 1.0, "uav_steps_per_s": 2.0, "seed": 3});
        assert_eq!(without_timing(line.clone()), serde_json::json!({"seed": 3}));
        assert_eq!(
            without_timing(serde_json::json!([line.clone(), line])),
            serde_json::json!([{"seed": 3}, {"seed": 3}])
        );
    }
}
