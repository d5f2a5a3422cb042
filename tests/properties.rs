//! Property tests: random valid scenarios (random polygons, swarm sizes and
//! parameters) step 1,000 times without a panic, with finite state and the
//! speed and turn-rate bounds held.

use proptest::prelude::*;
use surveil::scenario::file::ObstacleFile;
use surveil::{Scenario, ScenarioFile, Simulation};

/// A random star-shaped (so simple) polygon about `(cx, cy)`.
fn polygon() -> impl Strategy<Value = Vec<[f64; 2]>> {
    (
        600.0..1800.0f64,
        200.0..1800.0f64,
        3usize..9,
        prop::collection::vec(20.0..120.0f64, 9),
        0.0..std::f64::consts::TAU,
    )
        .prop_map(|(cx, cy, n, radii, phase)| {
            (0..n)
                .map(|k| {
                    let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
                    [cx + radii[k] * a.cos(), cy + radii[k] * a.sin()]
                })
                .collect()
        })
}

fn scenario() -> impl Strategy<Value = Scenario> {
    (
        1u32..9,
        prop::collection::vec(polygon(), 0..6),
        5.0..20.0f64,
        40.0..110.0f64,
        15.0..40.0f64,
        prop::sample::select(vec!["fixed", "to-and-fro", "quarter", "composite"]),
        any::<u64>(),
        prop::sample::select(vec!["sector", "omni"]),
    )
        .prop_filter_map(
            "valid scenarios only",
            |(uavs, polys, speed, rc, bank, scheme, seed, sensing)| {
                let mut f: ScenarioFile =
                    ScenarioFile::from_toml("name = \"prop\"", "prop").ok()?;
                f.swarm.uavs = uavs;
                f.swarm.speed_mps = speed;
                f.swarm.bank_max_deg = bank;
                f.sensing.rc_m = rc;
                f.sensing.obstacle_sensing = sensing.into();
                f.scheme = scheme.into();
                f.seed = seed;
                f.duration_s = 100.0;
                // Speeds above the default time step's limit need a shorter step.
                f.dt_s = 0.05;
                f.obstacles = polys
                    .into_iter()
                    .map(|vertices| ObstacleFile {
                        name: String::new(),
                        vertices,
                    })
                    .collect();
                Scenario::from_file(&f, "prop").ok()
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn random_scenarios_step_safely(sc in scenario()) {
        let d = sc.dynamics;
        let mut sim = Simulation::new(&sc);
        for _ in 0..1000 {
            sim.step();
            for s in sim.states() {
                prop_assert!(s.v.is_finite() && s.theta.is_finite() && s.x.is_finite() && s.y.is_finite(), "{s:?}");
                prop_assert!(s.v >= d.min_speed - 1e-9 && s.v <= d.max_speed + 1e-9, "speed {}", s.v);
            }
        }
        let summary = sim.summary(0.0);
        prop_assert!(summary.max_turn_rate_ratio <= 1.0 + 1e-12);
        prop_assert!(summary.coverage_final.is_finite() && summary.sensed_area_mean_m2.is_finite());
    }
}
