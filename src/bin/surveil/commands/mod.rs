//! The commands, one file each; each returns the process's exit code.

pub mod bench;
pub mod calibrate;
pub mod compare;
pub mod envelope;
pub mod leaderboard;
pub mod merge;
pub mod mission;
pub mod reproduce;
pub mod run;
pub mod scenarios;
pub mod sensitivity;
pub mod size;
pub mod summarize;
pub mod sweep;
pub mod validate;
pub mod view;

use surveil_core::sim::exec::{self as pool, MAX_THREADS};

/// The thread count a `--threads` value asks for (0: one per core), with a
/// note on standard error when it is clamped.
pub fn threads(requested: usize) -> usize {
    let (n, clamped) = pool::resolve(requested);
    if clamped {
        eprintln!(
            "note: --threads {requested} is more than {MAX_THREADS}: using {n} ({} cores here)",
            pool::available()
        );
    }
    n
}
