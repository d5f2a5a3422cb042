//! Speed and turn-rate bounds at every step of long runs with random goals, and
//! determinism of whole runs.

mod common;

use surveil::Simulation;

#[test]
fn bounds_hold_at_every_step_of_a_long_random_run() {
    for seed in [3u64, 11] {
        let sc = common::scenario("paper-five-obstacles", |f| {
            f.seed = seed;
            f.duration_s = 3000.0;
            f.swarm.uavs = Some(5);
        });
        let d = sc.dynamics;
        let mut sim = Simulation::new(&sc);
        let mut prev = sim.states().to_vec();
        while !sim.finished() {
            sim.step();
            for (s, p) in sim.states().iter().zip(&prev) {
                assert!(
                    s.v >= d.min_speed - 1e-12 && s.v <= d.max_speed + 1e-12,
                    "speed {}",
                    s.v
                );
                let dtheta = surveil::world::wrap_angle(s.theta - p.theta);
                // Each RK4 stage turns at most at the limit of its own speed, so a whole
                // step stays within the limit of the slower of its two end speeds.
                let slower = p.v.min(s.v).clamp(d.min_speed, d.max_speed);
                let limit = d.max_turn_rate(slower);
                assert!(
                    (dtheta / sc.dt).abs() <= limit * 1.005,
                    "turn rate {} > {limit}",
                    dtheta / sc.dt
                );
            }
            prev = sim.states().to_vec();
        }
        let s = sim.summary(0.0);
        assert!(
            s.max_turn_rate_ratio <= 1.0 && s.max_turn_rate_ratio > 0.99,
            "{}",
            s.max_turn_rate_ratio
        );
    }
}

#[test]
fn same_scenario_and_seed_give_identical_summaries() {
    let run = |seed| {
        let sc = common::scenario("paper-two-obstacles", |f| {
            f.seed = seed;
            f.duration_s = 1200.0;
        });
        let mut sim = Simulation::new(&sc);
        sim.run_to_end();
        (
            sim.summary(0.0),
            sim.samples().to_vec(),
            sim.states().to_vec(),
        )
    };
    let (a, b, c) = (run(5), run(5), run(6));
    assert_eq!(a, b);
    assert_ne!(a.0, c.0, "another seed draws other composite goals");
}

#[test]
fn a_fixed_field_parks_the_swarm_on_the_far_side() {
    // The conventional field drives the swarm to the opposite side and keeps it there:
    // coverage stalls far below the altered schemes'.
    let cov = |scheme: &str| {
        let sc = common::scenario("paper-two-obstacles", |f| {
            f.scheme = scheme.into();
            f.duration_s = 2400.0;
        });
        let mut sim = Simulation::new(&sc);
        sim.run_to_end();
        sim.summary(0.0).coverage_final
    };
    let (fixed, quarter) = (cov("fixed"), cov("quarter"));
    assert!(fixed < 0.75 * quarter, "fixed {fixed} vs quarter {quarter}");
}
