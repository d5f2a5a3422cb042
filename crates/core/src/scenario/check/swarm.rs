//! The `[swarm]` section: the dynamics, and where the UAVs start.

use super::rules::Check;
use crate::metrics::MetricParams;
use crate::scenario::file::{DEFAULT_UAVS, ScenarioFile};
use crate::scenario::starts::{self, StartLayout};
use crate::scenario::{MAX_UAVS, SPEED_RANGE, ScenarioError};
use crate::swarm::UavState;
use crate::swarm::dynamics::DynamicsParams;
use crate::swarm::fields::FieldParams;
use crate::swarm::neighbours::NeighbourGrid;
use crate::world::{ObstacleIndex, Region, Side, World};

pub(super) fn dynamics(
    check: &Check,
    file: &ScenarioFile,
) -> Result<DynamicsParams, ScenarioError> {
    let s = &file.swarm;
    let [lo, hi] = SPEED_RANGE;
    let cruise = check.finite("swarm.speed_mps", s.speed_mps)?;
    if cruise <= 0.0 {
        return Err(check.err(
            "swarm.speed_mps",
            format!("must be greater than 0, got {cruise}"),
        ));
    }
    let cruise = check.in_closed("swarm.speed_mps", cruise, lo, hi)?;
    let min = check.in_open_closed("swarm.min_speed_fraction", s.min_speed_fraction, 0.0, 1.0)?;
    let max = check.finite("swarm.max_speed_fraction", s.max_speed_fraction)?;
    if !(1.0..=10.0).contains(&max) {
        return Err(check.err(
            "swarm.max_speed_fraction",
            format!("must be from 1 to 10, got {max}"),
        ));
    }
    let bank = check.in_open_closed("swarm.bank_max_deg", s.bank_max_deg, 0.0, 80.0)?;
    let gravity = check.positive("swarm.gravity_mps2", s.gravity_mps2)?;
    let k_v = check.non_negative("swarm.speed_gain_per_s", s.speed_gain_per_s)?;
    Ok(DynamicsParams::new(cruise, [min, max], bank, k_v, gravity))
}

/// Every UAV's start: the file's explicit starts, or the line or the grid of
/// `uavs` UAVs; then checked against the ROI, the obstacles and each other.
pub(super) fn starts(
    check: &Check,
    file: &ScenarioFile,
    world: &World,
    dynamics: &DynamicsParams,
    fields: &FieldParams,
    metrics: &MetricParams,
) -> Result<Vec<UavState>, ScenarioError> {
    let s = &file.swarm;
    let file_safe_radius = file.fields.safe_radius_m;
    let layout = s.start;
    let speed = dynamics.cruise_speed;
    let states = match &s.starts {
        Some(list) => {
            if list.is_empty() || list.len() > MAX_UAVS {
                return Err(check.err(
                    "swarm.starts",
                    format!("needs 1 to {MAX_UAVS} starts, got {}", list.len()),
                ));
            }
            if let Some(n) = s.uavs
                && n as usize != list.len()
            {
                return Err(check.err(
                    "swarm.uavs",
                    format!(
                        "is {n}, but swarm.starts lists {} UAVs: give one of the two",
                        list.len()
                    ),
                ));
            }
            let mut out = Vec::with_capacity(list.len());
            for (i, [x, y, h]) in list.iter().enumerate() {
                let key = format!("swarm.starts[{i}]");
                out.push([
                    check.finite(&key, *x)?,
                    check.finite(&key, *y)?,
                    check.finite(&key, *h)?.to_radians(),
                ]);
            }
            starts::explicit(&out, speed)
        }
        None => {
            let n = s.uavs.unwrap_or(DEFAULT_UAVS) as usize;
            if n == 0 || n > MAX_UAVS {
                return Err(check.err(
                    "swarm.uavs",
                    format!("must be from 1 to {MAX_UAVS}, got {n}"),
                ));
            }
            let place = Place {
                world,
                region: Region::whole(world.roi),
                entry: world.entry,
                n,
                count_key: "swarm.uavs",
                spacing_key: "swarm.spacing_m",
            };
            layout_starts(
                check,
                file,
                layout,
                &place,
                metrics,
                fields.safe_radius_m,
                speed,
            )?
        }
    };
    let explicit = s.starts.is_some();
    clear_of_everything(
        check,
        &states,
        explicit,
        layout,
        world,
        file_safe_radius,
        metrics,
    )?;
    Ok(states)
}

/// Where `n` UAVs of the layout start: in `region` (the ROI, or a group's),
/// from `entry`; errors under `count_key` (the count) and `spacing_key`.
pub(super) struct Place<'a> {
    pub(super) world: &'a World,
    pub(super) region: Region,
    pub(super) entry: Side,
    pub(super) n: usize,
    pub(super) count_key: &'a str,
    pub(super) spacing_key: &'a str,
}

