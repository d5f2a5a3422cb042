//! What `surveil size` tells and writes of a search: the table a person
//! reads, the sentence that says why N was picked, the CSV and the curve.

use super::{Found, Row, Sizing};
use crate::experiments::plots::{Series, line_chart};
use crate::experiments::table::Table;
use std::path::Path;

/// A search's outcome as text.
#[derive(Debug, Clone)]
pub struct Report {
    /// Each N flown: the metric's mean ± sd, its range, the seeds meeting it (Markdown).
    pub table: Table,
    /// The same rows for scripts (`size.csv`).
    pub csv: Table,
    /// Why N was picked, or why none was.
    pub why: String,
}

/// The report of `found`, the search `sizing` made.
pub fn report(sizing: &Sizing, found: &Found) -> Report {
    let t = sizing.target;
    let metric = format!("{t}: mean ± sd>");
    let mut table = Table::new(&["UAVs>", &metric, "min>", "max>", "seeds meeting it>"]);
    let mut csv = Table::new(&[
        "uavs",
        "seeds",
        "mean",
        "sd",
        "min",
        "max",
        "seeds_meeting",
        "meets",
    ]);
    for r in &found.rows {
        let (m, sd) = r.mean_sd();
        let lo = r.values.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = r.values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        table.row([
            r.uavs.to_string(),
            format!("{m:.4} ± {sd:.4}"),
            format!("{lo:.4}"),
            format!("{hi:.4}"),
            format!(
                "{} of {}{}",
                r.met,
                r.values.len(),
                if r.meets { " ✓" } else { "" }
            ),
        ]);
        csv.row([
            r.uavs.to_string(),
            r.values.len().to_string(),
            m.to_string(),
            sd.to_string(),
            lo.to_string(),
            hi.to_string(),
            r.met.to_string(),
            r.meets.to_string(),
        ]);
    }
    Report {
        table,
        csv,
        why: why(sizing, found),
    }
}

/// The sentence that says why N was picked, or why none was.
fn why(sizing: &Sizing, found: &Found) -> String {
    let t = sizing.target;
    let need = if sizing.share >= 1.0 {
        format!("all {} seeds", sizing.seeds.len())
    } else {
        format!(
            "{:.0} % of the {} seeds",
            100.0 * sizing.share,
            sizing.seeds.len()
        )
    };
    let row = |n: u32| found.rows.iter().find(|r| r.uavs == n);
    match (found.pick, found.below.and_then(row)) {
        (Some(p), Some(b)) => format!(
            "N = {p}: the smallest N at which {need} meet {t}; with {} UAVs {} of {} did",
            b.uavs,
            b.met,
            b.values.len()
        ),
        (Some(p), None) => format!("N = {p}: {need} meet {t} already at the smallest N tried"),
        (None, _) => format!(
            "no N up to {} meets {t} for {need}{}",
            found.rows.last().map_or(sizing.max, |r| r.uavs),
            found.capped_at.map_or(String::new(), |c| format!(
                " (the scenario's start layout holds at most {c} UAVs)"
            ))
        ),
    }
}

/// The curve (`size.png`): the metric's mean and ± 1 sd against N, and the target.
pub fn chart(path: &Path, sizing: &Sizing, found: &Found) -> Result<(), String> {
    let t = sizing.target;
    let finite = |v: f64| v.is_finite().then_some(v);
    let pts = |f: &dyn Fn(&Row) -> f64| -> Vec<(f64, f64)> {
        found
            .rows
            .iter()
            .filter_map(|r| finite(f(r)).map(|v| (f64::from(r.uavs), v)))
            .collect()
    };
    let (x0, x1) = (
        found.rows.first().map_or(1.0, |r| f64::from(r.uavs)),
        found.rows.last().map_or(2.0, |r| f64::from(r.uavs)),
    );
    let band = [150, 180, 230, 255];
    let series = [
        Series {
            label: format!("{t}: mean over the seeds"),
            points: pts(&|r| r.mean_sd().0),
            color: [40, 100, 200, 255],
            markers: true,
            line: true,
        },
        Series {
            label: "± 1 sd".into(),
            points: pts(&|r| r.mean_sd().0 + r.mean_sd().1),
            color: band,
            markers: false,
            line: true,
        },
        Series {
            label: String::new(),
            points: pts(&|r| r.mean_sd().0 - r.mean_sd().1),
            color: band,
            markers: false,
            line: true,
        },
        Series {
            label: format!("target {t}"),
            points: vec![(x0, t.value), (x1, t.value)],
            color: [214, 69, 50, 255],
            markers: false,
            line: true,
        },
    ];
    line_chart(
        path,
        &format!(
            "{} · {}: fleet size against {t}",
            sizing.source, sizing.file.scheme
        ),
        "UAVs",
        &t.describe(),
        &series,
    )
}
