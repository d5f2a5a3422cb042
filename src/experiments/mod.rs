//! Experiments over many runs: throughput benchmarks ([`bench`]) and
//! parameter sweeps in parallel ([`sweep`]).

pub mod bench;
pub mod sweep;
