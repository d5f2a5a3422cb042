use super::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn random_terrain(rng: &mut ChaCha8Rng, nx: usize, ny: usize, spacing: f64) -> Terrain {
    let heights = (0..nx * ny).map(|_| rng.random_range(0.0..100.0)).collect();
    Terrain::new(DVec2::new(-20.0, 35.0), spacing, nx, ny, heights).unwrap()
}

#[test]
fn the_surface_is_bilinear_between_posts_and_clamped_beyond_them() {
    let t = Terrain::new(
        DVec2::ZERO,
        10.0,
        3,
        2,
        vec![0.0, 10.0, 20.0, 30.0, 40.0, 50.0],
    )
    .unwrap();
    assert_eq!(t.height_at(DVec2::new(0.0, 0.0)), 0.0);
    assert_eq!(t.height_at(DVec2::new(20.0, 10.0)), 50.0);
    assert_eq!(
        t.height_at(DVec2::new(5.0, 5.0)),
        (0.0 + 10.0 + 30.0 + 40.0) / 4.0
    );
    assert_eq!(t.height_at(DVec2::new(15.0, 0.0)), 15.0);
    // Beyond the posts the edge continues.
    assert_eq!(t.height_at(DVec2::new(-50.0, -50.0)), 0.0);
    assert_eq!(t.height_at(DVec2::new(100.0, 5.0)), 35.0);
    assert_eq!(t.max_height(), 50.0);
    assert_eq!(t.far_corner(), DVec2::new(20.0, 10.0));
}

#[test]
fn a_grid_that_is_no_terrain_is_refused() {
    let e = |nx, ny, h: Vec<f64>, s| Terrain::new(DVec2::ZERO, s, nx, ny, h).unwrap_err();
    assert!(matches!(
        e(1, 2, vec![0.0; 2], 1.0),
        TerrainError::Shape { .. }
    ));
    assert!(matches!(
        e(2, 2, vec![0.0; 3], 1.0),
        TerrainError::Shape { .. }
    ));
    assert_eq!(e(2, 2, vec![0.0; 4], 0.0), TerrainError::Spacing(0.0));
    let nan = e(2, 2, vec![0.0, 1.0, f64::NAN, 0.0], 1.0);
    assert!(
        matches!(nan, TerrainError::Height { i: 0, j: 1, .. }),
        "{nan:?}"
    );
    assert!(nan.to_string().contains("post (0, 1)"));
}

/// The least clearance of `a → b` by sampling it `n` times.
fn sampled(t: &Terrain, a: DVec3, b: DVec3, n: usize) -> f64 {
    (0..=n)
        .map(|k| {
            let p = a + (b - a) * (k as f64 / n as f64);
            p.z - t.height_at(p.truncate())
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn the_line_of_sight_agrees_with_brute_force_sampling_of_the_ray() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let (mut blocked, mut clear) = (0, 0);
    for case in 0..400 {
        let spacing = rng.random_range(5.0..60.0);
        let t = random_terrain(&mut rng, 2 + case % 11, 2 + case % 7, spacing);
        let far = t.far_corner();
        let point = |rng: &mut ChaCha8Rng| {
            // Inside the grid and a little beyond it, from below the ground to above every post.
            let x = rng.random_range(t.origin().x - 30.0..far.x + 30.0);
            let y = rng.random_range(t.origin().y - 30.0..far.y + 30.0);
            DVec3::new(x, y, rng.random_range(20.0..160.0))
        };
        let (a, b) = (point(&mut rng), point(&mut rng));
        let exact = t.min_clearance(a, b);
        let brute = sampled(&t, a, b, 20_000);
        // The exact minimum is at most any sample's, and the samples come within
        // their spacing's worth of it (slopes here are at most ~20 m per metre).
        assert!(
            exact <= brute + 1e-9,
            "case {case}: exact {exact} above the samples' {brute}"
        );
        let step = (b - a).length() / 20_000.0;
        assert!(
            brute - exact <= 40.0 * step + 1e-9,
            "case {case}: exact {exact}, samples {brute}"
        );
        if brute.abs() > 40.0 * step {
            assert_eq!(t.clear(a, b), brute > 0.0, "case {case}");
            if brute > 0.0 {
                clear += 1
            } else {
                blocked += 1
            }
        }
    }
    assert!(
        blocked > 50 && clear > 50,
        "both kinds tried: {blocked} blocked, {clear} clear"
    );
}

#[test]
fn a_crest_between_two_posts_blocks_a_ray_that_clears_both_ends_of_its_cell() {
    // One cell whose diagonal rises in the middle: heights 0, 100, 100, 0.
    let t = Terrain::new(DVec2::ZERO, 100.0, 2, 2, vec![0.0, 100.0, 100.0, 0.0]).unwrap();
    // From corner (0, 0) to (100, 100), at 40 m: the ground there is 0 at both
    // ends and 50 m at the middle.
    let (a, b) = (DVec3::new(0.0, 0.0, 40.0), DVec3::new(100.0, 100.0, 40.0));
    assert!(!t.clear(a, b));
    assert!((t.min_clearance(a, b) - (40.0 - 50.0)).abs() < 1e-9);
    assert!(t.clear(a + DVec3::Z * 20.0, b + DVec3::Z * 20.0));
}
