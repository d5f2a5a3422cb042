//! The large-swarm paths against the direct ones: the held formation field
//! within its bound, the pair list against the grid, sensing in parts against
//! one pass (unit tests: they reach the implementation's types).

use crate::scenario::stress;
use crate::sim::{SimOptions, Simulation};
use crate::{Scenario, ScenarioFile};

fn stress_scenario(n: usize, edit: impl FnOnce(&mut ScenarioFile)) -> Scenario {
    let mut f = ScenarioFile::from_toml(&stress::toml(n), "stress").unwrap();
    edit(&mut f);
    Scenario::from_file(&f, "stress").unwrap_or_else(|e| panic!("{e}"))
}

/// The largest gap, over every UAV and step of a 300-UAV run, between the
/// formation field the step flew with (held since the UAV's last refresh) and
/// the exact field at the same positions; and the largest exact field.
fn held_formation_error(refresh_m: f64, steps: usize) -> (f64, f64) {
    use crate::swarm::fields::Forces;
    use crate::swarm::large_swarm::formation_near;
    use crate::swarm::neighbours::NeighbourGrid;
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
    use crate::metrics::SafetyMonitor;
    use crate::swarm::large_swarm::PairList;
    use crate::swarm::neighbours::NeighbourGrid;
    use crate::world::ObstacleIndex;
    use glam::DVec2;
    use rand::{Rng, SeedableRng};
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
        by_grid.observe_positions(&pos, &[], None, &sc.world, &index, &[], t, &mut events_grid);
        by_list.observe_positions(
            &pos,
            &[],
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
        .filter(|e| matches!(e, crate::metrics::EventKind::NearMiss { .. }))
        .count();
    assert!(near > 100, "near misses happened: {near}");
    assert!(by_grid.separation.collisions > 0, "collisions happened too");
    assert_eq!(by_grid.separation.collisions, by_list.separation.collisions);
}

#[test]
fn sensing_in_parts_lists_what_one_pass_lists() {
    use crate::coverage::Task;
    use crate::swarm::sensing::{Sensed, Sight};
    use crate::world::ObstacleIndex;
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
        heights: None,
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
