//! Helpers the core's tests and the root crate's tests share (a dev-only
//! crate, never published): built-in scenarios edited for a test and the
//! ground track of a UAV ([`scenarios`]), and a crate's module graph read
//! from its sources for the shape checks ([`modules`]).

pub mod modules;
pub mod scenarios;
