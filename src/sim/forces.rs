//! The fields of every UAV at one RK4 stage ([`FieldEnv::forces`], the one
//! evaluation the step and the first-stage record share): all pairs for small
//! swarms, the neighbour grid in chunks on the [`Executor`] for large ones.

use super::Executor;
use crate::scenario::Scenario;
use crate::swarm::fields::{Forces, goal_field, obstacle_field, swarm_fields, swarm_fields_near};
use crate::swarm::neighbours::{ALL_PAIRS_MAX, NeighbourGrid};
use crate::swarm::schedule::Schedule;
use crate::swarm::sensing::Sensed;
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

/// What the fields of one RK4 stage are computed from.
pub(super) struct FieldEnv<'a> {
    pub(super) sc: &'a Scenario,
    pub(super) sensed: &'a Sensed,
    pub(super) goal: DVec2,
    /// Per-UAV goals (the cell-based planner's), or empty: `goal` for all.
    pub(super) goals: &'a [DVec2],
    pub(super) exec: &'a dyn Executor,
}

impl<'a> FieldEnv<'a> {
    /// The fields under `sc`'s parameters toward the `schedule`'s goal (or
    /// each UAV's own in `goals`), repelled by the `sensed` obstacles.
    pub(super) fn new(
        sc: &'a Scenario,
        sensed: &'a Sensed,
        schedule: &Schedule,
        goals: &'a [DVec2],
        exec: &'a dyn Executor,
    ) -> Self {
        Self {
            sc,
            sensed,
            goal: schedule.goal(),
            goals,
            exec,
        }
    }

    /// The four fields of every UAV at `positions` into `out`: all pairs up to
    /// [`ALL_PAIRS_MAX`] UAVs, else over `grid`'s neighbours, in
    /// chunks on the executor, and there the formation field only of the
    /// UAVs `refresh` names (the others keep theirs).
    pub(super) fn forces(
        &self,
        positions: &[DVec2],
        grid: &mut NeighbourGrid,
        out: &mut [Forces],
        refresh: Refresh<'_>,
    ) {
        let params = &self.sc.fields;
        if positions.len() <= ALL_PAIRS_MAX {
            swarm_fields(positions, params, out);
            for (i, f) in out.iter_mut().enumerate() {
                self.point_fields(i, positions[i], f);
            }
            return;
        }
        grid.rebuild(positions, params.safe_radius);
        let grid = &*grid;
        self.exec.for_chunks(out, &|first, chunk| {
            swarm_fields_near(positions, params, grid, first, chunk, |i| refresh.due(i));
            for (o, f) in chunk.iter_mut().enumerate() {
                self.point_fields(first + o, positions[first + o], f);
            }
        });
    }

    /// The goal and obstacle fields of UAV `i` at `p`.
    #[inline]
    fn point_fields(&self, i: usize, p: DVec2, f: &mut Forces) {
        let (world, fields) = (&self.sc.world, &self.sc.fields);
        let goal = self.goals.get(i).copied().unwrap_or(self.goal);
        f.goal = goal_field(p, goal, fields.goal_gain);
        let ids = self.sensed.of(i);
        f.obstacle = if ids.is_empty() {
            DVec2::ZERO
        } else {
            obstacle_field(
                p,
                ids.iter().map(|&id| &world.obstacles[id]),
                fields,
                self.sc.sensing.obstacle_range,
            )
        };
    }
}
