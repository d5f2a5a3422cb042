//! Validation of a [`ScenarioFile`] into a [`Scenario`]: the file's own
//! sections here, one function each (`[roi]`, `[swarm]`, `[[groups]]`,
//! `[[obstacles]]`, `[[incidents]]`); each model section (`[sensing]`,
//! `[fields]`, `[schedule]`, `[cells]`, `[metrics]`, `[events]`) by its own
//! `validate()`, beside its struct, named here by its section.
//!
//! Rules beyond "finite and positive", each with the reason for its bound:
//! - the time step is at most the time-step rule's `0.1 · v_c / (g tan γ_max)`
//!   (RK4 resolves the tightest turn), at least [`MIN_DT`], and the duration a
//!   whole number of steps, at most [`MAX_STEPS`];
//! - the cruise speed lies in [`SPEED_RANGE`];
//! - every schedule interval the scheme uses is at least one step (a goal
//!   switches at most once per step);
//! - starts lie inside the ROI, apart by more than d_collide, and clear of
//!   every obstacle by R_safe;
//! - at most [`MAX_UAVS`] UAVs, [`MAX_CELLS`] coverage cells, [`MAX_OBSTACLES`]
//!   obstacles of at most [`MAX_VERTICES`] vertices.
//!
//! [`MIN_DT`]: super::MIN_DT
//! [`MAX_STEPS`]: super::MAX_STEPS
//! [`SPEED_RANGE`]: super::SPEED_RANGE
//! [`MAX_UAVS`]: super::MAX_UAVS
//! [`MAX_CELLS`]: super::MAX_CELLS
//! [`MAX_OBSTACLES`]: super::MAX_OBSTACLES
//! [`MAX_VERTICES`]: super::MAX_VERTICES

mod air;
mod endurance;
mod groups;
mod incidents;
mod rules;
mod swarm;
mod world;

use super::file::ScenarioFile;
use super::{MAX_STEPS, MIN_DT, Scenario, ScenarioError};
use rules::Check;

