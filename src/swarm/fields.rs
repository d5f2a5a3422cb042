//! The four potential fields of MODEL.md §3, as accelerations (m/s²).
//!
//! `F_total = F_goal + F_obstacle + F_collision + F_formation`; the obstacle
//! and collision fields are capped after summing over obstacles (pieces) and
//! neighbours.

use super::neighbours::NeighbourGrid;
use crate::scenario::FieldParams;
use crate::world::Obstacle;
use glam::DVec2;
use parry2d_f64::query::PointQuery;

/// The four field vectors acting on one UAV.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Forces {
    /// Attractive field toward the goal point (yellow in the article's Figure 1).
    pub goal: DVec2,
    /// Repulsion from sensed obstacles (green).
    pub obstacle: DVec2,
    /// Repulsion from UAVs inside the safety circle (blue).
    pub collision: DVec2,
    /// Attraction toward UAVs beyond the neutral radius (pink).
    pub formation: DVec2,
}

impl Forces {
    /// The sum of the four.
    #[inline]
    pub fn total(&self) -> DVec2 {
        self.goal + self.obstacle + self.collision + self.formation
    }
}

/// Scales `f` down to magnitude `cap` if it is longer.
#[inline]
fn capped(f: DVec2, cap: f64) -> DVec2 {
    let m2 = f.length_squared();
    if m2 > cap * cap {
        f * (cap / m2.sqrt())
    } else {
        f
    }
}

/// `k_a (p_g − p) / |p_g − p|`, zero within 1e-9 m of the goal.
#[inline]
pub fn goal_field(p: DVec2, goal: DVec2, k_a: f64) -> DVec2 {
    let d = goal - p;
    let len = d.length();
    if len < 1e-9 {
        DVec2::ZERO
    } else {
        d * (k_a / len)
    }
}

/// Khatib repulsion of one convex piece: `η (1/ρ − 1/ρ0) / ρ² · n` inside ρ0.
#[inline]
fn piece_field(
    p: DVec2,
    piece: &parry2d_f64::shape::ConvexPolygon,
    k: &FieldParams,
    rho0: f64,
) -> DVec2 {
    let proj = piece.project_local_point(p, false);
    let delta = p - proj.point;
    let dist = delta.length();
    if !proj.is_inside && dist >= rho0 {
        return DVec2::ZERO;
    }
    // Outside: away from the nearest point. Inside: toward the nearest boundary point.
    let n = if dist < 1e-12 {
        return DVec2::ZERO;
    } else if proj.is_inside {
        -delta / dist
    } else {
        delta / dist
    };
    let rho = if proj.is_inside {
        k.obstacle_min_distance
    } else {
        dist.max(k.obstacle_min_distance)
    };
    n * (k.obstacle_gain * (1.0 / rho - 1.0 / rho0) / (rho * rho))
}

/// The summed, capped obstacle field of the `sensed` obstacles at `p`; each
/// convex piece of a polygon acts on its own. `rho0` is the sensing range.
pub fn obstacle_field<'a>(
    p: DVec2,
    sensed: impl IntoIterator<Item = &'a Obstacle>,
    k: &FieldParams,
    rho0: f64,
) -> DVec2 {
    let mut f = DVec2::ZERO;
    for o in sensed {
        if o.distance_lower_bound(p) >= rho0 {
            continue;
        }
        for piece in &o.pieces {
            f += piece_field(p, piece, k, rho0);
        }
    }
    capped(f, k.obstacle_cap)
}

/// Collision-avoidance term of UAV j on UAV i for `d = |p_i − p_j| < R_safe`
/// (zero outside): `B (1/d − 1/R_safe) / d² · e_ij`.
#[inline]
pub fn collision_pair(pi: DVec2, pj: DVec2, k: &FieldParams) -> DVec2 {
    let delta = pi - pj;
    let d = delta.length();
    if d >= k.safe_radius || d < 1e-9 {
        return DVec2::ZERO;
    }
    delta * (k.collision_gain * (1.0 / d - 1.0 / k.safe_radius) / (d * d * d))
}

