//! `--export-mission DIR`: each UAV's planned pattern (docs/MODEL.md §4d) as
//! the missions ground stations load, written before the run flies.

use crate::output::write_atomic;
use anyhow::{Result, anyhow, bail};
use std::path::Path;
use surveil::Scenario;
use surveil_core::Simulation;
use surveil_core::named::Named;
use surveil_core::sim::planned_speed;
use surveil_core::swarm::pattern::mission::missions;

/// How far a mission's waypoints may cut the planned path, m.
const TOLERANCE_M: f64 = 1.0;

/// The height of the missions when `--mission-alt` leaves it out: a 3D
/// scenario's cruise height above the ground, else 100 m.
fn altitude(sc: &Scenario, given: Option<f64>) -> Result<f64> {
    match given {
        Some(v) if v.is_finite() && v > 0.0 => Ok(v),
        Some(v) => bail!("--mission-alt {v}: a height above home in metres, more than 0"),
        None => Ok(sc.air().map_or(100.0, |a| a.altitude.cruise_agl)),
    }
}

/// Writes `DIR/uav-<id>.plan` (QGroundControl) and `DIR/uav-<id>.waypoints`
/// (QGC WPL 110) for every planned UAV of `sc`; the count written.
pub fn export(sc: &Scenario, dir: &Path, alt: Option<f64>) -> Result<usize> {
    let flag = format!("--export-mission {}", dir.display());
    let frame = sc.place().ok_or_else(|| {
        anyhow!(
            "{flag}: the scenario has no place on the Earth: give it a [place] \
             (a geojson file, or centre_lon_deg and centre_lat_deg)"
        )
    })?;
    let altitude = altitude(sc, alt)?;
    let sim = Simulation::new(sc);
    let Some(plan) = sim.pattern() else {
        bail!(
            "{flag}: scheme {} flies no plan; only loop and lawnmower do (--scheme loop)",
            sc.scheme().name()
        );
    };
    let all = missions(plan, frame, TOLERANCE_M, altitude, planned_speed(sc));
    std::fs::create_dir_all(dir).map_err(|e| anyhow!("{flag}: cannot create it: {e}"))?;
    for m in &all {
        write_atomic(
            &dir.join(format!("uav-{}.plan", m.uav)),
            &(m.qgc_plan() + "\n"),
        )?;
        write_atomic(&dir.join(format!("uav-{}.waypoints", m.uav)), &m.qgc_wpl())?;
    }
    Ok(all.len())
}
