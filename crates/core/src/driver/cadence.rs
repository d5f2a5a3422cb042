//! When a frame and a heatmap are due: the one cadence every command uses.

/// Frames every `frame_steps` steps (and at step 0 and at the end), the
/// coverage grid in every `grid_frames`-th frame and in the last one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Cadence {
    /// Steps between frames (at least 1).
    pub frame_steps: u64,
    /// Frames between heatmaps (at least 1).
    pub grid_frames: u64,
}

impl Cadence {
    /// A frame every `log_every` sim seconds and a heatmap every
    /// `heatmap_every` (both rounded to whole steps and frames, at least one)
    /// for steps of `dt` seconds.
    ///
    /// ```
    /// use surveil_core::driver::Cadence;
    /// let c = Cadence::new(0.1, 2.0, 30.0);
    /// assert_eq!((c.frame_steps, c.grid_frames), (20, 15));
    /// assert_eq!(Cadence::new(0.1, 0.01, 0.001), Cadence { frame_steps: 1, grid_frames: 1 });
    /// ```
    pub fn new(dt: f64, log_every: f64, heatmap_every: f64) -> Self {
        let whole = |x: f64| {
            if x.is_finite() {
                (x.round() as u64).max(1)
            } else {
                1
            }
        };
        Self {
            frame_steps: whole(log_every / dt),
            grid_frames: whole(heatmap_every / log_every),
        }
    }

    /// Whether a frame is due after step `step` (not the last one, which always gets one).
    pub fn frame_due(&self, step: u64) -> bool {
        step.is_multiple_of(self.frame_steps)
    }

    /// Whether frame number `frame` (0 = the first) carries the coverage grid.
    pub fn grid_due(&self, frame: u64) -> bool {
        frame.is_multiple_of(self.grid_frames)
    }
}
