//! `surveil leaderboard`: every strategy on one scale (docs/BENCHMARK.md).
//! A sweep's lines grouped by strategy, scenario, Rc and swarm size; each
//! group's mean age and p95 revisit gap beside the bound no strategy can
//! beat on the distances flown (docs/MODEL.md §9c), with coverage, the time
//! to 90 %, collisions and incursions; a table per strategy over all its
//! runs, and a figure of each strategy's ratios.

use super::plots::{Labelled, scatter};
use super::summarize::stat;
use super::table::Table;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;
use surveil_core::named::Named;
use surveil_core::swarm::schedule::Scheme;

/// The strategies in the table's order: the article's three, the
/// baseline, the rules beyond the article, the plans.
pub const STRATEGIES: [Scheme; 8] = [
    Scheme::ToAndFro,
    Scheme::Quarter,
    Scheme::Composite,
    Scheme::CellBased,
    Scheme::AgeSeeking,
    Scheme::Fixed,
    Scheme::Loop,
    Scheme::Lawnmower,
];

/// A line's number at `key` (`None` if null or missing).
fn num(v: &Value, key: &str) -> Option<f64> {
    v.get(key).and_then(Value::as_f64)
}

/// The p95 revisit gap over the bound on the longest time unseen: not a
/// bound of its own (closed gaps only), a scale.
fn p95_ratio(v: &Value) -> Option<f64> {
    let b = num(v, "revisit_gap_bound_s")?;
    (b > 0.0).then(|| num(v, "revisit_gap_p95_s").unwrap_or(0.0) / b)
}

/// The cells of a row: mean ± sd over the runs (the mean alone for one).
fn cell(values: &[Option<f64>], digits: usize) -> String {
    let (mean, sd, n) = stat(values);
    match n {
        0 => "—".into(),
        1 => format!("{mean:.digits$}"),
        _ => format!("{mean:.digits$} ± {sd:.digits$}"),
    }
}

/// The report of `lines` (a sweep's, or `merge`'s): the Markdown of
/// docs/BENCHMARK.md's tables, and their CSV.
pub struct Report {
    /// The tables and their notes.
    pub markdown: String,
    /// One row per group.
    pub csv: String,
    /// Each strategy's mean ratios over all its runs: (name, mean age /
    /// bound, p95 gap / gap bound).
    pub points: Vec<(String, f64, f64)>,
    /// Runs read, and the collisions and incursions among them.
    pub runs: usize,
    /// Σ collisions, Σ incursions over every run.
    pub unsafe_events: (u64, u64),
    /// Runs whose mean age was below its bound (there must be none).
    pub beaten: usize,
}

