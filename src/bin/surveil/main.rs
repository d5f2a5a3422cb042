//! The `surveil` binary: parses the command line and calls into the library.

mod cli;
mod commands;
mod experiment_commands;
mod output;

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
        (SIGINT, &int, commands::EXIT_INTERRUPTED),
        (SIGTERM, &term, commands::EXIT_TERMINATED),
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
    let stop = commands::Stop {
        int: &int,
        term: &term,
    };
    let code = match cli.command {
        cli::Command::Run(args) => commands::run(&args, &stop),
        cli::Command::Sweep(args) => commands::sweep(&args, &stop),
        cli::Command::Bench(args) => experiment_commands::bench(&args, &stop),
        cli::Command::Compare(args) => experiment_commands::compare(&args, &stop),
        cli::Command::Reproduce(args) => experiment_commands::reproduce(&args, &stop),
        cli::Command::Scenarios { dump } => commands::scenarios(dump.as_deref()),
        cli::Command::Validate { files } => commands::validate(&files),
    };
    match code {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::exit(1);
        }
    }
}
