//! Many runs flown headless: the sweep grid, its shards and its lines
//! ([`sweep`]), on a work queue of scoped threads ([`queue`]).

pub mod morris;
pub mod queue;
pub mod sensitivity;
pub mod stats;
pub mod sweep;
