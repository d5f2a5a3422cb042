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

/// `advance` on two threads stamps each batch's coverage while the next
/// batch flies: the same summary, samples, events and states as stepping one
/// by one on one thread, with samples inside the pipelined batches.
#[test]
fn pipelined_coverage_gives_the_bits_of_step_by_step() {
    use std::sync::Arc;
    use surveil_core::sim::exec::Threads;
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.duration_s = 900.0;
    });
    let mut serial = Simulation::new(&sc);
    serial.run_to_end();
    let mut piped = Simulation::new(&sc);
    piped.set_executor(Arc::new(Threads::new(2)));
    // Uneven calls: a batch boundary falls inside a call, the end inside the last.
    for n in [1, 3000, 1, 1100, 5000] {
        piped.advance(n);
    }
    assert!(piped.finished());
    assert!(
        piped.pipelined_steps() > 7000,
        "{}",
        piped.pipelined_steps()
    );
    assert_eq!(serial.summary(), piped.summary());
    assert_eq!(serial.samples(), piped.samples());
    assert!(serial.samples().iter().any(|s| s.coverage > 0.3));
    assert_eq!(serial.events(), piped.events());
    assert_eq!(serial.states(), piped.states());
    // One thread, or a grid read by the dynamics, steps one by one.
    let mut one = Simulation::new(&sc);
    one.set_executor(Arc::new(Threads::new(1)));
    one.advance(5000);
    assert_eq!(one.pipelined_steps(), 0);
}
