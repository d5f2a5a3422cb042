//! The binary's plumbing: exit codes, the stop flags of the signals, lines
//! on standard output that survive a closed pipe, and files written
//! atomically after an early check that they can be written.

use anyhow::{Context, Result};
use std::fs;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Exit code of a run stopped by Ctrl-C (SIGINT) or `q`.
pub const EXIT_INTERRUPTED: i32 = 130;
/// Exit code of a run stopped by SIGTERM.
pub const EXIT_TERMINATED: i32 = 143;
/// Exit code when the reader of standard output has gone away (128 + SIGPIPE).
pub const EXIT_BROKEN_PIPE: i32 = 141;

/// The stop flags of the two signals.
#[derive(Clone)]
pub struct Stop {
    /// Set by SIGINT (and by `q` or Ctrl-C in a terminal in raw mode).
    pub int: Arc<AtomicBool>,
    /// Set by SIGTERM.
    pub term: Arc<AtomicBool>,
}

impl Stop {
    /// Whether either signal arrived.
    pub fn any(&self) -> bool {
        self.int.load(Ordering::SeqCst) || self.term.load(Ordering::SeqCst)
    }
    /// The exit code for the signal that arrived.
    pub fn code(&self) -> i32 {
        if self.term.load(Ordering::SeqCst) {
            EXIT_TERMINATED
        } else {
            EXIT_INTERRUPTED
        }
    }
}

/// Writes one line to standard output. When the reader has gone away
/// (`surveil sweep | head`), leaves quietly instead of panicking as `println!`
/// would. (SIGPIPE stays ignored, as Rust sets it, so that a viewer's closed
/// socket is an error to handle, not a signal that kills the run.)
pub fn say_line(args: std::fmt::Arguments) {
    use std::io::Write;
    if let Err(e) = writeln!(std::io::stdout().lock(), "{args}")
        && e.kind() == std::io::ErrorKind::BrokenPipe
    {
        std::process::exit(EXIT_BROKEN_PIPE);
    }
}

/// `println!` through [`say_line`].
macro_rules! say {
    ($($t:tt)*) => {
        $crate::output::say_line(format_args!($($t)*))
    };
}
pub(crate) use say;

/// `n what`, with an `s` unless `n` is 1.
pub fn plural(n: usize, what: &str) -> String {
    if n == 1 {
        format!("1 {what}")
    } else {
        format!("{n} {what}s")
    }
}

/// A positive, finite number of seconds from a flag.
pub fn positive(flag: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        anyhow::bail!("{flag} must be a positive number of seconds, got {v}")
    }
}

fn temp_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp-{}", std::process::id()))
}

/// Fails early, before any simulation, if `path` cannot be written.
pub fn check_writable(path: &Path) -> Result<()> {
    let tmp = temp_path(path);
    fs::write(&tmp, b"").with_context(|| format!("cannot write {}", path.display()))?;
    fs::remove_file(&tmp).ok();
    if path.is_dir() {
        anyhow::bail!("cannot write {}: it is a directory", path.display());
    }
    Ok(())
}

/// Writes `text` to `path` through a temporary file and a rename, so a crash
/// never leaves a half-written file under the real name.
pub fn write_atomic(path: &Path, text: &str) -> Result<()> {
    let tmp = temp_path(path);
    fs::write(&tmp, text).with_context(|| format!("cannot write {}", path.display()))?;
    fs::rename(&tmp, path).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// What the user can do about an error, in the command line's words (the
/// library's errors name no flag): empty when there is nothing to add.
pub fn hint(e: &anyhow::Error) -> String {
    use surveil::viz::stream::{StreamError, WebPort};
    const NO_VIEWER: &str = "watch in a browser with --web (the viewer is built into surveil), \
         or write a recording with --save FILE.rrd";
    let Some(e) = e.chain().find_map(|c| c.downcast_ref::<StreamError>()) else {
        return String::new();
    };
    match e {
        StreamError::Connect { .. } => "; start one with `rerun` (pip install rerun-sdk==0.36.3), \
             or use --web or --save FILE.rrd"
            .into(),
        StreamError::Spawn(_) => format!(
            "\ninstall it with `pip install rerun-sdk==0.36.3` \
             (or `cargo install rerun-cli@0.36.3 --locked`), or {NO_VIEWER}"
        ),
        StreamError::SpawnDied(_) => format!("; {NO_VIEWER}"),
        StreamError::Web {
            port: Some(WebPort::Page),
            ..
        } => " (choose another with --web-port)".into(),
        StreamError::Web {
            port: Some(WebPort::Stream),
            ..
        } => " (choose another with --web-grpc-port)".into(),
        _ => String::new(),
    }
}

/// A progress bar over `runs` runs, labelled `what`; hidden when `quiet`.
pub fn runs_bar(what: &str, runs: usize, quiet: bool) -> indicatif::ProgressBar {
    let pb = indicatif::ProgressBar::new(runs as u64);
    if quiet {
        pb.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    } else {
        pb.set_style(
            indicatif::ProgressStyle::with_template(&format!(
                "{what} [{{bar:30}}] {{pos}}/{{len}} runs, eta {{eta}}"
            ))
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
            .progress_chars("=> "),
        );
    }
    pb
}
