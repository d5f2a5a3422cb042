//! Links between the UAVs (docs/MODEL.md §9f, *beyond* the article): the
//! `[comms]` section, and what each UAV knows of its neighbours: the last
//! message it received from each, dead-reckoned to now. A UAV's own position
//! is exact; ARGoS's range-and-bearing device (a range, a packet-drop
//! probability, noise) sets the convention.

use crate::rules::{Invalid, in_closed, non_negative, positive};
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// The longest latency a link may have, s: a message older than this is
/// of no use to a field whose reach a UAV crosses in about 20 s.
pub const MAX_LATENCY_S: f64 = 60.0;

/// `[comms]`: each UAV broadcasts its position and ground velocity; each
/// other UAV in range hears it unless the packet is lost, `latency_s` later.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CommsParams {
    /// The farthest a message carries, m (none: no limit).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub range_m: Option<f64>,
    /// The probability that one receiver loses one message, in [0, 1].
    pub loss: f64,
    /// From broadcast to reception, s (rounded up to whole steps).
    pub latency_s: f64,
    /// Broadcasts per second of each UAV (none: one every step; at most one a step).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rate_hz: Option<f64>,
    /// The standard deviation of the noise on each received position, per axis, m.
    pub position_noise_m: f64,
    /// A neighbour not heard from for this long is dropped from the fields:
    /// the link is lost, s (none: the latency plus three broadcast intervals,
    /// and at least 1 s, so that a lossy link does not flap).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub timeout_s: Option<f64>,
}

impl Default for CommsParams {
    /// A perfect link: no range limit, no loss, no latency, every step.
    fn default() -> Self {
        Self {
            range_m: None,
            loss: 0.0,
            latency_s: 0.0,
            rate_hz: None,
            position_noise_m: 0.0,
            timeout_s: None,
        }
    }
}

impl CommsParams {
    /// Checks the section.
    pub fn validate(&self) -> Result<Self, Invalid> {
        if let Some(r) = self.range_m {
            positive("range_m", r)?;
        }
        in_closed("loss", self.loss, 0.0, 1.0)?;
        in_closed("latency_s", self.latency_s, 0.0, MAX_LATENCY_S)?;
        if let Some(r) = self.rate_hz {
            positive("rate_hz", r)?;
            if r < 1e-3 {
                return Err(Invalid::new(
                    "rate_hz",
                    format!("must be at least 0.001 (one message in 1000 s), got {r}"),
                ));
            }
        }
        non_negative("position_noise_m", self.position_noise_m)?;
        if let Some(t) = self.timeout_s {
            positive("timeout_s", t)?;
        }
        Ok(*self)
    }

    /// Steps between two broadcasts of one UAV at time step `dt`.
    pub fn every_steps(&self, dt: f64) -> u64 {
        match self.rate_hz {
            None => 1,
            // rate ≥ 0.001 and dt ≥ MIN_DT keep this far inside u64.
            Some(r) => ((1.0 / (r * dt)).round() as u64).max(1),
        }
    }

    /// Steps from a broadcast to its reception at time step `dt`.
    pub fn delay_steps(&self, dt: f64) -> u64 {
        (self.latency_s / dt - 1e-9).ceil().max(0.0) as u64
    }

    /// The age past which a neighbour's last message is dropped, s.
    pub fn timeout(&self, dt: f64) -> f64 {
        self.timeout_s.unwrap_or_else(|| {
            (3.0 * self.every_steps(dt) as f64 * dt).max(1.0) + self.delay_steps(dt) as f64 * dt
        })
    }
}

/// What one message said: where its sender was, how fast it moved over the
/// ground, and when.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Heard {
    /// Its position as received (with the noise), m.
    pub pos: DVec2,
    /// Its ground velocity, m/s.
    pub vel: DVec2,
    /// When it was sent, s.
    pub sent: f64,
    /// The cell-based planner's target cell the sender had then (its claim).
    pub claim: Option<usize>,
}

impl Heard {
    /// The sender's position dead-reckoned to `t`.
    #[inline]
    pub fn at(&self, t: f64) -> DVec2 {
        self.pos + self.vel * (t - self.sent)
    }
}

/// A link that changed at an exchange: `to` lost (or regained) `from`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkChange {
    /// The receiver, by id.
    pub to: usize,
    /// The sender, by id.
    pub from: usize,
    /// Lost (false: regained).
    pub lost: bool,
}

