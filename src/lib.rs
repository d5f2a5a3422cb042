//! # surveil
//!
//! A simulator of a UAV swarm doing *persistent surveillance* of a region with
//! an **alterable artificial potential field**, with everything it sees
//! streamed to the Rerun viewer. The model itself (world, coverage, fields,
//! dynamics, metrics, scenarios, the run loop and headless batches) is the
//! crate [`surveil_core`], which has no viewer and no command line (its
//! façade types are re-exported here; its modules are reached through it).
//! The model is specified in `docs/MODEL.md`.
//!
//! This crate adds the edges, a ladder of their own, each rung importing only
//! the ones below it and the core: [`viz`] (frames to Rerun archetypes) →
//! [`session`] (one recorded run on its threads) → [`experiments`] (compare,
//! reproduce, size, bench, and a sweep's life on a cluster). The binary lives
//! in `src/bin/surveil/`.
//!
//! ```
//! use surveil::{Scenario, Simulation};
//!
//! let mut file = surveil_core::scenario::builtin::default_file();
//! file.duration_s = 60.0;
//! let scenario = Scenario::from_file(&file, "example").unwrap();
//! let mut sim = Simulation::new(&scenario);
//! sim.run_to_end();
//! assert_eq!(sim.summary().safety.collisions, 0);
//! ```

#![warn(missing_docs)]

pub use surveil_core::{Frame, Scenario, ScenarioError, ScenarioFile, Scheme, Simulation, Summary};

pub mod experiments;
pub mod session;
pub mod viz;
