//! Groups of UAVs (docs/MODEL.md §4c): each keeps its own region of the ROI
//! under watch, with its own scheme and schedule; the goal and formation
//! fields act within a group, the collision and obstacle fields across the
//! whole swarm. A scenario with no groups is one group over the whole ROI.

use super::schedule::{Intervals, ScheduleParams, Scheme};
use crate::world::{Region, Side};
use std::ops::Range;

/// One group, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    /// Its name, for the metrics.
    pub name: String,
    /// The ids of its UAVs (those that start in it).
    pub uavs: Range<usize>,
    /// The rectangle it keeps under watch.
    pub region: Region,
    /// The side of its region it enters from (side *a* of its schedule).
    pub entry: Side,
    /// Its scheme.
    pub scheme: Scheme,
    /// Its schedule's intervals and goal rules.
    pub schedule: ScheduleParams,
}

impl Group {
    /// Its schedule's intervals over its region, flown at `speed` m/s.
    pub fn intervals(&self, speed: f64) -> Intervals {
        self.schedule.intervals(self.region.roi.width, speed)
    }
}

/// The group of UAV `id`: the one whose ids hold it, else the last (a UAV
/// that joins belongs to the last group; scenarios with several groups have
/// no joins).
pub fn group_of(groups: &[Group], id: usize) -> usize {
    groups
        .iter()
        .position(|g| g.uavs.contains(&id))
        .unwrap_or(groups.len().saturating_sub(1))
}
