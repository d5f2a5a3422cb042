//! `surveil calibrate`: the parameters, within their declared ranges, that
//! bring the model's numbers nearest the article's. The fit targets alone
//! make the objective (the mean squared error in tolerances); holdout targets
//! are computed only for the report, on the parameters found. A Nelder–Mead
//! search (argmin) in the parameters' unit cube; every evaluation flies the
//! grid (the same seeds every time) and is written to a journal, so a run
//! stopped by Ctrl-C resumes where it was: the search is deterministic, and
//! evaluations in the journal are read back, not flown again. The best few
//! are then flown again on more seeds, and the best of those is the answer.

use serde::{Deserialize, Serialize};
use serde_json::Value as Json;
use std::collections::BTreeMap;
use surveil_core::batch::morris::Factor;
use surveil_core::batch::sensitivity::{ParameterFile, factors, profile_of};
use surveil_core::batch::sweep::{self, Grid, RunSpec, Shard};
use surveil_core::scenario::ScenarioFile;
use surveil_core::scenario::profile::Profile;

mod digits;
mod exact;
pub mod outputs;
mod search;
mod target;

pub use digits::{DIGITS, significant};
use std::sync::Mutex;
pub use target::{Label, TargetFile, report};

/// A calibration as its TOML file writes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationFile {
    /// The runs every evaluation flies (its seeds: the fit's).
    pub grid: Grid,
    /// The seeds the leaders are flown again on.
    pub leader_seeds: Vec<u64>,
    /// How many of the best evaluations are flown again (default 3).
    #[serde(default = "d_leaders")]
    pub leaders: usize,
    /// Nelder–Mead iterations (default 40).
    #[serde(default = "d_iterations")]
    pub iterations: u64,
    /// The parameters fitted (as `surveil sensitivity` declares them).
    #[serde(rename = "parameter")]
    pub parameters: Vec<ParameterFile>,
    /// The article's numbers.
    #[serde(rename = "target")]
    pub targets: Vec<TargetFile>,
    /// Keys every evaluation sets and the answer keeps, as a profile writes
    /// them (`[fixed.fields]` …): choices made by rule, not fitted.
    #[serde(default)]
    pub fixed: toml::Table,
}

fn d_leaders() -> usize {
    3
}
fn d_iterations() -> u64 {
    40
}

/// Why a calibration cannot run.
#[derive(Debug, thiserror::Error)]
pub enum CalibrateError {
    /// A parameter or the file is not right.
    #[error("{0}")]
    Spec(String),
    /// A run's scenario is not valid.
    #[error(transparent)]
    Scenario(#[from] crate::ScenarioError),
    /// The search stopped (Ctrl-C): the journal holds what was done.
    #[error("stopped")]
    Stopped,
    /// The optimiser failed.
    #[error("the search failed: {0}")]
    Search(String),
}

/// One evaluation: where, on which seeds, and what came out. Its numbers
/// are journaled as the shortest text that reads back to the same bits, so
/// a resumed search sees exactly what it saw.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    /// `fit` (the grid's seeds) or `leader` (the leaders' seeds).
    pub phase: String,
    /// The unit coordinates.
    #[serde(with = "exact::list")]
    pub x: Vec<f64>,
    /// The mean squared error over the fit targets, in tolerances.
    #[serde(with = "exact::one")]
    pub objective: f64,
    /// Every target's model value (holdout ones only for leaders).
    #[serde(with = "exact::map")]
    pub values: BTreeMap<String, f64>,
    /// The fingerprint of what it was flown and scored under ([`fingerprint`]):
    /// a journal line of another grid, fixed keys, parameters or fit targets
    /// is not read back.
    #[serde(default)]
    pub spec: String,
}

/// A fingerprint of what an evaluation depends on: the grid, the leaders'
/// seeds, the fixed keys, the parameters, and the targets (a holdout's
/// value and tolerance left out: the search never reads them); not the
/// iterations or the number of leaders, so that a longer search resumes.
pub fn fingerprint(file: &CalibrationFile) -> String {
    let targets: Vec<String> = file
        .targets
        .iter()
        .map(|t| {
            let scored = match t.label {
                Label::Fit => format!("{:?} {:?}", t.value, t.tolerance),
                Label::Holdout => String::new(),
            };
            format!(
                "{:?} {:?} {:?} {:?} {:?} {:?} {:?} {:?} {scored}",
                t.name, t.key, t.scheme, t.uavs, t.scenario, t.minus, t.share_of_disks, t.label
            )
        })
        .collect();
    let text = format!(
        "{:?}|{:?}|{:?}|{:?}|{targets:?}",
        file.grid, file.leader_seeds, file.fixed, file.parameters
    );
    // FNV-1a, 64 bits: the same text gives the same fingerprint on any build.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h = (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// The search's state: the spec, the factors, the grid's runs, the journal.
pub struct Calibration<'a> {
    /// The file.
    pub file: CalibrationFile,
    /// The parameters' factors.
    pub factors: Vec<Factor>,
    fit_runs: Vec<RunSpec>,
    leader_runs: Vec<RunSpec>,
    threads: usize,
    stop: &'a (dyn Fn() -> bool + Sync),
    journal: Mutex<Journal<'a>>,
    spec: String,
    /// Journal lines left out because another spec flew them.
    pub stale: usize,
}

