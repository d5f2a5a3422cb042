//! The parts of a [`Simulation`](super::Simulation), grouped by concern: what
//! the model evolves ([`Model`]), what the next step's first RK4 stage sees
//! ([`StageRecord`], also what frames show), scratch buffers ([`Work`]), the
//! metric accumulators ([`Stats`]) and the event bookkeeping ([`EventLog`]).

use super::frame::Event;
use crate::coverage::CoverageGrid;
use crate::metrics::events::DebugMonitor;
use crate::metrics::{EventKind, SafetyMonitor, TimeSample, TurnCounter};
use crate::swarm::UavState;
use crate::swarm::cell_based::CellPlanner;
use crate::swarm::dynamics::Rk4Scratch;
use crate::swarm::fields::Forces;
use crate::swarm::groups::Group;
use crate::swarm::schedule::Schedule;
use crate::swarm::sensing::Sensed;
use glam::DVec2;
use rand_chacha::ChaCha8Rng;

/// What the model evolves: the swarm, the clock, the schedule and its RNG,
/// the cell-based planner.
pub(super) struct Model {
    /// The flying UAVs' states; `ids[k]` is the id of the UAV in slot `k`.
    pub(super) states: Vec<UavState>,
    pub(super) ids: Vec<usize>,
    /// Whether each obstacle is there now (no-fly zones come and go).
    pub(super) active: Vec<bool>,
    /// The next incident of the scenario to happen.
    pub(super) next_incident: usize,
    /// Whether the next step's first stage computes every UAV's formation
    /// field (at the start, and after a UAV joins), not only the due ones'.
    pub(super) refresh_all: bool,
    /// Steps between two evaluations of one UAV's formation field (large swarms).
    pub(super) formation_every: u64,
    pub(super) step: u64,
    pub(super) total_steps: u64,
    pub(super) rng: ChaCha8Rng,
    /// One schedule per group (docs/MODEL.md §4c), in the groups' order.
    pub(super) schedules: Vec<Schedule>,
    /// The groups as flown (their regions), the group of each slot, and the
    /// UAVs flying in each group.
    pub(super) groups: Vec<Group>,
    pub(super) group_of: Vec<usize>,
    pub(super) group_sizes: Vec<usize>,
    pub(super) planner: Option<CellPlanner>,
    /// The planned patterns (docs/MODEL.md §4d), where a group flies one.
    pub(super) pattern: Option<crate::swarm::pattern::PatternPlanner>,
    /// Each slot's goal magnitude as a multiple of k_a where it follows a
    /// plan (its formation field off), `None` where it flies its scheme;
    /// empty without a plan.
    pub(super) gains: Vec<Option<f64>>,
    /// The plan as the frames hand it out, made anew when its version moves.
    pub(super) plan_view: Option<std::sync::Arc<super::frame::PlanView>>,
    /// Each UAV's own goal (the planner's targets, the per-UAV rule's, the
    /// caller's), or empty: each group's goal for its UAVs.
    pub(super) goals: Vec<DVec2>,
    /// Each slot's transit goal (`[energy]`: its base where it flies home,
    /// the ROI's centre where it flies out), `None` where it flies its
    /// scheme; empty without `[energy]`.
    pub(super) homes: Vec<Option<DVec2>>,
    /// Each UAV's gust generator, by id (docs/MODEL.md §9e; empty without
    /// turbulence).
    pub(super) gusts: Vec<crate::swarm::turbulence::Gusts>,
    /// Each UAV's discrete gusts, by id (§9e; empty without).
    pub(super) discrete: Vec<crate::swarm::gust::Gust>,
    /// The links between the UAVs (docs/MODEL.md §9f; none without `[comms]`).
    pub(super) links: Option<crate::swarm::comms::Links>,
}

