//! The watch of a fleet with endurance (docs/MODEL.md §9d): every airframe's
//! store drawn down by the power it flies at, the return home at the
//! threshold, the landing, the turnaround and the launch of the spare that
//! keeps `on_station` UAVs over the ROI.

use super::Simulation;
use super::frame::Event;
use crate::metrics::{EventKind, Sortie};
use crate::swarm::UavState;
use crate::swarm::energy::{Endurance, Polar};
use glam::DVec2;

/// Where an airframe is in its sortie.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Phase {
    /// Over the ROI, flying its scheme.
    Mission,
    /// Launched, on its way to the ROI (straight for its centre).
    Outbound,
    /// Flying home to its base.
    Returning,
    /// Over a full base, waiting for a charger.
    Holding,
    /// On the ground, turning around until `until` s.
    Charging {
        /// When it is ready, s.
        until: f64,
    },
    /// On the ground, ready to launch.
    Ready,
    /// Lost (an incident), or its store ran out in the air.
    Gone,
}

impl Phase {
    /// Its name, as the viewer labels it.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Mission => "on mission",
            Phase::Outbound => "outbound",
            Phase::Returning => "returning",
            Phase::Holding => "holding",
            Phase::Charging { .. } => "turning around",
            Phase::Ready => "ready",
            Phase::Gone => "gone",
        }
    }
}

/// One airframe's store and sortie.
#[derive(Debug, Clone, Copy)]
pub struct Airframe {
    /// What is left of its usable store, J.
    pub energy_j: f64,
    /// What it has drawn over the run, J.
    pub used_j: f64,
    /// Where it is in its sortie.
    pub phase: Phase,
    /// The base it goes home to, or waits at.
    pub base: usize,
    /// Whether its low-energy warning was given this sortie.
    warned: bool,
    /// Holding: its spot on the base's ring, and since when it holds.
    spot: Option<usize>,
    held_since: f64,
    /// Cleared to land: a charger is kept for it.
    cleared: bool,
}

/// Spots on a base's holding ring: UAVs that find it full loiter this far
/// apart, each over its own spot, until cleared to land in turn.
const SPOTS: usize = 8;

impl Airframe {
    fn new(energy_j: f64, phase: Phase, base: usize) -> Self {
        Self {
            energy_j,
            used_j: 0.0,
            phase,
            base,
            warned: false,
            spot: None,
            held_since: 0.0,
            cleared: false,
        }
    }
}

/// The fleet's state and the watch's bookkeeping.
pub(super) struct Watch {
    spec: Endurance,
    roi: crate::world::Roi,
    polar: Polar,
    cruise: f64,
    /// Level flight's power at cruise, W.
    p_cruise: f64,
    usable_j: f64,
    reserve_j: f64,
    /// Every airframe, by id.
    pub(super) frames: Vec<Airframe>,
    /// Each base's chargers in use (or kept for a UAV cleared to land).
    busy: Vec<usize>,
    /// Each base's holding spots taken, and the ring's radius (m): twice
    /// R_safe, so that holders' collision fields leave the way in clear.
    spots: Vec<[bool; SPOTS]>,
    ring_m: f64,
    /// Each base's last launch, s.
    last_launch: Vec<f64>,
    /// Each base's transit to the ROI at cruise, s.
    lead: Vec<f64>,
    /// Each slot's power in the last step, W.
    pub(super) power: Vec<f64>,
    /// Steps with at least `on_station` UAVs over the ROI, and steps counted.
    on_steps: u64,
    steps: u64,
    least: usize,
    pub(super) on_now: usize,
    sorties: u64,
    exhausted: u64,
    /// The mean age when each UAV that is not yet replaced turned home, s.
    leaving: std::collections::VecDeque<f64>,
    handovers: u64,
    handover_cost_sum: f64,
}

