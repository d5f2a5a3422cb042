use super::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A random simple polygon: a star of `n` points about `c` (concave when
/// the radii differ enough).
fn star(rng: &mut ChaCha8Rng, c: DVec2, n: usize) -> Vec<DVec2> {
    (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * (k as f64 + rng.random_range(0.0..0.8)) / n as f64;
            c + rng.random_range(20.0..120.0) * DVec2::new(a.cos(), a.sin())
        })
        .collect()
}

fn sampled_blocks(p: &Prism, a: DVec3, b: DVec3, n: usize) -> bool {
    (0..=n).any(|k| {
        let q = a + (b - a) * (k as f64 / n as f64);
        p.contains(q.truncate()) && q.z > p.floor && q.z < p.top
    })
}

#[test]
fn a_prism_blocks_what_sampling_the_ray_finds_inside_it() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let (mut agree, mut blocked, total) = (0, 0, 3000);
    for case in 0..total {
        let c = DVec2::new(
            rng.random_range(200.0..300.0),
            rng.random_range(200.0..300.0),
        );
        let n = rng.random_range(3..9);
        let floor = if case % 3 == 0 {
            rng.random_range(0.0..40.0)
        } else {
            f64::NEG_INFINITY
        };
        let p = Prism::new(star(&mut rng, c, n), floor, rng.random_range(50.0..150.0)).unwrap();
        let mut end = || {
            DVec3::new(
                rng.random_range(50.0..450.0),
                rng.random_range(50.0..450.0),
                rng.random_range(0.0..200.0),
            )
        };
        let (a, b) = (end(), end());
        let exact = p.blocks(a, b);
        let brute = sampled_blocks(&p, a, b, 20_000);
        // A sample inside is a real crossing: the exact test never misses one.
        assert!(
            exact || !brute,
            "case {case}: the samples find a crossing the exact test misses"
        );
        agree += usize::from(exact == brute);
        blocked += usize::from(exact);
    }
    // The samples miss only slivers thinner than their spacing.
    assert!(agree * 1000 >= total * 995, "{agree} of {total} agree");
    assert!(
        blocked > total / 10 && blocked < total * 9 / 10,
        "{blocked} blocked"
    );
}

#[test]
fn the_footprint_grows_with_height_up_to_its_cap() {
    let half = 45_f64.to_radians();
    assert!((footprint_radius(100.0, half, 500.0) - 100.0).abs() < 1e-9);
    assert!((footprint_radius(50.0, 30_f64.to_radians(), 500.0) - 50.0 / 3f64.sqrt()).abs() < 1e-9);
    assert_eq!(footprint_radius(900.0, half, 500.0), 500.0);
    assert_eq!(footprint_radius(-5.0, half, 500.0), 0.0);
}

#[test]
fn a_street_behind_a_tall_building_is_hidden_and_seen_from_overhead() {
    let flat = Terrain::new(DVec2::ZERO, 100.0, 11, 11, vec![0.0; 121]).unwrap();
    // A 60 m tower over x 400..500; a low 10 m shed over x 700..800.
    let square = |x0: f64, x1: f64| {
        vec![
            DVec2::new(x0, 400.0),
            DVec2::new(x1, 400.0),
            DVec2::new(x1, 600.0),
            DVec2::new(x0, 600.0),
        ]
    };
    let prisms = [
        Prism::new(square(400.0, 500.0), f64::NEG_INFINITY, 60.0).unwrap(),
        Prism::new(square(700.0, 800.0), f64::NEG_INFINITY, 10.0).unwrap(),
    ];
    let scene = Scene {
        terrain: &flat,
        prisms: &prisms,
    };
    let (half, cap) = (60_f64.to_radians(), 400.0);
    let street = DVec2::new(520.0, 500.0);
    // From the west at 150 m, the tower stands between: it alone hides the street.
    let west = DVec3::new(300.0, 500.0, 150.0);
    assert!(!scene.sees(west, half, cap, street));
    assert!(
        Scene {
            terrain: &flat,
            prisms: &prisms[1..]
        }
        .sees(west, half, cap, street)
    );
    // From above the street, it is seen; from the east, past the low shed too.
    assert!(scene.sees(DVec3::new(540.0, 500.0, 50.0), half, cap, street));
    assert!(scene.sees(DVec3::new(850.0, 500.0, 200.0), half, cap, street));
    // Out of the footprint: not seen, however clear.
    assert!(!scene.sees(DVec3::new(540.0, 500.0, 5.0), half, cap, street));
    // A roof is no surveyed ground.
    assert!(!scene.sees(
        DVec3::new(450.0, 500.0, 100.0),
        half,
        cap,
        DVec2::new(450.0, 500.0)
    ));
    // A ridge between hides too.
    let mut h = vec![0.0; 121];
    for j in 0..11 {
        h[j * 11 + 3] = 200.0;
    }
    let ridge = Terrain::new(DVec2::ZERO, 100.0, 11, 11, h).unwrap();
    let over = Scene {
        terrain: &ridge,
        prisms: &[],
    };
    assert!(!over.sees(
        DVec3::new(150.0, 500.0, 190.0),
        half,
        cap,
        DVec2::new(450.0, 500.0)
    ));
    assert!(over.sees(
        DVec3::new(150.0, 500.0, 190.0),
        half,
        cap,
        DVec2::new(250.0, 500.0)
    ));
    assert!(over.sees(
        DVec3::new(500.0, 500.0, 120.0),
        half,
        cap,
        DVec2::new(450.0, 500.0)
    ));
}
