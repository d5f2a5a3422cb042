//! The threaded edge of a run: the simulation on its own thread, frames through
//! a bounded crossbeam channel to the logging thread (a slow sink slows the
//! simulation; memory stays bounded), a progress bar, and a stop flag for Ctrl-C.

use crate::metrics::{Summary, TimeSample};
use crate::scenario::Scenario;
use crate::sim::{Frame, Simulation};
use crate::threads::Threads;
use crate::viz::{Logger, VizError, VizOptions, layout};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rerun::RecordingStream;
use std::net::{TcpStream, ToSocketAddrs};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Rerun's default gRPC address, as `--connect` without a URL uses it.
pub const DEFAULT_CONNECT_URL: &str = "rerun+http://127.0.0.1:9876/proxy";
/// How long `--connect` waits for a viewer to answer.
pub const CONNECT_TIMEOUT: Duration = Duration::from_secs(5);
/// How long the end of a run waits for a streaming viewer to take what is buffered.
const FLUSH_TIMEOUT: Duration = Duration::from_secs(10);
/// Frames in flight between the simulation and the logger.
const CHANNEL_CAPACITY: usize = 8;

/// Why a run could not start or finish.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// Logging failed.
    #[error(transparent)]
    Viz(#[from] VizError),

    /// The recording could not be created.
    #[error("cannot write the recording {path}: {reason}")]
    Save {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// No viewer answered at the URL.
    #[error(
        "no Rerun viewer answers at {url} ({reason}); start one with `rerun` (pip install rerun-sdk==0.36.3), or use --save FILE.rrd"
    )]
    Connect {
        /// The URL.
        url: String,
        /// Why.
        reason: String,
    },
    /// The viewer could not be started.
    #[error(
        "cannot start the Rerun viewer: {0}\ninstall it with `pip install rerun-sdk==0.36.3` (or `cargo install rerun-cli@0.36.3 --locked`), or use --save FILE.rrd"
    )]
    Spawn(String),
}

/// Where the recording goes (any combination).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Sinks {
    /// Write an `.rrd` file.
    pub save: Option<PathBuf>,
    /// Start a viewer and stream to it.
    pub spawn: bool,
    /// Stream to a viewer at this URL.
    pub connect: Option<String>,
}

impl Sinks {
    /// Whether anything is to be logged.
    pub fn any(&self) -> bool {
        self.save.is_some() || self.spawn || self.connect.is_some()
    }
}

/// Checks within [`CONNECT_TIMEOUT`] that something listens at a `rerun+http://host:port/...` URL.
/// (Rerun's gRPC sink would otherwise retry forever.)
pub fn probe_viewer(url: &str) -> Result<(), RunError> {
    let err = |reason: String| RunError::Connect {
        url: url.into(),
        reason,
    };
    let rest = url.split_once("://").map_or(url, |(_, r)| r);
    let hostport = rest.split('/').next().unwrap_or(rest);
    let addrs: Vec<_> = hostport
        .to_socket_addrs()
        .map_err(|e| err(format!("cannot resolve `{hostport}`: {e}")))?
        .collect();
    let addr = addrs
        .first()
        .ok_or_else(|| err(format!("`{hostport}` has no address")))?;
    TcpStream::connect_timeout(addr, CONNECT_TIMEOUT)
        .map(drop)
        .map_err(|e| err(e.to_string()))
}

/// Opens a recording stream writing to every sink in `sinks`.
pub fn open_stream(app: &'static str, sinks: &Sinks) -> Result<RecordingStream, RunError> {
    use rerun::sink::{FileSink, GrpcSink, LogSink};
    let mut out: Vec<Box<dyn LogSink>> = Vec::new();
    if let Some(path) = &sinks.save {
        let sink = FileSink::new(path.clone()).map_err(|e| RunError::Save {
            path: path.clone(),
            reason: e.to_string(),
        })?;
        out.push(Box::new(sink));
    }
    let mut urls = Vec::new();
    if sinks.spawn {
        let opts = rerun::SpawnOptions::default();
        let info = rerun::spawn(&opts).map_err(|e| RunError::Spawn(e.to_string()))?;
        urls.push(format!("rerun+http://127.0.0.1:{}/proxy", info.port));
    }
    if let Some(url) = &sinks.connect {
        probe_viewer(url)?;
        urls.push(url.clone());
    }
    for url in urls {
        let uri = url.parse().map_err(|e| RunError::Connect {
            url: url.clone(),
            reason: format!("{e}"),
        })?;
        out.push(Box::new(GrpcSink::new(uri)));
    }
    rerun::RecordingStreamBuilder::new(app)
        .set_sinks(out)
        .map_err(|e| RunError::Viz(VizError::Rerun(e)))
}

