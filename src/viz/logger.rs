//! [`Logger`]: turns [`Frame`]s into Rerun archetypes under the layout of [`super::layout`].

use super::colors::{self, Rgba};
use super::layout::{Paths, SIM_TIME, STEP};
use super::trails::Trails;
use super::{events, heatmap};
use crate::scenario::{ObstacleSensing, Scenario};
use crate::sim::{Frame, GridSnapshot};
use crate::swarm::fields::Forces;
use crate::world::{Roi, Side};
use glam::DVec2;
use rerun::RecordingStream;

/// A failure to log.
#[derive(Debug, thiserror::Error)]
pub enum VizError {
    /// Rerun refused the data or the sink.
    #[error("rerun: {0}")]
    Rerun(#[from] rerun::RecordingStreamError),
    /// A simulation thread panicked.
    #[error("a simulation thread panicked")]
    Panicked,
}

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
}

impl Default for VizOptions {
    fn default() -> Self {
        Self {
            log_every: 2.0,
            heatmap_every: 30.0,
            trail_window: 300.0,
            forces: true,
            focus: None,
        }
    }
}

/// Above this many UAVs the recording is decimated so that it stays usable in
/// the viewer: no labels, one colour, no sectors or force arrows, and trails
/// for [`TRACKED_MAX`] UAVs only (every k-th).
pub const LARGE_SWARM: usize = 100;
/// The default sim seconds between frames: 2, or 10 above 1000 UAVs (which
/// keeps a 10,000-UAV recording near 100 MB per simulated hour).
pub fn default_log_every(uavs: usize) -> f64 {
    if uavs > 1000 { 10.0 } else { 2.0 }
}

/// Most UAVs given a trail in a large swarm.
pub const TRACKED_MAX: usize = 100;

/// Sets the recording's time on this thread to `t` seconds, step `step`.
pub fn set_time(rec: &RecordingStream, t: f64, step: u64) {
    rec.set_duration_secs(SIM_TIME, t);
    rec.set_time_sequence(STEP, step as i64);
}

/// The metric series: path under the root, and name.
const SERIES: [(&str, &str); 5] = [
    ("metrics/coverage", "coverage (fraction)"),
    ("metrics/sensed_area_m2", "real-time sensed area (m²)"),
    ("metrics/age_mean_s", "mean cell age (s)"),
    ("metrics/separation_m", "min separation (m)"),
    ("metrics/clearance_m", "min obstacle clearance (m)"),
];

/// Logs one simulation's frames into a recording, under one root.
pub struct Logger {
    rec: RecordingStream,
    p: Paths,
    opts: VizOptions,
    trails: Trails,
    roi: Roi,
    obstacles: Vec<Vec<[f32; 2]>>,
    obstacle_names: Vec<String>,
    rc: f32,
    range: f64,
    half_angle: f64,
    omni: bool,
    age_full: f32,
    gravity: f64,
    /// Metres of arrow per m/s² of field.
    force_scale: f32,
    last_goal: Option<(Side, DVec2)>,
    last_sensed: Option<Vec<usize>>,
    /// Decimated logging (more than [`LARGE_SWARM`] UAVs).
    large: bool,
    /// The UAVs that get trails.
    tracked: Vec<usize>,
    /// Cells per heatmap pixel along each axis.
    block: usize,
}

pub(crate) fn f2(p: DVec2) -> [f32; 2] {
    [p.x as f32, p.y as f32]
}

fn closed(v: &[[f32; 2]]) -> Vec<[f32; 2]> {
    let mut s = v.to_vec();
    if let Some(first) = v.first() {
        s.push(*first);
    }
    s
}

impl Logger {
    /// Arrow length (m) per unit of field (m/s²): the goal arrow (k_a) is 4 % of the ROI's larger side.
    pub fn force_scale(sc: &Scenario) -> f32 {
        (0.04 * sc.world.roi.width.max(sc.world.roi.height) / sc.fields.goal_gain) as f32
    }

