//! The cell-based baseline (MODEL.md §6): its targets are never blocked cells,
//! a covered target's age resets, and it flies as safely as the other schemes.

mod common;

use surveil::Simulation;

#[test]
fn targets_are_never_blocked_and_covered_targets_get_younger() {
    let sc = common::scenario("paper-five-obstacles", |f| {
        f.scheme = "cell-based".into();
        f.duration_s = 1500.0;
    });
    let mut sim = Simulation::new(&sc);
    let n = sc.uavs();
    let mut picked: Vec<Option<(usize, f64)>> = vec![None; n];
    let (mut finished, mut younger) = (0, 0);
    while !sim.finished() {
        let dropped_before = sim.planner().unwrap().counts().1;
        sim.step();
        let planner = sim.planner().unwrap();
        let grid = sim.coverage().unwrap();
        let dropped = planner.counts().1 > dropped_before;
        for (i, slot) in picked.iter_mut().enumerate() {
            let now = planner.target(i);
            if let Some(c) = now {
                assert!(planner.is_open(c), "UAV {i} targets closed cell {c}");
                let centre = planner.centre(c);
                assert!(
                    sc.world.obstacles.iter().all(|o| !o.contains(centre)),
                    "UAV {i} targets cell {c}, whose centre is inside an obstacle"
                );
            }
            match (*slot, now) {
                (Some((c, age)), now) if now != Some(c) => {
                    if !dropped {
                        finished += 1;
                        younger += usize::from(planner.age(c, grid, sc.dt) < age);
                    }
                    *slot = now.map(|c| (c, planner.age(c, grid, sc.dt)));
                }
                (None, Some(c)) => *slot = Some((c, planner.age(c, grid, sc.dt))),
                _ => {}
            }
        }
    }
    assert!(finished > 50, "only {finished} targets finished");
    // A finished target was reached or half-covered this step: its mean age dropped.
    assert!(
        younger as f64 >= 0.95 * finished as f64,
        "{younger} of {finished} finished targets got younger"
    );
    let s = sim.summary(0.0);
    assert_eq!(s.collisions, 0);
    assert_eq!(s.incursions, 0);
    assert!(s.coverage_final > 0.5);
}

#[test]
fn a_coarse_cell_wholly_under_the_disks_has_age_zero() {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.scheme = "cell-based".into();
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
                assert_eq!(planner.age(c, grid, sc.dt), 0.0, "cell {c}");
                whole += 1;
            } else if planner.age(c, grid, sc.dt) > 0.0 {
                aged += 1;
            }
        }
    }
    assert!(whole > 10 && aged > 10, "{whole} whole, {aged} aged");
}