/// What the first RK4 stage of the coming step sees, computed at the end of
/// the last step from the states of that moment: the sensed obstacles and
/// every UAV's field vectors. The step integrates from it and frames hand it
/// out, so recording a run costs no second evaluation of the fields.
pub(super) struct StageRecord {
    pub(super) sensed: Sensed,
    pub(super) forces: Vec<Forces>,
    /// Evaluations of the swarm's fields so far (one per RK4 stage).
    pub(super) evaluations: u64,
}

/// Scratch buffers, kept between steps so that a step allocates nothing.
#[derive(Default)]
pub(super) struct Work {
    pub(super) rk4: Rk4Scratch,
    /// The fields of the stage being computed.
    pub(super) forces: Vec<Forces>,
    pub(super) near: super::forces::Neighbours,
    /// The states' positions after the step.
    pub(super) positions: Vec<DVec2>,
    /// The states before the step.
    pub(super) prev: Vec<UavState>,
    /// Whether each UAV's first-stage bank command was saturated.
    pub(super) saturated: Vec<bool>,
    /// Each UAV's first-stage bank command, `tan γ / tan γ_max`.
    pub(super) bank: Vec<f64>,
    /// Each UAV's distance to its goal (to the goal's side, where it lies on one).
    pub(super) to_goal: Vec<f64>,
    /// Each group's centroid at the step's end.
    pub(super) centroids: Vec<Option<DVec2>>,
    /// Each slot's gust over the step (empty without turbulence).
    pub(super) drift: Vec<DVec2>,
    /// Each slot's belief of each other's position as an offset from it
    /// (`[comms]`; NaN: unknown; empty without).
    pub(super) beliefs: Vec<DVec2>,
    /// Each slot's wind over the reference wind at its height (a 3D
    /// `[wind]` with a shear law; empty without).
    pub(super) shear: Vec<f64>,
    /// Each slot's ground velocity (`[comms]` scratch).
    pub(super) vels: Vec<DVec2>,
}

/// The metric accumulators: coverage, turns, safety, time averages, samples.
pub(super) struct Stats {
    pub(super) coverage: Option<CoverageGrid>,
    /// Turn counters by UAV id (every UAV that flew, lost ones too).
    pub(super) turns: Vec<TurnCounter>,
    /// UAVs lost and joined so far.
    pub(super) lost: u64,
    pub(super) joined: u64,
    /// The incidents that happened, with when they took effect.
    pub(super) incidents: Vec<(f64, crate::swarm::incidents::IncidentKind)>,
    pub(super) safety: SafetyMonitor,
    /// The coverage grid's time averages, phases and time to 90 %.
    pub(super) cover: super::pipeline::CoverSums,
    /// Steps whose coverage was stamped beside the next batch's flight.
    pub(super) pipelined_steps: u64,
    /// Steps between time-series samples.
    pub(super) sample_steps: u64,
    pub(super) samples: Vec<TimeSample>,
    /// The message ages at near misses (`[comms]`).
    pub(super) near_ages: super::links::NearMissAges,
}

/// The event log and the monitors that feed it.
pub(super) struct EventLog {
    pub(super) debug: DebugMonitor,
    pub(super) events: Vec<Event>,
    /// Events handed out in frames so far.
    pub(super) sent: usize,
    /// What the monitors found in the last step (scratch).
    pub(super) found: Vec<EventKind>,
}

impl EventLog {
    /// Appends the step's `found` events at time `t`, each placed at its UAV
    /// (or midway between the two), the monitors' slots turned into UAV ids.
    pub(super) fn record_found(&mut self, t: f64, step: u64, positions: &[DVec2], ids: &[usize]) {
        for kind in self.found.drain(..) {
            let at = match kind.uavs() {
                (Some(a), Some(b)) => Some(positions[a].midpoint(positions[b])),
                (Some(a), None) => Some(positions[a]),
                _ => None,
            };
            let kind = kind.map_uavs(|slot| ids[slot]);
            self.events.push(Event { t, step, kind, at });
        }
    }
}
