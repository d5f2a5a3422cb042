//! What a simulation hands out: [`Frame`] snapshots for the viewer (built by
//! [`Simulation::frame`](super::Simulation::frame) from what the last step
//! recorded) and the [`Event`]s of the log.

use crate::coverage::CoverageGrid;
use crate::metrics::EventKind;
use crate::swarm::UavState;
use crate::swarm::dynamics::derivative;
use crate::swarm::fields::Forces;
use crate::world::Side;
use glam::DVec2;

/// An event with its time.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Event {
    /// Simulated time, s.
    pub t: f64,
    /// Step number.
    pub step: u64,
    /// What happened.
    pub kind: EventKind,
    /// Where (the UAV, or the midpoint of the two), for the event markers.
    pub at: Option<DVec2>,
}

/// The coverage grid as it stands, for the heatmaps.
#[derive(Debug, Clone, PartialEq)]
pub struct GridSnapshot {
    /// Columns.
    pub nx: usize,
    /// Rows (row 0 at y = 0).
    pub ny: usize,
    /// Cell side, m.
    pub cell: f64,
    /// Age of each cell, s, row-major from y = 0; NaN for blocked cells. A cell
    /// never seen has age t.
    pub ages: Vec<f32>,
    /// Whether each cell has been seen at least once.
    pub seen: Vec<bool>,
}

/// The nearest obstacle point of one UAV.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nearest {
    /// Obstacle index.
    pub obstacle: usize,
    /// Nearest boundary point.
    pub point: DVec2,
    /// Signed clearance, m.
    pub clearance: f64,
}

/// A plain snapshot of the simulation, everything the viewer draws.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct Frame {
    /// Simulated time, s.
    pub t: f64,
    /// Step number.
    pub step: u64,
    /// The flying UAVs' states.
    pub states: Vec<UavState>,
    /// Each state's UAV id (lost UAVs are gone from `states`; ids stay).
    pub ids: Vec<usize>,
    /// The no-fly zones there now (indices into the world's obstacles).
    pub zones: Vec<usize>,
    /// Each field's vector per UAV at these states: what the next step's first
    /// RK4 stage integrates (recorded by the step, not recomputed).
    pub forces: Vec<Forces>,
    /// Each UAV's bank command γ (rad, left positive) under those forces.
    pub bank: Vec<f64>,
    /// Current goal point.
    pub goal: DVec2,
    /// Each UAV's own goal (the cell-based planner's targets), or empty.
    pub targets: Vec<DVec2>,
    /// Current target side.
    pub target_side: Side,
    /// Each group's target side and goal, in the groups' order (empty for
    /// one swarm: `target_side` and `goal` are its).
    pub group_goals: Vec<(Side, DVec2)>,
    /// Obstacles sensed by each UAV.
    pub sensed: Vec<Vec<usize>>,
    /// Each UAV's nearest obstacle within the sensing range.
    pub nearest: Vec<Option<Nearest>>,
    /// Events since the previous frame.
    pub events: Vec<Event>,
    /// Cumulative coverage.
    pub coverage: f64,
    /// Real-time sensed area of the last step, m².
    pub sensed_area: f64,
    /// Mean cell age, s.
    pub age_mean: f64,
    /// The least mean age any strategy could have now on the paths flown
    /// (docs/MODEL.md §9c), s.
    pub age_bound: f64,
    /// Current minimum separation, m (∞ with one UAV).
    pub separation: f64,
    /// Current minimum clearance, m (∞ with no obstacle).
    pub clearance: f64,
    /// The coverage grid, when asked for.
    pub grid: Option<GridSnapshot>,
    /// In 3D, each UAV's height, m (empty in 2D).
    pub alts: Vec<f64>,
    /// In 3D with a camera, each footprint's radius, m (else empty).
    pub footprints: Vec<f64>,
    /// The planned patterns now (docs/MODEL.md §4d; `None` without one):
    /// shared between frames until the plan is laid again.
    pub plan: Option<std::sync::Arc<PlanView>>,
    /// The fleet's watch (`[energy]`, docs/MODEL.md §9d; `None` without).
    pub fleet: Option<FleetView>,
    /// Each UAV's velocity over the ground, m/s: its air velocity plus the
    /// wind and its last gust (`[wind]`, §9e; empty in still air, where it
    /// is the air velocity).
    pub ground_velocity: Vec<DVec2>,
    /// What each UAV believes of the others (`[comms]`, §9f; `None` without).
    pub links: Option<LinksView>,
}

/// What each UAV knows of each other at a frame (docs/MODEL.md §9f), slot
/// by slot: `believed[i·n + j]` is where UAV `i` places UAV `j` now and
/// `age[i·n + j]` the age of the message that told it, `None` without a link.
#[derive(Debug, Clone, PartialEq, Default)]
#[non_exhaustive]
pub struct LinksView {
    /// Believed positions, m.
    pub believed: Vec<Option<DVec2>>,
    /// Message ages, s.
    pub age: Vec<Option<f64>>,
}

