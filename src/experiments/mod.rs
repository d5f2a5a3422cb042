//! Experiments over many runs: throughput benchmarks ([`bench`]), schemes
//! side by side ([`compare`]), parameter sweeps in parallel ([`sweep`]), the
//! article's figures ([`reproduce`]) and fleet sizing ([`size`]).

pub mod bench;
pub mod compare;
pub mod plots;
pub mod queue;
pub mod reproduce;
pub mod size;
pub mod sweep;