/// A message on its way.
#[derive(Debug, Clone, Copy)]
struct Flight {
    due: u64,
    to: usize,
    from: usize,
    heard: Heard,
}

/// The links' running totals.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LinkTotals {
    /// Messages sent (one per broadcast and receiver in range).
    pub sent: u64,
    /// Messages received.
    pub received: u64,
    /// Links lost, and regained.
    pub lost: u64,
    /// Links regained after a loss.
    pub regained: u64,
    /// Sum, count and largest of the estimates' errors, over every step and
    /// every ordered pair with a link up, m.
    pub error_sum: f64,
    /// See `error_sum`.
    pub error_count: u64,
    /// See `error_sum`.
    pub error_max: f64,
}

/// What every UAV knows of every other, by id, and the messages in flight.
#[derive(Debug, Clone)]
pub struct Links {
    p: CommsParams,
    dt: f64,
    every: u64,
    delay: u64,
    timeout: f64,
    rng: ChaCha8Rng,
    /// Ids known so far: the matrices are `cap × cap`, receiver-major.
    cap: usize,
    heard: Vec<Option<Heard>>,
    up: Vec<bool>,
    flight: VecDeque<Flight>,
    /// The step of the last exchange.
    last: Option<u64>,
    totals: LinkTotals,
}

impl Links {
    /// The links of `p` at time step `dt` for a run seeded `seed` (their own
    /// stream: the rest of the run draws what it drew without them).
    pub fn new(p: &CommsParams, dt: f64, seed: u64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5bd1_e995_c0ff_ee00);
        rng.set_stream(0xc0);
        Self {
            p: *p,
            dt,
            every: p.every_steps(dt),
            delay: p.delay_steps(dt),
            timeout: p.timeout(dt),
            rng,
            cap: 0,
            heard: Vec::new(),
            up: Vec::new(),
            flight: VecDeque::new(),
            last: None,
            totals: LinkTotals::default(),
        }
    }

    /// The section flown.
    pub fn params(&self) -> &CommsParams {
        &self.p
    }

    /// The totals so far.
    pub fn totals(&self) -> LinkTotals {
        self.totals
    }

    fn grow(&mut self, id: usize) {
        if id < self.cap {
            return;
        }
        let cap = id + 1;
        let mut heard = vec![None; cap * cap];
        let mut up = vec![false; cap * cap];
        for to in 0..self.cap {
            for from in 0..self.cap {
                heard[to * cap + from] = self.heard[to * self.cap + from];
                up[to * cap + from] = self.up[to * self.cap + from];
            }
        }
        (self.cap, self.heard, self.up) = (cap, heard, up);
    }

    /// A standard normal deviate (Box–Muller).
    fn normal(&mut self) -> f64 {
        let a: f64 = 1.0 - self.rng.random::<f64>();
        let b: f64 = self.rng.random::<f64>();
        (-2.0 * a.ln()).sqrt() * (std::f64::consts::TAU * b).cos()
    }

    /// The exchange of `step` (time `t`), once a step: the UAVs `ids` at
    /// `positions` with ground velocities `vels` broadcast if it is their
    /// turn, the messages due arrive, and links silent past the timeout are
    /// lost. The links that changed go into `changes`. False (and nothing
    /// done) if this step's exchange was made already.
    pub fn exchange(
        &mut self,
        step: u64,
        ids: &[usize],
        positions: &[DVec2],
        vels: &[DVec2],
        claims: &[Option<usize>],
        changes: &mut Vec<LinkChange>,
    ) -> bool {
        if self.last == Some(step) {
            return false;
        }
        self.last = Some(step);
        let t = step as f64 * self.dt;
        if let Some(&top) = ids.iter().max() {
            self.grow(top);
        }
        if step.is_multiple_of(self.every) {
            let range2 = self.p.range_m.map_or(f64::INFINITY, |r| r * r);
            for (j, &from) in ids.iter().enumerate() {
                for (i, &to) in ids.iter().enumerate() {
                    if i == j || positions[i].distance_squared(positions[j]) > range2 {
                        continue;
                    }
                    self.totals.sent += 1;
                    let lost = match self.p.loss {
                        l if l <= 0.0 => false,
                        l if l >= 1.0 => true,
                        l => self.rng.random::<f64>() < l,
                    };
                    if lost {
                        continue;
                    }
                    let noise = if self.p.position_noise_m > 0.0 {
                        self.p.position_noise_m * DVec2::new(self.normal(), self.normal())
                    } else {
                        DVec2::ZERO
                    };
                    let heard = Heard {
                        pos: positions[j] + noise,
                        vel: vels[j],
                        sent: t,
                        claim: claims.get(j).copied().flatten(),
                    };
                    let due = step + self.delay;
                    self.flight.push_back(Flight {
                        due,
                        to,
                        from,
                        heard,
                    });
                }
            }
        }
        // One latency for all: the queue is in order of arrival.
        while let Some(f) = self.flight.front().copied().filter(|f| f.due <= step) {
            self.flight.pop_front();
            let k = f.to * self.cap + f.from;
            self.totals.received += 1;
            // A link is lost only after it was up: a first contact is no regain.
            let before = self.heard[k].replace(f.heard).is_some();
            if !self.up[k] {
                self.up[k] = true;
                if before {
                    self.totals.regained += 1;
                    changes.push(LinkChange {
                        to: f.to,
                        from: f.from,
                        lost: false,
                    });
                }
            }
        }
        for &to in ids {
            for &from in ids {
                let k = to * self.cap + from;
                if to == from || !self.up[k] {
                    continue;
                }
                let stale = self.heard[k].is_none_or(|h| t - h.sent > self.timeout + 1e-9);
                if stale {
                    self.up[k] = false;
                    self.totals.lost += 1;
                    changes.push(LinkChange {
                        to,
                        from,
                        lost: true,
                    });
                }
            }
        }
        true
    }

    /// What `to` believes of `from` at time `t`: the last message
    /// dead-reckoned, if the link is up.
    pub fn estimate(&self, to: usize, from: usize, t: f64) -> Option<DVec2> {
        let k = self.index(to, from)?;
        self.up[k].then(|| self.heard[k].map(|h| h.at(t))).flatten()
    }

    /// The cell `from` last told `to` it targets, if the link is up.
    pub fn claim(&self, to: usize, from: usize) -> Option<usize> {
        let k = self.index(to, from)?;
        self.up[k]
            .then(|| self.heard[k].and_then(|h| h.claim))
            .flatten()
    }

    /// The age at `t` of the last message `to` holds from `from`, s (none if
    /// it never heard one or the link is lost).
    pub fn message_age(&self, to: usize, from: usize, t: f64) -> Option<f64> {
        let k = self.index(to, from)?;
        self.up[k]
            .then(|| self.heard[k].map(|h| t - h.sent))
            .flatten()
    }

    fn index(&self, to: usize, from: usize) -> Option<usize> {
        (to < self.cap && from < self.cap && to != from).then_some(to * self.cap + from)
    }

    /// Each slot's belief of each other's position at `t` as an offset from
    /// its true position (`out[i·n + j]`, NaN where `i` knows nothing of `j`,
    /// and on the diagonal), for the UAVs `ids` at `positions`; with `tally`,
    /// the errors go into the totals (once a step).
    pub fn offsets(
        &mut self,
        t: f64,
        ids: &[usize],
        positions: &[DVec2],
        out: &mut Vec<DVec2>,
        tally: bool,
    ) {
        let n = ids.len();
        out.clear();
        out.resize(n * n, DVec2::NAN);
        for (i, &to) in ids.iter().enumerate() {
            for (j, &from) in ids.iter().enumerate() {
                let Some(est) = self.estimate(to, from, t) else {
                    continue;
                };
                let off = est - positions[j];
                if tally {
                    let e = off.length();
                    self.totals.error_sum += e;
                    self.totals.error_count += 1;
                    self.totals.error_max = self.totals.error_max.max(e);
                }
                out[i * n + j] = off;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exchange(l: &mut Links, step: u64, p: &[DVec2]) -> Vec<LinkChange> {
        let ids: Vec<usize> = (0..p.len()).collect();
        let v = vec![DVec2::new(10.0, 0.0); p.len()];
        let mut c = Vec::new();
        l.exchange(step, &ids, p, &v, &[Some(7), None], &mut c);
        c
    }

    #[test]
    fn a_perfect_link_knows_the_exact_positions() {
        let mut l = Links::new(&CommsParams::default(), 0.1, 1);
        let p = [DVec2::new(1.0, 2.0), DVec2::new(300.0, -4.0)];
        assert!(exchange(&mut l, 0, &p).is_empty());
        let mut out = Vec::new();
        l.offsets(0.0, &[0, 1], &p, &mut out, true);
        assert!(out[0].is_nan() && out[3].is_nan());
        assert_eq!((out[1], out[2]), (DVec2::ZERO, DVec2::ZERO));
        assert_eq!((l.claim(1, 0), l.claim(0, 1)), (Some(7), None));
    }

    #[test]
    fn latency_dead_reckons_and_range_and_loss_cut() {
        let p = CommsParams {
            latency_s: 0.25,
            ..CommsParams::default()
        };
        assert_eq!(p.delay_steps(0.1), 3);
        let mut l = Links::new(&p, 0.1, 1);
        let a = [DVec2::ZERO, DVec2::new(50.0, 0.0)];
        exchange(&mut l, 0, &a);
        assert_eq!(l.estimate(0, 1, 0.0), None);
        for s in 1..=3 {
            exchange(&mut l, s, &a);
        }
        let e = l.estimate(0, 1, 0.5).unwrap();
        assert!((e - DVec2::new(55.0, 0.0)).length() < 1e-12, "{e}");
        assert!((l.message_age(0, 1, 0.3).unwrap() - 0.3).abs() < 1e-12);
        let mut far = Links::new(
            &CommsParams {
                range_m: Some(40.0),
                ..CommsParams::default()
            },
            0.1,
            1,
        );
        exchange(&mut far, 0, &a);
        assert_eq!(far.estimate(0, 1, 0.0), None);
        let mut deaf = Links::new(
            &CommsParams {
                loss: 1.0,
                ..CommsParams::default()
            },
            0.1,
            1,
        );
        exchange(&mut deaf, 0, &a);
        assert_eq!(
            (deaf.estimate(1, 0, 0.0), deaf.totals().received),
            (None, 0)
        );
        assert_eq!(deaf.totals().sent, 2);
    }

    #[test]
    fn a_silent_link_is_lost_after_its_timeout_and_regained() {
        let p = CommsParams {
            range_m: Some(100.0),
            timeout_s: Some(0.3),
            ..CommsParams::default()
        };
        assert!((p.timeout(0.1) - 0.3).abs() < 1e-12);
        // Unset: three intervals and the latency, at least 1 s of silence.
        let slow = CommsParams {
            rate_hz: Some(0.5),
            latency_s: 0.2,
            ..CommsParams::default()
        };
        assert!((slow.timeout(0.1) - 6.2).abs() < 1e-9);
        assert!((CommsParams::default().timeout(0.1) - 1.0).abs() < 1e-12);
        let mut l = Links::new(&p, 0.1, 1);
        let near = [DVec2::ZERO, DVec2::new(50.0, 0.0)];
        let far = [DVec2::ZERO, DVec2::new(500.0, 0.0)];
        exchange(&mut l, 0, &near);
        let mut changes = Vec::new();
        for s in 1..=5 {
            changes.extend(exchange(&mut l, s, &far));
        }
        assert_eq!(changes.len(), 2, "{changes:?}");
        assert!(changes.iter().all(|c| c.lost));
        assert_eq!(l.estimate(0, 1, 0.5), None);
        let back = exchange(&mut l, 6, &near);
        assert_eq!(back.len(), 2);
        assert!(back.iter().all(|c| !c.lost));
        assert_eq!(l.totals().lost, 2);
    }

    #[test]
    fn bad_links_are_refused() {
        let bad = [
            CommsParams {
                loss: 1.5,
                ..CommsParams::default()
            },
            CommsParams {
                latency_s: -1.0,
                ..CommsParams::default()
            },
            CommsParams {
                latency_s: 1e9,
                ..CommsParams::default()
            },
            CommsParams {
                rate_hz: Some(0.0),
                ..CommsParams::default()
            },
            CommsParams {
                range_m: Some(f64::NAN),
                ..CommsParams::default()
            },
        ];
        for b in bad {
            assert!(b.validate().is_err(), "{b:?}");
        }
    }
}