/// A fleet with endurance as drawn (docs/MODEL.md §9d).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct FleetView {
    /// Each flying UAV's share of its usable store left, in `states`' order.
    pub energy: Vec<f64>,
    /// Each flying UAV's power in the last step, W.
    pub power: Vec<f64>,
    /// Each flying UAV's phase (`on mission`, `outbound`, `returning`, `holding`).
    pub phase: Vec<&'static str>,
    /// UAVs on mission over the ROI now, and the number wanted.
    pub on_station: (usize, usize),
    /// Airframes on the ground at each base: (turning around, ready).
    pub grounded: Vec<(usize, usize)>,
}

/// The planned patterns as drawn (docs/MODEL.md §4d).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct PlanView {
    /// [`PatternPlanner::version`](crate::swarm::pattern::PatternPlanner::version)
    /// when it was made: a new one when a loss or a join lays a plan again.
    pub version: u64,
    /// Each path flown now, closed, with the UAV that flies it alone (a
    /// lawnmower's) or `None` (a loop's, shared).
    pub paths: Vec<(Option<usize>, Vec<DVec2>)>,
    /// Each lawnmower UAV's strip: (id, `[x0, y0, x1, y1]`).
    pub strips: Vec<(usize, [f64; 4])>,
}

/// Options that change what a simulation keeps, not what it computes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimOptions {
    /// Keep the coverage grid and its metrics (off only for benchmarks of the dynamics).
    pub coverage: bool,
}

impl Default for SimOptions {
    fn default() -> Self {
        Self { coverage: true }
    }
}

impl super::Simulation {
    /// The snapshot of the current moment; `with_grid` adds the coverage grid.
    /// Takes the events since the previous frame.
    ///
    /// The forces and the sensed obstacles are the record the last step left
    /// for the next one's first stage: no field is evaluated here. Only the
    /// nearest obstacle points (drawn, never integrated) are looked up.
    pub fn frame(&mut self, with_grid: bool) -> Frame {
        let sc = &self.sc;
        let states = &self.model.states;
        let forces = &self.stage0.forces;
        let range = sc.sensing.obstacle_range_m;
        let mut near = Vec::new();
        let nearest = states
            .iter()
            .map(|s| {
                let p = s.pos();
                self.index.near(p, range, &mut near);
                near.retain(|&k| self.model.active[k]);
                near.iter()
                    .map(|&k| (k, sc.world.obstacles[k].signed_distance(p)))
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                    .filter(|(_, d)| *d < range)
                    .map(|(k, d)| Nearest {
                        obstacle: k,
                        point: sc.world.obstacles[k].nearest_boundary_point(p),
                        clearance: d,
                    })
            })
            .collect();
        let wind = sc.wind.map(|w| w.estimate());
        let shear = &self.work.shear;
        let bank = states
            .iter()
            .zip(forces)
            .enumerate()
            .map(|(k, (s, f))| {
                let f = match wind {
                    None => f.total(),
                    Some(w) => crate::swarm::wind::steer_at(f.total(), s.v, w, shear, k),
                };
                derivative(s, f, &sc.dynamics).1.tan_bank.atan()
            })
            .collect();
        let grid = if with_grid {
            self.stats.coverage.as_ref().map(|g| GridSnapshot {
                nx: g.nx(),
                ny: g.ny(),
                cell: g.cell(),
                ages: g.ages(sc.dt),
                seen: (0..g.nx() * g.ny()).map(|idx| g.was_seen(idx)).collect(),
            })
        } else {
            None
        };
        let cov = self.stats.coverage.as_ref();
        let frame = Frame {
            t: self.time(),
            step: self.model.step,
            states: states.clone(),
            ids: self.model.ids.clone(),
            zones: (0..sc.world.obstacles.len())
                .filter(|&k| sc.world.obstacles[k].is_zone() && self.model.active[k])
                .collect(),
            forces: forces.clone(),
            bank,
            goal: self.model.schedules[0].goal(),
            targets: self.model.goals.clone(),
            target_side: self.model.schedules[0].side(),
            group_goals: if self.model.schedules.len() > 1 {
                self.model
                    .schedules
                    .iter()
                    .map(|s| (s.side(), s.goal()))
                    .collect()
            } else {
                Vec::new()
            },
            sensed: (0..states.len())
                .map(|i| self.stage0.sensed.of(i).to_vec())
                .collect(),
            nearest,
            events: self.log.events[self.log.sent..].to_vec(),
            coverage: cov.map_or(0.0, CoverageGrid::coverage),
            sensed_area: cov.map_or(0.0, CoverageGrid::sensed_area),
            age_mean: cov.map_or(0.0, |g| g.mean_age(sc.dt)),
            age_bound: self.stats.cover.age_bound_now(sc.dt),
            separation: self.stats.safety.separation.now,
            clearance: self.clearance_now(),
            grid,
            alts: self.alts().to_vec(),
            footprints: self.footprints().to_vec(),
            plan: self.model.plan_view.clone(),
            fleet: self.fleet_view(),
            ground_velocity: self.ground_velocities(),
            links: self.links_view(),
        };
        self.log.sent = self.log.events.len();
        frame
    }
}
