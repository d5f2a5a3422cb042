//! Large swarms: the threaded step gives the same bits as the serial one, and
//! the neighbour-grid paths agree with the all-pairs ones where they overlap.

use std::sync::Arc;
use surveil_core::driver::threads::Threads;
use surveil_core::scenario::stress;
use surveil_core::sim::{SimOptions, Simulation};
use surveil_core::{Scenario, ScenarioFile};

fn stress_scenario(n: usize, edit: impl FnOnce(&mut ScenarioFile)) -> Scenario {
    let mut f = ScenarioFile::from_toml(&stress::toml(n), "stress").unwrap();
    edit(&mut f);
    Scenario::from_file(&f, "stress").unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn parallel_and_serial_steps_are_identical_after_1000_steps() {
    let sc = stress_scenario(400, |_| {});
    let mut serial = Simulation::with_options(&sc, SimOptions { coverage: true });
    let mut threaded = Simulation::with_options(&sc, SimOptions { coverage: true });
    // Chunks of 100 UAVs, so that 400 really run on three threads.
    let exec = Threads::with_min_chunk(3, 100);
    assert_eq!(surveil_core::sim::Executor::chunks(&exec, 400), 3);
    threaded.set_executor(Arc::new(exec));
    for _ in 0..1000 {
        serial.step();
        threaded.step();
    }
    assert_eq!(serial.states(), threaded.states());
    let (a, b) = (serial.summary(), threaded.summary());
    assert_eq!(a.to_json(), b.to_json());
    assert_eq!(serial.events().len(), threaded.events().len());
    // The swarm really moved and interacted, so the comparison meant something.
    assert!(a.cover.coverage_final > 0.1);
    assert!(a.safety.min_separation_m.unwrap() < 150.0);
}

#[test]
fn a_large_swarm_keeps_its_safety_record_through_the_grid() {
    // 400 UAVs in 2 km: the safety monitor's grid path. Collisions and
    // separation agree with a brute-force check of the final positions.
    let sc = stress_scenario(400, |f| f.duration_s = 60.0);
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    let pos: Vec<_> = sim.states().iter().map(|s| s.pos()).collect();
    let mut brute = f64::INFINITY;
    for a in 0..pos.len() {
        for b in a + 1..pos.len() {
            brute = brute.min(pos[a].distance(pos[b]));
        }
    }
    let now = sim.samples().last().unwrap().min_separation_m;
    assert!((now - brute).abs() < 1e-9, "{now} vs {brute}");
    let s = sim.summary();
    assert!(s.safety.min_separation_m.unwrap() <= now);
}

#[test]
fn formation_range_changes_only_large_swarms() {
    // Up to 64 UAVs the range is not used: all pairs, as docs/MODEL.md writes it.
    let run = |n: u32, range: f64| {
        let mut f = surveil_core::scenario::builtin::default_file();
        f.swarm.uavs = Some(n);
        f.swarm.spacing_m = Some(25.0);
        f.duration_s = 120.0;
        f.fields.formation_range_m = Some(range);
        let sc = Scenario::from_file(&f, "t").unwrap();
        let mut sim = Simulation::new(&sc);
        sim.run_to_end();
        sim.states().to_vec()
    };
    assert_eq!(run(6, 500.0), run(6, 5000.0));
    assert_ne!(run(70, 500.0), run(70, 5000.0));
}

/// The largest gap, over every UAV and step of a 300-UAV run, between the
/// formation field the step flew with (held since the UAV's last refresh) and
/// the exact field at the same positions; and the largest exact field.
fn held_formation_error(refresh_m: f64, steps: usize) -> (f64, f64) {
    use surveil_core::swarm::fields::Forces;
    use surveil_core::swarm::large_swarm::formation_near;
    use surveil_core::swarm::neighbours::NeighbourGrid;
    let sc = stress_scenario(300, |f| f.fields.formation_refresh_m = refresh_m);
    let mut sim = Simulation::with_options(&sc, SimOptions { coverage: false });
    let (mut grid, mut exact) = (NeighbourGrid::default(), Vec::new());
    let (mut worst, mut largest) = (0.0f64, 0.0f64);
    for _ in 0..steps {
        sim.step();
        let frame = sim.frame(false);
        let pos: Vec<_> = frame.states.iter().map(|s| s.pos()).collect();
        exact.clear();
        exact.resize(pos.len(), Forces::default());
        grid.rebuild(&pos, sc.fields.safe_radius_m);
        formation_near(&pos, &sc.fields, &grid, 0, &mut exact, |_| true);
        for (held, exact) in frame.forces.iter().zip(&exact) {
            worst = worst.max((held.formation - exact.formation).length());
            largest = largest.max(exact.formation.length());
        }
    }
    (worst, largest)
}

#[test]
fn the_held_formation_field_of_large_swarms_stays_within_its_bound() {
    let sc = stress_scenario(300, |_| {});
    let (k_f, d) = (sc.fields.formation_gain, sc.fields.formation_refresh_m);
    // Between two refreshes each neighbour's offset q = p_j − p_i moves by at
    // most 2 d (both UAVs fly at most d), and the pair term
    // (1 − R_f/|q|) q is 1-Lipschitz beyond R_f: the mean over the neighbours
    // moves by at most 2 k_f d, plus what neighbours crossing the range's
    // edge add (each at most k_f (range − R_f) / m_i, with m_i near 200 here,
    // and rare): the run stays within 2 k_f d.
    let bound = 2.0 * k_f * d;
    let (worst, largest) = held_formation_error(d, 600);
    eprintln!("refresh {d} m: worst {worst:.5} m/s² of {largest:.4}, bound {bound:.5}");
    assert!(worst <= bound, "{worst} > {bound}");
    assert!(worst > 0.0, "the field was held, so it differs somewhere");
    // Recomputed every step, it is exact.
    assert_eq!(held_formation_error(0.0, 100).0, 0.0);
    // Held ten times as long, it leaves the bound: the check can fail.
    assert!(held_formation_error(10.0 * d, 600).0 > bound);
}

#[test]
fn the_safety_monitor_finds_the_same_pairs_in_the_pair_list_as_in_its_grid() {
    use glam::DVec2;
    use rand::{Rng, SeedableRng};
    use surveil_core::metrics::SafetyMonitor;
    use surveil_core::swarm::large_swarm::PairList;
    use surveil_core::swarm::neighbours::NeighbourGrid;
    use surveil_core::world::ObstacleIndex;
    // 300 UAVs packed into 600 m, each moving at most `per_step` a step, the
    // pair list prepared at each step's start as the simulation does; the
    // monitor sees the step's end positions.
    let sc = stress_scenario(300, |_| {});
    let index = ObstacleIndex::new(&sc.world.obstacles);
    let (safe, per_step, steps) = (50.0, 1.4, 5);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let mut pos: Vec<DVec2> = (0..300)
        .map(|_| DVec2::new(rng.random_range(0.0..600.0), rng.random_range(0.0..600.0)))
        .collect();
    let (mut grid, mut list) = (NeighbourGrid::default(), PairList::default());
    let mut by_grid = SafetyMonitor::new(pos.len(), 5.0, safe);
    let mut by_list = SafetyMonitor::new(pos.len(), 5.0, safe);
    let (mut events_grid, mut events_list) = (Vec::new(), Vec::new());
    for step in 0..2000 {
        grid.rebuild(&pos, safe);
        list.prepare(&grid, &pos, safe, per_step, steps);
        for p in &mut pos {
            // Up to the full step length, mostly along a persistent drift.
            let a = rng.random_range(0.0..std::f64::consts::TAU);
            *p += DVec2::from_angle(a) * per_step * rng.random_range(0.0..1.0f64).sqrt();
        }
        let t = step as f64 * 0.1;
        by_grid.observe_positions(&pos, None, &sc.world, &index, &[], t, &mut events_grid);
        by_list.observe_positions(
            &pos,
            Some(
                list.covering(pos.len())
                    .expect("the list serves this swarm"),
            ),
            &sc.world,
            &index,
            &[],
            t,
            &mut events_list,
        );
        assert_eq!(
            by_grid.separation.now, by_list.separation.now,
            "step {step}"
        );
        assert!(
            format!("{events_grid:?}") == format!("{events_list:?}"),
            "step {step}: {} events from the grid, {} from the list",
            events_grid.len(),
            events_list.len()
        );
    }
    let near = events_grid
        .iter()
        .filter(|e| matches!(e, surveil_core::metrics::EventKind::NearMiss { .. }))
        .count();
    assert!(near > 100, "near misses happened: {near}");
    assert!(by_grid.separation.collisions > 0, "collisions happened too");
    assert_eq!(by_grid.separation.collisions, by_list.separation.collisions);
}

#[test]
fn sensing_in_parts_lists_what_one_pass_lists() {
    use surveil_core::coverage::Task;
    use surveil_core::swarm::sensing::{Sensed, Sight};
    use surveil_core::world::ObstacleIndex;
    // 400 UAVs among stress-10k's obstacles, flown a while so that headings
    // vary and many sectors hold an obstacle.
    let sc = stress_scenario(400, |_| {});
    let mut sim = Simulation::new(&sc);
    for _ in 0..300 {
        sim.step();
    }
    let states = sim.states();
    let index = ObstacleIndex::new(&sc.world.obstacles);
    let obstacles = &sc.world.obstacles;
    let sight = Sight {
        obstacles,
        index: &index,
        params: &sc.sensing,
        active: &[],
    };
    let mut one = Sensed::default();
    one.update(states, sight);
    let sensing = (0..states.len()).filter(|&i| !one.of(i).is_empty()).count();
    assert!(sensing > 20, "{sensing} UAVs sense an obstacle");
    // The jobs run backwards: their order must not matter.
    let backwards = |jobs: &mut [Task<'_>]| jobs.iter_mut().rev().for_each(|job| job());
    let mut parts = Sensed::default();
    for k in [7, 2, 3, 1, 400, 999, 5] {
        parts.update_in_parts(states, sight, k, &backwards);
        for i in 0..states.len() {
            assert_eq!(one.of(i), parts.of(i), "{k} parts, UAV {i}");
        }
        assert!(parts.of(states.len()).is_empty());
    }
}
