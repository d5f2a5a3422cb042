//! Validation of a [`ScenarioFile`] into a [`Scenario`]: every rule in one place.
//!
//! Rules beyond "finite and positive": the time step must be at most a tenth of
//! the time to turn through one radian at R_min at cruise speed
//! (`h ≤ 0.1 · v_c / (g tan γ_max)`), so that RK4 resolves the tightest turn;
//! start positions must lie inside the ROI, apart by more than d_collide, and
//! clear of every obstacle by R_safe.

use super::file::ScenarioFile;
use super::{
    DynamicsParams, EventParams, FieldParams, MAX_CELLS, MAX_UAVS, MetricParams, ObstacleSensing,
    Scenario, ScenarioError, ScheduleParams, Scheme, SensingParams, StartLayout,
};
use crate::swarm::initial_states;
use crate::swarm::neighbours::NeighbourGrid;
use crate::world::{Obstacle, Roi, Side, World};

struct Check<'a> {
    source: &'a str,
}

impl Check<'_> {
    fn err(&self, key: &str, message: impl Into<String>) -> ScenarioError {
        ScenarioError::Invalid {
            source_name: self.source.into(),
            line: None,
            key: key.into(),
            message: message.into(),
        }
    }

    fn finite(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be a finite number, got {v}")))
        }
    }

    fn positive(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        self.finite(key, v)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be greater than 0, got {v}")))
        }
    }

    fn non_negative(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        self.finite(key, v)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("must not be negative, got {v}")))
        }
    }

    fn in_range(&self, key: &str, v: f64, lo: f64, hi: f64) -> Result<f64, ScenarioError> {
        self.finite(key, v)?;
        if v > lo && v <= hi {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be in ({lo}, {hi}], got {v}")))
        }
    }
}

