//! The recording's entity layout (the paths scripts and the tests rely on:
//! [`ENTITIES`], the contract of docs/ARCHITECTURE.md §5.3) and the default
//! blueprint.
//!
//! Every path sits under an optional root (`""` for `run`, `"<scheme>/"` for
//! `compare`). The world is drawn with +y up: the 2D view's origin is `/`, and
//! `<root>world` carries a Transform3D that flips y (rerun's 2D views put +y down).

use super::blueprint::{self, Node, Window};
use super::options::{LIVE_WINDOW_S, VizOptions};
use rerun::external::re_sdk_types::blueprint::components::Corner2D;
use surveil_core::scenario::Scenario;

pub use super::base::{SIM_TIME, STEP};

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
///
/// `world/goal` is the swarm's goal point, or each UAV's own on the target side
/// under the `per-uav` goal rule (in its UAV's colour). Besides these: a
/// `cell-based` run logs `world/targets` (Points2D, each UAV's target cell)
/// instead of `world/goal`; a run with incidents logs
/// `world/no_fly` (LineStrips2D, the zones there now), `world/lost`
/// (Points2D, where UAVs were lost) and `metrics/incidents/{coverage,age_mean_s}/K`
/// (Scalars, a vertical mark per incident); a swarm of more than
/// [`LARGE_SWARM`](super::options::LARGE_SWARM) UAVs leaves out the sectors and
/// the force arrows, one of more than [`HUGE_SWARM`](super::options::HUGE_SWARM)
/// the sensing disks too, and says so in `events` at t = 0; a scenario with
/// groups logs `world/groups/K` (LineStrips2D, group K's region) and
/// `metrics/groups/K/coverage` (Scalars, at each heatmap), and draws each
/// group's goal and target side in `world/goal`; a planned scheme (`loop`,
/// `lawnmower`, docs/MODEL.md §4d) logs `world/plan` (LineStrips2D, each
/// path flown now) and `world/plan/strips` (LineStrips2D, the lawnmower's
/// strips), again when a loss or a join lays the plan again; `compare` adds `summary`
/// (TextDocument) at the top; a scenario at altitude adds [`ENTITIES_3D`]
/// (and `world3d/buildings`, Mesh3D, where it has buildings or walls).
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
    ("world/sensing/nearest", "LineStrips2D"),
    ("world/forces/goal", "Arrows2D"),
    ("world/forces/obstacle", "Arrows2D"),
    ("world/forces/collision", "Arrows2D"),
    ("world/forces/formation", "Arrows2D"),
    ("world/forces/total", "Arrows2D"),
    ("world/goal", "Points2D"),
    ("world/goal/side", "LineStrips2D"),
    ("world/events", "Points2D"),
    ("metrics/coverage", "Scalars"),
    ("metrics/sensed_area_m2", "Scalars"),
    ("metrics/age_mean_s", "Scalars"),
    ("metrics/age_bound_s", "Scalars"),
    ("metrics/separation_m", "Scalars"),
    ("metrics/clearance_m", "Scalars"),
    ("events", "TextLog"),
];

/// What a scenario at altitude (docs/MODEL.md §9b) adds to [`ENTITIES`], under
/// the same root: the 3D view's space (z up, metres), the ground as a mesh
/// (its colours logged at t = 0, hill-shade, and at every heatmap, the age
/// map), the buildings and walls, the UAVs at their heights, their trails
/// and full paths, each camera's footprint on the ground and its cone's
/// edges, and the force arrows at the UAVs' heights (the 2D view's, with
/// the same leave-outs for large swarms).
pub const ENTITIES_3D: &[(&str, &str)] = &[
    ("world3d", "ViewCoordinates"),
    ("world3d/terrain", "Mesh3D"),
    ("world3d/uavs", "Points3D"),
    ("world3d/paths", "LineStrips3D"),
    ("world3d/paths/full", "LineStrips3D"),
    ("world3d/footprints", "LineStrips3D"),
    ("world3d/cones", "LineStrips3D"),
    ("world3d/forces/goal", "Arrows3D"),
    ("world3d/forces/obstacle", "Arrows3D"),
    ("world3d/forces/collision", "Arrows3D"),
    ("world3d/forces/formation", "Arrows3D"),
    ("world3d/forces/total", "Arrows3D"),
];

/// The time window of the plots: the whole run, or (live) the newest data.
pub fn window(sc: &Scenario, live: bool) -> Window {
    if live {
        Window::Last(LIVE_WINDOW_S.min(sc.duration()))
    } else {
        Window::Whole(sc.duration())
    }
}

/// The plots and the event log of one run.
fn plots(p: &Paths, window: Window) -> Vec<Node> {
    let one = |path: &str| vec![p.at(path)];
    vec![
        Node::time_series(
            "Coverage",
            vec![
                p.at("metrics/coverage"),
                p.at("metrics/incidents/coverage/**"),
            ],
            window,
        ),
        Node::time_series("Sensed area (m²)", one("metrics/sensed_area_m2"), window),
        Node::time_series(
            "Mean age (s)",
            vec![
                p.at("metrics/age_mean_s"),
                p.at("metrics/age_bound_s"),
                p.at("metrics/incidents/age_mean_s/**"),
            ],
            window,
        )
        .with_legend(Corner2D::RightTop),
        Node::time_series(
            "Separation & clearance (m)",
            vec![p.at("metrics/separation_m"), p.at("metrics/clearance_m")],
            window,
        )
        .with_legend(Corner2D::RightTop),
        Node::text_log("Events", one("events")),
    ]
}

