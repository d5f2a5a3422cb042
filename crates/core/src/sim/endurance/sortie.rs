//! The sorties as the simulation flies them (docs/MODEL.md §9d): each
//! step's draw on the stores, the return home, the holding ring, the
//! turnaround and the launch rule.

use super::*;

impl Simulation {
    /// Draws every flying UAV's store down by the power of the step just
    /// flown (its speed and first-stage bank at the step's start).
    pub(in crate::sim) fn draw_energy(&mut self) {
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
    pub(in crate::sim) fn keep_watch(&mut self) {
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
    pub(in crate::sim) fn fleet_view(&self) -> Option<crate::sim::FleetView> {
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
        Some(crate::sim::FleetView {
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
