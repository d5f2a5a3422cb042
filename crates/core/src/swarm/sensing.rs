//! The sensors of docs/MODEL.md §3 and §5, their parameters, and the forward
//! obstacle sensor: which obstacles each UAV senses.

use super::UavState;
use crate::coverage::{Task, run_each};
use crate::world::{Obstacle, ObstacleIndex};

/// Which obstacles the forward sensor sees.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    strum::Display,
    strum::IntoStaticStr,
    strum::VariantArray,
)]
#[strum(serialize_all = "kebab-case")]
pub enum ObstacleSensing {
    /// The paper's sector: radius R_sensing, half angle α_s about the heading.
    Sector,
    /// A full disk of radius R_sensing, for comparison.
    Omni,
}

impl crate::named::Named for ObstacleSensing {
    const WHAT: &str = "mode";
}

/// The sensors (docs/MODEL.md §3 and §5), SI units. `Default` is docs/MODEL.md's: Rc = 70 m,
/// R_sensing = 150 m, α_s = 60°, sector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensingParams {
    /// Downward disk radius Rc, m.
    pub rc: f64,
    /// Forward sensor radius R_sensing = ρ0, m.
    pub obstacle_range: f64,
    /// Forward sector half angle α_s, rad.
    pub half_angle: f64,
    /// Sector or omni.
    pub mode: ObstacleSensing,
}

impl Default for SensingParams {
    fn default() -> Self {
        Self {
            rc: 70.0,
            obstacle_range: 150.0,
            half_angle: 60f64.to_radians(),
            mode: ObstacleSensing::Sector,
        }
    }
}

/// What the forward sensors look at: the obstacles, their index, the
/// sensor's parameters, and which obstacles are there (`active[k]`; all,
/// when `active` is empty).
#[derive(Debug, Clone, Copy)]
pub struct Sight<'a> {
    /// Every obstacle (and no-fly zone) of the world.
    pub obstacles: &'a [Obstacle],
    /// Their BVH.
    pub index: &'a ObstacleIndex,
    /// The forward sensor.
    pub params: &'a SensingParams,
    /// Which obstacles stand now.
    pub active: &'a [bool],
}

/// Per-UAV lists of sensed obstacle indices, stored flat so that refreshing
/// them every step allocates nothing.
#[derive(Debug, Clone, Default)]
pub struct Sensed {
    starts: Vec<usize>,
    items: Vec<usize>,
    near: Vec<usize>,
    /// The lists of each part, for [`update_in_parts`](Self::update_in_parts).
    pieces: Vec<Sensed>,
}

impl Sensed {
    /// Recomputes every UAV's list (ascending) from its position and heading.
    pub fn update(&mut self, states: &[UavState], sight: Sight<'_>) {
        let Sight {
            obstacles,
            index,
            params: p,
            active,
        } = sight;
        self.starts.clear();
        self.items.clear();
        for s in states {
            self.starts.push(self.items.len());
            let apex = s.pos();
            index.near(apex, p.obstacle_range, &mut self.near);
            for &k in &self.near {
                if !active.get(k).copied().unwrap_or(true) {
                    continue;
                }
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

    /// [`update`](Self::update) with the UAVs cut into `parts` chunks, each
    /// listed by one job that `run` runs (in any order, possibly at once):
    /// the same lists as one pass.
    pub fn update_in_parts(
        &mut self,
        states: &[UavState],
        sight: Sight<'_>,
        parts: usize,
        run: &dyn Fn(&mut [Task<'_>]),
    ) {
        let parts = parts.clamp(1, states.len().max(1));
        if parts == 1 {
            self.update(states, sight);
            return;
        }
        let chunk = states.len().div_ceil(parts);
        let mut pieces = std::mem::take(&mut self.pieces);
        pieces.resize_with(states.len().div_ceil(chunk), Sensed::default);
        let mut jobs: Vec<_> = pieces
            .iter_mut()
            .zip(states.chunks(chunk))
            .map(|(piece, part)| move || piece.update(part, sight))
            .collect();
        run_each(run, &mut jobs);
        self.starts.clear();
        self.items.clear();
        for piece in &pieces {
            let base = self.items.len();
            let own = &piece.starts[..piece.starts.len() - 1];
            self.starts.extend(own.iter().map(|s| s + base));
            self.items.extend_from_slice(&piece.items);
        }
        self.starts.push(self.items.len());
        self.pieces = pieces;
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
