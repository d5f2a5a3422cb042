//! A steady wind (docs/MODEL.md §9e) as the viewer draws it: a sparse grid
//! of arrows over the ROI, each the wind's velocity times [`ARROW_S`],
//! logged once (the wind does not change).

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
