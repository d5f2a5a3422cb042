use super::*;
use crate::air::params::Altitude;
use crate::world::relief::{Relief, generate};
use crate::world::{ObstacleIndex, Roi, Scene, footprint_radius};
use glam::DVec3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const ROI: Roi = Roi {
    width: 1000.0,
    height: 800.0,
};

fn band(max_alt: f64) -> Altitude {
    Altitude {
        min_agl: 30.0,
        cruise_agl: 60.0,
        max_alt,
        max_climb: 2.5,
        gain: 0.5,
        lookahead: None,
    }
}

/// Random rough ground: posts of random heights (steep, so that the bound of
/// the camera's sight often fails and the exact test decides).
fn rough(rng: &mut ChaCha8Rng, spacing: f64) -> Terrain {
    let (nx, ny) = (
        (ROI.width / spacing) as usize + 1,
        (ROI.height / spacing) as usize + 1,
    );
    let heights = (0..nx * ny).map(|_| rng.random_range(0.0..40.0)).collect();
    Terrain::new(DVec2::ZERO, spacing, nx, ny, heights).unwrap()
}

/// `n` random box buildings of random heights (some walls of any height).
fn buildings(rng: &mut ChaCha8Rng, n: usize) -> (Vec<Obstacle>, Vec<Volume>) {
    (0..n)
        .map(|k| {
            let c = DVec2::new(
                rng.random_range(100.0..900.0),
                rng.random_range(100.0..700.0),
            );
            let (w, h) = (rng.random_range(10.0..60.0), rng.random_range(10.0..60.0));
            let o = Obstacle::new(
                format!("b{k}"),
                &[
                    [c.x, c.y],
                    [c.x + w, c.y],
                    [c.x + w, c.y + h],
                    [c.x, c.y + h],
                ],
            )
            .unwrap();
            let v = if k % 5 == 4 {
                Volume::WALL
            } else {
                Volume {
                    floor: f64::NEG_INFINITY,
                    top: rng.random_range(20.0..150.0),
                }
            };
            (o, v)
        })
        .unzip()
}

fn air(
    terrain: Terrain,
    camera: Option<Camera>,
    obstacles: &mut Vec<Obstacle>,
    volumes: Vec<Volume>,
) -> Air {
    Air::new(terrain, band(400.0), camera, obstacles, volumes, 10.0, 14.0).unwrap()
}

const CAMERA: Camera = Camera {
    half_angle: std::f64::consts::FRAC_PI_4,
    rc_max: 90.0,
};

/// The sampled ray from `a` to `b` passes below the ground or through a prism.
fn sampled_blocked(air: &Air, a: DVec3, b: DVec3, n: usize) -> bool {
    (1..n).any(|k| {
        let q = a + (b - a) * (k as f64 / n as f64);
        q.z <= air.terrain.height_at(q.truncate())
            || air
                .prisms
                .iter()
                .any(|p| p.contains(q.truncate()) && q.z > p.floor() && q.z < p.top())
    })
}

/// The cells of `runs` on a grid `nx` cells wide, ascending.
fn cells(runs: &[Run], nx: usize) -> Vec<u32> {
    let mut out: Vec<u32> = runs
        .iter()
        .flat_map(|&(j, i0, i1)| (i0..=i1).map(move |i| j * nx as u32 + i))
        .collect();
    let sorted = out.windows(2).all(|w| w[0] < w[1]);
    assert!(sorted, "runs by row then column, apart");
    out.dedup();
    out
}

