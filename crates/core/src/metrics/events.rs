//! The debugging monitor: near misses, stuck UAVs (and their escape) and
//! oscillating bank commands, for the event log and the metrics JSON.
//!
//! - **Near miss**: two UAVs closer than `near_miss` (default R_safe / 4);
//!   one event per entry into that state. (Found by the safety monitor's pair loop.)
//! - **Stuck**: net progress below `stuck_progress` over the last
//!   `stuck_window` seconds (a potential-field local minimum, or circling)
//!   while farther than `stuck_arrived` from its goal (a UAV circling at its
//!   goal, waiting for the next switch, has arrived, not stuck); **escape**
//!   when a stuck UAV makes twice that progress over the window. Positions
//!   are sampled once per second.
//! - **Oscillation**: the bank command (first RK4 stage) changes side at least
//!   `oscillation_flips` times within `oscillation_window` seconds; commands
//!   below `oscillation_min_bank · tan γ_max` do not count as a side, and a
//!   flip counts only from a side held `oscillation_min_hold` seconds. One
//!   event per episode; it re-arms when the flips in the window fall below half.
//!
//! A goal switch [resets](DebugMonitor::reset) the windows: the turn-around
//! it causes is the scheme working, not a UAV in trouble.

use super::event_kind::EventKind;
use glam::DVec2;
use std::collections::VecDeque;

/// `[events]`: thresholds of the debugging events (see the module docs), as
/// the scenario file writes them. `Default` is docs/MODEL.md's.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EventParams {
    /// A near miss: separation below this, m (default: the file's R_safe / 4,
    /// which a checked scenario fills in; see [`near_miss`](Self::near_miss)).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub near_miss_m: Option<f64>,
    /// Stuck: less net progress than `stuck_progress_m` over this window, s.
    pub stuck_window_s: f64,
    /// See `stuck_window_s`, m.
    pub stuck_progress_m: f64,
    /// Within this distance of its goal (of the goal's side, for the schemes
    /// whose goal lies on one) a UAV has arrived and is never stuck, m.
    pub stuck_arrived_m: f64,
    /// Oscillation: at least `oscillation_flips` sign flips of the bank
    /// command within this window, s.
    pub oscillation_window_s: f64,
    /// See `oscillation_window_s`.
    pub oscillation_flips: u32,
    /// Bank commands below this fraction of tan γ_max do not count as a side
    /// (noise around 0).
    pub oscillation_min_bank_fraction: f64,
    /// A flip counts only from a side held at least this long, s: the field
    /// behind a UAV flips its bank every step (docs/MODEL.md §2's rule), weaving
    /// holds each side for seconds.
    pub oscillation_min_hold_s: f64,
}

impl Default for EventParams {
    fn default() -> Self {
        Self {
            near_miss_m: None,
            stuck_window_s: 120.0,
            stuck_progress_m: 150.0,
            stuck_arrived_m: 400.0,
            oscillation_window_s: 30.0,
            oscillation_flips: 6,
            oscillation_min_bank_fraction: 0.5,
            oscillation_min_hold_s: 1.5,
        }
    }
}

impl EventParams {
    /// The near-miss separation, m: `near_miss_m`, or R_safe / 4 of the
    /// default fields when unset (a checked scenario sets it from its file).
    pub fn near_miss(&self) -> f64 {
        self.near_miss_m
            .unwrap_or(crate::swarm::fields::FieldParams::default().safe_radius_m / 4.0)
    }
}

#[derive(Debug, Clone, Default)]
struct UavTrack {
    samples: VecDeque<(f64, DVec2)>,
    stuck_since: Option<f64>,
    side: i8,
    /// When the bank command came to `side`.
    side_since: f64,
    flips: VecDeque<f64>,
    oscillating: bool,
}

/// Watches every UAV for stuck and oscillation episodes.
#[derive(Debug, Clone)]
pub struct DebugMonitor {
    p: EventParams,
    tracks: Vec<UavTrack>,
    next_sample: f64,
}

/// Seconds between the position samples of the stuck detector.
const SAMPLE_EVERY: f64 = 1.0;

impl DebugMonitor {
    /// A monitor of `n` UAVs.
    pub fn new(n: usize, p: EventParams) -> Self {
        Self {
            p,
            tracks: vec![UavTrack::default(); n],
            next_sample: 0.0,
        }
    }

    /// Forgets UAV `slot` (lost).
    pub fn remove_slot(&mut self, slot: usize) {
        self.tracks.remove(slot);
    }

    /// Adds a UAV (joined) as the last slot.
    pub fn add_slot(&mut self) {
        self.tracks.push(UavTrack::default());
    }

    /// Forgets the windows (a goal switch): stuck and oscillation are judged
    /// afresh from now on; a UAV already stuck stays so until it escapes.
    pub fn reset(&mut self) {
        for tr in &mut self.tracks {
            tr.samples.clear();
            tr.flips.clear();
            tr.side = 0;
            tr.oscillating = false;
        }
    }