/// What is known, and where each new evaluation goes.
struct Journal<'a> {
    known: BTreeMap<(String, Vec<u64>), Evaluation>,
    order: Vec<Evaluation>,
    write: Box<dyn FnMut(&Evaluation) + Send + 'a>,
}

impl<'a> Calibration<'a> {
    /// A calibration of `file` over the grid's runs (`fit_runs`, and the same
    /// grid on the leaders' seeds), resuming from `journal`'s evaluations;
    /// `write` appends each new one.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        file: CalibrationFile,
        fit_runs: Vec<RunSpec>,
        leader_runs: Vec<RunSpec>,
        journal: Vec<Evaluation>,
        write: Box<dyn FnMut(&Evaluation) + Send + 'a>,
        threads: usize,
        stop: &'a (dyn Fn() -> bool + Sync),
    ) -> Result<Self, CalibrateError> {
        let factors = factors(&file.parameters).map_err(|e| CalibrateError::Spec(e.to_string()))?;
        if factors.is_empty() {
            return Err(CalibrateError::Spec(
                "a calibration needs a [[parameter]]".into(),
            ));
        }
        let starts = search::count_starts(&factors);
        if starts > search::MAX_STARTS {
            return Err(CalibrateError::Spec(format!(
                "the categorical parameters' values make {starts} combinations, each a search of its \
                 own: at most {} (declare fewer values)",
                search::MAX_STARTS
            )));
        }
        if !file.targets.iter().any(|t| t.label == Label::Fit) {
            return Err(CalibrateError::Spec(
                "a calibration needs a `fit` [[target]]".into(),
            ));
        }
        if let Some(t) = file.targets.iter().find(|t| {
            t.tolerance.is_nan() || t.tolerance <= 0.0 || (t.share_of_disks && t.uavs.is_none())
        }) {
            return Err(CalibrateError::Spec(format!(
                "target `{}`: a tolerance above 0, and `uavs` for a share of disks",
                t.name
            )));
        }
        Profile::from_toml(&toml::to_string(&file.fixed).unwrap_or_default(), "[fixed]")
            .map_err(|e| CalibrateError::Spec(e.to_string()))?;
        let spec = fingerprint(&file);
        let before = journal.len();
        let journal: Vec<Evaluation> = journal.into_iter().filter(|e| e.spec == spec).collect();
        let stale = before - journal.len();
        let known = journal
            .iter()
            .map(|e| ((e.phase.clone(), bits(&e.x)), e.clone()))
            .collect();
        Ok(Self {
            file,
            factors,
            fit_runs,
            leader_runs,
            threads,
            stop,
            journal: Mutex::new(Journal {
                known,
                order: Vec::new(),
                write,
            }),
            spec,
            stale,
        })
    }

    /// The evaluation at `x` (clamped into the unit cube) on `phase`'s runs:
    /// from the journal if it is there, else flown and journaled.
    pub fn evaluate(&self, phase: &str, x: &[f64]) -> Result<Evaluation, CalibrateError> {
        let x: Vec<f64> = x.iter().map(|v| v.clamp(0.0, 1.0)).collect();
        let key = (phase.to_string(), bits(&x));
        if let Ok(j) = self.journal.lock()
            && let Some(e) = j.known.get(&key)
        {
            let e = e.clone();
            drop(j);
            self.record(&e, false);
            return Ok(e);
        }
        if (self.stop)() {
            return Err(CalibrateError::Stopped);
        }
        let profile = self.profile_at(&x, "calibration");
        let runs = if phase == "fit" {
            &self.fit_runs
        } else {
            &self.leader_runs
        };
        let lines = fly(&profile, runs, self.threads, self.stop)?;
        let refs: Vec<&Json> = lines.iter().collect();
        let mut values = BTreeMap::new();
        let mut sum = 0.0;
        let mut n = 0usize;
        for t in &self.file.targets {
            // The search reads only the fit targets; the leaders' holdouts are for the report.
            if t.label == Label::Holdout && phase == "fit" {
                continue;
            }
            let v = t.model(&refs);
            values.insert(t.name.clone(), v);
            if t.label == Label::Fit {
                let e = t.error(v);
                sum += if e.is_finite() { e * e } else { 1e6 };
                n += 1;
            }
        }
        let e = Evaluation {
            phase: phase.to_string(),
            x,
            objective: sum / n.max(1) as f64,
            values,
            spec: self.spec.clone(),
        };
        self.record(&e, true);
        Ok(e)
    }

    fn record(&self, e: &Evaluation, new: bool) {
        if let Ok(mut j) = self.journal.lock() {
            if new {
                (j.write)(e);
                j.known.insert((e.phase.clone(), bits(&e.x)), e.clone());
            }
            j.order.push(e.clone());
        }
    }

    /// The evaluations in the order the search asked for them.
    pub fn history(&self) -> Vec<Evaluation> {
        self.journal
            .lock()
            .map(|j| j.order.clone())
            .unwrap_or_default()
    }

    /// The search over every start, then the leaders flown again: the best leader.
    pub fn run(&self) -> Result<Evaluation, CalibrateError> {
        self.search(Shard::ALL)?;
        self.leaders()
    }

    /// The searches of the starts that `shard` holds (start `i` is in shard
    /// `i mod N + 1`), journaled; no leaders.
    pub fn search(&self, shard: Shard) -> Result<(), CalibrateError> {
        for (i, start) in self.starts().iter().enumerate() {
            if shard.holds(i) {
                search::nelder_mead(self, start)?;
            }
        }
        Ok(())
    }

    /// The starts: one per combination of the categorical parameters' values
    /// (each fixed at its value's unit centre; `None` for a searched one).
    pub fn starts(&self) -> Vec<Vec<Option<f64>>> {
        search::starts(&self.factors)
    }

    /// The best distinct fit evaluations, flown again on the leaders' seeds: the best of them.
    pub fn leaders(&self) -> Result<Evaluation, CalibrateError> {
        let mut fits: Vec<Evaluation> = self
            .history()
            .into_iter()
            .filter(|e| e.phase == "fit")
            .collect();
        fits.sort_by(|a, b| a.objective.total_cmp(&b.objective));
        fits.dedup_by(|a, b| a.x == b.x);
        let mut best: Option<Evaluation> = None;
        for e in fits.iter().take(self.file.leaders.max(1)) {
            let again = self.evaluate("leader", &e.x)?;
            if best.as_ref().is_none_or(|b| again.objective < b.objective) {
                best = Some(again);
            }
        }
        best.ok_or_else(|| CalibrateError::Search("no evaluation".into()))
    }

    /// The profile of `x`: the fixed keys, and the factors' values at `x`,
    /// each number to [`DIGITS`] significant digits (what the answer's
    /// profile prints is what every evaluation flew).
    fn profile_at(&self, x: &[f64], source: &str) -> Profile {
        let mut table = self.file.fixed.clone();
        let fitted = profile_of(&self.factors, x, source);
        for (section, keys) in fitted.table().clone() {
            let into = table
                .entry(section)
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            if let (Some(into), toml::Value::Table(keys)) = (into.as_table_mut(), keys) {
                into.extend(keys.into_iter().map(|(k, v)| match v {
                    toml::Value::Float(f) => (k, toml::Value::Float(significant(f, DIGITS))),
                    v => (k, v),
                }));
            }
        }
        Profile::from_table(table, source)
    }

    /// The profile of `x`, as a file that every command takes (`--params`).
    pub fn profile_text(&self, x: &[f64], header: &str) -> String {
        let mut out = String::new();
        for line in header.lines() {
            out += &format!("# {line}\n");
        }
        let mut table = self.file.fixed.clone();
        let p = self.profile_at(x, "best");
        for f in &self.factors {
            let (section, key) = f.key.split_once('.').unwrap_or((&f.key, ""));
            let file = p
                .apply(&surveil_core::scenario::builtin::default_file())
                .ok();
            let value = file
                .and_then(|f: ScenarioFile| toml::Table::try_from(&f).ok())
                .and_then(|t| t.get(section).and_then(|s| s.get(key)).cloned());
            if let Some(v) = value {
                let entry = table
                    .entry(section.to_string())
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()));
                if let Some(t) = entry.as_table_mut() {
                    t.insert(key.to_string(), v);
                }
            }
        }
        out + &toml::to_string(&table).unwrap_or_default()
    }
}

