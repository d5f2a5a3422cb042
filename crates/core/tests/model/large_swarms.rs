//! Large swarms: the threaded step gives the same bits as the serial one, and
//! the neighbour-grid paths agree with the all-pairs ones where they overlap.

use std::sync::Arc;
use surveil_core::scenario::stress;
use surveil_core::sim::exec::Threads;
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
    // Chunks of 100 UAVs, so that 400 really run on three threads: on the
    // pool's workers, and on a scoped thread per chunk.
    let pooled = Threads::with_min_chunk(3, 100);
    assert_eq!(surveil_core::sim::Executor::chunks(&pooled, 400), 3);
    let mut threaded: Vec<Simulation> = [pooled.clone(), pooled.scoped()]
        .into_iter()
        .map(|exec| {
            let mut sim = Simulation::with_options(&sc, SimOptions { coverage: true });
            sim.set_executor(Arc::new(exec));
            sim
        })
        .collect();
    for _ in 0..1000 {
        serial.step();
        threaded.iter_mut().for_each(Simulation::step);
    }
    let a = serial.summary();
    for sim in &threaded {
        assert_eq!(serial.states(), sim.states());
        assert_eq!(a.to_json(), sim.summary().to_json());
        assert_eq!(serial.events().len(), sim.events().len());
    }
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
    // Up to ALL_PAIRS_MAX UAVs the range is not used: all pairs, as docs/MODEL.md writes it.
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
    let large = surveil_core::swarm::ALL_PAIRS_MAX as u32 + 6;
    assert_ne!(run(large, 500.0), run(large, 5000.0));
}