/// Checks every value of `f`; see the module docs for the rules.
pub(super) fn validate(f: &ScenarioFile, source: &str) -> Result<Scenario, ScenarioError> {
    let c = Check { source };
    if f.name.trim().is_empty() {
        return Err(c.err("name", "must not be empty"));
    }
    let scheme: Scheme = f.scheme.parse().map_err(|m: String| c.err("scheme", m))?;
    let duration = c.positive("duration_s", f.duration_s)?;
    let dt = c.positive("dt_s", f.dt_s)?;
    if dt > duration {
        return Err(c.err(
            "dt_s",
            format!("{dt} s is longer than duration_s = {duration} s"),
        ));
    }

    let width = c.positive("roi.width_m", f.roi.width_m)?;
    let height = c.positive("roi.height_m", f.roi.height_m)?;
    let entry: Side = f
        .roi
        .entry_side
        .parse()
        .map_err(|m: String| c.err("roi.entry_side", m))?;
    let cell = c.positive("roi.cell_m", f.roi.cell_m)?;
    let cells = (width / cell).ceil() * (height / cell).ceil();
    if cells > MAX_CELLS as f64 {
        return Err(c.err(
            "roi.cell_m",
            format!(
                "the coverage grid would have {cells:.0} cells, more than the limit of {MAX_CELLS} \
                 (4 bytes each): use larger cells or a smaller ROI"
            ),
        ));
    }

    let s = &f.swarm;
    let uavs = s.uavs as usize;
    if uavs == 0 || uavs > MAX_UAVS {
        return Err(c.err(
            "swarm.uavs",
            format!("must be from 1 to {MAX_UAVS}, got {uavs}"),
        ));
    }
    let cruise = c.positive("swarm.speed_mps", s.speed_mps)?;
    let bank = c
        .in_range("swarm.bank_max_deg", s.bank_max_deg, 0.0, 80.0)?
        .to_radians();
    let gravity = c.positive("swarm.gravity_mps2", s.gravity_mps2)?;
    let dynamics = DynamicsParams {
        cruise_speed: cruise,
        min_speed: 0.6 * cruise,
        max_speed: 1.4 * cruise,
        tan_bank_max: bank.tan(),
        speed_gain: c.non_negative("swarm.speed_gain_per_s", s.speed_gain_per_s)?,
        gravity,
    };
    let radian_time = 1.0 / dynamics.max_turn_rate(cruise);
    if dt > 0.1 * radian_time {
        return Err(c.err(
            "dt_s",
            format!(
                "{dt} s is too large for these dynamics: it must be at most a tenth of the time to \
                 turn one radian at the minimum turn radius, 0.1 · v_c / (g tan γ_max) = {:.4} s",
                0.1 * radian_time
            ),
        ));
    }

    let g = &f.sensing;
    let rc = c.positive("sensing.rc_m", g.rc_m)?;
    if rc < cell {
        return Err(c.err(
            "sensing.rc_m",
            format!("Rc = {rc} m is smaller than a coverage cell ({cell} m)"),
        ));
    }
    let sensing = SensingParams {
        rc,
        obstacle_range: c.positive("sensing.obstacle_range_m", g.obstacle_range_m)?,
        half_angle: c
            .in_range(
                "sensing.obstacle_half_angle_deg",
                g.obstacle_half_angle_deg,
                0.0,
                180.0,
            )?
            .to_radians(),
        mode: match g.obstacle_sensing.as_str() {
            "sector" => ObstacleSensing::Sector,
            "omni" => ObstacleSensing::Omni,
            other => {
                return Err(c.err(
                    "sensing.obstacle_sensing",
                    format!("unknown mode `{other}` (expected sector or omni)"),
                ));
            }
        },
    };

    let k = &f.fields;
    let fields = FieldParams {
        goal_gain: c.positive("fields.goal_gain", k.goal_gain)?,
        obstacle_gain: c.non_negative("fields.obstacle_gain", k.obstacle_gain)?,
        obstacle_cap: c.positive("fields.obstacle_cap", k.obstacle_cap)?,
        obstacle_min_distance: c
            .positive("fields.obstacle_min_distance_m", k.obstacle_min_distance_m)?,
        collision_gain: c.non_negative("fields.collision_gain", k.collision_gain)?,
        safe_radius: c.positive("fields.safe_radius_m", k.safe_radius_m)?,
        collision_cap: c.positive("fields.collision_cap", k.collision_cap)?,
        formation_gain: c.non_negative("fields.formation_gain", k.formation_gain)?,
        formation_radius: c.positive("fields.formation_radius_m", k.formation_radius_m)?,
        formation_range: match k.formation_range_m {
            Some(v) => c.positive("fields.formation_range_m", v)?,
            None => 2.0 * k.formation_radius_m,
        },
    };

    let sc = &f.schedule;
    let crossing = width / cruise;
    let to_and_fro = match sc.to_and_fro_s {
        Some(v) => c.positive("schedule.to_and_fro_s", v)?,
        None => 0.925 * crossing,
    };
    let quarter = match sc.quarter_s {
        Some(v) => c.positive("schedule.quarter_s", v)?,
        None => 0.65 * crossing,
    };
    let composite = match &sc.composite_s {
        Some(v) => {
            if v.len() != 6 {
                return Err(c.err(
                    "schedule.composite_s",
                    format!("needs the six intervals t1..t6, got {}", v.len()),
                ));
            }
            let mut out = [0.0; 6];
            for (i, x) in v.iter().enumerate() {
                out[i] = c.positive(&format!("schedule.composite_s[{i}]"), *x)?;
            }
            out
        }
        None => [quarter, quarter, quarter, quarter, to_and_fro, to_and_fro],
    };
    let schedule = ScheduleParams {
        to_and_fro,
        quarter,
        composite,
        switch_on_arrival: sc.switch_on_arrival,
        arrive_distance: match sc.arrive_distance_m {
            Some(v) => c.positive("schedule.arrive_distance_m", v)?,
            None => 100.0,
        },
        fixed_goal: match sc.fixed_goal {
            Some([x, y]) => {
                c.finite("schedule.fixed_goal", x)?;
                c.finite("schedule.fixed_goal", y)?;
                Some([x, y])
            }
            None => None,
        },
    };

    let m = &f.metrics;
    let metrics = MetricParams {
        age_threshold: c.positive("metrics.age_threshold_s", m.age_threshold_s)?,
        collide_distance: c.positive("metrics.collide_distance_m", m.collide_distance_m)?,
        sample_every: c.positive("metrics.sample_every_s", m.sample_every_s)?,
    };

    let e = &f.events;
    let events = EventParams {
        near_miss: match e.near_miss_m {
            Some(v) => c.positive("events.near_miss_m", v)?,
            None => fields.safe_radius / 2.0,
        },
        stuck_window: c.positive("events.stuck_window_s", e.stuck_window_s)?,
        stuck_progress: c.positive("events.stuck_progress_m", e.stuck_progress_m)?,
        oscillation_window: c.positive("events.oscillation_window_s", e.oscillation_window_s)?,
        oscillation_flips: if e.oscillation_flips >= 2 {
            e.oscillation_flips
        } else {
            return Err(c.err(
                "events.oscillation_flips",
                format!("must be at least 2, got {}", e.oscillation_flips),
            ));
        },
        oscillation_min_bank: c.in_range(
            "events.oscillation_min_bank_fraction",
            e.oscillation_min_bank_fraction,
            0.0,
            1.0,
        )?,
    };

    let mut obstacles = Vec::with_capacity(f.obstacles.len());
    for (i, o) in f.obstacles.iter().enumerate() {
        let name = if o.name.is_empty() {
            format!("obstacle-{i}")
        } else {
            o.name.clone()
        };
        let key = format!("obstacles[{i}].vertices");
        let obstacle = Obstacle::new(name.clone(), &o.vertices)
            .map_err(|e| c.err(&key, format!("`{name}`: {e}")))?;
        obstacles.push(obstacle);
    }

    let starts = match &s.starts {
        Some(list) => {
            if list.is_empty() || list.len() > MAX_UAVS {
                return Err(c.err(
                    "swarm.starts",
                    format!("needs 1 to {MAX_UAVS} starts, got {}", list.len()),
                ));
            }
            let mut out = Vec::with_capacity(list.len());
            for (i, [x, y, h]) in list.iter().enumerate() {
                let key = format!("swarm.starts[{i}]");
                out.push([
                    c.finite(&key, *x)?,
                    c.finite(&key, *y)?,
                    c.finite(&key, *h)?.to_radians(),
                ]);
            }
            Some(out)
        }
        None => None,
    };
    let uavs = starts.as_ref().map_or(uavs, Vec::len);
    let spacing = match s.spacing_m {
        Some(v) => c.positive("swarm.spacing_m", v)?,
        None => fields.safe_radius,
    };
    let inset = c.non_negative("swarm.inset_m", s.inset_m)?;
    let start = match s.start.as_str() {
        "line" => StartLayout::Line,
        "grid" => StartLayout::Grid,
        other => {
            return Err(c.err(
                "swarm.start",
                format!("unknown layout `{other}` (expected line or grid)"),
            ));
        }
    };
    let world = World {
        roi: Roi { width, height },
        entry,
        cell,
        obstacles,
    };
    let scenario = Scenario {
        name: f.name.clone(),
        description: f.description.clone(),
        scheme,
        duration,
        dt,
        seed: f.seed,
        world,
        uavs,
        spacing,
        starts,
        start,
        inset,
        dynamics,
        sensing,
        fields,
        schedule,
        metrics,
        events,
    };
    check_start(&scenario, &c)?;
    Ok(scenario)
}

