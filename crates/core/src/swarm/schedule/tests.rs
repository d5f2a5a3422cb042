//! The schedules' legs, switches and goals.

use super::*;
use crate::world::Roi;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The first reconstruction's intervals and goal rules (the figures below are theirs).
fn params() -> ScheduleParams {
    crate::scenario::profile::reconstruction().schedule
}

/// The schedule of `scheme` under `p` for a swarm entering the whole ROI from the west.
fn from_west(scheme: Scheme, p: &ScheduleParams, rng: &mut ChaCha8Rng) -> Schedule {
    let t = p.intervals(ROI.width, 10.0);
    Schedule::new(scheme, p, &t, Region::whole(ROI), Side::West, rng)
}

#[test]
fn default_intervals_are_model_section_4() {
    let p = params();
    let t = p.intervals(2000.0, 10.0);
    assert!((t.to_and_fro - 185.0).abs() < 1e-9 && (t.quarter - 130.0).abs() < 1e-9);
    assert_eq!(t.composite[..4], [t.quarter; 4]);
    assert_eq!(t.composite[4..], [t.to_and_fro; 2]);
    assert_eq!((p.switch_on_arrival, p.arrive_distance_m), (false, 100.0));
}

#[test]
fn a_leg_shorter_than_the_step_switches_once_per_update_and_never_loops() {
    // Far below the step: 1 ms legs updated every 0.1 s. The schedule falls
    // behind the clock rather than switching a hundred times in one call.
    let mut p = params();
    p.quarter_s = Some(1e-3);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut s = from_west(Scheme::Quarter, &p, &mut rng);
    let switches = (1..=1000)
        .filter(|k| s.update(*k as f64 * 0.1, DVec2::ZERO, &mut rng).is_some())
        .count();
    assert_eq!(switches, 1000);
    assert_eq!(s.leg(), 1000);
}
const ROI: Roi = Roi {
    width: 2000.0,
    height: 2000.0,
};

fn run(scheme: Scheme, seed: u64) -> (Vec<Side>, Vec<f64>, Vec<DVec2>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut s = from_west(scheme, &params(), &mut rng);
    let mut sides = vec![s.side()];
    let mut times = vec![0.0];
    let mut goals = vec![s.goal()];
    for k in 1..=50_000 {
        let t = k as f64 * 0.1;
        if let Some(sw) = s.update(t, DVec2::new(1000.0, 1000.0), &mut rng) {
            sides.push(sw.side);
            times.push(sw.t);
            goals.push(sw.goal);
        }
    }
    (sides, times, goals)
}

#[test]
fn each_scheme_visits_its_sides_on_time_over_5000_s() {
    use Side::*;
    let (sides, times, goals) = run(Scheme::Fixed, 1);
    assert_eq!((sides, times), (vec![East], vec![0.0]));
    assert_eq!(goals[0], DVec2::new(2000.0, 1000.0));

    let (sides, times, goals) = run(Scheme::ToAndFro, 1);
    assert_eq!(sides.len(), 1 + (5000.0f64 / 185.0).floor() as usize);
    for (i, side) in sides.iter().enumerate() {
        assert_eq!(*side, if i % 2 == 0 { East } else { West });
        assert!((times[i] - 185.0 * i as f64).abs() < 1e-9);
    }
    assert_eq!(goals[1], DVec2::new(0.0, 1000.0));

    let (sides, times, _) = run(Scheme::Quarter, 1);
    assert_eq!(&sides[..6], &[South, East, North, West, South, East]);
    assert_eq!(sides.len(), 1 + (5000.0f64 / 130.0).floor() as usize);
    assert!(
        times
            .iter()
            .enumerate()
            .all(|(i, t)| (t - 130.0 * i as f64).abs() < 1e-9)
    );

    let (sides, times, _) = run(Scheme::Composite, 1);
    assert_eq!(
        &sides[..9],
        &[South, East, North, West, East, West, South, East, North]
    );
    let cycle = [130.0, 130.0, 130.0, 130.0, 185.0, 185.0];
    let mut t = 0.0;
    for (i, ti) in times.iter().enumerate() {
        assert!((ti - t).abs() < 1e-9, "switch {i} at {ti}, expected {t}");
        t += cycle[i % 6];
    }
    assert!(t > 5000.0 && t - cycle[(times.len() - 1) % 6] <= 5000.0);
}

#[test]
fn composite_goals_are_seeded_and_lie_on_the_target_side() {
    let (sides, _, a) = run(Scheme::Composite, 7);
    let (_, _, b) = run(Scheme::Composite, 7);
    let (_, _, c) = run(Scheme::Composite, 8);
    assert_eq!(a, b);
    assert_ne!(a, c);
    for (side, g) in sides.iter().zip(&a) {
        assert!(ROI.distance_to_side(*side, *g).abs() < 1e-9);
    }
    // Not all at the midpoint.
    assert!(
        a.iter()
            .zip(&sides)
            .any(|(g, s)| g.distance(ROI.midpoint(*s)) > 50.0)
    );
}

#[test]
fn arrival_switches_early() {
    let mut p = params();
    p.switch_on_arrival = true;
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut s = from_west(Scheme::ToAndFro, &p, &mut rng);
    assert!(
        s.update(10.0, DVec2::new(1000.0, 1000.0), &mut rng)
            .is_none()
    );
    let sw = s
        .update(10.1, DVec2::new(1950.0, 1000.0), &mut rng)
        .unwrap();
    assert!(sw.on_arrival && sw.side == Side::West && sw.t == 10.1);
}

#[test]
fn the_sweep_rule_moves_one_lane_over_each_leg_there_and_back() {
    let f: Vec<f64> = (0..8).map(|k| sweep_fraction(k, 4)).collect();
    assert_eq!(f, [0.125, 0.375, 0.625, 0.875, 0.625, 0.375, 0.125, 0.375]);
    assert_eq!(sweep_fraction(7, 1), 0.5);
    assert_eq!(
        (0..4).map(|k| sweep_fraction(k, 2)).collect::<Vec<_>>(),
        [0.25, 0.75, 0.25, 0.75]
    );
    // To and fro from the west: east, west, east, … each crossing at the
    // next lane's height (the same y on both sides: a straight lane).
    let mut p = params();
    p.to_and_fro_goal = GoalRule::Sweep;
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut s = from_west(Scheme::ToAndFro, &p, &mut rng);
    let mut goals = vec![s.goal()];
    for k in 1..=10_000 {
        if let Some(sw) = s.update(k as f64 * 0.1, DVec2::splat(1000.0), &mut rng) {
            goals.push(sw.goal);
        }
    }
    let want = [
        (2000.0, 250.0),
        (0.0, 750.0),
        (2000.0, 1250.0),
        (0.0, 1750.0),
        (2000.0, 1250.0),
        (0.0, 750.0),
    ];
    for (g, (x, y)) in goals.iter().zip(want) {
        assert!(
            (g.x - x).abs() < 1e-9 && (g.y - y).abs() < 1e-9,
            "{goals:?}"
        );
    }
}
