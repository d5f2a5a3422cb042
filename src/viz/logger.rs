//! [`Logger`]: turns [`Frame`]s into Rerun archetypes under the layout of [`super::layout`].

use super::base::{VizError, closed, set_time, to_point};
use super::colors::{self, Rgba};
use super::heatmap;
use super::layout::Paths;
use super::options::{HUGE_SWARM, LARGE_SWARM, TRACKED_MAX, VizOptions, decimation_note};
use super::trails::Trails;
use glam::DVec2;
use rerun::RecordingStream;
use surveil_core::driver::FrameSink;
use surveil_core::scenario::Scenario;
use surveil_core::sim::Frame;
use surveil_core::swarm::sensing::ObstacleSensing;
use surveil_core::world::{Roi, Side};

/// The metric series: path under the root, and name.
const SERIES: [(&str, &str); 6] = [
    ("metrics/coverage", "coverage (fraction)"),
    ("metrics/sensed_area_m2", "real-time sensed area (m²)"),
    ("metrics/age_mean_s", "mean cell age (s)"),
    ("metrics/age_bound_s", "least mean age, any strategy (s)"),
    ("metrics/separation_m", "min separation (m)"),
    ("metrics/clearance_m", "min obstacle clearance (m)"),
];

/// Logs one simulation's frames into a recording, under one root.
pub struct Logger {
    pub(super) rec: RecordingStream,
    pub(super) p: Paths,
    pub(super) opts: VizOptions,
    pub(super) trails: Trails,
    /// What does not change during the run.
    pub(super) scene: Scene,
    /// What a large swarm leaves out.
    pub(super) sampling: Sampling,
    /// What was drawn last, to log only changes.
    pub(super) drawn: Drawn,
    /// The declared groups (none without `[[groups]]`).
    pub(super) groups: Option<super::groups::GroupView>,
    /// The 3D view of a scenario that flies at altitude.
    pub(super) air3d: Option<super::air3d::Air3d>,
    /// A fleet with endurance (none without `[energy]`).
    pub(super) fleet: Option<super::fleet::FleetDraw>,
}

/// The run's fixed scene, as the logger draws it.
pub(super) struct Scene {
    pub(super) roi: Roi,
    pub(super) obstacles: Vec<Vec<[f32; 2]>>,
    pub(super) obstacle_names: Vec<String>,
    pub(super) rc: f32,
    pub(super) range: f64,
    pub(super) half_angle: f64,
    pub(super) omni: bool,
    pub(super) age_full: f32,
    pub(super) gravity: f64,
    /// Metres of arrow per m/s² of field.
    pub(super) force_scale: f32,
    /// Cells per heatmap pixel along each axis.
    pub(super) block: usize,
}

/// How a large swarm is decimated.
pub(super) struct Sampling {
    /// Decimated logging (more than [`LARGE_SWARM`] UAVs).
    pub(super) large: bool,
    /// The UAVs that get trails.
    pub(super) tracked: Vec<usize>,
    /// Draw the sensing disks (up to [`HUGE_SWARM`] UAVs).
    pub(super) disks: bool,
}

/// What was last drawn of what changes.
#[derive(Default)]
pub(super) struct Drawn {
    pub(super) last_goal: Option<(Side, Vec<DVec2>)>,
    /// Each group's side and goal, as last drawn.
    pub(super) group_goals: Vec<(Side, DVec2)>,
    pub(super) last_sensed: Option<Vec<usize>>,
    /// The no-fly zones last drawn (`None`: none drawn yet).
    pub(super) zones: Option<Vec<usize>>,
    /// Where each lost UAV was lost: (id, position, time).
    pub(super) lost: Vec<(usize, [f32; 2], f64)>,
    /// Incidents marked on the plots so far.
    pub(super) incidents: usize,
    /// The version of the plan last drawn (docs/MODEL.md §4d).
    pub(super) plan_version: Option<u64>,
}

impl Logger {
    /// Arrow length (m) per unit of field (m/s²): the goal arrow (k_a) is 4 % of the ROI's larger side.
    pub fn force_scale(sc: &Scenario) -> f32 {
        (0.04 * sc.world().roi.width.max(sc.world().roi.height) / sc.fields().goal_gain) as f32
    }

