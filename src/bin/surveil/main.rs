//! The `surveil` binary: parses the command line and calls the command.
//!
//! `cli` holds the flags, `commands/` one file per command, `load` reads
//! scenarios with the flags' overrides, `sinks` opens the recording and sets
//! the pace, `live` draws the progress line and reads the keys, `output` has
//! the exit codes and the file writes.

mod cli;
mod commands;
mod live;
mod load;
mod output;
mod sinks;

use clap::Parser;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// Flags raised by SIGINT and SIGTERM: the first stops the simulation and
/// finalises the outputs; a second of either leaves at once.
fn catch_signals() -> (Arc<AtomicBool>, Arc<AtomicBool>) {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let (int, term) = (
        Arc::new(AtomicBool::new(false)),
        Arc::new(AtomicBool::new(false)),
    );
    for (sig, flag, code) in [
        (SIGINT, &int, output::EXIT_INTERRUPTED),
        (SIGTERM, &term, output::EXIT_TERMINATED),
    ] {
        // Registered first, so that it sees the flag before this signal sets it.
        let exit = signal_hook::flag::register_conditional_shutdown(sig, code, Arc::clone(&int))
            .and_then(|_| {
                signal_hook::flag::register_conditional_shutdown(sig, code, Arc::clone(&term))
            })
            .and_then(|_| signal_hook::flag::register(sig, Arc::clone(flag)));
        if let Err(e) = exit {
            eprintln!(
                "warning: cannot catch signal {sig} ({e}); an interrupted run will lose its outputs"
            );
        }
    }
    (int, term)
}

fn main() {
    let cli = cli::Cli::parse();
    let (int, term) = catch_signals();
    let stop = output::Stop { int, term };
    use cli::Command;
    use commands::*;
    let code = match cli.command {
        Command::Run(args) => run::run(&args, &stop),
        Command::Replay(args) => run::replay(&args, &stop),
        Command::View(args) => view::view(&args, &stop),
        Command::Sweep(args) => sweep::sweep(&args, &stop),
        Command::Bench(args) => bench::bench(&args, &stop),
        Command::Compare(args) => compare::compare(&args, &stop),
        Command::Reproduce(args) => reproduce::reproduce(&args, &stop),
        Command::Size(args) => size::size(&args, &stop),
        Command::Sensitivity(args) => sensitivity::sensitivity(&args, &stop),
        Command::Calibrate(args) => calibrate::calibrate(&args, &stop),
        Command::Merge(args) => merge::merge(&args),
        Command::Summarize(args) => summarize::summarize(&args),
        Command::Leaderboard(args) => leaderboard::leaderboard(&args, &stop),
        Command::Envelope(args) => envelope::envelope(&args, &stop),
        Command::Scenarios { dump } => scenarios::scenarios(dump.as_deref()),
        Command::Validate { files } => validate::validate(&files),
    };
    match code {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            eprintln!("error: {e:#}{}", output::hint(&e));
            std::process::exit(1);
        }
    }
}
