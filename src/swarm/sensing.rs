//! The forward obstacle sensor: which obstacles each UAV senses (MODEL.md §3).

use super::UavState;
use crate::scenario::{ObstacleSensing, SensingParams};
use crate::world::{Obstacle, ObstacleIndex};

/// Per-UAV lists of sensed obstacle indices, stored flat so that refreshing
/// them every step allocates nothing.
#[derive(Debug, Clone, Default)]
pub struct Sensed {
    starts: Vec<usize>,
    items: Vec<usize>,
    near: Vec<usize>,
}

impl Sensed {
    /// Recomputes every UAV's list (ascending) from its position and heading;
    /// `index` indexes `obstacles`.
    pub fn update(
        &mut self,
        states: &[UavState],
        obstacles: &[Obstacle],
        index: &ObstacleIndex,
        p: &SensingParams,
    ) {
        self.starts.clear();
        self.items.clear();
        for s in states {
            self.starts.push(self.items.len());
            let apex = s.pos();
            index.near(apex, p.obstacle_range, &mut self.near);
            for &k in &self.near {
                let o = &obstacles[k];
                let seen = match p.mode {
                    ObstacleSensing::Sector => {
                        o.intersects_sector(apex, s.theta, p.obstacle_range, p.half_angle)
                    }
                    ObstacleSensing::Omni => o.intersects_disk(apex, p.obstacle_range),
                };
                if seen {
                    self.items.push(k);
                }
            }
        }
        self.starts.push(self.items.len());
    }

    /// The obstacles UAV `i` senses.
    #[inline]
    pub fn of(&self, i: usize) -> &[usize] {
        match (self.starts.get(i), self.starts.get(i + 1)) {
            (Some(&a), Some(&b)) => &self.items[a..b],
            _ => &[],
        }
    }

    /// Whether any UAV senses anything.
    pub fn any(&self) -> bool {
        !self.items.is_empty()
    }
}
