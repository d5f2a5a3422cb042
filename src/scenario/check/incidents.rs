//! The `[[incidents]]`: each one's time inside the run, the keys its kind
//! takes, UAVs that exist when they are lost (and not lost twice), joining
//! ids that are free, well-formed no-fly polygons. Checked in time order, as
//! they will happen.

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

/// The keys each kind takes, for the error that names a stray one.
fn stray(i: &IncidentFile) -> Option<&'static str> {
    let has = |k: &str| match k {
        "uav" => i.uav.is_some(),
        "start" => i.start.is_some(),
        "vertices" => i.vertices.is_some(),
        "until_s" => i.until_s.is_some(),
        "name" => !i.name.is_empty(),
        _ => false,
    };
    let allowed: &[&str] = match i.kind.as_str() {
        "lose" => &["uav"],
        "join" => &["uav", "start"],
        _ => &["vertices", "until_s", "name"],
    };
    ["uav", "start", "vertices", "until_s", "name"]
        .into_iter()
        .find(|k| has(k) && !allowed.contains(k))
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
    order.sort_by(|&a, &b| file.incidents[a].at_s.total_cmp(&file.incidents[b].at_s));
    let mut flying: Vec<bool> = vec![true; n];
    let mut lost_at: Vec<Option<f64>> = vec![None; n];
    let (mut incidents, mut zones) = (Vec::new(), Vec::new());
    for k in order {
        let i = &file.incidents[k];
        let key = |name: &str| format!("incidents[{k}].{name}");
        let at = check.finite(&key("at_s"), i.at_s)?;
        if !(0.0..duration).contains(&at) || (at == 0.0 && i.kind != "no_fly") {
            return Err(check.err(
                &key("at_s"),
                format!(
                    "{at} s is not inside the run (after 0 s, before duration_s = {duration} s)"
                ),
            ));
        }
        if !["lose", "join", "no_fly"].contains(&i.kind.as_str()) {
            return Err(check.err(
                &key("kind"),
                format!("unknown kind `{}` (expected lose, join or no_fly)", i.kind),
            ));
        }
        if let Some(extra) = stray(i) {
            return Err(check.err(
                &key(extra),
                format!("a `{}` incident takes no `{extra}`", i.kind),
            ));
        }
        let uav = || -> Result<usize, ScenarioError> {
            i.uav.map(|u| u as usize).ok_or_else(|| {
                check.err(&key("uav"), format!("a `{}` incident needs `uav`", i.kind))
            })
        };
        match i.kind.as_str() {
            "lose" => {
                let u = uav()?;
                match (flying.get(u), lost_at.get(u).copied().flatten()) {
                    (Some(true), _) if flying.iter().filter(|&&f| f).count() == 1 => {
                        return Err(check.err(
                            &key("uav"),
                            format!("UAV {u} is the last one flying at {at} s: a swarm needs one"),
                        ));
                    }
                    (Some(true), _) => {}
                    (Some(false), Some(t)) => {
                        return Err(check.err(
                            &key("uav"),
                            format!("UAV {u} is lost twice: at {t} s and at {at} s"),
                        ));
                    }
                    _ => {
                        return Err(check.err(
                            &key("uav"),
                            format!(
                                "no UAV {u} flies at {at} s (UAVs 0 to {} start; more join with `join`)",
                                n - 1
                            ),
                        ));
                    }
                }
                flying[u] = false;
                lost_at[u] = Some(at);
                incidents.push(Incident {
                    t: at,
                    kind: IncidentKind::Lose { uav: u },
                });
            }
            "join" => {
                let u = uav()?;
                let next = flying.len();
                if u < next && flying[u] {
                    return Err(
                        check.err(&key("uav"), format!("UAV {u} is already flying at {at} s"))
                    );
                }
                if u > next || next >= MAX_UAVS {
                    return Err(check.err(
                        &key("uav"),
                        format!(
                            "a joining UAV is a new one, UAV {next}, or one lost before; got {u}"
                        ),
                    ));
                }
                let start = join_start(check, &key("start"), i, world, &zones, at, speed)?;
                if u == next {
                    flying.push(true);
                    lost_at.push(None);
                } else {
                    flying[u] = true;
                }
                incidents.push(Incident {
                    t: at,
                    kind: IncidentKind::Join { uav: u, start },
                });
            }
            _ => {
                let until = match i.until_s {
                    Some(u) => {
                        let u = check.finite(&key("until_s"), u)?;
                        if u <= at {
                            return Err(check.err(
                                &key("until_s"),
                                format!("{u} s is not after at_s = {at} s"),
                            ));
                        }
                        u
                    }
                    None => f64::INFINITY,
                };
                let vertices = i.vertices.as_ref().ok_or_else(|| {
                    check.err(&key("vertices"), "a `no_fly` incident needs `vertices`")
                })?;
                if vertices.len() > MAX_VERTICES {
                    return Err(check.err(
                        &key("vertices"),
                        format!(
                            "{} vertices, more than the limit of {MAX_VERTICES}",
                            vertices.len()
                        ),
                    ));
                }
                let name = if i.name.is_empty() {
                    format!("no-fly-{}", zones.len())
                } else {
                    i.name.clone()
                };
                let zone = Obstacle::new(name.clone(), vertices)
                    .map_err(|e| check.err(&key("vertices"), format!("`{name}`: {e}")))?
                    .appearing(at, until);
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

/// A joining UAV's start: the file's, or the entry side's midpoint heading
/// in; inside the ROI, and outside every obstacle and zone there at `at`.
fn join_start(
    check: &Check,
    key: &str,
    i: &IncidentFile,
    world: &World,
    zones: &[Obstacle],
    at: f64,
    speed: f64,
) -> Result<UavState, ScenarioError> {
    let start = match i.start {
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
