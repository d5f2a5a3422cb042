//! Experiments over many runs: throughput benchmarks ([`mod@bench`]), schemes
//! side by side ([`compare`]), parameter sweeps in parallel ([`sweep`]), the
//! article's figures ([`reproduce`]), fleet sizing ([`size`]), and a
//! sweep's life on a cluster: job scripts ([`sbatch`]), shards merged back
//! ([`merge`]) and read ([`summarize`]).

pub mod bench;
pub mod calibrate;
pub mod compare;
pub mod envelope;
pub mod leaderboard;
pub mod merge;
pub mod performance;
pub mod plots;
pub mod pool;
pub mod reproduce;
pub mod sbatch;
pub mod sensitivity;
pub mod size;
pub mod summarize;
pub mod table;

/// The sweep grid lives in the core ([`surveil_core::batch`]).
pub use surveil_core::batch::sweep;
