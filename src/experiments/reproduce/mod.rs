//! `surveil reproduce`: the article's experiments (docs/MODEL.md §7–8) regenerated
//! as PNG figures (plotters), one CSV per figure and `REPORT.md`, which states
//! for each claim of docs/MODEL.md §8 whether it holds in these runs.
//!
//! Composite draws random goals, so it is flown over several seeds and
//! reported as mean ± sd; the other schemes are deterministic. `--quick`
//! flies 300 s with one seed (for the tests), the full set 4800 s with five.

mod claims;
mod figures;
mod runs;

use crate::scenario::ScenarioError;
use claims::Inputs;
use figures::{Figures, write};
use runs::{coverage_runs, fly, loss_time};
use std::path::{Path, PathBuf};

/// Why a reproduction failed.
#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    /// A scenario did not validate.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A file could not be written.
    #[error("cannot write {0}: {1}")]
    Write(PathBuf, std::io::Error),
    /// A plot could not be drawn.
    #[error("plot: {0}")]
    Plot(String),
    /// Stopped by a signal.
    #[error("interrupted")]
    Interrupted,
}

/// The sizes of a reproduction.
#[derive(Debug, Clone, Copy)]
pub struct Plan {
    /// Simulated time of every run, s.
    pub duration: f64,
    /// Composite seeds.
    pub seeds: u64,
}

impl Plan {
    /// The article's runs: 4800 s, composite over five seeds.
    pub const FULL: Plan = Plan {
        duration: 4800.0,
        seeds: 5,
    };
    /// A smoke test: 300 s, one seed.
    pub const QUICK: Plan = Plan {
        duration: 300.0,
        seeds: 1,
    };
}

/// Runs the plan on `threads` threads and writes the figures, CSVs and
/// `REPORT.md` into `dir`; returns the report's text.
pub fn reproduce(
    dir: &Path,
    plan: Plan,
    threads: usize,
    stop: &(dyn Fn() -> bool + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<String, ReproduceError> {
    std::fs::create_dir_all(dir).map_err(|e| ReproduceError::Write(dir.to_path_buf(), e))?;
    let r = fly(plan, threads, stop, progress)?;
    let figs = Figures { dir, r: &r };
    let coverage = figs.coverage()?;
    let fig89_runs: Vec<_> = coverage_runs()
        .into_iter()
        .flat_map(|c| r.select(c))
        .collect();
    let inputs = Inputs {
        duration: plan.duration,
        seeds: plan.seeds,
        coverage,
        safety: (
            fig89_runs.len(),
            fig89_runs.iter().map(|o| o.summary.safety.collisions).sum(),
            fig89_runs.iter().map(|o| o.summary.safety.incursions).sum(),
        ),
        sensed: figs.sensed()?,
        t90: figs.time_to_90()?,
        fig12: figs.versus_cell_based()?,
        turns: figs.turns()?,
        robustness: figs.robustness(loss_time(plan))?,
        loss_at: loss_time(plan),
    };
    let steps: Vec<f64> = {
        let mut v: Vec<f64> = r.runs.iter().map(|(_, o)| o.summary.run.dt_s).collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    let mut report = format!(
        "# surveil reproduce: the article's experiments\n\n\
         {} runs of {} s each; composite over {} seed(s), as mean ± sd; Rc 70 m and 10 m/s unless \
         stated; time steps {} s (the time-step rule). Regenerate with `surveil reproduce{}`.\n\n",
        r.runs.len(),
        plan.duration,
        plan.seeds,
        steps
            .iter()
            .map(f64::to_string)
            .collect::<Vec<_>>()
            .join(" and "),
        if plan.seeds == 1 { " --quick" } else { "" }
    );
    report += &claims::section(&inputs);
    write(dir, "REPORT.md", &report)?;
    Ok(report)
}
