//! The run cut at its incidents: per phase, the coverage growth, the mean age
//! and the sensed area, so that the effect of a loss is a number.

use crate::metrics::summary::PhaseSummary;

/// The phase being flown, and those done.
#[derive(Debug, Clone, Default)]
pub(crate) struct Phases {
    done: Vec<PhaseSummary>,
    from: f64,
    coverage_from: f64,
    uavs: usize,
    steps: u64,
    sensed_sum: f64,
    age_sum: f64,
}

impl Phases {
    /// Phases starting at t = 0 with `uavs` flying.
    pub(crate) fn new(uavs: usize) -> Self {
        Self {
            uavs,
            ..Self::default()
        }
    }

    /// One step's sensed area (m²) and mean age (s).
    pub(crate) fn observe(&mut self, sensed_area: f64, age_mean: f64) {
        self.steps += 1;
        self.sensed_sum += sensed_area;
        self.age_sum += age_mean;
    }

    fn summary(&self, to: f64, coverage: f64) -> PhaseSummary {
        let steps = self.steps.max(1) as f64;
        let span = to - self.from;
        PhaseSummary {
            from_s: self.from,
            to_s: to,
            uavs: self.uavs,
            coverage_growth_per_h: if span > 0.0 {
                (coverage - self.coverage_from) / span * 3600.0
            } else {
                0.0
            },
            age_mean_s: self.age_sum / steps,
            sensed_area_mean_m2: self.sensed_sum / steps,
        }
    }

    /// Ends the phase at `t` (coverage `coverage`) and starts the next with `uavs` flying.
    pub(crate) fn cut(&mut self, t: f64, coverage: f64, uavs: usize) {
        if t <= self.from && self.steps == 0 {
            self.uavs = uavs;
            return;
        }
        self.done.push(self.summary(t, coverage));
        *self = Self {
            done: std::mem::take(&mut self.done),
            from: t,
            coverage_from: coverage,
            uavs,
            ..Self::default()
        };
    }

    /// Every phase so far, the one being flown ended at `t`.
    pub(crate) fn all(&self, t: f64, coverage: f64) -> Vec<PhaseSummary> {
        let mut out = self.done.clone();
        if self.steps > 0 {
            out.push(self.summary(t, coverage));
        }
        out
    }
}
