//! `surveil summarize`: a sweep's runs grouped by everything but the seed,
//! with the mean ± sd (and n) of the main metrics, as Markdown and CSV, and
//! plots of a metric against an axis, one line per scheme.

use super::plots::{Series, line_chart};
use super::table::Table;
use crate::viz::colors;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;
use surveil_core::named::Named;
use surveil_core::swarm::schedule::Scheme;

/// The keys a group is told apart by (all but the seed), in the table's order.
pub const GROUP_KEYS: [&str; 7] = [
    "scenario_source",
    "scheme",
    "uavs",
    "speed_mps",
    "rc_m",
    "duration_s",
    "dt_s",
];

/// The metrics of the table: key, heading.
pub const METRICS: [(&str, &str); 12] = [
    ("coverage_final", "coverage"),
    ("time_to_90_s", "time to 90 % (s)"),
    ("sensed_area_mean_m2", "sensed area (m²)"),
    ("age_mean_time_avg_s", "mean age (s)"),
    ("age_bound_s", "mean age bound (s)"),
    ("age_vs_bound", "mean age / bound"),
    ("unseen_max_s", "longest unseen (s)"),
    ("revisit_gap_vs_bound", "longest unseen / bound"),
    ("min_separation_m", "min separation (m)"),
    ("min_clearance_m", "min clearance (m)"),
    ("collisions", "collisions"),
    ("incursions", "incursions"),
];

/// A group's key values, as text (numbers as the JSON wrote them).
type Key = Vec<String>;

/// A plot's lines: (scheme, other keys) → x as sortable text → (x, the values at x).
type Lines = BTreeMap<(String, String), BTreeMap<String, (f64, Vec<Option<f64>>)>>;

/// The runs of one group.
#[derive(Debug, Clone)]
pub struct Group {
    /// The group's values of [`GROUP_KEYS`].
    pub key: Key,
    /// Its runs.
    pub runs: Vec<Value>,
}

/// Mean, sample sd and count of the finite values (`null`s, e.g. a time to
/// 90 % never reached, are left out and counted apart).
pub fn stat(values: &[Option<f64>]) -> (f64, f64, usize) {
    let v: Vec<f64> = values
        .iter()
        .flatten()
        .copied()
        .filter(|x| x.is_finite())
        .collect();
    let (m, sd) = surveil_core::batch::stats::mean_sd(&v);
    (m, sd, v.len())
}

fn text(v: Option<&Value>) -> String {
    match v {
        Some(Value::String(s)) => s.clone(),
        Some(Value::Null) | None => "–".into(),
        Some(other) => other.to_string(),
    }
}

/// The runs grouped by [`GROUP_KEYS`], in first-seen order.
pub fn groups(runs: &[Value]) -> Vec<Group> {
    let mut order: Vec<Key> = Vec::new();
    let mut by: BTreeMap<Key, Vec<Value>> = BTreeMap::new();
    for r in runs {
        let key: Key = GROUP_KEYS.iter().map(|k| text(r.get(*k))).collect();
        if !by.contains_key(&key) {
            order.push(key.clone());
        }
        by.entry(key).or_default().push(r.clone());
    }
    order
        .into_iter()
        .map(|key| Group {
            runs: by.remove(&key).unwrap_or_default(),
            key,
        })
        .collect()
}

fn values(g: &Group, metric: &str) -> Vec<Option<f64>> {
    g.runs
        .iter()
        .map(|r| r.get(metric).and_then(Value::as_f64))
        .collect()
}

