//! The digits a fitted number is kept to: every evaluation flies the
//! rounded value, so the profile prints what was flown.

/// The significant digits of a fitted number: the fit's targets are known to
/// a few per cent, so a fourth digit would mean nothing.
pub const DIGITS: i32 = 3;

/// `v` to `digits` significant digits, as the shortest decimal that reads
/// back to it (13.525049 → 13.5; 0.00107571 → 0.00108).
pub fn significant(v: f64, digits: i32) -> f64 {
    if !v.is_finite() {
        return v;
    }
    let mantissa = (digits - 1).max(0) as usize;
    format!("{v:.mantissa$e}").parse().unwrap_or(v)
}

#[cfg(test)]
mod tests {
    use super::significant;

    #[test]
    fn fitted_numbers_keep_three_digits() {
        assert_eq!(significant(13.525049442518068, 3), 13.5);
        assert_eq!(significant(0.0010757130479059815, 3), 0.00108);
        assert_eq!(significant(409.72074426094525, 3), 410.0);
        assert_eq!(significant(-2.6079, 3), -2.61);
        assert_eq!(significant(4.0, 3), 4.0);
        assert_eq!(significant(0.0, 3), 0.0);
        assert_eq!(significant(13.525049442518068, 1), 10.0);
    }
}
