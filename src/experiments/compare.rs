//! `surveil compare`: the schemes flown side by side on one scenario and seed,
//! in parallel, into one recording. Each scheme sits under its own root
//! (`to-and-fro/world/...`); the blueprint puts one 2D view per scheme in a
//! grid, overlays their coverage and sensed-area plots, and shows the summary
//! table as a text panel (`summary`).

use crate::session::RunError;
use crate::viz::blueprint::{self, Node};
use crate::viz::colors;
use crate::viz::layout::{Paths, SIM_TIME, window, world_view};
use crate::viz::{Logger, VizError, VizOptions};
use rerun::RecordingStream;
use surveil_core::driver::{Cadence, Control, Drive, NoFrames, Pace, drive};
use surveil_core::metrics::Summary;
use surveil_core::named::Named;
use surveil_core::scenario::Scenario;
use surveil_core::sim::Simulation;
use surveil_core::swarm::schedule::Scheme;

/// The schemes compared by default: the article's three, the baseline, and
/// age-seeking (beyond the article, docs/MODEL.md §4b).
pub const DEFAULT_SCHEMES: [Scheme; 5] = [
    Scheme::ToAndFro,
    Scheme::Quarter,
    Scheme::Composite,
    Scheme::CellBased,
    Scheme::AgeSeeking,
];

/// The blueprint: a grid of the schemes' 2D views on the left; the overlaid
/// coverage and sensed-area plots and the summary on the right (scrolling
/// with the newest data when `live`).
pub fn blueprint(sc: &Scenario, schemes: &[Scheme], live: bool) -> Node {
    let window = window(sc, live);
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
            Node::time_series("Coverage (all schemes)", series("metrics/coverage"), window),
            Node::time_series(
                "Real-time sensed area, m² (all schemes)",
                series("metrics/sensed_area_m2"),
                window,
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
         | scheme | coverage | time to 90 % | mean sensed area | mean age | mean age / bound | collisions | incursions | 90° / 180° turns per UAV |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|---:|\n",
        sc.name(),
        sc.uavs(),
        sc.duration(),
        sc.seed()
    );
    for r in rows {
        let mean = |v: &[u32]| v.iter().map(|&x| f64::from(x)).sum::<f64>() / v.len().max(1) as f64;
        s += &format!(
            "| {} | {:.1} % | {} | {:.0} m² | {:.0} s | {} | {} | {} | {:.1} / {:.1} |\n",
            r.run.scheme,
            100.0 * r.cover.coverage_final,
            r.cover
                .time_to_90_s
                .map_or("never".into(), |t| format!("{t:.0} s")),
            r.cover.sensed_area_mean_m2,
            r.cover.age_mean_time_avg_s,
            r.cover.age_vs_bound.map_or("—".into(), |x| format!(
                "{x:.2}× of {:.0} s",
                r.cover.age_bound_s
            )),
            r.safety.collisions,
            r.safety.incursions,
            mean(&r.turns.turns_90_per_uav),
            mean(&r.turns.turns_180_per_uav),
        );
    }
    s
}

/// How `compare` flies.
pub struct CompareOptions<'a> {
    /// What is drawn (log cadence, live or not).
    pub viz: VizOptions,
    /// Simulated seconds per wall second, the same for every scheme.
    pub pace: Pace,
    /// Pause, pace and quit from a terminal (all schemes at once).
    pub control: Option<&'a Control>,
}

/// Flies every scheme of `schemes` on `sc` at once (one thread each, each
/// through the [`driver`](surveil_core::driver) as `run` is), logging each under its
/// own root into `rec` if given; `stop()` ends them early. Returns the
/// summaries in the order of `schemes`.
pub fn compare(
    sc: &Scenario,
    schemes: &[Scheme],
    rec: Option<&RecordingStream>,
    opts: &CompareOptions,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<Vec<Summary>, RunError> {
    let viz = opts.viz;
    let flown = schemes
        .iter()
        .map(|&scheme| sc.with_scheme(scheme))
        .collect::<Result<Vec<_>, _>>()?;
    if let Some(rec) = rec {
        blueprint::send(rec, &blueprint(sc, schemes, viz.live), SIM_TIME)
            .map_err(VizError::from)?;
    }
    let results: Vec<Result<Summary, RunError>> = std::thread::scope(|s| {
        let handles: Vec<_> = schemes
            .iter()
            .zip(&flown)
            .map(|(&scheme, sc)| {
                s.spawn(move || -> Result<Summary, RunError> {
                    let mut sim = Simulation::new(sc);
                    let mut how = Drive {
                        cadence: None,
                        pace: opts.pace,
                        stop,
                        control: opts.control,
                        progress: None,
                        steer: None,
                        clock: surveil_core::Clock::real(),
                    };
                    let busy = match rec {
                        Some(rec) => {
                            let mut logger = Logger::new(rec.clone(), scheme.name(), sc, viz)?;
                            logger.style_series(scheme.name(), colors::scheme(scheme))?;
                            how.cadence =
                                Some(Cadence::new(sc.dt(), viz.log_every, viz.heatmap_every));
                            drive(&mut sim, &mut how, &mut logger)?.busy_s
                        }
                        None => {
                            let Ok(done) = drive(&mut sim, &mut how, &mut NoFrames);
                            done.busy_s
                        }
                    };
                    Ok(sim.summary().with_wall_time(busy))
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or(Err(RunError::SimPanicked)))
            .collect()
    });
    let rows = results.into_iter().collect::<Result<Vec<_>, _>>()?;
    if let Some(rec) = rec {
        rec.log_static(
            "summary",
            &rerun::TextDocument::from_markdown(summary_table(sc, &rows)),
        )
        .map_err(VizError::from)?;
    }
    Ok(rows)
}
