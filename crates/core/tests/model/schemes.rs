//! Why the field must be altered: the conventional fixed field parks the
//! swarm where an altered one keeps covering.

use crate::common;

use surveil_core::Simulation;

#[test]
fn a_fixed_field_parks_the_swarm_on_the_far_side() {
    // The conventional field drives the swarm to the opposite side and keeps it there:
    // coverage stalls far below the altered schemes'.
    let cov = |scheme: &str| {
        let sc = common::scenario("paper-two-obstacles", |f| {
            f.scheme = surveil_core::named::Named::parse(scheme).unwrap();
            f.duration_s = 2400.0;
        });
        let mut sim = Simulation::new(&sc);
        sim.run_to_end();
        sim.summary().cover.coverage_final
    };
    let (fixed, quarter) = (cov("fixed"), cov("quarter"));
    assert!(fixed < 0.75 * quarter, "fixed {fixed} vs quarter {quarter}");
}
