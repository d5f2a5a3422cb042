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
            fleet_bound: self.spec.fleet_bound(&self.roi, dv, g),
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

mod sortie;
