//! Many runs flown headless: the sweep grid, its shards and its lines
//! ([`sweep`]), on the work queue of [`crate::sim::exec::run_indexed`]; sensitivity
//! studies over them (Morris screening, Sobol indices).

pub mod morris;
pub mod sensitivity;
pub mod sobol;
pub mod stats;
pub mod sweep;
