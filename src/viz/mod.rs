//! The Rerun edge: entity layout and blueprint ([`layout`]), colours
//! ([`colors`]), trails ([`trails`]) and the frame logger ([`logger`]).

pub mod colors;
pub mod layout;
pub mod logger;
pub mod trails;

pub use logger::{Logger, VizError, VizOptions};