    /// Feeds the state after a step at time `t`: positions, each UAV's bank
    /// command as a fraction of the largest (`tan γ / tan γ_max`, signed) and
    /// its distance to its goal.
    pub fn observe(
        &mut self,
        t: f64,
        positions: &[DVec2],
        bank: &[f64],
        to_goal: &[f64],
        out: &mut Vec<EventKind>,
    ) {
        let p = self.p;
        for (i, (tr, &b)) in self.tracks.iter_mut().zip(bank).enumerate() {
            let side = if b > p.oscillation_min_bank_fraction {
                1
            } else if b < -p.oscillation_min_bank_fraction {
                -1
            } else {
                0
            };
            if side != 0 && side != tr.side {
                // A flip from a side held long enough: weaving, not the
                // step-to-step chatter of the field-behind rule.
                if tr.side != 0 && t - tr.side_since >= p.oscillation_min_hold_s {
                    tr.flips.push_back(t);
                }
                tr.side = side;
                tr.side_since = t;
            }
            while tr
                .flips
                .front()
                .is_some_and(|&f| t - f > p.oscillation_window_s)
            {
                tr.flips.pop_front();
            }
            let n = tr.flips.len();
            if !tr.oscillating && n >= p.oscillation_flips as usize {
                tr.oscillating = true;
                out.push(EventKind::Oscillation { uav: i, flips: n });
            } else if tr.oscillating && 2 * n < p.oscillation_flips as usize {
                tr.oscillating = false;
            }
        }
        if t + 1e-9 < self.next_sample {
            return;
        }
        self.next_sample = t + SAMPLE_EVERY;
        for (i, (tr, &pos)) in self.tracks.iter_mut().zip(positions).enumerate() {
            tr.samples.push_back((t, pos));
            while tr.samples.len() > 1
                && tr
                    .samples
                    .front()
                    .is_some_and(|&(t0, _)| t - t0 > p.stuck_window_s + 1e-9)
            {
                tr.samples.pop_front();
            }
            let Some(&(t0, p0)) = tr.samples.front() else {
                continue;
            };
            if t - t0 + 1e-9 < p.stuck_window_s {
                continue; // the window is not full yet
            }
            let progress = pos.distance(p0);
            let arrived = to_goal.get(i).is_some_and(|&d| d <= p.stuck_arrived_m);
            match tr.stuck_since {
                None if progress < p.stuck_progress_m && !arrived => {
                    tr.stuck_since = Some(t);
                    out.push(EventKind::Stuck { uav: i, progress });
                }
                // Twice the progress to escape: a UAV circling near the
                // threshold is not stuck and free in turns.
                Some(since) if progress >= 2.0 * p.stuck_progress_m => {
                    tr.stuck_since = None;
                    out.push(EventKind::Escape {
                        uav: i,
                        after: t - since,
                    });
                }
                _ => {}
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn params() -> EventParams {
        EventParams::default()
    }

    #[test]
    fn circling_is_stuck_and_flying_off_is_an_escape() {
        let mut m = DebugMonitor::new(1, params());
        let mut out = Vec::new();
        let mut t: f64 = 0.0;
        // 200 s on a 30 m circle, then 200 s straight at 10 m/s.
        while t < 400.0 {
            let pos = if t < 200.0 {
                DVec2::new(30.0 * (t / 3.0).cos(), 30.0 * (t / 3.0).sin())
            } else {
                DVec2::new(30.0 + 10.0 * (t - 200.0), 0.0)
            };
            m.observe(t, &[pos], &[0.5], &[1e4], &mut out);
            t += 0.1;
        }
        assert!(matches!(out[0], EventKind::Stuck { uav: 0, .. }), "{out:?}");
        assert!(
            matches!(out[1], EventKind::Escape { uav: 0, .. }),
            "{out:?}"
        );
        assert_eq!(out.len(), 2);
    }

    #[test]
    fn circling_at_the_goal_is_arrived_and_a_switch_restarts_the_window() {
        let circle = |t: f64| DVec2::new(30.0 * (t / 3.0).cos(), 30.0 * (t / 3.0).sin());
        // Circling 300 s within 100 m of its goal: never stuck.
        let mut m = DebugMonitor::new(1, params());
        let mut out = Vec::new();
        for k in 0..3000 {
            let t = k as f64 * 0.1;
            m.observe(t, &[circle(t)], &[0.5], &[100.0], &mut out);
        }
        assert!(out.is_empty(), "{out:?}");
        // Far from the goal, but with a goal switch every 100 s (shorter than
        // the window): the window never fills, so never stuck either.
        let mut m = DebugMonitor::new(1, params());
        for k in 0..3000 {
            let t = k as f64 * 0.1;
            if k % 1000 == 0 {
                m.reset();
            }
            m.observe(t, &[circle(t)], &[0.5], &[1e4], &mut out);
        }
        assert!(out.is_empty(), "{out:?}");
    }

    #[test]
    fn straight_flight_is_never_stuck() {
        let mut m = DebugMonitor::new(1, params());
        let mut out = Vec::new();
        for k in 0..3000 {
            let t = k as f64 * 0.1;
            m.observe(t, &[DVec2::new(10.0 * t, 0.0)], &[0.0], &[1e4], &mut out);
        }
        assert!(out.is_empty());
    }

    #[test]
    fn weaving_bank_is_one_oscillation_episode() {
        let mut m = DebugMonitor::new(1, params());
        let mut out = Vec::new();
        for k in 0..600 {
            let t = k as f64 * 0.1;
            // Flip side every 2 s for 20 s, then hold a steady turn for 40 s.
            let bank = if t < 20.0 {
                if (t / 2.0) as i64 % 2 == 0 { 0.8 } else { -0.8 }
            } else {
                0.5
            };
            m.observe(t, &[DVec2::new(10.0 * t, 0.0)], &[bank], &[1e4], &mut out);
        }
        let osc: Vec<_> = out
            .iter()
            .filter(|e| matches!(e, EventKind::Oscillation { .. }))
            .collect();
        assert_eq!(osc.len(), 1, "{out:?}");
        // Small commands around zero are not flips.
        let mut m = DebugMonitor::new(1, params());
        let mut out = Vec::new();
        for k in 0..600 {
            let bank = if k % 20 < 10 { 0.1 } else { -0.1 };
            m.observe(
                k as f64 * 0.1,
                &[DVec2::new(k as f64, 0.0)],
                &[bank],
                &[1e4],
                &mut out,
            );
        }
        assert!(out.is_empty());
    }
}
