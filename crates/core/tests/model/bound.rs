//! Property test of the freshness bound (docs/MODEL.md §9c): no run beats
//! it. proptest draws layouts (0 to 5 random polygons), every scheme that
//! flies itself, seeds, swarm sizes, speeds, Rc, 2D and 3D (hills under a
//! camera), and a loss, a join or neither; each run's time-averaged mean
//! age stays at or above `age_bound_s`, its longest time unseen at or above
//! `revisit_gap_bound_s`, and each time sample's mean age at or above the
//! sample's bound. The bound's tightness (that a bound of zero would fail)
//! is `src/metrics/bound/tests.rs`'s periodic sweep, within 3 %.

use proptest::prelude::*;
use proptest::sample::select;
use proptest::test_runner::{Config, RngAlgorithm, RngSeed};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use strum::VariantArray;
use surveil_core::named::Named;
use surveil_core::{Scenario, ScenarioFile, Scheme, Simulation};

/// How many runs the property draws.
const CASES: u32 = 48;

/// What happens during a case's run.
#[derive(Debug, Clone, Copy)]
enum Incident {
    None,
    /// UAV 0 is lost at 120 s.
    Lose,
    /// A new UAV joins at 120 s.
    Join,
}

#[derive(Debug, Clone)]
struct Case {
    scheme: Scheme,
    uavs: u32,
    speed: f64,
    rc: f64,
    seed: u64,
    obstacles: (usize, u64),
    air: bool,
    incident: Incident,
}

fn cases() -> impl Strategy<Value = Case> {
    let schemes: Vec<Scheme> = Scheme::VARIANTS
        .iter()
        .copied()
        .filter(|s| *s != Scheme::External)
        .collect();
    (
        select(schemes),
        1u32..9,
        5.0..20.0f64,
        40.0..110.0f64,
        // A scenario file's integers are TOML's, i64.
        0..i64::MAX as u64,
        (0usize..6, any::<u64>()),
        any::<bool>(),
        select(vec![Incident::None, Incident::Lose, Incident::Join]),
    )
        .prop_map(
            |(scheme, uavs, speed, rc, seed, obstacles, air, incident)| Case {
                scheme,
                uavs,
                speed,
                rc,
                seed,
                obstacles,
                air,
                incident,
            },
        )
}

/// The case as a scenario file's text.
fn toml(c: &Case) -> String {
    let mut s = format!(
        "name = \"bound\"\nscheme = \"{}\"\nseed = {}\nduration_s = 400.0\n\
         [swarm]\nuavs = {}\nspeed_mps = {}\n[sensing]\nrc_m = {}\n",
        c.scheme.name(),
        c.seed,
        c.uavs,
        c.speed,
        c.rc
    );
    if c.air {
        s += "[altitude]\n[terrain]\nrelief = \"hills\"\nheight_m = 60.0\nseed = 3\n\
              [camera]\nhalf_angle_deg = 45.0\n";
    }
    let mut rng = ChaCha8Rng::seed_from_u64(c.obstacles.1);
    for k in 0..c.obstacles.0 {
        let (cx, cy) = (
            rng.random_range(600.0..1800.0),
            rng.random_range(200.0..1800.0),
        );
        let n = rng.random_range(3..9);
        let vertices: Vec<String> = (0..n)
            .map(|i| {
                let r = rng.random_range(20.0..120.0);
                let a = std::f64::consts::TAU * f64::from(i) / f64::from(n);
                format!("[{}, {}]", cx + r * a.cos(), cy + r * a.sin())
            })
            .collect();
        s += &format!(
            "[[obstacles]]\nname = \"o{k}\"\nvertices = [{}]\n",
            vertices.join(", ")
        );
    }
    match c.incident {
        Incident::None => {}
        Incident::Lose if c.uavs > 1 => {
            s += "[[incidents]]\nat_s = 120.0\nkind = \"lose\"\nuav = 0\n"
        }
        Incident::Lose => {}
        Incident::Join => {
            s += &format!(
                "[[incidents]]\nat_s = 120.0\nkind = \"join\"\nuav = {}\n",
                c.uavs
            )
        }
    }
    s
}

/// The case's scenario, or `None` where the checks refuse it (a start in
/// an obstacle, a scheme that the layout rules out).
fn scenario(c: &Case) -> Option<Scenario> {
    let f = ScenarioFile::from_toml(&toml(c), "bound")
        .map_err(|e| eprintln!("{e}"))
        .ok()?;
    Scenario::from_file(&f, "bound")
        .map_err(|e| eprintln!("{e}"))
        .ok()
}

#[test]
fn no_run_beats_the_bound() {
    let config = Config {
        cases: CASES,
        rng_algorithm: RngAlgorithm::ChaCha,
        rng_seed: RngSeed::Fixed(38),
        failure_persistence: None,
        ..Config::default()
    };
    use std::cell::Cell;
    let (flown, refused) = (Cell::new(0), Cell::new(0));
    // Runs in 3D, with a loss, with a join: each kind must be drawn.
    let (air, lost, joined) = (Cell::new(0), Cell::new(0), Cell::new(0));
    proptest!(config, |(c in cases())| {
        let Some(sc) = scenario(&c) else {
            refused.set(refused.get() + 1);
            return Ok(());
        };
        flown.set(flown.get() + 1);
        let mut sim = Simulation::new(&sc);
        sim.run_to_end();
        let s = sim.summary();
        let bump = |c: &Cell<u32>, yes: bool| c.set(c.get() + u32::from(yes));
        bump(&air, c.air);
        bump(&lost, s.uavs_lost > 0);
        bump(&joined, s.uavs_joined > 0);
        let m = &s.cover;
        prop_assert!(m.age_bound_s > 0.0, "no bound: {m:?}");
        prop_assert!(
            m.age_mean_time_avg_s >= m.age_bound_s,
            "mean age {} under its bound {}", m.age_mean_time_avg_s, m.age_bound_s
        );
        prop_assert!(
            m.unseen_max_s >= m.revisit_gap_bound_s,
            "longest unseen {} under its bound {}", m.unseen_max_s, m.revisit_gap_bound_s
        );
        for t in sim.samples() {
            prop_assert!(t.age_mean_s >= t.age_bound_s, "at {} s: {t:?}", t.t_s);
        }
    });
    let (flown, refused) = (flown.get(), refused.get());
    let (air, lost, joined) = (air.get(), lost.get(), joined.get());
    println!(
        "the bound held in {flown} runs ({air} in 3D, {lost} with a loss, {joined} with a join; \
         {refused} cases refused by the checks)"
    );
    assert!(flown >= CASES * 3 / 4, "only {flown} of {CASES} cases flew");
    assert!(
        air > 0 && lost > 0 && joined > 0,
        "{air} 3D, {lost} lost, {joined} joined"
    );
}
