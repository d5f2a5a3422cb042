//! Sweeps from Python: a grid (the sweep file's keys) flown on threads with
//! the GIL released, one dict of metrics per run in grid order.

use crate::errors::ScenarioError;
use crate::scenario::{read, read_profile};
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;
use surveil_core::batch::sweep::{self, Grid};
use surveil_core::scenario::builtin;

/// Flies the grid given as JSON (the sweep file's keys) on `threads` threads
/// (0: one per core); returns the JSON lines, in grid order.
#[pyfunction]
#[pyo3(signature = (grid_json, threads = 0))]
pub(crate) fn sweep_json(py: Python<'_>, grid_json: &str, threads: usize) -> PyResult<Vec<String>> {
    let err = |m: String| ScenarioError::new_err(m);
    let grid: Grid = serde_json::from_str(grid_json).map_err(|e| err(format!("grid: {e}")))?;
    if grid.count() > sweep::MAX_RUNS {
        return Err(err(format!(
            "the grid holds {} runs, more than the limit of {}",
            grid.count(),
            sweep::MAX_RUNS
        )));
    }
    let profile = grid.params.as_deref().map(read_profile).transpose()?;
    let runs = grid.expand(
        |name| -> PyResult<_> {
            let file = read(name)?.file;
            match &profile {
                Some(p) => p.apply(&file).map_err(|e| err(e.to_string())),
                None => Ok(file),
            }
        },
        builtin::DEFAULT,
    )?;
    let runs = sweep::check_all(&runs).map_err(|e| err(e.to_string()))?;
    let threads = if threads == 0 {
        std::thread::available_parallelism().map_or(1, usize::from)
    } else {
        threads
    };
    // The runs fly on their own threads; this one, between naps without
    // the GIL, lets Python see Ctrl-C, which stops the sweep (no new run
    // starts, the runs in flight end) and is raised here.
    let stop = AtomicBool::new(false);
    let done = AtomicBool::new(false);
    let mut lines = Vec::with_capacity(runs.len());
    let mut interrupted = None;
    std::thread::scope(|s| {
        s.spawn(|| {
            let mut on_line = |l: &sweep::SweepLine| {
                lines.push(serde_json::to_string(l).unwrap_or_default());
            };
            sweep::fly(
                &runs,
                threads,
                &|| stop.load(Ordering::SeqCst),
                &mut on_line,
            );
            done.store(true, Ordering::SeqCst);
        });
        while !done.load(Ordering::SeqCst) {
            py.detach(|| std::thread::sleep(Duration::from_millis(50)));
            if let Err(e) = py.check_signals() {
                stop.store(true, Ordering::SeqCst);
                interrupted = Some(e);
            }
        }
    });
    match interrupted {
        Some(e) => Err(e),
        None => Ok(lines),
    }
}
