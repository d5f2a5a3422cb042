//! The sections of model parameters: `[sensing]`, `[fields]`, `[schedule]`,
//! `[cells]`, `[metrics]` and `[events]`.

use super::rules::{Check, tidy};
use crate::metrics::{EventParams, MetricParams};
use crate::named::Named;
use crate::scenario::ScenarioError;
use crate::scenario::file::{ScenarioFile, ScheduleFile};
use crate::swarm::cell_based::CellParams;
use crate::swarm::fields::FieldParams;
use crate::swarm::fields::FormationLaw;
use crate::swarm::schedule::{Crossings, FirstTarget, GoalRule, ScheduleParams, Scheme};
use crate::swarm::sensing::{ObstacleSensing, SensingParams};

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
    let mode = ObstacleSensing::parse(&g.obstacle_sensing)
        .map_err(|m| check.err("sensing.obstacle_sensing", m))?;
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
    Ok(SensingParams {
        rc,
        obstacle_range: range,
        half_angle: check
            .in_range(
                "sensing.obstacle_half_angle_deg",
                g.obstacle_half_angle_deg,
                0.0,
                180.0,
            )?
            .to_radians(),
        mode,
    })
}

/// The longest reach of a pair term (R_safe, the formation range), m: each
/// UAV's work per step grows with the UAVs within it.
pub(super) const MAX_REACH: f64 = 10_000.0;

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
    Ok(FieldParams {
        goal_gain: check.positive("fields.goal_gain", k.goal_gain)?,
        obstacle_gain: check.non_negative("fields.obstacle_gain", k.obstacle_gain)?
            * obstacle_ratio.powi(3),
        obstacle_cap: check.positive("fields.obstacle_cap", k.obstacle_cap)?,
        obstacle_min_distance: check
            .positive("fields.obstacle_min_distance_m", k.obstacle_min_distance_m)?,
        collision_gain,
        safe_radius,
        collision_cap: check.positive("fields.collision_cap", k.collision_cap)?,
        formation_gain: check.non_negative("fields.formation_gain", k.formation_gain)?,
        formation_radius: check.positive("fields.formation_radius_m", k.formation_radius_m)?,
        formation_range: match k.formation_range_m {
            Some(v) => reach("fields.formation_range_m", v)?,
            None => (2.0 * k.formation_radius_m).min(MAX_REACH),
        },
        formation_refresh: formation_refresh(check, k.formation_refresh_m)?,
        formation_law: FormationLaw::parse(&k.formation_law)
            .map_err(|m| check.err("fields.formation_law", m))?,
        goal_near: reach_or_zero(check, "fields.goal_near_m", k.goal_near_m)?,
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

/// The intervals, each one the scheme uses at least one step `dt` long (so a
/// goal switches at most once per step); unset ones scale with the crossing
/// time `width / speed`.
pub(super) fn schedule(
    check: &Check,
    file: &ScenarioFile,
    scheme: Scheme,
    width: f64,
    speed: f64,
    dt: f64,
) -> Result<ScheduleParams, ScenarioError> {
    schedule_section(check, &file.schedule, "schedule", scheme, width, speed, dt)
}

/// A `[schedule]` section (the scenario's, or a group's under `key`).
pub(super) fn schedule_section(
    check: &Check,
    sc: &ScheduleFile,
    key: &str,
    scheme: Scheme,
    width: f64,
    speed: f64,
    dt: f64,
) -> Result<ScheduleParams, ScenarioError> {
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
    let defaults = ScheduleParams::for_crossings(
        width,
        speed,
        Crossings {
            to_and_fro: tf_crossings,
            quarter: q_crossings,
            composite_quarter: cq_crossings,
            composite_to_and_fro: ctf_crossings,
        },
    );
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
    let rule = |key: &str, v: &str| GoalRule::parse(v).map_err(|m| check.err(key, m));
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
    Ok(ScheduleParams {
        to_and_fro,
        quarter,
        composite,
        switch_on_arrival: sc.switch_on_arrival,
        arrive_distance: check.positive(&k("arrive_distance_m"), sc.arrive_distance_m)?,
        fixed_goal: match sc.fixed_goal {
            Some([x, y]) => {
                check.finite(&k("fixed_goal"), x)?;
                check.finite(&k("fixed_goal"), y)?;
                Some([x, y])
            }
            None => None,
        },
        goal_rules: [
            rule(&k("to_and_fro_goal"), &sc.to_and_fro_goal)?,
            rule(&k("quarter_goal"), &sc.quarter_goal)?,
            rule(&k("composite_goal"), &sc.composite_goal)?,
        ],
        first_target: FirstTarget::parse(&sc.first_target)
            .map_err(|m| check.err(&k("first_target"), m))?,
        sweep_lanes: match sc.sweep_lanes {
            1..=MAX_SWEEP_LANES => sc.sweep_lanes,
            n => {
                return Err(check.err(
                    &k("sweep_lanes"),
                    format!("{n} lanes: from 1 to {MAX_SWEEP_LANES}"),
                ));
            }
        },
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
    Ok(CellParams {
        size: match c.size_m {
            Some(v) => {
                let v = check.positive("cells.size_m", v)?;
                if v < fine {
                    return Err(check.err(
                        "cells.size_m",
                        format!("{v} m is smaller than a coverage cell (roi.cell_m = {fine} m)"),
                    ));
                }
                Some(v)
            }
            None => None,
        },
        distance_weight: check.non_negative("cells.distance_weight", c.distance_weight)?,
        cover_fraction: check.in_range("cells.cover_fraction", c.cover_fraction, 0.0, 1.0)?,
        timeout_factor: check.positive("cells.timeout_factor", c.timeout_factor)?,
        timeout_slack: check.non_negative("cells.timeout_slack_s", c.timeout_slack_s)?,
        uav_repulsion: c.uav_repulsion,
        repick_every_step: c.repick_every_step,
        shared_targets: c.shared_targets,
        obstacle_avoidance: c.obstacle_avoidance,
    })
}

pub(super) fn metrics(
    check: &Check,
    file: &ScenarioFile,
    dt: f64,
) -> Result<MetricParams, ScenarioError> {
    let m = &file.metrics;
    let sample_every = check.positive("metrics.sample_every_s", m.sample_every_s)?;
    check.whole_steps("metrics.sample_every_s", sample_every, dt)?;
    Ok(MetricParams {
        age_threshold: check.positive("metrics.age_threshold_s", m.age_threshold_s)?,
        collide_distance: check.positive("metrics.collide_distance_m", m.collide_distance_m)?,
        sample_every,
        turn_rate_fraction: check.in_range(
            "metrics.turn_rate_fraction",
            m.turn_rate_fraction,
            0.0,
            1.0,
        )?,
        turn_merge: check.non_negative("metrics.turn_merge_s", m.turn_merge_s)?,
        no_fly_grace: check.non_negative("metrics.no_fly_grace_s", m.no_fly_grace_s)?,
        incident_window: check.positive("metrics.incident_window_s", m.incident_window_s)?,
    })
}

pub(super) fn events(
    check: &Check,
    file: &ScenarioFile,
    fields: &FieldParams,
) -> Result<EventParams, ScenarioError> {
    let e = &file.events;
    Ok(EventParams {
        near_miss: match e.near_miss_m {
            Some(v) => {
                let v = check.positive("events.near_miss_m", v)?;
                if v > fields.safe_radius {
                    return Err(check.err(
                        "events.near_miss_m",
                        format!(
                            "{v} m is more than R_safe = {} m: a near miss is a pair inside the safety circle",
                            (fields.safe_radius * 10.0).round() / 10.0
                        ),
                    ));
                }
                v
            }
            // The file's R_safe: a safety circle that follows the speed keeps the warning's distance.
            None => file.fields.safe_radius_m / 4.0,
        },
        stuck_window: check.positive("events.stuck_window_s", e.stuck_window_s)?,
        stuck_progress: check.positive("events.stuck_progress_m", e.stuck_progress_m)?,
        stuck_arrived: check.non_negative("events.stuck_arrived_m", e.stuck_arrived_m)?,
        oscillation_window: check
            .positive("events.oscillation_window_s", e.oscillation_window_s)?,
        oscillation_flips: if e.oscillation_flips >= 2 {
            e.oscillation_flips
        } else {
            return Err(check.err(
                "events.oscillation_flips",
                format!("must be at least 2, got {}", e.oscillation_flips),
            ));
        },
        oscillation_min_bank: check.in_range(
            "events.oscillation_min_bank_fraction",
            e.oscillation_min_bank_fraction,
            0.0,
            1.0,
        )?,
        oscillation_min_hold: check
            .non_negative("events.oscillation_min_hold_s", e.oscillation_min_hold_s)?,
    })
}
