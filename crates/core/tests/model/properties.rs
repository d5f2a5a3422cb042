//! Property test: random valid scenarios (random polygons, swarm sizes,
//! speeds, bank limits, schemes, sensors, seeds) step 1,000 times, and every
//! step keeps invariants the code does not enforce by clamping, each measured
//! from the outside:
//!
//! - the state stays finite;
//! - every UAV stays within a margin of the ROI (its turn circle at the top
//!   speed, twice, plus R_safe: a swarm that wanders off fails);
//! - the ground speed measured from the positions never exceeds v_max, and
//!   the heading change never exceeds the turn-rate limit of the slower of the
//!   step's two end speeds;
//! - cumulative coverage never falls, the real-time sensed area never exceeds
//!   the disks' total area (each one cell wider), and every cell age lies in
//!   [0, t].
//!
//! proptest draws the cases (the scheme from `Scheme`'s own list, the
//! forward sensor from `ObstacleSensing`'s, the swarm, speeds, bank limits,
//! sensor radii, seeds and polygons from their ranges) with a fixed seed,
//! so a run repeats; a failure is shrunk and named by its values.

use proptest::prelude::*;
use proptest::sample::select;
use proptest::test_runner::{Config, RngAlgorithm, RngSeed};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use strum::VariantArray;
use surveil_core::Scheme;
use surveil_core::scenario::file::ObstacleFile;
use surveil_core::swarm::sensing::ObstacleSensing;
use surveil_core::{Scenario, ScenarioFile, Simulation};

/// A random star-shaped (so simple) polygon.
fn polygon(rng: &mut ChaCha8Rng) -> Vec<[f64; 2]> {
    let (cx, cy) = (
        rng.random_range(600.0..1800.0),
        rng.random_range(200.0..1800.0),
    );
    let n = rng.random_range(3..9);
    let phase = rng.random_range(0.0..std::f64::consts::TAU);
    (0..n)
        .map(|k| {
            let r = rng.random_range(20.0..120.0);
            let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
            [cx + r * a.cos(), cy + r * a.sin()]
        })
        .collect()
}

/// What a case varies.
#[derive(Debug, Clone)]
struct Case {
    scheme: Scheme,
    sensing: ObstacleSensing,
    uavs: u32,
    speed: f64,
    bank_deg: f64,
    rc: f64,
    seed: u64,
    /// Seed of the obstacles' polygons (0 to 5 of them).
    obstacles: (usize, u64),
}

/// Every scheme that flies itself (`external` waits for a caller's goals).
fn flying_schemes() -> Vec<Scheme> {
    Scheme::VARIANTS
        .iter()
        .copied()
        .filter(|s| *s != Scheme::External)
        .collect()
}

fn cases() -> impl Strategy<Value = Case> {
    (
        select(flying_schemes()),
        select(ObstacleSensing::VARIANTS),
        1u32..9,
        5.0..20.0f64,
        15.0..40.0f64,
        40.0..110.0f64,
        any::<u64>(),
        (0usize..6, any::<u64>()),
    )
        .prop_map(
            |(scheme, sensing, uavs, speed, bank_deg, rc, seed, obstacles)| Case {
                scheme,
                sensing,
                uavs,
                speed,
                bank_deg,
                rc,
                seed,
                obstacles,
            },
        )
}

/// The case's scenario, or `None` when validation rejects it (a start too near an obstacle).
fn scenario(c: &Case) -> Option<Scenario> {
    let mut f = ScenarioFile::from_toml("name = \"prop\"", "prop").ok()?;
    f.swarm.uavs = Some(c.uavs);
    f.swarm.speed_mps = c.speed;
    f.swarm.bank_max_deg = c.bank_deg;
    f.sensing.rc_m = c.rc;
    f.sensing.obstacle_sensing = c.sensing;
    f.scheme = c.scheme;
    f.seed = c.seed;
    f.duration_s = 100.0;
    let mut rng = ChaCha8Rng::seed_from_u64(c.obstacles.1);
    f.obstacles = (0..c.obstacles.0)
        .map(|_| ObstacleFile {
            name: String::new(),
            vertices: polygon(&mut rng),
            height_m: None,
            top_m: None,
            floor_m: None,
        })
        .collect();
    Scenario::from_file(&f, "prop").ok()
}

proptest! {
    #![proptest_config(Config {
        cases: 48,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(20261214),
        failure_persistence: None,
        ..Config::default()
    })]

    #[test]
    fn random_scenarios_keep_their_invariants_at_every_step(case in cases()) {
        let sc = scenario(&case);
        prop_assume!(sc.is_some(), "a start too near an obstacle");
        check(&sc.unwrap());
    }
}

/// Flies `sc` 1,000 steps, checking the invariants at each.
fn check(sc: &Scenario) {
    {
        let d = sc.dynamics();
        let h = sc.dt();
        let (w, ht) = (sc.world().roi.width, sc.world().roi.height);
        let margin = 2.0 * 2.0 * d.min_turn_radius(d.max_speed) + sc.fields().safe_radius_m;
        // A cell counts when its centre is in a disk: each disk holds at most
        // the cells of a disk one cell wider.
        let disks =
            sc.uavs() as f64 * std::f64::consts::PI * (sc.sensing().rc_m + sc.world().cell).powi(2);
        let mut sim = Simulation::new(sc);
        let mut prev = sim.states().to_vec();
        let mut coverage = 0.0;
        for step in 1..=1000 {
            if sim.finished() {
                break;
            }
            sim.step();
            let t = sim.time();
            let at = format!("{} {} UAVs, step {step}", sc.scheme(), sc.uavs());
            for (s, p) in sim.states().iter().zip(&prev) {
                assert!(
                    [s.v, s.theta, s.x, s.y].iter().all(|x| x.is_finite()),
                    "{at}: {s:?}"
                );
                assert!(
                    s.x > -margin && s.x < w + margin && s.y > -margin && s.y < ht + margin,
                    "{at}: ({:.0}, {:.0}) is more than {margin:.0} m outside the ROI",
                    s.x,
                    s.y
                );
                let ground = s.pos().distance(p.pos()) / h;
                assert!(
                    ground <= d.max_speed * (1.0 + 1e-9),
                    "{at}: {ground} m/s over the ground, v_max {}",
                    d.max_speed
                );
                let turn = surveil_core::world::wrap_angle(s.theta - p.theta).abs() / h;
                let slower = p.v.min(s.v).clamp(d.min_speed, d.max_speed);
                assert!(
                    turn <= d.max_turn_rate(slower) * 1.005,
                    "{at}: turn rate {turn} > {}",
                    d.max_turn_rate(slower)
                );
            }
            let grid = sim.coverage().unwrap();
            assert!(grid.coverage() >= coverage, "{at}: coverage fell");
            coverage = grid.coverage();
            assert!(
                grid.sensed_area() <= disks,
                "{at}: sensed {} m², the disks hold {disks} m²",
                grid.sensed_area()
            );
            let ages = grid.ages(h);
            assert!(
                ages.iter()
                    .filter(|a| !a.is_nan())
                    .all(|&a| a >= 0.0 && f64::from(a) <= t + 1e-3),
                "{at}: an age outside [0, {t}]"
            );
            prev = sim.states().to_vec();
        }
    }
}
