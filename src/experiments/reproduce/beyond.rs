//! Beyond the article: the `age-seeking` scheme (docs/MODEL.md §4b), a rule
//! the article does not have, flown beside its three schemes on both
//! layouts, 3 and 6 UAVs, Rc 70 m; a table per profile and, computed from
//! it, whether it beats composite on mean age, revisit gap and coverage.

use super::ReproduceError;
use super::figures::write;
use super::runs::{BEYOND_UAVS as UAVS, LAYOUTS, Results, RunSpec, SCHEMES};
use crate::experiments::table::Table;
use std::path::Path;
use surveil_core::metrics::Summary;
use surveil_core::named::Named;
use surveil_core::swarm::schedule::Scheme;

/// A metric of the table: its heading, how it is read, whether less is better.
struct Metric {
    name: &'static str,
    get: fn(&Summary) -> f64,
    less_is_better: bool,
    digits: usize,
}

const METRICS: [Metric; 4] = [
    Metric {
        name: "mean age (s)",
        get: |s| s.cover.age_mean_time_avg_s,
        less_is_better: true,
        digits: 0,
    },
    Metric {
        name: "mean age / bound",
        get: |s| s.cover.age_vs_bound.unwrap_or(f64::NAN),
        less_is_better: true,
        digits: 2,
    },
    Metric {
        name: "revisit gap p95 (s)",
        get: |s| s.cover.revisit_gap_p95_s,
        less_is_better: true,
        digits: 0,
    },
    Metric {
        name: "coverage",
        get: |s| s.cover.coverage_final,
        less_is_better: false,
        digits: 3,
    },
];

/// The section for one profile (its table also as `beyond.csv` in `dir`).
pub(super) fn section(dir: &Path, name: &str, r: &Results) -> Result<String, ReproduceError> {
    let schemes: Vec<Scheme> = SCHEMES
        .iter()
        .copied()
        .chain([Scheme::AgeSeeking])
        .collect();
    let mut head = vec!["layout", "UAVs", "metric"];
    head.extend(schemes.iter().map(|s| s.name()));
    let mut table = Table::new(&head);
    let mut wins = [0usize; METRICS.len()];
    let mut cases = 0;
    let (mut collisions, mut flown) = (0, 0);
    for (layout, label) in LAYOUTS {
        for uavs in UAVS {
            let cfg = |scheme| RunSpec {
                layout,
                ..RunSpec::base(scheme, uavs)
            };
            for o in r.select(cfg(Scheme::AgeSeeking)) {
                collisions += o.summary.safety.collisions;
                flown += 1;
            }
            cases += 1;
            for (m, won) in METRICS.iter().zip(&mut wins) {
                let stats: Vec<(f64, f64)> =
                    schemes.iter().map(|&s| r.stat(cfg(s), m.get)).collect();
                let (ours, theirs) = (stats[3].0, stats[2].0);
                if (m.less_is_better && ours < theirs) || (!m.less_is_better && ours > theirs) {
                    *won += 1;
                }
                let mut row = vec![label.to_string(), uavs.to_string(), m.name.to_string()];
                row.extend(stats.iter().map(|&(mean, sd)| {
                    if sd > 0.0 {
                        format!("{mean:.*} ± {sd:.*}", m.digits, m.digits)
                    } else {
                        format!("{mean:.*}", m.digits)
                    }
                }));
                table.row(row);
            }
        }
    }
    write(dir, "beyond.csv", &table.csv())?;
    let verdict: Vec<String> = METRICS
        .iter()
        .zip(wins)
        .map(|(m, w)| {
            let better = if m.less_is_better { "lower" } else { "higher" };
            format!("{} {better} in {w} of {cases}", m.name)
        })
        .collect();
    Ok(format!(
        "### Under `{name}`\n\n{}\nAge-seeking against composite (composite's mean over its seeds): \
         {}. Its {flown} runs had {collisions} collision(s).\n\n",
        table.markdown(),
        verdict.join(", ")
    ))
}

/// The heading and the rule, before the profiles' sections.
pub(super) const INTRO: &str = "## Beyond the article: age-seeking\n\n\
    A scheme the article does not have (docs/MODEL.md §4b): at each decision (the swarm arrived \
    at its target side, or the leg lasted τ_tf) the swarm goes to the side, other than the one it \
    flew to, whose band of the age map (a quarter of the ROI deep) is oldest, at the oldest third \
    of it. Both layouts, 3 and 6 UAVs, Rc 70 m, the profile's speed; the article's schemes are \
    their Figure 8 runs. Mean age: the time average of the map's mean age; over the bound: \
    its ratio to the least mean age any strategy could reach on the paths flown \
    (docs/MODEL.md §9c). Its runs are not part \
    of the claims above (the safety claim counts the article's schemes only).\n\n";
