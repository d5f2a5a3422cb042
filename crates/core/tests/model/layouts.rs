//! The collision record over random obstacle layouts: 200 layouts of 3 to 8
//! random convex obstacles, 6 UAVs, composite scheme, 1200 s each. Every layout
//! must end with no UAV–UAV collision and no obstacle incursion; a failing
//! layout is printed in full so that it can be kept as a regression scenario.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use surveil_core::scenario::file::ObstacleFile;
use surveil_core::{Scenario, ScenarioFile, Simulation};

fn layout(seed: u64) -> Option<ScenarioFile> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut f = ScenarioFile::from_toml("name = \"random-layout\"", "random").ok()?;
    f.seed = seed;
    f.duration_s = 1200.0;
    let n = rng.random_range(3..=8);
    for k in 0..n {
        // A random convex polygon: points on an ellipse, rotated.
        let (cx, cy) = (
            rng.random_range(400.0..1800.0),
            rng.random_range(200.0..1800.0),
        );
        let (a, b) = (rng.random_range(30.0..140.0), rng.random_range(30.0..140.0));
        let rot: f64 = rng.random_range(0.0..3.2);
        let m = rng.random_range(3..=7);
        let vertices = (0..m)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / m as f64;
                let (x, y) = (a * t.cos(), b * t.sin());
                [
                    cx + x * rot.cos() - y * rot.sin(),
                    cy + x * rot.sin() + y * rot.cos(),
                ]
            })
            .collect();
        f.obstacles.push(ObstacleFile {
            name: format!("r{k}"),
            vertices,
            height_m: None,
            top_m: None,
            floor_m: None,
        });
    }
    Some(f)
}

#[test]
fn two_hundred_random_layouts_are_collision_free() {
    let mut flown = 0;
    let mut failures = Vec::new();
    let mut seed = 0;
    while flown < 200 {
        seed += 1;
        let Some(f) = layout(seed) else { continue };
        // Layouts whose obstacles overlap the start line are rejected by validation: skip them.
        let Ok(sc) = Scenario::from_file(&f, "random") else {
            continue;
        };
        flown += 1;
        let mut sim = Simulation::new(&sc);
        sim.run_to_end();
        let s = sim.summary();
        if s.safety.collisions > 0 || s.safety.incursions > 0 {
            failures.push(format!(
                "seed {seed}: {} collisions, {} incursions, min sep {:?}, min clearance {:?}\n{}",
                s.safety.collisions,
                s.safety.incursions,
                s.safety.min_separation_m,
                s.safety.min_clearance_m,
                f.to_toml()
            ));
        }
    }
    println!("{flown} random layouts flown, {} unsafe", failures.len());
    assert!(
        failures.is_empty(),
        "{} of {flown} layouts unsafe:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