/// The bits of the coordinates: the journal's key.
fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// Flies `runs` under `profile`; the lines in order.
fn fly(
    profile: &Profile,
    runs: &[RunSpec],
    threads: usize,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<Vec<Json>, CalibrateError> {
    let applied: Vec<RunSpec> = runs
        .iter()
        .map(|r| {
            Ok(RunSpec {
                index: r.index,
                source: r.source.clone(),
                file: profile.apply(&r.file)?,
            })
        })
        .collect::<Result<_, crate::ScenarioError>>()?;
    let checked = sweep::check_all(&applied)?;
    let mut lines = Vec::with_capacity(checked.len());
    let mut on_line =
        |l: &sweep::SweepLine| lines.push(serde_json::to_value(l).unwrap_or_default());
    sweep::fly(&checked, threads, stop, &mut on_line);
    if lines.len() < checked.len() {
        return Err(CalibrateError::Stopped);
    }
    Ok(lines)
}

/// How many starts (combinations of the categorical parameters' values) `file` makes.
pub fn starts_of(file: &CalibrationFile) -> Result<usize, CalibrateError> {
    let factors = factors(&file.parameters).map_err(|e| CalibrateError::Spec(e.to_string()))?;
    Ok(search::count_starts(&factors))
}

/// Every run of `grid` with its seeds replaced by `seeds`.
pub fn with_seeds(grid: &Grid, seeds: &[u64]) -> Grid {
    Grid {
        seeds: seeds.to_vec(),
        ..grid.clone()
    }
}
