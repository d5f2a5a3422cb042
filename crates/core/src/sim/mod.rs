//! [`Simulation`]: assembles the core (world, swarm, coverage, metrics) from
//! a checked [`Scenario`]; `step()` advances one h, `frame()` hands out what
//! the last step computed, `summary()` reports the run. This is the only core
//! module that reads a `Scenario`.

pub mod actions;
mod air;
mod build;
mod endurance;
pub mod exec;
mod forces;
mod frame;
mod incidents;
mod links;
mod pattern;
mod phases;
mod pipeline;
mod state;
mod steering;
mod summary;

pub use endurance::{Airframe, Phase};
pub use exec::{Executor, Parcel, Producer, Serial, Task};
pub use frame::{Event, FleetView, Frame, GridSnapshot, LinksView, Nearest, PlanView, SimOptions};
pub use pattern::{plan, planned_speed, predicted_age};
pub use steering::SteerError;

use crate::coverage::{AgeStats, CoverageGrid};
use crate::metrics::{EventKind, TimeSample};
use crate::scenario::Scenario;
use crate::swarm::UavState;
use crate::swarm::cell_based::CellPlanner;
use crate::swarm::dynamics::{Split, rk4_step_drifting};
use crate::swarm::neighbours::ALL_PAIRS_MAX;
use crate::swarm::schedule::{GoalRule, Schedule, Scheme};
use crate::swarm::sensing::Sight;
use crate::world::{ObstacleIndex, wrap_angle};
use forces::{FieldEnv, Refresh};
use glam::DVec2;
use state::{EventLog, Model, StageRecord, Stats, Work};
use std::sync::Arc;

/// A running simulation of one scenario.
pub struct Simulation {
    sc: Scenario,
    index: ObstacleIndex,
    model: Model,
    stage0: StageRecord,
    work: Work,
    stats: Stats,
    log: EventLog,
    exec: Arc<dyn Executor>,
    /// A 3D run's heights and records (none in 2D).
    air: Option<air::AirState>,
    /// The fleet's stores and sorties (none without `[energy]`).
    watch: Option<endurance::Watch>,
}

impl Simulation {
    /// Runs the per-UAV force computation of swarms above
    /// [`crate::swarm::ALL_PAIRS_MAX`] UAVs on `exec` (by default [`Serial`]).
    /// The results are the same on any executor.
    pub fn set_executor(&mut self, exec: Arc<dyn Executor>) {
        self.exec = exec;
    }

    /// Into how many parts the work of `n` UAVs is cut: as many as the
    /// executor finds worth it above [`ALL_PAIRS_MAX`] UAVs, else one.
    fn chunks(&self, n: usize) -> usize {
        if n > ALL_PAIRS_MAX {
            self.exec.chunks(n)
        } else {
            1
        }
    }