    /// A logger under `root` (`""` for a single run); logs the static scene.
    pub fn new(
        rec: RecordingStream,
        root: &str,
        sc: &Scenario,
        opts: VizOptions,
    ) -> Result<Self, VizError> {
        let obstacles = sc
            .world()
            .obstacles
            .iter()
            .map(|o| o.vertices.iter().map(|v| to_point(*v)).collect())
            .collect();
        let large = sc.uavs() > LARGE_SWARM;
        let ids = sc.uav_ids();
        let tracked: Vec<usize> = if large {
            (0..ids).step_by(ids.div_ceil(TRACKED_MAX)).collect()
        } else {
            (0..ids).collect()
        };
        let tracked_n = tracked.len();
        let logger = Self {
            rec,
            p: Paths::new(root),
            opts,
            trails: Trails::new(tracked.len(), opts.trail_window),
            scene: Scene {
                roi: sc.world().roi,
                obstacles,
                obstacle_names: sc
                    .world()
                    .obstacles
                    .iter()
                    .map(|o| o.name.clone())
                    .collect(),
                rc: sc.sensing().rc_m as f32,
                range: sc.sensing().obstacle_range_m,
                half_angle: sc.sensing().half_angle(),
                omni: sc.sensing().obstacle_sensing == ObstacleSensing::Omni,
                age_full: sc.metrics().age_threshold_s as f32,
                gravity: sc.dynamics().gravity,
                force_scale: Self::force_scale(sc),
                block: heatmap::block(sc),
            },
            sampling: Sampling {
                large,
                tracked,
                disks: sc.uavs() <= HUGE_SWARM,
            },
            drawn: Drawn::default(),
            groups: super::groups::GroupView::new(sc),
            air3d: sc
                .air()
                .map(|a| super::air3d::Air3d::new(sc, a, tracked_n, opts.trail_window)),
            fleet: super::fleet::FleetDraw::new(sc),
        };
        logger.log_static(sc)?;
        // What a large swarm's recording leaves out, said at its start.
        if let Some(note) = decimation_note(sc.uavs(), sc.groups().len()) {
            set_time(&logger.rec, 0.0, 0);
            logger.rec.log(
                logger.p.at("events"),
                &rerun::TextLog::new(note).with_level(rerun::TextLogLevel::INFO),
            )?;
        }
        Ok(logger)
    }