#[test]
fn the_camera_sees_what_the_line_of_sight_sees_cell_by_cell() {
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let (mut seen, mut hidden, mut by_sampling) = (0, 0, 0);
    for case in 0..12 {
        let terrain = if case % 2 == 0 {
            rough(&mut rng, 25.0)
        } else {
            generate(Relief::Hills, &ROI, 80.0, 20.0, case).unwrap()
        };
        let (mut obstacles, volumes) = buildings(&mut rng, 25);
        let air = air(terrain, Some(CAMERA), &mut obstacles, volumes);
        let index = ObstacleIndex::new(&obstacles);
        let (cell, nx, ny) = (10.0, 100, 80);
        let view = View {
            air: &air,
            index: &index,
            cell,
            nx,
            ny,
        };
        let scene = Scene {
            terrain: &air.terrain,
            prisms: &air.prisms,
        };
        let mut scratch = FootprintScratch::default();
        for _ in 0..40 {
            let p = DVec2::new(rng.random_range(0.0..1000.0), rng.random_range(0.0..800.0));
            let z = air.terrain.height_at(p) + rng.random_range(5.0..120.0);
            let eye = p.extend(z);
            let mut runs = Vec::new();
            let look = view.look(p, z, &mut scratch, &mut runs);
            let set = cells(&runs, nx);
            let r = footprint_radius(
                z - air.terrain.height_at(p),
                CAMERA.half_angle,
                CAMERA.rc_max,
            );
            assert_eq!(look.radius, r);
            let (mut cells, mut want) = (0, Vec::new());
            for j in 0..ny {
                for i in 0..nx {
                    let c = DVec2::new((i as f64 + 0.5) * cell, (j as f64 + 0.5) * cell);
                    if c.distance(p) > r || air.prisms.iter().any(|q| q.contains(c)) {
                        continue;
                    }
                    cells += 1;
                    let sees = scene.sees(eye, CAMERA.half_angle, CAMERA.rc_max, c);
                    if sees {
                        want.push((j * nx + i) as u32);
                    }
                    // Sampling can miss a block, never invent one.
                    let target = c.extend(air.terrain.height_at(c) + crate::world::SIGHT_LIFT_M);
                    if sampled_blocked(&air, eye, target, 400) {
                        assert!(!sees, "sampling finds the ray blocked: {eye} → {c}");
                        by_sampling += 1;
                    }
                }
            }
            assert_eq!(set, want, "case {case}: eye {eye}");
            assert_eq!(
                (look.cells, look.hidden),
                (cells, cells - want.len() as u32)
            );
            seen += want.len();
            hidden += look.hidden as usize;
        }
    }
    assert!(
        seen > 20_000 && hidden > 2_000 && by_sampling > 1_000,
        "{seen} {hidden} {by_sampling}"
    );
}

#[test]
fn on_level_open_ground_the_footprint_is_the_disk_of_its_height_times_the_tangent() {
    let flat = generate(Relief::Flat, &ROI, 0.0, 100.0, 1).unwrap();
    let air = air(flat, Some(CAMERA), &mut Vec::new(), Vec::new());
    let index = ObstacleIndex::new(&[]);
    let view = View {
        air: &air,
        index: &index,
        cell: 10.0,
        nx: 100,
        ny: 80,
    };
    let p = DVec2::new(503.0, 398.0);
    for (z, r) in [
        (20.0, 20.0),
        (55.0, 55.0),
        (90.0, 90.0),
        (200.0, 90.0),
        (0.0, 0.0),
    ] {
        let mut runs = Vec::new();
        let look = view.look(p, z, &mut FootprintScratch::default(), &mut runs);
        let set = cells(&runs, 100);
        assert!((look.radius - r).abs() < 1e-9, "{z}: {}", look.radius);
        let disk = (0..100 * 80)
            .filter(|k| {
                let c = DVec2::new((k % 100) as f64 * 10.0 + 5.0, (k / 100) as f64 * 10.0 + 5.0);
                c.distance(p) <= r
            })
            .count();
        assert_eq!((set.len(), look.hidden), (disk, 0), "height {z}");
        assert!(z < 10.0 || disk > 10);
    }
}

