//! The same scenario and seed give the same run; another seed another.

use crate::common;

use surveil_core::Simulation;

#[test]
fn same_scenario_and_seed_give_identical_summaries() {
    let run = |seed| {
        let sc = common::scenario("paper-two-obstacles", |f| {
            f.seed = seed;
            f.duration_s = 1200.0;
        });
        let mut sim = Simulation::new(&sc);
        sim.run_to_end();
        (sim.summary(), sim.samples().to_vec(), sim.states().to_vec())
    };
    let (a, b, c) = (run(5), run(5), run(6));
    assert_eq!(a, b);
    assert_ne!(a.0, c.0, "another seed draws other composite goals");
}
