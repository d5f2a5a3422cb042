//! Angles: wrapping a heading into `(-π, π]`.

/// Wraps an angle into `(-π, π]`.
///
/// ```
/// use surveil_core::world::wrap_angle;
/// use std::f64::consts::PI;
/// assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-12);
/// assert_eq!(wrap_angle(-PI), PI);
/// assert!((wrap_angle(20.5 * PI) - PI / 2.0).abs() < 1e-9);
/// ```
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    // Headings move by far less than a turn per step: one add is the usual case.
    let r = if a > PI {
        a - TAU
    } else if a <= -PI {
        a + TAU
    } else {
        return a;
    };
    if r > PI || r <= -PI {
        let r = (a + PI).rem_euclid(TAU) - PI;
        if r <= -PI { r + TAU } else { r }
    } else {
        r
    }
}
