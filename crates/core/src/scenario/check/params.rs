//! The checks of the model's sections: `[sensing]`, `[fields]`, `[schedule]`,
//! `[cells]`, `[metrics]` and `[events]`, one function each. A section is its
//! parameter struct as the file wrote it; each function checks it and
//! returns it with what follows from the rest of the file filled in (the
//! reaches that follow the speed, the near miss's default).

use super::rules::{Check, tidy};
use crate::metrics::{EventParams, MetricParams};
use crate::scenario::ScenarioError;
use crate::scenario::file::ScenarioFile;
use crate::swarm::cell_based::CellParams;
use crate::swarm::fields::{FieldParams, MAX_REACH};
use crate::swarm::schedule::{Intervals, ScheduleParams, Scheme};
use crate::swarm::sensing::SensingParams;

pub(super) fn sensing(
    check: &Check,
    file: &ScenarioFile,
    cell: f64,
) -> Result<SensingParams, ScenarioError> {
    let g = &file.sensing;
    let rc = check.positive("sensing.rc_m", g.rc_m)?;
    if rc > MAX_REACH {
        return Err(check.err("sensing.rc_m", format!("{rc} m is more than {MAX_REACH} m")));
    }
    if rc < cell {
        return Err(check.err(
            "sensing.rc_m",
            format!("Rc = {rc} m is smaller than a coverage cell ({cell} m)"),
        ));
    }
    let range = check.positive("sensing.obstacle_range_m", g.obstacle_range_m)?;
    if range > MAX_REACH {
        return Err(check.err(
            "sensing.obstacle_range_m",
            format!("{range} m is more than {MAX_REACH} m"),
        ));
    }
    let (range, _) = follow_speed(
        check,
        file,
        "sensing.obstacle_range_turn_radii",
        range,
        g.obstacle_range_turn_radii,
    )?;
    check.in_range(
        "sensing.obstacle_half_angle_deg",
        g.obstacle_half_angle_deg,
        0.0,
        180.0,
    )?;
    Ok(SensingParams {
        obstacle_range_m: range,
        ..*g
    })
}

pub(super) fn fields(check: &Check, file: &ScenarioFile) -> Result<FieldParams, ScenarioError> {
    let k = &file.fields;
    let reach = |key: &str, v: f64| -> Result<f64, ScenarioError> {
        let v = check.positive(key, v)?;
        if v > MAX_REACH {
            return Err(check.err(
                key,
                format!(
                    "{v} m is more than {MAX_REACH} m: every UAV within it is a neighbour of every \
                     other, so the work per step would grow with the square of the swarm"
                ),
            ));
        }
        Ok(v)
    };
    let base_radius = reach("fields.safe_radius_m", k.safe_radius_m)?;
    let (safe_radius, ratio) = follow_speed(
        check,
        file,
        "fields.safe_radius_turn_radii",
        base_radius,
        k.safe_radius_turn_radii,
    )?;
    let collision_gain =
        check.non_negative("fields.collision_gain", k.collision_gain)? * ratio.powi(3);
    // The obstacle field's ρ0 is the forward sensor's reach (`sensing`); its gain follows it.
    let (_, obstacle_ratio) = follow_speed(
        check,
        file,
        "sensing.obstacle_range_turn_radii",
        file.sensing.obstacle_range_m,
        file.sensing.obstacle_range_turn_radii,
    )?;
    check.positive("fields.goal_gain", k.goal_gain)?;
    check.positive("fields.obstacle_cap", k.obstacle_cap)?;
    check.positive("fields.obstacle_min_distance_m", k.obstacle_min_distance_m)?;
    check.positive("fields.collision_cap", k.collision_cap)?;
    check.non_negative("fields.formation_gain", k.formation_gain)?;
    check.positive("fields.formation_radius_m", k.formation_radius_m)?;
    if let Some(v) = k.formation_range_m {
        reach("fields.formation_range_m", v)?;
    }
    formation_refresh(check, k.formation_refresh_m)?;
    reach_or_zero(check, "fields.goal_near_m", k.goal_near_m)?;
    Ok(FieldParams {
        obstacle_gain: check.non_negative("fields.obstacle_gain", k.obstacle_gain)?
            * obstacle_ratio.powi(3),
        collision_gain,
        safe_radius_m: safe_radius,
        ..*k
    })
}

