//! What every part of the recording shares: the error type, the timelines and
//! the recording's clock, and points as Rerun's `f32` pairs.

use glam::DVec2;
use rerun::RecordingStream;

/// A failure to log.
#[derive(Debug, thiserror::Error)]
pub enum VizError {
    /// Rerun refused the data or the sink.
    #[error("rerun: {0}")]
    Rerun(#[from] rerun::RecordingStreamError),
}

/// Timeline of simulated seconds.
pub const SIM_TIME: &str = "sim_time";
/// Timeline of step numbers.
pub const STEP: &str = "step";

/// Sets the recording's time on this thread to `t` seconds, step `step`.
pub fn set_time(rec: &RecordingStream, t: f64, step: u64) {
    rec.set_duration_secs(SIM_TIME, t);
    rec.set_time_sequence(STEP, step as i64);
}

/// A point as Rerun takes it.
pub fn to_point(p: DVec2) -> [f32; 2] {
    [p.x as f32, p.y as f32]
}

/// A polygon's outline, closed (its first vertex repeated at the end).
pub fn closed(v: &[[f32; 2]]) -> Vec<[f32; 2]> {
    let mut s = v.to_vec();
    if let Some(first) = v.first() {
        s.push(*first);
    }
    s
}

/// Whether the frame's per-UAV goals all lie on its target side (the
/// `per-uav` goal rule), not inside the ROI (the cell-based planner's cells).
pub(super) fn goals_on_side(f: &surveil_core::sim::Frame, roi: &surveil_core::world::Roi) -> bool {
    f.targets
        .iter()
        .all(|&t| roi.distance_to_side(f.target_side, t).abs() < 1e-6)
}
