//! # surveil-core
//!
//! The model of surveil: a UAV swarm doing *persistent surveillance* of a
//! region with an **alterable artificial potential field**, without a
//! viewer, a command line or a terminal. The model is specified equation by
//! equation in the repository's `docs/MODEL.md`; code comments cite it by
//! section (§), and `docs/ARCHITECTURE.md` draws the data flow.
//!
//! What a user needs is at the top of the crate:
//!
//! - a [`ScenarioFile`] is a scenario as written (TOML, or JSON), its
//!   sections the model's parameter structs ([`params`]); a [`Scenario`] is
//!   one checked ([`ScenarioError`] names the file, line and key);
//! - a [`Simulation`] flies it step by step, yielding [`Frame`]s (with their
//!   [`Event`]s) and, at the end, a [`Summary`];
//! - [`drive`] runs a simulation to its end the way the command line does:
//!   paced by a [`Clock`] or as fast as it goes, handing due frames to a
//!   [`FrameSink`], stopping when asked.
//!
//! ```
//! use surveil_core::{Drive, NoFrames, Scenario, ScenarioFile, Simulation, drive};
//!
//! let text = "name = \"mine\"\nduration_s = 120.0\n[swarm]\nuavs = 3\n";
//! let file = ScenarioFile::from_toml(text, "mine.toml").unwrap();
//! let scenario = Scenario::from_file(&file, "mine.toml").unwrap();
//! assert_eq!((scenario.uavs(), scenario.duration()), (3, 120.0));
//!
//! let mut sim = Simulation::new(&scenario);
//! let never = || false;
//! drive(&mut sim, &mut Drive::headless(&never), &mut NoFrames).unwrap();
//! let summary = sim.summary();
//! assert_eq!(summary.safety.collisions, 0);
//! assert!(summary.cover.coverage_final > 0.0);
//! ```
//!
//! Beyond the top: [`params`] (each section of a scenario file),
//! [`scenario`] (the built-in scenarios and profiles, overrides and where a
//! scenario comes from), [`sim`] (options, action logs, and [`sim::exec`],
//! the threading), [`metrics`] (the summary's parts), [`driver`] (pace,
//! control, the clock), [`batch`] (sweeps and sensitivity studies, headless),
//! [`swarm`] (the fields, the dynamics and the schedules as formulas) and
//! [`world`] (the ROI, sides, obstacles). The rest (the coverage grid's
//! bookkeeping, the large-swarm neighbour grid and pair list, the planners'
//! state) is the model's implementation, private.

#![warn(missing_docs)]

pub mod air;
pub mod batch;
mod coverage;
pub mod driver;
pub mod metrics;
pub mod named;
pub mod params;
pub mod rules;
pub mod scenario;
pub(crate) mod shape;
pub mod sim;
pub mod swarm;
pub mod world;

#[doc(inline)]
pub use coverage::region_cells;
#[doc(inline)]
pub use driver::{
    Cadence, Clock, Control, Drive, FrameSink, Frames, NoFrames, Outcome, Pace, PaceReport,
    Progress, drive,
};
#[doc(inline)]
pub use metrics::{EventKind, Summary, TimeSample};
#[doc(inline)]
pub use named::{Named, UnknownName};
#[doc(inline)]
pub use scenario::{Scenario, ScenarioError, ScenarioFile};
#[doc(inline)]
pub use sim::{Event, Frame, GridSnapshot, SimOptions, Simulation};
#[doc(inline)]
pub use swarm::UavState;
#[doc(inline)]
pub use swarm::fields::Forces;
#[doc(inline)]
pub use swarm::groups::{Group, group_of};
#[doc(inline)]
pub use swarm::schedule::Scheme;
