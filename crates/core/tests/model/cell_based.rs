//! The cell-based reference (docs/MODEL.md §6), checked from outside the
//! planner. Under the first reconstruction's readings: every target it hands
//! out is an open cell no other UAV holds; a target is given up only when the
//! finish rule holds, measured from the UAVs' positions and the cells'
//! centres alone, or after its deadline (and is then barred for τ_age); and
//! it flies as safely as the other schemes. Under the fitted profile's (the
//! default): no collision field, no obstacle field, and two UAVs may hold
//! one cell.

use crate::common;

use glam::DVec2;
use surveil_core::Simulation;
use surveil_core::scenario::profile::Profile;

#[test]
fn targets_follow_the_planner_rules_measured_from_the_positions() {
    let recon = Profile::builtin("reconstruction").unwrap().unwrap();
    let mut f = recon
        .apply(&common::file("paper-five-obstacles", |_| {}))
        .unwrap();
    f.scheme = surveil_core::Scheme::CellBased;
    f.duration_s = 1500.0;
    let sc = surveil_core::Scenario::from_file(&f, "paper-five-obstacles").unwrap();
    let (w, h) = (sc.world().roi.width, sc.world().roi.height);
    let rc = sc.sensing().rc_m;
    let side = DVec2::new(w / (w / rc).round(), h / (h / rc).round());
    let reach = 0.5 * side.x.min(side.y);
    let cell = sc.world().cell;
    let fine_centre = |k: u32| {
        let nx = (w / cell).ceil() as u32;
        DVec2::new(
            (f64::from(k % nx) + 0.5) * cell,
            (f64::from(k / nx) + 0.5) * cell,
        )
    };
    let p = sc.cells();
    let mut sim = Simulation::new(&sc);
    let n = sc.uavs();
    // Each UAV's target: (cell, picked at, distance at the pick).
    let mut held: Vec<Option<(usize, f64, f64)>> = vec![None; n];
    let mut barred: Vec<(usize, f64)> = Vec::new();
    let (mut finished, mut dropped) = (0, 0);
    while !sim.finished() {
        sim.step();
        let t = sim.time();
        let planner = sim.planner().unwrap();
        let pos: Vec<DVec2> = sim.states().iter().map(|s| s.pos()).collect();
        for i in 0..n {
            let now = planner.target(i);
            if let Some((c, picked, d0)) = held[i]
                && now != Some(c)
            {
                // Given up: done by the rule, seen from outside, or past its deadline.
                let members = planner.members(c);
                let seen = members
                    .iter()
                    .filter(|&&k| pos.iter().any(|q| q.distance(fine_centre(k)) <= rc))
                    .count();
                let done = pos[i].distance(planner.centre(c)) <= reach
                    || seen as f64 >= p.cover_fraction * members.len() as f64;
                if done {
                    finished += 1;
                } else {
                    let deadline = picked
                        + p.timeout_factor * d0 / sc.dynamics().cruise_speed
                        + p.timeout_slack_s;
                    assert!(
                        t > deadline,
                        "UAV {i} gave up cell {c} at {t} before its deadline {deadline}"
                    );
                    barred.push((c, t + sc.metrics().age_threshold_s));
                    dropped += 1;
                }
            }
            if let Some(c) = now {
                if held[i].map(|h| h.0) != Some(c) {
                    held[i] = Some((c, t, pos[i].distance(planner.centre(c))));
                    assert!(
                        !barred.iter().any(|&(b, until)| b == c && t < until),
                        "UAV {i} picked cell {c}, barred after a drop"
                    );
                }
                assert!(planner.is_open(c), "UAV {i} targets closed cell {c}");
                let centre = planner.centre(c);
                assert!(
                    sc.world().obstacles.iter().all(|o| !o.contains(centre)),
                    "UAV {i} targets cell {c}, whose centre is inside an obstacle"
                );
                assert!(
                    (0..n).all(|j| j == i || planner.target(j) != Some(c)),
                    "two UAVs hold cell {c}"
                );
            } else {
                held[i] = None;
            }
        }
    }
    assert!(finished > 50, "only {finished} targets finished");
    println!("{finished} targets finished, {dropped} dropped");
    assert_eq!(
        dropped as u64,
        sim.planner().unwrap().counts().1,
        "every drop was seen as one"
    );
    let s = sim.summary();
    assert_eq!(s.safety.collisions, 0);
    assert_eq!(s.safety.incursions, 0);
    assert!(s.cover.coverage_final > 0.5);
}

#[test]
fn the_fitted_reading_has_no_spacing_no_obstacle_field_and_independent_choices() {
    let sc = common::scenario("paper-five-obstacles", |f| {
        f.scheme = surveil_core::Scheme::CellBased;
        f.duration_s = 1500.0;
    });
    let c = sc.cells();
    assert!(c.repick_every_step && c.shared_targets && !c.uav_repulsion && !c.obstacle_avoidance);
    let mut sim = Simulation::new(&sc);
    let (mut shared, mut sensed_steps) = (0, 0);
    while !sim.finished() {
        sim.step();
        let frame = sim.frame(false);
        for f in &frame.forces {
            assert_eq!(f.collision, DVec2::ZERO);
            assert_eq!(f.obstacle, DVec2::ZERO);
        }
        sensed_steps += frame.sensed.iter().filter(|s| !s.is_empty()).count();
        let planner = sim.planner().unwrap();
        let n = sc.uavs();
        let targets: Vec<_> = (0..n).filter_map(|i| planner.target(i)).collect();
        if (0..targets.len()).any(|i| targets[i + 1..].contains(&targets[i])) {
            shared += 1;
        }
    }
    // The fields are off, not the sensing: obstacles were in view, and the
    // UAVs chose alike often.
    assert!(sensed_steps > 0, "no obstacle was ever sensed");
    assert!(
        shared > 100,
        "two UAVs held one cell in only {shared} steps"
    );
    // The same reference with the obstacle field on flies otherwise.
    let avoiding = common::scenario("paper-five-obstacles", |f| {
        f.scheme = surveil_core::Scheme::CellBased;
        f.duration_s = 1500.0;
        f.cells.obstacle_avoidance = true;
    });
    let mut other = Simulation::new(&avoiding);
    other.run_to_end();
    assert_ne!(other.states(), sim.states());
}

#[test]
fn a_coarse_cell_wholly_under_the_disks_has_age_zero() {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.scheme = surveil_core::Scheme::CellBased;
        f.duration_s = 600.0;
        f.sensing.rc_m = 100.0;
    });
    let mut sim = Simulation::new(&sc);
    let (mut whole, mut aged) = (0, 0);
    while !sim.finished() {
        sim.step();
        let (planner, grid) = (sim.planner().unwrap(), sim.coverage().unwrap());
        for c in 0..planner.len() {
            let m = planner.members(c);
            if m.iter().all(|&k| grid.inside_now(k as usize)) {
                assert_eq!(planner.age(c, grid, sc.dt()), 0.0, "cell {c}");
                whole += 1;
            } else if planner.age(c, grid, sc.dt()) > 0.0 {
                aged += 1;
            }
        }
    }
    assert!(whole > 10 && aged > 10, "{whole} whole, {aged} aged");
}
