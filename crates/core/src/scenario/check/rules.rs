//! The checks every section uses: a value finite, positive, in a range, each
//! failure an [`ScenarioError::Invalid`] naming the source and the key.

use crate::scenario::ScenarioError;

/// Makes the errors of one source.
pub(super) struct Check<'a> {
    pub(super) source: &'a str,
}

impl Check<'_> {
    /// The error for `key`.
    pub(super) fn err(&self, key: &str, message: impl Into<String>) -> ScenarioError {
        ScenarioError::Invalid {
            source_name: self.source.into(),
            line: None,
            key: key.into(),
            message: message.into(),
        }
    }

    pub(super) fn finite(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be a finite number, got {v}")))
        }
    }

    pub(super) fn positive(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        self.finite(key, v)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be greater than 0, got {v}")))
        }
    }

    pub(super) fn non_negative(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        self.finite(key, v)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("must not be negative, got {v}")))
        }
    }

    /// `lo < v ≤ hi`.
    pub(super) fn in_range(
        &self,
        key: &str,
        v: f64,
        lo: f64,
        hi: f64,
    ) -> Result<f64, ScenarioError> {
        self.finite(key, v)?;
        if v > lo && v <= hi {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be in ({lo}, {hi}], got {v}")))
        }
    }

    /// `lo ≤ v ≤ hi`.
    pub(super) fn within(&self, key: &str, v: f64, lo: f64, hi: f64) -> Result<f64, ScenarioError> {
        self.finite(key, v)?;
        if (lo..=hi).contains(&v) {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be from {lo} to {hi}, got {v}")))
        }
    }

    /// `v` is a whole number of steps `dt` (within rounding), at least one.
    pub(super) fn whole_steps(&self, key: &str, v: f64, dt: f64) -> Result<u64, ScenarioError> {
        let steps = v / dt;
        let whole = steps.round();
        if whole < 1.0 {
            return Err(self.err(
                key,
                format!("{v} s is shorter than one time step (dt_s = {dt} s)"),
            ));
        }
        if (steps - whole).abs() > 1e-6 * whole.max(1.0) {
            return Err(self.err(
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
}

/// `x` rounded to 9 decimals, for messages (0.3, not 0.30000000000000004).
pub(super) fn tidy(x: f64) -> f64 {
    (x * 1e9).round() / 1e9
}
