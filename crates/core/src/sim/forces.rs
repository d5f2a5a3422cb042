//! The fields of every UAV at one RK4 stage ([`FieldEnv::forces`], the one
//! evaluation the step and the first-stage record share): all pairs for small
//! swarms; for large ones the collision field from the pair list and the rest
//! in chunks on the [`Executor`].

use super::Executor;
use crate::scenario::Scenario;
use crate::swarm::believed::believed_fields;
use crate::swarm::dynamics::Split;
use crate::swarm::fields::{Forces, goal_field, obstacle_field, swarm_fields_at};
use crate::swarm::group_cells::GroupCells;
use crate::swarm::large_swarm::{
    PairList, collision_from_pairs, formation_near, formation_near_grouped, gather_collisions,
    pair_terms,
};
use crate::swarm::neighbours::{ALL_PAIRS_MAX, NeighbourGrid};
use crate::swarm::schedule::Schedule;
use crate::swarm::schedule::{GoalRule, Scheme};
use crate::swarm::sensing::Sensed;
use crate::world::Side;
use glam::DVec2;

/// Whose formation fields a stage computes above [`ALL_PAIRS_MAX`] UAVs; the
/// others keep the value they had.
#[derive(Debug, Clone, Copy)]
pub(super) enum Refresh<'a> {
    /// Nobody's (the later RK4 stages).
    None,
    /// Every UAV's.
    All,
    /// The UAV in slot `k` when `step + ids[k]` is a multiple of `every`: each
    /// UAV once in `every` steps, a share of the swarm at every step.
    Staggered {
        step: u64,
        ids: &'a [usize],
        every: u64,
    },
}

impl Refresh<'_> {
    #[inline]
    fn due(&self, k: usize) -> bool {
        match *self {
            Refresh::None => false,
            Refresh::All => true,
            Refresh::Staggered { step, ids, every } => {
                (step + ids.get(k).map_or(0, |&id| id as u64)).is_multiple_of(every)
            }
        }
    }
}

/// The neighbour structures of large swarms, kept between stages and steps.
#[derive(Debug, Clone, Default)]
pub(super) struct Neighbours {
    /// Over the positions of the last first stage.
    pub(super) grid: NeighbourGrid,
    /// The close pairs, valid for `pair_steps` steps after each rebuild.
    pub(super) pairs: PairList,
    /// Steps a pair list serves, and the most a UAV flies in one step (m).
    pub(super) pair_steps: u64,
    pub(super) per_step: f64,
    /// With groups: each group's UAVs in the grid's cells (rebuilt with it).
    pub(super) groups: GroupCells,
}

/// What the fields of one RK4 stage are computed from.
pub(super) struct FieldEnv<'a> {
    pub(super) sc: &'a Scenario,
    pub(super) sensed: &'a Sensed,
    pub(super) goal: DVec2,
    /// Per-UAV goals (the cell-based planner's, or one point per UAV), or
    /// empty: `goal` for all.
    pub(super) goals: &'a [DVec2],
    /// The side a lane field points at (each UAV's goal its own projection
    /// onto it), if the goal rule is `lanes`.
    pub(super) lanes: Option<Side>,
    /// With several groups (docs/MODEL.md §4c): their schedules, the group
    /// of each slot and the groups' sizes; `None` for one swarm.
    pub(super) grouped: Option<Grouped<'a>>,
    /// The cell-based planner's UAVs do not repel each other
    /// (`cells.uav_repulsion = false`): no collision field.
    pub(super) no_repulsion: bool,
    /// The cell-based planner's UAVs ignore the obstacles
    /// (`cells.obstacle_avoidance = false`): no obstacle field.
    pub(super) no_obstacle_field: bool,
    pub(super) exec: &'a dyn Executor,
    /// In 3D, every UAV's height at the step's start (the collision field's
    /// 3D distance); empty in 2D.
    pub(super) alts: &'a [f64],
    /// Each slot's goal magnitude over k_a where it follows a plan (no
    /// formation field), `None` where it flies its scheme; empty: none.
    pub(super) gains: &'a [Option<f64>],
    /// Each slot's own transit goal (docs/MODEL.md §9d: its base where it
    /// flies home, the ROI's centre where it flies out; no formation field),
    /// `None` where it flies its scheme; empty: none.
    pub(super) homes: &'a [Option<DVec2>],
    /// With `[comms]` (docs/MODEL.md §9f): where each slot believes each
    /// other is, as an offset from its position (`n × n`, NaN: unknown),
    /// held over the step; empty: every UAV knows every other exactly.
    pub(super) beliefs: &'a [DVec2],
}

