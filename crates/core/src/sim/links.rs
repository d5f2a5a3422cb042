//! The links of a run with `[comms]` (docs/MODEL.md §9f) as the simulation
//! keeps them: the exchange at each step's start, the beliefs the fields
//! read, the link events, and the age of what each UAV knew at a near miss.

use super::Simulation;
use super::frame::Event;
use crate::metrics::{CommsMetrics, EventKind};
use glam::DVec2;

/// Near misses and the age of the staler of the two messages each side
/// held then (`None`: one side had no link).
#[derive(Debug, Clone, Default)]
pub(super) struct NearMissAges {
    pub(super) ages: Vec<f64>,
    pub(super) unlinked: u64,
}

impl Simulation {
    /// The step's exchange (once a step, whatever calls it) and every
    /// slot's belief of every other, for the fields of the step's stages.
    pub(super) fn exchange_links(&mut self) {
        let Some(mut links) = self.model.links.take() else {
            return;
        };
        let (m, w) = (&self.model, &mut self.work);
        let wind = self.sc.dynamics.wind;
        w.positions.clear();
        w.positions.extend(m.states.iter().map(|s| s.pos()));
        // What its navigation gives it: the velocity over the ground, gusts
        // of the last step included.
        w.vels.clear();
        w.vels.extend(ground_velocities(&m.states, wind, &w.drift));
        let claims: Vec<Option<usize>> = match &m.planner {
            Some(p) => (0..m.ids.len()).map(|i| p.target(i)).collect(),
            None => Vec::new(),
        };
        let mut changes = Vec::new();
        let fresh = links.exchange(m.step, &m.ids, &w.positions, &w.vels, &claims, &mut changes);
        let t = m.step as f64 * self.sc.dt;
        links.offsets(t, &m.ids, &w.positions, &mut w.beliefs, fresh);
        self.model.links = Some(links);
        let (m, w) = (&self.model, &self.work);
        for c in changes {
            let at = m.ids.iter().position(|&id| id == c.to);
            self.log.events.push(Event {
                t,
                step: m.step,
                kind: EventKind::Link {
                    a: c.to,
                    b: c.from,
                    lost: c.lost,
                },
                at: at.map(|k| w.positions[k]),
            });
        }
    }

    /// For each near miss the monitors just found (slots), the age of the
    /// staler message its two UAVs held of each other.
    pub(super) fn observe_near_misses(&mut self) {
        let Some(links) = &self.model.links else {
            return;
        };
        let t = self.time();
        for kind in &self.log.found {
            if let EventKind::NearMiss { a, b, .. } = *kind {
                let (a, b) = (self.model.ids[a], self.model.ids[b]);
                match (links.message_age(a, b, t), links.message_age(b, a, t)) {
                    (Some(x), Some(y)) => self.stats.near_ages.ages.push(x.max(y)),
                    _ => self.stats.near_ages.unlinked += 1,
                }
            }
        }
    }

    /// Each UAV's ground velocity now (in a wind; empty in still air).
    pub(super) fn ground_velocities(&self) -> Vec<DVec2> {
        if self.sc.wind.is_none() {
            return Vec::new();
        }
        let wind = self.sc.dynamics.wind;
        ground_velocities(&self.model.states, wind, &self.work.drift).collect()
    }

    /// What each UAV believes of the others now, for a frame.
    pub(super) fn links_view(&self) -> Option<super::frame::LinksView> {
        let links = self.model.links.as_ref()?;
        let (ids, states) = (&self.model.ids, &self.model.states);
        let n = ids.len();
        let t = self.time();
        let offsets = &self.work.beliefs;
        let mut view = super::frame::LinksView::default();
        for (i, &to) in ids.iter().enumerate() {
            for (j, &from) in ids.iter().enumerate() {
                let off = offsets.get(i * n + j).copied().filter(|o| !o.is_nan());
                view.believed.push(off.map(|o| states[j].pos() + o));
                view.age.push(off.and(links.message_age(to, from, t)));
            }
        }
        Some(view)
    }

    /// What the links did over the run.
    pub(super) fn comms_metrics(&self) -> Option<CommsMetrics> {
        let totals = self.model.links.as_ref()?.totals();
        let ages = &self.stats.near_ages;
        let mean = |s: f64, n: u64| (n > 0).then(|| s / n as f64);
        Some(CommsMetrics {
            messages_sent: totals.sent,
            messages_received: totals.received,
            links_lost: totals.lost,
            links_regained: totals.regained,
            estimate_error_mean_m: mean(totals.error_sum, totals.error_count),
            estimate_error_max_m: totals.error_max,
            near_miss_message_age_mean_s: mean(ages.ages.iter().sum(), ages.ages.len() as u64),
            near_miss_message_age_max_s: ages.ages.iter().copied().reduce(f64::max),
            near_misses_unlinked: ages.unlinked,
        })
    }
}

/// Each UAV's velocity over the ground: its air velocity, the `wind` and
/// its own `drift` of the last step (none past its end).
fn ground_velocities<'a>(
    states: &'a [crate::swarm::UavState],
    wind: DVec2,
    drift: &'a [DVec2],
) -> impl Iterator<Item = DVec2> + 'a {
    states.iter().enumerate().map(move |(i, s)| {
        s.v * DVec2::from_angle(s.theta) + wind + drift.get(i).copied().unwrap_or(DVec2::ZERO)
    })
}
