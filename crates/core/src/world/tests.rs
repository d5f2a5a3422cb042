//! Tests of the world's geometry.

use super::obstacle::twice_area;
use super::*;

fn l_shape() -> Obstacle {
    Obstacle::new(
        "L",
        &[
            [900.0, 900.0],
            [1100.0, 900.0],
            [1100.0, 980.0],
            [980.0, 980.0],
            [980.0, 1100.0],
            [900.0, 1100.0],
        ],
    )
    .unwrap()
}

#[test]
fn sides_go_counter_clockwise() {
    assert_eq!(Side::West.ccw_next(), Side::South);
    assert_eq!(Side::West.opposite(), Side::East);
    let roi = Roi {
        width: 2000.0,
        height: 1000.0,
    };
    assert_eq!(roi.midpoint(Side::North), DVec2::new(1000.0, 1000.0));
    assert_eq!(roi.point_on_side(Side::West, 1.0), DVec2::new(0.0, 0.0));
    assert_eq!(
        roi.distance_to_side(Side::East, DVec2::new(1500.0, 3.0)),
        500.0
    );
}

#[test]
fn l_shape_is_split_into_convex_pieces_and_queried_exactly() {
    let l = l_shape();
    assert!(l.pieces.len() >= 2);
    let area: f64 = l.pieces.iter().map(|c| twice_area(c.points()) / 2.0).sum();
    assert!((area - (200.0 * 80.0 + 80.0 * 120.0)).abs() < 1e-6);
    assert!(l.contains(DVec2::new(950.0, 1050.0)));
    assert!(!l.contains(DVec2::new(1050.0, 1050.0)), "the notch is free");
    assert!((l.signed_distance(DVec2::new(1050.0, 1050.0)) - 70.0).abs() < 1e-9);
    assert!((l.signed_distance(DVec2::new(940.0, 1000.0)) + 40.0).abs() < 1e-9);
}

