//! The four potential fields of docs/MODEL.md §3, as accelerations (m/s²), and
//! their parameters.
//!
//! `F_total = F_goal + F_obstacle + F_collision + F_formation`; the obstacle
//! and collision fields are capped after summing over obstacles (pieces) and
//! neighbours. Each term is written once: [`goal_field`], [`piece_field`] (one
//! convex obstacle piece), [`collision_pair`] and [`formation_pair`] (one
//! neighbour); the all-pairs sum ([`swarm_fields`]), the neighbour-grid sum
//! (`swarm_fields_near`) and the frames all call these same functions.

use crate::world::Obstacle;
use glam::DVec2;
use parry2d_f64::query::PointQuery;
use parry2d_f64::shape::ConvexPolygon;

/// The longest reach of a pair term (R_safe, the formation range, the
/// forward sensor), m: each UAV's work per step grows with the UAVs within it.
pub const MAX_REACH: f64 = 10_000.0;

/// `[fields]`: gains and radii of the four fields (docs/MODEL.md §3), as the
/// scenario file writes them. `Default` is docs/MODEL.md's. In a checked
/// scenario the reaches that follow the speed (`safe_radius_turn_radii`,
/// and the forward sensor's) are applied: `safe_radius_m`,
/// `collision_gain` and `obstacle_gain` hold the values flown.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FieldParams {
    /// k_a, m/s².
    pub goal_gain: f64,
    /// η, m³/s².
    pub obstacle_gain: f64,
    /// Cap of the summed obstacle field F_obs_max, m/s².
    pub obstacle_cap: f64,
    /// Floor of ρ, m.
    pub obstacle_min_distance_m: f64,
    /// B, m³/s².
    pub collision_gain: f64,
    /// R_safe, m.
    pub safe_radius_m: f64,
    /// When above 0: the collision field's reach follows the speed, R_safe =
    /// max(`safe_radius_m`, this many minimum turn radii at v_c), its gain B
    /// scaled by the cube of the ratio (the same field in units of R_safe).
    pub safe_radius_turn_radii: f64,
    /// Cap of the summed collision field, m/s².
    pub collision_cap: f64,
    /// k_f, 1/s².
    pub formation_gain: f64,
    /// R_f, m.
    pub formation_radius_m: f64,
    /// Reach of the formation field above
    /// [`ALL_PAIRS_MAX`](super::neighbours::ALL_PAIRS_MAX) UAVs, m (default
    /// 2 R_f; see [`formation_range`](Self::formation_range)).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub formation_range_m: Option<f64>,
    /// Above [`ALL_PAIRS_MAX`](super::neighbours::ALL_PAIRS_MAX) UAVs each UAV's
    /// formation field is recomputed once per this distance flown at the top
    /// speed and held in between (0: every step), m.
    pub formation_refresh_m: f64,
    /// The formation field's law (docs/MODEL.md §3): `pull` (attraction
    /// beyond R_f) or `spring` (rest length R_f).
    pub formation_law: FormationLaw,
    /// Within this distance of its goal the goal field falls linearly to 0
    /// (0: constant magnitude everywhere), m (docs/MODEL.md §3).
    pub goal_near_m: f64,
}

impl Default for FieldParams {
    fn default() -> Self {
        // The fitted values (docs/MODEL.md §9a) where the fit moved one;
        // crates/core/scenarios/params/reconstruction.toml holds the first reconstruction's.
        Self {
            goal_gain: 2.44,
            obstacle_gain: 1.0e6,
            obstacle_cap: 50.0,
            obstacle_min_distance_m: 0.1,
            collision_gain: 2.0e6,
            safe_radius_m: 150.0,
            safe_radius_turn_radii: 8.5,
            collision_cap: 50.0,
            formation_gain: 0.00125,
            formation_radius_m: 579.0,
            formation_range_m: None,
            formation_refresh_m: 10.0,
            formation_law: FormationLaw::Pull,
            goal_near_m: 0.0,
        }
    }
}

