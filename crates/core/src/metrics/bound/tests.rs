//! Tests of the freshness bound: a hand-built sweep that comes within 3 % of
//! it (the bound is tight), and its closed form on a steady sweep.

use super::*;
use crate::coverage::CoverageGrid;
use crate::world::{Roi, Side, World};

/// A strip `width` × 150 m of 10 m cells: 15 rows, which a disk of
/// [`RC`] about the middle row's centre covers (centres within Rc count).
fn strip(width: f64) -> World {
    World {
        roi: Roi {
            width,
            height: 150.0,
        },
        entry: Side::West,
        cell: 10.0,
        obstacles: vec![],
    }
}

/// `n` UAVs evenly spaced along the strip's middle row, flying east at `v`
/// and wrapping at its end (a periodic sweep), for `steps` steps of `h`:
/// the grid's time-averaged mean age and largest age, and the ledger fed
/// the unwrapped positions (a wrapped track sees no more than its unwrapped
/// image: the map is a translation piece by piece).
/// Rc just over 70 m: the outer rows' centres, 70 m off the path, lie
/// inside each disk over a chord of 2.4 m, longer than a step (1.5 m), so
/// every step sees them; at 70 m exactly they would be tangent, seen only
/// where a step lands on a cell centre's column. The bound's width,
/// 2 Rc + s = 150.02 m, is then the 15 rows' 150 m.
const RC: f64 = 70.01;

fn periodic_sweep(width: f64, n: usize, v: f64, h: f64, steps: u32) -> (f64, f64, SweepLedger) {
    let world = strip(width);
    let mut grid = CoverageGrid::new(&world);
    let mut ledger = SweepLedger::new(10.0, grid.surveyable());
    let (mut sum, mut peak) = (0.0, 0.0f64);
    let mut wrapped = Vec::new();
    let mut unwrapped = Vec::new();
    for k in 1..=steps {
        unwrapped.clear();
        wrapped.clear();
        for i in 0..n {
            let x = i as f64 * width / n as f64 + v * h * f64::from(k);
            unwrapped.push(DVec2::new(x, 75.0));
            wrapped.push(DVec2::new(x.rem_euclid(width), 75.0));
        }
        grid.stamp(k, &wrapped, RC);
        ledger.observe(&unwrapped, &[], RC);
        sum += grid.mean_age(h);
        peak = peak.max(grid.age_max(h));
    }
    (sum / f64::from(steps), peak, ledger)
}

#[test]
fn a_periodic_sweep_comes_within_three_percent_of_the_bound() {
    // 4 UAVs over 20 km × 150 m at 15 m/s: a revisit every 333 s.
    let (age, peak, ledger) = periodic_sweep(20_000.0, 4, 15.0, 0.1, 40_000);
    let b = ledger.bound(0.1);
    let (ra, rg) = (age / b.age_mean_s, peak / b.unseen_max_s);
    println!(
        "periodic sweep: mean age {age:.1} s / {:.1} s = {ra:.4}, largest age {peak:.1} s / {:.1} s = {rg:.4}",
        b.age_mean_s, b.unseen_max_s
    );
    assert!(
        (1.0..=1.03).contains(&ra),
        "mean age {age} vs bound {}: {ra}",
        b.age_mean_s
    );
    assert!(
        (1.0..=1.03).contains(&rg),
        "largest age {peak} vs bound {}: {rg}",
        b.unseen_max_s
    );
}

#[test]
fn a_steady_sweep_gives_the_closed_form() {
    // One track at a steady v along x: the reach after a lag τ is
    // c + β τ, c = area(B) / A, β = (2r + s) v / A, and the time average
    // over T of ∫ (1 − c − β τ)⁺ dτ, lags cut at the step, is
    // (1 − c)² / (2β) − (1 − c)³ / (6 β² T) for τ* = (1 − c) / β < T.
    let (s, r, v, h) = (10.0, 70.0, 15.0, 0.1);
    let cells = 20_000; // 2 km² of 10 m cells: τ* ≈ 880 s, well inside T
    let mut ledger = SweepLedger::new(s, cells);
    let steps = 60_000;
    for k in 1..=steps {
        ledger.observe(&[DVec2::new(v * h * f64::from(k), 0.0)], &[], r);
    }
    let area = cells as f64 * s * s;
    let c = (std::f64::consts::PI * r * r + 4.0 * r * s + s * s) / area;
    let beta = (2.0 * r + s) * v / area;
    let t = f64::from(steps) * h;
    let closed = (1.0 - c).powi(2) / (2.0 * beta) - (1.0 - c).powi(3) / (6.0 * beta * beta * t);
    let got = ledger.bound(h).age_mean_s;
    assert!((got - closed).abs() / closed < 1e-3, "{got} vs {closed}");
    // The largest age: the first window whose reach is the whole area.
    let g = ((1.0 - c) / (beta * h)).ceil() * h;
    let unseen = ledger.bound(h).unseen_max_s;
    assert!((unseen - g).abs() <= h + 1e-9, "{unseen} vs {g}");
}

#[test]
fn the_bound_follows_the_speed_flown_not_the_cruise() {
    // Twice the distance in the same steps: half the bound, near enough
    // (the start area is the same).
    let run = |v: f64| {
        let mut l = SweepLedger::new(10.0, 20_000);
        for k in 1..=100_000 {
            l.observe(&[DVec2::new(v * 0.1 * f64::from(k), 0.0)], &[], 70.0);
        }
        l.bound(0.1).age_mean_s
    };
    let (slow, fast) = (run(10.0), run(20.0));
    assert!((slow / fast - 2.0).abs() < 0.1, "{slow} vs {fast}");
}

#[test]
fn a_slot_added_begins_a_track_and_none_observed_bounds_nothing() {
    let mut l = SweepLedger::new(10.0, 100);
    assert_eq!(l.bound(0.1), Bound::default());
    l.observe(&[DVec2::ZERO], &[], 70.0);
    l.observe(&[DVec2::ZERO, DVec2::new(500.0, 0.0)], &[], 70.0);
    assert_eq!(l.tracks, 2);
    // The new slot's position is no chord: nothing was flown.
    assert_eq!(l.length, vec![0.0, 0.0]);
    // A slot dropped ends nothing and adds no track.
    l.observe(&[DVec2::new(3.0, 4.0)], &[], 70.0);
    assert_eq!((l.tracks, l.length[2]), (2, 5.0));
}
