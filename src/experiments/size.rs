//! `surveil size`: the smallest number of UAVs that meets a target for a
//! scenario and scheme (the article's future work: "select the optimal
//! amount of UAVs to perform persistent surveillance for a given target
//! region"). A target is one metric of docs/MODEL.md against a bound,
//! `coverage>=0.9@3600`; it must hold for every seed (or a stated share of
//! them). The search grows N by doubling until the target is met, then
//! bisects between the last N that failed and the first that met it, so it
//! assumes that more UAVs never do worse (the table shows every N it flew).

pub mod report;

use std::fmt;
use std::str::FromStr;
use std::sync::Mutex;
use surveil_core::driver::{Drive, NoFrames, drive};
use surveil_core::metrics::{Summary, TimeSample};
use surveil_core::scenario::{Scenario, ScenarioError, ScenarioFile};
use surveil_core::sim::Simulation;

/// A metric a target can bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Metric {
    /// Cumulative coverage (fraction), at the end or at `@T`.
    Coverage,
    /// First time with coverage ≥ 90 %, s (never: infinite).
    TimeTo90,
    /// Mean real-time sensed area over the run, m².
    SensedArea,
    /// Mean cell age: over the whole run, or at `@T`, s.
    AgeMean,
    /// Max cell age, at the end or at `@T`, s.
    AgeMax,
    /// 95th percentile of the revisit gaps, s.
    RevisitP95,
    /// Fraction of cells older than τ_age at the end.
    OldFraction,
    /// The share of the time with `on_station` UAVs over the ROI (`[energy]`).
    OnStation,
}

const METRICS: [(&str, Metric, &str); 8] = [
    (
        "coverage",
        Metric::Coverage,
        "cumulative coverage, 0..1 (at the end, or @T)",
    ),
    (
        "time_to_90",
        Metric::TimeTo90,
        "first time with 90 % coverage, s",
    ),
    (
        "sensed_area",
        Metric::SensedArea,
        "mean real-time sensed area, m²",
    ),
    (
        "age_mean",
        Metric::AgeMean,
        "mean cell age, s (over the run, or @T)",
    ),
    (
        "age_max",
        Metric::AgeMax,
        "max cell age, s (at the end, or @T)",
    ),
    (
        "revisit_p95",
        Metric::RevisitP95,
        "95th percentile of the revisit gaps, s",
    ),
    (
        "old_fraction",
        Metric::OldFraction,
        "fraction of cells older than τ_age at the end",
    ),
    (
        "on_station",
        Metric::OnStation,
        "share of the time with on_station UAVs over the ROI (scenarios with [energy])",
    ),
];

/// A bound on a metric: `metric OP value [@ time]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    /// The metric.
    pub metric: Metric,
    /// `true` for `>=` / `>`, `false` for `<=` / `<`.
    pub at_least: bool,
    /// Whether the bound itself meets the target (`>=`, `<=`).
    pub inclusive: bool,
    /// The bound.
    pub value: f64,
    /// The time the metric is read at (`@T`), s; `None`: the run's figure.
    pub at: Option<f64>,
}

