//! The per-entity drawing of a frame: sectors, sensed obstacles, force
//! arrows, nearest-obstacle lines, the goal, the metric series, events and
//! the heatmaps (the [`Logger`]'s helpers).

use super::base::{VizError, closed, set_time, to_point};
use super::colors;
use super::logger::Logger;
use super::{events, heatmap};
use glam::DVec2;
use surveil_core::metrics::EventKind;
use surveil_core::sim::{Frame, GridSnapshot};
use surveil_core::swarm::fields::Forces;

impl Logger {
    pub(super) fn sector(&self, apex: DVec2, heading: f64) -> Vec<[f32; 2]> {
        let (half, segs) = if self.scene.omni {
            (std::f64::consts::PI, 48)
        } else {
            (self.scene.half_angle, 16)
        };
        let mut v = Vec::with_capacity(segs + 3);
        if !self.scene.omni {
            v.push(to_point(apex));
        }
        for k in 0..=segs {
            let a = heading - half + 2.0 * half * k as f64 / segs as f64;
            v.push(to_point(apex + self.scene.range * DVec2::from_angle(a)));
        }
        if !self.scene.omni {
            v.push(to_point(apex));
        }
        v
    }

    pub(super) fn log_sensed(&mut self, f: &Frame) -> Result<(), VizError> {
        let mut ids: Vec<usize> = f.sensed.iter().flatten().copied().collect();
        ids.sort_unstable();
        ids.dedup();
        if self.drawn.last_sensed.as_ref() == Some(&ids) {
            return Ok(());
        }
        self.rec.log(
            self.p.at("world/sensing/sensed_obstacles"),
            &rerun::LineStrips2D::new(ids.iter().map(|&k| closed(&self.scene.obstacles[k])))
                .with_colors([colors::SENSED])
                .with_radii([rerun::Radius::new_ui_points(4.0)])
                .with_draw_order(21.0),
        )?;
        self.drawn.last_sensed = Some(ids);
        Ok(())
    }

    pub(super) fn log_forces(&self, pos: &[[f32; 2]], forces: &[Forces]) -> Result<(), VizError> {
        let arrows = super::forces::arrows(forces, self.scene.force_scale);
        for ((path, color, _), vectors) in super::forces::KINDS.iter().zip(arrows) {
            self.rec.log(
                self.p.at(path),
                &rerun::Arrows2D::from_vectors(vectors)
                    .with_origins(pos.iter().copied())
                    .with_colors([*color])
                    .with_radii([rerun::Radius::new_ui_points(1.0)])
                    .with_draw_order(45.0),
            )?;
        }
        Ok(())
    }

    pub(super) fn log_focus(&self, f: &Frame, k: usize) -> Result<(), VizError> {
        // UAV id `k`, wherever it flies in the frame (nothing once it is lost).
        match f.ids.iter().position(|&id| id == k) {
            Some(slot) => super::focus::log(
                &self.rec,
                &self.p,
                f,
                slot,
                k,
                self.scene.rc,
                self.scene.gravity,
            ),
            None => Ok(()),
        }
    }

    pub(super) fn log_nearest(&self, f: &Frame) -> Result<(), VizError> {
        let near: Vec<_> = f
            .states
            .iter()
            .zip(&f.nearest)
            .filter_map(|(s, n)| n.map(|n| (s.pos(), n)))
            .collect();
        self.rec.log(
            self.p.at("world/sensing/nearest"),
            &rerun::LineStrips2D::new(near.iter().map(|(p, n)| [to_point(*p), to_point(n.point)]))
                .with_colors([colors::SENSED])
                .with_radii([rerun::Radius::new_ui_points(0.75)])
                .with_labels(near.iter().map(|(_, n)| format!("{:.0} m", n.clearance)))
                .with_draw_order(36.0),
        )?;
        Ok(())
    }

