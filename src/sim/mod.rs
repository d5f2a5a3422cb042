//! [`Simulation`]: owns the swarm, the schedule, the sensors and the metrics;
//! `step()` advances one h, `frame()` takes the snapshot the viewer draws,
//! `summary()` reports the run.

use crate::coverage::{AgeStats, CoverageGrid};
use crate::metrics::events::DebugMonitor;
use crate::metrics::{SafetyMonitor, TimeSample, TurnCounter};
use crate::scenario::Scenario;
use crate::scenario::Scheme;
use crate::swarm::cells::CellPlanner;
use crate::swarm::dynamics::{Rk4Scratch, rk4_step};
use crate::swarm::fields::Forces;
use crate::swarm::neighbours::NeighbourGrid;
use crate::swarm::schedule::{Schedule, Switch};
use crate::swarm::sensing::Sensed;
use crate::swarm::{UavState, initial_states, wrap_angle};
use crate::world::ObstacleIndex;
use forces::FieldEnv;
use glam::DVec2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::sync::Arc;

mod exec;
mod forces;
mod frame;
mod summary;
pub use exec::{Executor, Serial};
pub use frame::{Event, EventKind, Frame, GridSnapshot, Nearest, SimOptions};

/// A running simulation of one scenario.
pub struct Simulation {
    sc: Scenario,
    states: Vec<UavState>,
    step: u64,
    total_steps: u64,
    rng: ChaCha8Rng,
    schedule: Schedule,
    sensed: Sensed,
    coverage: Option<CoverageGrid>,
    turns: Vec<TurnCounter>,
    safety: SafetyMonitor,
    scratch: Rk4Scratch,
    forces: Vec<Forces>,
    grid: NeighbourGrid,
    index: ObstacleIndex,
    planner: Option<CellPlanner>,
    goals: Vec<DVec2>,
    exec: Arc<dyn Executor>,
    prev: Vec<UavState>,
    pos_buf: Vec<DVec2>,
    saturated: Vec<bool>,
    bank: Vec<f64>,
    debug: DebugMonitor,
    debug_events: Vec<EventKind>,
    switches: Vec<Switch>,
    safety_events: Vec<EventKind>,
    events: Vec<Event>,
    events_sent: usize,
    sensed_area_sum: f64,
    age_mean_sum: f64,
    time_to_90: Option<f64>,
    sample_steps: u64,
    samples: Vec<TimeSample>,
}

impl Simulation {
    /// A simulation at t = 0 with every UAV at its start, coverage on.
    pub fn new(scenario: &Scenario) -> Self {
        Self::with_options(scenario, SimOptions::default())
    }

    /// A simulation with explicit [`SimOptions`].
    pub fn with_options(scenario: &Scenario, opts: SimOptions) -> Self {
        let sc = scenario.clone();
        let mut rng = ChaCha8Rng::seed_from_u64(sc.seed);
        let schedule = Schedule::new(
            sc.scheme,
            &sc.schedule,
            sc.world.roi,
            sc.world.entry,
            &mut rng,
        );
        let states = initial_states(&sc);
        let n = states.len();
        let coverage = opts.coverage.then(|| CoverageGrid::new(&sc.world));
        let planner = match (&coverage, sc.scheme) {
            (Some(grid), Scheme::CellBased) => {
                let mut p = CellPlanner::new(
                    &sc.world,
                    grid,
                    sc.sensing.rc,
                    n,
                    sc.dynamics.cruise_speed,
                    sc.metrics.age_threshold,
                );
                let pos: Vec<DVec2> = states.iter().map(UavState::pos).collect();
                p.update(0.0, &pos, grid, sc.dt);
                Some(p)
            }
            _ => None,
        };
        let events = vec![Event {
            t: 0.0,
            step: 0,
            at: Some(schedule.goal()),
            kind: EventKind::SchemeSwitch(Switch {
                t: 0.0,
                leg: 0,
                side: schedule.side(),
                goal: schedule.goal(),
                on_arrival: false,
            }),
        }];
        Self {
            total_steps: sc.steps(),
            sample_steps: ((sc.metrics.sample_every / sc.dt).round() as u64).max(1),
            coverage,
            goals: planner.as_ref().map_or_else(Vec::new, |p| {
                (0..n).map(|i| p.goal(i, schedule.goal())).collect()
            }),
            planner,
            turns: vec![TurnCounter::default(); n],
            safety: SafetyMonitor::new(n, sc.metrics.collide_distance, sc.events.near_miss),
            scratch: Rk4Scratch::default(),
            forces: vec![Forces::default(); n],
            grid: NeighbourGrid::default(),
            index: ObstacleIndex::new(&sc.world.obstacles),
            exec: Arc::new(Serial),
            prev: states.clone(),
            pos_buf: Vec::with_capacity(n),
            saturated: vec![false; n],
            bank: vec![0.0; n],
            debug: DebugMonitor::new(n, sc.events),
            debug_events: Vec::new(),
            sensed: Sensed::default(),
            switches: Vec::new(),
            safety_events: Vec::new(),
            events,
            events_sent: 0,
            sensed_area_sum: 0.0,
            age_mean_sum: 0.0,
            time_to_90: None,
            samples: Vec::new(),
            states,
            step: 0,
            rng,
            schedule,
            sc,
        }
    }

