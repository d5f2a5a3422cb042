//! The recording a command writes or streams, from its sink flags, and the
//! progress line on standard error.

use crate::cli::SinkArgs;
use crate::output::check_writable;
use anyhow::Result;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::path::PathBuf;
use std::time::{Duration, Instant};
use surveil::driver::Progress;
use surveil::viz::stream::{self, Sinks, Stream};

/// The recording of a command.
pub struct Recording {
    /// The open stream (none with `--no-viz`).
    pub stream: Option<Stream>,
    sinks: Sinks,
    defaulted: bool,
}

impl Recording {
    /// Opens the sinks `args` ask for, or `default_file` when none is given
    /// (not with `--no-viz`), after checking that it and every path of
    /// `outputs` can be written.
    pub fn open(
        args: &SinkArgs,
        app: &'static str,
        default_file: &str,
        outputs: &[&Option<PathBuf>],
    ) -> Result<Self> {
        let mut sinks = Sinks {
            save: args.save.clone(),
            spawn: args.spawn,
            connect: args.connect.clone(),
            web: None,
        };
        let defaulted = !args.no_viz && !sinks.any();
        if defaulted {
            sinks.save = Some(PathBuf::from(default_file));
        }
        for path in outputs.iter().copied().chain([&sinks.save]).flatten() {
            check_writable(path)?;
        }
        let stream = if args.no_viz {
            None
        } else {
            Some(stream::open(app, &sinks)?)
        };
        Ok(Self {
            stream,
            sinks,
            defaulted,
        })
    }

    /// The recording stream, if any.
    pub fn rec(&self) -> Option<rerun::RecordingStream> {
        self.stream.as_ref().map(|s| s.rec.clone())
    }

    /// Whether a viewer watches the run as it happens.
    pub fn live(&self) -> bool {
        self.sinks.live()
    }

    /// Says where the recording was written, and whether a spawned viewer went away.
    pub fn report(&self) {
        if let Some(path) = &self.sinks.save {
            eprintln!(
                "recording written to {}{}; open it with `rerun {}` (pip install rerun-sdk==0.36.3)",
                path.display(),
                if self.defaulted {
                    " (the default; --save FILE.rrd to choose, --no-viz for none)"
                } else {
                    ""
                },
                path.display()
            );
        }
        if self
            .stream
            .as_ref()
            .is_some_and(Stream::spawned_viewer_gone)
        {
            eprintln!(
                "warning: the Rerun viewer started by --spawn went away during the run; \
                 watch in a browser with --web, or write a recording with --save FILE.rrd"
            );
        }
    }
}

/// A progress bar on standard error for runs longer than 2 s (never when
/// standard error is no terminal, nor when `enabled` is false).
pub struct ProgressLine {
    bar: ProgressBar,
    started: Instant,
    shown: std::sync::atomic::AtomicBool,
    enabled: bool,
}

impl ProgressLine {
    /// A bar of `total` steps.
    pub fn new(total: u64, enabled: bool) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        if enabled {
            bar.set_style(
                ProgressStyle::with_template(
                    "{spinner} sim {msg} [{bar:30}] {percent:>3}% eta {eta}",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
            );
        }
        Self {
            bar,
            started: Instant::now(),
            shown: false.into(),
            enabled,
        }
    }

    /// Shows where the run is.
    pub fn update(&self, p: &Progress) {
        use std::sync::atomic::Ordering;
        if self.enabled
            && !self.shown.load(Ordering::Relaxed)
            && self.started.elapsed() > Duration::from_secs(2)
        {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown.store(true, Ordering::Relaxed);
        }
        self.bar.set_position(p.step);
        self.bar.set_message(format!("t = {:.0} s", p.t));
    }

    /// Clears the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