/// Groups `lines` by (strategy, scenario, UAVs, Rc) and writes the tables.
pub fn report(lines: &[Value]) -> Report {
    type Key = (usize, String, u64, String);
    let mut groups: BTreeMap<Key, Vec<&Value>> = BTreeMap::new();
    for v in lines {
        let scheme = v.get("scheme").and_then(Value::as_str).unwrap_or("");
        let order = STRATEGIES
            .iter()
            .position(|s| s.name() == scheme)
            .unwrap_or(STRATEGIES.len());
        let scenario = v
            .get("scenario_source")
            .or_else(|| v.get("scenario"))
            .and_then(Value::as_str)
            .unwrap_or("")
            .to_string();
        let uavs = v.get("uavs").and_then(Value::as_u64).unwrap_or(0);
        let rc = format!("{:.0}", num(v, "rc_m").unwrap_or(0.0));
        groups
            .entry((order, scenario, uavs, rc))
            .or_default()
            .push(v);
    }
    let head = [
        "strategy",
        "scenario",
        "UAVs",
        "Rc (m)",
        "runs",
        "mean age (s)",
        "bound (s)",
        "mean age / bound",
        "p95 gap (s)",
        "p95 gap / gap bound",
        "coverage",
        "time to 90 % (s)",
        "collisions",
        "incursions",
    ];
    let mut table = Table::new(&head);
    let get = |runs: &[&Value], f: &dyn Fn(&Value) -> Option<f64>| -> Vec<Option<f64>> {
        runs.iter().map(|v| f(v)).collect()
    };
    let count = |runs: &[&Value], key: &str| -> u64 {
        runs.iter()
            .map(|v| v.get(key).and_then(Value::as_u64).unwrap_or(0))
            .sum()
    };
    for ((order, scenario, uavs, rc), runs) in &groups {
        let name = STRATEGIES.get(*order).map_or_else(
            || runs[0]["scheme"].as_str().unwrap_or("?").to_string(),
            |s| s.name().into(),
        );
        table.row([
            name,
            scenario.clone(),
            uavs.to_string(),
            rc.clone(),
            runs.len().to_string(),
            cell(&get(runs, &|v| num(v, "age_mean_time_avg_s")), 0),
            cell(&get(runs, &|v| num(v, "age_bound_s")), 0),
            cell(&get(runs, &|v| num(v, "age_vs_bound")), 2),
            cell(&get(runs, &|v| num(v, "revisit_gap_p95_s")), 0),
            cell(&get(runs, &p95_ratio), 2),
            cell(&get(runs, &|v| num(v, "coverage_final")), 3),
            cell(&get(runs, &|v| num(v, "time_to_90_s")), 0),
            count(runs, "collisions").to_string(),
            count(runs, "incursions").to_string(),
        ]);
    }
    // Each strategy over all its runs.
    let mut by: BTreeMap<usize, (String, Vec<&Value>)> = BTreeMap::new();
    for ((order, _, _, _), runs) in &groups {
        let e = by.entry(*order).or_insert_with(|| {
            (
                runs[0]["scheme"].as_str().unwrap_or("?").to_string(),
                Vec::new(),
            )
        });
        e.1.extend(runs.iter().copied());
    }
    let mut overall = Table::new(&[
        "strategy",
        "runs",
        "mean age / bound",
        "best / worst cell",
        "p95 gap / gap bound",
        "coverage",
        "collisions",
        "incursions",
    ]);
    let mut points = Vec::new();
    for (order, (name, runs)) in &by {
        let ratios = get(runs, &|v| num(v, "age_vs_bound"));
        let (mean, _, _) = stat(&ratios);
        let (p95, _, _) = stat(&get(runs, &p95_ratio));
        // The groups' means, best and worst.
        let cells: Vec<f64> = groups
            .iter()
            .filter(|(k, _)| k.0 == *order)
            .map(|(_, r)| stat(&get(r, &|v| num(v, "age_vs_bound"))).0)
            .collect();
        let (lo, hi) = cells
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        overall.row([
            name.clone(),
            runs.len().to_string(),
            format!("{mean:.2}"),
            format!("{lo:.2} / {hi:.2}"),
            format!("{p95:.2}"),
            cell(&get(runs, &|v| num(v, "coverage_final")), 3),
            count(runs, "collisions").to_string(),
            count(runs, "incursions").to_string(),
        ]);
        points.push((name.clone(), mean, p95));
    }
    let all: Vec<&Value> = lines.iter().collect();
    let beaten = lines
        .iter()
        .filter(|v| num(v, "age_vs_bound").is_some_and(|r| r < 1.0))
        .count();
    let markdown = format!(
        "## Every strategy over all its runs\n\n{}\n\
         A ratio is a run's time-averaged mean age over the least any strategy could reach \
         flying the same distances with the same footprints (docs/MODEL.md §9c): 1 is the \
         best possible. The p95 gap's scale is the bound on the longest time a cell goes \
         unseen; the p95 of the closed gaps is not bounded by it (a swarm that never leaves \
         a corner keeps its gaps short), so a ratio under 1 there is no contradiction.\n\n\
         ## By scenario, swarm and sensor\n\nMean ± sd over the seeds.\n\n{}",
        overall.markdown(),
        table.markdown()
    );
    Report {
        markdown,
        csv: table.csv(),
        points,
        runs: lines.len(),
        unsafe_events: (count(&all, "collisions"), count(&all, "incursions")),
        beaten,
    }
}

/// The figure: each strategy at its mean ratio of mean age to the bound
/// (x) and of its p95 gap to the gap bound (y).
pub fn figure(path: &Path, r: &Report) -> Result<(), String> {
    let points: Vec<Labelled> = r
        .points
        .iter()
        .map(|(name, x, y)| Labelled {
            label: name.clone(),
            x: *x,
            y: *y,
        })
        .collect();
    scatter(
        path,
        "Every strategy against the bound no strategy can beat",
        "mean age / bound (1 = the best possible)",
        "p95 revisit gap / bound on the longest unseen",
        &points,
    )
}

/// A learned policy's result as docs/LEARNING.md reports it.
#[derive(Debug, Clone, PartialEq)]
pub struct Learned {
    /// The policy, as the table names it.
    pub policy: String,
    /// The layout its table is under.
    pub layout: String,
    /// The date its section says it was written.
    pub date: String,
    /// Its time-averaged mean age, the table's mean, s.
    pub age: f64,
}

/// The rows of the learned policies (PPO, the CEM feature policy) in the
/// text of docs/LEARNING.md: each table's first number, under its `###`
/// layout, with its `##` section's date ("… on YYYY-MM-DD").
pub fn learned(text: &str) -> Vec<Learned> {
    let (mut layout, mut date) = (String::new(), String::new());
    let mut out = Vec::new();
    for line in text.lines() {
        if line.starts_with("## ") {
            date.clear();
        } else if let Some(l) = line.strip_prefix("### ") {
            layout = l.trim().to_string();
        } else if date.is_empty()
            && let Some(at) = line.find(" on 20")
        {
            date = line[at + 4..].chars().take(10).collect();
        }
        let Some(row) = line.strip_prefix("| ") else {
            continue;
        };
        let mut cells = row.split(" | ");
        let policy = cells.next().unwrap_or("").trim();
        if !(policy == "PPO" || policy.starts_with("learned")) {
            continue;
        }
        let age = cells
            .next()
            .and_then(|c| c.split(" ± ").next())
            .and_then(|c| c.trim().parse().ok());
        if let Some(age) = age {
            out.push(Learned {
                policy: policy.to_string(),
                layout: layout.clone(),
                date: date.clone(),
                age,
            });
        }
    }
    out
}

