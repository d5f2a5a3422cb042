//! The helpers shared with the root crate's tests, from surveil-testkit:
//! built-in scenarios with a few values changed, and the ground track
//! measured from positions alone.

pub use surveil_testkit::scenarios::*;
