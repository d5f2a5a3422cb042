//! Experiments over many runs: parameter sweeps in parallel ([`sweep`]).

pub mod sweep;