/// Formation term of UAV j on UAV i for `d > R_f` (zero inside), before the
/// division by N − 1: `k_f (d − R_f) (p_j − p_i) / d`.
#[inline]
pub fn formation_pair(pi: DVec2, pj: DVec2, k: &FieldParams) -> DVec2 {
    let delta = pj - pi;
    let d = delta.length();
    if d <= k.formation_radius {
        return DVec2::ZERO;
    }
    delta * (k.formation_gain * (d - k.formation_radius) / d)
}

/// Collision and formation fields of every UAV at `positions` (all pairs),
/// capped and normalised as MODEL.md §3 says. Writes into `out[i].collision`
/// and `out[i].formation`.
pub fn swarm_fields(positions: &[DVec2], k: &FieldParams, out: &mut [Forces]) {
    let n = positions.len();
    for f in out.iter_mut() {
        f.collision = DVec2::ZERO;
        f.formation = DVec2::ZERO;
    }
    let r_safe2 = k.safe_radius * k.safe_radius;
    let r_f2 = k.formation_radius * k.formation_radius;
    for i in 0..n {
        let pi = positions[i];
        for j in i + 1..n {
            let pj = positions[j];
            let d2 = pi.distance_squared(pj);
            if d2 < r_safe2 && d2 > 1e-18 {
                // collision_pair with d computed once: B (1/d − 1/R_safe) / d³ · (p_i − p_j)
                let d = d2.sqrt();
                let c = (pi - pj) * (k.collision_gain * (1.0 / d - 1.0 / k.safe_radius) / (d2 * d));
                out[i].collision += c;
                out[j].collision -= c;
            } else if d2 > r_f2 {
                // formation_pair: k_f (d − R_f) (p_j − p_i) / d
                let d = d2.sqrt();
                let f = (pj - pi) * (k.formation_gain * (d - k.formation_radius) / d);
                out[i].formation += f;
                out[j].formation -= f;
            }
        }
    }
    let norm = if n > 1 { 1.0 / (n - 1) as f64 } else { 0.0 };
    for f in out.iter_mut() {
        f.collision = capped(f.collision, k.collision_cap);
        f.formation *= norm;
    }
}