#[test]
fn the_ground_above_the_ceiling_is_walled_past_the_edges_too() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for case in 0..6 {
        let terrain = if case < 3 {
            rough(&mut rng, 40.0)
        } else {
            generate(Relief::Ridge, &ROI, 200.0, 25.0, case).unwrap()
        };
        let limit = if case < 3 {
            25.0 + 3.0 * case as f64
        } else {
            120.0
        };
        let walls = walls::above(&terrain, limit).unwrap();
        assert!(!walls.is_empty(), "case {case}");
        let mut high = 0;
        for _ in 0..20_000 {
            // Inside the ROI and up to 500 m beyond it.
            let p = DVec2::new(
                rng.random_range(-500.0..1500.0),
                rng.random_range(-500.0..1300.0),
            );
            if terrain.height_at(p) > limit {
                high += 1;
                assert!(
                    walls.iter().any(|w| w.contains(p)),
                    "case {case}: {p} is high ground outside every wall"
                );
            }
        }
        assert!(high > 500, "case {case}: {high}");
    }
}

#[test]
fn the_reach_is_never_below_the_surface_within_reach() {
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    for case in 0..4 {
        let terrain = if case % 2 == 0 {
            rough(&mut rng, 30.0)
        } else {
            generate(Relief::Hills, &ROI, 100.0, 20.0, case).unwrap()
        };
        let (mut obstacles, volumes) = buildings(&mut rng, 20);
        let air = air(terrain, None, &mut obstacles, volumes);
        assert!(air.reach_m > 0.0);
        for _ in 0..3000 {
            let p = DVec2::new(rng.random_range(0.0..1000.0), rng.random_range(0.0..800.0));
            let a = rng.random_range(0.0..std::f64::consts::TAU);
            let q = p + rng.random_range(0.0..air.reach_m) * DVec2::new(a.cos(), a.sin());
            let (target, _) = air.targets(p);
            let need = (air.surface_at(q) + air.altitude.cruise_agl).min(air.altitude.max_alt);
            assert!(
                target >= need - 1e-9,
                "case {case}: {p} pulls to {target}, {q} needs {need}"
            );
        }
    }
}

#[test]
fn a_uav_feels_an_obstacle_only_within_the_floor_of_its_height() {
    let flat = generate(Relief::Flat, &ROI, 0.0, 100.0, 1).unwrap();
    let (mut obstacles, _) = buildings(&mut ChaCha8Rng::seed_from_u64(1), 3);
    let volumes = vec![
        Volume {
            floor: f64::NEG_INFINITY,
            top: 40.0,
        },
        Volume {
            floor: 100.0,
            top: 150.0,
        },
        Volume::WALL,
    ];
    let air = air(flat, None, &mut obstacles, volumes);
    // min_agl 30: a roof of 40 m is felt below 70 m, a volume from 100 to 150 m between 70 and 180.
    for (z, want) in [
        (20.0, [true, false, true]),
        (69.0, [true, false, true]),
        (71.0, [false, true, true]),
        (160.0, [false, true, true]),
        (181.0, [false, false, true]),
    ] {
        let got = [0, 1, 2].map(|k| air.felt(k, z));
        assert_eq!(got, want, "at {z} m");
    }
    // The low roof is surface, flown over; the volume is not.
    let roof = obstacles[0].centre;
    assert_eq!(air.surface_at(roof), 40.0);
    assert_eq!(air.surface_at(obstacles[1].centre), 0.0);
}

#[test]
fn the_climb_keeps_its_limit_and_settles_on_its_target() {
    let flat = generate(Relief::Flat, &ROI, 0.0, 100.0, 1).unwrap();
    let air = air(flat, None, &mut Vec::new(), Vec::new());
    let (h, c) = (0.1, air.altitude.max_climb);
    let mut z = 10.0;
    let mut steps = 0;
    while (z - 150.0f64).abs() > 0.01 {
        let next = air.climb(z, 150.0, 30.0, h);
        assert!((next - z).abs() <= c * h + 1e-12, "{z} → {next}");
        assert!(next <= 150.0 + 1e-9, "no overshoot: {next}");
        z = next;
        steps += 1;
        assert!(steps < 10_000);
    }
    // 140 m at 2.5 m/s is 56 s at least, and the approach is exponential.
    assert!((560..800).contains(&steps), "{steps}");
    // Below the floor the pull is stiffer: from 20 m to a floor of 30 m.
    assert_eq!(air.climb_rate(29.0, 29.5, 0.0), 0.25);
    assert_eq!(air.climb_rate(29.0, 29.5, 30.0), 1.25);
}
