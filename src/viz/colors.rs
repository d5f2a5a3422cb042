//! Colours of the recording: one per UAV, the article's Figure 1 colours for the
//! fields, and the age heatmap's colour table.

use surveil_core::swarm::schedule::Scheme;

/// RGBA.
pub type Rgba = [u8; 4];

/// One colour per UAV (cycled past twelve): Tableau's 10 and two more.
pub const UAV: [Rgba; 12] = [
    [31, 119, 180, 255],
    [255, 127, 14, 255],
    [44, 160, 44, 255],
    [214, 39, 40, 255],
    [148, 103, 189, 255],
    [140, 86, 75, 255],
    [227, 119, 194, 255],
    [127, 127, 127, 255],
    [188, 189, 34, 255],
    [23, 190, 207, 255],
    [255, 187, 120, 255],
    [152, 223, 138, 255],
];

/// The colour of UAV `i`.
pub fn uav(i: usize) -> Rgba {
    UAV[i % UAV.len()]
}

/// The colour of a scheme wherever schemes are told apart (compare's overlay
/// plots, reproduce's figures).
pub fn scheme(s: Scheme) -> Rgba {
    match s {
        Scheme::Fixed => [120, 120, 120, 255],
        Scheme::ToAndFro => [214, 69, 50, 255],
        Scheme::Quarter => [50, 120, 200, 255],
        Scheme::Composite => [40, 160, 70, 255],
        Scheme::CellBased => [220, 150, 20, 255],
        Scheme::AgeSeeking => [150, 70, 180, 255],
        Scheme::Loop => [230, 90, 160, 255],
        Scheme::Lawnmower => [120, 90, 40, 255],
        Scheme::External => [20, 170, 170, 255],
        // A scheme newer than this viewer code.
        _ => [200, 200, 200, 255],
    }
}

/// `c` mixed halfway with white: the same scheme in a second series (fewer UAVs).
pub fn lighter(c: Rgba) -> Rgba {
    let mix = |x: u8| ((u16::from(x) + 255) / 2) as u8;
    [mix(c[0]), mix(c[1]), mix(c[2]), c[3]]
}

/// Goal field: yellow (Figure 1).
pub const GOAL: Rgba = [255, 215, 0, 255];
/// Obstacle field: green.
pub const OBSTACLE_FIELD: Rgba = [0, 200, 80, 255];
/// Collision field: blue.
pub const COLLISION: Rgba = [40, 120, 255, 255];
/// Formation field: pink.
pub const FORMATION: Rgba = [255, 105, 180, 255];
/// Total field: white.
pub const TOTAL: Rgba = [255, 255, 255, 255];
/// Incidents: a UAV lost or joining.
pub const INCIDENT: Rgba = [235, 80, 235, 255];
/// No-fly zones, and their events.
pub const NO_FLY: Rgba = [255, 120, 30, 255];
/// Obstacles' outlines.
pub const OBSTACLE: Rgba = [230, 50, 50, 255];
/// A loop's planned path (docs/MODEL.md §4d), shared by its UAVs.
pub const PLAN: Rgba = [235, 235, 235, 150];
/// The least mean age any strategy could have (docs/MODEL.md §9c), under the mean age.
pub const BOUND: Rgba = [170, 170, 170, 255];
/// Obstacles currently sensed.
pub const SENSED: Rgba = [255, 160, 0, 255];
/// The ROI's outline.
pub const ROI: Rgba = [200, 200, 200, 255];
/// Forward sectors sensing nothing.
pub const SECTOR_IDLE: Rgba = [180, 180, 180, 90];
/// Forward sectors sensing an obstacle.
pub const SECTOR_ACTIVE: Rgba = [255, 160, 0, 220];
/// Blocked cells of the heatmap.
pub const BLOCKED: Rgba = [70, 70, 70, 255];
/// Never-seen cells, drawn over the age map by the coverage layer.
pub const UNSEEN: Rgba = [0, 0, 0, 150];

/// Viridis control points, from fresh (0) to stale (1).
const AGE_STOPS: [[f32; 3]; 6] = [
    [253.0, 231.0, 37.0],
    [122.0, 209.0, 81.0],
    [34.0, 168.0, 132.0],
    [42.0, 120.0, 142.0],
    [65.0, 68.0, 135.0],
    [68.0, 1.0, 84.0],
];

/// Colour of a cell of age `age` when `full` is the age drawn darkest
/// (yellow = just seen, purple = `full` or older); NaN = blocked.
pub fn age(age: f32, full: f32) -> Rgba {
    if age.is_nan() {
        return BLOCKED;
    }
    let x = (age / full).clamp(0.0, 1.0) * (AGE_STOPS.len() - 1) as f32;
    let k = (x.floor() as usize).min(AGE_STOPS.len() - 2);
    let f = x - k as f32;
    let (a, b) = (AGE_STOPS[k], AGE_STOPS[k + 1]);
    let c = |i: usize| (a[i] + (b[i] - a[i]) * f).round() as u8;
    [c(0), c(1), c(2), 255]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn age_colours_run_from_yellow_to_purple() {
        assert_eq!(age(0.0, 600.0), [253, 231, 37, 255]);
        assert_eq!(age(600.0, 600.0), [68, 1, 84, 255]);
        assert_eq!(age(6000.0, 600.0), [68, 1, 84, 255]);
        assert_eq!(age(f32::NAN, 600.0), BLOCKED);
        assert_eq!(age(120.0, 600.0), [122, 209, 81, 255]);
    }
}
