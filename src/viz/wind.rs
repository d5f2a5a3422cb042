//! A steady wind (docs/MODEL.md §9e) as the viewer draws it: a sparse grid
//! of arrows over the ROI, each the wind's velocity times [`ARROW_S`],
//! logged once (the wind does not change); and at each frame every UAV's
//! air and ground velocity, [`VELOCITY_S`] of each.

use super::base::{VizError, to_point};
use super::layout::Paths;
use glam::DVec2;
use rerun::RecordingStream;
use surveil_core::scenario::Scenario;

/// The entity a scenario with `[wind]` adds to [`super::layout::ENTITIES`].
pub const ENTITY: (&str, &str) = ("world/wind", "Arrows2D");

/// Seconds of wind per arrow: an arrow is where the air moves in that time.
pub const ARROW_S: f64 = 20.0;

/// The arrows' colour.
const WIND: [u8; 4] = [150, 200, 255, 150];

/// The entities of every UAV's air and ground velocity (in a wind).
pub const VELOCITY: [(&str, &str); 2] = [
    ("world/velocity/air", "Arrows2D"),
    ("world/velocity/ground", "Arrows2D"),
];

/// Seconds of flight per velocity arrow.
pub const VELOCITY_S: f64 = 6.0;

/// Every UAV's air velocity (white) and ground velocity (the wind's blue)
/// in `f`, if it flies in a wind.
pub fn log_velocities(
    rec: &RecordingStream,
    p: &Paths,
    f: &surveil_core::sim::Frame,
) -> Result<(), VizError> {
    if f.ground_velocity.len() != f.states.len() || f.states.is_empty() {
        return Ok(());
    }
    let origins: Vec<[f32; 2]> = f.states.iter().map(|s| to_point(s.pos())).collect();
    let air = f
        .states
        .iter()
        .map(|s| to_point(s.v * DVec2::from_angle(s.theta) * VELOCITY_S));
    let ground = f.ground_velocity.iter().map(|&g| to_point(g * VELOCITY_S));
    for ((path, _), (arrows, color, name)) in VELOCITY.iter().zip([
        (air.collect::<Vec<_>>(), [255, 255, 255, 200], "air"),
        (ground.collect::<Vec<_>>(), [120, 190, 255, 230], "ground"),
    ]) {
        rec.log(
            p.at(path),
            &rerun::Arrows2D::from_vectors(arrows)
                .with_origins(origins.iter().copied())
                .with_colors([color])
                .with_radii([rerun::Radius::new_ui_points(1.2)])
                .with_labels([format!("{name} velocity ({VELOCITY_S:.0} s)")])
                .with_show_labels(false)
                .with_draw_order(46.0),
        )?;
    }
    Ok(())
}

/// The grid of wind arrows of `sc`, if it has a wind.
pub fn log_static(rec: &RecordingStream, p: &Paths, sc: &Scenario) -> Result<(), VizError> {
    let Some(w) = sc.wind() else {
        return Ok(());
    };
    let v = w.vector();
    let roi = sc.world().roi;
    let k = 5;
    let at = |i: usize, n: f64| (i as f64 + 0.5) / k as f64 * n;
    let origins: Vec<[f32; 2]> = (0..k * k)
        .map(|i| to_point(DVec2::new(at(i % k, roi.width), at(i / k, roi.height))))
        .collect();
    let d = to_point(v * ARROW_S);
    rec.log_static(
        p.at(ENTITY.0),
        &rerun::Arrows2D::from_vectors(vec![d; origins.len()])
            .with_origins(origins)
            .with_colors([WIND])
            .with_radii([rerun::Radius::new_ui_points(1.5)])
            .with_labels([format!(
                "wind {:.1} m/s from {:.0}° (arrows: {ARROW_S:.0} s of it)",
                w.speed_mps, w.from_deg
            )])
            .with_show_labels(false)
            .with_draw_order(15.0),
    )?;
    Ok(())
}