/// The groups of a swarm in several (docs/MODEL.md §4c).
#[derive(Clone, Copy)]
pub(super) struct Grouped<'a> {
    pub(super) schedules: &'a [Schedule],
    pub(super) group_of: &'a [usize],
    pub(super) sizes: &'a [usize],
}

impl<'a> FieldEnv<'a> {
    /// The fields under `sc`'s parameters toward each group's goal (or each
    /// UAV's own in `goals`), repelled by the `sensed` obstacles; `sizes` is
    /// the UAVs of each group now.
    pub(super) fn new(
        sc: &'a Scenario,
        sensed: &'a Sensed,
        schedules: &'a [Schedule],
        group_of: &'a [usize],
        sizes: &'a [usize],
        goals: &'a [DVec2],
        exec: &'a dyn Executor,
    ) -> Self {
        let first = &schedules[0];
        Self {
            sc,
            sensed,
            goal: first.goal(),
            goals,
            lanes: (first.rule() == GoalRule::Lanes).then(|| first.side()),
            grouped: (schedules.len() > 1).then_some(Grouped {
                schedules,
                group_of,
                sizes,
            }),
            no_repulsion: sc.scheme == Scheme::CellBased && !sc.cells.uav_repulsion,
            no_obstacle_field: sc.scheme == Scheme::CellBased && !sc.cells.obstacle_avoidance,
            exec,
            alts: &[],
            gains: &[],
            homes: &[],
            beliefs: &[],
        }
    }

    /// The fields with each planned slot's goal magnitude (docs/MODEL.md §4d).
    pub(super) fn with_gains(self, gains: &'a [Option<f64>]) -> Self {
        Self { gains, ..self }
    }

    /// The fields with each slot's transit goal (docs/MODEL.md §9d).
    pub(super) fn with_homes(self, homes: &'a [Option<DVec2>]) -> Self {
        Self { homes, ..self }
    }

    /// The fields as each slot's beliefs of the others give them (§9f).
    pub(super) fn with_beliefs(self, beliefs: &'a [DVec2]) -> Self {
        Self { beliefs, ..self }
    }

    /// The fields of UAVs at heights `alts` (3D; empty in 2D).
    pub(super) fn at_heights(self, alts: &'a [f64]) -> Self {
        Self { alts, ..self }
    }

