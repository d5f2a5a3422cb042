//! `surveil sensitivity`'s outputs: the screening (Morris) or the indices
//! (Sobol) as Markdown and CSV tables, the design's points, and a chart per
//! metric (μ*–σ, or S1–ST).

use super::plots::{Labelled, scatter};
use super::table::Table;
use std::path::Path;
use surveil_core::batch::morris::Effects;
use surveil_core::batch::sensitivity::{Found, Study};
use surveil_core::batch::sobol::{self, Indices};

/// The design's points: index, trajectory (Morris) or base sample (Sobol),
/// and each parameter's unit coordinate and value (CSV).
pub fn design_csv(study: &Study) -> String {
    let group = if study.design.is_some() {
        "trajectory"
    } else {
        "sample"
    };
    let mut header = vec!["point".to_string(), group.to_string()];
    for f in &study.factors {
        header.push(format!("{}_unit", f.key));
        header.push(f.key.clone());
    }
    let mut t = Table::new(&header.iter().map(String::as_str).collect::<Vec<_>>());
    let per = match &study.design {
        Some(d) => d.trajectory_len(),
        None => sobol::block_len(study.factors.len()),
    };
    for (k, x) in study.points.iter().enumerate() {
        let mut row = vec![k.to_string(), (k / per).to_string()];
        for (f, &u) in study.factors.iter().zip(x) {
            row.push(u.to_string());
            row.push(match f.value(u) {
                surveil_core::batch::morris::Value::Real(v) => v.to_string(),
                surveil_core::batch::morris::Value::Integer(v) => v.to_string(),
                surveil_core::batch::morris::Value::Choice(v) => v,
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

/// A number to 4 decimals, or in full (`exact`, for scripts).
fn number(v: f64, exact: bool) -> String {
    if exact {
        v.to_string()
    } else {
        format!("{v:.4}")
    }
}

/// One table of every metric's screening, most influential first within a
/// metric; numbers to 4 decimals, or in full (`exact`, for scripts).
fn morris_table(results: &[(String, &[Effects])], exact: bool) -> Table {
    let num = |v: f64| number(v, exact);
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

/// One table of every metric's Sobol indices, the largest total index first
/// within a metric. The CSV form (`exact`) has the intervals' half-widths in
/// SALib's names (`S1_conf`, `ST_conf`); the Markdown form writes `± half`.
fn sobol_table(results: &[(String, &[Indices])], exact: bool) -> Table {
    let num = |v: f64| number(v, exact);
    let mut t = if exact {
        Table::new(&["metric", "parameter", "S1", "S1_conf", "ST", "ST_conf"])
    } else {
        Table::new(&["metric", "parameter", "S1>", "± 95 %>", "ST>", "± 95 %>"])
    };
    for (metric, indices) in results {
        let mut sorted: Vec<&Indices> = indices.iter().collect();
        sorted.sort_by(|a, b| b.st.total_cmp(&a.st));
        for i in sorted {
            t.row([
                metric.clone(),
                i.key.clone(),
                num(i.s1),
                num(i.s1_conf),
                num(i.st),
                num(i.st_conf),
            ]);
        }
    }
    t
}

/// The Morris results, if the study's are.
fn morris_of(results: &[(String, Found)]) -> Vec<(String, &[Effects])> {
    results
        .iter()
        .filter_map(|(m, f)| match f {
            Found::Morris(e) => Some((m.clone(), e.as_slice())),
            Found::Sobol(..) => None,
        })
        .collect()
}

/// The Sobol results, if the study's are.
fn sobol_of(results: &[(String, Found)]) -> Vec<(String, &[Indices])> {
    results
        .iter()
        .filter_map(|(m, f)| match f {
            Found::Sobol(i, _) => Some((m.clone(), i.as_slice())),
            Found::Morris(_) => None,
        })
        .collect()
}

/// The study's results as Markdown, with what they measure.
pub fn markdown(study: &Study, results: &[(String, Found)]) -> String {
    match &study.design {
        Some(d) => format!(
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
            morris_table(&morris_of(results), false).markdown()
        ),
        None => {
            let dropped: Vec<String> = results
                .iter()
                .filter_map(|(m, f)| match f {
                    Found::Sobol(_, n) if *n > 0 => Some(format!("{m}: {n}")),
                    _ => None,
                })
                .collect();
            let dropped = if dropped.is_empty() {
                String::new()
            } else {
                format!(
                    " Base samples left out for an output that is not finite (a metric that \
                     never happened): {}.",
                    dropped.join(", ")
                )
            };
            format!(
                "# Sensitivity\n\nSobol indices of {} parameters from Saltelli's sampling: N = {} \
                 base samples, {} points, each flying the grid's {} runs (the same seeds at every \
                 point). S1 is the share of the metric's variance that the parameter explains \
                 alone over its whole range, ST its share with every interaction it takes part in \
                 (ST − S1: interactions); ± is the half-width of a 95 % bootstrap interval ({} \
                 draws). The estimators are SALib's (`sobol.analyze`, no second order).{}\n\n{}",
                study.factors.len(),
                study.file.samples,
                study.points.len(),
                study.per_point(),
                study.file.bootstrap,
                dropped,
                sobol_table(&sobol_of(results), false).markdown()
            )
        }
    }
}

/// The study's results as CSV.
pub fn csv(results: &[(String, Found)]) -> String {
    let sobol = sobol_of(results);
    if sobol.is_empty() {
        morris_table(&morris_of(results), true).csv()
    } else {
        sobol_table(&sobol, true).csv()
    }
}

/// A chart per metric into `dir`, `<metric>.png`: μ*–σ (Morris) or S1–ST (Sobol).
pub fn plots(dir: &Path, results: &[(String, Found)]) -> Result<(), String> {
    for (metric, found) in results {
        let (points, title, x, y): (Vec<Labelled>, _, _, _) = match found {
            Found::Morris(effects) => (
                effects
                    .iter()
                    .map(|e| Labelled {
                        label: e.key.clone(),
                        x: e.mu_star,
                        y: e.sigma,
                    })
                    .collect(),
                format!("Morris screening: {metric}"),
                "μ* (mean |elementary effect|)",
                "σ (deviation of the effects)",
            ),
            Found::Sobol(indices, _) => (
                indices
                    .iter()
                    .filter(|i| i.s1.is_finite() && i.st.is_finite())
                    .map(|i| Labelled {
                        label: i.key.clone(),
                        x: i.s1,
                        y: i.st,
                    })
                    .collect(),
                format!("Sobol indices: {metric}"),
                "S1 (first order: alone)",
                "ST (total: with interactions)",
            ),
        };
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
        scatter(&dir.join(format!("{name}.png")), &title, x, y, &points)?;
    }
    Ok(())
}
