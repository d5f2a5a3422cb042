//! A small blueprint builder, written against rerun's blueprint archetypes.
//!
//! rerun 0.36's Rust `blueprint` API cannot set view properties (a plot's time
//! axis, a 2D view's visual bounds), and without them a recording that streams
//! in opens with its plots zoomed onto the first seconds of data. This builder
//! logs the same archetypes as that API does (containers, views, their
//! contents and properties, the panels), plus those properties.

use rerun::RecordingStream;
use rerun::external::re_log_types::{BlueprintActivationCommand, LogMsg, RecordingId};
use rerun::external::re_sdk_types::blueprint::archetypes as bp;
use rerun::external::re_sdk_types::blueprint::components as bpc;
use rerun::external::re_sdk_types::datatypes;
use rerun::{AsComponents, SerializedComponentBatch};

/// The time a plot spans.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Window {
    /// `[0, t_end]` seconds: the whole run, for a recording opened afterwards.
    Whole(f64),
    /// The last so many seconds before the time cursor: a live run's plots
    /// scroll with the newest data.
    Last(f64),
}

/// A container or a view of the layout.
pub enum Node {
    /// A container of `kind` with child shares (columns for horizontal, rows for vertical).
    Container {
        /// Horizontal, vertical, grid or tabs.
        kind: bpc::ContainerKind,
        /// Children, in order.
        children: Vec<Node>,
        /// Relative sizes of the children (empty = equal).
        shares: Vec<f32>,
        /// Columns of a grid.
        grid_columns: Option<u32>,
    },
    /// A view.
    View {
        /// Rerun's view class (`2D`, `TimeSeries`, `TextLog`, `TextDocument`).
        class: &'static str,
        /// Title.
        name: String,
        /// Space origin.
        origin: String,
        /// Entity queries.
        contents: Vec<String>,
        /// View properties by archetype name, e.g. `TimeAxis`.
        properties: Vec<(&'static str, Vec<SerializedComponentBatch>)>,
    },
}

fn view(class: &'static str, name: &str, origin: &str, contents: Vec<String>) -> Node {
    Node::View {
        class,
        name: name.into(),
        origin: origin.into(),
        contents,
        properties: Vec::new(),
    }
}

impl Node {
    /// Children left to right.
    pub fn horizontal(children: Vec<Node>, shares: Vec<f32>) -> Self {
        Node::Container {
            kind: bpc::ContainerKind::Horizontal,
            children,
            shares,
            grid_columns: None,
        }
    }
    /// Children top to bottom.
    pub fn vertical(children: Vec<Node>, shares: Vec<f32>) -> Self {
        Node::Container {
            kind: bpc::ContainerKind::Vertical,
            children,
            shares,
            grid_columns: None,
        }
    }
    /// Children in a grid of `columns`.
    pub fn grid(children: Vec<Node>, columns: u32) -> Self {
        Node::Container {
            kind: bpc::ContainerKind::Grid,
            children,
            shares: Vec::new(),
            grid_columns: Some(columns),
        }
    }
    /// A 2D view of `contents`, showing the rectangle `[x0, x1] × [y0, y1]` (view coordinates).
    pub fn spatial2d(name: &str, contents: Vec<String>, bounds: [[f64; 2]; 2]) -> Self {
        let range = datatypes::Range2D {
            x_range: datatypes::Range1D(bounds[0]),
            y_range: datatypes::Range1D(bounds[1]),
        };
        view("2D", name, "/", contents).with_property(
            "VisualBounds2D",
            &bp::VisualBounds2D::new(bpc::VisualBounds2D(range)),
        )
    }
    /// A 3D view of `contents` about `origin` (its axes: the origin's view
    /// coordinates).
    pub fn spatial3d(name: &str, origin: &str, contents: Vec<String>) -> Self {
        view("3D", name, origin, contents)
    }
    /// Children as tabs, the first one shown.
    pub fn tabs(children: Vec<Node>) -> Self {
        Node::Container {
            kind: bpc::ContainerKind::Tabs,
            children,
            shares: Vec::new(),
            grid_columns: None,
        }
    }
    /// A plot of `contents` over a window of `sim_time`.
    pub fn time_series(name: &str, contents: Vec<String>, window: Window) -> Self {
        let ns = |s: f64| datatypes::TimeInt((s * 1e9) as i64);
        let range = match window {
            Window::Whole(t_end) => datatypes::TimeRange {
                start: datatypes::TimeRangeBoundary::Absolute(ns(0.0)),
                end: datatypes::TimeRangeBoundary::Absolute(ns(t_end)),
            },
            Window::Last(seconds) => datatypes::TimeRange {
                start: datatypes::TimeRangeBoundary::CursorRelative(ns(-seconds)),
                end: datatypes::TimeRangeBoundary::CursorRelative(ns(0.0)),
            },
        };
        view("TimeSeries", name, "/", contents)
            .with_property(
                "TimeAxis",
                &bp::TimeAxis::new().with_view_range(bpc::TimeRange(range)),
            )
            .with_legend(bpc::Corner2D::RightBottom)
    }

