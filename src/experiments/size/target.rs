//! A target of `surveil size`: one metric of docs/MODEL.md against a bound,
//! `coverage>=0.9@3600`, as the command line writes it and as a run reads it.

use std::fmt;
use std::str::FromStr;
use surveil_core::metrics::{Summary, TimeSample};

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