/// How the formation field acts between two UAVs (docs/MODEL.md §3).
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    strum::Display,
    strum::IntoStaticStr,
    strum::VariantArray,
)]
#[strum(serialize_all = "kebab-case")]
#[non_exhaustive]
pub enum FormationLaw {
    /// Attraction beyond R_f only: `k_f (d − R_f)` for `d > R_f`.
    Pull,
    /// A spring of rest length R_f: attraction beyond, repulsion inside (down
    /// to R_safe, where the collision field takes over).
    Spring,
}

impl crate::named::Named for FormationLaw {
    const WHAT: &str = "formation law";
}
crate::named::named_serde!(FormationLaw);

impl FieldParams {
    /// The formation field's reach above
    /// [`ALL_PAIRS_MAX`](super::neighbours::ALL_PAIRS_MAX) UAVs, m:
    /// `formation_range_m`, or 2 R_f up to [`MAX_REACH`].
    #[inline]
    pub fn formation_range(&self) -> f64 {
        self.formation_range_m
            .unwrap_or((2.0 * self.formation_radius_m).min(MAX_REACH))
    }

    /// The squared distance beyond which the formation term acts: R_f² for
    /// the pull, 0 for the spring (inside R_safe the collision term acts
    /// instead).
    #[inline]
    pub fn formation_from2(&self) -> f64 {
        match self.formation_law {
            FormationLaw::Pull => self.formation_radius_m * self.formation_radius_m,
            FormationLaw::Spring => 0.0,
        }
    }
}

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
pub fn capped(f: DVec2, cap: f64) -> DVec2 {
    let m2 = f.length_squared();
    if m2 > cap * cap {
        f * (cap / m2.sqrt())
    } else {
        f
    }
}

/// `k_a (p_g − p) / |p_g − p|`, zero within 1e-9 m of the goal.
#[inline]
pub fn goal_field(p: DVec2, goal: DVec2, k_a: f64, near: f64) -> DVec2 {
    let d = goal - p;
    let len = d.length();
    if len < 1e-9 {
        DVec2::ZERO
    } else if len < near {
        d * (k_a / near)
    } else {
        d * (k_a / len)
    }
}

/// Khatib repulsion of one convex piece at `p`: `η (1/ρ − 1/ρ0) / ρ² · n`
/// inside ρ0 (the forward sensor's range, docs/MODEL.md §3), with n away from the
/// piece's nearest point (toward the nearest boundary point from inside, where
/// ρ is the floor).
#[inline]
pub fn piece_field(p: DVec2, piece: &ConvexPolygon, params: &FieldParams, rho0: f64) -> DVec2 {
    let proj = piece.project_local_point(p, false);
    let delta = p - proj.point;
    let dist = delta.length();
    if !proj.is_inside && dist >= rho0 {
        return DVec2::ZERO;
    }
    let n = if dist < 1e-12 {
        return DVec2::ZERO;
    } else if proj.is_inside {
        -delta / dist
    } else {
        delta / dist
    };
    let rho = if proj.is_inside {
        params.obstacle_min_distance_m
    } else {
        dist.max(params.obstacle_min_distance_m)
    };
    n * (params.obstacle_gain * (1.0 / rho - 1.0 / rho0) / (rho * rho))
}

/// The summed, capped obstacle field of the `sensed` obstacles at `p`; each
/// convex piece of a polygon acts on its own ([`piece_field`]); `rho0` is
/// the sensing range.
pub fn obstacle_field<'a>(
    p: DVec2,
    sensed: impl IntoIterator<Item = &'a Obstacle>,
    params: &FieldParams,
    rho0: f64,
) -> DVec2 {
    let mut f = DVec2::ZERO;
    for o in sensed {
        if o.distance_lower_bound(p) >= rho0 {
            continue;
        }
        for piece in &o.pieces {
            f += piece_field(p, piece, params, rho0);
        }
    }
    capped(f, params.obstacle_cap)
}

/// The collision-avoidance term of UAV j on UAV i, `B (1/d − 1/R_safe) / d² · e_ij`,
/// from `away = p_i − p_j` and `d2 = |away|²`, for `0 < d2 < R_safe²` (the
/// callers test the range; the pair is skipped outside it).
#[inline]
pub fn collision_pair(away: DVec2, d2: f64, params: &FieldParams) -> DVec2 {
    let d = d2.sqrt();
    away * (params.collision_gain * (1.0 / d - 1.0 / params.safe_radius_m) / (d2 * d))
}