/// The table as Markdown: one row per group, mean ± sd (n) of each metric.
pub fn markdown(groups: &[Group]) -> String {
    let mut header = vec![
        "scenario",
        "scheme",
        "UAVs>",
        "speed (m/s)>",
        "Rc (m)>",
        "duration (s)>",
        "runs>",
    ];
    let metric_heads: Vec<String> = METRICS.iter().map(|(_, h)| format!("{h}>")).collect();
    header.extend(metric_heads.iter().map(String::as_str));
    let mut t = Table::new(&header);
    for g in groups {
        let mut row: Vec<String> = g.key[..6].to_vec();
        row.push(g.runs.len().to_string());
        for (m, _) in METRICS {
            let v = values(g, m);
            let (mean, sd, n) = stat(&v);
            row.push(if n == 0 {
                "never".to_string()
            } else {
                let digits = if mean.abs() < 10.0 { 3 } else { 0 };
                let mut c = format!("{mean:.digits$} ± {sd:.digits$}");
                if n < v.len() {
                    c += &format!(" ({n} of {})", v.len());
                }
                c
            });
        }
        t.row(row);
    }
    t.markdown()
}

/// The table as CSV: the group's keys, n, then mean, sd and n of each metric.
pub fn csv(groups: &[Group]) -> String {
    let mut header: Vec<String> = GROUP_KEYS.iter().map(|k| k.to_string()).collect();
    header.push("runs".into());
    for (m, _) in METRICS {
        header.extend([format!("{m}_mean"), format!("{m}_sd"), format!("{m}_n")]);
    }
    let mut t = Table::new(&header.iter().map(String::as_str).collect::<Vec<_>>());
    for g in groups {
        let mut row = g.key.clone();
        row.push(g.runs.len().to_string());
        for (m, _) in METRICS {
            let (mean, sd, n) = stat(&values(g, m));
            row.extend([mean.to_string(), sd.to_string(), n.to_string()]);
        }
        t.row(row);
    }
    t.csv()
}

/// Why a plot could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// `METRIC:AXIS` is not two keys of the runs.
    #[error("plot {0}: {1}")]
    Spec(String, String),
    /// plotters failed.
    #[error("{0}")]
    Draw(String),
}

/// Draws `metric` against `axis` (numeric keys of the runs) into `path`: one
/// line per scheme (and per value of any other group key that varies), each
/// point the mean over the seeds.
pub fn plot(runs: &[Value], spec: &str, path: &Path) -> Result<(), PlotError> {
    let (metric, axis, series) = plot_series(runs, spec)?;
    line_chart(
        path,
        &format!("{metric} against {axis} (mean over seeds)"),
        axis,
        metric,
        &series,
    )
    .map_err(PlotError::Draw)
}

