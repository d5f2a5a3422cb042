//! One run of one scenario, headless or recorded. Recorded, the simulation
//! steps on its own thread through the [`driver`](surveil_core::driver) and hands
//! frames through a bounded crossbeam channel to this thread, which logs them
//! (a slow sink slows the simulation; memory stays bounded).

use crate::viz::{Logger, VizError, VizOptions, layout};
use rerun::RecordingStream;
use std::sync::Arc;
use surveil_core::driver::{Cadence, Control, Drive, FrameSink, NoFrames, Pace, Progress, drive};
use surveil_core::metrics::{Summary, TimeSample};
use surveil_core::scenario::Scenario;
use surveil_core::sim::actions::{LogError, Replayer};
use surveil_core::sim::exec::Threads;
use surveil_core::sim::{Frame, Simulation};
use surveil_core::world::geo::Track;

/// Frames in flight between the simulation and the logger.
const CHANNEL_CAPACITY: usize = 8;

/// Why a run could not finish.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The scenario cannot be flown so (a scheme its intervals do not allow).
    #[error(transparent)]
    Scenario(#[from] surveil_core::ScenarioError),
    /// Logging failed.
    #[error(transparent)]
    Viz(#[from] VizError),
    /// A replayed action log could not be flown.
    #[error("the action log, {0}")]
    Replay(#[from] LogError),
    /// The simulation thread panicked.
    #[error(
        "the simulation thread panicked (a bug in surveil: please report it with the scenario and the command line)"
    )]
    SimPanicked,
}

/// What a run produced.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// The summary (the metrics JSON).
    pub summary: Summary,
    /// The time series (the CSV).
    pub samples: Vec<TimeSample>,
    /// How often the fields were evaluated ([`Simulation::field_evaluations`]).
    pub field_evaluations: u64,
    /// Each UAV's path, when [`RunOptions::tracks_every`] asked for it (at
    /// that cadence headless, at the logged frames' when recording).
    pub tracks: Vec<Track>,
}

/// How to run.
#[derive(Clone)]
pub struct RunOptions {
    /// Logging options (used when a stream is given).
    pub viz: VizOptions,
    /// Threads for the step of swarms above
    /// [`ALL_PAIRS_MAX`](surveil_core::swarm::ALL_PAIRS_MAX) UAVs (0: one per core). The
    /// results are the same on any number.
    pub threads: usize,
    /// Simulated seconds per wall second (`control`'s pace wins when given).
    pub pace: Pace,
    /// Pause, pace and quit from a terminal.
    pub control: Option<Arc<Control>>,
    /// An action log to fly (scheme `external`): its orders at their steps,
    /// and the run ends where the episode did.
    pub replay: Option<Replayer>,
    /// Keep each UAV's path, a position every this many sim seconds
    /// (`--export-paths`).
    pub tracks_every: Option<f64>,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            viz: VizOptions::default(),
            threads: 1,
            pace: Pace::Max,
            control: None,
            replay: None,
            tracks_every: None,
        }
    }
}

/// A frame for the logging thread.
enum Msg {
    Frame(Frame),
    Last(Frame),
}

/// The simulation thread's sink: the channel to the logger.
struct Channel(crossbeam_channel::Sender<Msg>);

/// The logger went away (it failed; its error is reported).
struct LoggerGone;

impl FrameSink for Channel {
    type Error = LoggerGone;
    fn frame(&mut self, frame: Frame) -> Result<(), LoggerGone> {
        self.0.send(Msg::Frame(frame)).map_err(|_| LoggerGone)
    }
    fn last(&mut self, frame: Frame) -> Result<(), LoggerGone> {
        self.0.send(Msg::Last(frame)).map_err(|_| LoggerGone)
    }
}

/// The paths of the frames seen, UAV by UAV (in the order each first flew),
/// with each id's place in them (ids are small: a frame adds in O(UAVs)).
#[derive(Default)]
struct Tracks(Vec<Track>, Vec<Option<usize>>);

impl Tracks {
    fn add(&mut self, f: &Frame) {
        for (k, (&id, s)) in f.ids.iter().zip(&f.states).enumerate() {
            if id >= self.1.len() {
                self.1.resize(id + 1, None);
            }
            let slot = *self.1[id].get_or_insert_with(|| {
                self.0.push((id, Vec::new()));
                self.0.len() - 1
            });
            self.0[slot].1.push((f.t, s.x, s.y, f.alts.get(k).copied()));
        }
    }
}

