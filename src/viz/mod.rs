//! The Rerun edge: entity layout ([`layout`]), blueprints ([`blueprint`]), colours
//! ([`colors`]), trails ([`trails`]) and the frame logger ([`logger`]).

pub mod blueprint;
pub mod colors;
pub mod events;
pub mod focus;
pub mod forces;
pub mod heatmap;
pub mod layout;
pub mod logger;
pub mod trails;

pub use logger::{Logger, VizError, VizOptions, default_log_every};