    fn log_static(&self, sc: &Scenario) -> Result<(), VizError> {
        let (rec, p) = (&self.rec, &self.p);
        rec.log_static(p.world(), &rerun::Transform3D::from_scale([1.0, -1.0, 1.0]))?;
        let (w, h) = (self.scene.roi.width as f32, self.scene.roi.height as f32);
        rec.log_static(
            p.at("world/roi"),
            &rerun::LineStrips2D::new([[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h], [0.0, 0.0]]])
                .with_colors([colors::ROI])
                .with_radii([rerun::Radius::new_ui_points(1.0)])
                .with_draw_order(10.0),
        )?;
        // The obstacles that are always there; no-fly zones come and go (`world/no_fly`).
        let fixed: Vec<usize> = (0..self.scene.obstacles.len())
            .filter(|&k| !sc.world().obstacles[k].is_zone())
            .collect();
        rec.log_static(
            p.at("world/obstacles"),
            &rerun::LineStrips2D::new(fixed.iter().map(|&k| closed(&self.scene.obstacles[k])))
                .with_colors([colors::OBSTACLE])
                .with_radii([rerun::Radius::new_ui_points(2.0)])
                .with_labels(fixed.iter().map(|&k| {
                    // The ground above the ceiling is many walls: one label would do, none is clearer.
                    let ground = sc
                        .air()
                        .is_some_and(|a| k >= sc.world().obstacles.len() - a.walls);
                    if ground {
                        String::new()
                    } else {
                        self.scene.obstacle_names[k].clone()
                    }
                }))
                .with_draw_order(20.0),
        )?;
        let cell = (sc.world().cell * self.scene.block as f64) as f32;
        for name in ["world/coverage", "world/age"] {
            rec.log_static(
                p.at(name),
                &rerun::Transform3D::from_scale([cell, cell, 1.0]),
            )?;
        }
        let doc = format!(
            "Force arrows: {:.1} m of arrow per m/s² of field (the goal arrow, k_a = {} m/s², is {:.0} m). \
             Goal yellow, obstacle green, collision blue, formation pink, total white.",
            self.scene.force_scale,
            sc.fields().goal_gain,
            self.scene.force_scale as f64 * sc.fields().goal_gain
        );
        rec.log_static(p.at("world/forces"), &rerun::TextDocument::new(doc))?;
        for (path, name) in SERIES {
            let line = rerun::SeriesLines::new().with_names([name]);
            // The bound drawn apart from the age it bounds: thin and grey.
            let line = if path == "metrics/age_bound_s" {
                line.with_colors([colors::BOUND]).with_widths([1.0])
            } else {
                line
            };
            rec.log_static(p.at(path), &line)?;
        }
        if self.opts.focus.is_some() {
            super::focus::log_static(rec, p)?;
        }
        if let Some(fleet) = &self.fleet {
            fleet.log_static(rec, p)?;
        }
        super::wind::log_static(rec, p, sc)?;
        if let Some(g) = &self.groups {
            g.log_static(rec, p)?;
        }
        if let Some(a) = &self.air3d {
            a.log_static(rec, p, sc)?;
            set_time(rec, 0.0, 0);
            a.log_ground(rec, p, None, self.scene.age_full)?;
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
        // Per-UAV goals on the target side (the `per-uav` rule), not the
        // cell-based planner's cells: once per frame, for the goal and the log.
        let per_uav = !f.targets.is_empty() && super::base::goals_on_side(f, &self.scene.roi);
        self.log_events(f, per_uav)?;
        self.set_time(f.t, f.step);
        let (rec, p) = (&self.rec, &self.p);
        let pos: Vec<[f32; 2]> = f.states.iter().map(|s| to_point(s.pos())).collect();
        let uav_colors: Vec<Rgba> = match (&self.groups, self.sampling.large) {
            // Groups told apart by colour, at any size.
            (Some(g), _) => f.ids.iter().map(|&id| g.color(id)).collect(),
            (None, true) => vec![colors::uav(0)],
            (None, false) => f.ids.iter().map(|&id| colors::uav(id)).collect(),
        };
        let mut points = rerun::Points2D::new(pos.iter().copied())
            .with_colors(uav_colors.iter().copied())
            .with_radii([rerun::Radius::new_ui_points(if self.sampling.large {
                2.0
            } else {
                5.0
            })])
            .with_draw_order(40.0);
        if !self.sampling.large {
            points = points.with_labels(super::fleet::uav_labels(f));
        }
        rec.log(p.at("world/uavs"), &points)?;
        if !self.sampling.large {
            super::wind::log_velocities(rec, p, f)?;
        }
        let tracked = &self.sampling.tracked;
        self.trails.push(
            f.t,
            f.ids
                .iter()
                .zip(&pos)
                .filter_map(|(id, p)| tracked.binary_search(id).ok().map(|k| (k, *p))),
        );
        let (which, strips): (Vec<usize>, Vec<_>) = self.trails.recent().unzip();
        rec.log(
            p.at("world/paths"),
            &rerun::LineStrips2D::new(strips)
                .with_colors(which.iter().map(|&k| {
                    let id = self.sampling.tracked[k];
                    self.groups
                        .as_ref()
                        .map_or(colors::uav(id), |g| g.color(id))
                }))
                .with_radii([rerun::Radius::new_ui_points(1.0)])
                .with_draw_order(30.0),
        )?;
        if self.sampling.disks {
            rec.log(
                p.at("world/sensing/disks"),
                &rerun::Ellipses2D::from_centers_and_half_sizes(
                    pos.iter().copied(),
                    // A camera's footprint at its height (3D), else the disk of Rc.
                    if f.footprints.is_empty() {
                        vec![[self.scene.rc, self.scene.rc]]
                    } else {
                        f.footprints.iter().map(|&r| [r as f32, r as f32]).collect()
                    },
                )
                .with_colors(uav_colors.iter().map(|c| [c[0], c[1], c[2], 160]))
                .with_line_radii([rerun::Radius::new_ui_points(0.75)])
                .with_draw_order(35.0),
            )?;
        }
        if !self.sampling.large {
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
        self.log_zones(f)?;
        self.log_incidents(f)?;
        self.log_nearest(f)?;
        if self.opts.forces && !self.sampling.large {
            self.log_forces(&pos, &f.forces)?;
        }
        self.log_goal(f, per_uav)?;
        self.log_plan(f)?;
        if let Some(fleet) = &mut self.fleet {
            fleet.log(&self.rec, &self.p, f)?;
        }
        if !f.targets.is_empty() && !self.sampling.large && !per_uav {
            // The cell-based planner: each UAV's target cell centre, in its colour.
            self.rec.log(
                self.p.at("world/targets"),
                &rerun::Points2D::new(f.targets.iter().map(|&t| to_point(t)))
                    .with_colors(uav_colors.iter().copied())
                    .with_radii([rerun::Radius::new_ui_points(4.0)])
                    .with_draw_order(38.0),
            )?;
        }
        self.log_metrics(f)?;
        if let Some(a) = &mut self.air3d {
            let arrows =
                (self.opts.forces && !self.sampling.large).then_some(self.scene.force_scale);
            a.log_frame(
                &self.rec,
                &self.p,
                f,
                &uav_colors,
                &self.sampling.tracked,
                self.sampling.large,
                arrows,
            )?;
        }
        if let Some(k) = self.opts.focus {
            self.log_focus(f, k)?;
        }
        if let Some(grid) = &f.grid {
            self.log_grid(grid)?;
            if let Some(g) = &self.groups {
                g.log_coverage(&self.rec, &self.p, grid)?;
            }
        }
        Ok(())
    }

    /// Logs the end of the run: the full paths.
    pub fn finish(&mut self, last: &Frame) -> Result<(), VizError> {
        self.set_time(last.t, last.step);
        self.rec.log(
            self.p.at("world/paths/full"),
            &rerun::LineStrips2D::new(self.trails.full().iter().cloned())
                .with_colors(self.sampling.tracked.iter().map(|&i| {
                    let c = colors::uav(i);
                    [c[0], c[1], c[2], 90]
                }))
                .with_radii([rerun::Radius::new_ui_points(0.75)])
                .with_draw_order(29.0),
        )?;
        if let Some(a) = &self.air3d {
            a.log_full(&self.rec, &self.p, &self.sampling.tracked)?;
        }
        Ok(())
    }
}

impl FrameSink for Logger {
    type Error = VizError;
    fn frame(&mut self, frame: Frame) -> Result<(), VizError> {
        self.log_frame(&frame)
    }
    fn last(&mut self, frame: Frame) -> Result<(), VizError> {
        self.log_frame(&frame)?;
        self.finish(&frame)
    }
}