    /// The four fields of every UAV at `positions` into `out`: all pairs up to
    /// [`ALL_PAIRS_MAX`] UAVs. Above, the collision field from the pair list
    /// (made valid for the step at its first stage, the one with a `refresh`
    /// other than `None`), the formation field of the UAVs `refresh` names
    /// (the others keep theirs) over the grid, and the rest, in chunks on the
    /// executor.
    pub(super) fn forces(
        &self,
        positions: &[DVec2],
        near: &mut Neighbours,
        out: &mut [Forces],
        refresh: Refresh<'_>,
    ) {
        let params = &self.sc.fields;
        if positions.len() <= ALL_PAIRS_MAX {
            let groups = self.grouped.as_ref().map(|g| (g.group_of, g.sizes));
            if self.beliefs.len() == positions.len() * positions.len() && !self.beliefs.is_empty() {
                believed_fields(positions, self.beliefs, groups, params, out);
            } else {
                swarm_fields_at(positions, self.alts, groups, params, out);
            }
            for (i, f) in out.iter_mut().enumerate() {
                self.point_fields(i, positions[i], f);
            }
            return;
        }
        let first_stage = !matches!(refresh, Refresh::None);
        if first_stage {
            near.grid.rebuild(positions, params.safe_radius_m);
            if let Some(g) = &self.grouped {
                (near.groups).rebuild(&near.grid, positions, g.group_of, g.sizes.len());
            }
            let reach = (params.safe_radius_m, near.per_step, near.pair_steps);
            let exec = self.exec;
            let split = Split {
                parts: exec.chunks(positions.len()),
                run: &|jobs| exec.run_jobs(jobs),
            };
            near.pairs
                .prepare_split(&near.grid, positions, reach, split);
        }
        // Split between threads, the collision sums too: each pair's term,
        // then each UAV's sum of its own (the same bits as one loop).
        let split = self.exec.chunk_len(out.len()).is_some();
        if split {
            let parts = self.exec.chunks(out.len());
            let exec = self.exec;
            let run = |jobs: &mut [crate::coverage::Task<'_>]| exec.run_jobs(jobs);
            pair_terms(positions, &mut near.pairs, self.alts, params, parts, &run);
        } else {
            collision_from_pairs(positions, &near.pairs, self.alts, params, out);
        }
        let (grid, cells, pairs) = (&near.grid, &near.groups, &near.pairs);
        self.exec.for_chunks(out, &|first, chunk| {
            if split {
                gather_collisions(pairs, params, first, chunk);
            }
            if first_stage {
                let due = |i| refresh.due(i);
                match &self.grouped {
                    None => formation_near(positions, params, grid, first, chunk, due),
                    Some(g) => formation_near_grouped(
                        positions, params, grid, cells, g.group_of, first, chunk, due,
                    ),
                }
            }
            for (o, f) in chunk.iter_mut().enumerate() {
                self.point_fields(first + o, positions[first + o], f);
            }
        });
    }

    /// The goal and obstacle fields of UAV `i` at `p`.
    #[inline]
    fn point_fields(&self, i: usize, p: DVec2, f: &mut Forces) {
        let (world, fields) = (&self.sc.world, &self.sc.fields);
        let goal = match (&self.grouped, self.lanes) {
            (Some(g), _) => {
                let s = &g.schedules[g.group_of[i]];
                if s.rule() == GoalRule::Lanes {
                    let r = s.region();
                    r.global(r.roi.project_to_side(s.side(), r.local(p)))
                } else {
                    self.goals.get(i).copied().unwrap_or(s.goal())
                }
            }
            (None, Some(side)) => world.roi.project_to_side(side, p),
            (None, None) => self.goals.get(i).copied().unwrap_or(self.goal),
        };
        if let Some(home) = self.homes.get(i).copied().flatten() {
            // In transit (home, or out to the ROI): its own goal, the swarm's pull off.
            f.goal = goal_field(p, home, fields.goal_gain, fields.goal_near_m);
            f.formation = DVec2::ZERO;
        } else {
            match self.gains.get(i).copied().flatten() {
                Some(gain) => {
                    // A plan spaces its UAVs: no pull toward each other.
                    f.goal = goal_field(p, goal, gain * fields.goal_gain, fields.goal_near_m);
                    f.formation = DVec2::ZERO;
                }
                None => f.goal = goal_field(p, goal, fields.goal_gain, fields.goal_near_m),
            }
        }
        if self.no_repulsion {
            f.collision = DVec2::ZERO;
        }
        let ids = self.sensed.of(i);
        f.obstacle = if ids.is_empty() || self.no_obstacle_field {
            DVec2::ZERO
        } else {
            obstacle_field(
                p,
                ids.iter().map(|&id| &world.obstacles[id]),
                fields,
                self.sc.sensing.obstacle_range_m,
            )
        };
    }
}
