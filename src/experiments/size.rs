//! `surveil size`: the smallest number of UAVs that meets a target for a
//! scenario and scheme (the article's future work: "select the optimal
//! amount of UAVs to perform persistent surveillance for a given target
//! region"). A target is one metric of docs/MODEL.md against a bound,
//! `coverage>=0.9@3600`; it must hold for every seed (or a stated share of
//! them). The search grows N by doubling until the target is met, then
//! bisects between the last N that failed and the first that met it, so it
//! assumes that more UAVs never do worse (the table shows every N it flew).

pub mod report;
mod target;

pub use target::{Metric, Target};

use std::sync::Mutex;
use surveil_core::driver::{Drive, NoFrames, drive};

use surveil_core::scenario::{Scenario, ScenarioError, ScenarioFile};
use surveil_core::sim::Simulation;

/// What the runs of one swarm size gave.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// UAVs.
    pub uavs: u32,
    /// The metric, per seed.
    pub values: Vec<f64>,
    /// How many seeds met the target.
    pub met: usize,
    /// Whether N meets the target (all seeds, or the asked share).
    pub meets: bool,
}

impl Row {
    /// Mean and sample standard deviation of the values (infinities kept).
    pub fn mean_sd(&self) -> (f64, f64) {
        surveil_core::batch::stats::mean_sd(&self.values)
    }
}

/// How to size.
#[derive(Debug, Clone)]
pub struct Sizing {
    /// The scenario's file form (its scheme and everything but the count set).
    pub file: ScenarioFile,
    /// Its name, for errors.
    pub source: String,
    /// The target.
    pub target: Target,
    /// The seeds every N is flown with.
    pub seeds: Vec<u64>,
    /// The share of seeds that must meet the target (1: all).
    pub share: f64,
    /// The range of N searched.
    pub min: u32,
    /// See `min`.
    pub max: u32,
}

/// The search's outcome.
#[derive(Debug, Clone)]
pub struct Found {
    /// Every N flown, ascending.
    pub rows: Vec<Row>,
    /// The smallest N that met the target, if one did.
    pub pick: Option<u32>,
    /// The largest N flown that did not meet it below the pick.
    pub below: Option<u32>,
    /// Runs flown.
    pub runs: usize,
    /// The largest N the scenario can hold, when below `max` (its start layout).
    pub capped_at: Option<u32>,
}

/// Why a sizing failed.
#[derive(Debug, thiserror::Error)]
pub enum SizeError {
    /// Not even the smallest N is a valid scenario.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// Stopped by a signal.
    #[error("interrupted")]
    Interrupted,
}

impl Sizing {
    /// The scenario with `n` UAVs (with `[energy]`: a fleet of `n`
    /// airframes, as many in the air at the start as the file says) and seed
    /// `seed`; a target read at `@T` before the scenario's end flies to `T` only.
    pub fn scenario(&self, n: u32, seed: u64) -> Result<Scenario, ScenarioError> {
        let mut f = self.file.clone();
        match &mut f.energy {
            Some(e) => e.fleet = Some(n as usize),
            None => f.swarm.uavs = Some(n),
        }
        f.seed = seed;
        if let Some(t) = self.target.at
            && t < f.duration_s
        {
            f.duration_s = t;
        }
        Scenario::from_file(&f, &format!("{} with {n} UAVs", self.source))
    }

    /// Flies every seed of `n` on `threads` threads.
    pub fn evaluate(
        &self,
        n: u32,
        threads: usize,
        stop: &(dyn Fn() -> bool + Sync),
    ) -> Result<Row, SizeError> {
        let scenarios = self
            .seeds
            .iter()
            .map(|&s| self.scenario(n, s))
            .collect::<Result<Vec<_>, _>>()?;
        let values = Mutex::new(vec![f64::NAN; scenarios.len()]);
        surveil_core::sim::exec::run_indexed(scenarios.len(), threads, stop, &|k| {
            let mut sim = Simulation::new(&scenarios[k]);
            let Ok(_) = drive(&mut sim, &mut Drive::headless(stop), &mut NoFrames);
            let v = self.value(&sim);
            if let Ok(mut values) = values.lock() {
                values[k] = v;
            }
        });
        if stop() {
            return Err(SizeError::Interrupted);
        }
        Ok(self.row(n, values.into_inner().unwrap_or_default()))
    }