/// The weight of the formation term of UAV j on UAV i at distance `d > R_f`,
/// `k_f (d − R_f) / d`: the term is `weight · (p_j − p_i)`, before the
/// division by N − 1 (or by the neighbour count of large swarms).
#[inline]
pub fn formation_weight(d: f64, params: &FieldParams) -> f64 {
    params.formation_gain * (d - params.formation_radius_m) / d
}

/// The formation term of UAV j on UAV i, `k_f (d − R_f) (p_j − p_i) / d`, from
/// `toward = p_j − p_i` and `d2 = |toward|²`, for `d > R_f`.
#[inline]
pub fn formation_pair(toward: DVec2, d2: f64, params: &FieldParams) -> DVec2 {
    toward * formation_weight(d2.sqrt(), params)
}

/// Collision and formation fields of every UAV at `positions` (all pairs),
/// capped and normalised as docs/MODEL.md §3 says. Writes into `out[i].collision`
/// and `out[i].formation`.
pub fn swarm_fields(positions: &[DVec2], params: &FieldParams, out: &mut [Forces]) {
    let n = positions.len();
    swarm_fields_within(positions, &[], params, out, |_, _| true, |_| n);
}

/// [`swarm_fields`] (or [`swarm_fields_grouped`], given each UAV's group
/// and the groups' sizes) of UAVs flying at heights `alts` (docs/MODEL.md
/// §9b.2): the collision field from the 3D distance (its horizontal part),
/// the formation field in plan. With `alts` empty, the 2D fields.
pub fn swarm_fields_at(
    positions: &[DVec2],
    alts: &[f64],
    groups: Option<(&[usize], &[usize])>,
    params: &FieldParams,
    out: &mut [Forces],
) {
    let n = positions.len();
    match groups {
        None => swarm_fields_within(positions, alts, params, out, |_, _| true, |_| n),
        Some((group, sizes)) => swarm_fields_within(
            positions,
            alts,
            params,
            out,
            |i, j| group[i] == group[j],
            |i| sizes[group[i]],
        ),
    }
}

/// The squared height difference of UAVs `i` and `j` (0 in 2D, `alts` empty).
#[inline]
pub fn lift2(alts: &[f64], i: usize, j: usize) -> f64 {
    if alts.is_empty() {
        0.0
    } else {
        let dz = alts[i] - alts[j];
        dz * dz
    }
}

/// [`swarm_fields`] for a swarm in groups (docs/MODEL.md §4c): the collision
/// field over every pair, the formation field over the pairs of one group,
/// divided by the group's size less one. `group[i]` is UAV `i`'s group,
/// `sizes[g]` the UAVs of group `g`.
pub fn swarm_fields_grouped(
    positions: &[DVec2],
    group: &[usize],
    sizes: &[usize],
    params: &FieldParams,
    out: &mut [Forces],
) {
    swarm_fields_at(positions, &[], Some((group, sizes)), params, out);
}

/// The collision field over every pair, the formation field over the pairs
/// with `same(i, j)`, UAV `i`'s divided by `size(i) − 1` (its swarm's or its
/// group's size).
fn swarm_fields_within(
    positions: &[DVec2],
    alts: &[f64],
    params: &FieldParams,
    out: &mut [Forces],
    same: impl Fn(usize, usize) -> bool,
    size: impl Fn(usize) -> usize,
) {
    // One loop for each: the 2D one adds no height term at all.
    if alts.is_empty() {
        pair_sums::<false>(positions, alts, params, out, same, size);
    } else {
        pair_sums::<true>(positions, alts, params, out, same, size);
    }
}

