//! The Rerun edge: where a recording goes ([`stream`]), its entity layout and
//! blueprint ([`layout`], [`blueprint`]), and the [`Logger`] that turns
//! [`Frame`](crate::Frame)s into archetypes ([`logger`], [`draw`], with
//! [`colors`], [`trails`], [`forces`], [`heatmap`], [`events`], [`focus`]).

mod air3d;
pub mod base;
pub mod blueprint;
pub mod colors;
pub mod draw;
pub mod events;
pub mod fleet;
pub mod focus;
pub mod forces;
pub mod groups;
pub mod heatmap;
pub mod layout;
pub mod logger;
pub mod options;
mod plan;
pub mod serve;
pub mod stream;
pub mod trails;
pub mod wind;

pub use base::VizError;
pub use logger::Logger;
pub use options::{VizOptions, default_log_every};