/// A reach that follows the speed (docs/MODEL.md §3): `base`, or `turns`
/// minimum turn radii at v_c when that is more (`turns` 0: off); with the
/// ratio of the reach to `base`, by whose cube the field's gain grows.
fn follow_speed(
    check: &Check,
    file: &ScenarioFile,
    key: &str,
    base: f64,
    turns: f64,
) -> Result<(f64, f64), ScenarioError> {
    let turns = check.non_negative(key, turns)?;
    // R_min at v_c, as the dynamics define it (v² / (g tan γ_max)).
    let s = &file.swarm;
    let r_min = s.speed_mps.powi(2) / (s.gravity_mps2 * s.bank_max_deg.to_radians().tan());
    let r = turns * r_min;
    // NaN (an invalid speed, checked with the swarm) keeps the base reach.
    if turns == 0.0 || r.is_nan() || r <= base {
        return Ok((base, 1.0));
    }
    if r > MAX_REACH {
        return Err(check.err(
            key,
            format!(
                "{turns} turn radii of {r_min:.1} m at {} m/s reach {r:.0} m, more than {MAX_REACH} m",
                s.speed_mps
            ),
        ));
    }
    Ok((r, r / base))
}

/// A distance that may be 0, up to [`MAX_REACH`].
fn reach_or_zero(check: &Check, key: &str, v: f64) -> Result<f64, ScenarioError> {
    let v = check.non_negative(key, v)?;
    if v > MAX_REACH {
        return Err(check.err(key, format!("{v} m is more than {MAX_REACH} m")));
    }
    Ok(v)
}

/// `fields.formation_refresh_m`: 0 (every step) or a distance up to [`MAX_REACH`].
fn formation_refresh(check: &Check, v: f64) -> Result<f64, ScenarioError> {
    const KEY: &str = "fields.formation_refresh_m";
    let v = check.non_negative(KEY, v)?;
    if v > MAX_REACH {
        return Err(check.err(
            KEY,
            format!(
                "{v} m is more than {MAX_REACH} m: a formation field held over that \
                 distance no longer describes where the neighbours are (0 recomputes it every step)"
            ),
        ));
    }
    Ok(v)
}

/// A `[schedule]` section (the scenario's, or a group's under `key`) and its
/// intervals over a region `width` m wide at `speed` m/s: each interval the
/// scheme uses at least one step `dt` long (so a goal switches at most once
/// per step).
pub(super) fn schedule(
    check: &Check,
    sc: &ScheduleParams,
    key: &str,
    scheme: Scheme,
    width: f64,
    speed: f64,
    dt: f64,
) -> Result<Intervals, ScenarioError> {
    let k = |name: &str| format!("{key}.{name}");
    let crossings = |key: &str, v: f64| -> Result<f64, ScenarioError> {
        let v = check.positive(key, v)?;
        if v > MAX_CROSSINGS {
            return Err(check.err(
                key,
                format!("{v} crossings is more than {MAX_CROSSINGS}: one leg longer than a day"),
            ));
        }
        Ok(v)
    };
    let tf_crossings = crossings(&k("to_and_fro_crossings"), sc.to_and_fro_crossings)?;
    let q_crossings = crossings(&k("quarter_crossings"), sc.quarter_crossings)?;
    let cq_crossings = crossings(
        &k("composite_quarter_crossings"),
        sc.composite_quarter_crossings,
    )?;
    let ctf_crossings = crossings(
        &k("composite_to_and_fro_crossings"),
        sc.composite_to_and_fro_crossings,
    )?;
    let defaults = ScheduleParams {
        to_and_fro_s: None,
        quarter_s: None,
        composite_s: None,
        ..sc.clone()
    }
    .intervals(width, speed);
    let interval = |key: &str, set: Option<f64>, default: f64, rule: &str, used: bool| {
        let v = match set {
            Some(v) => check.positive(key, v)?,
            None => default,
        };
        if used && v < dt {
            let what = if set.is_some() {
                format!("{v} s")
            } else {
                format!("defaults to {rule} = {} s, which", tidy(v))
            };
            return Err(check.err(
                key,
                format!(
                    "{what} is shorter than the time step dt_s = {dt} s: the goal would switch more \
                     than once per step{}",
                    if set.is_some() {
                        ""
                    } else {
                        " (set it, widen the ROI or lower the speed)"
                    }
                ),
            ));
        }
        Ok(v)
    };
    let tf_rule = format!("{tf_crossings} · W / v_c");
    let q_rule = format!("{q_crossings} · W / v_c");
    let to_and_fro = interval(
        &k("to_and_fro_s"),
        sc.to_and_fro_s,
        defaults.to_and_fro,
        &tf_rule,
        matches!(scheme, Scheme::ToAndFro | Scheme::AgeSeeking),
    )?;
    let quarter = interval(
        &k("quarter_s"),
        sc.quarter_s,
        defaults.quarter,
        &q_rule,
        scheme == Scheme::Quarter,
    )?;
    let composite = match &sc.composite_s {
        Some(v) => {
            if v.len() != 6 {
                return Err(check.err(
                    &k("composite_s"),
                    format!("needs the six intervals t1..t6, got {}", v.len()),
                ));
            }
            let mut out = [0.0; 6];
            for (i, x) in v.iter().enumerate() {
                out[i] = interval(
                    &format!("{key}.composite_s[{i}]"),
                    Some(*x),
                    0.0,
                    "",
                    scheme == Scheme::Composite,
                )?;
            }
            out
        }
        None => {
            let composite = scheme == Scheme::Composite;
            let q = interval(
                &k("composite_quarter_crossings"),
                None,
                defaults.composite[0],
                &format!("{cq_crossings} · W / v_c"),
                composite,
            )?;
            let tf = interval(
                &k("composite_to_and_fro_crossings"),
                None,
                defaults.composite[4],
                &format!("{ctf_crossings} · W / v_c"),
                composite,
            )?;
            [q, q, q, q, tf, tf]
        }
    };
    check.positive(&k("arrive_distance_m"), sc.arrive_distance_m)?;
    if let Some([x, y]) = sc.fixed_goal {
        check.finite(&k("fixed_goal"), x)?;
        check.finite(&k("fixed_goal"), y)?;
    }
    check.in_range(&k("age_band_fraction"), sc.age_band_fraction, 0.0, 0.5)?;
    if !(1..=MAX_SWEEP_LANES).contains(&sc.sweep_lanes) {
        return Err(check.err(
            &k("sweep_lanes"),
            format!("{} lanes: from 1 to {MAX_SWEEP_LANES}", sc.sweep_lanes),
        ));
    }
    Ok(Intervals {
        to_and_fro,
        quarter,
        composite,
    })
}