    /// A logger under `root` (`""` for a single run); logs the static scene.
    pub fn new(
        rec: RecordingStream,
        root: &str,
        sc: &Scenario,
        opts: VizOptions,
    ) -> Result<Self, VizError> {
        let obstacles = sc
            .world
            .obstacles
            .iter()
            .map(|o| o.vertices.iter().map(|v| f2(*v)).collect())
            .collect();
        let large = sc.uavs > LARGE_SWARM;
        let tracked: Vec<usize> = if large {
            let every = sc.uavs.div_ceil(TRACKED_MAX);
            (0..sc.uavs).step_by(every).collect()
        } else {
            (0..sc.uavs).collect()
        };
        let logger = Self {
            rec,
            p: Paths::new(root),
            opts,
            trails: Trails::new(tracked.len(), opts.trail_window),
            roi: sc.world.roi,
            obstacles,
            obstacle_names: sc.world.obstacles.iter().map(|o| o.name.clone()).collect(),
            rc: sc.sensing.rc as f32,
            range: sc.sensing.obstacle_range,
            half_angle: sc.sensing.half_angle,
            omni: sc.sensing.mode == ObstacleSensing::Omni,
            age_full: sc.metrics.age_threshold as f32,
            gravity: sc.dynamics.gravity,
            force_scale: Self::force_scale(sc),
            last_goal: None,
            last_sensed: None,
            large,
            tracked,
            block: heatmap::block(sc),
        };
        logger.log_static(sc)?;
        Ok(logger)
    }

