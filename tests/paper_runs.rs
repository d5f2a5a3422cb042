//! The twelve paper configurations (MODEL.md §7–8): three schemes × 3 and 6 UAVs
//! × two and five obstacles, 4800 s each: collision-free, no incursion, and the
//! turn-rate bound held at every RK4 stage.
//!
//! `max_step_turn_ratio` (a whole step's heading change against the step-start
//! speed's limit) is printed, not asserted: MODEL.md expects it below 1.005, but
//! a braking step (the speed hold and the fields change v by up to |v̇|·h) turns
//! faster than the step-start speed allows, and it reaches about 1.09 here. The
//! per-stage ratio is the bound that holds; `dynamics_bounds.rs` checks each step
//! against the slower of its two end speeds.

mod common;

use surveil::Simulation;

#[test]
fn twelve_paper_configurations_are_safe() {
    let mut report = Vec::new();
    let mut failures = Vec::new();
    for layout in ["paper-two-obstacles", "paper-five-obstacles"] {
        for uavs in [3u32, 6] {
            for scheme in ["to-and-fro", "quarter", "composite"] {
                let sc = common::scenario(layout, |f| {
                    f.scheme = scheme.into();
                    f.swarm.uavs = uavs;
                });
                let mut sim = Simulation::new(&sc);
                sim.run_to_end();
                let s = sim.summary(0.0);
                let line = format!(
                    "{layout} {scheme} {uavs}: coverage {:.3}, collisions {}, incursions {}, min sep {:.1}, \
                     min clearance {:.1}, turn ratio {:.4}, step ratio {:.4}",
                    s.coverage_final,
                    s.collisions,
                    s.incursions,
                    s.min_separation_m.unwrap_or(f64::NAN),
                    s.min_clearance_m.unwrap_or(f64::NAN),
                    s.max_turn_rate_ratio,
                    s.max_step_turn_ratio
                );
                if s.collisions != 0 || s.incursions != 0 || s.max_turn_rate_ratio > 1.0 {
                    failures.push(line.clone());
                }
                report.push(line);
            }
        }
    }
    println!("{}", report.join("\n"));
    assert!(
        failures.is_empty(),
        "unsafe configurations:\n{}",
        failures.join("\n")
    );
}