/// The line, the spread line or the lattice of `place`'s UAVs (the file's
/// `swarm.spacing_m` and `inset_m`; a lattice clear of the obstacles by
/// `safe_radius`).
pub(super) fn layout_starts(
    check: &Check,
    file: &ScenarioFile,
    layout: StartLayout,
    place: &Place<'_>,
    metrics: &MetricParams,
    safe_radius: f64,
    speed: f64,
) -> Result<Vec<UavState>, ScenarioError> {
    let (s, n, region) = (&file.swarm, place.n, place.region);
    let spacing = match s.spacing_m {
        Some(v) => check.positive("swarm.spacing_m", v)?,
        // The file's R_safe: a reach that follows the speed does not move the starts.
        None => file.fields.safe_radius_m,
    };
    let inset = check.non_negative("swarm.inset_m", s.inset_m)?;
    // The line in the region's own coordinates.
    let local = World {
        roi: region.roi,
        entry: place.entry,
        cell: place.world.cell,
        obstacles: Vec::new(),
    };
    let spacing = match layout {
        StartLayout::Spread => starts::spread_spacing(&local, n),
        _ => spacing,
    };
    match layout {
        StartLayout::Line | StartLayout::Spread => {
            if n > 1 && spacing <= metrics.collide_distance_m {
                let key = if layout == StartLayout::Spread {
                    place.count_key
                } else {
                    place.spacing_key
                };
                return Err(check.err(
                    key,
                    format!(
                        "start spacing {spacing} m puts UAVs within the collision distance {} m \
                         of each other",
                        metrics.collide_distance_m
                    ),
                ));
            }
            Ok(starts::line(&local, n, spacing, inset, speed)
                .into_iter()
                .map(|mut u| {
                    let p = region.global(u.pos());
                    (u.x, u.y) = (p.x, p.y);
                    u
                })
                .collect())
        }
        StartLayout::Grid => starts::grid_in(
            place.world,
            region,
            place.entry,
            n,
            inset,
            safe_radius,
            speed,
        )
        .map_err(|m| check.err(place.count_key, m)),
    }
}

pub(super) fn clear_of_everything(
    check: &Check,
    states: &[UavState],
    explicit: bool,
    layout: StartLayout,
    world: &World,
    safe_radius: f64,
    metrics: &MetricParams,
) -> Result<(), ScenarioError> {
    let roi = world.roi;
    let index = ObstacleIndex::new(&world.obstacles);
    let mut near = Vec::new();
    for (i, u) in states.iter().enumerate() {
        let p = u.pos();
        if !roi.contains(p) {
            return Err(if explicit {
                check.err(
                    "swarm.starts",
                    format!(
                        "UAV {i} starts at ({:.1}, {:.1}), outside the ROI",
                        p.x, p.y
                    ),
                )
            } else {
                check.err(
                    "swarm.uavs",
                    format!(
                        "UAV {i} would start at ({:.1}, {:.1}), outside the ROI: {} UAVs spaced {} m \
                         do not fit along the {} side",
                        p.x,
                        p.y,
                        states.len(),
                        file_spacing(states),
                        world.entry
                    ),
                )
            });
        }
        index.near(p, safe_radius, &mut near);
        for &k in &near {
            let o = &world.obstacles[k];
            if o.distance_lower_bound(p) >= safe_radius {
                continue;
            }
            let key = format!("obstacles[{k}]");
            let d = o.signed_distance(p);
            if d <= 0.0 {
                return Err(check.err(
                    &key,
                    format!(
                        "UAV {i} would start inside `{}`, at ({:.1}, {:.1})",
                        o.name, p.x, p.y
                    ),
                ));
            }
            if d < safe_radius {
                return Err(check.err(
                    &key,
                    format!(
                        "`{}` is {d:.1} m from UAV {i}'s start ({:.1}, {:.1}); starts must be clear \
                         of obstacles by R_safe = {} m",
                        o.name, p.x, p.y, safe_radius
                    ),
                ));
            }
        }
    }
    let positions: Vec<_> = states.iter().map(UavState::pos).collect();
    let mut grid = NeighbourGrid::default();
    grid.rebuild(&positions, metrics.collide_distance_m);
    let mut close = Vec::new();
    grid.pairs_within(&positions, metrics.collide_distance_m, &mut close);
    if let Some(&(i, j, d2)) = close.first() {
        let key = if layout == StartLayout::Grid && !explicit {
            "swarm.uavs"
        } else {
            "swarm.starts"
        };
        return Err(check.err(
            key,
            format!(
                "UAVs {i} and {j} start {:.1} m apart, within the collision distance {} m",
                d2.sqrt(),
                metrics.collide_distance_m
            ),
        ));
    }
    Ok(())
}

/// The spacing of a line abreast (the distance of its first two UAVs).
fn file_spacing(states: &[UavState]) -> f64 {
    match states {
        [a, b, ..] => (a.pos().distance(b.pos()) * 1e6).round() / 1e6,
        _ => 0.0,
    }
}
