//! # surveil
//!
//! A simulator of a UAV swarm doing *persistent surveillance* of a region with
//! an **alterable artificial potential field**: an attractive field whose
//! orientation is switched on a schedule (to-and-fro, quarter, composite), plus
//! obstacle repulsion, collision avoidance between UAVs and a formation pull,
//! flown with fixed-wing bank-to-turn dynamics integrated by RK4. The model is
//! specified equation by equation in `MODEL.md`.
//!
//! The core ([`world`], [`swarm`], [`coverage`], [`metrics`], [`sim`],
//! [`scenario`]) is pure: no I/O, no threads, no viewer. It takes a
//! [`Scenario`] and produces [`Frame`]s and a [`Summary`]:
//!
//! ```
//! use surveil::{Scenario, Simulation};
//!
//! let mut file = surveil::scenario::builtin::default_file();
//! file.duration_s = 60.0;
//! let scenario = Scenario::from_file(&file, "example").unwrap();
//! let mut sim = Simulation::new(&scenario);
//! sim.run_to_end();
//! let summary = sim.summary(0.0);
//! assert_eq!(summary.collisions, 0);
//! assert!(summary.coverage_final > 0.0);
//! ```
//!
//! The edges (`viz`, `run`, behind the default `viz` feature) stream frames to
//! the Rerun viewer, on their own threads, live or into `.rrd` recordings.

pub mod coverage;
#[cfg(feature = "viz")]
pub mod experiments;
pub mod metrics;
#[cfg(feature = "viz")]
pub mod run;
pub mod scenario;
pub mod sim;
pub mod swarm;
#[cfg(feature = "viz")]
pub mod threads;
#[cfg(feature = "viz")]
pub mod viz;
pub mod world;

pub use metrics::Summary;
pub use scenario::{Scenario, ScenarioError, ScenarioFile, Scheme};
pub use sim::{Frame, Simulation};
