//! The one run loop every command uses: steps a [`Simulation`] until it ends
//! or a stop signal, at a [`Pace`], and hands frames to a [`FrameSink`] when
//! the [`Cadence`] says they are due. `run`, `compare`, the logging bench and
//! the batches' work queue all go through [`drive`].
//!
//! This is an edge of the core: it reads the clock and sleeps (pacing), but
//! knows nothing of Rerun, threads or files; sinks bring those.

mod cadence;
mod clock;
mod pace;

pub use cadence::Cadence;
pub use clock::{Clock, MockHand};
pub use pace::{Control, PACE_RANGE, Pace, PaceReport, Pacer};

use crate::sim::{Frame, Simulation};
use std::convert::Infallible;
use std::time::{Duration, Instant};

/// Where frames go.
pub trait FrameSink {
    /// Why a sink gave up (the run then stops).
    type Error;
    /// A frame due by the cadence.
    fn frame(&mut self, frame: Frame) -> Result<(), Self::Error>;
    /// The run's last frame (it carries the coverage grid), after the loop.
    fn last(&mut self, frame: Frame) -> Result<(), Self::Error> {
        self.frame(frame)
    }
}

/// No frames at all: headless runs, sweeps, benchmarks.
#[derive(Debug, Default)]
pub struct NoFrames;

impl FrameSink for NoFrames {
    type Error = Infallible;
    fn frame(&mut self, _: Frame) -> Result<(), Infallible> {
        Ok(())
    }
}

/// Keeps every frame (tests, the logging bench), with the wall time it came.
#[derive(Debug, Default)]
pub struct Frames {
    /// The frames, in order; the last one is the run's last.
    pub frames: Vec<Frame>,
    /// When each arrived.
    pub arrived: Vec<Instant>,
}

impl FrameSink for Frames {
    type Error = Infallible;
    fn frame(&mut self, frame: Frame) -> Result<(), Infallible> {
        self.frames.push(frame);
        self.arrived.push(Instant::now());
        Ok(())
    }
}

/// Where a run is, for a progress line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Sim time, s.
    pub t: f64,
    /// Steps taken and in all.
    pub step: u64,
    /// Steps of the whole run.
    pub total: u64,
    /// How a paced run keeps up (`None` at `--pace max`).
    pub pace: Option<PaceReport>,
}

/// How to drive a run.
pub struct Drive<'a> {
    /// When frames are due (`None`: no frames, the sink sees none).
    pub cadence: Option<Cadence>,
    /// Simulated seconds per wall second (the `control`'s pace, when given, wins).
    pub pace: Pace,
    /// Checked every step; true ends the run (Ctrl-C, SIGTERM).
    pub stop: &'a (dyn Fn() -> bool + Sync),
    /// Pause, pace and quit from another thread (terminal keys).
    pub control: Option<&'a Control>,
    /// Called every few hundred steps and while paused.
    pub progress: Option<&'a mut (dyn FnMut(&Progress) + Send)>,
    /// Called before every step, with the simulation (a replayed action
    /// log gives its orders); false ends the run there.
    pub steer: Option<&'a mut (dyn FnMut(&mut Simulation) -> bool + Send)>,
    /// The wall clock the pace, the progress calls and the outcome's times
    /// are read on ([`Clock::real`]; a test hands a [`Clock::mock`]).
    pub clock: Clock,
}

impl<'a> Drive<'a> {
    /// As fast as possible, no frames, stopping when `stop()` says so.
    pub fn headless(stop: &'a (dyn Fn() -> bool + Sync)) -> Self {
        Self {
            cadence: None,
            pace: Pace::Max,
            stop,
            control: None,
            progress: None,
            steer: None,
            clock: Clock::real(),
        }
    }
}

/// What a driven run did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// Wall time spent simulating and handing over frames, s (pacing sleeps
    /// and pauses left out): the time a run's `uav_steps_per_s` is taken over.
    pub busy_s: f64,
    /// Wall time of the whole run, s.
    pub wall_s: f64,
    /// Frames handed to the sink.
    pub frames: u64,
    /// Stopped before the end (a stop signal, a quit, or the sink gave up).
    pub stopped: bool,
}

/// Steps between progress calls.
const PROGRESS_STEPS: u64 = 256;

/// UAV-steps a headless run takes between two looks at its stop signal and
/// progress ([`Simulation::advance`], which pipelines the coverage and
/// drains the pipeline at the end of each call): about 50 ms of work at any
/// swarm size (16,384 steps of the paper run, one step of 100,000 UAVs), so
/// that Ctrl-C is heard at once.
const HEADLESS_UAV_STEPS: u64 = 96 * 1024;

/// Steps between two looks at the stop signal of a headless run of `uavs` UAVs.
fn headless_steps(uavs: usize) -> u64 {
    (HEADLESS_UAV_STEPS / uavs.max(1) as u64).clamp(1, 64 * PROGRESS_STEPS)
}

/// Runs `sim` to its end (or until stopped), handing due frames to `sink`
/// after their step, and the last frame (with the grid) after the loop. A
/// sink error stops the run and is returned.
pub fn drive<S: FrameSink>(
    sim: &mut Simulation,
    how: &mut Drive,
    sink: &mut S,
) -> Result<Outcome, S::Error> {
    let clock = how.clock.clone();
    let started = clock.now();
    let control = how.control;
    let pace = control.map_or(how.pace, Control::pace);
    let mut pacer = Pacer::new(clock.clone(), pace, sim.time());
    let paced = control.is_some() || pace != Pace::Max;
    let mut frames = 0u64;
    let stop = how.stop;
    let halted = || stop() || control.is_some_and(Control::quitting);
    if let Some(c) = &how.cadence {
        sink.frame(sim.frame(c.grid_due(frames)))?;
        frames += 1;
    }
    let mut last_report = clock.now();
    // Nothing looks at the run between its steps: they may go in batches.
    let batched = how.cadence.is_none() && how.steer.is_none() && !paced;
    while !sim.finished() && !halted() {
        if let Some(steer) = how.steer.as_mut()
            && !steer(sim)
        {
            break;
        }
        if batched {
            sim.advance(headless_steps(sim.states().len()));
        } else {
            sim.step();
        }
        if paced {
            pacer.wait(sim.time(), control, &halted);
        }
        if let Some(c) = &how.cadence
            && c.frame_due(sim.step_count())
            && !sim.finished()
        {
            sink.frame(sim.frame(c.grid_due(frames)))?;
            frames += 1;
        }
        let due = batched
            || sim.step_count().is_multiple_of(PROGRESS_STEPS)
            || (paced && clock.now().saturating_sub(last_report) > Duration::from_millis(250));
        if due && let Some(progress) = how.progress.as_mut() {
            last_report = clock.now();
            progress(&Progress {
                t: sim.time(),
                step: sim.step_count(),
                total: sim.total_steps(),
                pace: paced.then(|| pacer.report(sim.time(), control)),
            });
        }
    }
    if how.cadence.is_some() {
        sink.last(sim.frame(true))?;
        frames += 1;
    }
    let wall = clock.now().saturating_sub(started);
    Ok(Outcome {
        busy_s: wall.saturating_sub(pacer.idle()).as_secs_f64(),
        wall_s: wall.as_secs_f64(),
        frames,
        stopped: !sim.finished(),
    })
}

#[cfg(test)]
mod tests;