impl FrameSink for Tracks {
    type Error = std::convert::Infallible;
    fn frame(&mut self, frame: Frame) -> Result<(), Self::Error> {
        self.add(&frame);
        Ok(())
    }
}

fn output(sim: &Simulation, busy_s: f64) -> RunOutput {
    RunOutput {
        summary: sim.summary().with_wall_time(busy_s),
        samples: sim.samples().to_vec(),
        field_evaluations: sim.field_evaluations(),
        tracks: Vec::new(),
    }
}

/// Runs `sc` to its end, or until `stop()` says so (checked every step),
/// logging into `rec` if given; `progress` sees the run every few hundred
/// steps.
pub fn run(
    sc: &Scenario,
    rec: Option<RecordingStream>,
    opts: &RunOptions,
    stop: &(dyn Fn() -> bool + Sync),
    progress: &(dyn Fn(&Progress) + Sync),
) -> Result<RunOutput, RunError> {
    let mut sim = Simulation::new(sc);
    if opts.threads != 1 {
        sim.set_executor(Arc::new(Threads::new(opts.threads)));
    }
    let mut report = |p: &Progress| progress(p);
    let mut replayer = opts.replay.clone();
    let mut refused = None;
    let mut steer = |sim: &mut Simulation| match replayer.as_mut().map(|r| r.before_step(sim)) {
        None | Some(Ok(true)) => true,
        Some(Ok(false)) => false,
        Some(Err(e)) => {
            refused = Some(e);
            false
        }
    };
    let mut how = Drive {
        cadence: None,
        pace: opts.pace,
        stop,
        control: opts.control.as_deref(),
        progress: Some(&mut report),
        steer: opts.replay.is_some().then_some(&mut steer as _),
        clock: surveil_core::Clock::real(),
    };
    let Some(rec) = rec else {
        let (done, tracks) = match opts.tracks_every {
            Some(every) => {
                // Frames at the tracks' cadence; the grid's as rarely as it goes.
                how.cadence = Some(Cadence::new(sc.dt(), every, f64::MAX));
                let mut tracks = Tracks::default();
                let Ok(done) = drive(&mut sim, &mut how, &mut tracks);
                (done, tracks.0)
            }
            None => {
                let Ok(done) = drive(&mut sim, &mut how, &mut NoFrames);
                (done, Vec::new())
            }
        };
        replayed(refused, replayer.as_ref())?;
        return Ok(RunOutput {
            tracks,
            ..output(&sim, done.busy_s)
        });
    };

    layout::send_run_blueprint(&rec, sc, &opts.viz).map_err(VizError::from)?;
    let mut logger = Logger::new(rec.clone(), "", sc, opts.viz)?;
    how.cadence = Some(Cadence::new(
        sc.dt(),
        opts.viz.log_every,
        opts.viz.heatmap_every,
    ));
    let (tx, rx) = crossbeam_channel::bounded::<Msg>(CHANNEL_CAPACITY);
    let result = std::thread::scope(|s| {
        let sim_thread = s.spawn(move || {
            let mut sink = Channel(tx);
            let busy = drive(&mut sim, &mut how, &mut sink).map_or(0.0, |d| d.busy_s);
            output(&sim, busy)
        });
        let mut failure = None;
        let mut tracks = Tracks::default();
        let keep = opts.tracks_every.is_some();
        for msg in rx.iter() {
            if keep {
                match &msg {
                    Msg::Frame(f) | Msg::Last(f) => tracks.add(f),
                }
            }
            let logged = match msg {
                Msg::Frame(f) => logger.frame(f),
                Msg::Last(f) => logger.last(f),
            };
            if let Err(e) = logged {
                failure = Some(e);
                break;
            }
        }
        drop(rx);
        let out = sim_thread
            .join()
            .map_err(|_| RunError::SimPanicked)
            .map(|o| RunOutput {
                tracks: tracks.0,
                ..o
            });
        match failure {
            Some(e) => Err(RunError::Viz(e)),
            None => out,
        }
    });
    crate::viz::stream::finish(&rec);
    replayed(refused, replayer.as_ref())?;
    result
}

/// How a replay ended: an order refused, or orders left beyond the run's end.
fn replayed(refused: Option<LogError>, replayer: Option<&Replayer>) -> Result<(), RunError> {
    if let Some(e) = refused {
        return Err(e.into());
    }
    replayer.map_or(Ok(()), Replayer::finished)?;
    Ok(())
}
