//! The rules a parameter section's `validate()` applies to its values
//! (finite, positive, in a range, a whole number of steps), each failure an
//! [`Invalid`] naming the key within the section. The scenario adds the
//! section's name, the file and the line.

/// A value a section refused: its key within the section (`rc_m`,
/// `composite_s[2]`) and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("`{key}`: {why}")]
#[non_exhaustive]
pub struct Invalid {
    /// The key, relative to its section.
    pub key: String,
    /// Why the value was refused.
    pub why: String,
}

impl Invalid {
    /// The refusal of `key`'s value, for `why`.
    pub fn new(key: impl Into<String>, why: impl Into<String>) -> Self {
        Self {
            key: key.into(),
            why: why.into(),
        }
    }
}

/// `v`, if finite.
pub fn finite(key: &str, v: f64) -> Result<f64, Invalid> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Invalid::new(
            key,
            format!("must be a finite number, got {v}"),
        ))
    }
}

/// `v`, if finite and more than 0.
pub fn positive(key: &str, v: f64) -> Result<f64, Invalid> {
    finite(key, v)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(Invalid::new(
            key,
            format!("must be greater than 0, got {v}"),
        ))
    }
}

/// `v`, if finite and not below 0.
pub fn non_negative(key: &str, v: f64) -> Result<f64, Invalid> {
    finite(key, v)?;
    if v >= 0.0 {
        Ok(v)
    } else {
        Err(Invalid::new(key, format!("must not be negative, got {v}")))
    }
}

/// `v`, if `lo < v ≤ hi`.
pub fn in_open_closed(key: &str, v: f64, lo: f64, hi: f64) -> Result<f64, Invalid> {
    finite(key, v)?;
    if v > lo && v <= hi {
        Ok(v)
    } else {
        Err(Invalid::new(
            key,
            format!("must be in ({lo}, {hi}], got {v}"),
        ))
    }
}

/// `v`, if `lo ≤ v ≤ hi`.
pub fn in_closed(key: &str, v: f64, lo: f64, hi: f64) -> Result<f64, Invalid> {
    finite(key, v)?;
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(Invalid::new(
            key,
            format!("must be from {lo} to {hi}, got {v}"),
        ))
    }
}

/// The number of steps `dt` that `v` s holds, if whole (within rounding) and
/// at least one.
pub fn whole_steps(key: &str, v: f64, dt: f64) -> Result<u64, Invalid> {
    let steps = v / dt;
    let whole = steps.round();
    if whole < 1.0 {
        return Err(Invalid::new(
            key,
            format!("{v} s is shorter than one time step (dt_s = {dt} s)"),
        ));
    }
    if (steps - whole).abs() > 1e-6 * whole.max(1.0) {
        return Err(Invalid::new(
            key,
            format!(
                "{v} s is not a whole number of time steps of {dt} s ({steps:.3} steps): \
                 use {} or {}",
                tidy(steps.floor() * dt),
                tidy((steps.floor() + 1.0) * dt)
            ),
        ));
    }
    Ok(whole as u64)
}

/// `x` rounded to 9 decimals, for messages (0.3, not 0.30000000000000004).
pub fn tidy(x: f64) -> f64 {
    (x * 1e9).round() / 1e9
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_rule_names_the_key_and_the_bound() {
        assert_eq!(
            positive("a", 0.0).unwrap_err().to_string(),
            "`a`: must be greater than 0, got 0"
        );
        assert_eq!(
            finite("a", f64::NAN).unwrap_err().why,
            "must be a finite number, got NaN"
        );
        assert!(non_negative("a", 0.0).is_ok() && non_negative("a", -1.0).is_err());
        assert!(
            in_open_closed("a", 1.0, 0.0, 1.0).is_ok()
                && in_open_closed("a", 0.0, 0.0, 1.0).is_err()
        );
        assert!(in_closed("a", 0.0, 0.0, 1.0).is_ok() && in_closed("a", 1.5, 0.0, 1.0).is_err());
        assert_eq!(whole_steps("a", 0.3, 0.1), Ok(3));
        assert_eq!(
            whole_steps("a", 0.25, 0.1).unwrap_err().why,
            "0.25 s is not a whole number of time steps of 0.1 s (2.500 steps): use 0.2 or 0.3"
        );
    }
}