    /// The goal (or, `per_uav`, each UAV's own on the target side) and the side.
    pub(super) fn log_goal(&mut self, f: &Frame, per_uav: bool) -> Result<(), VizError> {
        if f.plan.is_some() && !f.targets.is_empty() {
            // A plan's goals: each UAV's point a look-ahead along its path.
            let points = rerun::Points2D::new(f.targets.iter().map(|&g| to_point(g)))
                .with_colors(f.ids.iter().map(|&id| colors::uav(id)))
                .with_radii([rerun::Radius::new_ui_points(3.0)]);
            self.rec
                .log(self.p.at("world/goal"), &points.with_draw_order(50.0))?;
            return Ok(());
        }
        if !f.group_goals.is_empty() {
            return self.log_group_goals(f);
        }
        // The cell-based planner's targets are cells, not points of a side:
        // they are `world/targets`, and there is no shared goal.
        if !f.targets.is_empty() && !per_uav {
            return Ok(());
        }
        // One goal for the swarm, or one per UAV on the target side (the
        // `per-uav` rule), each in its UAV's colour, unlabelled (the event
        // log names the side).
        let goals: Vec<DVec2> = if f.targets.is_empty() {
            vec![f.goal]
        } else {
            f.targets.clone()
        };
        let drawn = Some((f.target_side, goals.clone()));
        if self.drawn.last_goal == drawn {
            return Ok(());
        }
        self.drawn.last_goal = drawn;
        // The target side is highlighted when the goal lies on it (not for a fixed goal inside the ROI).
        let on_side = self.scene.roi.distance_to_side(f.target_side, f.goal).abs() < 1e-6
            || !f.targets.is_empty();
        let label = if on_side {
            format!("goal ({})", f.target_side)
        } else {
            "goal".to_string()
        };
        let points = if f.targets.is_empty() {
            rerun::Points2D::new([to_point(f.goal)])
                .with_colors([colors::GOAL])
                .with_radii([rerun::Radius::new_ui_points(9.0)])
                .with_labels([label])
        } else {
            rerun::Points2D::new(goals.iter().map(|&g| to_point(g)))
                .with_colors(f.ids.iter().map(|&id| colors::uav(id)))
                .with_radii([rerun::Radius::new_ui_points(6.0)])
        };
        self.rec
            .log(self.p.at("world/goal"), &points.with_draw_order(50.0))?;
        let side: Vec<[[f32; 2]; 2]> = if on_side {
            let (a, b) = self.scene.roi.side_ends(f.target_side);
            vec![[to_point(a), to_point(b)]]
        } else {
            Vec::new()
        };
        self.rec.log(
            self.p.at("world/goal/side"),
            &rerun::LineStrips2D::new(side)
                .with_colors([[255, 215, 0, 200]])
                .with_radii([rerun::Radius::new_ui_points(5.0)])
                .with_draw_order(15.0),
        )?;
        Ok(())
    }

    /// Every group's goal, and the side it lies on drawn along its own
    /// region, in the group's colour (when one changed).
    fn log_group_goals(&mut self, f: &Frame) -> Result<(), VizError> {
        let Some(groups) = &self.groups else {
            return Ok(());
        };
        if self.drawn.group_goals == f.group_goals {
            return Ok(());
        }
        self.drawn.group_goals.clone_from(&f.group_goals);
        let marks = groups.goal_marks(&f.group_goals);
        self.rec.log(
            self.p.at("world/goal"),
            &rerun::Points2D::new(marks.iter().map(|m| to_point(m.goal)))
                .with_colors(marks.iter().map(|m| m.color))
                .with_radii([rerun::Radius::new_ui_points(5.0)])
                .with_draw_order(50.0),
        )?;
        let sides = marks.iter().filter_map(|m| m.side);
        self.rec.log(
            self.p.at("world/goal/side"),
            &rerun::LineStrips2D::new(sides.map(|(a, b)| [to_point(a), to_point(b)]))
                .with_colors(marks.iter().filter(|m| m.side.is_some()).map(|m| m.color))
                .with_radii([rerun::Radius::new_ui_points(3.0)])
                .with_draw_order(15.0),
        )?;
        Ok(())
    }

    pub(super) fn log_metrics(&self, f: &Frame) -> Result<(), VizError> {
        let values = [
            ("metrics/coverage", f.coverage),
            ("metrics/sensed_area_m2", f.sensed_area),
            ("metrics/age_mean_s", f.age_mean),
            ("metrics/age_bound_s", f.age_bound),
            ("metrics/separation_m", f.separation),
            ("metrics/clearance_m", f.clearance),
        ];
        for (path, v) in values {
            if v.is_finite() {
                self.rec.log(self.p.at(path), &rerun::Scalars::single(v))?;
            }
        }
        Ok(())
    }

    /// The frame's events (`per_uav`: the switches name no one goal point).
    pub(super) fn log_events(&self, f: &Frame, per_uav: bool) -> Result<(), VizError> {
        events::log(
            &self.rec,
            &self.p,
            f,
            &self.scene.obstacle_names,
            (self.sampling.large, self.groups.is_some(), per_uav),
        )?;
        Ok(())
    }

