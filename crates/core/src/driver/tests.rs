//! The driver on a mock clock: a paced run takes its sim time over the pace,
//! a pause adds its length, `+` doubles the pace from where it is pressed, a
//! quit ends the run, and the progress calls report the pace reached, each
//! exactly and without a sleep.

use super::*;
use crate::Scenario;
use crate::scenario::builtin;
use std::sync::Arc;

#[test]
fn a_headless_run_looks_at_its_stop_signal_every_50_ms_of_work() {
    assert_eq!(headless_steps(6), 64 * PROGRESS_STEPS);
    assert_eq!(headless_steps(1000), 98);
    assert_eq!(headless_steps(100_000), 1);
    assert_eq!(headless_steps(0), 64 * PROGRESS_STEPS);
}

/// 3 UAVs over `duration` s (steps of 0.1 s).
fn sim(duration: f64) -> Simulation {
    let mut f = builtin::default_file();
    f.duration_s = duration;
    f.dt_s = Some(0.1);
    f.swarm.uavs = Some(3);
    Simulation::new(&Scenario::from_file(&f, "t").unwrap())
}

fn never() -> bool {
    false
}

/// 30 s under `control` on `clock`: the simulation after, and the outcome.
fn controlled(control: &Control, clock: Clock) -> (Simulation, Outcome) {
    let mut s = sim(30.0);
    let mut how = Drive {
        control: Some(control),
        clock,
        ..Drive::headless(&never)
    };
    let out = drive(&mut s, &mut how, &mut NoFrames).unwrap();
    (s, out)
}

#[test]
fn a_paced_run_takes_its_sim_time_over_the_pace() {
    let (clock, hand) = Clock::mock();
    let mut s = sim(30.0);
    let mut how = Drive {
        pace: Pace::Rate(10.0),
        clock,
        ..Drive::headless(&never)
    };
    let out = drive(&mut s, &mut how, &mut NoFrames).unwrap();
    // 30 s at 10×: 3 s on the clock, all of it asleep (the mock's steps cost nothing).
    assert!((out.wall_s - 3.0).abs() < 1e-6, "{out:?}");
    assert!(out.busy_s.abs() < 1e-6, "{out:?}");
    assert!(!out.stopped);
    assert!((hand.now().as_secs_f64() - 3.0).abs() < 1e-6);
    // Unpaced, the clock never sleeps.
    let (clock, hand) = Clock::mock();
    let mut how = Drive {
        clock,
        ..Drive::headless(&never)
    };
    drive(&mut sim(30.0), &mut how, &mut NoFrames).unwrap();
    assert_eq!(hand.now(), Duration::ZERO);
}

#[test]
fn a_pause_adds_its_length_and_the_sim_waits_through_it() {
    let (clock, hand) = Clock::mock();
    let control = Arc::new(Control::new(Pace::Rate(10.0)));
    control.toggle_pause();
    let c = Arc::clone(&control);
    hand.on_sleep(move |t| {
        if t >= Duration::from_secs(2) && c.paused() {
            c.toggle_pause();
        }
    });
    let mut s = sim(30.0);
    let mut reports = Vec::new();
    let mut note = |p: &Progress| reports.push(*p);
    let mut how = Drive {
        control: Some(&control),
        progress: Some(&mut note),
        clock,
        ..Drive::headless(&never)
    };
    let out = drive(&mut s, &mut how, &mut NoFrames).unwrap();
    // Paused after the first step (t = 0.1 s) for 2 s, then 29.9 s at 10×.
    assert!((out.wall_s - 4.99).abs() < 1e-6, "{out:?}");
    assert!(out.busy_s.abs() < 1e-6, "{out:?}");
    // The pace reached leaves the pause out (counted in, it would be about
    // 6×); the first step, flown before the pause with no wait, puts it a
    // hair above 10×.
    let last = reports.last().unwrap().pace.unwrap();
    assert!(last.achieved > 10.0 && last.achieved < 10.05, "{last:?}");
    assert_eq!((last.behind_s, last.paused), (0.0, false));
}

#[test]
fn doubling_the_pace_halves_the_rest_of_the_run() {
    let (clock, hand) = Clock::mock();
    let control = Arc::new(Control::new(Pace::Rate(10.0)));
    let c = Arc::clone(&control);
    let switched = Arc::new(std::sync::Mutex::new(None));
    let at = Arc::clone(&switched);
    hand.on_sleep(move |t| {
        if t >= Duration::from_secs(1) && c.pace() == Pace::Rate(10.0) {
            c.scale_pace(2.0);
            *at.lock().unwrap() = Some(t);
        }
    });
    let (_, out) = controlled(&control, clock);
    // 1 s at 10× (10 sim s), the remaining 20 s at 20×: 2 s in all, to
    // within the one step (10 ms at 10×) the key lands in.
    let t = switched.lock().unwrap().unwrap().as_secs_f64();
    assert!((t - 1.0).abs() < 0.0101, "{t}");
    assert!((out.wall_s - 2.0).abs() < 0.011, "{out:?}");
    assert_eq!(control.pace(), Pace::Rate(20.0));
}

#[test]
fn a_quit_ends_the_run_where_it_is() {
    let (clock, hand) = Clock::mock();
    let control = Arc::new(Control::new(Pace::Rate(10.0)));
    let c = Arc::clone(&control);
    hand.on_sleep(move |t| {
        if t >= Duration::from_secs(1) {
            c.quit();
        }
    });
    let (s, out) = controlled(&control, clock);
    assert!(out.stopped);
    // Quit at 1 s on the clock: 10 sim s in, within a step.
    assert!((s.time() - 10.0).abs() < 0.11, "{}", s.time());
    assert!((out.wall_s - 1.0).abs() < 0.011, "{out:?}");
}

#[test]
fn progress_comes_every_quarter_second_of_a_paced_run() {
    let (clock, _hand) = Clock::mock();
    let mut s = sim(30.0);
    let mut reports = Vec::new();
    let mut note = |p: &Progress| reports.push(*p);
    let mut how = Drive {
        pace: Pace::Rate(10.0),
        progress: Some(&mut note),
        clock,
        ..Drive::headless(&never)
    };
    drive(&mut s, &mut how, &mut NoFrames).unwrap();
    // 3 s of run: a report at the first step more than 250 ms after the
    // last (26 steps of 10 ms), and one at step 256 (which restarts the count).
    let steps: Vec<u64> = reports.iter().map(|p| p.step).collect();
    assert_eq!(steps, [26, 52, 78, 104, 130, 156, 182, 208, 234, 256, 282]);
    for p in &reports {
        let pace = p.pace.unwrap();
        assert!((pace.achieved - 10.0).abs() < 1e-6, "{p:?}");
        assert_eq!((pace.behind_s, pace.paused), (0.0, false));
    }
}
