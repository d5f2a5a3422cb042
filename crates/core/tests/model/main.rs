//! The model's tests, by capability: one test crate of the core, so that
//! `cargo test -p surveil-core` runs them without building a viewer.

mod air;
mod architecture;
mod bound;
mod cell_based;
mod choices;
mod common;
mod comms;
mod determinism;
mod dynamics;
mod endurance;
mod events;
mod groups;
mod incidents;
mod large_swarms;
mod layouts;
mod paper_runs;
mod patterns;
mod properties;
mod schemes;
mod steering;
mod wind;