impl FromStr for Target {
    type Err = String;
    fn from_str(text: &str) -> Result<Self, String> {
        let names: Vec<&str> = METRICS.iter().map(|m| m.0).collect();
        let err = |why: String| {
            format!(
                "`{text}` is not a target: {why}; write METRIC>=VALUE or METRIC<=VALUE, optionally @SECONDS \
                 (metrics: {})",
                names.join(", ")
            )
        };
        let s: String = text.chars().filter(|c| !c.is_whitespace()).collect();
        let (op, at) = ["<=", ">=", "<", ">"]
            .iter()
            .find_map(|op| s.find(op).map(|i| (*op, i)))
            .ok_or_else(|| err("no comparison".into()))?;
        let (name, rest) = (&s[..at], &s[at + op.len()..]);
        let metric = METRICS
            .iter()
            .find(|m| m.0 == name)
            .map(|m| m.1)
            .ok_or_else(|| err(format!("unknown metric `{name}`")))?;
        let (value, when) = match rest.split_once('@') {
            Some((v, t)) => (v, Some(t)),
            None => (rest, None),
        };
        let value: f64 = value
            .trim_end_matches('%')
            .parse()
            .map_err(|_| err(format!("`{value}` is not a number")))?;
        let value = if rest.contains('%') {
            value / 100.0
        } else {
            value
        };
        if !value.is_finite() {
            return Err(err(format!("`{value}` is not a finite number")));
        }
        let at = match when {
            Some(t) => {
                let t: f64 = t
                    .trim_end_matches('s')
                    .parse()
                    .map_err(|_| err(format!("`{t}` is not a time in seconds")))?;
                if !(t.is_finite() && t > 0.0) {
                    return Err(err(format!("@{t} is not a positive time")));
                }
                if !matches!(metric, Metric::Coverage | Metric::AgeMean | Metric::AgeMax) {
                    return Err(err(format!("`{name}` is a figure of the whole run: no @T")));
                }
                Some(t)
            }
            None => None,
        };
        Ok(Target {
            metric,
            at_least: op.starts_with('>'),
            inclusive: op.ends_with('='),
            value,
            at,
        })
    }
}

impl fmt::Display for Target {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let name = METRICS
            .iter()
            .find(|m| m.1 == self.metric)
            .map_or("?", |m| m.0);
        let op = match (self.at_least, self.inclusive) {
            (true, true) => ">=",
            (true, false) => ">",
            (false, true) => "<=",
            (false, false) => "<",
        };
        write!(f, "{name}{op}{}", self.value)?;
        if let Some(t) = self.at {
            write!(f, "@{t}")?;
        }
        Ok(())
    }
}

/// The value of a series at time `t`: the last sample at or before it.
fn at_time(samples: &[TimeSample], t: f64, f: impl Fn(&TimeSample) -> f64) -> f64 {
    samples
        .iter()
        .take_while(|s| s.t_s <= t + 1e-9)
        .last()
        .map_or(f64::NAN, f)
}

impl Target {
    /// What the metric is, for an axis: `coverage at 3600 s`.
    pub fn describe(&self) -> String {
        let name = METRICS
            .iter()
            .find(|m| m.1 == self.metric)
            .map_or("?", |m| m.0);
        match self.at {
            Some(t) => format!("{name} at {t} s"),
            None => name.to_string(),
        }
    }

    /// The metric's value in one run.
    pub fn read(&self, s: &Summary, samples: &[TimeSample]) -> f64 {
        match (self.metric, self.at) {
            (Metric::Coverage, Some(t)) => at_time(samples, t, |x| x.coverage),
            (Metric::Coverage, None) => s.cover.coverage_final,
            (Metric::TimeTo90, _) => s.cover.time_to_90_s.unwrap_or(f64::INFINITY),
            (Metric::SensedArea, _) => s.cover.sensed_area_mean_m2,
            (Metric::AgeMean, Some(t)) => at_time(samples, t, |x| x.age_mean_s),
            (Metric::AgeMean, None) => s.cover.age_mean_time_avg_s,
            (Metric::AgeMax, Some(t)) => at_time(samples, t, |x| x.age_max_s),
            (Metric::AgeMax, None) => s.cover.age_max_s,
            (Metric::RevisitP95, _) => s.cover.revisit_gap_p95_s,
            (Metric::OldFraction, _) => s.cover.age_old_fraction,
            (Metric::OnStation, _) => s
                .endurance
                .as_ref()
                .map_or(f64::NAN, |e| e.on_station_fraction),
        }
    }

    /// Whether a value meets the bound.
    pub fn met_by(&self, v: f64) -> bool {
        match (self.at_least, self.inclusive) {
            (true, true) => v >= self.value,
            (true, false) => v > self.value,
            (false, true) => v <= self.value,
            (false, false) => v < self.value,
        }
    }
}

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
        let e = sc.endurance()?;
        let transit = e
            .bases
            .iter()
            .map(|b| sc.world().roi.distance(b.at()))
            .fold(f64::INFINITY, f64::min);
        e.fleet_bound(transit, sc.dynamics().cruise_speed, sc.dynamics().gravity)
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