/// The most lanes of the `sweep` goal rule (a lane a cell wide on a 10 km ROI).
const MAX_SWEEP_LANES: u32 = 1000;

/// The most crossings of the ROI a leg may last (a 1 km ROI at 100 m/s
/// crossed this often takes a day).
const MAX_CROSSINGS: f64 = 8640.0;

pub(super) fn cells(
    check: &Check,
    file: &ScenarioFile,
    fine: f64,
) -> Result<CellParams, ScenarioError> {
    let c = &file.cells;
    if let Some(v) = c.size_m {
        let v = check.positive("cells.size_m", v)?;
        if v < fine {
            return Err(check.err(
                "cells.size_m",
                format!("{v} m is smaller than a coverage cell (roi.cell_m = {fine} m)"),
            ));
        }
    }
    check.non_negative("cells.distance_weight", c.distance_weight)?;
    check.in_range("cells.cover_fraction", c.cover_fraction, 0.0, 1.0)?;
    check.positive("cells.timeout_factor", c.timeout_factor)?;
    check.non_negative("cells.timeout_slack_s", c.timeout_slack_s)?;
    Ok(*c)
}

pub(super) fn metrics(
    check: &Check,
    file: &ScenarioFile,
    dt: f64,
) -> Result<MetricParams, ScenarioError> {
    let m = &file.metrics;
    let sample_every = check.positive("metrics.sample_every_s", m.sample_every_s)?;
    check.whole_steps("metrics.sample_every_s", sample_every, dt)?;
    check.positive("metrics.age_threshold_s", m.age_threshold_s)?;
    check.positive("metrics.collide_distance_m", m.collide_distance_m)?;
    check.in_range("metrics.turn_rate_fraction", m.turn_rate_fraction, 0.0, 1.0)?;
    check.non_negative("metrics.turn_merge_s", m.turn_merge_s)?;
    check.non_negative("metrics.no_fly_grace_s", m.no_fly_grace_s)?;
    check.positive("metrics.incident_window_s", m.incident_window_s)?;
    Ok(*m)
}

pub(super) fn events(
    check: &Check,
    file: &ScenarioFile,
    fields: &FieldParams,
) -> Result<EventParams, ScenarioError> {
    let e = &file.events;
    let near_miss = match e.near_miss_m {
        Some(v) => {
            let v = check.positive("events.near_miss_m", v)?;
            if v > fields.safe_radius_m {
                return Err(check.err(
                    "events.near_miss_m",
                    format!(
                        "{v} m is more than R_safe = {} m: a near miss is a pair inside the safety circle",
                        (fields.safe_radius_m * 10.0).round() / 10.0
                    ),
                ));
            }
            v
        }
        // The file's R_safe: a safety circle that follows the speed keeps the warning's distance.
        None => file.fields.safe_radius_m / 4.0,
    };
    check.positive("events.stuck_window_s", e.stuck_window_s)?;
    check.positive("events.stuck_progress_m", e.stuck_progress_m)?;
    check.non_negative("events.stuck_arrived_m", e.stuck_arrived_m)?;
    check.positive("events.oscillation_window_s", e.oscillation_window_s)?;
    if e.oscillation_flips < 2 {
        return Err(check.err(
            "events.oscillation_flips",
            format!("must be at least 2, got {}", e.oscillation_flips),
        ));
    }
    check.in_range(
        "events.oscillation_min_bank_fraction",
        e.oscillation_min_bank_fraction,
        0.0,
        1.0,
    )?;
    check.non_negative("events.oscillation_min_hold_s", e.oscillation_min_hold_s)?;
    Ok(EventParams {
        near_miss_m: Some(near_miss),
        ..*e
    })
}
