//! The `[[incidents]]`: each one's time inside the run, UAVs that exist when
//! they are lost (and not lost twice), joining ids that are free, well-formed
//! no-fly polygons. Checked in time order, as they will happen. (The keys
//! each kind takes are the parser's: `IncidentFile` is a tagged enum.)

use super::rules::Check;
use crate::scenario::file::{IncidentFile, ScenarioFile};
use crate::scenario::{MAX_OBSTACLES, MAX_UAVS, MAX_VERTICES, ScenarioError};
use crate::swarm::UavState;
use crate::swarm::incidents::{Incident, IncidentKind};
use crate::world::{Obstacle, World};

/// The checked incidents, in time order, and the no-fly zones they bring
/// (appended to the world's obstacles by the caller).
pub(super) struct Checked {
    pub(super) incidents: Vec<Incident>,
    pub(super) zones: Vec<Obstacle>,
}

/// Who flies as the incidents happen, in time order.
struct Fleet {
    /// UAVs at the start.
    starting: usize,
    flying: Vec<bool>,
    lost_at: Vec<Option<f64>>,
}

/// The checks of one incident: its keys' names and the checker.
struct At<'a> {
    check: &'a Check<'a>,
    k: usize,
    at: f64,
}

impl At<'_> {
    fn err(&self, name: &str, message: impl Into<String>) -> ScenarioError {
        self.check
            .err(&format!("incidents[{}].{name}", self.k), message)
    }
}

/// Checks `file.incidents` against the run: `n` UAVs at the start, `world`
/// (the static obstacles), its `duration`, and `speed` for joining UAVs.
pub(super) fn incidents(
    check: &Check,
    file: &ScenarioFile,
    world: &World,
    n: usize,
    duration: f64,
    speed: f64,
) -> Result<Checked, ScenarioError> {
    if file.incidents.len() > MAX_OBSTACLES {
        return Err(check.err(
            "incidents",
            format!(
                "{} incidents, more than the limit of {MAX_OBSTACLES}",
                file.incidents.len()
            ),
        ));
    }
    // In time order (the file's order among equal times), keeping each one's index for its key.
    let mut order: Vec<usize> = (0..file.incidents.len()).collect();
    order.sort_by(|&a, &b| {
        file.incidents[a]
            .at_s()
            .total_cmp(&file.incidents[b].at_s())
    });
    let mut fleet = Fleet {
        starting: n,
        flying: vec![true; n],
        lost_at: vec![None; n],
    };
    let (mut incidents, mut zones) = (Vec::new(), Vec::new());
    for k in order {
        let i = &file.incidents[k];
        let at = check.finite(&format!("incidents[{k}].at_s"), i.at_s())?;
        let here = At { check, k, at };
        let zone = matches!(i, IncidentFile::NoFly { .. });
        if !(0.0..duration).contains(&at) || (at == 0.0 && !zone) {
            return Err(here.err(
                "at_s",
                format!(
                    "{at} s is not inside the run (after 0 s, before duration_s = {duration} s)"
                ),
            ));
        }
        match i {
            IncidentFile::Lose { uav, .. } => {
                let uav = lose(&here, &mut fleet, *uav as usize)?;
                incidents.push(Incident {
                    t: at,
                    kind: IncidentKind::Lose { uav },
                });
            }
            IncidentFile::Join { uav, start, .. } => {
                let uav = join(&here, &mut fleet, *uav as usize)?;
                let start = join_start(&here, *start, world, &zones, speed)?;
                incidents.push(Incident {
                    t: at,
                    kind: IncidentKind::Join { uav, start },
                });
            }
            IncidentFile::NoFly {
                vertices,
                until_s,
                name,
                ..
            } => {
                let (zone, until) = no_fly(&here, vertices, *until_s, name, zones.len())?;
                let obstacle = world.obstacles.len() + zones.len();
                zones.push(zone);
                incidents.push(Incident {
                    t: at,
                    kind: IncidentKind::ZoneOn { obstacle },
                });
                if until.is_finite() && until < duration {
                    incidents.push(Incident {
                        t: until,
                        kind: IncidentKind::ZoneOff { obstacle },
                    });
                }
            }
        }
    }
    // The zones' ends interleave with the rest.
    incidents.sort_by(|a, b| a.t.total_cmp(&b.t));
    Ok(Checked { incidents, zones })
}