/// [`swarm_fields_within`]'s sums; with `D3`, the collision field's
/// distance counts the heights `alts`.
#[inline(always)]
fn pair_sums<const D3: bool>(
    positions: &[DVec2],
    alts: &[f64],
    params: &FieldParams,
    out: &mut [Forces],
    same: impl Fn(usize, usize) -> bool,
    size: impl Fn(usize) -> usize,
) {
    let n = positions.len();
    for f in out.iter_mut() {
        f.collision = DVec2::ZERO;
        f.formation = DVec2::ZERO;
    }
    let r_safe2 = params.safe_radius_m * params.safe_radius_m;
    let r_f2 = params.formation_from2();
    for i in 0..n {
        let pi = positions[i];
        for j in i + 1..n {
            let pj = positions[j];
            let d2 = pi.distance_squared(pj);
            let d2c = if D3 { d2 + lift2(alts, i, j) } else { d2 };
            if d2c < r_safe2 && d2c > 1e-18 {
                let c = collision_pair(pi - pj, d2c, params);
                out[i].collision += c;
                out[j].collision -= c;
            } else if d2 > r_f2 && same(i, j) {
                let f = formation_pair(pj - pi, d2, params);
                out[i].formation += f;
                out[j].formation -= f;
            }
        }
    }
    for (i, f) in out.iter_mut().enumerate() {
        let m = size(i);
        let norm = if m > 1 { 1.0 / (m - 1) as f64 } else { 0.0 };
        f.collision = capped(f.collision, params.collision_cap);
        f.formation *= norm;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The first reconstruction's gains and radii (the values below are theirs).
    fn params() -> FieldParams {
        crate::scenario::profile::reconstruction().fields
    }

    /// docs/MODEL.md §3's collision term written from its words, for comparison.
    fn collision_by_hand(pi: DVec2, pj: DVec2) -> DVec2 {
        let d = pi.distance(pj);
        let e = (pi - pj) / d;
        e * (2.0e6 * (1.0 / d - 1.0 / 150.0) / (d * d))
    }

    fn close(a: DVec2, b: DVec2, tol: f64) -> bool {
        (a - b).length() <= tol * b.length().max(1e-12)
    }

    #[test]
    fn goal_field_has_constant_magnitude() {
        let f = goal_field(DVec2::new(0.0, 0.0), DVec2::new(3.0, 4.0), 2.0, 0.0);
        assert!(close(f, DVec2::new(1.2, 1.6), 1e-12));
        let far = goal_field(DVec2::new(0.0, 0.0), DVec2::new(3000.0, 4000.0), 2.0, 0.0);
        assert!(close(far, f, 1e-12));
        assert_eq!(goal_field(DVec2::ONE, DVec2::ONE, 2.0, 0.0), DVec2::ZERO);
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
        assert_eq!(
            f,
            piece_field(DVec2::new(200.0, 50.0), &sq.pieces[0], &k, 150.0)
        );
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
        let c = collision_pair(DVec2::new(100.0, 0.0), 1.0e4, &k);
        assert!(close(
            c,
            DVec2::new(2.0e6 * (0.01 - 1.0 / 150.0) / 1.0e4, 0.0),
            1e-12
        ));
        for (pi, pj) in [
            (DVec2::new(3.0, 4.0), DVec2::new(40.0, -70.0)),
            (DVec2::new(-12.5, 0.0), DVec2::new(0.0, 9.0)),
        ] {
            let got = collision_pair(pi - pj, pi.distance_squared(pj), &k);
            assert!(close(got, collision_by_hand(pi, pj), 1e-12));
        }
        // Two UAVs 149.9 m apart (inside R_safe) push each other apart; 150.1 m apart, not at all.
        let mut out = vec![Forces::default(); 2];
        swarm_fields(&[DVec2::ZERO, DVec2::new(149.9, 0.0)], &k, &mut out);
        assert!(out[0].collision.x < 0.0 && out[1].collision.x > 0.0);
        swarm_fields(&[DVec2::ZERO, DVec2::new(150.1, 0.0)], &k, &mut out);
        assert_eq!(out[0].collision, DVec2::ZERO);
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
        // The pair term is docs/MODEL.md's k_f (d − R_f) (p_j − p_i) / d.
        let (pi, pj) = (DVec2::new(10.0, 20.0), DVec2::new(700.0, -300.0));
        let d = pi.distance(pj);
        let by_hand = (pj - pi) * (0.004 * (d - 400.0) / d);
        assert!(close(
            formation_pair(pj - pi, pi.distance_squared(pj), &k),
            by_hand,
            1e-12
        ));
    }
}