/// Checks every value of `file`; see the module docs for the rules.
pub(super) fn scenario(file: &ScenarioFile, source: &str) -> Result<Scenario, ScenarioError> {
    let check = Check { source };
    if file.name.trim().is_empty() {
        return Err(check.err("name", "must not be empty"));
    }
    let scheme = file.scheme;
    let duration = check.positive("duration_s", file.duration_s)?;
    let roi = world::roi(&check, file)?;
    let mut dynamics = swarm::dynamics(&check, file)?;
    let wind = match &file.wind {
        Some(w) => {
            let w = w
                .validate(dynamics.cruise_speed)
                .map_err(check.under("wind"))?;
            if file.altitude.is_none() && w.shear != crate::swarm::wind::Shear::None {
                return Err(check.err(
                    "wind.shear",
                    "a shear law needs heights: only a 3D scenario (with [altitude]) has them",
                ));
            }
            dynamics.wind = w.vector();
            Some(w)
        }
        None => None,
    };
    let dt = match file.dt_s {
        Some(dt) => {
            let dt = check.positive("dt_s", dt)?;
            if dt < MIN_DT {
                return Err(check.err("dt_s", format!("must be at least {MIN_DT} s, got {dt}")));
            }
            if dt > dynamics.max_step() {
                return Err(check.err(
                    "dt_s",
                    format!(
                        "{dt} s is too large for these dynamics: it must be at most a tenth of the \
                         time to turn one radian at the minimum turn radius, \
                         0.1 · v_c / (g tan γ_max) = {:.4} s",
                        dynamics.max_step()
                    ),
                ));
            }
            dt
        }
        None => dynamics.default_step(),
    };
    if dt > duration {
        return Err(check.err(
            "duration_s",
            format!("{duration} s is shorter than one time step (dt_s = {dt} s)"),
        ));
    }
    let steps = check.whole_steps("duration_s", duration, dt)?;
    if steps > MAX_STEPS {
        return Err(check.err(
            "duration_s",
            format!(
                "{duration} s is {steps} steps of {dt} s, more than the limit of {MAX_STEPS} \
                 (the coverage bookkeeping counts steps in 32 bits)"
            ),
        ));
    }
    // Each model section checks itself; the scenario names the section.
    let sensing = (file.sensing)
        .validate(roi.cell, &dynamics)
        .map_err(check.under("sensing"))?;
    let fields = (file.fields)
        .validate(&file.sensing, &dynamics)
        .map_err(check.under("fields"))?;
    (file.schedule)
        .validate(scheme, roi.roi.width, dynamics.cruise_speed, dt)
        .map_err(check.under("schedule"))?;
    let cells = file
        .cells
        .validate(roi.cell)
        .map_err(check.under("cells"))?;
    let pattern = file.pattern.validate().map_err(check.under("pattern"))?;
    let metrics = file.metrics.validate(dt).map_err(check.under("metrics"))?;
    let events = (file.events)
        .validate(fields.safe_radius_m, file.fields.safe_radius_m)
        .map_err(check.under("events"))?;
    let obstacles = world::obstacles(&check, file)?;
    let mut world = crate::world::World {
        roi: roi.roi,
        entry: roi.entry,
        cell: roi.cell,
        obstacles,
    };
    let (groups, starts) = if file.groups.is_empty() && file.split.is_none() {
        let starts = swarm::starts(&check, file, &world, &dynamics, &fields, &metrics)?;
        (Vec::new(), starts)
    } else {
        let cx = groups::Context {
            world: &world,
            scheme,
            dynamics: &dynamics,
            metrics: &metrics,
            dt,
            safe_radius: fields.safe_radius_m,
        };
        groups::groups(&check, file, &cx)?
    };
    let checked = incidents::incidents(
        &check,
        file,
        &world,
        starts.len(),
        duration,
        dynamics.cruise_speed,
    )?;
    world.obstacles.extend(checked.zones);
    let place = world::place(&check, file)?;
    let air = air::air(
        &check,
        file,
        &mut world,
        &starts,
        &dynamics,
        dt,
        sensing.rc_m,
    )?;
    if let (Some(w), Some(a)) = (&wind, &air) {
        // The strongest wind any UAV can meet: at the ceiling over the lowest ground.
        let top = w.speed_mps * w.factor(a.altitude.max_alt - a.terrain.min_height());
        if top >= dynamics.cruise_speed {
            return Err(check.err(
                "wind.speed_mps",
                format!(
                    "the wind grows to {top:.2} m/s at the ceiling, at least the cruise airspeed \
                     ({:.2} m/s): a UAV could not hold every ground track",
                    dynamics.cruise_speed
                ),
            ));
        }
    }
    let endurance = endurance::endurance(&check, file, &world, &dynamics, starts.len(), &air)?;
    let joins = (checked.incidents.iter())
        .filter(|i| matches!(i.kind, crate::swarm::incidents::IncidentKind::Join { .. }))
        .count();
    let comms = comms(&check, file, starts.len() + joins)?;
    Ok(Scenario {
        name: file.name.clone(),
        description: file.description.clone(),
        scheme,
        duration,
        dt,
        seed: file.seed,
        world,
        starts,
        dynamics,
        sensing,
        fields,
        schedule: file.schedule.clone(),
        cells,
        pattern,
        metrics,
        events,
        incidents: checked.incidents,
        groups,
        place,
        air,
        endurance,
        wind,
        comms,
    })
}

/// `[comms]` (docs/MODEL.md §9f), for a swarm of at most `uavs` at once.
fn comms(
    check: &Check,
    file: &ScenarioFile,
    uavs: usize,
) -> Result<Option<crate::swarm::comms::CommsParams>, ScenarioError> {
    let Some(c) = &file.comms else {
        return Ok(None);
    };
    let c = c.validate().map_err(check.under("comms"))?;
    if file.altitude.is_some() {
        return Err(check.err(
            "comms",
            "links are flown in 2D only so far: a 3D scenario (with [altitude]) cannot have a \
             [comms] section",
        ));
    }
    let most = crate::swarm::ALL_PAIRS_MAX;
    if uavs > most {
        return Err(check.err(
            "comms",
            format!(
                "links are flown for at most {most} UAVs at once (each UAV's belief of every \
                 other is kept), and this swarm has up to {uavs}"
            ),
        ));
    }
    Ok(Some(c))
}
