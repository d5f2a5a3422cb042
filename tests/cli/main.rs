//! The command line and the viewer edge, by capability: one test crate that
//! drives the built binary and the Rerun logging.

mod altitude;
mod architecture;
mod bad_input;
mod bounded;
mod calibrate;
mod cli;
mod common;
mod compare;
mod envelope;
mod forces;
mod incidents;
mod pace;
mod places;
mod profiles;
mod readme;
mod recording;
mod replay;
mod reproduce;
mod scale;
mod sensitivity;
mod size;
mod sweep;
mod terminal;