impl Watch {
    /// The watch of `spec`'s fleet, `n` of it starting in the air at `starts`.
    pub(super) fn new(
        spec: &Endurance,
        roi: &crate::world::Roi,
        starts: &[UavState],
        (g, v, safe): (f64, f64, f64),
    ) -> Self {
        let p = &spec.params;
        let polar = p.polar(g);
        let p_cruise = polar.cruise_power(v);
        let usable_j = p.usable_j();
        let reserve_j = usable_j * p.reserve_fraction;
        // A spare's transit: on the line from its base to the ROI's centre.
        let lead: Vec<f64> = spec
            .bases
            .iter()
            .map(|b| transit_m(roi, b.at()) / v + p.handover_margin_s)
            .collect();
        let n = starts.len();
        let nearest = |q: DVec2| nearest_base(spec, q);
        let mut frames = Vec::with_capacity(spec.fleet);
        for (k, s) in starts.iter().enumerate() {
            let base = nearest(s.pos());
            // Staggered: UAV k leaves after (k + 1)/n of a sortie's time on station.
            let energy_j = if p.stagger {
                let on_station = (usable_j - reserve_j) / p_cruise - 2.0 * lead[base];
                (reserve_j
                    + p_cruise * (lead[base] + on_station.max(0.0) * (k + 1) as f64 / n as f64))
                    .min(usable_j)
            } else {
                usable_j
            };
            frames.push(Airframe::new(energy_j, Phase::Mission, base));
        }
        for k in n..spec.fleet {
            frames.push(Airframe::new(
                usable_j,
                Phase::Ready,
                (k - n) % spec.bases.len(),
            ));
        }
        Self {
            polar,
            cruise: v,
            p_cruise,
            usable_j,
            reserve_j,
            frames,
            busy: vec![0; spec.bases.len()],
            spots: vec![[false; SPOTS]; spec.bases.len()],
            ring_m: 2.0 * safe,
            last_launch: vec![f64::NEG_INFINITY; spec.bases.len()],
            lead,
            power: vec![0.0; n],
            on_steps: 0,
            steps: 0,
            least: usize::MAX,
            on_now: n,
            sorties: 0,
            exhausted: 0,
            leaving: Default::default(),
            handovers: 0,
            handover_cost_sum: 0.0,
            spec: spec.clone(),
            roi: *roi,
        }
    }

    /// Airframe `uav` is lost by an incident; whether it was not gone already.
    pub(super) fn lost(&mut self, uav: usize) -> bool {
        let Some(f) = self.frames.get_mut(uav) else {
            return false;
        };
        if f.phase == Phase::Gone {
            return false;
        }
        if matches!(f.phase, Phase::Charging { .. }) || f.cleared {
            self.busy[f.base] -= 1;
        }
        if let Some(s) = f.spot.take() {
            self.spots[f.base][s] = false;
        }
        f.cleared = false;
        f.phase = Phase::Gone;
        true
    }

    /// Spot `s` of base `b`'s holding ring.
    fn spot_at(&self, b: usize, s: usize) -> DVec2 {
        let a = std::f64::consts::TAU * s as f64 / SPOTS as f64;
        self.spec.bases[b].at() + self.ring_m * DVec2::new(a.cos(), a.sin())
    }

    /// The store's energy that flying home from `p` to base `b` at cruise
    /// needs, plus the reserve, J.
    fn threshold(&self, p: DVec2, b: usize) -> f64 {
        self.p_cruise * p.distance(self.spec.bases[b].at()) / self.cruise + self.reserve_j
    }

    /// The time an airframe at `p` with `energy` J may stay before it turns
    /// home, s.
    fn time_left(&self, energy: f64, p: DVec2, b: usize) -> f64 {
        (energy - self.threshold(p, b)) / self.p_cruise
    }

    /// The endurance part of the summary.
    pub(super) fn metrics(&self, dv: f64, g: f64) -> crate::metrics::EnduranceMetrics {
        // The bound's transit: from the nearest base to the ROI's edge.
        let transit = (self.spec.bases.iter())
            .map(|b| self.roi.distance(b.at()))
            .fold(f64::INFINITY, f64::min);
        crate::metrics::EnduranceMetrics {
            fleet: self.spec.fleet,
            on_station_target: self.spec.on_station,
            on_station_fraction: self.on_steps as f64 / self.steps.max(1) as f64,
            on_station_min: if self.steps == 0 {
                self.on_now
            } else {
                self.least
            },
            sorties: self.sorties,
            energy_used_wh: self.frames.iter().map(|f| f.used_j).sum::<f64>()
                / crate::swarm::energy::J_PER_WH,
            energy_exhausted: self.exhausted,
            handovers: self.handovers,
            handover_age_cost_s: (self.handovers > 0)
                .then(|| self.handover_cost_sum / self.handovers as f64),
            endurance_s: self.spec.endurance_s(dv, g),
            fleet_bound: self.spec.fleet_bound(transit, dv, g),
        }
    }
}

