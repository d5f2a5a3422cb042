//! Counting the ~90° and ~180° maneuvers of docs/MODEL.md §5.
//!
//! A maneuver is a maximal run of steps whose turn rate `|Δθ / h|` exceeds a
//! fraction (`metrics.turn_rate_fraction`, 0.2) of the largest rate at the
//! step-start speed; its net (unwrapped) heading change Δ is classed ~90° for
//! 45° ≤ |Δ| < 135° and ~180° for 135° ≤ |Δ| < 270°.

/// docs/MODEL.md's fraction of the largest turn rate above which a step counts as turning.
pub const TURNING_FRACTION: f64 = 0.2;

/// The turn counter of one UAV.
#[derive(Debug, Clone, PartialEq)]
pub struct TurnCounter {
    fraction: f64,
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
        Self {
            fraction,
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
            self.net += dtheta;
        } else if self.in_turn {
            self.close();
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
        let mut c = TurnCounter::default();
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
}
