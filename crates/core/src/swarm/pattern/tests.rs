//! Tests of the planned patterns' geometry: Dubins turns against their
//! closed forms, closed paths, every cell within a footprint of the path,
//! obstacles kept at the margin, strips of equal area.

use super::*;
use crate::world::Roi;
use std::f64::consts::PI;

fn region(w: f64, h: f64) -> Region {
    Region::whole(Roi {
        width: w,
        height: h,
    })
}

fn square(name: &str, x: f64, y: f64, half: f64) -> Obstacle {
    Obstacle::new(
        name,
        &[
            [x - half, y - half],
            [x + half, y - half],
            [x + half, y + half],
            [x - half, y + half],
        ],
    )
    .unwrap()
}

fn params() -> PlanParams {
    PlanParams {
        spacing: 140.0,
        turn_radius: 40.0,
        margin: 60.0,
        step: 2.0,
    }
}

fn length(pts: &[DVec2]) -> f64 {
    pts.windows(2).map(|w| w[0].distance(w[1])).sum()
}

#[test]
fn a_u_turn_is_a_half_circle_or_two_quarters_and_a_straight() {
    for (r, d) in [(40.0, 80.0), (40.0, 280.0), (70.0, 300.0)] {
        let t = turn(DVec2::ZERO, 0.0, DVec2::new(0.0, d), PI, r, 0.5);
        // LSL: a quarter circle, d − 2r straight, a quarter circle.
        let exact = PI * r + (d - 2.0 * r);
        assert!(
            (length(&t) - exact).abs() < 0.01 * exact,
            "r {r} d {d}: {} vs {exact}",
            length(&t)
        );
        assert!(t.first().unwrap().distance(DVec2::ZERO) < 1e-6);
        assert!(t.last().unwrap().distance(DVec2::new(0.0, d)) < 1e-6);
        // Never farther out than the turn's radius beyond the pass's end.
        assert!(t.iter().all(|p| p.x <= r + 1e-6 && p.x >= -1e-6), "{t:?}");
    }
}

#[test]
fn a_turn_to_the_same_line_reversed_is_a_bulb_longer_than_a_circle() {
    // Passes 0 m apart (the lawnmower's turn back onto its last pass): no
    // path of radius r is shorter than the circle of radius r.
    let t = turn(DVec2::ZERO, 0.0, DVec2::ZERO, PI, 40.0, 0.5);
    assert!(length(&t) > 2.0 * PI * 40.0 * 0.99, "{}", length(&t));
}

#[test]
fn pass_heights_fill_the_region_evenly() {
    let ys = pass_heights(0.0, 2000.0, 140.0, false);
    assert_eq!(ys.len(), 15);
    let w = 2000.0 / 15.0;
    assert!(
        ys.iter()
            .enumerate()
            .all(|(i, &y)| (y - (i as f64 + 0.5) * w).abs() < 1e-9)
    );
    assert_eq!(pass_heights(0.0, 2000.0, 140.0, true).len(), 16);
    assert_eq!(pass_heights(0.0, 50.0, 140.0, true).len(), 2);
}

#[test]
fn the_loop_closes_and_every_cell_is_within_a_footprint_of_it() {
    let reg = region(2000.0, 2000.0);
    let p = params();
    let path = loop_path(&reg, &[], &p);
    // 16 passes of 2 km, 14 turns spanning two spacings, 2 of one.
    let sp = 2000.0 / 16.0;
    let turns = 14.0 * (PI * 40.0 + 2.0 * sp - 80.0) + 2.0 * (PI * 40.0 + sp - 80.0);
    let exact = 16.0 * 2000.0 + turns;
    assert!(
        (path.length() - exact).abs() < 0.01 * exact,
        "{} vs {exact}",
        path.length()
    );
    let pts = path.points();
    assert!(pts.first().unwrap().distance(*pts.last().unwrap()) < 2.5);
    // Every cell centre is within half the spacing (≤ Rc 70 m) of the path.
    for j in 0..200 {
        for i in 0..200 {
            let c = DVec2::new(5.0 + 10.0 * f64::from(i), 5.0 + 10.0 * f64::from(j));
            let s = path.nearest_arc(c, 0.0, f64::INFINITY);
            assert!(path.at(s).distance(c) <= 0.5 * sp + 1e-6, "{c}");
        }
    }
}

