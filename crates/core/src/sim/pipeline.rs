//! The coverage pipelined beside the dynamics: [`Simulation::advance`] flies
//! batches of steps and hands each to the grid's stamping through the
//! executor's [`pipeline`](super::Executor::pipeline) (beside it, a few
//! batches behind, on two threads). The
//! grid sees the same positions in the same order as step by step, so every
//! metric is the same bits; only when nothing in the dynamics reads the grid
//! (no planner, no age-seeking, no incident pending) and the swarm is small
//! enough that its steps are not already cut across the threads.

use super::Simulation;
use super::phases::Phases;
use crate::coverage::{CoverageGrid, Task};
use crate::metrics::SweepLedger;
use crate::swarm::neighbours::ALL_PAIRS_MAX;
use crate::swarm::schedule::Scheme;
use glam::DVec2;
use std::sync::Arc;

/// Steps per batch: a batch of the paper run is about 1.5 ms of work.
pub const BATCH_STEPS: u64 = 512;

/// Batches the dynamics may run ahead of the grid: enough that neither side
/// waits on the other's slower batches.
pub const PIPELINE_DEPTH: usize = 8;

/// The grid's time averages over the steps, the phases and the time to 90 %.
#[derive(Debug, Clone, Default)]
pub(super) struct CoverSums {
    pub(super) sensed_area_sum: f64,
    pub(super) age_mean_sum: f64,
    pub(super) time_to_90: Option<f64>,
    /// The run cut at each incident.
    pub(super) phases: Phases,
    /// What the footprints could have swept (docs/MODEL.md §9c), from the
    /// first stamp on.
    pub(super) sweep: Option<SweepLedger>,
    /// The age map's largest age over the steps, s.
    pub(super) age_peak: f64,
}

impl CoverSums {
    /// Sums for a run starting with `uavs` UAVs.
    pub(super) fn new(uavs: usize) -> Self {
        Self {
            phases: Phases::new(uavs),
            ..Self::default()
        }
    }

