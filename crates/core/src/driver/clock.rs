//! The clock a run is driven by: the machine's own ([`Clock::real`]), or one
//! a test moves by hand ([`Clock::mock`], after copper-rs's `RobotClock`),
//! under which pacing, pauses, pace changes and progress are exact and take
//! no wall time: a sleep only moves the mock's time on.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// What a mock calls at each sleep, with its time after the sleep: where a
/// test acts "at wall time T" (resumes a pause, doubles the pace).
type OnSleep = Box<dyn FnMut(Duration) + Send>;

/// A run's clock: the time since it was made, and a way to wait.
#[derive(Clone)]
pub struct Clock {
    source: Source,
}

#[derive(Clone)]
enum Source {
    Real(Instant),
    Mock(Arc<MockTime>),
}

struct MockTime {
    nanos: AtomicU64,
    on_sleep: Mutex<Option<OnSleep>>,
}

impl std::fmt::Debug for Clock {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.source {
            Source::Real(_) => f.write_str("Clock::real"),
            Source::Mock(m) => write!(f, "Clock::mock({:?})", m.now()),
        }
    }
}

impl Default for Clock {
    fn default() -> Self {
        Self::real()
    }
}

impl MockTime {
    fn now(&self) -> Duration {
        Duration::from_nanos(self.nanos.load(Ordering::SeqCst))
    }
    fn advance(&self, d: Duration) {
        let n = u64::try_from(d.as_nanos()).unwrap_or(u64::MAX);
        let _ = self
            .nanos
            .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |t| {
                Some(t.saturating_add(n))
            });
    }
}

/// The hand of a mock clock: moves its time, or acts at its sleeps.
#[derive(Clone)]
pub struct MockHand(Arc<MockTime>);

impl MockHand {
    /// Moves the clock's time on by `d`.
    pub fn advance(&self, d: Duration) {
        self.0.advance(d);
    }
    /// The clock's time.
    pub fn now(&self) -> Duration {
        self.0.now()
    }
    /// Calls `f` with the clock's time after each of its sleeps.
    pub fn on_sleep(&self, f: impl FnMut(Duration) + Send + 'static) {
        *self.0.on_sleep.lock().unwrap_or_else(|e| e.into_inner()) = Some(Box::new(f));
    }
}

impl Clock {
    /// The machine's monotonic clock, from now.
    pub fn real() -> Self {
        Self {
            source: Source::Real(Instant::now()),
        }
    }

    /// A clock at 0 that moves only by its sleeps and its hand's
    /// [`advance`](MockHand::advance).
    pub fn mock() -> (Self, MockHand) {
        let time = Arc::new(MockTime {
            nanos: AtomicU64::new(0),
            on_sleep: Mutex::new(None),
        });
        (
            Self {
                source: Source::Mock(Arc::clone(&time)),
            },
            MockHand(time),
        )
    }

    /// Time since the clock was made.
    pub fn now(&self) -> Duration {
        match &self.source {
            Source::Real(origin) => origin.elapsed(),
            Source::Mock(m) => m.now(),
        }
    }

    /// Waits `d`: the thread sleeps on the real clock; a mock's time moves
    /// on by `d` at once (then its hand's `on_sleep` is called).
    pub fn sleep(&self, d: Duration) {
        match &self.source {
            Source::Real(_) => std::thread::sleep(d),
            Source::Mock(m) => {
                m.advance(d);
                let now = m.now();
                if let Some(f) = m
                    .on_sleep
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .as_mut()
                {
                    f(now);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_mock_moves_only_when_told_and_sleeps_take_no_wall_time() {
        let (clock, hand) = Clock::mock();
        assert_eq!(clock.now(), Duration::ZERO);
        hand.advance(Duration::from_millis(1500));
        assert_eq!(clock.now(), Duration::from_millis(1500));
        let seen = Arc::new(Mutex::new(Vec::new()));
        let log = Arc::clone(&seen);
        hand.on_sleep(move |t| log.lock().unwrap().push(t));
        let wall = Instant::now();
        clock.sleep(Duration::from_secs(3600));
        assert!(wall.elapsed() < Duration::from_secs(1));
        assert_eq!(clock.now(), Duration::from_millis(3_601_500));
        assert_eq!(*seen.lock().unwrap(), [Duration::from_millis(3_601_500)]);
        // A copy reads the same time.
        assert_eq!(clock.clone().now(), hand.now());
    }
}