/// The metric, the axis and the lines of the plot `spec` asks for.
fn plot_series<'a>(
    runs: &[Value],
    spec: &'a str,
) -> Result<(&'a str, &'a str, Vec<Series>), PlotError> {
    let bad = |why: &str| PlotError::Spec(spec.into(), why.into());
    let (metric, axis) = spec
        .split_once(':')
        .ok_or_else(|| bad("write METRIC:AXIS, e.g. coverage_final:speed_mps"))?;
    let numeric = |k: &str| runs.iter().any(|r| r.get(k).is_some_and(Value::is_number));
    if !numeric(metric) {
        return Err(bad(&format!("no run has a number `{metric}`")));
    }
    if !numeric(axis) {
        return Err(bad(&format!(
            "no run has a number `{axis}` to plot against"
        )));
    }
    // The line a run belongs to: its group without the axis.
    let others: Vec<&str> = GROUP_KEYS
        .iter()
        .copied()
        .filter(|k| *k != axis && *k != "scheme")
        .filter(|k| {
            let mut seen: Vec<String> = runs.iter().map(|r| text(r.get(*k))).collect();
            seen.sort();
            seen.dedup();
            seen.len() > 1
        })
        // A key the axis decides (the time step, which follows the speed)
        // splits no line.
        .filter(|k| {
            let mut pairs: Vec<(String, String)> = runs
                .iter()
                .map(|r| (text(r.get(axis)), text(r.get(*k))))
                .collect();
            pairs.sort();
            pairs.dedup();
            pairs.windows(2).any(|w| w[0].0 == w[1].0)
        })
        .collect();
    let mut lines = Lines::new();
    for r in runs {
        let Some(x) = r.get(axis).and_then(Value::as_f64) else {
            continue;
        };
        let scheme = text(r.get("scheme"));
        let rest: Vec<String> = others
            .iter()
            .map(|k| format!("{k} {}", text(r.get(*k))))
            .collect();
        lines
            .entry((scheme, rest.join(", ")))
            .or_default()
            .entry(format!("{x:020.6}"))
            .or_insert((x, Vec::new()))
            .1
            .push(r.get(metric).and_then(Value::as_f64));
    }
    let series: Vec<Series> = lines
        .into_iter()
        .map(|((scheme, rest), points)| {
            let color = Scheme::parse(&scheme).map_or([90, 90, 90, 255], colors::scheme);
            Series {
                label: if rest.is_empty() {
                    scheme
                } else {
                    format!("{scheme}, {rest}")
                },
                points: points.into_values().map(|(x, v)| (x, stat(&v).0)).collect(),
                color,
                markers: true,
                line: true,
            }
        })
        .collect();
    Ok((metric, axis, series))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(scheme: &str, speed: f64, seed: u64, coverage: f64, t90: Option<f64>) -> Value {
        serde_json::json!({
            "scenario_source": "paper-two-obstacles", "scheme": scheme, "uavs": 6, "speed_mps": speed,
            "rc_m": 70.0, "duration_s": 300.0, "dt_s": 0.1, "seed": seed,
            "coverage_final": coverage, "time_to_90_s": t90, "collisions": 0
        })
    }

    #[test]
    fn a_key_the_axis_decides_splits_no_line_and_one_it_does_not_does() {
        // The time step follows the speed (the time-step rule): one line per scheme.
        let mut runs = Vec::new();
        for (speed, dt) in [(5.0, 0.05), (10.0, 0.1), (20.0, 0.1)] {
            for scheme in ["quarter", "composite"] {
                let mut r = run(scheme, speed, 1, 0.5, None);
                r["dt_s"] = dt.into();
                runs.push(r);
            }
        }
        let (_, _, series) = plot_series(&runs, "coverage_final:speed_mps").unwrap();
        let labels: Vec<_> = series.iter().map(|s| s.label.as_str()).collect();
        assert_eq!(labels, ["composite", "quarter"]);
        assert!(series.iter().all(|s| s.points.len() == 3));
        // Rc varies at one speed: it splits the lines.
        runs.push(run("quarter", 10.0, 1, 0.7, None));
        runs.last_mut().unwrap()["rc_m"] = 100.0.into();
        let (_, _, series) = plot_series(&runs, "coverage_final:speed_mps").unwrap();
        assert!(
            series.iter().any(|s| s.label == "quarter, rc_m 100.0"),
            "{:?}",
            series.iter().map(|s| &s.label).collect::<Vec<_>>()
        );
    }

    #[test]
    fn runs_group_by_all_but_the_seed_with_mean_sd_and_n() {
        let runs = vec![
            run("quarter", 10.0, 1, 0.4, None),
            run("composite", 10.0, 1, 0.8, Some(100.0)),
            run("quarter", 10.0, 2, 0.6, None),
            run("composite", 10.0, 2, 0.9, None),
            run("composite", 20.0, 1, 0.95, Some(50.0)),
        ];
        let g = groups(&runs);
        assert_eq!(g.len(), 3);
        assert_eq!((g[0].key[1].as_str(), g[0].runs.len()), ("quarter", 2));
        let (m, sd, n) = stat(&values(&g[0], "coverage_final"));
        assert!((m - 0.5).abs() < 1e-12 && (sd - 0.02f64.sqrt()).abs() < 1e-12 && n == 2);
        let md = markdown(&g);
        assert!(md.contains("| paper-two-obstacles | quarter | 6 | 10.0 | 70.0 | 300.0 | 2 | 0.500 ± 0.141 | never |"), "{md}");
        assert!(md.contains("100 ± 0 (1 of 2)"), "{md}");
        let csv = csv(&g);
        assert!(csv.starts_with(
            "scenario_source,scheme,uavs,speed_mps,rc_m,duration_s,dt_s,runs,coverage_final_mean,"
        ));
        assert_eq!(csv.lines().count(), 4);
    }
}
