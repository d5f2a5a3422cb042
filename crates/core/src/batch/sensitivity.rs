//! A sensitivity study: which of the declared parameters move the declared
//! metrics, by Morris screening ([`super::morris`]) or by Sobol indices from
//! Saltelli's sampling ([`super::sobol`]), over a sweep grid. Every
//! point of the design flies the whole grid (the same scenarios, schemes,
//! swarm sizes and seeds: common random numbers), with the point's values in
//! place of the scenario's; a metric of a point is the mean of a key over
//! the point's runs that pass its filter, or the margin between two such
//! means (`S̄(composite) − S̄(to-and-fro)`).
//!
//! The three steps are apart: [`Study::runs`] gives every run (so a shard
//! can fly part of them), and [`Study::analyse`] reads the flown lines back.

use super::morris::{self, Design, Effects, Factor, Kind, Value};
use super::sobol::{self, Indices};
use super::sweep::{Grid, RunSpec};
use crate::scenario::profile::Profile;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;
use serde_json::Value as Json;

/// A study as its TOML file writes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    /// The runs every point flies.
    pub grid: Grid,
    /// `morris` (screening, the default) or `sobol` (variance-based indices).
    #[serde(default)]
    pub method: Method,
    /// Sobol: the base samples N (the study flies N · (parameters + 2)
    /// points; default 256).
    #[serde(default = "d_samples")]
    pub samples: usize,
    /// Levels of the Morris grid (even; default 4).
    #[serde(default = "d_levels")]
    pub levels: usize,
    /// Trajectories (default 10).
    #[serde(default = "d_trajectories")]
    pub trajectories: usize,
    /// Seed of the design's own RNG (the points; the runs keep the grid's seeds).
    #[serde(default = "d_seed")]
    pub design_seed: u64,
    /// Bootstrap draws for μ*'s interval, or the Sobol indices' (default 1000).
    #[serde(default = "d_bootstrap")]
    pub bootstrap: usize,
    /// The parameters screened.
    #[serde(rename = "parameter")]
    pub parameters: Vec<ParameterFile>,
    /// The metrics they are screened on.
    #[serde(rename = "metric")]
    pub metrics: Vec<MetricFile>,
}

/// How a study measures the parameters' effects.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Method {
    /// Morris screening: elementary effects along trajectories.
    #[default]
    Morris,
    /// First-order and total Sobol indices from Saltelli's sampling.
    Sobol,
}

fn d_samples() -> usize {
    256
}
fn d_levels() -> usize {
    4
}
fn d_trajectories() -> usize {
    10
}
fn d_seed() -> u64 {
    1
}
fn d_bootstrap() -> usize {
    1000
}

/// A parameter: a scenario key (`section.key`) and its range or values.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterFile {
    /// `section.key` of the scenario file, e.g. `schedule.quarter_s`.
    pub key: String,
    /// Lower bound (numbers).
    pub lo: Option<f64>,
    /// Upper bound (numbers).
    pub hi: Option<f64>,
    /// Levels even in the logarithm.
    #[serde(default)]
    pub log: bool,
    /// Whole numbers only.
    #[serde(default)]
    pub integer: bool,
    /// The values of a categorical parameter.
    pub values: Option<Vec<String>>,
}

/// Which runs of a point a mean takes.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Filter {
    /// Only this scheme.
    pub scheme: Option<String>,
    /// Only this swarm size.
    pub uavs: Option<u64>,
    /// Only this scenario (its name in the metrics).
    pub scenario: Option<String>,
}

/// A metric: the mean of a metrics-JSON key over the runs its filter keeps,
/// minus, for a margin, the mean over the runs `minus` keeps.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MetricFile {
    /// Its name in the tables.
    pub name: String,
    /// The metrics-JSON key averaged (a number; `null`s count as missing).
    pub key: String,
    /// Only this scheme's runs.
    pub scheme: Option<String>,
    /// Only this swarm size's runs.
    pub uavs: Option<u64>,
    /// Only this scenario's runs.
    pub scenario: Option<String>,
    /// For a margin: the runs whose mean is taken off.
    pub minus: Option<Filter>,
}

impl MetricFile {
    /// The runs the metric's mean takes.
    pub fn filter(&self) -> Filter {
        Filter {
            scheme: self.scheme.clone(),
            uavs: self.uavs,
            scenario: self.scenario.clone(),
        }
    }
}