/// A lost UAV: one that flies, and not the last one.
fn lose(here: &At, fleet: &mut Fleet, u: usize) -> Result<usize, ScenarioError> {
    let at = here.at;
    match (fleet.flying.get(u), fleet.lost_at.get(u).copied().flatten()) {
        (Some(true), _) if fleet.flying.iter().filter(|&&f| f).count() == 1 => Err(here.err(
            "uav",
            format!("UAV {u} is the last one flying at {at} s: a swarm needs one"),
        )),
        (Some(true), _) => {
            fleet.flying[u] = false;
            fleet.lost_at[u] = Some(at);
            Ok(u)
        }
        (Some(false), Some(t)) => Err(here.err(
            "uav",
            format!("UAV {u} is lost twice: at {t} s and at {at} s"),
        )),
        _ => Err(here.err(
            "uav",
            format!(
                "no UAV {u} flies at {at} s (UAVs 0 to {} start; more join with `join`)",
                fleet.starting - 1
            ),
        )),
    }
}

/// A joining UAV: the next new id, or one lost before.
fn join(here: &At, fleet: &mut Fleet, u: usize) -> Result<usize, ScenarioError> {
    let next = fleet.flying.len();
    if u < next && fleet.flying[u] {
        return Err(here.err("uav", format!("UAV {u} is already flying at {} s", here.at)));
    }
    if u > next || next >= MAX_UAVS {
        return Err(here.err(
            "uav",
            format!("a joining UAV is a new one, UAV {next}, or one lost before; got {u}"),
        ));
    }
    if u == next {
        fleet.flying.push(true);
        fleet.lost_at.push(None);
    } else {
        fleet.flying[u] = true;
    }
    Ok(u)
}

/// A no-fly zone: a well-formed polygon, gone after its start if at all;
/// `count` zones came before it (its default name).
fn no_fly(
    here: &At,
    vertices: &[[f64; 2]],
    until_s: Option<f64>,
    name: &str,
    count: usize,
) -> Result<(Obstacle, f64), ScenarioError> {
    let at = here.at;
    let until = match until_s {
        Some(u) => {
            let u = here
                .check
                .finite(&format!("incidents[{}].until_s", here.k), u)?;
            if u <= at {
                return Err(here.err("until_s", format!("{u} s is not after at_s = {at} s")));
            }
            u
        }
        None => f64::INFINITY,
    };
    if vertices.len() > MAX_VERTICES {
        return Err(here.err(
            "vertices",
            format!(
                "{} vertices, more than the limit of {MAX_VERTICES}",
                vertices.len()
            ),
        ));
    }
    let name = if name.is_empty() {
        format!("no-fly-{count}")
    } else {
        name.to_string()
    };
    let zone = Obstacle::new(name.clone(), vertices)
        .map_err(|e| here.err("vertices", format!("`{name}`: {e}")))?
        .appearing(at, until);
    Ok((zone, until))
}

/// A joining UAV's start: the file's, or the entry side's midpoint heading
/// in; inside the ROI, and outside every obstacle and zone there at `at`.
fn join_start(
    here: &At,
    start: Option<[f64; 3]>,
    world: &World,
    zones: &[Obstacle],
    speed: f64,
) -> Result<UavState, ScenarioError> {
    let (check, at) = (here.check, here.at);
    let key = &format!("incidents[{}].start", here.k);
    let start = match start {
        Some([x, y, heading]) => UavState {
            v: speed,
            theta: check.finite(key, heading)?.to_radians(),
            x: check.finite(key, x)?,
            y: check.finite(key, y)?,
        },
        None => {
            let inward = world.entry.inward();
            let p = world.roi.midpoint(world.entry) + inward;
            UavState {
                v: speed,
                theta: inward.y.atan2(inward.x),
                x: p.x,
                y: p.y,
            }
        }
    };
    let p = start.pos();
    if !world.roi.contains(p) {
        return Err(check.err(key, format!("({:.1}, {:.1}) is outside the ROI", p.x, p.y)));
    }
    if let Some(o) = world
        .obstacles
        .iter()
        .chain(zones)
        .find(|o| o.active_at(at) && o.contains(p))
    {
        return Err(check.err(
            key,
            format!("({:.1}, {:.1}) is inside `{}` at {at} s", p.x, p.y, o.name),
        ));
    }
    Ok(start)
}
