//! # surveil-core
//!
//! The model of [surveil](https://example.invalid): a UAV swarm doing
//! *persistent surveillance* of a region with an **alterable artificial
//! potential field**, without a viewer, a command line or a terminal. The
//! model is specified equation by equation in `docs/MODEL.md` of the
//! repository; code comments cite it by section (§).
//!
//! The crate is a ladder, each rung importing only the ones below it:
//! [`world`] → [`coverage`] → [`swarm`] → [`metrics`] → [`scenario`] →
//! [`sim`] → [`driver`] → [`batch`]. The model rungs are pure (no I/O, no
//! threads, no clock): they take a [`Scenario`] and produce [`Frame`]s and a
//! [`Summary`]:
//!
//! ```
//! use surveil_core::{Scenario, Simulation};
//!
//! let mut file = surveil_core::scenario::builtin::default_file();
//! file.duration_s = 60.0;
//! let scenario = Scenario::from_file(&file, "example").unwrap();
//! let mut sim = Simulation::new(&scenario);
//! sim.run_to_end();
//! let summary = sim.summary();
//! assert_eq!(summary.safety.collisions, 0);
//! assert!(summary.cover.coverage_final > 0.0);
//! ```
//!
//! [`driver`] is the one run loop (cadence, pace, stop, a sink trait, the
//! worker threads a large swarm's step uses) and [`batch`] flies many runs
//! headless (the sweep grid and its work queue).

#![warn(missing_docs)]

pub mod batch;
pub mod coverage;
pub mod driver;
pub mod metrics;
pub mod named;
pub mod scenario;
pub(crate) mod shape;
pub mod sim;
pub mod swarm;
pub mod world;

pub use metrics::Summary;
pub use scenario::{Scenario, ScenarioError, ScenarioFile};
pub use sim::{Frame, Simulation};
pub use swarm::schedule::Scheme;