/// Collision and formation fields of UAVs `first..first + out.len()` from the
/// neighbour grid built over `positions`, for swarms above
/// [`ALL_PAIRS_MAX`](super::neighbours::ALL_PAIRS_MAX).
///
/// The collision field is exactly that of all pairs (only UAVs within R_safe
/// act). The formation field is MODEL.md §3's sum taken over the `m_i` UAVs
/// within `formation_range` of UAV i and divided by `m_i` instead of N − 1: a
/// local cohesion, equal to the all-pairs field when the range spans the swarm.
/// Each UAV's sums run over its neighbours in the grid's fixed order, so the
/// result does not depend on how the UAVs are split between threads.
///
/// Without `with_formation` only the collision field is computed (over R_safe
/// alone) and `out[i].formation` is left as it was: the simulation evaluates
/// the formation field of large swarms once per step, not once per RK4 stage.
pub fn swarm_fields_near(
    positions: &[DVec2],
    k: &FieldParams,
    grid: &NeighbourGrid,
    first: usize,
    out: &mut [Forces],
    with_formation: bool,
) {
    let r_safe2 = k.safe_radius * k.safe_radius;
    let r_f2 = k.formation_radius * k.formation_radius;
    if !with_formation {
        for (offset, f) in out.iter_mut().enumerate() {
            let i = first + offset;
            let pi = positions[i];
            let mut collision = DVec2::ZERO;
            grid.for_each_near(pi, k.safe_radius, |j, pj, d2| {
                if j != i && d2 < r_safe2 && d2 > 1e-18 {
                    let d = d2.sqrt();
                    collision +=
                        (pi - pj) * (k.collision_gain * (1.0 / d - 1.0 / k.safe_radius) / (d2 * d));
                }
            });
            f.collision = capped(collision, k.collision_cap);
        }
        return;
    }
    let reach = k.safe_radius.max(k.formation_range);
    let range2 = k.formation_range * k.formation_range;
    let (kf, rf) = (k.formation_gain, k.formation_radius);
    for (offset, f) in out.iter_mut().enumerate() {
        let i = first + offset;
        let pi = positions[i];
        let mut collision = DVec2::ZERO;
        let (mut fx, mut fy) = (0.0, 0.0);
        // Counts UAV i itself (d = 0), taken off below.
        let mut m = 0u32;
        grid.for_each_run(pi, reach, |items, near| {
            for (&j, &pj) in items.iter().zip(near) {
                let (dx, dy) = (pj.x - pi.x, pj.y - pi.y);
                let d2 = dx * dx + dy * dy;
                m += u32::from(d2 <= range2);
                if d2 < r_safe2 {
                    if d2 > 1e-18 && j as usize != i {
                        let d = d2.sqrt();
                        collision -= DVec2::new(dx, dy)
                            * (k.collision_gain * (1.0 / d - 1.0 / k.safe_radius) / (d2 * d));
                    }
                    continue;
                }
                // Branch-free: beyond R_f and within range pull, others add 0.
                let d = d2.sqrt();
                let w = if d2 > r_f2 && d2 <= range2 {
                    kf * (d - rf) / d
                } else {
                    0.0
                };
                fx += w * dx;
                fy += w * dy;
            }
        });
        let m = m.saturating_sub(1);
        f.collision = capped(collision, k.collision_cap);
        f.formation = if m > 0 {
            DVec2::new(fx, fy) / f64::from(m)
        } else {
            DVec2::ZERO
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> FieldParams {
        FieldParams {
            goal_gain: 2.0,
            obstacle_gain: 1.0e6,
            obstacle_cap: 50.0,
            obstacle_min_distance: 0.1,
            collision_gain: 2.0e6,
            safe_radius: 150.0,
            collision_cap: 50.0,
            formation_gain: 0.004,
            formation_radius: 400.0,
            formation_range: 800.0,
        }
    }

    fn close(a: DVec2, b: DVec2, tol: f64) -> bool {
        (a - b).length() <= tol * b.length().max(1e-12)
    }

    #[test]
    fn goal_field_has_constant_magnitude() {
        let f = goal_field(DVec2::new(0.0, 0.0), DVec2::new(3.0, 4.0), 2.0);
        assert!(close(f, DVec2::new(1.2, 1.6), 1e-12));
        let far = goal_field(DVec2::new(0.0, 0.0), DVec2::new(3000.0, 4000.0), 2.0);
        assert!(close(far, f, 1e-12));
        assert_eq!(goal_field(DVec2::ONE, DVec2::ONE, 2.0), DVec2::ZERO);
    }

    #[test]
    fn obstacle_field_matches_khatib_inside_range_and_caps() {
        let k = params();
        let sq = Obstacle::new(
            "sq",
            &[[0.0, 0.0], [100.0, 0.0], [100.0, 100.0], [0.0, 100.0]],
        )
        .unwrap();
        // 100 m east of the east edge: 1e6 (1/100 − 1/150) / 100² = 0.333.. m/s², pointing +x.
        let f = obstacle_field(DVec2::new(200.0, 50.0), [&sq], &k, 150.0);
        assert!(close(
            f,
            DVec2::new(1.0e6 * (0.01 - 1.0 / 150.0) / 1.0e4, 0.0),
            1e-9
        ));
        // Outside ρ0: nothing.
        assert_eq!(
            obstacle_field(DVec2::new(251.0, 50.0), [&sq], &k, 150.0),
            DVec2::ZERO
        );
        // 20 m away: 1e6 (0.05 − 0.00667) / 400 = 108.3 → capped at 50.
        let f = obstacle_field(DVec2::new(50.0, 120.0), [&sq], &k, 150.0);
        assert!(close(f, DVec2::new(0.0, 50.0), 1e-12));
        // Inside: capped, toward the nearest edge (west edge at 10 m).
        let f = obstacle_field(DVec2::new(10.0, 50.0), [&sq], &k, 150.0);
        assert!(close(f, DVec2::new(-50.0, 0.0), 1e-12));
    }

    #[test]
    fn collision_field_matches_hand_values_and_caps() {
        let k = params();
        // d = 100: 2e6 (0.01 − 1/150) / 1e4 = 0.6667 along e_ij.
        let c = collision_pair(DVec2::new(100.0, 0.0), DVec2::ZERO, &k);
        assert!(close(
            c,
            DVec2::new(2.0e6 * (0.01 - 1.0 / 150.0) / 1.0e4, 0.0),
            1e-12
        ));
        assert_eq!(
            collision_pair(DVec2::new(150.0, 0.0), DVec2::ZERO, &k),
            DVec2::ZERO
        );
        // d = 20 → 2e6 (0.05 − 0.00667) / 400 = 216.7 → the swarm cap of 50.
        let mut out = vec![Forces::default(); 2];
        swarm_fields(&[DVec2::ZERO, DVec2::new(0.0, 20.0)], &k, &mut out);
        assert!(close(out[0].collision, DVec2::new(0.0, -50.0), 1e-12));
        assert!(close(out[1].collision, DVec2::new(0.0, 50.0), 1e-12));
    }

    #[test]
    fn formation_field_pulls_beyond_neutral_radius_only() {
        let k = params();
        let mut out = vec![Forces::default(); 3];
        // 0 and 1 are 500 m apart: pull 0.004 · 100 = 0.4, divided by N − 1 = 2.
        // 2 is 300 m from 0 and 200 m from 1: inside R_f, no pull.
        let pos = [DVec2::ZERO, DVec2::new(500.0, 0.0), DVec2::new(300.0, 0.0)];
        swarm_fields(&pos, &k, &mut out);
        assert!(close(out[0].formation, DVec2::new(0.2, 0.0), 1e-12));
        assert!(close(out[1].formation, DVec2::new(-0.2, 0.0), 1e-12));
        assert_eq!(out[2].formation, DVec2::ZERO);
        assert_eq!(out[0].collision, DVec2::ZERO);
    }

    #[test]
    fn near_fields_equal_all_pairs_when_the_range_spans_the_swarm() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let k = FieldParams {
            formation_range: 1.0e5,
            ..params()
        };
        let pos: Vec<DVec2> = (0..300)
            .map(|_| DVec2::new(rng.random_range(0.0..3000.0), rng.random_range(0.0..3000.0)))
            .collect();
        let mut exact = vec![Forces::default(); pos.len()];
        swarm_fields(&pos, &k, &mut exact);
        let mut grid = NeighbourGrid::default();
        grid.rebuild(&pos, k.safe_radius);
        let mut near = vec![Forces::default(); pos.len()];
        let (a, b) = near.split_at_mut(120);
        swarm_fields_near(&pos, &k, &grid, 0, a, true);
        swarm_fields_near(&pos, &k, &grid, 120, b, true);
        for (e, n) in exact.iter().zip(&near) {
            assert!((e.collision - n.collision).length() <= 1e-9 * (1.0 + e.collision.length()));
            assert!((e.formation - n.formation).length() <= 1e-9 * (1.0 + e.formation.length()));
        }
        // Collision alone: the same collision field, the formation left as it was.
        let mut only = vec![Forces::default(); pos.len()];
        swarm_fields_near(&pos, &k, &grid, 0, &mut only, false);
        for (e, n) in exact.iter().zip(&only) {
            assert!((e.collision - n.collision).length() <= 1e-9 * (1.0 + e.collision.length()));
            assert_eq!(n.formation, DVec2::ZERO);
        }
        // A short range: only neighbours within it pull, divided by their number.
        let k = FieldParams {
            formation_range: 600.0,
            ..params()
        };
        let pos = [DVec2::ZERO, DVec2::new(500.0, 0.0), DVec2::new(-700.0, 0.0)];
        let mut out = vec![Forces::default(); 3];
        grid.rebuild(&pos, k.safe_radius);
        swarm_fields_near(&pos, &k, &grid, 0, &mut out, true);
        assert!(close(out[0].formation, DVec2::new(0.4, 0.0), 1e-12));
        assert_eq!(out[2].formation, DVec2::ZERO);
    }
}
