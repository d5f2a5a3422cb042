//! The field steered from outside the schedule: the `age-seeking` scheme's
//! decisions, and the caller's own under scheme `external` (a goal for the
//! swarm, or one per UAV), and losses the caller orders. Every change takes
//! effect in the next step, whose first stage is recomputed at once.

use super::Simulation;
use super::frame::Event;
use crate::metrics::EventKind;
use crate::swarm::UavState;
use crate::swarm::age_seeking;
use crate::swarm::incidents::IncidentKind;
use crate::swarm::schedule::{GoalSwitch, Scheme};
use crate::world::Side;
use glam::DVec2;

/// Why a caller's order was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SteerError {
    /// The goal is set from outside only under scheme `external`.
    #[error("the goal is set from outside only under scheme `external` (this run flies `{0}`)")]
    NotExternal(String),
    /// A goal outside the ROI, or not a number.
    #[error(
        "goal ({x}, {y}) lies outside the ROI [0, {w}] × [0, {h}] m: a goal is a point of the ROI or its boundary"
    )]
    OutsideRoi {
        /// x, m.
        x: f64,
        /// y, m.
        y: f64,
        /// W, m.
        w: f64,
        /// H, m.
        h: f64,
    },
    /// Not a side's name.
    #[error("`{0}` is not a side (south, east, north, west)")]
    Side(String),
    /// A position along a side outside `[0, 1]`.
    #[error("position {0} along the side is not in [0, 1]")]
    Along(f64),
    /// No UAV of that id is flying.
    #[error("no UAV {uav} is flying (flying: {flying})")]
    NotFlying {
        /// The id asked for.
        uav: usize,
        /// The ids flying, comma separated.
        flying: String,
    },
    /// The swarm's last UAV cannot leave it.
    #[error("UAV {0} is the last one flying: a swarm keeps at least one UAV")]
    Last(usize),
    /// The run has reached its duration.
    #[error("the run has ended (t = {0} s)")]
    Ended(f64),
}

impl Simulation {
    /// The ids of the UAVs flying, slot by slot.
    pub fn uav_ids(&self) -> &[usize] {
        &self.model.ids
    }

    /// Group `g`'s `age-seeking` next leg, when its current one is due.
    pub(super) fn age_seeking_switch(
        &mut self,
        g: usize,
        t: f64,
        centroid: DVec2,
    ) -> Option<GoalSwitch> {
        let schedule = &self.model.schedules[g];
        let on_arrival = schedule.due(t, centroid)?;
        let region = schedule.region();
        let current = schedule.side();
        let (side, s) = match &self.stats.coverage {
            Some(grid) => age_seeking::choose(grid, &region, current, schedule.age_band()),
            // With no age map, the sides in turn.
            None => (age_seeking::candidates(current)[0], 0.5),
        };
        let goal = region.global(region.roi.point_on_side(side, s));
        Some(self.model.schedules[g].retarget(t, side, goal, on_arrival))
    }

    fn steerable(&self) -> Result<(), SteerError> {
        if self.sc.scheme != Scheme::External {
            return Err(SteerError::NotExternal(self.sc.scheme.to_string()));
        }
        if self.finished() {
            return Err(SteerError::Ended(self.time()));
        }
        Ok(())
    }

    fn inside(&self, goal: DVec2) -> Result<(), SteerError> {
        let roi = self.sc.world.roi;
        if roi.contains(goal) {
            return Ok(());
        }
        Err(SteerError::OutsideRoi {
            x: goal.x,
            y: goal.y,
            w: roi.width,
            h: roi.height,
        })
    }

    /// Under scheme `external`: the whole swarm's goal from the next step on,
    /// any point of the ROI (its boundary included), logged as a switch to
    /// the side nearest it. Replaces any per-UAV goals.
    pub fn set_goal(&mut self, goal: DVec2) -> Result<(), SteerError> {
        self.steerable()?;
        self.inside(goal)?;
        let roi = self.sc.world.roi;
        let side = [Side::South, Side::East, Side::North, Side::West]
            .into_iter()
            .min_by(|&a, &b| {
                let (da, db) = (roi.distance_to_side(a, goal), roi.distance_to_side(b, goal));
                da.total_cmp(&db)
            })
            .unwrap_or(Side::North);
        self.retarget(side, goal);
        Ok(())
    }