/// What a run produced.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// The summary (the metrics JSON).
    pub summary: Summary,
    /// The time series (the CSV).
    pub samples: Vec<TimeSample>,
}

/// How to run.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Logging options (used when a stream is given).
    pub viz: VizOptions,
    /// Show a progress bar on stderr for runs longer than 2 s (never when stderr is no terminal).
    pub progress: bool,
    /// Threads for the step of swarms above 64 UAVs (0: one per core). The
    /// results are the same on any number.
    pub threads: usize,
}

fn progress_bar(total: u64, enabled: bool) -> ProgressBar {
    let pb = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
    if enabled {
        pb.set_style(
            ProgressStyle::with_template("{spinner} sim {msg} [{bar:30}] {percent:>3}% eta {eta}")
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
    }
    pb
}

/// Finalises every sink of `rec`: flushes what is buffered (for at most
/// 10 s) and writes a file's footer; streaming and memory sinks stay open.
pub fn finish_stream(rec: &RecordingStream) {
    rec.flush_with_timeout(FLUSH_TIMEOUT).ok();
    rec.finalize_deferred_sinks();
}

/// Runs `sc` to its end, or until `stop()` says so (checked every step), logging into `rec` if given.
/// With a stream, the simulation runs on its own thread and this thread logs.
pub fn run(
    sc: &Scenario,
    rec: Option<RecordingStream>,
    opts: &RunOptions,
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<RunOutput, RunError> {
    let mut sim = Simulation::new(sc);
    if opts.threads != 1 {
        sim.set_executor(Arc::new(Threads::new(opts.threads)));
    }
    let pb = progress_bar(sim.total_steps(), opts.progress);
    let started = Instant::now();
    let mut shown = false;
    let mut tick = |sim: &Simulation| {
        if sim.step_count().is_multiple_of(500) {
            if opts.progress && !shown && started.elapsed() > Duration::from_secs(2) {
                pb.set_draw_target(ProgressDrawTarget::stderr());
                shown = true;
            }
            pb.set_position(sim.step_count());
            pb.set_message(format!("t = {:.0} s", sim.time()));
        }
    };
    let Some(rec) = rec else {
        while !sim.finished() && !stop() {
            sim.step();
            tick(&sim);
        }
        pb.finish_and_clear();
        let wall = started.elapsed().as_secs_f64();
        return Ok(RunOutput {
            summary: sim.summary(wall),
            samples: sim.samples().to_vec(),
        });
    };

    layout::send_run_blueprint(&rec, sc, opts.viz.focus).map_err(VizError::from)?;
    let mut logger = Logger::new(rec.clone(), "", sc, opts.viz)?;
    let frame_steps = ((opts.viz.log_every / sc.dt).round() as u64).max(1);
    let grid_frames = ((opts.viz.heatmap_every / opts.viz.log_every).round() as u64).max(1);
    let (tx, rx) = crossbeam_channel::bounded::<Frame>(CHANNEL_CAPACITY);

    let result = std::thread::scope(|s| {
        let sim_thread = s.spawn(move || {
            let mut frames = 0u64;
            let send = |sim: &mut Simulation, frames: &mut u64, last: bool| {
                let grid = last || (*frames).is_multiple_of(grid_frames);
                *frames += 1;
                tx.send(sim.frame(grid)).is_ok()
            };
            let mut open = send(&mut sim, &mut frames, false);
            while open && !sim.finished() && !stop() {
                sim.step();
                tick(&sim);
                if sim.step_count().is_multiple_of(frame_steps) && !sim.finished() {
                    open = send(&mut sim, &mut frames, false);
                }
            }
            if open {
                send(&mut sim, &mut frames, true);
            }
            let wall = started.elapsed().as_secs_f64();
            RunOutput {
                summary: sim.summary(wall),
                samples: sim.samples().to_vec(),
            }
        });
        let mut last = None;
        let mut failure = None;
        for frame in rx.iter() {
            if let Err(e) = logger.log_frame(&frame) {
                failure = Some(e);
                break;
            }
            last = Some(frame);
        }
        drop(rx);
        if failure.is_none()
            && let Some(last) = &last
            && let Err(e) = logger.finish(last)
        {
            failure = Some(e);
        }
        let out = sim_thread
            .join()
            .map_err(|_| RunError::Spawn("the simulation thread panicked".into()));
        match (failure, out) {
            (Some(e), _) => Err(RunError::Viz(e)),
            (None, out) => out,
        }
    });
    pb.finish_and_clear();
    // Finalise every sink: flush what is buffered and write the file's footer
    // (streaming and memory sinks stay as they are).
    finish_stream(&rec);
    result
}