#[test]
fn bad_polygons_are_rejected() {
    assert_eq!(
        Obstacle::new("a", &[[0.0, 0.0], [1.0, 0.0]]).unwrap_err(),
        PolygonError::TooFewVertices(2)
    );
    assert_eq!(
        Obstacle::new("a", &[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]).unwrap_err(),
        PolygonError::ZeroArea
    );
    assert!(matches!(
        Obstacle::new("bowtie", &[[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]).unwrap_err(),
        PolygonError::SelfIntersecting(..)
    ));
    // Clockwise input is accepted and reversed.
    let cw = Obstacle::new("cw", &[[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]).unwrap();
    assert!(twice_area(&cw.vertices) > 0.0);
}

#[test]
fn sector_sees_ahead_not_behind_nor_beyond_range() {
    let sq = Obstacle::new(
        "sq",
        &[[100.0, -10.0], [120.0, -10.0], [120.0, 10.0], [100.0, 10.0]],
    )
    .unwrap();
    let half = 60f64.to_radians();
    assert!(sq.intersects_sector(DVec2::ZERO, 0.0, 150.0, half));
    assert!(!sq.intersects_sector(DVec2::ZERO, std::f64::consts::PI, 150.0, half));
    assert!(!sq.intersects_sector(DVec2::ZERO, 0.0, 99.0, half));
    // 80° to the left of the heading: outside a 60° half angle, inside a 90° one.
    let side = Obstacle::new(
        "s",
        &[[-5.0, 90.0], [30.0, 90.0], [30.0, 100.0], [-5.0, 100.0]],
    )
    .unwrap();
    assert!(!side.intersects_sector(DVec2::ZERO, 0.0, 150.0, half));
    assert!(side.intersects_sector(DVec2::ZERO, 0.0, 150.0, 90f64.to_radians()));
    // Corner of the arc: a polygon just beyond the arc along the sector's edge ray.
    let far = Obstacle::new("f", &[[0.0, 0.0], [1.0, 0.0], [0.5, 1.0]]).unwrap();
    let apex = DVec2::new(-151.0 * half.cos(), -151.0 * half.sin());
    assert!(!far.intersects_sector(apex, half, 150.0, 0.01));
    assert!(far.intersects_sector(apex, half, 152.0, 0.01));
}

#[test]
fn disk_overlap_answers_as_parrys_distance_does() {
    use parry2d_f64::query::PointQuery;
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let mut shapes = vec![l_shape()];
    shapes.extend(random_polygons(&mut rng, 40, 2000.0, 3..9, 20.0..200.0));
    let (mut met, mut missed, mut inside) = (0, 0, 0);
    for o in &shapes {
        for _ in 0..400 {
            let apex = o.centre
                + DVec2::new(
                    rng.random_range(-400.0..400.0),
                    rng.random_range(-400.0..400.0),
                );
            let r = rng.random_range(0.0..250.0);
            // parry's GJK distance to the nearest piece, the reference.
            let d = o
                .pieces
                .iter()
                .map(|c| c.distance_to_local_point(apex, true))
                .fold(f64::INFINITY, f64::min);
            if (d - r).abs() < 1e-7 {
                continue;
            }
            assert_eq!(
                o.intersects_disk(apex, r),
                d <= r,
                "{} at {apex} r {r}: d {d}",
                o.name
            );
            met += usize::from(d <= r);
            missed += usize::from(d > r);
            inside += usize::from(d == 0.0);
        }
    }
    // Every branch was taken: inside, an edge within r, none within r.
    assert!(
        met > 1000 && missed > 1000 && inside > 100,
        "{met} {missed} {inside}"
    );
}

/// The sector test as it was before the analytic one: the sector cut into
/// wedges of at most 60°, each wedge's triangle clipped against each piece.
fn sector_by_clipping(o: &Obstacle, apex: DVec2, heading: f64, r: f64, half_angle: f64) -> bool {
    use parry2d_f64::query::PointQuery;
    use parry2d_f64::shape::ConvexPolygon;
    use parry2d_f64::transformation::convex_polygons_intersection_points;
    let wedges = ((2.0 * half_angle) / (std::f64::consts::PI / 3.0))
        .ceil()
        .max(1.0) as usize;
    let step = 2.0 * half_angle / wedges as f64;
    let reach = r / (step / 2.0).cos() * 1.001;
    let mut clipped = Vec::new();
    for k in 0..wedges {
        let a0 = heading - half_angle + step * k as f64;
        let tri = [
            apex,
            apex + reach * DVec2::from_angle(a0),
            apex + reach * DVec2::from_angle(a0 + step),
        ];
        for piece in &o.pieces {
            if piece.contains_local_point(apex) {
                return true;
            }
            clipped.clear();
            convex_polygons_intersection_points(&tri, piece.points(), &mut clipped);
            if clipped.len() >= 3 {
                if let Some(q) = ConvexPolygon::from_convex_polyline(clipped.clone())
                    && q.distance_to_local_point(apex, true) <= r
                {
                    return true;
                }
            } else if clipped.iter().any(|p| p.distance(apex) <= r) {
                return true;
            }
        }
    }
    false
}

#[test]
fn the_sector_test_answers_as_clipping_wedges_did() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
    let mut shapes = vec![l_shape()];
    shapes.extend(random_polygons(&mut rng, 30, 2000.0, 3..8, 20.0..200.0));
    let (mut seen, mut unseen, mut by_edges) = (0, 0, 0);
    for o in &shapes {
        for _ in 0..500 {
            let apex = o.centre
                + DVec2::new(
                    rng.random_range(-350.0..350.0),
                    rng.random_range(-350.0..350.0),
                );
            let heading = rng.random_range(-4.0..4.0);
            let r = rng.random_range(10.0..250.0);
            let half =
                [0.3, 60f64.to_radians(), 1.5, 2.5, std::f64::consts::PI][rng.random_range(0..5)];
            let want = sector_by_clipping(o, apex, heading, r, half);
            // Away from ties: the reference keeps its answer a hair either way.
            let tie = [
                (1.0 + 1e-6, 0.0),
                (1.0 - 1e-6, 0.0),
                (1.0, 1e-6),
                (1.0, -1e-6),
            ]
            .iter()
            .any(|&(k, dh)| sector_by_clipping(o, apex, heading + dh, r * k, half) != want);
            if !o.intersects_disk(apex, r) || tie {
                continue;
            }
            let got = o.intersects_sector(apex, heading, r, half);
            assert_eq!(
                got, want,
                "{} apex {apex} heading {heading} r {r} half {half}",
                o.name
            );
            seen += usize::from(want);
            unseen += usize::from(!want);
            // Met with no vertex in the sector and the apex outside: the edge tests decided.
            let dir = DVec2::from_angle(heading);
            let vertex_in = o.vertices.iter().any(|&v| {
                let d = v - apex;
                d.length() <= r && d.dot(dir) >= half.cos() * d.length()
            });
            by_edges += usize::from(want && !vertex_in && !o.contains(apex));
        }
    }
    assert!(
        seen > 1000 && unseen > 500 && by_edges > 100,
        "{seen} {unseen} {by_edges}"
    );
}
