//! Pacing: how many simulated seconds pass per wall-clock second, the shared
//! [`Control`] a terminal (or any other thread) uses to pause, speed up or end
//! a run, and the [`Pacer`] that sleeps the simulation thread to a wall-clock
//! schedule (sleeps, never busy waits).

use super::Clock;
use std::fmt;
use std::str::FromStr;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Duration;

/// Simulated seconds per wall-clock second.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Pace {
    /// As fast as the machine goes.
    Max,
    /// This many simulated seconds per wall second (1 is real time).
    Rate(f64),
}

/// The slowest and fastest paces a run takes, sim s per wall s.
pub const PACE_RANGE: [f64; 2] = [0.01, 1.0e6];

/// Text that is not a [`Pace`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "`{0}` is not a pace: give simulated seconds per wall second from {lo} to {hi} (1 is real \
     time), or `max`",
    lo = PACE_RANGE[0],
    hi = PACE_RANGE[1]
)]
pub struct NotAPace(pub String);

impl FromStr for Pace {
    type Err = NotAPace;
    fn from_str(s: &str) -> Result<Self, NotAPace> {
        if s == "max" {
            return Ok(Pace::Max);
        }
        let [lo, hi] = PACE_RANGE;
        match s.trim_end_matches(['x', '×']).parse::<f64>() {
            Ok(x) if (lo..=hi).contains(&x) => Ok(Pace::Rate(x)),
            _ => Err(NotAPace(s.to_string())),
        }
    }
}

impl fmt::Display for Pace {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Pace::Max => f.write_str("max"),
            Pace::Rate(x) => write!(f, "{x}×"),
        }
    }
}

/// What another thread may change while a run goes on: pause, pace, quit.
#[derive(Debug)]
pub struct Control {
    paused: AtomicBool,
    quit: AtomicBool,
    /// The pace's bits (`f64`); 0 for [`Pace::Max`].
    rate: AtomicU64,
}

impl Control {
    /// A running (not paused) control at `pace`.
    pub fn new(pace: Pace) -> Self {
        let c = Self {
            paused: AtomicBool::new(false),
            quit: AtomicBool::new(false),
            rate: AtomicU64::new(0),
        };
        c.set_pace(pace);
        c
    }
    /// The current pace.
    pub fn pace(&self) -> Pace {
        match f64::from_bits(self.rate.load(Ordering::SeqCst)) {
            x if x > 0.0 => Pace::Rate(x),
            _ => Pace::Max,
        }
    }
    /// Sets the pace.
    pub fn set_pace(&self, pace: Pace) {
        let bits = match pace {
            Pace::Max => 0.0f64.to_bits(),
            Pace::Rate(x) => x.clamp(PACE_RANGE[0], PACE_RANGE[1]).to_bits(),
        };
        self.rate.store(bits, Ordering::SeqCst);
    }
    /// Multiplies the pace by `factor` (within [`PACE_RANGE`]; `max` stays `max`).
    pub fn scale_pace(&self, factor: f64) {
        if let Pace::Rate(x) = self.pace() {
            self.set_pace(Pace::Rate(x * factor));
        }
    }
    /// Whether the run is paused.
    pub fn paused(&self) -> bool {
        self.paused.load(Ordering::SeqCst)
    }
    /// Pauses a running run, resumes a paused one.
    pub fn toggle_pause(&self) {
        self.paused.fetch_xor(true, Ordering::SeqCst);
    }
    /// Asks the run to end (as Ctrl-C does).
    pub fn quit(&self) {
        self.quit.store(true, Ordering::SeqCst);
    }
    /// Whether the run was asked to end.
    pub fn quitting(&self) -> bool {
        self.quit.load(Ordering::SeqCst)
    }
}

/// How a paced run keeps up, for the progress line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaceReport {
    /// The pace asked for.
    pub pace: Pace,
    /// Simulated seconds per wall second over the run so far, pauses left out.
    pub achieved: f64,
    /// Wall seconds the run has fallen behind its schedule (0 when it keeps up).
    pub behind_s: f64,
    /// Paused now.
    pub paused: bool,
}

/// Longest single sleep, so that a pause, a pace change or a stop is seen within it.
const SLICE: Duration = Duration::from_millis(50);
/// Falling further behind than this drops the debt (starts the schedule
/// afresh) instead of catching up in a burst.
const MAX_DEBT: Duration = Duration::from_secs(1);