    /// Stamps the disks about `positions` as seen at `step` (time
    /// `step · h`) and adds the step to the averages; the stamp's work cut in
    /// `parts` jobs for `run`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn stamp(
        &mut self,
        grid: &mut CoverageGrid,
        step: u64,
        h: f64,
        (positions, ids): (&[DVec2], &[usize]),
        rc: f64,
        parts: usize,
        run: &dyn Fn(&mut [Task<'_>]),
    ) {
        // Validation bounds a run to MAX_STEPS < u32::MAX steps.
        let stamp = u32::try_from(step).unwrap_or(u32::MAX - 1);
        grid.stamp_with(stamp, positions, rc, parts, run);
        self.sweep(grid, positions, ids, rc);
        self.add_step(grid, step, h);
    }

    /// Adds the step's positions and largest footprint radius to the
    /// ledger of what the footprints could have swept.
    pub(super) fn sweep(
        &mut self,
        grid: &CoverageGrid,
        positions: &[DVec2],
        ids: &[usize],
        radius: f64,
    ) {
        self.sweep
            .get_or_insert_with(|| SweepLedger::new(grid.cell(), grid.surveyable()))
            .observe(positions, ids, radius);
    }

    /// The least mean age any strategy could have at the last step, s.
    pub(super) fn age_bound_now(&self, h: f64) -> f64 {
        self.sweep.as_ref().map_or(0.0, |s| s.age_now(h))
    }

    /// Adds the step just stamped into `grid` to the averages.
    pub(super) fn add_step(&mut self, grid: &CoverageGrid, step: u64, h: f64) {
        let (area, age) = (grid.sensed_area(), grid.mean_age(h));
        self.sensed_area_sum += area;
        self.age_mean_sum += age;
        self.age_peak = self.age_peak.max(grid.age_max(h));
        self.phases.observe(area, age);
        if self.time_to_90.is_none() && grid.coverage() >= 0.9 {
            self.time_to_90 = Some(step as f64 * h);
        }
    }
}

/// A piece of work a producer hands to a consumer
/// ([`Executor::pipeline`](super::Executor::pipeline)): a batch of flown
/// steps whose coverage is yet to be stamped. Opaque to an executor, which
/// only moves it from one thread to the other.
#[derive(Debug)]
pub struct Parcel(Batch);

/// A batch of flown steps waiting for the grid: each step's positions, and
/// the time samples taken at them, whose grid figures are filled in later.
#[derive(Debug, Default)]
struct Batch {
    /// (step, end of its positions in `positions`).
    steps: Vec<(u64, usize)>,
    positions: Vec<DVec2>,
    /// The UAV of each slot, the same for every step of the batch.
    ids: Vec<usize>,
    /// (index into the run's samples, step) of the samples left to fill.
    samples: Vec<(usize, u64)>,
    /// The grid figures of each of `samples`, once stamped.
    filled: Vec<(usize, [f64; 5])>,
}

impl Batch {
    /// Stamps every step of the batch, in order, and reads the samples'
    /// grid figures at their steps.
    fn stamp(&mut self, grid: &mut CoverageGrid, sums: &mut CoverSums, h: f64, rc: f64) {
        let serial = |jobs: &mut [Task<'_>]| jobs.iter_mut().for_each(|job| job());
        let mut from = 0;
        let mut due = self.samples.iter().peekable();
        for &(step, to) in &self.steps {
            let at = (&self.positions[from..to], &self.ids[..]);
            sums.stamp(grid, step, h, at, rc, 1, &serial);
            from = to;
            while let Some(&(index, _)) = due.next_if(|&&(_, at)| at == step) {
                let figures = [
                    grid.coverage(),
                    grid.sensed_area(),
                    grid.mean_age(h),
                    grid.age_max(h),
                    sums.age_bound_now(h),
                ];
                self.filled.push((index, figures));
            }
        }
    }
}

impl Simulation {
    /// Runs `n` steps (fewer at the end of the run), as [`step`](Self::step)
    /// would one by one: the same state and metrics, bit for bit. Where it
    /// pays (an executor with two threads or more, and nothing in the
    /// dynamics reads the grid) the coverage of each batch of
    /// `BATCH_STEPS` is stamped while the next batch flies.
    pub fn advance(&mut self, n: u64) {
        let n = n.min(self.model.total_steps - self.model.step);
        if !self.pipelines() || n < 2 * BATCH_STEPS {
            for _ in 0..n {
                self.step();
            }
            return;
        }
        let exec = Arc::clone(&self.exec);
        let (h, rc) = (self.sc.dt, self.sc.sensing.rc_m);
        let Some(mut grid) = self.stats.coverage.take() else {
            return;
        };
        let mut sums = std::mem::take(&mut self.stats.cover);
        let (mut filled, mut stamped) = (Vec::new(), 0u64);
        {
            let this = &mut *self;
            let mut produce = |send: &mut dyn FnMut(Parcel)| {
                let mut left = n;
                while left > 0 {
                    let k = left.min(BATCH_STEPS);
                    let mut batch = Batch::default();
                    (0..k).for_each(|_| this.step_deferred(&mut batch));
                    send(Parcel(batch));
                    left -= k;
                }
            };
            let (grid, sums, filled, stamped) = (&mut grid, &mut sums, &mut filled, &mut stamped);
            let mut consume = move |Parcel(mut batch): Parcel| {
                batch.stamp(grid, sums, h, rc);
                *stamped += batch.steps.len() as u64;
                filled.append(&mut batch.filled);
            };
            exec.pipeline(PIPELINE_DEPTH, &mut produce, &mut consume);
        }
        for (index, [coverage, area, age_mean, age_max, bound]) in filled {
            let s = &mut self.stats.samples[index];
            (s.coverage, s.sensed_area_m2, s.age_mean_s, s.age_max_s) =
                (coverage, area, age_mean, age_max);
            s.age_bound_s = bound;
        }
        self.stats.pipelined_steps += stamped;
        self.stats.coverage = Some(grid);
        self.stats.cover = sums;
    }

    /// How many steps so far had their coverage stamped beside the next
    /// batch's flight ([`advance`](Self::advance)).
    pub fn pipelined_steps(&self) -> u64 {
        self.stats.pipelined_steps
    }

    /// Whether the grid may lag the dynamics by a batch: two threads to run
    /// on, a grid, a swarm stepped on one thread, and nothing that reads the
    /// grid while flying (the cell-based planner, age-seeking, an incident
    /// still to come, which cuts a phase at the grid's coverage, the watch
    /// of a fleet with endurance, which reads the map's age at handovers).
    fn pipelines(&self) -> bool {
        let m = &self.model;
        self.exec.threads() >= 2
            && self.air.is_none()
            && self.stats.coverage.is_some()
            && m.states.len() <= ALL_PAIRS_MAX
            && m.planner.is_none()
            && m.schedules.iter().all(|s| s.scheme() != Scheme::AgeSeeking)
            && m.next_incident >= self.sc.incidents.len()
            && self.watch.is_none()
    }

    /// One step with the grid away (in the other job): the step's positions
    /// and any time sample it takes wait in `batch` for the grid.
    fn step_deferred(&mut self, batch: &mut Batch) {
        self.fly();
        if batch.ids.is_empty() {
            // No UAV leaves or joins while batches fly (`pipelines`).
            batch.ids.clone_from(&self.model.ids);
        }
        batch.positions.extend_from_slice(&self.work.positions);
        batch.steps.push((self.model.step, batch.positions.len()));
        let taken = self.stats.samples.len();
        self.sample_if_due();
        if self.stats.samples.len() > taken {
            batch.samples.push((taken, self.model.step));
        }
        self.prepare_next_step();
    }
}
