//! The scenario's incidents, applied when their time comes (at the end of
//! the first step at or after it): a UAV leaves the swarm or joins it, a
//! no-fly zone appears or goes away. Each is an event in the log, and cuts
//! the run into a new phase.

use super::Simulation;
use super::frame::Event;
use crate::metrics::EventKind;
use crate::swarm::fields::Forces;
use crate::swarm::incidents::IncidentKind;
use glam::DVec2;

impl Simulation {
    /// Applies every incident due by now.
    pub(super) fn apply_incidents(&mut self) {
        const EPS: f64 = 1e-9;
        let t = self.time();
        while let Some(&incident) = self.sc.incidents.get(self.model.next_incident) {
            if incident.t > t + EPS {
                return;
            }
            self.model.next_incident += 1;
            self.apply_incident(incident.kind);
        }
    }

    /// Applies one incident now: its event, and a new phase.
    pub(super) fn apply_incident(&mut self, incident: IncidentKind) {
        let t = self.time();
        let (kind, at) = match incident {
            IncidentKind::Lose { uav } => self.lose(uav),
            IncidentKind::Join { uav, start } => (self.join(uav, start), Some(start.pos())),
            IncidentKind::ZoneOn { obstacle } => self.zone(obstacle, true),
            IncidentKind::ZoneOff { obstacle } => self.zone(obstacle, false),
        };
        self.log.events.push(Event {
            t,
            step: self.model.step,
            kind,
            at,
        });
        self.stats.incidents.push((t, incident));
        let coverage = self.stats.coverage.as_ref().map_or(0.0, |g| g.coverage());
        self.stats
            .cover
            .phases
            .cut(t, coverage, self.model.states.len());
    }

    /// UAV `uav` leaves: its slot goes from every per-UAV record. The event
    /// is placed where it was.
    fn lose(&mut self, uav: usize) -> (EventKind, Option<DVec2>) {
        let kind = EventKind::UavLost { uav };
        // Validation only loses UAVs that fly.
        let Some(slot) = self.model.ids.iter().position(|&id| id == uav) else {
            // With [energy], an airframe on the ground is lost there: a spare fewer.
            if self.watch.as_mut().is_some_and(|w| w.lost(uav)) {
                self.stats.lost += 1;
            }
            return (kind, None);
        };
        let at = self.model.states[slot].pos();
        self.remove_slot(slot);
        self.stats.lost += 1;
        if let Some(w) = &mut self.watch {
            w.lost(uav);
        }
        (kind, Some(at))
    }

    /// The UAV in `slot` leaves the flying swarm (lost, or landed): its
    /// slot goes from every per-UAV record.
    pub(super) fn remove_slot(&mut self, slot: usize) {
        let uav = self.model.ids[slot];
        self.pattern_lose(uav);
        let m = &mut self.model;
        m.states.remove(slot);
        m.ids.remove(slot);
        let g = m.group_of.remove(slot);
        m.group_sizes[g] -= 1;
        if let Some(p) = &mut m.planner {
            p.remove_slot(slot);
        }
        // Own goals (the planner's, the per-UAV rule's, the caller's) follow their UAV.
        if slot < m.goals.len() {
            m.goals.remove(slot);
        }
        if slot < m.gains.len() {
            m.gains.remove(slot);
        }
        if slot < m.homes.len() {
            m.homes.remove(slot);
        }
        if let Some(w) = &mut self.watch
            && slot < w.power.len()
        {
            w.power.remove(slot);
        }
        self.stage0.forces.remove(slot);
        let w = &mut self.work;
        w.bank.remove(slot);
        w.to_goal.remove(slot);
        w.saturated.remove(slot);
        w.prev.remove(slot);
        w.forces.remove(slot);
        self.stats.safety.remove_slot(slot);
        if let Some(a) = &mut self.air {
            a.remove_slot(slot);
        }
        self.log.debug.remove_slot(slot);
        self.work.near.pairs.invalidate();
    }

    /// UAV `uav` joins at `start` as the last slot.
    fn join(&mut self, uav: usize, start: crate::swarm::UavState) -> EventKind {
        self.add_slot(uav, start);
        self.stats.joined += 1;
        EventKind::UavJoined { uav }
    }

    /// UAV `uav` joins the flying swarm at `start` (an incident's join, or
    /// a launch) as the last slot.
    pub(super) fn add_slot(&mut self, uav: usize, start: crate::swarm::UavState) {
        let m = &mut self.model;
        m.states.push(start);
        m.ids.push(uav);
        let g = crate::swarm::groups::group_of(&m.groups, uav);
        m.group_of.push(g);
        m.group_sizes[g] += 1;
        if let Some(p) = &mut m.planner {
            p.add_slot();
        }
        if !m.goals.is_empty() {
            m.goals.push(m.schedules[g].goal());
        }
        if !m.gains.is_empty() {
            m.gains.push(None);
        }
        if let Some(w) = &mut self.watch {
            m.homes.push(None);
            w.power.push(0.0);
        }
        self.stage0.forces.push(Forces::default());
        let w = &mut self.work;
        w.bank.push(0.0);
        w.to_goal.push(0.0);
        w.saturated.push(false);
        w.prev.push(start);
        w.forces.push(Forces::default());
        self.stats.safety.clearance.add_slot();
        if let (Some(a), Some(air)) = (&mut self.air, &self.sc.air) {
            a.add_slot(air, &start);
        }
        self.log.debug.add_slot();
        self.work.near.pairs.invalidate();
        self.model.refresh_all = true;
        self.pattern_join(uav, g, start);
    }

    /// Zone `k` appears (`on`) or goes away; the event is placed at its centre.
    fn zone(&mut self, k: usize, on: bool) -> (EventKind, Option<DVec2>) {
        self.model.active[k] = on;
        let at = Some(self.sc.world.obstacles[k].centre);
        if !on {
            self.stats.safety.clearance.zone_gone(k);
            return (EventKind::ZoneOff { zone: k }, at);
        }
        let positions: Vec<_> = self.model.states.iter().map(|s| s.pos()).collect();
        let caught = self.stats.safety.clearance.zone_appeared(
            &self.sc.world.obstacles[k],
            k,
            &positions,
            self.time(),
            self.sc.metrics.no_fly_grace_s,
        );
        (EventKind::ZoneOn { zone: k, caught }, at)
    }
}