fn framed(name: &str, contents: Vec<String>, sc: &Scenario) -> Node {
    let (w, h) = (sc.world().roi.width, sc.world().roi.height);
    // The ROI, and a fleet's bases where they lie outside it.
    let (mut x, mut y) = ([0.0_f64, w], [0.0_f64, h]);
    for b in sc.endurance().map_or(&[][..], |e| &e.bases[..]) {
        (x[0], x[1]) = (x[0].min(b.x_m), x[1].max(b.x_m));
        (y[0], y[1]) = (y[0].min(b.y_m), y[1].max(b.y_m));
    }
    let m = 0.04 * (x[1] - x[0]).max(y[1] - y[0]);
    // The world is drawn y-flipped: the view's y range is [-y1, -y0], with a margin.
    Node::spatial2d(
        name,
        contents,
        [[x[0] - m, x[1] + m], [-y[1] - m, -y[0] + m]],
    )
}

/// A 2D view of one world as it is now: the swarm, its recent trails, the
/// age map; the full paths left out (they tangle a long run's view).
pub fn world_view(name: &str, p: &Paths, sc: &Scenario) -> Node {
    framed(
        name,
        vec![
            format!("+ /{}/**", p.world()),
            format!("- /{}", p.at("world/paths/full")),
        ],
        sc,
    )
}

/// The same world with the full paths of the whole run over the obstacles
/// (no heatmaps, no recent trails: the paths alone).
pub fn paths_view(name: &str, p: &Paths, sc: &Scenario) -> Node {
    framed(
        name,
        vec![
            format!("+ /{}/**", p.world()),
            format!("- /{}", p.at("world/age")),
            format!("- /{}", p.at("world/coverage")),
            format!("- /{}", p.at("world/paths")),
            format!("+ /{}", p.at("world/paths/full")),
            format!("- /{}/**", p.at("world/sensing")),
            format!("- /{}/**", p.at("world/forces")),
        ],
        sc,
    )
}

/// The 3D view of a scenario at altitude: the ground, the buildings, the
/// UAVs at their heights (the full paths left out, as in the 2D view).
pub fn world3d_view(name: &str, p: &Paths) -> Node {
    Node::spatial3d(
        name,
        &format!("/{}", p.at("world3d")),
        vec![
            format!("+ /{}/**", p.at("world3d")),
            format!("- /{}", p.at("world3d/paths/full")),
        ],
    )
}

/// The `run` blueprint: the world large on the left (two tabs: the world as
/// it is now, and the full paths), the plots and the event log on the right,
/// the time panel on `sim_time`, following the latest data. Live, the plots
/// scroll with the newest data; opened afterwards, they span the whole run.
///
/// With `focus`, a third column plots that UAV's speed, bank angle, turn
/// radius, field magnitudes and clearance.
pub fn send_run_blueprint(
    rec: &rerun::RecordingStream,
    sc: &Scenario,
    viz: &VizOptions,
) -> Result<(), rerun::RecordingStreamError> {
    let p = Paths::new("");
    let title = format!("{} · {} · {} UAVs", sc.name(), sc.scheme(), sc.uavs());
    let window = window(sc, viz.live);
    let mut plots = plots(&p, window);
    let mut heights = vec![1.0, 1.0, 1.0, 1.0, 1.3];
    if !sc.groups().is_empty() {
        plots.insert(
            1,
            Node::time_series("Coverage by group", vec![p.at("metrics/groups/**")], window),
        );
        heights.insert(1, 1.0);
    }
    if sc.endurance().is_some() {
        // A fleet with endurance: who is on station, and every UAV's store.
        plots.insert(
            3,
            Node::time_series(
                "UAVs on station",
                vec![
                    p.at("metrics/fleet/on_station"),
                    p.at("metrics/fleet/on_station_target"),
                ],
                window,
            ),
        );
        plots.insert(
            4,
            Node::time_series(
                "Energy left (share)",
                vec![p.at("metrics/fleet/energy/**")],
                window,
            ),
        );
        heights.insert(3, 0.8);
        heights.insert(4, 1.0);
    }
    let right = Node::vertical(plots, heights);
    let world = Node::tabs(vec![
        world_view(&title, &p, sc),
        paths_view("Full paths", &p, sc),
    ]);
    let mut columns = vec![world, right];
    let mut shares = vec![2.0, 1.0];
    if sc.air().is_some() {
        // A scenario at altitude: its 3D view beside the 2D one.
        columns.insert(1, world3d_view("3D", &p));
        shares = vec![1.3, 1.5, 1.0];
    }
    if let Some(k) = viz.focus {
        let plot = |title: &str, path: &str| {
            Node::time_series(&format!("UAV {k}: {title}"), vec![p.at(path)], window)
        };
        columns.push(Node::vertical(
            vec![
                plot("speed (m/s)", "focus/speed_mps"),
                plot("bank (°)", "focus/bank_deg"),
                plot("turn radius (m)", "focus/turn_radius_m"),
                plot("fields (m/s²)", "focus/field/**"),
                plot("clearance (m)", "focus/clearance_m"),
            ],
            Vec::new(),
        ));
        shares = vec![1.8, 1.0, 1.0];
    }
    blueprint::send(rec, &Node::horizontal(columns, shares), SIM_TIME)
}
