//! The 3D sections (`[altitude]`, `[terrain]`, `[camera]`) and the
//! obstacles' heights, into the scenario's [`Air`]; with no `[altitude]`,
//! none (and a height, a `[terrain]` or a `[camera]` is refused).

use super::rules::Check;
use crate::air::{Air, Volume};
use crate::scenario::ScenarioError;
use crate::scenario::file::ScenarioFile;
use crate::swarm::UavState;
use crate::world::World;
use glam::DVec2;

/// The checked third dimension of `file`, or none for a 2D scenario; the
/// ground above the ceiling is appended to `world`'s obstacles as walls.
pub(super) fn air(
    check: &Check,
    file: &ScenarioFile,
    world: &mut World,
    starts: &[UavState],
    dynamics: &crate::swarm::dynamics::DynamicsParams,
    dt: f64,
    rc: f64,
) -> Result<Option<Air>, ScenarioError> {
    let Some(altitude) = &file.altitude else {
        for (key, given) in [
            ("terrain", file.terrain.is_some()),
            ("camera", file.camera.is_some()),
        ] {
            if given {
                return Err(check.err(
                    key,
                    format!("[{key}] is for flight at altitude: add an [altitude] section"),
                ));
            }
        }
        if let Some(i) = file
            .obstacles
            .iter()
            .position(|o| o.height_m.or(o.top_m).or(o.floor_m).is_some())
        {
            return Err(check.err(
                &format!("obstacles[{i}]"),
                "a height is for flight at altitude: add an [altitude] section (in 2D an obstacle is a wall)",
            ));
        }
        return Ok(None);
    };
    let altitude = altitude
        .validate(dynamics.cruise_speed, dt)
        .map_err(check.under("altitude"))?;
    let terrain = match &file.terrain {
        Some(t) => t.validate(&world.roi).map_err(check.under("terrain"))?,
        None => crate::world::relief::generate(
            crate::world::relief::Relief::Flat,
            &world.roi,
            0.0,
            world.roi.width.max(world.roi.height),
            1,
        )
        .map_err(|e| check.err("terrain", e.to_string()))?,
    };
    let camera = match &file.camera {
        Some(c) => Some(
            c.validate(rc, world.cell, crate::swarm::fields::MAX_REACH)
                .map_err(check.under("camera"))?,
        ),
        None => None,
    };
    let mut volumes = Vec::with_capacity(world.obstacles.len());
    for (i, o) in file.obstacles.iter().enumerate() {
        let key = |k: &str| format!("obstacles[{i}].{k}");
        let ground = o
            .vertices
            .iter()
            .map(|&[x, y]| terrain.height_at(DVec2::new(x, y)))
            .fold(terrain.height_at(world.obstacles[i].centre), f64::max);
        let v = match (o.height_m, o.top_m, o.floor_m) {
            (None, None, None) => Volume::WALL,
            (Some(_), Some(_), _) => {
                return Err(check.err(&key("height_m"), "give height_m or top_m, not both"));
            }
            (Some(_), None, Some(_)) | (None, None, Some(_)) => {
                return Err(check.err(&key("floor_m"), "a no-fly volume's floor_m needs its top_m"));
            }
            (Some(h), None, None) => Volume {
                floor: f64::NEG_INFINITY,
                top: ground + check.positive(&key("height_m"), h)?,
            },
            (None, Some(t), floor) => {
                let top = check.finite(&key("top_m"), t)?;
                let floor = match floor {
                    Some(f) => {
                        let f = check.finite(&key("floor_m"), f)?;
                        if f >= top {
                            return Err(check.err(
                                &key("floor_m"),
                                format!("the floor {f} m is not below the top {top} m"),
                            ));
                        }
                        f
                    }
                    None => f64::NEG_INFINITY,
                };
                if floor == f64::NEG_INFINITY && top <= ground {
                    return Err(check.err(
                        &key("top_m"),
                        format!("{top} m is not above the ground under it ({ground:.1} m)"),
                    ));
                }
                Volume { floor, top }
            }
        };
        volumes.push(v);
    }
    // The no-fly zones of the incidents stand at any height.
    volumes.resize(world.obstacles.len(), Volume::WALL);
    let air = Air::new(
        terrain,
        altitude,
        camera,
        &mut world.obstacles,
        volumes,
        world.cell,
        dynamics.max_speed,
    )
    .map_err(|e| check.err("terrain", format!("the ground above the ceiling: {e}")))?;
    if world.obstacles.len() > crate::scenario::MAX_OBSTACLES {
        return Err(check.err(
            "altitude.max_alt_m",
            format!(
                "the ground above the ceiling makes {} walls: more than {} obstacles in all",
                air.walls,
                crate::scenario::MAX_OBSTACLES
            ),
        ));
    }
    let solid = world.obstacles.len() - air.walls;
    for (k, s) in starts.iter().enumerate() {
        let p = s.pos();
        let floor = air.terrain.height_at(p) + air.altitude.min_agl;
        if floor > air.altitude.max_alt || world.obstacles[solid..].iter().any(|o| o.contains(p)) {
            return Err(check.err(
                "altitude.max_alt_m",
                format!(
                    "UAV {k} starts at ({:.0}, {:.0}) m, where the ground ({:.0} m) plus the \
                     floor is above the ceiling {} m",
                    p.x,
                    p.y,
                    air.terrain.height_at(p),
                    air.altitude.max_alt
                ),
            ));
        }
    }
    Ok(Some(air))
}
