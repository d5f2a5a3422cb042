//! `--focus ID`: one UAV's speed, bank angle, turn radius, field magnitudes and
//! clearance as time series under `focus/`, and a ring around it in the world.

use super::base::VizError;
use super::colors;
use super::layout::Paths;
use rerun::RecordingStream;
use surveil_core::sim::Frame;

/// The focus series' names and colours (static).
pub fn log_static(rec: &RecordingStream, p: &Paths) -> Result<(), VizError> {
    let focus = [
        ("focus/speed_mps", "speed (m/s)", colors::TOTAL),
        ("focus/bank_deg", "bank angle (°, left +)", colors::TOTAL),
        ("focus/turn_radius_m", "turn radius (m)", colors::TOTAL),
        (
            "focus/clearance_m",
            "obstacle clearance (m)",
            colors::SENSED,
        ),
        ("focus/field/goal", "goal", colors::GOAL),
        ("focus/field/obstacle", "obstacle", colors::OBSTACLE_FIELD),
        ("focus/field/collision", "collision", colors::COLLISION),
        ("focus/field/formation", "formation", colors::FORMATION),
        ("focus/field/total", "total", colors::TOTAL),
    ];
    for (path, name, color) in focus {
        rec.log_static(
            p.at(path),
            &rerun::SeriesLines::new()
                .with_names([name])
                .with_colors([color]),
        )?;
    }
    Ok(())
}

/// One frame of UAV `id`, in slot `k` of the frame: the ring (radius a third
/// of Rc `rc`) and the series; `g` is gravity.
pub fn log(
    rec: &RecordingStream,
    p: &Paths,
    f: &Frame,
    k: usize,
    id: usize,
    rc: f32,
    g: f64,
) -> Result<(), VizError> {
    let (Some(s), Some(forces), Some(bank)) = (f.states.get(k), f.forces.get(k), f.bank.get(k))
    else {
        return Ok(());
    };
    let at = [s.x as f32, s.y as f32];
    rec.log(
        p.at("world/focus"),
        &rerun::Ellipses2D::from_centers_and_half_sizes([at], [[rc * 0.35, rc * 0.35]])
            .with_colors([[255, 255, 255, 255]])
            .with_line_radii([rerun::Radius::new_ui_points(2.5)])
            .with_labels([format!("focus: UAV {id}")])
            .with_draw_order(55.0),
    )?;
    let mut series = vec![
        ("focus/speed_mps", s.v),
        ("focus/bank_deg", bank.to_degrees()),
        ("focus/field/goal", forces.goal.length()),
        ("focus/field/obstacle", forces.obstacle.length()),
        ("focus/field/collision", forces.collision.length()),
        ("focus/field/formation", forces.formation.length()),
        ("focus/field/total", forces.total().length()),
    ];
    // Straight flight has no turn radius: leave a gap in the plot.
    let tan = bank.tan().abs();
    if tan > 1e-3 {
        series.push(("focus/turn_radius_m", s.v * s.v / (g * tan)));
    }
    if let Some(n) = f.nearest.get(k).copied().flatten() {
        series.push(("focus/clearance_m", n.clearance));
    }
    for (path, v) in series {
        rec.log(p.at(path), &rerun::Scalars::single(v))?;
    }
    log_ghosts(rec, p, f, k)
}

/// The entities of the focused UAV's beliefs (`[comms]`, docs/MODEL.md §9f).
pub const GHOSTS: [(&str, &str); 2] = [
    ("world/focus/ghosts", "Points2D"),
    ("world/focus/stale", "LineStrips2D"),
];

/// Where the UAV in slot `k` believes each neighbour it hears from is (a
/// hollow ghost labelled with the message's age) and a line from each ghost
/// to the neighbour's true position: a near miss on stale news shows as a
/// long line.
fn log_ghosts(rec: &RecordingStream, p: &Paths, f: &Frame, k: usize) -> Result<(), VizError> {
    let Some(links) = &f.links else {
        return Ok(());
    };
    let n = f.states.len();
    let (mut at, mut labels, mut lines) = (Vec::new(), Vec::new(), Vec::new());
    for j in (0..n).filter(|&j| j != k) {
        let (Some(b), Some(truth)) = (
            links.believed.get(k * n + j).copied().flatten(),
            f.states.get(j),
        ) else {
            continue;
        };
        let age = links.age.get(k * n + j).copied().flatten().unwrap_or(0.0);
        at.push([b.x as f32, b.y as f32]);
        labels.push(format!(
            "UAV {} as {} knows it ({age:.1} s old)",
            f.ids[j], f.ids[k]
        ));
        lines.push(vec![
            [b.x as f32, b.y as f32],
            [truth.x as f32, truth.y as f32],
        ]);
    }
    rec.log(
        p.at(GHOSTS[0].0),
        &rerun::Points2D::new(at)
            .with_colors([[255, 255, 255, 110]])
            .with_radii([rerun::Radius::new_ui_points(7.0)])
            .with_labels(labels)
            .with_draw_order(54.0),
    )?;
    rec.log(
        p.at(GHOSTS[1].0),
        &rerun::LineStrips2D::new(lines)
            .with_colors([[255, 120, 120, 200]])
            .with_radii([rerun::Radius::new_ui_points(1.0)])
            .with_draw_order(53.0),
    )?;
    Ok(())
}