/// The base nearest `p`.
fn nearest_base(spec: &Endurance, p: DVec2) -> usize {
    let d = |k: usize| p.distance_squared(spec.bases[k].at());
    (0..spec.bases.len())
        .min_by(|&a, &b| d(a).total_cmp(&d(b)))
        .unwrap_or(0)
}

/// The ROI's centre.
fn centre(r: &crate::world::Roi) -> DVec2 {
    DVec2::new(r.width / 2.0, r.height / 2.0)
}

/// How far a UAV at `p` flies toward the ROI's centre before it is inside
/// the ROI, m (0 inside it).
fn transit_m(r: &crate::world::Roi, p: DVec2) -> f64 {
    if r.contains(p) {
        return 0.0;
    }
    let c = centre(r);
    let d = c - p;
    // The entry on the segment p → c: the latest of the slabs' entries.
    let enter = |p: f64, d: f64, hi: f64| {
        if d.abs() < 1e-12 {
            0.0
        } else {
            let (a, b) = ((0.0 - p) / d, (hi - p) / d);
            a.min(b)
        }
    };
    let t = enter(p.x, d.x, r.width)
        .max(enter(p.y, d.y, r.height))
        .max(0.0);
    t * d.length()
}

impl Simulation {
    /// Draws every flying UAV's store down by the power of the step just
    /// flown (its speed and first-stage bank at the step's start).
    pub(super) fn draw_energy(&mut self) {
        let Some(w) = &mut self.watch else {
            return;
        };
        let (h, tan_max) = (self.sc.dt, self.sc.dynamics.tan_bank_max);
        w.power.resize(self.model.states.len(), 0.0);
        for (i, before) in self.work.prev.iter().enumerate() {
            let p = w.polar.power(before.v, self.work.bank[i] * tan_max, 0.0);
            w.power[i] = p;
            let f = &mut w.frames[self.model.ids[i]];
            f.energy_j -= p * h;
            f.used_j += p * h;
        }
    }

    /// The watch after a step: stores run out, UAVs turn home, land, turn
    /// around and launch, and the count over the ROI.
    pub(super) fn keep_watch(&mut self) {
        if self.watch.is_none() {
            return;
        }
        let t = self.time();
        // Backwards: a UAV that lands or runs out leaves its slot.
        for i in (0..self.model.states.len()).rev() {
            self.sortie_step(i, t);
        }
        self.turn_around(t);
        self.clear_holders();
        self.launch_spares(t);
        let Some(w) = &mut self.watch else {
            return;
        };
        // On station: reached the ROI and not yet turned home (a turn that
        // carries it past the ROI's edge keeps it on station).
        let on = (self.model.ids.iter())
            .filter(|&&id| w.frames[id].phase == Phase::Mission)
            .count();
        w.on_now = on;
        w.steps += 1;
        w.least = w.least.min(on);
        if on >= w.spec.on_station {
            w.on_steps += 1;
        }
    }

