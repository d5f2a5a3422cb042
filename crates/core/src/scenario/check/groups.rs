//! `[[groups]]` (docs/MODEL.md §4c): each group's count, region, entry side,
//! scheme and schedule, and its UAVs' starts on its own entry side. With no
//! groups the scenario keeps none, and flies as one swarm over the whole ROI.

use super::rules::Check;
use super::swarm::{Place, clear_of_everything, layout_starts};
use crate::metrics::MetricParams;
use crate::scenario::file::{DEFAULT_UAVS, GroupFile, IncidentFile, ScenarioFile};
use crate::scenario::{MAX_UAVS, ScenarioError};
use crate::swarm::UavState;
use crate::swarm::dynamics::DynamicsParams;
use crate::swarm::groups::Group;
use crate::swarm::schedule::Scheme;
use crate::world::{Region, Roi, World};
use glam::DVec2;

/// The most groups a scenario may declare.
pub const MAX_GROUPS: usize = 10_000;

/// What the groups need from the rest of the scenario.
pub(super) struct Context<'a> {
    pub(super) world: &'a World,
    pub(super) scheme: Scheme,
    pub(super) dynamics: &'a DynamicsParams,
    pub(super) metrics: &'a MetricParams,
    pub(super) dt: f64,
    /// R_safe as flown (the grid layout keeps its lattice this far from obstacles).
    pub(super) safe_radius: f64,
}

/// The groups of `[split]`: the ROI in `count` tiles, rows × columns with
/// rows the largest divisor of `count` not above its square root, the `n`
/// UAVs shared out (the first tiles take one more when they do not divide).
fn tiles(count: usize, n: usize, roi: Roi) -> Vec<GroupFile> {
    let rows = (1..=count)
        .take_while(|r| r * r <= count)
        .filter(|r| count.is_multiple_of(*r))
        .last()
        .unwrap_or(1);
    let cols = count / rows;
    let (w, h) = (roi.width / cols as f64, roi.height / rows as f64);
    (0..count)
        .map(|k| {
            let (r, c) = (k / cols, k % cols);
            GroupFile {
                name: Some(format!("tile {r},{c}")),
                uavs: (n / count + usize::from(k < n % count)) as u32,
                region: Some([
                    c as f64 * w,
                    r as f64 * h,
                    if c + 1 == cols {
                        roi.width
                    } else {
                        (c + 1) as f64 * w
                    },
                    if r + 1 == rows {
                        roi.height
                    } else {
                        (r + 1) as f64 * h
                    },
                ]),
                entry_side: None,
                scheme: None,
                schedule: None,
            }
        })
        .collect()
}

/// The groups as declared: the file's `[[groups]]`, or the tiles of its `[split]`.
fn declared(check: &Check, file: &ScenarioFile, roi: Roi) -> Result<Vec<GroupFile>, ScenarioError> {
    let Some(sp) = &file.split else {
        return Ok(file.groups.clone());
    };
    if !file.groups.is_empty() {
        return Err(check.err("split", "declare [[groups]] or ask for a [split], not both"));
    }
    let n = file.swarm.uavs.unwrap_or(DEFAULT_UAVS) as usize;
    let count = sp.groups as usize;
    if count == 0 || count > MAX_GROUPS.min(n) {
        return Err(check.err(
            "split.groups",
            format!(
                "must be from 1 to the number of UAVs ({n}) and at most {MAX_GROUPS}, got {count}"
            ),
        ));
    }
    Ok(tiles(count, n, roi))
}

/// A group's `region = [x0, y0, x1, y1]` (none: the whole ROI), inside the
/// ROI and at least two coverage cells on a side.
fn region(
    check: &Check,
    key: &str,
    region: Option<[f64; 4]>,
    world: &World,
) -> Result<Region, ScenarioError> {
    let roi = world.roi;
    let Some([x0, y0, x1, y1]) = region else {
        return Ok(Region::whole(roi));
    };
    for v in [x0, y0, x1, y1] {
        check.finite(key, v)?;
    }
    let min = 2.0 * world.cell;
    if !(x0 >= 0.0 && y0 >= 0.0 && x1 <= roi.width && y1 <= roi.height)
        || x1 - x0 < min
        || y1 - y0 < min
    {
        return Err(check.err(
            key,
            format!(
                "[{x0}, {y0}, {x1}, {y1}] must be [x0, y0, x1, y1] inside the ROI [0, {}] × \
                 [0, {}], at least {min} m (two coverage cells) on a side",
                roi.width, roi.height
            ),
        ));
    }
    Ok(Region {
        origin: DVec2::new(x0, y0),
        roi: Roi {
            width: x1 - x0,
            height: y1 - y0,
        },
    })
}

