//! What the recording draws and how often: [`VizOptions`], and the
//! thresholds above which a large swarm's recording is decimated.

/// What is drawn, and how often.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VizOptions {
    /// Sim seconds between frames.
    pub log_every: f64,
    /// Sim seconds between heatmaps (rounded to whole frames).
    pub heatmap_every: f64,
    /// Seconds of trail re-logged each frame.
    pub trail_window: f64,
    /// Draw the force arrows.
    pub forces: bool,
    /// Log this UAV's speed, bank, turn radius, field magnitudes and clearance as time series.
    pub focus: Option<usize>,
    /// A viewer watches as the run streams: the plots follow the newest
    /// data (a window of the last [`LIVE_WINDOW_S`] seconds) instead of
    /// spanning the whole run.
    pub live: bool,
}

/// Seconds of data the plots of a live run show.
pub const LIVE_WINDOW_S: f64 = 600.0;

impl Default for VizOptions {
    fn default() -> Self {
        Self {
            log_every: 2.0,
            heatmap_every: 30.0,
            trail_window: 300.0,
            forces: true,
            focus: None,
            live: false,
        }
    }
}

/// Above this many UAVs the recording is decimated so that it stays usable in
/// the viewer: no labels, one colour, no sectors or force arrows, and trails
/// for [`TRACKED_MAX`] UAVs only (every k-th).
pub const LARGE_SWARM: usize = 100;

/// Most UAVs given a trail in a large swarm.
pub const TRACKED_MAX: usize = 100;

/// The default sim seconds between frames: 2, or 10 above 1000 UAVs (which
/// keeps a 10,000-UAV recording near 100 MB per simulated hour).
pub fn default_log_every(uavs: usize) -> f64 {
    if uavs > 1000 { 10.0 } else { 2.0 }
}