    pub(super) fn log_grid(&self, g: &GridSnapshot) -> Result<(), VizError> {
        let coarse;
        let g = if self.scene.block > 1 {
            coarse = heatmap::downsample(g, self.scene.block);
            &coarse
        } else {
            g
        };
        let (w, h) = (g.nx as u32, g.ny as u32);
        let (mut age, cov) = heatmap::images(g, self.scene.age_full);
        if let Some(a) = &self.air3d {
            // The relief, shaded under the age map.
            for (k, px) in age.chunks_exact_mut(4).enumerate() {
                let (i, j) = (k % g.nx, k / g.nx);
                let s = a.shade_at((i as f64 + 0.5) * g.cell, (j as f64 + 0.5) * g.cell);
                for c in &mut px[..3] {
                    *c = (f32::from(*c) * s).round() as u8;
                }
            }
            a.log_ground(&self.rec, &self.p, Some(g), self.scene.age_full)?;
        }
        self.rec.log(
            self.p.at("world/age"),
            &rerun::Image::from_rgba32(age, [w, h]).with_draw_order(-20.0),
        )?;
        self.rec.log(
            self.p.at("world/coverage"),
            &rerun::Image::from_rgba32(cov, [w, h]).with_draw_order(-10.0),
        )?;
        Ok(())
    }

    /// The no-fly zones there now, in their own colour, when the set changes.
    pub(super) fn log_zones(&mut self, f: &Frame) -> Result<(), VizError> {
        if self.drawn.zones.as_ref() == Some(&f.zones)
            || (self.drawn.zones.is_none() && f.zones.is_empty())
        {
            self.drawn.zones.get_or_insert_with(Vec::new);
            return Ok(());
        }
        self.rec.log(
            self.p.at("world/no_fly"),
            &rerun::LineStrips2D::new(f.zones.iter().map(|&k| closed(&self.scene.obstacles[k])))
                .with_colors([colors::NO_FLY])
                .with_radii([rerun::Radius::new_ui_points(3.0)])
                .with_labels(
                    f.zones
                        .iter()
                        .map(|&k| format!("no-fly: {}", self.scene.obstacle_names[k])),
                )
                .with_draw_order(22.0),
        )?;
        self.drawn.zones = Some(f.zones.clone());
        Ok(())
    }

    /// The incidents of the frame: lost UAVs' last positions as markers that
    /// stay, and a vertical mark at each incident's time on the coverage and
    /// age plots (its own two-point series, from 0 to the value at that time).
    pub(super) fn log_incidents(&mut self, f: &Frame) -> Result<(), VizError> {
        let mut lost_changed = false;
        for e in f.events.iter().filter(|e| e.kind.is_incident()) {
            if let (EventKind::UavLost { uav }, Some(at)) = (&e.kind, e.at) {
                self.drawn.lost.push((*uav, to_point(at), e.t));
                lost_changed = true;
            }
            let label = events::label(&e.kind);
            let n = self.drawn.incidents;
            self.drawn.incidents += 1;
            set_time(&self.rec, e.t, e.step);
            for (plot, top) in [("coverage", 1.0), ("age_mean_s", f.age_mean.max(1.0))] {
                let path = self.p.at(&format!("metrics/incidents/{plot}/{n}"));
                self.rec.log_static(
                    path.as_str(),
                    &rerun::SeriesLines::new()
                        .with_names([format!("incident: {label}")])
                        .with_colors([colors::INCIDENT])
                        .with_widths([2.0]),
                )?;
                for y in [0.0, top] {
                    self.rec.log(path.as_str(), &rerun::Scalars::single(y))?;
                }
            }
        }
        if lost_changed {
            self.rec.log(
                self.p.at("world/lost"),
                &rerun::Points2D::new(self.drawn.lost.iter().map(|l| l.1))
                    .with_colors([colors::INCIDENT])
                    .with_radii([rerun::Radius::new_ui_points(6.0)])
                    .with_labels(
                        self.drawn
                            .lost
                            .iter()
                            .map(|(id, _, t)| format!("UAV {id} lost at {t:.0} s")),
                    )
                    .with_draw_order(39.0),
            )?;
        }
        set_time(&self.rec, f.t, f.step);
        Ok(())
    }
}
