//! Counting the ~90° and ~180° maneuvers of docs/MODEL.md §5.
//!
//! A maneuver is a maximal run of steps whose turn rate `|Δθ / h|` exceeds a
//! fraction (`metrics.turn_rate_fraction`, 0.2) of the largest rate at the
//! step-start speed; its net (unwrapped) heading change Δ is classed ~90° for
//! 45° ≤ |Δ| < 135° and ~180° for 135° ≤ |Δ| < 270°. With a merge time
//! (`metrics.turn_merge_s`, default 0) a maneuver ends only once the rate has
//! stayed below the threshold that long: a turn broken by a short straight
//! (an obstacle's nudge, a 180° flown as two 90° arcs) counts once.

/// docs/MODEL.md's fraction of the largest turn rate above which a step counts as turning.
pub const TURNING_FRACTION: f64 = 0.2;

/// The turn counter of one UAV.
#[derive(Debug, Clone, PartialEq)]
pub struct TurnCounter {
    fraction: f64,
    merge: f64,
    quiet: f64,
    in_turn: bool,
    net: f64,
    /// Completed ~90° maneuvers.
    pub turns_90: u32,
    /// Completed ~180° maneuvers.
    pub turns_180: u32,
}

impl Default for TurnCounter {
    fn default() -> Self {
        Self::new(TURNING_FRACTION)
    }
}

impl TurnCounter {
    /// A counter for which a step turns when its rate exceeds `fraction` of the limit.
    pub fn new(fraction: f64) -> Self {
        Self::merging(fraction, 0.0)
    }

    /// A counter whose maneuver ends only after `merge` seconds below the threshold.
    pub fn merging(fraction: f64, merge: f64) -> Self {
        Self {
            fraction,
            merge,
            quiet: 0.0,
            in_turn: false,
            net: 0.0,
            turns_90: 0,
            turns_180: 0,
        }
    }

    /// Feeds one step: `dtheta` the step's wrapped heading change, `rate_limit`
    /// the largest turn rate at the step-start speed, `h` the step.
    pub fn observe(&mut self, dtheta: f64, rate_limit: f64, h: f64) {
        if (dtheta / h).abs() > self.fraction * rate_limit {
            self.in_turn = true;
            self.quiet = 0.0;
            self.net += dtheta;
        } else if self.in_turn {
            self.quiet += h;
            // With no merge time the first quiet step ends the maneuver.
            if self.quiet >= self.merge {
                self.close();
            }
        }
    }

    /// Ends an open maneuver (at the end of a run).
    pub fn finish(&mut self) {
        if self.in_turn {
            self.close();
        }
    }

    fn close(&mut self) {
        let d = self.net.abs().to_degrees();
        if (45.0..135.0).contains(&d) {
            self.turns_90 += 1;
        } else if (135.0..270.0).contains(&d) {
            self.turns_180 += 1;
        }
        self.in_turn = false;
        self.quiet = 0.0;
        self.net = 0.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const H: f64 = 0.1;
    const LIMIT: f64 = 0.5; // rad/s

    /// Feeds a heading trace given as a list of (rate, seconds) pieces.
    fn feed(pieces: &[(f64, f64)]) -> TurnCounter {
        feed_into(TurnCounter::default(), pieces)
    }

    fn feed_into(mut c: TurnCounter, pieces: &[(f64, f64)]) -> TurnCounter {
        for &(rate, secs) in pieces {
            for _ in 0..(secs / H).round() as usize {
                c.observe(rate * H, LIMIT, H);
            }
        }
        c.finish();
        c
    }

    #[test]
    fn a_quarter_turn_counts_as_ninety() {
        let secs = std::f64::consts::FRAC_PI_2 / 0.4;
        let c = feed(&[(0.0, 10.0), (0.4, secs), (0.0, 10.0)]);
        assert_eq!((c.turns_90, c.turns_180), (1, 0));
    }

    #[test]
    fn a_half_turn_counts_as_one_eighty_even_when_it_ends_the_run() {
        let secs = std::f64::consts::PI / 0.45;
        let c = feed(&[(0.0, 5.0), (-0.45, secs)]);
        assert_eq!((c.turns_90, c.turns_180), (0, 1));
    }

    #[test]
    fn an_s_curve_is_two_ninety_turns_and_weaving_is_none() {
        let q = std::f64::consts::FRAC_PI_2 / 0.4;
        // Left 90°, straight, right 90°.
        let c = feed(&[(0.4, q), (0.0, 3.0), (-0.4, q)]);
        assert_eq!((c.turns_90, c.turns_180), (2, 0));
        // A gentle weave below the rate threshold: no maneuver at all.
        let c = feed(&[(0.09, 20.0), (-0.09, 20.0)]);
        assert_eq!((c.turns_90, c.turns_180), (0, 0));
        // An S without a straight: left then right with no pause nets ~0: not counted.
        let c = feed(&[(0.4, q), (-0.4, q)]);
        assert_eq!((c.turns_90, c.turns_180), (0, 0));
    }

    #[test]
    fn a_merge_time_joins_two_arcs_with_a_short_straight_into_one_turn() {
        let q = std::f64::consts::FRAC_PI_2 / 0.4;
        let arcs = [(0.4, q), (0.0, 3.0), (0.4, q), (0.0, 30.0)];
        let apart = feed(&arcs);
        assert_eq!((apart.turns_90, apart.turns_180), (2, 0));
        let joined = feed_into(TurnCounter::merging(TURNING_FRACTION, 5.0), &arcs);
        assert_eq!((joined.turns_90, joined.turns_180), (0, 1));
        // A straight longer than the merge time still parts them.
        let long = [(0.4, q), (0.0, 8.0), (0.4, q), (0.0, 30.0)];
        let c = feed_into(TurnCounter::merging(TURNING_FRACTION, 5.0), &long);
        assert_eq!((c.turns_90, c.turns_180), (2, 0));
    }
}