/// The learned policies' section: each beside the bound of age-seeking's
/// runs on its layout with 6 UAVs at Rc 70 m (the environments' scenario),
/// which fly the same fields at the same speed (the learned runs did not
/// record their own bound).
pub fn learned_section(learned: &[Learned], lines: &[Value]) -> String {
    let mut t = Table::new(&[
        "policy",
        "date",
        "layout",
        "mean age (s)",
        "bound (s)",
        "mean age / bound",
    ]);
    for l in learned {
        let bounds: Vec<Option<f64>> = lines
            .iter()
            .filter(|v| v.get("scheme").and_then(Value::as_str) == Some("age-seeking"))
            .filter(|v| v.get("scenario_source").and_then(Value::as_str) == Some(&l.layout))
            .filter(|v| v.get("uavs").and_then(Value::as_u64) == Some(6))
            .filter(|v| num(v, "rc_m") == Some(70.0))
            .map(|v| num(v, "age_bound_s"))
            .collect();
        let (bound, _, n) = stat(&bounds);
        let (b, r) = if n > 0 {
            (format!("{bound:.0}"), format!("{:.2}", l.age / bound))
        } else {
            ("—".into(), "—".into())
        };
        t.row([
            l.policy.clone(),
            l.date.clone(),
            l.layout.clone(),
            format!("{:.0}", l.age),
            b,
            r,
        ]);
    }
    format!(
        "## The learned policies of docs/LEARNING.md\n\nTheir mean ages as that file reports \
         them, at its sections' dates (held-out seeds, 6 UAVs, Rc 70 m, 4800 s); their runs \
         recorded no bound, so each is read against the mean bound of age-seeking's runs here \
         on the same layout, swarm and sensor: the same fields at the same speed fly the same \
         distances.\n\n{}",
        t.markdown()
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(scheme: &str, seed: u64, age: f64, bound: f64) -> Value {
        serde_json::json!({
            "scheme": scheme, "scenario_source": "paper-two-obstacles", "uavs": 6, "rc_m": 70.0,
            "seed": seed, "age_mean_time_avg_s": age, "age_bound_s": bound,
            "age_vs_bound": age / bound, "revisit_gap_p95_s": 300.0, "revisit_gap_bound_s": 200.0,
            "coverage_final": 0.99, "time_to_90_s": 1000.0, "collisions": 1, "incursions": 0,
        })
    }

    #[test]
    fn a_group_is_its_seeds_mean_and_a_run_under_its_bound_is_counted() {
        let lines = [
            line("loop", 1, 150.0, 100.0),
            line("loop", 2, 170.0, 100.0),
            line("composite", 1, 90.0, 100.0),
        ];
        let r = report(&lines);
        assert_eq!((r.runs, r.unsafe_events, r.beaten), (3, (3, 0), 1));
        // Composite comes first (the article's order), the loop after.
        assert_eq!(r.points[0].0, "composite");
        assert_eq!(r.points[1], ("loop".to_string(), 1.6, 1.5));
        assert!(
            r.markdown.contains(
                "| loop | paper-two-obstacles | 6 | 70 | 2 | 160 ± 14 | 100 ± 0 | 1.60 ± 0.14 |"
            ),
            "{}",
            r.markdown
        );
    }

    #[test]
    fn the_learned_rows_are_read_with_their_dates_and_set_against_age_seeking_s_bound() {
        let text = "## Baselines\n\nWritten by x on 2026-12-20 (67 s).\n\n### paper-two-obstacles\n\n\
                    | policy | age |\n|---|---:|\n| random | 900 ± 1 |\n| learned (features, CEM) | 374 ± 10 |\n\
                    ## PPO\n\nWritten by y on 2026-12-21: PPO.\n\n### paper-two-obstacles\n\n| PPO | 379 ± 5 |\n";
        let l = learned(text);
        assert_eq!(l.len(), 2);
        assert_eq!(
            (l[0].policy.as_str(), l[0].date.as_str(), l[0].age),
            ("learned (features, CEM)", "2026-12-20", 374.0)
        );
        assert_eq!(
            (l[1].policy.as_str(), l[1].date.as_str(), l[1].age),
            ("PPO", "2026-12-21", 379.0)
        );
        let lines = [
            line("age-seeking", 1, 300.0, 100.0),
            line("composite", 1, 700.0, 50.0),
        ];
        let s = learned_section(&l, &lines);
        assert!(
            s.contains("| PPO | 2026-12-21 | paper-two-obstacles | 379 | 100 | 3.79 |"),
            "{s}"
        );
    }
}