fn check_start(s: &Scenario, c: &Check) -> Result<(), ScenarioError> {
    let starts = initial_states(s);
    let roi = s.world.roi;
    for (i, u) in starts.iter().enumerate() {
        let p = u.pos();
        if !roi.contains(p) && s.starts.is_some() {
            return Err(c.err(
                "swarm.starts",
                format!(
                    "UAV {i} starts at ({:.1}, {:.1}), outside the ROI",
                    p.x, p.y
                ),
            ));
        }
        if !roi.contains(p) {
            return Err(c.err(
                "swarm.uavs",
                format!(
                    "UAV {i} would start at ({:.1}, {:.1}), outside the ROI: {} UAVs spaced {} m do \
                     not fit along the {} side",
                    p.x, p.y, s.uavs, s.spacing, s.world.entry
                ),
            ));
        }
        for (k, o) in s.world.obstacles.iter().enumerate() {
            if o.distance_lower_bound(p) >= s.fields.safe_radius {
                continue;
            }
            let key = format!("obstacles[{k}]");
            let d = o.signed_distance(p);
            if d <= 0.0 {
                return Err(c.err(
                    &key,
                    format!(
                        "UAV {i} would start inside `{}`, at ({:.1}, {:.1})",
                        o.name, p.x, p.y
                    ),
                ));
            }
            if d < s.fields.safe_radius {
                return Err(c.err(
                    &key,
                    format!(
                        "`{}` is {d:.1} m from UAV {i}'s start ({:.1}, {:.1}); starts must be clear \
                         of obstacles by R_safe = {} m",
                        o.name, p.x, p.y, s.fields.safe_radius
                    ),
                ));
            }
        }
    }
    let positions: Vec<_> = starts.iter().map(|u| u.pos()).collect();
    let mut grid = NeighbourGrid::default();
    grid.rebuild(&positions, s.metrics.collide_distance);
    let mut close = Vec::new();
    grid.pairs_within(&positions, s.metrics.collide_distance, &mut close);
    if let Some(&(i, j, d2)) = close.first() {
        let key = if s.start == StartLayout::Grid && s.starts.is_none() {
            "swarm.uavs"
        } else {
            "swarm.starts"
        };
        return Err(c.err(
            key,
            format!(
                "UAVs {i} and {j} start {:.1} m apart, within the collision distance {} m",
                d2.sqrt(),
                s.metrics.collide_distance
            ),
        ));
    }
    if s.starts.is_none()
        && s.start == StartLayout::Line
        && s.uavs > 1
        && s.spacing <= s.metrics.collide_distance
    {
        return Err(c.err(
            "swarm.spacing_m",
            format!(
                "start spacing {} m puts UAVs within the collision distance {} m of each other",
                s.spacing, s.metrics.collide_distance
            ),
        ));
    }
    Ok(())
}
