//! The `surveil` binary: parses the command line and calls into the library.

mod cli;
mod commands;
mod output;

use clap::Parser;
use std::sync::atomic::{AtomicBool, Ordering};

static STOP: AtomicBool = AtomicBool::new(false);

fn main() {
    let cli = cli::Cli::parse();
    // First Ctrl-C: stop the simulation, finalise the outputs. Second: leave at once.
    let handler = ctrlc::set_handler(|| {
        if STOP.swap(true, Ordering::SeqCst) {
            std::process::exit(commands::EXIT_INTERRUPTED);
        }
    });
    if let Err(e) = handler {
        eprintln!("warning: cannot catch Ctrl-C ({e}); an interrupted run will lose its outputs");
    }
    let code = match cli.command {
        cli::Command::Run(args) => commands::run(&args, &STOP),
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
