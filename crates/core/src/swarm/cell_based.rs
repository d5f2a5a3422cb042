//! The cell-based reference of docs/MODEL.md §6, "Nigam-style": every UAV flies
//! to the coarse cell it scores best, `age − w_d · distance / v_c`, under the
//! same dynamics as the potential-field schemes.
//!
//! The readings the text allows are keys: whether the UAVs repel each other
//! (`uav_repulsion`), feel the obstacle field (`obstacle_avoidance`: "they
//! take no consideration of obstacle avoidance"), pick anew at every step
//! (`repick_every_step`) and may pick a cell another UAV targets
//! (`shared_targets`). Targets that a UAV cannot reach are dropped after
//! `2 d / v_c + 60 s` and barred for τ_age, and a target counts as done when
//! half of its cells are in some UAV's disk, so no UAV orbits a target forever.
//! Every one of these numbers is a [`CellParams`] field (the scenario's `[cells]`).

use crate::coverage::CoverageGrid;
use crate::world::World;
use glam::DVec2;

/// `[cells]`: the planner's constants (docs/MODEL.md §6), as the scenario
/// file writes them. `Default` is docs/MODEL.md's.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CellParams {
    /// Side of a coarse cell, m (`None`: about Rc, `W / round(W / Rc)`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub size_m: Option<f64>,
    /// Weight of the distance term, w_d (s of age per s of flight).
    pub distance_weight: f64,
    /// Fraction of a target's cells seen in one step that makes it done.
    pub cover_fraction: f64,
    /// A target not done within `timeout_factor · d / v_c + timeout_slack_s` is dropped.
    pub timeout_factor: f64,
    /// See `timeout_factor`, s.
    pub timeout_slack_s: f64,
    /// The UAVs repel each other (the collision field acts).
    pub uav_repulsion: bool,
    /// Every UAV picks its target anew at every step, not only when its
    /// target is done.
    pub repick_every_step: bool,
    /// A UAV may pick a cell another UAV already targets.
    pub shared_targets: bool,
    /// The obstacle field acts on the planner's UAVs (false: "they take no
    /// consideration of obstacle avoidance", docs/MODEL.md §6).
    pub obstacle_avoidance: bool,
}

