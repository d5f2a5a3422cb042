//! `surveil sensitivity`'s outputs: the screening as Markdown and CSV
//! tables, the design's points, and a μ*–σ chart per metric.

use super::plots::{Labelled, scatter};
use super::table::Table;
use crate::batch::morris::Effects;
use crate::batch::sensitivity::Study;
use std::path::Path;

/// The design's points: index, trajectory, and each parameter's unit
/// coordinate and value (CSV).
pub fn design_csv(study: &Study) -> String {
    let mut header = vec!["point".to_string(), "trajectory".to_string()];
    for f in &study.design.factors {
        header.push(format!("{}_unit", f.key));
        header.push(f.key.clone());
    }
    let mut t = Table::new(&header.iter().map(String::as_str).collect::<Vec<_>>());
    let per = study.design.trajectory_len();
    for (k, x) in study.points.iter().enumerate() {
        let mut row = vec![k.to_string(), (k / per).to_string()];
        for (f, &u) in study.design.factors.iter().zip(x) {
            row.push(u.to_string());
            row.push(match f.value(u) {
                crate::batch::morris::Value::Real(v) => v.to_string(),
                crate::batch::morris::Value::Integer(v) => v.to_string(),
                crate::batch::morris::Value::Choice(v) => v,
            });
        }
        t.row(row);
    }
    t.csv()
}

/// Each point's metrics (CSV): what the screening is computed from.
pub fn outputs_csv(study: &Study, values: &[Vec<f64>]) -> String {
    let mut header = vec!["point".to_string()];
    header.extend(study.file.metrics.iter().map(|m| m.name.clone()));
    let mut t = Table::new(&header.iter().map(String::as_str).collect::<Vec<_>>());
    for k in 0..study.points.len() {
        let mut row = vec![k.to_string()];
        row.extend(values.iter().map(|v| v[k].to_string()));
        t.row(row);
    }
    t.csv()
}

/// One table of every metric's screening, most influential first within a
/// metric; numbers to 4 decimals, or in full (`exact`, for scripts).
fn table(results: &[(String, Vec<Effects>)], exact: bool) -> Table {
    let num = |v: f64| {
        if exact {
            v.to_string()
        } else {
            format!("{v:.4}")
        }
    };
    let mut t = Table::new(&[
        "metric",
        "parameter",
        "μ*>",
        "μ* 95 % interval>",
        "μ>",
        "σ>",
    ]);
    for (metric, effects) in results {
        let mut sorted: Vec<&Effects> = effects.iter().collect();
        sorted.sort_by(|a, b| b.mu_star.total_cmp(&a.mu_star));
        for e in sorted {
            t.row([
                metric.clone(),
                e.key.clone(),
                num(e.mu_star),
                format!("{} – {}", num(e.mu_star_ci.0), num(e.mu_star_ci.1)),
                num(e.mu),
                num(e.sigma),
            ]);
        }
    }
    t
}

/// The screening as Markdown, with what it measures.
pub fn markdown(study: &Study, results: &[(String, Vec<Effects>)]) -> String {
    let d = &study.design;
    format!(
        "# Sensitivity\n\nMorris screening of {} parameters: {} trajectories on a grid of {} \
         levels (Δ = {:.3} of each range), {} points, each flying the grid's {} runs (the same \
         seeds at every point). μ* is the mean |elementary effect| in the metric's units per \
         whole range of the parameter, μ its mean (its sign), σ its deviation (interaction or \
         bending); the interval is a bootstrap of μ* ({} draws).\n\n{}",
        d.factors.len(),
        d.trajectories,
        d.levels,
        d.delta(),
        study.points.len(),
        study.per_point(),
        study.file.bootstrap,
        table(results, false).markdown()
    )
}

/// The screening as CSV.
pub fn csv(results: &[(String, Vec<Effects>)]) -> String {
    table(results, true).csv()
}

/// A μ*–σ chart per metric into `dir`, `<metric>.png`.
pub fn plots(dir: &Path, results: &[(String, Vec<Effects>)]) -> Result<(), String> {
    for (metric, effects) in results {
        let points: Vec<Labelled> = effects
            .iter()
            .map(|e| Labelled {
                label: e.key.clone(),
                x: e.mu_star,
                y: e.sigma,
            })
            .collect();
        let name: String = metric
            .chars()
            .map(|c| {
                if c.is_alphanumeric() || c == '-' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        scatter(
            &dir.join(format!("{name}.png")),
            &format!("Morris screening: {metric}"),
            "μ* (mean |elementary effect|)",
            "σ (deviation of the effects)",
            &points,
        )?;
    }
    Ok(())
}
