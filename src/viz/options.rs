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

/// Above this many UAVs the sensing disks are not drawn either (the coverage
/// heatmap shows what they see), and frames are 30 sim s apart by default.
pub const HUGE_SWARM: usize = 20_000;

/// Above this many groups their regions are outlined without their names.
pub const NAMED_GROUPS_MAX: usize = 100;

/// The default sim seconds between frames: 2, 10 above 1000 UAVs (which
/// keeps a 10,000-UAV recording near 140 MB per simulated hour), 30 above
/// [`HUGE_SWARM`].
pub fn default_log_every(uavs: usize) -> f64 {
    if uavs > HUGE_SWARM {
        30.0
    } else if uavs > 1000 {
        10.0
    } else {
        2.0
    }
}

/// What a swarm of `uavs` UAVs in `groups` groups leaves out of its
/// recording, said in the view (`None`: nothing).
pub fn decimation_note(uavs: usize, groups: usize) -> Option<String> {
    if uavs <= LARGE_SWARM {
        return None;
    }
    let mut note = format!(
        "{uavs} UAVs: drawn without labels, sensing sectors or force arrows; trails for          {TRACKED_MAX} of them (one id in {}); near misses, stuck UAVs and oscillations{} are          logged as counts per frame, without markers (the metrics JSON has every event)",
        uavs.div_ceil(TRACKED_MAX),
        if groups > 1 {
            ", and the groups' goal switches,"
        } else {
            ""
        }
    );
    if uavs > HUGE_SWARM {
        note += &format!(
            "; above {HUGE_SWARM} UAVs the sensing disks are not drawn (the coverage heatmap shows              what they see)"
        );
    }
    if groups > NAMED_GROUPS_MAX {
        note += &format!("; {groups} groups outlined without their names");
    }
    Some(note + ".")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_note_says_what_each_size_leaves_out() {
        assert_eq!(decimation_note(LARGE_SWARM, 1), None);
        let large = decimation_note(400, 1).unwrap();
        assert!(
            large.starts_with("400 UAVs: drawn without labels"),
            "{large}"
        );
        assert!(large.contains("(one id in 4)"), "{large}");
        assert!(
            !large.contains("goal switches") && !large.contains("disks"),
            "{large}"
        );
        let huge = decimation_note(100_000, 1000).unwrap();
        assert!(huge.contains("goal switches"), "{huge}");
        assert!(huge.contains("sensing disks are not drawn"), "{huge}");
        assert!(
            huge.contains("1000 groups outlined without their names"),
            "{huge}"
        );
        assert_eq!(default_log_every(HUGE_SWARM + 1), 30.0);
        assert_eq!(default_log_every(HUGE_SWARM), 10.0);
        assert_eq!(default_log_every(1000), 2.0);
    }
}
