//! Built-in scenarios with a few values changed, and the ground track of a
//! UAV measured from its positions alone.

use surveil_core::scenario::builtin;
use surveil_core::{Scenario, ScenarioFile};

/// A built-in scenario's file form with a few values changed.
pub fn file(name: &str, edit: impl FnOnce(&mut ScenarioFile)) -> ScenarioFile {
    let mut f = builtin::file(name).unwrap_or_else(|e| panic!("{e}"));
    edit(&mut f);
    f
}

/// A built-in scenario with a few values changed, validated.
/// A built-in scenario with a few values changed, validated.
pub fn scenario(name: &str, edit: impl FnOnce(&mut ScenarioFile)) -> Scenario {
    Scenario::from_file(&file(name, edit), name).unwrap_or_else(|e| panic!("{e}"))
}

/// The ground track of one UAV measured from its positions alone, for
/// checks that do not trust the state's own speed and heading: the chord
/// speeds `|Δp| / h` of two successive steps and the turn rate between them,
/// `wrap(φ₂ − φ₁) / h` with φ the chord directions.
pub struct Track {
    /// The slower of the two chord speeds, m/s.
    pub slower: f64,
    /// The faster, m/s.
    pub faster: f64,
    /// |turn rate| between the chords, rad/s.
    pub turn_rate: f64,
}

/// The track through three successive positions `a`, `b`, `c`, `h` apart in time.
pub fn track(a: glam::DVec2, b: glam::DVec2, c: glam::DVec2, h: f64) -> Track {
    let (u, w) = (b - a, c - b);
    let (s1, s2) = (u.length() / h, w.length() / h);
    let turn = surveil_core::world::wrap_angle(w.y.atan2(w.x) - u.y.atan2(u.x));
    Track {
        slower: s1.min(s2),
        faster: s1.max(s2),
        turn_rate: turn.abs() / h,
    }
}
