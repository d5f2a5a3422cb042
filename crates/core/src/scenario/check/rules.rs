//! The scenario's maker of errors: the section rules of [`crate::rules`]
//! applied to dotted keys, each failure an [`ScenarioError::Invalid`] naming
//! the source and the key (its line is found later, from the file's text).

use crate::rules::{self, Invalid};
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

    /// A section's refusal, its key under `section` (`schedule`,
    /// `groups[1].schedule`).
    pub(super) fn under(&self, section: &str) -> impl Fn(Invalid) -> ScenarioError + '_ {
        let section = section.to_string();
        move |e: Invalid| self.err(&format!("{section}.{}", e.key), e.why)
    }

    /// A rule's refusal of a whole dotted key.
    fn rule<T>(&self, r: Result<T, Invalid>) -> Result<T, ScenarioError> {
        r.map_err(|e| self.err(&e.key, e.why))
    }

    pub(super) fn finite(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        self.rule(rules::finite(key, v))
    }

    pub(super) fn positive(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        self.rule(rules::positive(key, v))
    }

    pub(super) fn non_negative(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        self.rule(rules::non_negative(key, v))
    }

    /// `lo < v ≤ hi`.
    pub(super) fn in_open_closed(
        &self,
        key: &str,
        v: f64,
        lo: f64,
        hi: f64,
    ) -> Result<f64, ScenarioError> {
        self.rule(rules::in_open_closed(key, v, lo, hi))
    }

    /// `lo ≤ v ≤ hi`.
    pub(super) fn in_closed(
        &self,
        key: &str,
        v: f64,
        lo: f64,
        hi: f64,
    ) -> Result<f64, ScenarioError> {
        self.rule(rules::in_closed(key, v, lo, hi))
    }

    /// `v` is a whole number of steps `dt` (within rounding), at least one.
    pub(super) fn whole_steps(&self, key: &str, v: f64, dt: f64) -> Result<u64, ScenarioError> {
        self.rule(rules::whole_steps(key, v, dt))
    }
}
