//! `surveil compare`: the schemes flown side by side on one scenario and seed,
//! in parallel, into one recording. Each scheme sits under its own root
//! (`to-and-fro/world/...`); the blueprint puts one 2D view per scheme in a
//! grid, overlays their coverage and sensed-area plots, and shows the summary
//! table as a text panel (`summary`).

use crate::metrics::Summary;
use crate::scenario::{Scenario, Scheme};
use crate::sim::Simulation;
use crate::viz::blueprint::{self, Node};
use crate::viz::layout::{Paths, SIM_TIME, world_view};
use crate::viz::{Logger, VizError, VizOptions};
use rerun::RecordingStream;
use std::time::Instant;

/// The schemes compared by default: the article's three and the baseline.
pub const DEFAULT_SCHEMES: [Scheme; 4] = [
    Scheme::ToAndFro,
    Scheme::Quarter,
    Scheme::Composite,
    Scheme::CellBased,
];

/// Series colour of each scheme in the overlay plots.
pub fn color(s: Scheme) -> [u8; 4] {
    match s {
        Scheme::Fixed => [160, 160, 160, 255],
        Scheme::ToAndFro => [230, 85, 60, 255],
        Scheme::Quarter => [70, 160, 240, 255],
        Scheme::Composite => [90, 210, 110, 255],
        Scheme::CellBased => [220, 170, 40, 255],
    }
}

/// `sc` with `scheme`, named for the comparison.
pub fn with_scheme(sc: &Scenario, scheme: Scheme) -> Scenario {
    let mut s = sc.clone();
    s.scheme = scheme;
    s
}

/// The blueprint: a grid of the schemes' 2D views on the left; the overlaid
/// coverage and sensed-area plots and the summary on the right.
pub fn blueprint(sc: &Scenario, schemes: &[Scheme]) -> Node {
    let views = schemes
        .iter()
        .map(|s| world_view(s.name(), &Paths::new(s.name()), sc))
        .collect();
    let columns = (schemes.len() as f64).sqrt().ceil() as u32;
    let series = |path: &str| {
        schemes
            .iter()
            .map(|s| format!("{}/{path}", s.name()))
            .collect()
    };
    let right = Node::vertical(
        vec![
            Node::time_series(
                "Coverage (all schemes)",
                series("metrics/coverage"),
                sc.duration,
            ),
            Node::time_series(
                "Real-time sensed area, m² (all schemes)",
                series("metrics/sensed_area_m2"),
                sc.duration,
            ),
            Node::text_document("Summary", vec!["summary".into()]),
        ],
        vec![1.0, 1.0, 1.2],
    );
    Node::horizontal(
        vec![Node::grid(views, columns.max(1)), right],
        vec![2.2, 1.0],
    )
}

/// The summary table in Markdown.
pub fn summary_table(sc: &Scenario, rows: &[Summary]) -> String {
    let mut s = format!(
        "# {} · {} UAVs · {:.0} s · seed {}\n\n\
         | scheme | coverage | time to 90 % | mean sensed area | mean age | collisions | incursions | 90° / 180° turns per UAV |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|\n",
        sc.name, sc.uavs, sc.duration, sc.seed
    );
    for r in rows {
        let mean = |v: &[u32]| v.iter().map(|&x| f64::from(x)).sum::<f64>() / v.len().max(1) as f64;
        s += &format!(
            "| {} | {:.1} % | {} | {:.0} m² | {:.0} s | {} | {} | {:.1} / {:.1} |\n",
            r.scheme,
            100.0 * r.coverage_final,
            r.time_to_90_s
                .map_or("never".into(), |t| format!("{t:.0} s")),
            r.sensed_area_mean_m2,
            r.age_mean_time_avg_s,
            r.collisions,
            r.incursions,
            mean(&r.turns_90_per_uav),
            mean(&r.turns_180_per_uav),
        );
    }
    s
}

/// Flies every scheme of `schemes` on `sc` at once (one thread each), logging
/// each under its own root into `rec` if given; `stop()` ends them early.
/// Returns the summaries in the order of `schemes`.
pub fn compare(
    sc: &Scenario,
    schemes: &[Scheme],
    rec: Option<&RecordingStream>,
    viz: VizOptions,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<Vec<Summary>, VizError> {
    if let Some(rec) = rec {
        blueprint::send(rec, &blueprint(sc, schemes), SIM_TIME)?;
    }
    let frame_steps = ((viz.log_every / sc.dt).round() as u64).max(1);
    let grid_frames = ((viz.heatmap_every / viz.log_every).round() as u64).max(1);
    let results: Vec<Result<Summary, VizError>> = std::thread::scope(|s| {
        let handles: Vec<_> = schemes
            .iter()
            .map(|&scheme| {
                s.spawn(move || -> Result<Summary, VizError> {
                    let started = Instant::now();
                    let sc = with_scheme(sc, scheme);
                    let mut sim = Simulation::new(&sc);
                    let mut logger = match rec {
                        Some(rec) => {
                            let l = Logger::new(rec.clone(), scheme.name(), &sc, viz)?;
                            l.style_series(scheme.name(), color(scheme))?;
                            Some(l)
                        }
                        None => None,
                    };
                    let mut frames = 0u64;
                    let mut log = |sim: &mut Simulation, last: bool| -> Result<(), VizError> {
                        if let Some(l) = &mut logger {
                            let frame = sim.frame(last || frames.is_multiple_of(grid_frames));
                            frames += 1;
                            l.log_frame(&frame)?;
                            if last {
                                l.finish(&frame)?;
                            }
                        }
                        Ok(())
                    };
                    log(&mut sim, false)?;
                    while !sim.finished() && !stop() {
                        sim.step();
                        if sim.step_count().is_multiple_of(frame_steps) && !sim.finished() {
                            log(&mut sim, false)?;
                        }
                    }
                    log(&mut sim, true)?;
                    Ok(sim.summary(started.elapsed().as_secs_f64()))
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|_| Err(VizError::Panicked)))
            .collect()
    });
    let rows = results.into_iter().collect::<Result<Vec<_>, _>>()?;
    if let Some(rec) = rec {
        rec.log_static(
            "summary",
            &rerun::TextDocument::from_markdown(summary_table(sc, &rows)),
        )?;
    }
    Ok(rows)
}