    /// The target's metric in a finished run; with `[energy]`, a run in
    /// which any UAV's store ran out in the air misses every target (NaN).
    pub fn value(&self, sim: &Simulation) -> f64 {
        let s = sim.summary();
        if s.endurance.as_ref().is_some_and(|e| e.energy_exhausted > 0) {
            return f64::NAN;
        }
        self.target.read(&s, sim.samples())
    }

    /// With `[energy]`, the least fleet of docs/MODEL.md §9d's bound,
    /// `on_station (E + t_turn) / (E − 2 t_transit)`.
    pub fn fleet_bound(&self) -> Option<f64> {
        let sc = self
            .scenario(self.min, self.seeds.first().copied().unwrap_or(1))
            .ok()?;
        let d = sc.dynamics();
        sc.endurance()?
            .fleet_bound(&sc.world().roi, d.cruise_speed, d.gravity)
    }

    /// A row of N from its values.
    pub fn row(&self, n: u32, values: Vec<f64>) -> Row {
        let met = values.iter().filter(|&&v| self.target.met_by(v)).count();
        let needed = (self.share * values.len() as f64 - 1e-9).ceil() as usize;
        Row {
            uavs: n,
            meets: met >= needed.max(1),
            met,
            values,
        }
    }

    /// The largest N in `[min, max]` the scenario can hold (its start layout
    /// may not fit more), by bisection on validation alone.
    pub fn largest_valid(&self) -> Result<u32, ScenarioError> {
        let seed = self.seeds.first().copied().unwrap_or(1);
        self.scenario(self.min, seed)?;
        if self.scenario(self.max, seed).is_ok() {
            return Ok(self.max);
        }
        let (mut ok, mut bad) = (self.min, self.max);
        while bad - ok > 1 {
            let mid = ok + (bad - ok) / 2;
            if self.scenario(mid, seed).is_ok() {
                ok = mid;
            } else {
                bad = mid;
            }
        }
        Ok(ok)
    }

    /// Grows N from `min` by doubling until the target is met (or the
    /// scenario holds no more), then bisects between the last N that failed
    /// and the first that met it; `progress` sees every row as it comes.
    pub fn search(
        &self,
        threads: usize,
        stop: &(dyn Fn() -> bool + Sync),
        progress: &mut dyn FnMut(&Row),
    ) -> Result<Found, SizeError> {
        let top = self.largest_valid()?;
        let mut rows: Vec<Row> = Vec::new();
        let mut eval = |n: u32, rows: &mut Vec<Row>| -> Result<bool, SizeError> {
            let row = self.evaluate(n, threads, stop)?;
            progress(&row);
            let meets = row.meets;
            rows.push(row);
            Ok(meets)
        };
        let (mut fail, mut pass) = (None, None);
        let mut n = self.min;
        loop {
            if eval(n, &mut rows)? {
                pass = Some(n);
                break;
            }
            fail = Some(n);
            if n >= top {
                break;
            }
            n = n.saturating_mul(2).min(top);
        }
        if let (Some(mut lo), Some(mut hi)) = (fail, pass) {
            while hi - lo > 1 {
                let mid = lo + (hi - lo) / 2;
                if eval(mid, &mut rows)? {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            (fail, pass) = (Some(lo), Some(hi));
        }
        rows.sort_by_key(|r| r.uavs);
        let runs = rows.iter().map(|r| r.values.len()).sum();
        Ok(Found {
            rows,
            pick: pass,
            below: fail,
            runs,
            capped_at: (top < self.max).then_some(top),
        })
    }

    /// The smallest N of `rows` (an exhaustive scan, from shards) that meets
    /// the target, with the N just below it.
    pub fn pick(&self, mut rows: Vec<Row>) -> Found {
        rows.sort_by_key(|r| r.uavs);
        let pick = rows.iter().find(|r| r.meets).map(|r| r.uavs);
        let below = rows
            .iter()
            .filter(|r| pick.is_none_or(|p| r.uavs < p))
            .map(|r| r.uavs)
            .next_back();
        let runs = rows.iter().map(|r| r.values.len()).sum();
        Found {
            rows,
            pick,
            below,
            runs,
            capped_at: None,
        }
    }
}

#[cfg(test)]
mod tests;
