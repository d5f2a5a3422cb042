//! The collision and formation fields as each UAV's knowledge of its
//! neighbours gives them (docs/MODEL.md §9f): the terms of §3 summed over the
//! neighbours it has heard from, each at its believed position. With exact
//! beliefs they are the all-pairs sums of [`swarm_fields_at`] bit for bit.
//!
//! [`swarm_fields_at`]: super::fields::swarm_fields_at

use super::fields::{FieldParams, Forces, capped, collision_pair, formation_pair};
use glam::DVec2;

/// The collision and formation fields of every UAV at `positions` (all
/// pairs, 2D) when UAV `i` places UAV `j` at `positions[j] + offsets[i·n + j]`
/// and ignores it where that is NaN (no comparison of a NaN distance holds:
/// the pair adds nothing, with no branch of its own). `group`/`sizes` as in
/// [`swarm_fields_at`](super::fields::swarm_fields_at): the formation term
/// within a group, divided by its size less one (the size known from the
/// plan, not from what was heard: nothing divides by a missing neighbour).
pub fn believed_fields(
    positions: &[DVec2],
    offsets: &[DVec2],
    groups: Option<(&[usize], &[usize])>,
    params: &FieldParams,
    out: &mut [Forces],
) {
    let n = positions.len();
    debug_assert_eq!(offsets.len(), n * n);
    let r_safe2 = params.safe_radius_m * params.safe_radius_m;
    let r_f2 = params.formation_from2();
    for (i, f) in out.iter_mut().enumerate().take(n) {
        let pi = positions[i];
        let (mut collision, mut formation) = (DVec2::ZERO, DVec2::ZERO);
        let row = &offsets[i * n..(i + 1) * n];
        for (j, (&pj, &off)) in positions.iter().zip(row).enumerate() {
            if j == i {
                continue;
            }
            let pj = pj + off;
            // The order of the all-pairs sums: for j < i their `-=` of the
            // pair's term from j's side, for j > i their `+=`.
            let d2 = pi.distance_squared(pj);
            if d2 < r_safe2 && d2 > 1e-18 {
                collision += collision_pair(pi - pj, d2, params);
            } else if d2 > r_f2 && groups.is_none_or(|(g, _)| g[i] == g[j]) {
                formation += formation_pair(pj - pi, d2, params);
            }
        }
        let m = groups.map_or(n, |(g, sizes)| sizes[g[i]]);
        let norm = if m > 1 { 1.0 / (m - 1) as f64 } else { 0.0 };
        f.collision = capped(collision, params.collision_cap);
        f.formation = formation * norm;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::swarm::fields::swarm_fields_at;

    fn swarm() -> Vec<DVec2> {
        (0..9)
            .map(|k| {
                let a = k as f64 * 0.9;
                DVec2::new(60.0 * k as f64 * a.cos(), 45.0 * k as f64 * a.sin())
            })
            .collect()
    }

    #[test]
    fn exact_beliefs_give_the_all_pairs_fields_bit_for_bit() {
        let p = crate::scenario::profile::reconstruction().fields;
        let pos = swarm();
        let n = pos.len();
        let exact = vec![DVec2::ZERO; n * n];
        let (mut a, mut b) = (vec![Forces::default(); n], vec![Forces::default(); n]);
        swarm_fields_at(&pos, &[], None, &p, &mut a);
        believed_fields(&pos, &exact, None, &p, &mut b);
        assert_eq!(a, b);
        let (group, sizes) = (vec![0, 1, 0, 1, 0, 1, 0, 1, 0], vec![5, 4]);
        swarm_fields_at(&pos, &[], Some((&group, &sizes)), &p, &mut a);
        believed_fields(&pos, &exact, Some((&group, &sizes)), &p, &mut b);
        assert_eq!(a, b);
        assert!(a.iter().any(|f| f.collision != DVec2::ZERO));
    }

    #[test]
    fn knowing_no_one_gives_no_swarm_field_and_no_nan() {
        let p = crate::scenario::profile::reconstruction().fields;
        let pos = swarm();
        let n = pos.len();
        let mut out = vec![Forces::default(); n];
        believed_fields(&pos, &vec![DVec2::NAN; n * n], None, &p, &mut out);
        assert!(
            out.iter()
                .all(|f| f.collision == DVec2::ZERO && f.formation == DVec2::ZERO)
        );
        // A neighbour believed where it is not moves the field.
        let mut shifted = vec![DVec2::ZERO; n * n];
        shifted[n + 2] = DVec2::new(30.0, 0.0);
        let (mut a, mut b) = (vec![Forces::default(); n], vec![Forces::default(); n]);
        believed_fields(&pos, &vec![DVec2::ZERO; n * n], None, &p, &mut a);
        believed_fields(&pos, &shifted, None, &p, &mut b);
        assert_ne!(a[1], b[1]);
        assert_eq!(a[2], b[2]);
    }
}
