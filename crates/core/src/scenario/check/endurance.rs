//! `[energy]` and `[[bases]]` (docs/MODEL.md §9d): the section's own values
//! by its `validate()`, then what the world asks of them: every base clear
//! of the obstacles, a watch the fleet can keep (`on_station` ≤ `fleet`), and
//! a store that reaches the ROI and comes back.

use super::rules::Check;
use crate::scenario::ScenarioError;
use crate::scenario::file::ScenarioFile;
use crate::swarm::dynamics::DynamicsParams;
use crate::swarm::energy::Endurance;
use crate::world::World;

/// The checked endurance of `file`, or none where it has no `[energy]`.
pub(super) fn endurance(
    check: &Check<'_>,
    file: &ScenarioFile,
    world: &World,
    dynamics: &DynamicsParams,
    n: usize,
    air: &Option<crate::air::Air>,
) -> Result<Option<Endurance>, ScenarioError> {
    let Some(energy) = &file.energy else {
        if !file.bases.is_empty() {
            return Err(check.err(
                "bases",
                "bases are only flown with an [energy] section (without one, UAVs never need one)",
            ));
        }
        return Ok(None);
    };
    let params = energy.validate().map_err(check.under("energy"))?;
    if file.bases.is_empty() {
        return Err(check.err(
            "energy",
            "an [energy] section needs at least one [[bases]] to go home to",
        ));
    }
    if air.is_some() {
        return Err(check.err(
            "energy",
            "endurance is flown in 2D only so far: a 3D scenario (with [altitude]) cannot \
             have an [energy] section",
        ));
    }
    if !file.groups.is_empty() || file.split.is_some() {
        return Err(check.err(
            "energy",
            "endurance is flown for one swarm so far, not with [[groups]] or [split]",
        ));
    }
    if let Some(k) = file
        .incidents
        .iter()
        .position(|i| matches!(i, crate::scenario::file::IncidentFile::Join { .. }))
    {
        return Err(check.err(
            &format!("incidents[{k}].kind"),
            "with [energy], UAVs join from the bases (the fleet's spares), not by a `join` incident",
        ));
    }
    for (k, base) in file.bases.iter().enumerate() {
        base.validate()
            .map_err(check.under(&format!("bases[{k}]")))?;
        let at = base.at();
        if let Some(o) = world
            .obstacles
            .iter()
            .find(|o| !o.is_zone() && o.contains(at))
        {
            return Err(check.err(
                &format!("bases[{k}].x_m"),
                format!(
                    "the base at ({}, {}) lies inside obstacle `{}`",
                    base.x_m, base.y_m, o.name
                ),
            ));
        }
    }
    let on_station = energy.on_station.unwrap_or(n);
    let fleet = energy.fleet.unwrap_or(n.max(on_station));
    if on_station == 0 {
        return Err(check.err("energy.on_station", "must be at least 1"));
    }
    if on_station > fleet {
        return Err(check.err(
            "energy.on_station",
            format!(
                "{on_station} on station needs a fleet of at least as many, got fleet = {fleet}"
            ),
        ));
    }
    if fleet < n {
        return Err(check.err(
            "energy.fleet",
            format!("the fleet of {fleet} is smaller than the {n} UAVs that start in the air"),
        ));
    }
    if fleet > crate::scenario::MAX_UAVS {
        return Err(check.err(
            "energy.fleet",
            format!(
                "at most {} airframes, got {fleet}",
                crate::scenario::MAX_UAVS
            ),
        ));
    }
    let endurance = Endurance {
        params,
        bases: file.bases.clone(),
        on_station,
        fleet,
    };
    // A sortie must reach the ROI from its nearest base and come back.
    let v = dynamics.cruise_speed;
    let range_m = endurance.endurance_s(v, dynamics.gravity) * v;
    let (k, transit) = endurance.nearest_base(&world.roi);
    if range_m <= 2.0 * transit {
        return Err(check.err(
            "energy.battery_wh",
            format!(
                "the store flies {:.0} m at cruise before its reserve, too little to reach the \
                 ROI from base `{}` ({transit:.0} m away) and come back",
                range_m,
                name(&endurance, k)
            ),
        ));
    }
    Ok(Some(endurance))
}

fn name(e: &Endurance, k: usize) -> String {
    let n = &e.bases[k].name;
    if n.is_empty() {
        format!("base-{k}")
    } else {
        n.clone()
    }
}
