//! Groups in the viewer (docs/MODEL.md §4c): each group's region outlined in
//! its colour under `world/groups/K` (one entity a group, so that one can be
//! hidden from the viewer's tree), its UAVs drawn in that colour, and its
//! coverage, from each heatmap's grid, under `metrics/groups/K/coverage`.

use super::base::to_point;
use super::colors::{self, Rgba};
use super::layout::Paths;
use super::options::NAMED_GROUPS_MAX;
use glam::DVec2;
use rerun::RecordingStream;
use surveil_core::region_cells;
use surveil_core::scenario::Scenario;
use surveil_core::sim::GridSnapshot;
use surveil_core::swarm::groups::group_of;
use surveil_core::world::{Region, Side};

/// A group's goal as drawn: the point, the side it lies on (its ends, in
/// the ROI's coordinates) and the group's colour.
#[derive(Debug, Clone, PartialEq)]
pub struct GoalMark {
    /// The goal point.
    pub goal: DVec2,
    /// The group's target side, when the goal lies on it.
    pub side: Option<(DVec2, DVec2)>,
    /// The group's colour.
    pub color: Rgba,
}

/// The declared groups, as the logger draws them.
pub struct GroupView {
    names: Vec<String>,
    regions: Vec<Region>,
    /// The group of each UAV id.
    of_id: Vec<usize>,
}

impl GroupView {
    /// The view of `sc`'s groups; `None` for a scenario without `[[groups]]`.
    pub fn new(sc: &Scenario) -> Option<Self> {
        if sc.groups().is_empty() {
            return None;
        }
        Some(Self {
            names: sc.groups().iter().map(|g| g.name.clone()).collect(),
            regions: sc.groups().iter().map(|g| g.region).collect(),
            of_id: (0..sc.uav_ids())
                .map(|id| group_of(sc.groups(), id))
                .collect(),
        })
    }

    /// The colour of UAV `id`: its group's.
    pub fn color(&self, id: usize) -> Rgba {
        colors::uav(self.of_id.get(id).copied().unwrap_or(0))
    }

    /// Where each group's goal is drawn, from each group's (side, goal): the
    /// goal in the group's colour, and the target side along the group's own
    /// region when the goal lies on it.
    pub fn goal_marks(&self, goals: &[(Side, DVec2)]) -> Vec<GoalMark> {
        goals
            .iter()
            .zip(&self.regions)
            .enumerate()
            .map(|(k, (&(side, goal), r))| {
                let on_side = r.roi.distance_to_side(side, r.local(goal)).abs() < 1e-6;
                let (a, b) = r.roi.side_ends(side);
                GoalMark {
                    goal,
                    side: on_side.then(|| (r.global(a), r.global(b))),
                    color: colors::uav(k),
                }
            })
            .collect()
    }

    /// Each group's outline, and the names of its coverage series.
    pub fn log_static(&self, rec: &RecordingStream, p: &Paths) -> rerun::RecordingStreamResult<()> {
        for (k, (name, r)) in self.names.iter().zip(&self.regions).enumerate() {
            let (o, w, h) = (r.origin, r.roi.width, r.roi.height);
            let corners = [
                o,
                o + DVec2::new(w, 0.0),
                o + DVec2::new(w, h),
                o + DVec2::new(0.0, h),
                o,
            ];
            let mut outline = rerun::LineStrips2D::new([corners.map(to_point)])
                .with_colors([colors::uav(k)])
                .with_radii([rerun::Radius::new_ui_points(1.0)])
                .with_draw_order(12.0);
            // A thousand names hide the map (the view's note says so).
            if self.names.len() <= NAMED_GROUPS_MAX {
                outline = outline.with_labels([name.clone()]);
            }
            rec.log_static(p.at(&format!("world/groups/{k}")), &outline)?;
            rec.log_static(
                p.at(&format!("metrics/groups/{k}/coverage")),
                &rerun::SeriesLines::new()
                    .with_names([format!("{name}: coverage")])
                    .with_colors([colors::uav(k)]),
            )?;
        }
        Ok(())
    }

    /// Each group's coverage (its region's surveyable cells ever seen) in `g`.
    pub fn log_coverage(
        &self,
        rec: &RecordingStream,
        p: &Paths,
        g: &GridSnapshot,
    ) -> rerun::RecordingStreamResult<()> {
        for (k, r) in self.regions.iter().enumerate() {
            let (mut seen, mut n) = (0u64, 0u64);
            for (idx, _) in region_cells(r, g.cell, g.nx, g.ny) {
                if !g.ages[idx].is_nan() {
                    n += 1;
                    seen += u64::from(g.seen[idx]);
                }
            }
            if n > 0 {
                rec.log(
                    p.at(&format!("metrics/groups/{k}/coverage")),
                    &rerun::Scalars::single(seen as f64 / n as f64),
                )?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use surveil_core::world::Roi;

    #[test]
    fn a_goal_on_its_side_is_drawn_along_its_own_region() {
        let half = Roi {
            width: 1000.0,
            height: 2000.0,
        };
        let view = GroupView {
            names: vec!["a".into(), "b".into()],
            regions: vec![
                Region::whole(half),
                Region {
                    origin: DVec2::new(1000.0, 0.0),
                    roi: half,
                },
            ],
            of_id: vec![0, 1],
        };
        let marks = view.goal_marks(&[
            (Side::North, DVec2::new(500.0, 2000.0)),
            // Inside the region, not on its east side: no side drawn.
            (Side::East, DVec2::new(1500.0, 700.0)),
        ]);
        let (a, b) = marks[0].side.unwrap();
        assert_eq!((a.y, b.y), (2000.0, 2000.0));
        assert_eq!((a.x.min(b.x), a.x.max(b.x)), (0.0, 1000.0));
        assert_eq!(marks[1].side, None);
        assert_ne!(marks[0].color, marks[1].color);
        let east = view.goal_marks(&[
            (Side::North, DVec2::new(500.0, 2000.0)),
            (Side::East, DVec2::new(2000.0, 700.0)),
        ]);
        let (a, b) = east[1].side.unwrap();
        assert_eq!((a.x, b.x), (2000.0, 2000.0));
        assert_eq!((a.y.min(b.y), a.y.max(b.y)), (0.0, 2000.0));
    }
}
