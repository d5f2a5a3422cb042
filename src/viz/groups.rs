//! Groups in the viewer (docs/MODEL.md §4c): each group's region outlined in
//! its colour under `world/groups/K` (one entity a group, so that one can be
//! hidden from the viewer's tree), its UAVs drawn in that colour, and its
//! coverage, from each heatmap's grid, under `metrics/groups/K/coverage`.

use super::base::to_point;
use super::colors::{self, Rgba};
use super::layout::Paths;
use crate::coverage::region_cells;
use crate::scenario::Scenario;
use crate::sim::GridSnapshot;
use crate::swarm::groups::group_of;
use crate::world::Region;
use glam::DVec2;
use rerun::RecordingStream;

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
        if sc.groups.is_empty() {
            return None;
        }
        Some(Self {
            names: sc.groups.iter().map(|g| g.name.clone()).collect(),
            regions: sc.groups.iter().map(|g| g.region).collect(),
            of_id: (0..sc.uav_ids())
                .map(|id| group_of(&sc.groups, id))
                .collect(),
        })
    }

    /// The colour of UAV `id`: its group's.
    pub fn color(&self, id: usize) -> Rgba {
        colors::uav(self.of_id.get(id).copied().unwrap_or(0))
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
            rec.log_static(
                p.at(&format!("world/groups/{k}")),
                &rerun::LineStrips2D::new([corners.map(to_point)])
                    .with_colors([colors::uav(k)])
                    .with_radii([rerun::Radius::new_ui_points(1.0)])
                    .with_labels([name.clone()])
                    .with_draw_order(12.0),
            )?;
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
