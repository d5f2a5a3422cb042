//! The `validate()` of the metrics' sections: `[metrics]` and `[events]`.

use super::{EventParams, MetricParams};
use crate::rules::{Invalid, in_open_closed, non_negative, positive, whole_steps};

impl MetricParams {
    /// Checks the section for steps of `dt` s (a sample every whole number of them).
    pub fn validate(&self, dt: f64) -> Result<Self, Invalid> {
        let sample_every = positive("sample_every_s", self.sample_every_s)?;
        whole_steps("sample_every_s", sample_every, dt)?;
        positive("age_threshold_s", self.age_threshold_s)?;
        positive("collide_distance_m", self.collide_distance_m)?;
        in_open_closed("turn_rate_fraction", self.turn_rate_fraction, 0.0, 1.0)?;
        non_negative("turn_merge_s", self.turn_merge_s)?;
        non_negative("no_fly_grace_s", self.no_fly_grace_s)?;
        positive("incident_window_s", self.incident_window_s)?;
        Ok(*self)
    }
}

impl EventParams {
    /// Checks the section beside the flown safety radius `safe_radius` and
    /// the file's `file_safe_radius` (before it follows the speed); returns
    /// it with the near miss's default filled in (a quarter of the file's
    /// R_safe: a safety circle that follows the speed keeps the warning's
    /// distance).
    pub fn validate(&self, safe_radius: f64, file_safe_radius: f64) -> Result<Self, Invalid> {
        let near_miss = match self.near_miss_m {
            Some(v) => {
                let v = positive("near_miss_m", v)?;
                if v > safe_radius {
                    return Err(Invalid::new(
                        "near_miss_m",
                        format!(
                            "{v} m is more than R_safe = {} m: a near miss is a pair inside the safety circle",
                            (safe_radius * 10.0).round() / 10.0
                        ),
                    ));
                }
                v
            }
            None => file_safe_radius / 4.0,
        };
        positive("stuck_window_s", self.stuck_window_s)?;
        positive("stuck_progress_m", self.stuck_progress_m)?;
        non_negative("stuck_arrived_m", self.stuck_arrived_m)?;
        positive("oscillation_window_s", self.oscillation_window_s)?;
        if self.oscillation_flips < 2 {
            return Err(Invalid::new(
                "oscillation_flips",
                format!("must be at least 2, got {}", self.oscillation_flips),
            ));
        }
        in_open_closed(
            "oscillation_min_bank_fraction",
            self.oscillation_min_bank_fraction,
            0.0,
            1.0,
        )?;
        non_negative("oscillation_min_hold_s", self.oscillation_min_hold_s)?;
        Ok(Self {
            near_miss_m: Some(near_miss),
            ..*self
        })
    }
}
