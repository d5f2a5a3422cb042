//! The record of a 3D run's heights (docs/MODEL.md §9b.4): the least height
//! above the ground and above the surface, the clearance from obstacles
//! with a height (a UAV over a roof is clear of it), entries into them, and
//! contact with the ground, as events; and the share of the cameras'
//! footprints hidden from them.

use super::EventKind;
use crate::air::Air;
use crate::world::{Obstacle, ObstacleIndex};
use glam::DVec2;

/// How far around a UAV its clearance from obstacles with a height is
/// looked for, m: beyond, it does not lower the record.
pub const CLEARANCE_REACH_M: f64 = 200.0;

/// The least 3D clearance of a UAV at `p`, height `z`, from the obstacles
/// with a finite extent within [`CLEARANCE_REACH_M`] (∞ with none; only
/// those with `active[k]`, all when empty): the plan distance outside the
/// outline and the height gap combined, the height gap above or below it,
/// the (negative) plan depth inside it. `each(k, d, gap)` sees every such
/// obstacle's signed plan distance and height gap.
#[allow(clippy::too_many_arguments)]
pub fn volume_clearance(
    air: &Air,
    obstacles: &[Obstacle],
    index: &ObstacleIndex,
    active: &[bool],
    p: DVec2,
    z: f64,
    near: &mut Vec<usize>,
    mut each: impl FnMut(usize, f64, f64),
) -> f64 {
    near.clear();
    if !air.volumes_given {
        return f64::INFINITY;
    }
    index.near(p, CLEARANCE_REACH_M, near);
    let mut least = f64::INFINITY;
    for &k in near.iter() {
        let v = air.volumes[k];
        if !v.top.is_finite() || !active.get(k).copied().unwrap_or(true) {
            continue;
        }
        let d = obstacles[k].signed_distance(p);
        let gap = v.vertical_gap(z);
        let clearance = if d > 0.0 {
            d.hypot(gap)
        } else if gap > 0.0 {
            gap
        } else {
            d
        };
        least = least.min(clearance);
        each(k, d, gap);
    }
    least
}

/// The running 3D record of a run.
#[derive(Debug, Clone)]
pub struct AirMonitor {
    /// Least height above the ground under a UAV, m.
    pub min_agl: f64,
    /// Least height above the surface under a UAV (the ground or a roof), m.
    pub min_surface: f64,
    /// Least 3D clearance from an obstacle with a height, m (negative inside).
    pub min_clearance: f64,
    /// Times a UAV touched the ground.
    pub contacts: u64,
    /// Times a UAV entered an obstacle with a height.
    pub incursions: u64,
    /// Footprint cells and, of them, those hidden, summed over the steps.
    pub footprint_cells: u64,
    /// See `footprint_cells`.
    pub hidden_cells: u64,
    touching: Vec<bool>,
    inside: Vec<Option<usize>>,
    near: Vec<usize>,
}

/// The 3D metrics of a run (absent from a 2D run's JSON).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AirMetrics {
    /// Least height above the ground under a UAV, m.
    pub min_agl_m: f64,
    /// Least height above the surface under a UAV (ground or roof), m.
    pub min_terrain_clearance_m: f64,
    /// Times a UAV touched the ground (each a collision event `terrain_contact`).
    pub terrain_contacts: u64,
    /// Share of the footprints' cells hidden by the ground or buildings, over the run.
    pub occluded_fraction: f64,
}

impl AirMonitor {
    /// A record for `n` UAVs.
    pub fn new(n: usize) -> Self {
        Self {
            min_agl: f64::INFINITY,
            min_surface: f64::INFINITY,
            min_clearance: f64::INFINITY,
            contacts: 0,
            incursions: 0,
            footprint_cells: 0,
            hidden_cells: 0,
            touching: vec![false; n],
            inside: vec![None; n],
            near: Vec::new(),
        }
    }

    /// Forgets UAV `slot` (lost).
    pub fn remove_slot(&mut self, slot: usize) {
        self.touching.remove(slot);
        self.inside.remove(slot);
    }

    /// Adds a UAV (joined) as the last slot.
    pub fn add_slot(&mut self) {
        self.touching.push(false);
        self.inside.push(None);
    }

    /// Checks the UAVs at `positions` and heights `alts` after a step;
    /// appends ground contacts and entries into obstacles with a height to
    /// `events` (only obstacles with `active[k]`, all when empty).
    #[allow(clippy::too_many_arguments)]
    pub fn observe(
        &mut self,
        air: &Air,
        obstacles: &[Obstacle],
        index: &ObstacleIndex,
        active: &[bool],
        positions: &[DVec2],
        alts: &[f64],
        events: &mut Vec<EventKind>,
    ) {
        for (i, (&p, &z)) in positions.iter().zip(alts).enumerate() {
            let ground = air.terrain.height_at(p);
            let agl = z - ground;
            self.min_agl = self.min_agl.min(agl);
            let touching = agl <= 0.0;
            if touching && !self.touching[i] {
                self.contacts += 1;
                events.push(EventKind::TerrainContact { uav: i, agl });
            }
            self.touching[i] = touching;
            let mut surface = ground;
            let mut now_inside = None;
            let clearance = volume_clearance(
                air,
                obstacles,
                index,
                active,
                p,
                z,
                &mut self.near,
                |k, d, gap| {
                    let v = air.volumes[k];
                    if d <= 0.0 {
                        if v.is_building() {
                            surface = surface.max(v.top);
                        }
                        if gap == 0.0 && now_inside.is_none() {
                            now_inside = Some(k);
                        }
                    }
                },
            );
            self.min_clearance = self.min_clearance.min(clearance);
            self.min_surface = self.min_surface.min(z - surface);
            if let Some(k) = now_inside
                && self.inside[i].is_none()
            {
                self.incursions += 1;
                events.push(EventKind::Incursion {
                    uav: i,
                    obstacle: k,
                });
            }
            self.inside[i] = now_inside;
        }
    }

    /// Adds one camera's look to the occlusion tally.
    pub fn observe_look(&mut self, cells: u32, hidden: u32) {
        self.footprint_cells += u64::from(cells);
        self.hidden_cells += u64::from(hidden);
    }

    /// The metrics so far.
    pub fn metrics(&self) -> AirMetrics {
        let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
        AirMetrics {
            min_agl_m: finite(self.min_agl),
            min_terrain_clearance_m: finite(self.min_surface),
            terrain_contacts: self.contacts,
            occluded_fraction: if self.footprint_cells == 0 {
                0.0
            } else {
                self.hidden_cells as f64 / self.footprint_cells as f64
            },
        }
    }
}