impl Default for CellParams {
    fn default() -> Self {
        Self {
            size_m: None,
            distance_weight: 1.0,
            cover_fraction: 0.5,
            timeout_factor: 2.0,
            timeout_slack_s: 60.0,
            // The fitted values (docs/MODEL.md §9a); the first
            // reconstruction's are crates/core/scenarios/params/reconstruction.toml.
            uav_repulsion: false,
            repick_every_step: true,
            shared_targets: true,
            obstacle_avoidance: false,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Target {
    cell: usize,
    deadline: f64,
}

/// Coarse cells and every UAV's target.
#[derive(Debug, Clone)]
pub struct CellPlanner {
    size: DVec2,
    /// Cell centres.
    centres: Vec<DVec2>,
    /// Whether a cell may be a target (centre clear of obstacles, some surveyable fine cell).
    open: Vec<bool>,
    /// Fine (coverage-grid) cells of each coarse cell that are surveyable.
    members: Vec<Vec<u32>>,
    barred_until: Vec<f64>,
    targets: Vec<Option<Target>>,
    params: CellParams,
    speed: f64,
    tau_age: f64,
    picks: u64,
    drops: u64,
    /// Each cell's age at the last update (scratch, kept between steps).
    ages: Vec<f64>,
}

impl CellPlanner {
    /// Coarse cells about `params.size_m` (default `rc`) wide over `world`
    /// (`round(W / size)` per axis), for `n` UAVs flying at `speed`; `grid`
    /// gives the fine cells; a dropped target is barred for `tau_age`.
    pub fn new(
        world: &World,
        grid: &CoverageGrid,
        params: CellParams,
        rc: f64,
        n: usize,
        speed: f64,
        tau_age: f64,
    ) -> Self {
        let (w, h) = (world.roi.width, world.roi.height);
        let side = params.size_m.unwrap_or(rc);
        let nx = ((w / side).round() as usize).max(1);
        let ny = ((h / side).round() as usize).max(1);
        let size = DVec2::new(w / nx as f64, h / ny as f64);
        let mut centres = Vec::with_capacity(nx * ny);
        let mut members = vec![Vec::new(); nx * ny];
        for j in 0..ny {
            for i in 0..nx {
                centres.push(DVec2::new(
                    (i as f64 + 0.5) * size.x,
                    (j as f64 + 0.5) * size.y,
                ));
            }
        }
        let fine = grid.cell();
        for fj in 0..grid.ny() {
            for fi in 0..grid.nx() {
                if grid.is_blocked(fi, fj) {
                    continue;
                }
                let c = DVec2::new((fi as f64 + 0.5) * fine, (fj as f64 + 0.5) * fine);
                let ci = ((c.x / size.x) as usize).min(nx - 1);
                let cj = ((c.y / size.y) as usize).min(ny - 1);
                members[cj * nx + ci].push((fj * grid.nx() + fi) as u32);
            }
        }
        let open = centres
            .iter()
            .zip(&members)
            .map(|(c, m)| {
                !m.is_empty()
                    && world
                        .obstacles
                        .iter()
                        .all(|o| o.is_zone() || !o.contains(*c))
            })
            .collect();
        Self {
            size,
            barred_until: vec![f64::NEG_INFINITY; centres.len()],
            centres,
            open,
            members,
            targets: vec![None; n],
            params,
            speed,
            tau_age,
            picks: 0,
            drops: 0,
            ages: Vec::new(),
        }
    }

    /// Whether coarse cell `c` may be a target.
    pub fn is_open(&self, c: usize) -> bool {
        self.open[c]
    }
    /// Number of coarse cells.
    pub fn len(&self) -> usize {
        self.centres.len()
    }
    /// Whether there are no coarse cells (never: a ROI has at least one).
    pub fn is_empty(&self) -> bool {
        self.centres.is_empty()
    }
    /// The surveyable fine cells (coverage-grid indices) of coarse cell `c`.
    pub fn members(&self, c: usize) -> &[u32] {
        &self.members[c]
    }
    /// Centre of coarse cell `c`.
    pub fn centre(&self, c: usize) -> DVec2 {
        self.centres[c]
    }
    /// UAV `i`'s target cell.
    pub fn target(&self, i: usize) -> Option<usize> {
        self.targets.get(i).copied().flatten().map(|t| t.cell)
    }
    /// Targets picked and targets dropped as unreachable, so far.
    pub fn counts(&self) -> (u64, u64) {
        (self.picks, self.drops)
    }

    /// Mean age (s) of coarse cell `c`'s surveyable fine cells.
    pub fn age(&self, c: usize, grid: &CoverageGrid, dt: f64) -> f64 {
        let m = &self.members[c];
        let sum: u64 = m
            .iter()
            .map(|&k| u64::from(grid.age_steps(k as usize).unwrap_or(0)))
            .sum();
        sum as f64 * dt / m.len().max(1) as f64
    }

    fn covered_now(&self, c: usize, grid: &CoverageGrid) -> bool {
        let m = &self.members[c];
        let seen = m.iter().filter(|&&k| grid.inside_now(k as usize)).count();
        seen as f64 >= self.params.cover_fraction * m.len() as f64
    }

    /// Updates the targets at time `t` (after the grid was stamped): finishes,
    /// drops and re-picks them in UAV index order.
    pub fn update(&mut self, t: f64, positions: &[DVec2], grid: &CoverageGrid, dt: f64) {
        self.update_knowing(t, positions, grid, dt, None);
    }

    /// [`update`](Self::update) where, without `shared_targets`, UAV `i`
    /// keeps off the cells `claimed[i]` that the other UAVs told it they
    /// target (`[comms]`, docs/MODEL.md §9f), not the planner's own list.
    pub fn update_knowing(
        &mut self,
        t: f64,
        positions: &[DVec2],
        grid: &CoverageGrid,
        dt: f64,
        claimed: Option<&[Vec<usize>]>,
    ) {
        let reach = 0.5 * self.size.x.min(self.size.y);
        if self.params.repick_every_step {
            self.targets.iter_mut().for_each(|tg| *tg = None);
        }
        for (i, &p) in positions.iter().enumerate() {
            if let Some(tg) = self.targets[i] {
                let done =
                    p.distance(self.centres[tg.cell]) <= reach || self.covered_now(tg.cell, grid);
                if done {
                    self.targets[i] = None;
                } else if t > tg.deadline {
                    self.targets[i] = None;
                    self.barred_until[tg.cell] = t + self.tau_age;
                    self.drops += 1;
                }
            }
        }
        // Each open cell's age, once for every UAV that picks this step.
        let mut ages = std::mem::take(&mut self.ages);
        ages.clear();
        if self.targets.iter().any(Option::is_none) {
            ages.extend((0..self.centres.len()).map(|c| {
                if self.open[c] {
                    self.age(c, grid, dt)
                } else {
                    0.0
                }
            }));
        }
        for (i, &p) in positions.iter().enumerate() {
            if self.targets[i].is_some() {
                continue;
            }
            let mut best: Option<(f64, usize)> = None;
            for (c, &age) in ages.iter().enumerate() {
                let taken = || match claimed {
                    Some(claimed) => claimed.get(i).is_some_and(|heard| heard.contains(&c)),
                    None => self
                        .targets
                        .iter()
                        .any(|tg| tg.is_some_and(|tg| tg.cell == c)),
                };
                if !self.open[c]
                    || self.barred_until[c] > t
                    || !self.params.shared_targets && taken()
                {
                    continue;
                }
                let d = p.distance(self.centres[c]);
                let score = age - self.params.distance_weight * d / self.speed;
                if best.is_none_or(|(s, _)| score > s) {
                    best = Some((score, c));
                }
            }
            if let Some((_, c)) = best {
                let d = p.distance(self.centres[c]);
                self.targets[i] = Some(Target {
                    cell: c,
                    deadline: t
                        + self.params.timeout_factor * d / self.speed
                        + self.params.timeout_slack_s,
                });
                self.picks += 1;
            }
        }
        self.ages = ages;
    }

    /// Forgets UAV `slot` (lost): its target is free again.
    pub fn remove_slot(&mut self, slot: usize) {
        self.targets.remove(slot);
    }

    /// Adds a UAV (joined) as the last slot, with no target yet.
    pub fn add_slot(&mut self) {
        self.targets.push(None);
    }

    /// UAV `i`'s goal point: its target's centre, or `fallback` with none.
    pub fn goal(&self, i: usize, fallback: DVec2) -> DVec2 {
        self.target(i).map_or(fallback, |c| self.centres[c])
    }
}
