//! # surveil
//!
//! A simulator of a UAV swarm doing *persistent surveillance* of a region with
//! an **alterable artificial potential field**: an attractive field whose
//! orientation is switched on a schedule (to-and-fro, quarter, composite), plus
//! obstacle repulsion, collision avoidance between UAVs and a formation pull,
//! flown with fixed-wing bank-to-turn dynamics integrated by RK4. The model is
//! specified equation by equation in `MODEL.md`.
//!
//! The core is a ladder, each rung importing only the ones below it:
//! [`world`] → [`coverage`] → [`swarm`] → [`metrics`] → [`scenario`] → [`sim`].
//! It is pure (no I/O, no threads, no clock, no viewer): it takes a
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
//! The edges: [`driver`] (the one run loop: cadence, pace, stop, a sink
//! trait), and, behind the default `viz` feature, [`viz`] (frames to Rerun
//! archetypes), [`session`] (a recorded run on its threads) and
//! [`experiments`] (compare, sweep, reproduce, bench). The binary lives in
//! `src/bin/surveil/`.

/// An enum of named variants, as scenario files and flags spell them:
/// `ALL`, `name()`, `Display`, and `FromStr` whose error lists the names
/// ("unknown side `up` (expected south, east, north or west)").
macro_rules! named_enum {
    (
        $(#[$meta:meta])*
        $vis:vis enum $Enum:ident ($what:literal) {
            $($(#[$vmeta:meta])* $Variant:ident => $name:literal),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        $vis enum $Enum {
            $($(#[$vmeta])* $Variant),+
        }

        impl $Enum {
            /// Every variant, in order.
            pub const ALL: [$Enum; [$($name),+].len()] = [$($Enum::$Variant),+];

            /// The name used in files and on the command line.
            pub fn name(self) -> &'static str {
                match self {
                    $($Enum::$Variant => $name),+
                }
            }
        }

        impl std::fmt::Display for $Enum {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }

        impl std::str::FromStr for $Enum {
            type Err = String;
            fn from_str(s: &str) -> Result<Self, String> {
                Self::ALL.into_iter().find(|v| v.name() == s).ok_or_else(|| {
                    let names = [$($name),+];
                    let expected = match names.split_last() {
                        Some((last, rest)) if !rest.is_empty() => {
                            format!("{} or {last}", rest.join(", "))
                        }
                        _ => names.join(""),
                    };
                    format!("unknown {} `{s}` (expected {expected})", $what)
                })
            }
        }
    };
}

pub mod coverage;
pub mod driver;
#[cfg(feature = "viz")]
pub mod experiments;
pub mod metrics;
pub mod scenario;
#[cfg(feature = "viz")]
pub mod session;
pub mod sim;
pub mod swarm;
#[cfg(feature = "viz")]
pub mod viz;
pub mod world;

pub use metrics::Summary;
pub use scenario::{Scenario, ScenarioError, ScenarioFile};
pub use sim::{Frame, Simulation};
pub use swarm::schedule::Scheme;
