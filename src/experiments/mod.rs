//! Experiments over many runs: throughput benchmarks ([`bench`]), schemes
//! side by side ([`compare`]), parameter sweeps in parallel ([`sweep`]) and
//! the article's figures ([`reproduce`]).

pub mod bench;
pub mod compare;
pub mod plots;
pub mod queue;
pub mod reproduce;
pub mod sweep;
