//! The recording's entity layout (DESIGN.md) and the default blueprint.
//!
//! Every path sits under an optional root (`""` for `run`, `"<scheme>/"` for
//! `compare`). The world is drawn with +y up: the 2D view's origin is `/`, and
//! `<root>world` carries a Transform3D that flips y (rerun's 2D views put +y down).

use rerun::blueprint::{
    Blueprint, ContainerLike, Horizontal, Spatial2DView, TextLogView, TimePanel, TimeSeriesView,
    Vertical,
};

/// Timeline of simulated seconds.
pub const SIM_TIME: &str = "sim_time";
/// Timeline of step numbers.
pub const STEP: &str = "step";

/// Entity paths of one simulation's recording under a root.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Paths {
    root: String,
}

impl Paths {
    /// Paths under `root` (`""`, or a name such as `"composite"`).
    pub fn new(root: &str) -> Self {
        let root = root.trim_matches('/');
        Self {
            root: if root.is_empty() {
                String::new()
            } else {
                format!("{root}/")
            },
        }
    }
    /// `<root><rel>`.
    pub fn at(&self, rel: &str) -> String {
        format!("{}{rel}", self.root)
    }
    /// The world root.
    pub fn world(&self) -> String {
        self.at("world")
    }
}

/// Every entity a `run` recording holds (relative to its root), with the archetype logged there.
pub const ENTITIES: &[(&str, &str)] = &[
    ("world", "Transform3D"),
    ("world/roi", "LineStrips2D"),
    ("world/obstacles", "LineStrips2D"),
    ("world/coverage", "Image"),
    ("world/age", "Image"),
    ("world/uavs", "Points2D"),
    ("world/paths", "LineStrips2D"),
    ("world/paths/full", "LineStrips2D"),
    ("world/sensing/disks", "Ellipses2D"),
    ("world/sensing/sectors", "LineStrips2D"),
    ("world/sensing/sensed_obstacles", "LineStrips2D"),
    ("world/forces/goal", "Arrows2D"),
    ("world/forces/obstacle", "Arrows2D"),
    ("world/forces/collision", "Arrows2D"),
    ("world/forces/formation", "Arrows2D"),
    ("world/forces/total", "Arrows2D"),
    ("world/goal", "Points2D"),
    ("world/goal/side", "LineStrips2D"),
    ("metrics/coverage", "Scalars"),
    ("metrics/sensed_area_m2", "Scalars"),
    ("metrics/age_mean_s", "Scalars"),
    ("metrics/separation_m", "Scalars"),
    ("metrics/clearance_m", "Scalars"),
    ("events", "TextLog"),
];

fn plots(p: &Paths) -> Vec<ContainerLike> {
    vec![
        TimeSeriesView::new("Coverage")
            .with_origin(p.at("metrics/coverage"))
            .into(),
        TimeSeriesView::new("Sensed area (m²)")
            .with_origin(p.at("metrics/sensed_area_m2"))
            .into(),
        TimeSeriesView::new("Mean age (s)")
            .with_origin(p.at("metrics/age_mean_s"))
            .into(),
        TimeSeriesView::new("Separation & clearance (m)")
            .with_contents([p.at("metrics/separation_m"), p.at("metrics/clearance_m")])
            .into(),
        TextLogView::new("Events")
            .with_origin(p.at("events"))
            .into(),
    ]
}

fn world_view(name: &str, p: &Paths) -> Spatial2DView {
    Spatial2DView::new(name)
        .with_origin("/")
        .with_contents([format!("{}/**", p.world())])
}

/// The `run` blueprint: the world large on the left, the plots and the event log
/// on the right, the time panel on `sim_time`, following the latest data.
pub fn run_blueprint(title: &str) -> Blueprint {
    let p = Paths::new("");
    let right = Vertical::new(plots(&p)).with_row_shares([1.0, 1.0, 1.0, 1.0, 1.2]);
    let root = Horizontal::new([world_view(title, &p).into(), right.into()])
        .with_column_shares([2.2, 1.0]);
    Blueprint::new(root)
        .with_auto_views(false)
        .with_time_panel(following())
}

/// The time panel on `sim_time`, following: a recording opens at its end.
pub fn following() -> TimePanel {
    TimePanel::new()
        .with_timeline(SIM_TIME)
        .with_play_state(rerun::blueprint::components::PlayState::Following)
}