    fn log_static(&self, sc: &Scenario) -> Result<(), VizError> {
        let (rec, p) = (&self.rec, &self.p);
        rec.log_static(p.world(), &rerun::Transform3D::from_scale([1.0, -1.0, 1.0]))?;
        let (w, h) = (self.roi.width as f32, self.roi.height as f32);
        rec.log_static(
            p.at("world/roi"),
            &rerun::LineStrips2D::new([[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h], [0.0, 0.0]]])
                .with_colors([colors::ROI])
                .with_radii([rerun::Radius::new_ui_points(1.0)])
                .with_draw_order(10.0),
        )?;
        rec.log_static(
            p.at("world/obstacles"),
            &rerun::LineStrips2D::new(self.obstacles.iter().map(|o| closed(o)))
                .with_colors([colors::OBSTACLE])
                .with_radii([rerun::Radius::new_ui_points(2.0)])
                .with_labels(self.obstacle_names.iter().cloned())
                .with_draw_order(20.0),
        )?;
        let cell = (sc.world.cell * self.block as f64) as f32;
        for name in ["world/coverage", "world/age"] {
            rec.log_static(
                p.at(name),
                &rerun::Transform3D::from_scale([cell, cell, 1.0]),
            )?;
        }
        let doc = format!(
            "Force arrows: {:.1} m of arrow per m/s² of field (the goal arrow, k_a = {} m/s², is {:.0} m). \
             Goal yellow, obstacle green, collision blue, formation pink, total white.",
            self.force_scale,
            sc.fields.goal_gain,
            self.force_scale as f64 * sc.fields.goal_gain
        );
        rec.log_static(p.at("world/forces"), &rerun::TextDocument::new(doc))?;
        for (path, name) in SERIES {
            rec.log_static(p.at(path), &rerun::SeriesLines::new().with_names([name]))?;
        }
        if self.opts.focus.is_some() {
            super::focus::log_static(rec, p)?;
        }
        Ok(())
    }

    /// Names the metric series `"<label>: …"` and draws them in `color`, so
    /// that several runs overlaid in one plot can be told apart (`compare`).
    pub fn style_series(&self, label: &str, color: [u8; 4]) -> Result<(), VizError> {
        for (path, name) in SERIES {
            self.rec.log_static(
                self.p.at(path),
                &rerun::SeriesLines::new()
                    .with_names([format!("{label}: {name}")])
                    .with_colors([color]),
            )?;
        }
        Ok(())
    }

    fn set_time(&self, t: f64, step: u64) {
        set_time(&self.rec, t, step);
    }

    /// Logs one frame.
    pub fn log_frame(&mut self, f: &Frame) -> Result<(), VizError> {
        self.log_events(f)?;
        self.set_time(f.t, f.step);
        let (rec, p) = (&self.rec, &self.p);
        let pos: Vec<[f32; 2]> = f.states.iter().map(|s| f2(s.pos())).collect();
        let uav_colors: Vec<Rgba> = if self.large {
            vec![colors::uav(0)]
        } else {
            (0..pos.len()).map(colors::uav).collect()
        };
        let mut points = rerun::Points2D::new(pos.iter().copied())
            .with_colors(uav_colors.iter().copied())
            .with_radii([rerun::Radius::new_ui_points(if self.large {
                2.0
            } else {
                5.0
            })])
            .with_draw_order(40.0);
        if !self.large {
            points = points.with_labels((0..pos.len()).map(|i| format!("UAV {i}")));
        }
        rec.log(p.at("world/uavs"), &points)?;
        self.trails.push(f.t, self.tracked.iter().map(|&i| pos[i]));
        rec.log(
            p.at("world/paths"),
            &rerun::LineStrips2D::new(self.trails.recent())
                .with_colors(self.tracked.iter().map(|&i| colors::uav(i)))
                .with_radii([rerun::Radius::new_ui_points(1.0)])
                .with_draw_order(30.0),
        )?;
        rec.log(
            p.at("world/sensing/disks"),
            &rerun::Ellipses2D::from_centers_and_half_sizes(
                pos.iter().copied(),
                [[self.rc, self.rc]],
            )
            .with_colors(uav_colors.iter().map(|c| [c[0], c[1], c[2], 160]))
            .with_line_radii([rerun::Radius::new_ui_points(0.75)])
            .with_draw_order(35.0),
        )?;
        if !self.large {
            let sectors = f.states.iter().map(|s| self.sector(s.pos(), s.theta));
            let sector_colors = f.sensed.iter().map(|ids| {
                if ids.is_empty() {
                    colors::SECTOR_IDLE
                } else {
                    colors::SECTOR_ACTIVE
                }
            });
            rec.log(
                p.at("world/sensing/sectors"),
                &rerun::LineStrips2D::new(sectors)
                    .with_colors(sector_colors)
                    .with_radii([rerun::Radius::new_ui_points(0.75)])
                    .with_draw_order(34.0),
            )?;
        }
        self.log_sensed(f)?;
        self.log_nearest(f)?;
        if self.opts.forces && !self.large {
            self.log_forces(&pos, &f.forces)?;
        }
        self.log_goal(f)?;
        if !f.targets.is_empty() && !self.large {
            // The cell-based planner: each UAV's target cell centre, in its colour.
            self.rec.log(
                self.p.at("world/targets"),
                &rerun::Points2D::new(f.targets.iter().map(|&t| f2(t)))
                    .with_colors(uav_colors.iter().copied())
                    .with_radii([rerun::Radius::new_ui_points(4.0)])
                    .with_draw_order(38.0),
            )?;
        }
        self.log_metrics(f)?;
        if let Some(k) = self.opts.focus {
            self.log_focus(f, k)?;
        }
        if let Some(grid) = &f.grid {
            self.log_grid(grid)?;
        }
        Ok(())
    }

    fn sector(&self, apex: DVec2, heading: f64) -> Vec<[f32; 2]> {
        let (half, segs) = if self.omni {
            (std::f64::consts::PI, 48)
        } else {
            (self.half_angle, 16)
        };
        let mut v = Vec::with_capacity(segs + 3);
        if !self.omni {
            v.push(f2(apex));
        }
        for k in 0..=segs {
            let a = heading - half + 2.0 * half * k as f64 / segs as f64;
            v.push(f2(apex + self.range * DVec2::from_angle(a)));
        }
        if !self.omni {
            v.push(f2(apex));
        }
        v
    }

    fn log_sensed(&mut self, f: &Frame) -> Result<(), VizError> {
        let mut ids: Vec<usize> = f.sensed.iter().flatten().copied().collect();
        ids.sort_unstable();
        ids.dedup();
        if self.last_sensed.as_ref() == Some(&ids) {
            return Ok(());
        }
        self.rec.log(
            self.p.at("world/sensing/sensed_obstacles"),
            &rerun::LineStrips2D::new(ids.iter().map(|&k| closed(&self.obstacles[k])))
                .with_colors([colors::SENSED])
                .with_radii([rerun::Radius::new_ui_points(4.0)])
                .with_draw_order(21.0),
        )?;
        self.last_sensed = Some(ids);
        Ok(())
    }

    fn log_forces(&self, pos: &[[f32; 2]], forces: &[Forces]) -> Result<(), VizError> {
        let arrows = super::forces::arrows(forces, self.force_scale);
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

    fn log_focus(&self, f: &Frame, k: usize) -> Result<(), VizError> {
        super::focus::log(&self.rec, &self.p, f, k, self.rc, self.gravity)
    }

    fn log_nearest(&self, f: &Frame) -> Result<(), VizError> {
        let near: Vec<_> = f
            .states
            .iter()
            .zip(&f.nearest)
            .filter_map(|(s, n)| n.map(|n| (s.pos(), n)))
            .collect();
        self.rec.log(
            self.p.at("world/sensing/nearest"),
            &rerun::LineStrips2D::new(near.iter().map(|(p, n)| [f2(*p), f2(n.point)]))
                .with_colors([colors::SENSED])
                .with_radii([rerun::Radius::new_ui_points(0.75)])
                .with_labels(near.iter().map(|(_, n)| format!("{:.0} m", n.clearance)))
                .with_draw_order(36.0),
        )?;
        Ok(())
    }

    fn log_goal(&mut self, f: &Frame) -> Result<(), VizError> {
        // The cell-based scheme has per-UAV targets (`world/targets`), no shared goal.
        if !f.targets.is_empty() || self.last_goal == Some((f.target_side, f.goal)) {
            return Ok(());
        }
        self.last_goal = Some((f.target_side, f.goal));
        // The target side is highlighted when the goal lies on it (not for a fixed goal inside the ROI).
        let on_side = self.roi.distance_to_side(f.target_side, f.goal).abs() < 1e-6;
        let label = if on_side {
            format!("goal ({})", f.target_side)
        } else {
            "goal".to_string()
        };
        self.rec.log(
            self.p.at("world/goal"),
            &rerun::Points2D::new([f2(f.goal)])
                .with_colors([colors::GOAL])
                .with_radii([rerun::Radius::new_ui_points(9.0)])
                .with_labels([label])
                .with_draw_order(50.0),
        )?;
        let side: Vec<[[f32; 2]; 2]> = if on_side {
            let (a, b) = self.roi.side_ends(f.target_side);
            vec![[f2(a), f2(b)]]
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

    fn log_metrics(&self, f: &Frame) -> Result<(), VizError> {
        let values = [
            ("metrics/coverage", f.coverage),
            ("metrics/sensed_area_m2", f.sensed_area),
            ("metrics/age_mean_s", f.age_mean),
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

    fn log_events(&self, f: &Frame) -> Result<(), VizError> {
        events::log(&self.rec, &self.p, f, &self.obstacle_names, self.large)?;
        Ok(())
    }

    fn log_grid(&self, g: &GridSnapshot) -> Result<(), VizError> {
        let coarse;
        let g = if self.block > 1 {
            coarse = heatmap::downsample(g, self.block);
            &coarse
        } else {
            g
        };
        let (w, h) = (g.nx as u32, g.ny as u32);
        let (age, cov) = heatmap::images(g, self.age_full);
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

    /// Logs the end of the run: the full paths.
    pub fn finish(&mut self, last: &Frame) -> Result<(), VizError> {
        self.set_time(last.t, last.step);
        self.rec.log(
            self.p.at("world/paths/full"),
            &rerun::LineStrips2D::new(self.trails.full().iter().cloned())
                .with_colors(self.tracked.iter().map(|&i| {
                    let c = colors::uav(i);
                    [c[0], c[1], c[2], 90]
                }))
                .with_radii([rerun::Radius::new_ui_points(0.75)])
                .with_draw_order(29.0),
        )?;
        Ok(())
    }
}
