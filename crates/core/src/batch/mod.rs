//! Many runs flown headless: the sweep grid, its shards and its lines
//! ([`sweep`]), on a work queue of scoped threads ([`queue`]); sensitivity
//! studies over them (Morris screening, Sobol indices).

pub mod morris;
pub mod queue;
pub mod sensitivity;
pub mod sobol;
pub mod stats;
pub mod sweep;
