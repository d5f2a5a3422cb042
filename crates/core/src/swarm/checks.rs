//! The `validate()` of each of the swarm's sections: `[sensing]`,
//! `[fields]`, `[schedule]` and `[cells]`. Each checks its values as the file
//! wrote them and returns what is flown: the section with what follows from
//! the rest of the file filled in (the reaches that follow the speed), or the
//! schedule's intervals.

use super::cell_based::CellParams;
use super::dynamics::DynamicsParams;
use super::fields::{FieldParams, MAX_REACH};
use super::schedule::{Intervals, ScheduleParams, Scheme};
use super::sensing::SensingParams;
use crate::rules::{Invalid, finite, in_open_closed, non_negative, positive, tidy};

/// The most lanes of the `sweep` goal rule (a lane a cell wide on a 10 km ROI).
const MAX_SWEEP_LANES: u32 = 1000;

/// The most crossings of the ROI a leg may last (a 1 km ROI at 100 m/s
/// crossed this often takes a day).
const MAX_CROSSINGS: f64 = 8640.0;

impl SensingParams {
    /// Checks the section over coverage cells `cell` m wide under `dynamics`;
    /// returns it with the obstacle sensor's reach following the speed.
    pub fn validate(&self, cell: f64, dynamics: &DynamicsParams) -> Result<Self, Invalid> {
        let rc = positive("rc_m", self.rc_m)?;
        if rc > MAX_REACH {
            return Err(Invalid::new(
                "rc_m",
                format!("{rc} m is more than {MAX_REACH} m"),
            ));
        }
        if rc < cell {
            return Err(Invalid::new(
                "rc_m",
                format!("Rc = {rc} m is smaller than a coverage cell ({cell} m)"),
            ));
        }
        let range = reach_or_zero(
            "obstacle_range_m",
            positive("obstacle_range_m", self.obstacle_range_m)?,
        )?;
        let (range, _) = follow_speed(
            "obstacle_range_turn_radii",
            range,
            self.obstacle_range_turn_radii,
            dynamics,
        )?;
        in_open_closed(
            "obstacle_half_angle_deg",
            self.obstacle_half_angle_deg,
            0.0,
            180.0,
        )?;
        Ok(Self {
            obstacle_range_m: range,
            ..*self
        })
    }
}

impl FieldParams {
    /// Checks the section under `dynamics`, beside the file's `sensing`
    /// (whose obstacle reach is the obstacle field's ρ0); returns it with the
    /// safety radius following the speed and the gains following their reaches.
    pub fn validate(
        &self,
        sensing: &SensingParams,
        dynamics: &DynamicsParams,
    ) -> Result<Self, Invalid> {
        let neighbours = |key: &str, v: f64| -> Result<f64, Invalid> {
            let v = positive(key, v)?;
            if v > MAX_REACH {
                return Err(Invalid::new(
                    key,
                    format!(
                        "{v} m is more than {MAX_REACH} m: every UAV within it is a neighbour of every \
                         other, so the work per step would grow with the square of the swarm"
                    ),
                ));
            }
            Ok(v)
        };
        let base_radius = neighbours("safe_radius_m", self.safe_radius_m)?;
        let (safe_radius, ratio) = follow_speed(
            "safe_radius_turn_radii",
            base_radius,
            self.safe_radius_turn_radii,
            dynamics,
        )?;
        let collision_gain = non_negative("collision_gain", self.collision_gain)? * ratio.powi(3);
        // The obstacle field's ρ0 is the forward sensor's reach; its gain follows it
        // (the sensor's values are [sensing]'s to check).
        let (_, obstacle_ratio) = follow_speed(
            "obstacle_range_turn_radii",
            sensing.obstacle_range_m,
            sensing.obstacle_range_turn_radii,
            dynamics,
        )
        .unwrap_or((sensing.obstacle_range_m, 1.0));
        positive("goal_gain", self.goal_gain)?;
        positive("obstacle_cap", self.obstacle_cap)?;
        positive("obstacle_min_distance_m", self.obstacle_min_distance_m)?;
        positive("collision_cap", self.collision_cap)?;
        non_negative("formation_gain", self.formation_gain)?;
        positive("formation_radius_m", self.formation_radius_m)?;
        if let Some(v) = self.formation_range_m {
            neighbours("formation_range_m", v)?;
        }
        let refresh = non_negative("formation_refresh_m", self.formation_refresh_m)?;
        if refresh > MAX_REACH {
            return Err(Invalid::new(
                "formation_refresh_m",
                format!(
                    "{refresh} m is more than {MAX_REACH} m: a formation field held over that \
                     distance no longer describes where the neighbours are (0 recomputes it every step)"
                ),
            ));
        }
        reach_or_zero(
            "goal_near_m",
            non_negative("goal_near_m", self.goal_near_m)?,
        )?;
        Ok(Self {
            obstacle_gain: non_negative("obstacle_gain", self.obstacle_gain)?
                * obstacle_ratio.powi(3),
            collision_gain,
            safe_radius_m: safe_radius,
            ..*self
        })
    }
}

/// A reach that follows the speed (docs/MODEL.md §3): `base`, or `turns`
/// minimum turn radii at v_c when that is more (`turns` 0: off); with the
/// ratio of the reach to `base`, by whose cube the field's gain grows.
fn follow_speed(
    key: &str,
    base: f64,
    turns: f64,
    dynamics: &DynamicsParams,
) -> Result<(f64, f64), Invalid> {
    let turns = non_negative(key, turns)?;
    let speed = dynamics.cruise_speed;
    let r_min = dynamics.min_turn_radius(speed);
    let r = turns * r_min;
    if turns == 0.0 || r <= base {
        return Ok((base, 1.0));
    }
    if r > MAX_REACH {
        return Err(Invalid::new(
            key,
            format!(
                "{turns} turn radii of {r_min:.1} m at {speed} m/s reach {r:.0} m, more than {MAX_REACH} m"
            ),
        ));
    }
    Ok((r, r / base))
}