#[test]
fn passes_go_around_obstacles_at_the_margin() {
    let reg = region(2000.0, 2000.0);
    let obstacles = [
        square("a", 700.0, 1000.0, 150.0),
        square("b", 1400.0, 600.0, 100.0),
    ];
    let p = params();
    for path in [
        loop_path(&reg, &obstacles, &p),
        sweep_path(&reg, &obstacles, &p),
    ] {
        // Sampled every metre: never nearer an obstacle than the margin.
        let n = path.length().ceil() as usize;
        let nearest = (0..n)
            .map(|k| path.at(k as f64))
            .map(|q| {
                obstacles
                    .iter()
                    .map(|o| o.signed_distance(q))
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(f64::INFINITY, f64::min);
        assert!(nearest >= p.margin - 1e-6, "{nearest}");
    }
}

#[test]
fn a_sweep_flies_each_pass_there_and_back_and_closes() {
    let reg = region(1000.0, 420.0);
    let path = sweep_path(&reg, &[], &params());
    // 3 passes, each flown twice.
    let straight = 6.0 * 1000.0;
    assert!(path.length() > straight && path.length() < straight + 8.0 * 2.0 * PI * 40.0);
    let pts = path.points();
    assert!(pts.first().unwrap().distance(*pts.last().unwrap()) < 2.5);
}

#[test]
fn strips_hold_equal_areas_and_tile_the_region() {
    let reg = region(2000.0, 2000.0);
    let obstacles = [square("a", 500.0, 500.0, 300.0)];
    let strips = equal_strips(&reg, &obstacles, 10.0, 6);
    assert_eq!(strips.len(), 6);
    let total: f64 = strips.iter().map(|s| s.roi.height).sum();
    assert!((total - 2000.0).abs() < 1e-9);
    for w in strips.windows(2) {
        assert!((w[0].origin.y + w[0].roi.height - w[1].origin.y).abs() < 1e-9);
    }
    // Each strip's free area within one row (2000 m × 10 m) of a sixth.
    let free = |s: &Region| {
        let (y0, y1) = (s.origin.y, s.origin.y + s.roi.height);
        let blocked = (y1.min(800.0) - y0.max(200.0)).max(0.0) * 600.0;
        2000.0 * (y1 - y0) - blocked
    };
    let sixth = (2000.0 * 2000.0 - 600.0 * 600.0) / 6.0;
    for s in &strips {
        assert!(
            (free(s) - sixth).abs() <= 2000.0 * 10.0 + 1e-6,
            "{s:?}: {}",
            free(s)
        );
    }
}

#[test]
fn a_closed_path_finds_its_points_again() {
    let path = ClosedPath::new(vec![
        DVec2::ZERO,
        DVec2::new(100.0, 0.0),
        DVec2::new(100.0, 50.0),
        DVec2::new(0.0, 50.0),
        DVec2::ZERO,
    ]);
    assert_eq!(path.length(), 300.0);
    assert!(path.at(120.0).distance(DVec2::new(100.0, 20.0)) < 1e-9);
    assert!(
        path.at(-10.0).distance(DVec2::new(0.0, 10.0)) < 1e-9,
        "modulo the length"
    );
    assert!((path.nearest_arc(DVec2::new(40.0, 55.0), 0.0, 1e9) - 210.0).abs() < 1e-9);
    // Within 20 m (around the loop) of arc 0 only the first and last
    // segments are looked at: the top one, nearer, is left out.
    let s = path.nearest_arc(DVec2::new(40.0, 45.0), 0.0, 20.0);
    assert!((s - 255.0).abs() < 1e-9, "{s}");
}
