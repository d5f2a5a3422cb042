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
#[non_exhaustive]
pub enum ObstacleSensing {
    /// The paper's sector: radius R_sensing, half angle α_s about the heading.
    Sector,
    /// A full disk of radius R_sensing, for comparison.
    Omni,
}

impl crate::named::Named for ObstacleSensing {
    const WHAT: &str = "mode";
}
crate::named::named_serde!(ObstacleSensing);

/// `[sensing]`: the downward disk and the forward obstacle sector
/// (docs/MODEL.md §3 and §5), as the scenario file writes them. `Default` is
/// docs/MODEL.md's: Rc = 70 m, R_sensing = 150 m, α_s = 60°, sector. In a
/// checked scenario `obstacle_range_m` is the reach flown (raised by
/// `obstacle_range_turn_radii`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensingParams {
    /// Downward sensor radius Rc, m.
    pub rc_m: f64,
    /// Forward sensor radius R_sensing (also the obstacle field's ρ0), m.
    pub obstacle_range_m: f64,
    /// When above 0: the forward sensor's reach follows the speed, ρ0 =
    /// max(`obstacle_range_m`, this many minimum turn radii at v_c), the
    /// obstacle gain η scaled by the cube of the ratio.
    pub obstacle_range_turn_radii: f64,
    /// Forward sector half angle α_s, degrees.
    pub obstacle_half_angle_deg: f64,
    /// `sector` (default) or `omni` (a full disk).
    pub obstacle_sensing: ObstacleSensing,
}

impl Default for SensingParams {
    fn default() -> Self {
        Self {
            rc_m: 70.0,
            obstacle_range_m: 150.0,
            // The fitted value (docs/MODEL.md §9a); the first reconstruction's is 0.
            obstacle_range_turn_radii: 8.5,
            obstacle_half_angle_deg: 60.0,
            obstacle_sensing: ObstacleSensing::Sector,
        }
    }
}

impl SensingParams {
    /// α_s, rad.
    #[inline]
    pub fn half_angle(&self) -> f64 {
        self.obstacle_half_angle_deg.to_radians()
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
    /// In 3D: the third dimension and every UAV's height; a UAV senses only
    /// the obstacles it feels at its height ([`crate::air::Air::felt`]).
    pub heights: Option<(&'a crate::air::Air, &'a [f64])>,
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
        self.update_from(0, states, sight);
    }

    /// [`update`](Self::update) of the UAVs `first..` (`states` is theirs).
    fn update_from(&mut self, first: usize, states: &[UavState], sight: Sight<'_>) {
        let Sight {
            obstacles,
            index,
            params: p,
            active,
            heights,
        } = sight;
        self.starts.clear();
        self.items.clear();
        for (i, s) in states.iter().enumerate() {
            self.starts.push(self.items.len());
            let apex = s.pos();
            index.near(apex, p.obstacle_range_m, &mut self.near);
            for &k in &self.near {
                if !active.get(k).copied().unwrap_or(true) {
                    continue;
                }
                if let Some((air, z)) = heights
                    && !air.felt(k, z[first + i])
                {
                    continue;
                }
                let o = &obstacles[k];
                let seen = match p.obstacle_sensing {
                    ObstacleSensing::Sector => {
                        o.intersects_sector(apex, s.theta, p.obstacle_range_m, p.half_angle())
                    }
                    ObstacleSensing::Omni => o.intersects_disk(apex, p.obstacle_range_m),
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
            .enumerate()
            .map(|(c, (piece, part))| move || piece.update_from(c * chunk, part, sight))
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

    #[cfg(test)]
    /// Whether any UAV senses anything.
    pub fn any(&self) -> bool {
        !self.items.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// UAVs on random walks through forty obstacles (the bucket index):
    /// each step's lists, one pass or in parts, equal a check of every
    /// obstacle.
    #[test]
    fn the_lists_equal_a_check_of_every_obstacle_at_every_step() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(6);
        let obstacles = crate::world::random_polygons(&mut rng, 40, 4000.0, 6..7, 30.0..120.0);
        let index = ObstacleIndex::new(&obstacles);
        let params = SensingParams::default();
        // One obstacle switched off: an absent zone is not sensed.
        let mut active = vec![true; obstacles.len()];
        active[3] = false;
        let sight = Sight {
            obstacles: &obstacles,
            index: &index,
            params: &params,
            active: &active,
            heights: None,
        };
        let mut states: Vec<UavState> = (0..40)
            .map(|_| UavState {
                x: rng.random_range(0.0..4000.0),
                y: rng.random_range(0.0..4000.0),
                theta: rng.random_range(0.0..6.3),
                v: 10.0,
            })
            .collect();
        let (mut one, mut parts) = (Sensed::default(), Sensed::default());
        let serial = |jobs: &mut [Task<'_>]| jobs.iter_mut().for_each(|job| job());
        let mut seen = 0;
        for step in 0..3000 {
            for s in &mut states {
                s.theta += rng.random_range(-0.1..0.1);
                s.x = (s.x + 2.0 * s.theta.cos()).clamp(0.0, 4000.0);
                s.y = (s.y + 2.0 * s.theta.sin()).clamp(0.0, 4000.0);
            }
            // A UAV lost now and then.
            if step % 700 == 699 {
                states.remove(step % states.len());
            }
            one.update(&states, sight);
            parts.update_in_parts(&states, sight, 3, &serial);
            for (i, s) in states.iter().enumerate() {
                let want: Vec<usize> = (0..obstacles.len())
                    .filter(|&k| active[k])
                    .filter(|&k| {
                        obstacles[k].intersects_sector(s.pos(), s.theta, 150.0, params.half_angle())
                    })
                    .collect();
                assert_eq!(one.of(i), want.as_slice(), "step {step} UAV {i}");
                assert_eq!(parts.of(i), want.as_slice(), "step {step} UAV {i}");
                seen += want.len();
            }
        }
        assert!(seen > 1000, "{seen}");
    }
}
