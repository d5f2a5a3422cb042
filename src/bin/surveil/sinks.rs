//! The recording a command writes or streams, from its sink flags; the pace
//! it plays at; and, for `--web`, the page kept up after the run.

use crate::cli::{PaceArgs, SinkArgs};
use crate::output::{Stop, check_writable};
use anyhow::Result;
use std::path::PathBuf;
use std::time::Duration;
use surveil::viz::stream::{self, Sinks, Stream, WebOptions};
use surveil_core::driver::Pace;

/// The pace a live viewer gets by default: the default scenario's 4800 s in
/// about 2 min 40 s.
pub const LIVE_PACE: f64 = 30.0;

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
            web: args.web.then(|| WebOptions {
                bind: args.web_bind.clone(),
                port: args.web_port,
                grpc_port: args.web_grpc_port,
            }),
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
        if let Some(url) = stream.as_ref().and_then(|s| s.web_url.as_ref()) {
            eprintln!("watch the run in a browser: {url}");
        }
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

    /// The pace: the flag's, else [`LIVE_PACE`] for a live viewer, else max.
    pub fn pace(&self, args: &PaceArgs) -> Pace {
        args.pace.unwrap_or(if self.live() {
            Pace::Rate(LIVE_PACE)
        } else {
            Pace::Max
        })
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

    /// With `--web`, after a run that ended by itself: keeps the page up
    /// (it holds the whole run) until Ctrl-C or SIGTERM, then gives their exit
    /// code (130, 143); otherwise `code`.
    pub fn serve_until_stopped(&self, stop: &Stop, code: i32) -> i32 {
        let Some(url) = self.stream.as_ref().and_then(|s| s.web_url.as_ref()) else {
            return code;
        };
        if stop.any() {
            return code;
        }
        eprintln!("the run is over; the page keeps it at {url} until Ctrl-C");
        while !stop.any() {
            std::thread::sleep(Duration::from_millis(100));
        }
        stop.code()
    }
}