/// `v` (already not negative), if at most [`MAX_REACH`].
fn reach_or_zero(key: &str, v: f64) -> Result<f64, Invalid> {
    if v > MAX_REACH {
        return Err(Invalid::new(
            key,
            format!("{v} m is more than {MAX_REACH} m"),
        ));
    }
    Ok(v)
}

impl ScheduleParams {
    /// Checks the section for `scheme` over a region `width` m wide flown at
    /// `speed` m/s with steps of `dt` s; returns its intervals. Each interval
    /// the scheme uses lasts at least one step (a goal switches at most once
    /// per step).
    pub fn validate(
        &self,
        scheme: Scheme,
        width: f64,
        speed: f64,
        dt: f64,
    ) -> Result<Intervals, Invalid> {
        let crossings = |key: &str, v: f64| -> Result<f64, Invalid> {
            let v = positive(key, v)?;
            if v > MAX_CROSSINGS {
                return Err(Invalid::new(
                    key,
                    format!(
                        "{v} crossings is more than {MAX_CROSSINGS}: one leg longer than a day"
                    ),
                ));
            }
            Ok(v)
        };
        let tf_crossings = crossings("to_and_fro_crossings", self.to_and_fro_crossings)?;
        let q_crossings = crossings("quarter_crossings", self.quarter_crossings)?;
        let cq_crossings = crossings(
            "composite_quarter_crossings",
            self.composite_quarter_crossings,
        )?;
        let ctf_crossings = crossings(
            "composite_to_and_fro_crossings",
            self.composite_to_and_fro_crossings,
        )?;
        let defaults = ScheduleParams {
            to_and_fro_s: None,
            quarter_s: None,
            composite_s: None,
            ..self.clone()
        }
        .intervals(width, speed);
        let interval = |key: &str, set: Option<f64>, default: f64, rule: &str, used: bool| {
            let v = match set {
                Some(v) => positive(key, v)?,
                None => default,
            };
            if used && v < dt {
                let (what, way) = match set {
                    Some(_) => (format!("{v} s"), ""),
                    None => (
                        format!("defaults to {rule} = {} s, which", tidy(v)),
                        " (set it, widen the ROI or lower the speed)",
                    ),
                };
                return Err(Invalid::new(
                    key,
                    format!(
                        "{what} is shorter than the time step dt_s = {dt} s: the goal would switch \
                         more than once per step{way}"
                    ),
                ));
            }
            Ok(v)
        };
        let to_and_fro = interval(
            "to_and_fro_s",
            self.to_and_fro_s,
            defaults.to_and_fro,
            &format!("{tf_crossings} · W / v_c"),
            matches!(scheme, Scheme::ToAndFro | Scheme::AgeSeeking),
        )?;
        let quarter = interval(
            "quarter_s",
            self.quarter_s,
            defaults.quarter,
            &format!("{q_crossings} · W / v_c"),
            scheme == Scheme::Quarter,
        )?;
        let composite = scheme == Scheme::Composite;
        let composite = match &self.composite_s {
            Some(v) => {
                let Ok(set) = <[f64; 6]>::try_from(v.as_slice()) else {
                    return Err(Invalid::new(
                        "composite_s",
                        format!("needs the six intervals t1..t6, got {}", v.len()),
                    ));
                };
                let mut out = [0.0; 6];
                for (i, x) in set.into_iter().enumerate() {
                    out[i] = interval(&format!("composite_s[{i}]"), Some(x), 0.0, "", composite)?;
                }
                out
            }
            None => {
                let q = interval(
                    "composite_quarter_crossings",
                    None,
                    defaults.composite[0],
                    &format!("{cq_crossings} · W / v_c"),
                    composite,
                )?;
                let tf = interval(
                    "composite_to_and_fro_crossings",
                    None,
                    defaults.composite[4],
                    &format!("{ctf_crossings} · W / v_c"),
                    composite,
                )?;
                [q, q, q, q, tf, tf]
            }
        };
        positive("arrive_distance_m", self.arrive_distance_m)?;
        if let Some([x, y]) = self.fixed_goal {
            finite("fixed_goal", x)?;
            finite("fixed_goal", y)?;
        }
        in_open_closed("age_band_fraction", self.age_band_fraction, 0.0, 0.5)?;
        if !(1..=MAX_SWEEP_LANES).contains(&self.sweep_lanes) {
            return Err(Invalid::new(
                "sweep_lanes",
                format!("{} lanes: from 1 to {MAX_SWEEP_LANES}", self.sweep_lanes),
            ));
        }
        Ok(Intervals {
            to_and_fro,
            quarter,
            composite,
        })
    }
}

impl CellParams {
    /// Checks the section over coverage cells `fine` m wide.
    pub fn validate(&self, fine: f64) -> Result<Self, Invalid> {
        if let Some(v) = self.size_m {
            let v = positive("size_m", v)?;
            if v < fine {
                return Err(Invalid::new(
                    "size_m",
                    format!("{v} m is smaller than a coverage cell (roi.cell_m = {fine} m)"),
                ));
            }
        }
        non_negative("distance_weight", self.distance_weight)?;
        in_open_closed("cover_fraction", self.cover_fraction, 0.0, 1.0)?;
        positive("timeout_factor", self.timeout_factor)?;
        non_negative("timeout_slack_s", self.timeout_slack_s)?;
        Ok(*self)
    }
}
