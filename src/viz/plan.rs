//! The planned patterns drawn beside the flown paths (docs/MODEL.md §4d):
//! each path flown now (a lawnmower's in its UAV's colour, a loop's in the
//! ROI's), and the lawnmower's strips in their UAV's colour, logged again
//! only when the plan is laid again (a loss, a join).

use super::base::{VizError, closed, to_point};
use super::colors;
use super::logger::Logger;
use surveil_core::sim::Frame;

impl Logger {
    /// `world/plan` and `world/plan/strips`, when the frame's plan is new.
    pub(super) fn log_plan(&mut self, f: &Frame) -> Result<(), VizError> {
        let Some(plan) = &f.plan else {
            return Ok(());
        };
        if self.drawn.plan_version == Some(plan.version) {
            return Ok(());
        }
        self.drawn.plan_version = Some(plan.version);
        let color = |id: Option<usize>| match id {
            Some(id) => {
                let c = colors::uav(id);
                [c[0], c[1], c[2], 170]
            }
            None => colors::PLAN,
        };
        let strips = plan
            .paths
            .iter()
            .map(|(_, pts)| pts.iter().map(|&p| to_point(p)).collect::<Vec<_>>());
        self.rec.log(
            self.p.at("world/plan"),
            &rerun::LineStrips2D::new(strips)
                .with_colors(plan.paths.iter().map(|(id, _)| color(*id)))
                .with_radii([rerun::Radius::new_ui_points(0.75)])
                .with_draw_order(25.0),
        )?;
        let rects = plan.strips.iter().map(|(_, [x0, y0, x1, y1])| {
            closed(
                &[[*x0, *y0], [*x1, *y0], [*x1, *y1], [*x0, *y1]]
                    .map(|[x, y]| to_point(glam::DVec2::new(x, y))),
            )
        });
        self.rec.log(
            self.p.at("world/plan/strips"),
            &rerun::LineStrips2D::new(rects)
                .with_colors(plan.strips.iter().map(|(id, _)| color(Some(*id))))
                .with_radii([rerun::Radius::new_ui_points(2.0)])
                .with_draw_order(12.0),
        )?;
        Ok(())
    }
}