    /// Puts a plot's legend in `corner` (the viewer's default, left bottom,
    /// hides what is drawn at the start of a run: the incidents' marks).
    pub fn with_legend(self, corner: bpc::Corner2D) -> Self {
        self.with_property("PlotLegend", &bp::PlotLegend::new().with_corner(corner))
    }
    /// A text log of `contents`.
    pub fn text_log(name: &str, contents: Vec<String>) -> Self {
        view("TextLog", name, "/", contents)
    }
    /// A text document of `contents`.
    pub fn text_document(name: &str, contents: Vec<String>) -> Self {
        view("TextDocument", name, "/", contents)
    }

    fn with_property(mut self, name: &'static str, archetype: &dyn AsComponents) -> Self {
        if let Node::View { properties, .. } = &mut self {
            properties.push((name, archetype.as_serialized_batches()));
        }
        self
    }

    /// Logs the node and its children; returns its blueprint path.
    fn log(
        &self,
        bp_rec: &RecordingStream,
        next_id: &mut u128,
    ) -> Result<String, rerun::RecordingStreamError> {
        *next_id += 1;
        let id = uuid::Uuid::from_u128(0x5352_5645_494c_0000_0000_0000_0000_0000 | *next_id);
        match self {
            Node::Container {
                kind,
                children,
                shares,
                grid_columns,
            } => {
                let mut paths = Vec::new();
                for c in children {
                    paths.push(c.log(bp_rec, next_id)?);
                }
                let mut arch = bp::ContainerBlueprint::new(*kind)
                    .with_contents(paths.into_iter().map(|p| bpc::IncludedContent(p.into())));
                if !shares.is_empty() {
                    let s = shares.iter().map(|&s| datatypes::Float32(s));
                    arch = match kind {
                        bpc::ContainerKind::Vertical => arch.with_row_shares(s.map(bpc::RowShare)),
                        _ => arch.with_col_shares(s.map(bpc::ColumnShare)),
                    };
                }
                if let Some(n) = grid_columns {
                    arch = arch.with_grid_columns(bpc::GridColumns(datatypes::UInt32(*n)));
                }
                let path = format!("container/{id}");
                bp_rec.log(path.as_str(), &arch)?;
                Ok(path)
            }
            Node::View {
                class,
                name,
                origin,
                contents,
                properties,
            } => {
                let path = format!("view/{id}");
                let queries = contents
                    .iter()
                    .map(|q| bpc::QueryExpression(q.clone().into()));
                bp_rec.log(
                    format!("{path}/ViewContents"),
                    &bp::ViewContents::new(queries),
                )?;
                let arch = bp::ViewBlueprint::new(bpc::ViewClass((*class).into()))
                    .with_display_name(rerun::components::Name(name.clone().into()))
                    .with_space_origin(origin.as_str());
                bp_rec.log(path.as_str(), &arch)?;
                for (prop, batches) in properties {
                    bp_rec.log_serialized_batches(
                        format!("{path}/{prop}"),
                        false,
                        batches.iter().cloned(),
                    )?;
                }
                Ok(path)
            }
        }
    }
}

/// Sends a layout to `rec` as its default, active blueprint: `root` as the
/// viewport, the side panels collapsed, the time panel on `timeline`, following.
pub fn send(
    rec: &RecordingStream,
    root: &Node,
    timeline: &str,
) -> Result<(), rerun::RecordingStreamError> {
    let app = rec
        .store_info()
        .map(|i| i.application_id().clone())
        .unwrap_or_else(|| "surveil".into());
    let (bp_rec, storage) = rerun::RecordingStreamBuilder::new(app)
        .recording_id(RecordingId::random())
        .blueprint()
        .memory()?;
    bp_rec.set_time_sequence("blueprint", 0);
    let mut next_id = 0;
    let root_path = root.log(&bp_rec, &mut next_id)?;
    let root_id = uuid::Uuid::from_u128(0x5352_5645_494c_0000_0000_0000_0000_0000 | 1);
    debug_assert!(root_path.ends_with(&root_id.to_string()));
    bp_rec.log(
        "viewport",
        &bp::ViewportBlueprint::new()
            .with_root_container(bpc::RootContainer(datatypes::Uuid {
                bytes: *root_id.as_bytes(),
            }))
            .with_auto_layout(bpc::AutoLayout(datatypes::Bool(false)))
            .with_auto_views(bpc::AutoViews(datatypes::Bool(false))),
    )?;
    bp_rec.log(
        "blueprint_panel",
        &bp::PanelBlueprint::new().with_state(bpc::PanelState::Collapsed),
    )?;
    bp_rec.log(
        "selection_panel",
        &bp::PanelBlueprint::new().with_state(bpc::PanelState::Collapsed),
    )?;
    bp_rec.log(
        "time_panel",
        &bp::TimePanelBlueprint::new()
            .with_state(bpc::PanelState::Collapsed)
            .with_timeline(bpc::TimelineName(timeline.into()))
            .with_play_state(bpc::PlayState::Following),
    )?;
    let msgs: Vec<LogMsg> = storage.take();
    let Some(blueprint_id) = msgs.first().map(|m| m.store_id().clone()) else {
        return Ok(());
    };
    rec.send_blueprint(
        msgs,
        BlueprintActivationCommand {
            blueprint_id,
            make_active: true,
            make_default: true,
        },
    );
    Ok(())
}
