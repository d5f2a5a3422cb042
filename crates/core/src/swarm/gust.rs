//! Discrete gusts (docs/MODEL.md §9e): the "1 − cosine" gust of
//! MIL-F-8785C §3.7.4 and of FAR/CS 25.341, flown through by each UAV at
//! random times (its own seeded stream), on top of the steady wind and the
//! Dryden turbulence. Like the turbulence, guidance does not know them.

use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The gusts a scenario flies in (`[wind]`'s `gust_*` keys).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GustParams {
    /// The peak speed V_m, m/s (0: no gusts).
    pub peak_mps: f64,
    /// The gust length d_m, m: the gust rises to its peak over d_m of air
    /// flown and falls back over the next d_m.
    pub length_m: f64,
    /// The mean time between the starts of two gusts met by one UAV, s
    /// (the starts are a Poisson process).
    pub every_s: f64,
}

/// One UAV's discrete gusts: when the next starts, and the one under way.
#[derive(Debug, Clone)]
pub struct Gust {
    rng: ChaCha8Rng,
    p: GustParams,
    /// How long a gust lasts, s: 2 d_m at the airspeed it is flown through.
    span: f64,
    /// The start of the next gust, s.
    next: f64,
    /// The one under way: its start and its direction over the ground.
    now: Option<(f64, DVec2)>,
}

impl Gust {
    /// The gusts of `p` for the UAV `id` of a run seeded `seed`, flown
    /// through at airspeed `v` (the cruise speed: a frozen field, as the
    /// standard takes it).
    pub fn new(p: &GustParams, seed: u64, id: usize, v: f64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x0c05_1e55_9a57_0000);
        rng.set_stream(id as u64 + 1);
        let mut g = Self {
            rng,
            p: *p,
            span: 2.0 * p.length_m / v.max(1e-3),
            next: 0.0,
            now: None,
        };
        g.next = g.wait();
        g
    }

    /// An exponential wait of mean `every_s`.
    fn wait(&mut self) -> f64 {
        let u: f64 = 1.0 - self.rng.random::<f64>();
        -u.ln() * self.p.every_s
    }

    /// How long a gust lasts, s.
    pub fn span(&self) -> f64 {
        self.span
    }

    /// The gust at time `t` (called at each step, in order), m/s over the
    /// ground: `V_m / 2 · (1 − cos(2π (t − t₀) / T))` along its direction
    /// for `t₀ ≤ t ≤ t₀ + T`, else zero.
    pub fn at(&mut self, t: f64) -> DVec2 {
        if let Some((t0, _)) = self.now
            && t > t0 + self.span
        {
            self.now = None;
            self.next = t0 + self.span + self.wait();
        }
        if self.now.is_none() && t >= self.next {
            let a = std::f64::consts::TAU * self.rng.random::<f64>();
            self.now = Some((t, DVec2::from_angle(a)));
        }
        match self.now {
            Some((t0, dir)) => {
                let phase = std::f64::consts::TAU * (t - t0) / self.span;
                dir * (0.5 * self.p.peak_mps * (1.0 - phase.cos()))
            }
            None => DVec2::ZERO,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const P: GustParams = GustParams {
        peak_mps: 3.5,
        length_m: 120.0,
        every_s: 60.0,
    };

    #[test]
    fn a_gust_rises_to_its_peak_and_carries_a_uav_its_closed_form_distance() {
        let mut g = Gust::new(&P, 7, 2, 15.0);
        assert!((g.span() - 16.0).abs() < 1e-12);
        let h = 0.01;
        let (mut t, mut carried, mut peak) = (0.0, DVec2::ZERO, 0.0f64);
        // Up to the end of the first gust.
        let mut started = None;
        while started.is_none_or(|t0: f64| t <= t0 + g.span()) {
            let v = g.at(t);
            if started.is_none() && v != DVec2::ZERO {
                started = Some(t - h);
            }
            if started.is_some() {
                carried += v * h;
                peak = peak.max(v.length());
            }
            t += h;
        }
        // ∫ V_m/2 (1 − cos) over T is V_m T / 2 = V_m d_m / V.
        assert!(
            (carried.length() - 3.5 * 120.0 / 15.0).abs() < 0.01,
            "{carried}"
        );
        assert!((peak - 3.5).abs() < 1e-3, "{peak}");
    }

    #[test]
    fn gusts_come_about_every_mean_interval_and_repeat_with_the_seed() {
        let count = |seed, id| {
            let mut g = Gust::new(&P, seed, id, 15.0);
            let mut n = 0;
            let mut was = false;
            for k in 0..360_000 {
                let on = g.at(k as f64 * 0.1) != DVec2::ZERO;
                n += usize::from(on && !was);
                was = on;
            }
            n
        };
        // 36,000 s: about 36,000 / (60 + 16) = 474 gusts.
        let n = count(1, 0);
        assert!((420..530).contains(&n), "{n}");
        assert_eq!(n, count(1, 0));
        assert_ne!(n, count(1, 1));
    }
}