    /// The scenario being run.
    pub fn scenario(&self) -> &Scenario {
        &self.sc
    }
    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.model.step as f64 * self.sc.dt
    }
    /// Steps taken.
    pub fn step_count(&self) -> u64 {
        self.model.step
    }
    /// Steps in the whole run.
    pub fn total_steps(&self) -> u64 {
        self.model.total_steps
    }
    /// Whether the run has reached its duration.
    pub fn finished(&self) -> bool {
        self.model.step >= self.model.total_steps
    }
    /// UAV states.
    pub fn states(&self) -> &[UavState] {
        &self.model.states
    }
    /// The coverage grid (if kept).
    pub fn coverage(&self) -> Option<&CoverageGrid> {
        self.stats.coverage.as_ref()
    }
    /// The cell-based planner (scheme `cell-based`, coverage on).
    pub fn planner(&self) -> Option<&CellPlanner> {
        self.model.planner.as_ref()
    }
    /// The schedule (the first group's, with several).
    pub fn schedule(&self) -> &Schedule {
        &self.model.schedules[0]
    }
    /// Every group's schedule, in the groups' order (docs/MODEL.md §4c).
    pub fn schedules(&self) -> &[Schedule] {
        &self.model.schedules
    }
    /// The groups as flown.
    pub fn groups(&self) -> &[crate::swarm::groups::Group] {
        &self.model.groups
    }
    /// The group of each flying UAV, slot by slot.
    pub fn group_of(&self) -> &[usize] {
        &self.model.group_of
    }
    /// Every event so far.
    pub fn events(&self) -> &[Event] {
        &self.log.events
    }
    /// Time-series samples so far (every `metrics.sample_every_s`, and the end).
    pub fn samples(&self) -> &[TimeSample] {
        &self.stats.samples
    }
    /// The sensed area summed over the steps flown, m² (the metrics' mean
    /// sensed area is it over the steps).
    pub fn sensed_area_sum(&self) -> f64 {
        self.stats.cover.sensed_area_sum
    }
    /// The map's mean age summed over the steps flown, s (the metrics'
    /// time-averaged mean age is it over the steps; times the step, the
    /// integral of the mean age over the run, s²).
    pub fn age_mean_sum(&self) -> f64 {
        self.stats.cover.age_mean_sum
    }
    /// How many times the swarm's fields have been evaluated: once per RK4
    /// stage (four per step), and once at the start. Frames add none.
    pub fn field_evaluations(&self) -> u64 {
        self.stage0.evaluations
    }

    /// Advances the swarm by one step h; its stages in order.
    pub fn step(&mut self) {
        self.fly();
        self.stamp_coverage();
        self.sample_if_due();
        self.prepare_next_step();
    }

    /// The step's flight and what watches it: the RK4 step, its turns and
    /// the safety monitors; [`step`](Self::step) and the pipeline's batches
    /// both begin with it.
    fn fly(&mut self) {
        self.integrate();
        self.climb();
        self.model.step += 1;
        self.observe_turns();
        self.draw_energy();
        self.observe_positions();
    }

    /// The joint RK4 step from the recorded first stage; the later stages
    /// evaluate the fields at their own positions.
    fn integrate(&mut self) {
        let sc = &self.sc;
        let Work {
            rk4,
            forces,
            near,
            prev,
            saturated,
            bank,
            drift,
            beliefs,
            shear,
            ..
        } = &mut self.work;
        let beliefs = &beliefs[..];
        prev.copy_from_slice(&self.model.states);
        // Each UAV's gust over the step, from its own generator (by id).
        drift.clear();
        if !self.model.gusts.is_empty() {
            let (gusts, ids) = (&mut self.model.gusts, &self.model.ids);
            drift.extend(
                prev.iter()
                    .zip(ids)
                    .map(|(s, &id)| gusts[id].vector(s.theta)),
            );
        }
        // In 3D, the wind at each UAV's height above the ground (§9e's
        // shear): the difference from the reference wind drifts it, and its
        // guidance estimates the wind where it flies.
        shear.clear();
        if let (Some(w), Some(air), Some(st)) = (&sc.wind, &sc.air, &self.air)
            && w.shear != crate::swarm::wind::Shear::None
        {
            shear.extend(
                prev.iter()
                    .zip(&st.alts)
                    .map(|(s, &z)| w.factor(z - air.terrain.height_at(s.pos()))),
            );
            drift.resize(prev.len(), DVec2::ZERO);
            for (d, &f) in drift.iter_mut().zip(shear.iter()) {
                *d += (f - 1.0) * sc.dynamics.wind;
            }
        }
        let shear = &shear[..];
        // Discrete gusts on top, each UAV's own, at the step's start.
        if !self.model.discrete.is_empty() {
            let t = self.model.step as f64 * sc.dt;
            let (gusts, ids) = (&mut self.model.discrete, &self.model.ids);
            drift.resize(ids.len(), DVec2::ZERO);
            for (d, &id) in drift.iter_mut().zip(ids) {
                *d += gusts[id].at(t);
            }
        }
        // Large swarms keep the first stage's formation field through the step.
        forces.copy_from_slice(&self.stage0.forces);
        let env = FieldEnv::new(
            sc,
            &self.stage0.sensed,
            &self.model.schedules,
            &self.model.group_of,
            &self.model.group_sizes,
            &self.model.goals,
            &*self.exec,
        )
        .at_heights(self.air.as_ref().map_or(&[], |a| &a.alts))
        .with_gains(&self.model.gains)
        .with_homes(&self.model.homes)
        .with_beliefs(beliefs);
        let first = &self.stage0.forces;
        let evaluations = &mut self.stage0.evaluations;
        let safety = &mut self.stats.safety;
        let tan_max = sc.dynamics.tan_bank_max;
        let wind = sc.wind.map(|w| w.estimate());
        let exec = &*self.exec;
        let n = self.model.states.len();
        let split = Split {
            parts: if n > ALL_PAIRS_MAX { exec.chunks(n) } else { 1 },
            run: &|jobs| exec.run_jobs(jobs),
        };
        rk4_step_drifting(
            &mut self.model.states,
            sc.dt,
            &sc.dynamics,
            drift,
            rk4,
            split,
            |stage, positions, states, out| {
                let source = if stage == 0 {
                    first
                } else {
                    env.forces(positions, near, forces, Refresh::None);
                    *evaluations += 1;
                    &*forces
                };
                match wind {
                    None => {
                        for (o, f) in out.iter_mut().zip(source) {
                            *o = f.total();
                        }
                    }
                    // The fields ask for a ground track; the wind triangle
                    // (the UAV's estimate of the wind) turns it into a heading.
                    Some(w) => {
                        for (k, ((o, f), s)) in out.iter_mut().zip(source).zip(states).enumerate() {
                            *o = crate::swarm::wind::steer_at(f.total(), s.v, w, shear, k);
                        }
                    }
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
    }

    /// Turn counts, bank saturation and the step's heading-change ratio.
    fn observe_turns(&mut self) {
        let (h, dynamics) = (self.sc.dt, &self.sc.dynamics);
        let states = self.model.states.iter().zip(&self.work.prev);
        for (i, (now, before)) in states.enumerate() {
            let dtheta = wrap_angle(now.theta - before.theta);
            let v0 = before.v.clamp(dynamics.min_speed, dynamics.max_speed);
            let limit = dynamics.max_turn_rate(v0);
            self.stats.turns[self.model.ids[i]].observe(dtheta, limit, h);
            self.stats
                .safety
                .observe_uav_step(self.work.saturated[i], (dtheta / h).abs() / limit);
        }
    }

    /// Separation, clearance, collisions, incursions, and the debug monitor's
    /// near misses, stuck UAVs and oscillations, into the event log.
    fn observe_positions(&mut self) {
        let t = self.time();
        let positions = &mut self.work.positions;
        positions.clear();
        positions.extend(self.model.states.iter().map(UavState::pos));
        let log = &mut self.log;
        // Above ALL_PAIRS_MAX UAVs the step's pair list holds every pair
        // within R_safe at its end: the monitor's pairs come from it.
        let candidates = self.work.near.pairs.covering(positions.len());
        let (alts, watched) = match &self.air {
            Some(a) => (&a.alts[..], &a.walls[..]),
            None => (&[][..], &self.model.active[..]),
        };
        self.stats.safety.observe_positions(
            positions,
            alts,
            candidates,
            &self.sc.world,
            &self.index,
            watched,
            t,
            &mut log.found,
        );
        let to_goal = &mut self.work.to_goal;
        to_goal.clear();
        let m = &self.model;
        to_goal.extend(positions.iter().enumerate().map(|(i, &p)| {
            let s = &m.schedules[m.group_of.get(i).copied().unwrap_or(0)];
            match m.goals.get(i) {
                Some(&own) => p.distance(own),
                None if s.goal_on_side() => s.distance_to_side(p).abs(),
                None => p.distance(s.goal()),
            }
        }));
        log.debug
            .observe(t, positions, &self.work.bank, to_goal, &mut log.found);
        self.observe_air();
        self.observe_near_misses();
        let log = &mut self.log;
        log.record_found(t, self.model.step, &self.work.positions, &self.model.ids);
    }

    /// Stamps the sensor disks into the coverage grid, updates the time
    /// averages and the cell-based planner's targets.
    fn stamp_coverage(&mut self) {
        let (t, h) = (self.time(), self.sc.dt);
        let parts = self.chunks(self.work.positions.len());
        let cameras = self.stamp_cameras();
        let Some(grid) = &mut self.stats.coverage else {
            return;
        };
        if cameras {
            let air = self.air.as_ref();
            let radius = air.map_or(0.0, |a| a.footprints.iter().copied().fold(0.0, f64::max));
            let ids = &self.model.ids;
            self.stats
                .cover
                .sweep(grid, &self.work.positions, ids, radius);
            self.stats.cover.add_step(grid, self.model.step, h);
        } else {
            let exec = &*self.exec;
            self.stats.cover.stamp(
                grid,
                self.model.step,
                h,
                (&self.work.positions, &self.model.ids),
                self.sc.sensing.rc_m,
                parts,
                &|jobs| {
                    exec.run_jobs(jobs);
                },
            );
        }
        if let Some(planner) = &mut self.model.planner {
            // With links, a UAV knows the others' claims by their messages:
            // each slot's heard claims, gathered once for the update.
            let ids = &self.model.ids;
            let heard: Option<Vec<Vec<usize>>> = self.model.links.as_ref().map(|l| {
                (ids.iter().enumerate())
                    .map(|(i, &to)| {
                        (ids.iter().enumerate())
                            .filter(|&(j, _)| j != i)
                            .filter_map(|(_, &from)| l.claim(to, from))
                            .collect()
                    })
                    .collect()
            });
            planner.update_knowing(t, &self.work.positions, grid, h, heard.as_deref());
            let fallback = self.model.schedules[0].goal();
            for (i, g) in self.model.goals.iter_mut().enumerate() {
                *g = planner.goal(i, fallback);
            }
        }
    }

    fn sample_if_due(&mut self) {
        let step = self.model.step;
        if step.is_multiple_of(self.stats.sample_steps) || step == self.model.total_steps {
            let sample = self.sample();
            self.stats.samples.push(sample);
        }
    }

    /// What the next step's first stage sees: the schedule advanced to now
    /// (not past the end of the run), the obstacles each UAV senses, and the
    /// fields at the current states.
    fn prepare_next_step(&mut self) {
        self.keep_watch();
        self.apply_incidents();
        self.steer_pattern();
        if !self.finished() {
            let t = self.time();
            let mut centroids = std::mem::take(&mut self.work.centroids);
            self.centroids(&mut centroids);
            for (g, &centroid) in centroids.iter().enumerate() {
                self.advance_group(g, t, centroid);
            }
            self.work.centroids = centroids;
        }
        self.refresh_stage0();
    }

    /// Advances group `g`'s schedule to `t` from its UAVs' centroid (a group
    /// with none left keeps its goal); a switch is an event, and under the
    /// per-UAV rule draws its UAVs' goals.
    fn advance_group(&mut self, g: usize, t: f64, centroid: Option<DVec2>) {
        let Some(centroid) = centroid else {
            return;
        };
        let switch = if self.model.schedules[g].scheme() == Scheme::AgeSeeking {
            self.age_seeking_switch(g, t, centroid)
        } else {
            let m = &mut self.model;
            m.schedules[g].update(t, centroid, &mut m.rng)
        };
        let Some(sw) = switch else {
            return;
        };
        let m = &mut self.model;
        if m.schedules.len() == 1 {
            if m.schedules[0].rule() == GoalRule::PerUav {
                let n = m.states.len();
                m.goals = m.schedules[0].own_goals(n, &mut m.rng);
            }
        } else if !m.goals.is_empty() {
            build::set_group_goals(&mut m.goals, &m.schedules, &m.group_of, g, &mut m.rng);
        }
        self.log.debug.reset();
        self.log.events.push(Event {
            t: sw.t,
            step: self.model.step,
            kind: EventKind::SchemeSwitch(sw),
            at: Some(sw.goal),
        });
    }

    /// The next step's first stage from the current states: the obstacles
    /// each UAV senses and the fields.
    fn refresh_stage0(&mut self) {
        self.air_targets();
        self.exchange_links();
        let sc = &self.sc;
        let states = &self.model.states;
        let parts = self.chunks(states.len());
        let exec = &*self.exec;
        let sight = Sight {
            obstacles: &sc.world.obstacles,
            index: &self.index,
            params: &sc.sensing,
            active: &self.model.active,
            heights: sc.air.as_ref().zip(self.air.as_ref().map(|a| &a.alts[..])),
        };
        self.stage0
            .sensed
            .update_in_parts(states, sight, parts, &|jobs| exec.run_jobs(jobs));
        let env = FieldEnv::new(
            sc,
            &self.stage0.sensed,
            &self.model.schedules,
            &self.model.group_of,
            &self.model.group_sizes,
            &self.model.goals,
            &*self.exec,
        )
        .at_heights(self.air.as_ref().map_or(&[], |a| &a.alts))
        .with_gains(&self.model.gains)
        .with_homes(&self.model.homes)
        .with_beliefs(&self.work.beliefs);
        let positions = &mut self.work.positions;
        positions.clear();
        positions.extend(states.iter().map(UavState::pos));
        let refresh = if std::mem::take(&mut self.model.refresh_all) {
            Refresh::All
        } else {
            Refresh::Staggered {
                step: self.model.step,
                ids: &self.model.ids,
                every: self.model.formation_every,
            }
        };
        env.forces(
            positions,
            &mut self.work.near,
            &mut self.stage0.forces,
            refresh,
        );
        self.stage0.evaluations += 1;
    }

    fn age_stats(&self) -> AgeStats {
        self.stats
            .coverage
            .as_ref()
            .map_or_else(AgeStats::default, |g| {
                g.age_stats(self.sc.dt, self.sc.metrics.age_threshold_s)
            })
    }

    /// The least clearance of the swarm now: from the walls in plan; in 3D
    /// from the obstacles with a height too, in 3D (docs/MODEL.md §9b.4).
    fn clearance_now(&self) -> f64 {
        let watched = self.air.as_ref().map_or(&self.model.active, |a| &a.walls);
        let walls = self
            .model
            .states
            .iter()
            .map(|s| {
                self.index
                    .clearance(&self.sc.world.obstacles, watched, s.pos())
            })
            .fold(f64::INFINITY, f64::min);
        walls.min(self.volume_clearance_now())
    }

    fn sample(&self) -> TimeSample {
        let grid = self.stats.coverage.as_ref();
        TimeSample {
            t_s: self.time(),
            coverage: grid.map_or(0.0, CoverageGrid::coverage),
            sensed_area_m2: grid.map_or(0.0, CoverageGrid::sensed_area),
            age_mean_s: grid.map_or(0.0, |g| g.mean_age(self.sc.dt)),
            age_max_s: grid.map_or(0.0, |g| g.age_max(self.sc.dt)),
            min_separation_m: self.stats.safety.separation.now,
            min_clearance_m: self.clearance_now(),
            age_bound_s: self.stats.cover.age_bound_now(self.sc.dt),
        }
    }

    /// Runs to the end of the scenario's duration.
    pub fn run_to_end(&mut self) {
        while !self.finished() {
            self.step();
        }
    }
}