    /// Runs the per-UAV force computation of swarms above
    /// [`ALL_PAIRS_MAX`](crate::swarm::neighbours::ALL_PAIRS_MAX) UAVs on `exec` (by default [`Serial`]).
    /// The results are the same on any executor.
    pub fn set_executor(&mut self, exec: Arc<dyn Executor>) {
        self.exec = exec;
    }

    /// The scenario being run.
    pub fn scenario(&self) -> &Scenario {
        &self.sc
    }
    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.step as f64 * self.sc.dt
    }
    /// Steps taken.
    pub fn step_count(&self) -> u64 {
        self.step
    }
    /// Steps in the whole run.
    pub fn total_steps(&self) -> u64 {
        self.total_steps
    }
    /// Whether the run has reached its duration.
    pub fn finished(&self) -> bool {
        self.step >= self.total_steps
    }
    /// UAV states.
    pub fn states(&self) -> &[UavState] {
        &self.states
    }
    /// The coverage grid (if kept).
    pub fn coverage(&self) -> Option<&CoverageGrid> {
        self.coverage.as_ref()
    }
    /// The cell-based planner (scheme `cell-based`, coverage on).
    pub fn planner(&self) -> Option<&CellPlanner> {
        self.planner.as_ref()
    }
    /// The schedule.
    pub fn schedule(&self) -> &Schedule {
        &self.schedule
    }
    /// Every event so far.
    pub fn events(&self) -> &[Event] {
        &self.events
    }
    /// Time-series samples so far (every `metrics.sample_every_s`, and the end).
    pub fn samples(&self) -> &[TimeSample] {
        &self.samples
    }

    fn centroid(&self) -> DVec2 {
        self.states.iter().map(UavState::pos).sum::<DVec2>() / self.states.len() as f64
    }

    /// Advances the swarm by one step h: schedule, sensing, joint RK4, metrics.
    pub fn step(&mut self) {
        let sc = &self.sc;
        let h = sc.dt;
        let t0 = self.time();
        self.switches.clear();
        let centroid = self.centroid();
        self.schedule
            .update(t0, centroid, &mut self.rng, &mut self.switches);
        for sw in &self.switches {
            self.events.push(Event {
                t: sw.t,
                step: self.step,
                kind: EventKind::SchemeSwitch(*sw),
                at: Some(sw.goal),
            });
        }
        self.sensed
            .update(&self.states, &sc.world.obstacles, &self.index, &sc.sensing);
        self.prev.copy_from_slice(&self.states);

        let goal = self.schedule.goal();
        let env = FieldEnv {
            sc,
            sensed: &self.sensed,
            goal,
            goals: &self.goals,
            exec: &*self.exec,
        };
        let forces = &mut self.forces;
        let grid = &mut self.grid;
        let safety = &mut self.safety;
        let saturated = &mut self.saturated;
        let bank = &mut self.bank;
        let tan_max = sc.dynamics.tan_bank_max;
        rk4_step(
            &mut self.states,
            h,
            &sc.dynamics,
            &mut self.scratch,
            |stage, positions, _, out| {
                env.forces(positions, grid, forces, stage == 0);
                for (o, f) in out.iter_mut().zip(forces.iter()) {
                    *o = f.total();
                }
            },
            |stage, i, info| {
                safety.observe_stage(info.turn_ratio);
                if stage == 0 {
                    saturated[i] = info.saturated;
                    bank[i] = info.tan_bank / tan_max;
                }
            },
        );
        self.step += 1;
        let step = self.step;

        let dynp = &sc.dynamics;
        for i in 0..self.states.len() {
            let dtheta = wrap_angle(self.states[i].theta - self.prev[i].theta);
            let v0 = self.prev[i].v.clamp(dynp.min_speed, dynp.max_speed);
            let limit = dynp.max_turn_rate(v0);
            self.turns[i].observe(dtheta, limit, h);
            self.safety
                .observe_uav_step(self.saturated[i], (dtheta / h).abs() / limit);
        }
        self.pos_buf.clear();
        self.pos_buf.extend(self.states.iter().map(UavState::pos));
        self.safety_events.clear();
        self.safety.observe_positions(
            &self.pos_buf,
            &sc.world,
            &self.index,
            &mut self.safety_events,
        );
        let t = self.time();
        self.debug_events.clear();
        self.debug
            .observe(t, &self.pos_buf, &self.bank, &mut self.debug_events);
        let pos = &self.pos_buf;
        for kind in self
            .safety_events
            .drain(..)
            .chain(self.debug_events.drain(..))
        {
            // At the UAV, or midway between the two.
            let at = match kind.uavs() {
                (Some(a), Some(b)) => Some(pos[a].midpoint(pos[b])),
                (Some(a), None) => Some(pos[a]),
                _ => None,
            };
            self.events.push(Event { t, step, kind, at });
        }

        if let Some(grid) = &mut self.coverage {
            grid.stamp(step as u32, &self.pos_buf, sc.sensing.rc);
            self.sensed_area_sum += grid.sensed_area();
            self.age_mean_sum += grid.mean_age(h);
            if self.time_to_90.is_none() && grid.coverage() >= 0.9 {
                self.time_to_90 = Some(t);
            }
            if let Some(planner) = &mut self.planner {
                planner.update(t, &self.pos_buf, grid, h);
                let fallback = self.schedule.goal();
                for (i, g) in self.goals.iter_mut().enumerate() {
                    *g = planner.goal(i, fallback);
                }
            }
        }
        if step.is_multiple_of(self.sample_steps) || step == self.total_steps {
            self.samples.push(self.sample());
        }
    }

    fn scratch_positions(&self) -> Vec<DVec2> {
        self.states.iter().map(UavState::pos).collect()
    }

    fn age_stats(&self) -> AgeStats {
        self.coverage.as_ref().map_or_else(AgeStats::default, |g| {
            g.age_stats(self.sc.dt, self.sc.metrics.age_threshold)
        })
    }

    fn clearance_now(&self) -> f64 {
        self.states
            .iter()
            .map(|s| self.index.clearance(&self.sc.world.obstacles, s.pos()))
            .fold(f64::INFINITY, f64::min)
    }

    fn sample(&self) -> TimeSample {
        let ages = self.age_stats();
        let grid = self.coverage.as_ref();
        TimeSample {
            t_s: self.time(),
            coverage: grid.map_or(0.0, CoverageGrid::coverage),
            sensed_area_m2: grid.map_or(0.0, CoverageGrid::sensed_area),
            age_mean_s: ages.mean,
            age_max_s: ages.max,
            min_separation_m: self.safety.separation_now,
            min_clearance_m: self.clearance_now(),
        }
    }

    /// Runs to the end of the scenario's duration.
    pub fn run_to_end(&mut self) {
        while !self.finished() {
            self.step();
        }
    }
}