    /// What the UAV in slot `i` does next in its sortie.
    fn sortie_step(&mut self, i: usize, t: f64) {
        let (id, p) = (self.model.ids[i], self.model.states[i].pos());
        let roi = self.sc.world.roi;
        let Some(w) = &mut self.watch else {
            return;
        };
        let f = w.frames[id];
        if f.energy_j <= 0.0 {
            w.lost(id);
            w.exhausted += 1;
            self.remove_slot(i);
            self.sortie_event(t, id, Sortie::Exhausted, Some(p));
            return;
        }
        match f.phase {
            Phase::Mission | Phase::Outbound => {
                if f.phase == Phase::Outbound && roi.contains(p) {
                    w.frames[id].phase = Phase::Mission;
                    self.model.homes[i] = None;
                    if let Some(then) = w.leaving.pop_front() {
                        let now = self.mean_age_now();
                        let w = self.watch.as_mut().expect("watch");
                        w.handovers += 1;
                        w.handover_cost_sum += now - then;
                    }
                    self.sortie_event(t, id, Sortie::OnStation, Some(p));
                    return;
                }
                let b = nearest_base(&w.spec, p);
                if f.energy_j <= w.threshold(p, b) {
                    w.frames[id].phase = Phase::Returning;
                    w.frames[id].base = b;
                    self.model.homes[i] = Some(w.spec.bases[b].at());
                    if f.phase == Phase::Mission {
                        let age = self.mean_age_now();
                        self.watch.as_mut().expect("watch").leaving.push_back(age);
                    }
                    self.sortie_event(t, id, Sortie::Returning, Some(p));
                } else if f.phase == Phase::Mission
                    && !f.warned
                    && w.time_left(f.energy_j, p, b) <= max_lead(w)
                {
                    w.frames[id].warned = true;
                    self.sortie_event(t, id, Sortie::LowEnergy, Some(p));
                }
            }
            Phase::Returning | Phase::Holding => {
                let base = &w.spec.bases[f.base];
                if p.distance(base.at()) > base.land_radius_m {
                    return;
                }
                if f.cleared || w.busy[f.base] < base.slots {
                    if !f.cleared {
                        w.busy[f.base] += 1;
                    }
                    let a = &mut w.frames[id];
                    a.cleared = false;
                    a.phase = Phase::Charging {
                        until: t + base.turnaround_s,
                    };
                    self.remove_slot(i);
                    self.sortie_event(t, id, Sortie::Landed, Some(p));
                } else if f.phase == Phase::Returning {
                    // Full: hold over a spot of the ring (over the base
                    // itself when every spot is taken), first come first
                    // cleared.
                    let spot = w.spots[f.base].iter().position(|&taken| !taken);
                    let over = match spot {
                        Some(s) => {
                            w.spots[f.base][s] = true;
                            w.spot_at(f.base, s)
                        }
                        None => base.at(),
                    };
                    let a = &mut w.frames[id];
                    (a.phase, a.spot, a.held_since) = (Phase::Holding, spot, t);
                    self.model.homes[i] = Some(over);
                    self.sortie_event(t, id, Sortie::Holding, Some(p));
                }
            }
            _ => {}
        }
    }

    /// Clears holders to land, the longest holding first, while their base
    /// has a charger free (it is kept for them).
    fn clear_holders(&mut self) {
        let Some(w) = &mut self.watch else {
            return;
        };
        for b in 0..w.spec.bases.len() {
            while w.busy[b] < w.spec.bases[b].slots {
                let first = (self.model.ids.iter().enumerate())
                    .filter(|&(_, &id)| {
                        w.frames[id].phase == Phase::Holding && w.frames[id].base == b
                    })
                    .min_by(|x, y| {
                        w.frames[*x.1]
                            .held_since
                            .total_cmp(&w.frames[*y.1].held_since)
                    });
                let Some((i, &id)) = first else {
                    break;
                };
                w.busy[b] += 1;
                let f = &mut w.frames[id];
                if let Some(s) = f.spot.take() {
                    w.spots[b][s] = false;
                }
                (f.phase, f.cleared) = (Phase::Returning, true);
                self.model.homes[i] = Some(w.spec.bases[b].at());
            }
        }
    }

    /// Airframes whose turnaround is done become ready, full.
    fn turn_around(&mut self, t: f64) {
        let Some(w) = &mut self.watch else {
            return;
        };
        let mut done = Vec::new();
        for (id, f) in w.frames.iter_mut().enumerate() {
            if let Phase::Charging { until } = f.phase
                && until <= t + 1e-9
            {
                f.phase = Phase::Ready;
                f.energy_j = w.usable_j;
                f.warned = false;
                w.busy[f.base] -= 1;
                done.push((id, w.spec.bases[f.base].at()));
            }
        }
        for (id, at) in done {
            self.sortie_event(t, id, Sortie::TurnedAround, Some(at));
        }
    }