/// What `n_groups` groups rule out in the rest of the file: more than
/// [`MAX_GROUPS`], explicit starts, a joining UAV (which group it joins is
/// not said).
fn allowed_with(check: &Check, file: &ScenarioFile, n_groups: usize) -> Result<(), ScenarioError> {
    if n_groups > MAX_GROUPS {
        return Err(check.err(
            "groups",
            format!("{n_groups} groups, more than the limit of {MAX_GROUPS}"),
        ));
    }
    if file.swarm.starts.is_some() {
        return Err(check.err(
            "swarm.starts",
            "explicit starts and [[groups]] do not go together: each group starts on its own \
             entry side",
        ));
    }
    if n_groups > 1
        && let Some(k) = file
            .incidents
            .iter()
            .position(|i| matches!(i, IncidentFile::Join { .. }))
    {
        return Err(check.err(
            &format!("incidents[{k}].kind"),
            "a UAV joining is not available with several [[groups]]: which group it joins is not said",
        ));
    }
    Ok(())
}

/// The declared groups and every UAV's start, group after group.
pub(super) fn groups(
    check: &Check,
    file: &ScenarioFile,
    cx: &Context<'_>,
) -> Result<(Vec<Group>, Vec<UavState>), ScenarioError> {
    let split = file.split.as_ref();
    let declared = declared(check, file, cx.world.roi)?;
    let n_groups = declared.len();
    allowed_with(check, file, n_groups)?;
    let layout = file.swarm.start;
    let mut groups = Vec::with_capacity(n_groups);
    let mut states = Vec::new();
    for (k, g) in declared.iter().enumerate() {
        // A tile's errors are the split's.
        let key = |name: &str| match split {
            Some(_) => "split.groups".to_string(),
            None => format!("groups[{k}].{name}"),
        };
        let n = g.uavs as usize;
        if n == 0 || states.len() + n > MAX_UAVS {
            return Err(check.err(
                &key("uavs"),
                format!(
                    "must be at least 1, and all groups at most {MAX_UAVS} UAVs, got {n} (after {})",
                    states.len()
                ),
            ));
        }
        let region = region(check, &key("region"), g.region, cx.world)?;
        let entry = g.entry_side.unwrap_or(cx.world.entry);
        let scheme = g.scheme.unwrap_or(cx.scheme);
        if n_groups > 1 && matches!(scheme, Scheme::CellBased | Scheme::External) {
            return Err(check.err(
                &key("scheme"),
                format!(
                    "`{scheme}` steers the whole swarm: with several [[groups]], a group flies \
                     fixed, to-and-fro, quarter, composite or age-seeking"
                ),
            ));
        }
        let (section, skey) = match &g.schedule {
            Some(s) => (s, key("schedule")),
            None => (&file.schedule, "schedule".to_string()),
        };
        let speed = cx.dynamics.cruise_speed;
        section
            .validate(scheme, region.roi.width, speed, cx.dt)
            .map_err(check.under(&skey))?;
        let first = states.len();
        let (count_key, spacing_key) = (key("uavs"), key("uavs"));
        let place = Place {
            world: cx.world,
            region,
            entry,
            n,
            count_key: &count_key,
            spacing_key: &spacing_key,
        };
        states.extend(layout_starts(
            check,
            file,
            layout,
            &place,
            cx.metrics,
            cx.safe_radius,
            speed,
        )?);
        groups.push(Group {
            name: g.name.clone().unwrap_or_else(|| format!("group {k}")),
            uavs: first..states.len(),
            region,
            entry,
            scheme,
            schedule: section.clone(),
        });
    }
    if let Some(n) = file.swarm.uavs
        && n as usize != states.len()
    {
        return Err(check.err(
            "swarm.uavs",
            format!(
                "is {n}, but the [[groups]] hold {} UAVs: give one of the two",
                states.len()
            ),
        ));
    }
    clear_of_everything(
        check,
        &states,
        false,
        layout,
        cx.world,
        file.fields.safe_radius_m,
        cx.metrics,
    )?;
    Ok((groups, states))
}