/// Why a study cannot be set up.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    /// The design is not one.
    #[error(transparent)]
    Design(#[from] morris::DesignError),
    /// A parameter is not declared right.
    #[error("parameter `{0}`: {1}")]
    Parameter(String, String),
    /// No metric.
    #[error("a study needs at least one [[metric]]")]
    NoMetric,
    /// Too many runs.
    #[error("the study flies {0} runs, more than the limit of {1}")]
    TooMany(usize, usize),
    /// The Sobol design is not one.
    #[error(transparent)]
    Sobol(#[from] sobol::SobolError),
}

/// A checked study: its design, its points and its grid.
#[derive(Debug, Clone)]
pub struct Study {
    /// The file.
    pub file: StudyFile,
    /// The parameters, in the points' coordinate order.
    pub factors: Vec<Factor>,
    /// The Morris design (its trajectories), for a Morris study.
    pub design: Option<Design>,
    /// The design's points in the unit cube, in order.
    pub points: Vec<Vec<f64>>,
}

/// What a study found for one metric.
#[derive(Debug, Clone, PartialEq)]
pub enum Found {
    /// Morris measures, a factor each.
    Morris(Vec<Effects>),
    /// Sobol indices, a factor each, and how many base samples were left out
    /// for an output that is not finite.
    Sobol(Vec<Indices>, usize),
}

/// The factors of declared parameters: `section.key` of a model section,
/// and a range (`lo`, `hi`, optionally `log` or `integer`) or `values`.
pub fn factors(parameters: &[ParameterFile]) -> Result<Vec<Factor>, StudyError> {
    let mut factors = Vec::new();
    for p in parameters {
        let bad = |why: &str| StudyError::Parameter(p.key.clone(), why.into());
        let mut parts = p.key.split('.');
        let (Some(section), Some(_), None) = (parts.next(), parts.next(), parts.next()) else {
            return Err(bad("a key of a section, `section.key`"));
        };
        if !crate::scenario::profile::SECTIONS.contains(&section) {
            return Err(bad("not a section of the model's parameters"));
        }
        let kind = match (&p.values, p.lo, p.hi) {
            (Some(values), None, None) => Kind::Choice(values.clone()),
            (None, Some(lo), Some(hi)) if p.integer => Kind::Integer {
                lo: lo.round() as i64,
                hi: hi.round() as i64,
            },
            (None, Some(lo), Some(hi)) => Kind::Real { lo, hi, log: p.log },
            _ => return Err(bad("give `lo` and `hi`, or `values`")),
        };
        factors.push(Factor {
            key: p.key.clone(),
            kind,
        });
    }
    Ok(factors)
}

/// The profile that sets each factor to its value at unit coordinate `u[i]`.
pub fn profile_of(factors: &[Factor], u: &[f64], source: &str) -> Profile {
    let mut table = toml::Table::new();
    for (f, &x) in factors.iter().zip(u) {
        let (section, key) = f.key.split_once('.').unwrap_or((&f.key, ""));
        let value = match f.value(x) {
            Value::Real(v) => toml::Value::Float(v),
            Value::Integer(v) => toml::Value::Integer(v),
            // A boolean key's values are written `"true"` and `"false"`.
            Value::Choice(v) => match v.as_str() {
                "true" => toml::Value::Boolean(true),
                "false" => toml::Value::Boolean(false),
                _ => toml::Value::String(v),
            },
        };
        let entry = table
            .entry(section.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        if let Some(t) = entry.as_table_mut() {
            t.insert(key.to_string(), value);
        }
    }
    Profile::from_table(table, source)
}

/// The mean of `key` over the `runs` (metrics-JSON objects) that `f` keeps;
/// a key holding a list (turns per UAV) counts as its mean. NaN with none.
pub fn mean_over(runs: &[&Json], key: &str, f: &Filter) -> f64 {
    let keep = |r: &&&Json| {
        f.scheme.as_deref().is_none_or(|s| r["scheme"] == s)
            && f.uavs.is_none_or(|u| r["uavs"] == u)
            && f.scenario.as_deref().is_none_or(|s| r["scenario"] == s)
    };
    let value = |r: &&Json| match &r[key] {
        Json::Array(list) => {
            let v: Vec<f64> = list.iter().filter_map(Json::as_f64).collect();
            (!v.is_empty()).then(|| super::stats::mean_sd(&v).0)
        }
        v => v.as_f64(),
    };
    let v: Vec<f64> = runs.iter().filter(keep).filter_map(value).collect();
    super::stats::mean_sd(&v).0
}

/// The mean of `key` over the runs `f` keeps, minus the mean over the runs
/// `minus` keeps when there is one (a margin such as S̄(composite) −
/// S̄(to-and-fro)).
pub fn margin(runs: &[&Json], key: &str, f: &Filter, minus: Option<&Filter>) -> f64 {
    let a = mean_over(runs, key, f);
    match minus {
        Some(m) => a - mean_over(runs, key, m),
        None => a,
    }
}

impl Study {
    /// Checks `file` and draws its design.
    pub fn new(file: StudyFile) -> Result<Self, StudyError> {
        let factors = factors(&file.parameters)?;
        if file.metrics.is_empty() {
            return Err(StudyError::NoMetric);
        }
        let mut rng = ChaCha8Rng::seed_from_u64(file.design_seed);
        let (design, count) = match file.method {
            Method::Morris => {
                let design = Design {
                    factors: factors.clone(),
                    levels: file.levels,
                    trajectories: file.trajectories,
                };
                design.check()?;
                let count = design.trajectories.saturating_mul(design.trajectory_len());
                (Some(design), count)
            }
            Method::Sobol => {
                if factors.is_empty() {
                    return Err(sobol::SobolError::NoFactor.into());
                }
                let count = file.samples.saturating_mul(sobol::block_len(factors.len()));
                (None, count)
            }
        };
        let runs = count.saturating_mul(file.grid.count());
        if runs > super::sweep::MAX_RUNS {
            return Err(StudyError::TooMany(runs, super::sweep::MAX_RUNS));
        }
        let points = match &design {
            Some(d) => morris::sample(d, &mut rng)?,
            None => sobol::sample(factors.len(), file.samples, &mut rng)?,
        };
        Ok(Self {
            file,
            factors,
            design,
            points,
        })
    }

    /// Runs per point: the grid's.
    pub fn per_point(&self) -> usize {
        self.file.grid.count()
    }

    /// The profile of point `k`: its parameters' values as scenario keys.
    pub fn profile(&self, k: usize) -> Profile {
        profile_of(&self.factors, &self.points[k], &format!("point {k}"))
    }

    /// Every run of the study, in index order: point after point, each the
    /// whole grid (`grid_runs`, from [`Grid::expand`]) under the point's values.
    pub fn runs(&self, grid_runs: &[RunSpec]) -> Result<Vec<RunSpec>, crate::ScenarioError> {
        let n = grid_runs.len();
        let mut out = Vec::with_capacity(self.points.len() * n);
        for k in 0..self.points.len() {
            let profile = self.profile(k);
            for r in grid_runs {
                out.push(RunSpec {
                    index: k * n + r.index,
                    source: r.source.clone(),
                    file: profile.apply(&r.file)?,
                });
            }
        }
        Ok(out)
    }

    /// The metrics of every point from the flown lines (JSON objects with
    /// their `run` index), in the points' order; a point with no run its
    /// filter keeps gets NaN.
    pub fn metric_values(&self, lines: &[Json]) -> Vec<Vec<f64>> {
        let n = self.per_point().max(1);
        let mut by_point: Vec<Vec<&Json>> = vec![Vec::new(); self.points.len()];
        for l in lines {
            if let Some(run) = l["run"].as_u64()
                && let Some(v) = by_point.get_mut(run as usize / n)
            {
                v.push(l);
            }
        }
        self.file
            .metrics
            .iter()
            .map(|m| {
                by_point
                    .iter()
                    .map(|runs| margin(runs, &m.key, &m.filter(), m.minus.as_ref()))
                    .collect()
            })
            .collect()
    }

    /// What the study found for each metric: its name and each parameter's
    /// effects (Morris) or indices (Sobol).
    pub fn analyse(&self, lines: &[Json]) -> Vec<(String, Found)> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.file.design_seed ^ 0x5eed);
        let keys: Vec<String> = self.factors.iter().map(|f| f.key.clone()).collect();
        self.metric_values(lines)
            .into_iter()
            .zip(&self.file.metrics)
            .map(|(y, m)| {
                let found = match &self.design {
                    Some(design) => Found::Morris(morris::analyse(
                        design,
                        &self.points,
                        &y,
                        self.file.bootstrap,
                        &mut rng,
                    )),
                    None => {
                        let (ix, dropped) =
                            sobol::analyse(&keys, &y, self.file.bootstrap, &mut rng);
                        Found::Sobol(ix, dropped)
                    }
                };
                (m.name.clone(), found)
            })
            .collect()
    }
}