    /// Launches spares while fewer than `on_station` UAVs are committed to
    /// the ROI: those outbound, and those on station whose time left exceeds
    /// a spare's transit (docs/MODEL.md §9d's launch rule).
    fn launch_spares(&mut self, t: f64) {
        loop {
            let Some(w) = &self.watch else {
                return;
            };
            // The ready spare whose base launches soonest to the ROI.
            let spare = (0..w.frames.len())
                .filter(|&k| w.frames[k].phase == Phase::Ready)
                .filter(|&k| {
                    let b = w.frames[k].base;
                    t - w.last_launch[b] >= w.spec.bases[b].launch_spacing_s - 1e-9
                })
                .min_by(|&a, &b| w.lead[w.frames[a].base].total_cmp(&w.lead[w.frames[b].base]));
            let Some(k) = spare else {
                return;
            };
            let lead = w.lead[w.frames[k].base];
            let committed = (0..self.model.states.len())
                .filter(|&i| {
                    let f = &w.frames[self.model.ids[i]];
                    let p = self.model.states[i].pos();
                    match f.phase {
                        Phase::Outbound => true,
                        Phase::Mission => {
                            w.time_left(f.energy_j, p, nearest_base(&w.spec, p)) > lead
                        }
                        _ => false,
                    }
                })
                .count();
            if committed >= w.spec.on_station {
                return;
            }
            self.launch(k, t);
        }
    }

    /// Airframe `k` takes off from its base toward the ROI's centre.
    fn launch(&mut self, k: usize, t: f64) {
        let roi = self.sc.world.roi;
        let w = self.watch.as_mut().expect("watch");
        let b = w.frames[k].base;
        let at = w.spec.bases[b].at();
        let centre = DVec2::new(roi.width / 2.0, roi.height / 2.0);
        let d = centre - at;
        let start = UavState {
            v: self.sc.dynamics.cruise_speed,
            theta: d.y.atan2(d.x),
            x: at.x,
            y: at.y,
        };
        w.frames[k].phase = Phase::Outbound;
        w.last_launch[b] = t;
        w.sorties += 1;
        self.add_slot(k, start);
        // Its transit: straight for the ROI's centre until it is inside.
        if let Some(h) = self.model.homes.last_mut() {
            *h = Some(centre);
        }
        self.sortie_event(t, k, Sortie::Launched, Some(at));
    }

    fn sortie_event(&mut self, t: f64, uav: usize, what: Sortie, at: Option<DVec2>) {
        self.log.events.push(Event {
            t,
            step: self.model.step,
            kind: EventKind::Sortie { uav, what },
            at,
        });
    }

    /// The fleet as a frame shows it.
    pub(super) fn fleet_view(&self) -> Option<super::FleetView> {
        let w = self.watch.as_ref()?;
        let ids = &self.model.ids;
        let mut grounded = vec![(0, 0); w.spec.bases.len()];
        for f in &w.frames {
            match f.phase {
                Phase::Charging { .. } => grounded[f.base].0 += 1,
                Phase::Ready => grounded[f.base].1 += 1,
                _ => {}
            }
        }
        Some(super::FleetView {
            energy: ids
                .iter()
                .map(|&id| w.frames[id].energy_j / w.usable_j)
                .collect(),
            power: w.power.clone(),
            phase: ids.iter().map(|&id| w.frames[id].phase.name()).collect(),
            on_station: (w.on_now, w.spec.on_station),
            grounded,
        })
    }

    /// Every airframe's store and phase now, by id.
    pub fn airframes(&self) -> Option<&[Airframe]> {
        self.watch.as_ref().map(|w| &w.frames[..])
    }

    fn mean_age_now(&self) -> f64 {
        self.stats
            .coverage
            .as_ref()
            .map_or(0.0, |g| g.mean_age(self.sc.dt))
    }
}

/// The longest transit of any base to the ROI, s: a warning that early
/// leaves time for a spare from any of them.
fn max_lead(w: &Watch) -> f64 {
    w.lead.iter().copied().fold(0.0, f64::max)
}
