//! Building a [`Simulation`] from a checked [`Scenario`]: the schedule, the
//! coverage grid and planner, the neighbour structures of a large swarm, and
//! the first step's preparation.

use super::forces::Neighbours;
use super::pipeline::CoverSums;
use super::state::{EventLog, Model, StageRecord, Stats, Work};
use super::{Event, Serial, SimOptions, Simulation};
use crate::coverage::CoverageGrid;
use crate::metrics::events::DebugMonitor;
use crate::metrics::{EventKind, SafetyMonitor, TurnCounter};
use crate::scenario::Scenario;
use crate::swarm::UavState;
use crate::swarm::cell_based::CellPlanner;
use crate::swarm::fields::Forces;
use crate::swarm::groups::group_of;
use crate::swarm::schedule::{GoalRule, GoalSwitch, Schedule, Scheme};
use crate::swarm::sensing::Sensed;
use crate::world::ObstacleIndex;
use glam::DVec2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::sync::Arc;

/// Steps between two evaluations of one UAV's formation field above
/// [`ALL_PAIRS_MAX`](crate::swarm::neighbours::ALL_PAIRS_MAX) UAVs: the steps
/// it takes to fly `fields.formation_refresh_m` at the top speed (at least one).
fn formation_every(sc: &Scenario) -> u64 {
    let per_step = sc.dynamics.max_speed * sc.dt;
    // Validation bounds both; the cap keeps the count finite whatever they are.
    ((sc.fields.formation_refresh_m / per_step).floor()).clamp(1.0, 1e9) as u64
}

/// The neighbour structures of a large swarm under `sc`: a pair list serves
/// the steps over which the UAVs fly a tenth of R_safe (at least one), its skin
/// twice that.
fn neighbours(sc: &Scenario) -> Neighbours {
    let per_step = sc.dynamics.max_speed * sc.dt;
    let steps = (0.1 * sc.fields.safe_radius_m / (2.0 * per_step)).floor();
    Neighbours {
        pair_steps: steps.clamp(1.0, 1e6) as u64,
        per_step,
        ..Neighbours::default()
    }
}

/// Each slot's own goal when some group draws one per UAV (its group's
/// schedule draws them, group by group; the other groups' slots hold their
/// group's goal), else none. One group: its schedule's `own_goals`.
pub(super) fn own_goals(
    schedules: &[Schedule],
    group_of: &[usize],
    rng: &mut ChaCha8Rng,
) -> Vec<DVec2> {
    if let [one] = schedules {
        return one.own_goals(group_of.len(), rng);
    }
    if !schedules.iter().any(|s| s.rule() == GoalRule::PerUav) {
        return Vec::new();
    }
    let mut goals = vec![DVec2::ZERO; group_of.len()];
    for g in 0..schedules.len() {
        set_group_goals(&mut goals, schedules, group_of, g, rng);
    }
    goals
}

/// Group `g`'s slots of `goals`: its own draws (the per-UAV rule), or its goal.
pub(super) fn set_group_goals(
    goals: &mut [DVec2],
    schedules: &[Schedule],
    group_of: &[usize],
    g: usize,
    rng: &mut ChaCha8Rng,
) {
    let slots: Vec<usize> = (0..group_of.len()).filter(|&i| group_of[i] == g).collect();
    let s = &schedules[g];
    let own = s.own_goals(slots.len(), rng);
    for (k, &slot) in slots.iter().enumerate() {
        goals[slot] = own.get(k).copied().unwrap_or(s.goal());
    }
}

impl Simulation {
    /// A simulation at t = 0 with every UAV at its start, coverage on.
    pub fn new(scenario: &Scenario) -> Self {
        Self::with_options(scenario, SimOptions::default())
    }