/// Sleeps the simulation thread to the wall-clock schedule of a pace, on
/// the run's [`Clock`].
#[derive(Debug)]
pub struct Pacer {
    clock: Clock,
    pace: Pace,
    /// Wall time and sim time the schedule counts from.
    origin: (Duration, f64),
    started: Duration,
    start_t: f64,
    /// Wall time spent sleeping or paused.
    idle: Duration,
    paused_for: Duration,
    behind: Duration,
}

impl Pacer {
    /// A pacer starting now on `clock` at sim time `t`.
    pub fn new(clock: Clock, pace: Pace, t: f64) -> Self {
        let now = clock.now();
        Self {
            clock,
            pace,
            origin: (now, t),
            started: now,
            start_t: t,
            idle: Duration::ZERO,
            paused_for: Duration::ZERO,
            behind: Duration::ZERO,
        }
    }

    /// Wall time spent sleeping to the schedule or paused: not simulating.
    pub fn idle(&self) -> Duration {
        self.idle
    }

    fn rebase(&mut self, t: f64) {
        self.origin = (self.clock.now(), t);
    }

    /// Waits until sim time `t` is due: while `control` says paused, until it
    /// resumes; then until the pace's wall time for `t`. Returns early when
    /// `stop()` says so.
    pub fn wait(&mut self, t: f64, control: Option<&Control>, stop: &dyn Fn() -> bool) {
        if let Some(c) = control {
            let pace = c.pace();
            if pace != self.pace {
                self.pace = pace;
                self.rebase(t);
            }
            if c.paused() {
                let since = self.clock.now();
                while c.paused() && !stop() && !c.quitting() {
                    self.clock.sleep(SLICE);
                }
                let paused = self.clock.now().saturating_sub(since);
                self.idle += paused;
                self.paused_for += paused;
                self.rebase(t);
            }
        }
        let Pace::Rate(rate) = self.pace else {
            return;
        };
        let due = self.origin.0 + Duration::from_secs_f64(((t - self.origin.1) / rate).max(0.0));
        loop {
            let now = self.clock.now();
            if now >= due {
                let late = now - due;
                if late > MAX_DEBT {
                    self.behind += late;
                    self.rebase(t);
                }
                return;
            }
            self.clock.sleep((due - now).min(SLICE));
            // What the sleep took, not what it asked: it overshoots a little.
            self.idle += self.clock.now().saturating_sub(now);
            if stop()
                || control.is_some_and(|c| c.paused() || c.quitting() || c.pace() != self.pace)
            {
                return;
            }
        }
    }

    /// How the run keeps up at sim time `t`.
    pub fn report(&self, t: f64, control: Option<&Control>) -> PaceReport {
        let wall = self
            .clock
            .now()
            .saturating_sub(self.started)
            .saturating_sub(self.paused_for);
        let achieved = if wall.as_secs_f64() > 0.0 {
            (t - self.start_t) / wall.as_secs_f64()
        } else {
            0.0
        };
        let pending = match self.pace {
            Pace::Rate(rate) => {
                let due =
                    self.origin.0 + Duration::from_secs_f64(((t - self.origin.1) / rate).max(0.0));
                self.clock.now().saturating_sub(due)
            }
            Pace::Max => Duration::ZERO,
        };
        PaceReport {
            pace: self.pace,
            achieved,
            behind_s: (self.behind + pending).as_secs_f64(),
            paused: control.is_some_and(Control::paused),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paces_parse_and_reject_what_would_spin() {
        assert_eq!("max".parse::<Pace>(), Ok(Pace::Max));
        assert_eq!("10".parse::<Pace>(), Ok(Pace::Rate(10.0)));
        assert_eq!("2.5x".parse::<Pace>(), Ok(Pace::Rate(2.5)));
        for bad in ["0", "-1", "nan", "inf", "1e9", "fast", ""] {
            assert!(bad.parse::<Pace>().is_err(), "{bad}");
        }
    }

    #[test]
    fn the_control_doubles_halves_and_toggles() {
        let c = Control::new(Pace::Rate(10.0));
        c.scale_pace(2.0);
        assert_eq!(c.pace(), Pace::Rate(20.0));
        c.scale_pace(0.25);
        assert_eq!(c.pace(), Pace::Rate(5.0));
        c.scale_pace(1e12);
        assert_eq!(c.pace(), Pace::Rate(PACE_RANGE[1]));
        assert!(!c.paused());
        c.toggle_pause();
        assert!(c.paused());
        c.toggle_pause();
        assert!(!c.paused());
        let m = Control::new(Pace::Max);
        m.scale_pace(2.0);
        assert_eq!(m.pace(), Pace::Max);
    }
}
