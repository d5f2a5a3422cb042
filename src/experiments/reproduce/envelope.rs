//! REPORT.md's envelope of the claim: the grid of `surveil envelope`
//! (docs/MODEL.md §9e, §9f) flown under the fitted defaults, its
//! first-failing table and heatmap.

use super::ReproduceError;
use crate::experiments::envelope::{GRID, heatmap, read};
use crate::experiments::sweep::{self, Grid};
use std::path::Path;
use surveil_core::scenario::builtin;
use surveil_core::swarm::turbulence::Severity;

/// The grid `reproduce` flies: the built-in one, or for `--quick` its
/// corners (still air and 12 m/s, severe turbulence, perfect and the worst
/// links) for one seed of `quick_s` s.
pub(super) fn grid(quick_s: Option<f64>) -> Grid {
    let mut g: Grid = toml::from_str(GRID).unwrap_or_default();
    if let Some(d) = quick_s {
        g.wind = vec![0.0, 12.0];
        g.turbulence = vec![Severity::Severe];
        g.loss = vec![0.0, 0.5];
        g.latency = vec![0.0, 2.0];
        g.seeds.truncate(1);
        g.duration = Some(d);
    }
    g
}

/// Flies `grid` (built-in scenarios, the defaults) on `threads`, writes
/// envelope.csv and envelope.png into `dir` and returns REPORT.md's section.
pub(super) fn section(
    dir: &Path,
    grid: &Grid,
    threads: usize,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<String, ReproduceError> {
    let runs = sweep::check_all(&grid.expand(builtin::file, builtin::DEFAULT)?)?;
    let mut lines = Vec::with_capacity(runs.len());
    let mut on_line =
        |l: &sweep::SweepLine| lines.push(serde_json::to_value(l).unwrap_or_default());
    if sweep::fly(&runs, threads, stop, &mut on_line) < runs.len() {
        return Err(ReproduceError::Interrupted);
    }
    let e = read(&lines);
    let csv = dir.join("envelope.csv");
    std::fs::write(&csv, e.csv()).map_err(|x| ReproduceError::Write(csv, x))?;
    heatmap(&dir.join("envelope.png"), &e).map_err(ReproduceError::Plot)?;
    Ok(format!(
        "## The envelope of the claim (beyond the article)\n\n\
         The article claims collision-free paths for its three schemes in still air with every \
         UAV knowing every other's position. Here they fly the default scenario under the \
         fitted defaults in a west wind, Dryden turbulence (docs/MODEL.md §9e) and over lossy, \
         delayed links (§9f): `surveil envelope` flies the same grid on its own. {}\n\n\
         ![The envelope](envelope.png)\n\n",
        e.markdown()
    ))
}