    /// A simulation with explicit [`SimOptions`].
    pub fn with_options(scenario: &Scenario, opts: SimOptions) -> Self {
        let sc = scenario.clone();
        let mut rng = ChaCha8Rng::seed_from_u64(sc.seed);
        let groups = sc.flown_groups();
        let schedules: Vec<Schedule> = groups
            .iter()
            .map(|g| {
                Schedule::new(
                    g.scheme,
                    &g.schedule,
                    &g.intervals(sc.dynamics.cruise_speed),
                    g.region,
                    g.entry,
                    &mut rng,
                )
            })
            .collect();
        let pattern = super::pattern::planner(&sc, &groups);
        let mut states = sc.starts.clone();
        if let Some(p) = &pattern {
            super::pattern::starts(p, &mut states, sc.dynamics.cruise_speed);
        }
        let n = states.len();
        let group_of: Vec<usize> = (0..n).map(|id| group_of(&groups, id)).collect();
        let coverage = opts.coverage.then(|| CoverageGrid::new(&sc.world));
        let planner = match (&coverage, sc.scheme) {
            (Some(grid), Scheme::CellBased) => {
                let mut p = CellPlanner::new(
                    &sc.world,
                    grid,
                    sc.cells,
                    sc.sensing.rc_m,
                    n,
                    sc.dynamics.cruise_speed,
                    sc.metrics.age_threshold_s,
                );
                let pos: Vec<DVec2> = states.iter().map(UavState::pos).collect();
                p.update(0.0, &pos, grid, sc.dt);
                Some(p)
            }
            _ => None,
        };
        // The first leg of each schedule, but of a plan's (its UAVs fly
        // their paths, not the schedule's side).
        let first: Vec<Event> = schedules
            .iter()
            .filter(|s| !crate::swarm::pattern::is_planned(s.scheme()))
            .map(|s| {
                let sw = GoalSwitch {
                    t: 0.0,
                    leg: 0,
                    side: s.side(),
                    goal: s.goal(),
                    on_arrival: false,
                };
                Event {
                    t: 0.0,
                    step: 0,
                    at: Some(sw.goal),
                    kind: EventKind::SchemeSwitch(sw),
                }
            })
            .collect();
        let goals = match &planner {
            Some(p) => (0..n).map(|i| p.goal(i, schedules[0].goal())).collect(),
            None => own_goals(&schedules, &group_of, &mut rng),
        };
        let states0 = states.clone();
        let mut sim = Self {
            index: ObstacleIndex::new(&sc.world.obstacles),
            model: Model {
                total_steps: sc.steps(),
                states: states.clone(),
                ids: (0..n).collect(),
                active: sc.world.obstacles.iter().map(|o| !o.is_zone()).collect(),
                next_incident: 0,
                refresh_all: true,
                formation_every: formation_every(&sc),
                step: 0,
                rng,
                group_sizes: (0..schedules.len())
                    .map(|g| group_of.iter().filter(|&&k| k == g).count())
                    .collect(),
                schedules,
                groups,
                group_of,
                planner,
                pattern,
                gains: Vec::new(),
                plan_view: None,
                goals,
                homes: if sc.endurance.is_some() {
                    vec![None; n]
                } else {
                    Vec::new()
                },
                gusts: match sc.wind {
                    Some(w) if w.turbulence != crate::swarm::turbulence::Severity::None => (0..sc
                        .uav_ids())
                        .map(|id| {
                            crate::swarm::turbulence::Gusts::new(
                                &w.gusts(),
                                sc.seed,
                                id,
                                sc.dynamics.cruise_speed,
                                sc.dt,
                            )
                        })
                        .collect(),
                    _ => Vec::new(),
                },
                discrete: match sc.wind.and_then(|w| w.discrete()) {
                    Some(g) => (0..sc.uav_ids())
                        .map(|id| {
                            crate::swarm::gust::Gust::new(&g, sc.seed, id, sc.dynamics.cruise_speed)
                        })
                        .collect(),
                    None => Vec::new(),
                },
                links: sc
                    .comms
                    .as_ref()
                    .map(|c| crate::swarm::comms::Links::new(c, sc.dt, sc.seed)),
            },
            stage0: StageRecord {
                sensed: Sensed::default(),
                forces: vec![Forces::default(); n],
                evaluations: 0,
            },
            work: Work {
                forces: vec![Forces::default(); n],
                positions: states.iter().map(UavState::pos).collect(),
                prev: states,
                saturated: vec![false; n],
                bank: vec![0.0; n],
                to_goal: vec![0.0; n],
                centroids: Vec::new(),
                near: neighbours(&sc),
                ..Work::default()
            },
            stats: Stats {
                coverage,
                turns: vec![
                    TurnCounter::merging(
                        sc.metrics.turn_rate_fraction,
                        sc.metrics.turn_merge_s
                    );
                    sc.uav_ids()
                ],
                lost: 0,
                joined: 0,
                incidents: Vec::new(),
                safety: SafetyMonitor::new(n, sc.metrics.collide_distance_m, sc.events.near_miss()),
                cover: CoverSums::new(n),
                pipelined_steps: 0,
                sample_steps: ((sc.metrics.sample_every_s / sc.dt).round() as u64).max(1),
                samples: Vec::new(),
                near_ages: Default::default(),
            },
            log: EventLog {
                debug: DebugMonitor::new(n, sc.events),
                events: first,
                sent: 0,
                found: Vec::new(),
            },
            exec: Arc::new(Serial),
            watch: sc.endurance.as_ref().map(|e| {
                super::endurance::Watch::new(
                    e,
                    &sc.world.roi,
                    &states0,
                    (
                        sc.dynamics.gravity,
                        sc.dynamics.cruise_speed,
                        sc.fields.safe_radius_m,
                    ),
                )
            }),
            air: sc
                .air
                .as_ref()
                .map(|a| super::air::AirState::new(a, &states0)),
            sc,
        };
        sim.prepare_next_step();
        sim
    }
}