    /// Under scheme `external`: the swarm's goal at fraction `s ∈ [0, 1]`
    /// along `side` (counter-clockwise; 0.5 is its midpoint).
    pub fn set_goal_on_side(&mut self, side: Side, s: f64) -> Result<(), SteerError> {
        self.steerable()?;
        if !(0.0..=1.0).contains(&s) {
            return Err(SteerError::Along(s));
        }
        let goal = self.sc.world.roi.point_on_side(side, s);
        self.retarget(side, goal);
        Ok(())
    }

    fn retarget(&mut self, side: Side, goal: DVec2) {
        let t = self.time();
        let sw = self.model.schedules[0].retarget(t, side, goal, false);
        self.model.goals.clear();
        self.log.debug.reset();
        self.log.events.push(Event {
            t,
            step: self.model.step,
            kind: EventKind::SchemeSwitch(sw),
            at: Some(goal),
        });
        self.refresh_stage0();
    }

    /// Under scheme `external`: UAV `uav`'s own goal from the next step on
    /// (the others keep theirs; until a UAV is given one, it has the swarm's).
    pub fn set_uav_goal(&mut self, uav: usize, goal: DVec2) -> Result<(), SteerError> {
        self.set_uav_goals(&[(uav, goal)])
    }

    /// [`set_uav_goal`](Self::set_uav_goal) for several UAVs at once (the
    /// first stage is recomputed once).
    pub fn set_uav_goals(&mut self, goals: &[(usize, DVec2)]) -> Result<(), SteerError> {
        self.steerable()?;
        let mut slots = Vec::with_capacity(goals.len());
        for &(uav, goal) in goals {
            self.inside(goal)?;
            slots.push((self.slot(uav)?, goal));
        }
        let n = self.model.states.len();
        if self.model.goals.len() != n {
            self.model.goals = vec![self.model.schedules[0].goal(); n];
        }
        for (slot, goal) in slots {
            self.model.goals[slot] = goal;
        }
        self.refresh_stage0();
        Ok(())
    }

    fn slot(&self, uav: usize) -> Result<usize, SteerError> {
        self.model
            .ids
            .iter()
            .position(|&id| id == uav)
            .ok_or_else(|| SteerError::NotFlying {
                uav,
                flying: self
                    .model
                    .ids
                    .iter()
                    .map(usize::to_string)
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }

    /// UAV `uav` leaves the swarm now (under any scheme), as a `lose`
    /// incident of the scenario would: an event, a new phase.
    pub fn lose_uav(&mut self, uav: usize) -> Result<(), SteerError> {
        if self.finished() {
            return Err(SteerError::Ended(self.time()));
        }
        self.slot(uav)?;
        if self.model.states.len() == 1 {
            return Err(SteerError::Last(uav));
        }
        self.apply_incident(IncidentKind::Lose { uav });
        self.refresh_stage0();
        Ok(())
    }

    /// The swarm's centroid.
    pub(super) fn centroid(&self) -> DVec2 {
        let states = &self.model.states;
        states.iter().map(UavState::pos).sum::<DVec2>() / states.len() as f64
    }

    /// The centroid of each group's UAVs (`None` for a group with none
    /// left), in one pass over the swarm, into `out`. One group: the swarm's.
    /// Each group's sum runs in slot order, as a pass over that group alone
    /// would.
    pub(super) fn centroids(&self, out: &mut Vec<Option<DVec2>>) {
        let m = &self.model;
        out.clear();
        if m.schedules.len() == 1 {
            out.push((!m.states.is_empty()).then(|| self.centroid()));
            return;
        }
        let mut sums = vec![(DVec2::ZERO, 0usize); m.schedules.len()];
        for (u, &k) in m.states.iter().zip(&m.group_of) {
            let (s, n) = &mut sums[k];
            *s += u.pos();
            *n += 1;
        }
        out.extend(sums.into_iter().map(|(s, n)| (n > 0).then(|| s / n as f64)));
    }
}
