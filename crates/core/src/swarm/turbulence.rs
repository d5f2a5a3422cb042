//! Dryden turbulence (docs/MODEL.md §9e, *beyond* the article): the
//! spectra and low-altitude intensities of MIL-F-8785C, generated per UAV
//! along its flight path by shaping filters driven by seeded white noise.
//!
//! Longitudinal and lateral gusts (the two a UAV in a horizontal plane
//! feels), one-sided per rad/s of time at airspeed V:
//!
//! ```text
//! Φ_u(ω) = σ_u² (2 L_u / (π V)) / (1 + (L_u ω / V)²)
//! Φ_v(ω) = σ_v² (L_v / (π V)) (1 + 3 (L_v ω / V)²) / (1 + (L_v ω / V)²)²
//! ```
//!
//! the outputs of `H_u = σ_u √(2 L_u / V) / (1 + T_u s)` and
//! `H_v = σ_v √(L_v / V) (1 + √3 T_v s) / (1 + T_v s)²` (T = L / V) on white
//! noise of unit intensity. The first is an Ornstein–Uhlenbeck process,
//! stepped exactly; the second is `√3 z₁ + (1 − √3) z₂` for `z₁` an
//! Ornstein–Uhlenbeck process of variance σ²/2 and `z₂` its first-order lag,
//! stepped as the exact response to `z₁` taken linear over a step (h ≪ T).

use crate::rules::{Invalid, positive};
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// MIL-F-8785C's low-altitude turbulence severities, by the wind at 20 ft.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Severity {
    /// No turbulence.
    #[default]
    None,
    /// W20 = 15 knots.
    Light,
    /// W20 = 30 knots.
    Moderate,
    /// W20 = 45 knots.
    Severe,
}

impl Severity {
    /// Its name, as scenario files spell it.
    pub fn name(self) -> &'static str {
        match self {
            Severity::None => "none",
            Severity::Light => "light",
            Severity::Moderate => "moderate",
            Severity::Severe => "severe",
        }
    }

    /// The wind at 20 ft of the severity, m/s (MIL-F-8785C, Figure 11).
    pub fn w20_mps(self) -> f64 {
        const KNOT: f64 = 0.514_444;
        match self {
            Severity::None => 0.0,
            Severity::Light => 15.0 * KNOT,
            Severity::Moderate => 30.0 * KNOT,
            Severity::Severe => 45.0 * KNOT,
        }
    }
}

/// The turbulence a scenario flies in: its severity, at a height.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TurbulenceParams {
    /// `none`, `light`, `moderate` or `severe`.
    pub severity: Severity,
    /// The height the swarm flies at (2D), m: it sets the scales and the
    /// horizontal intensities (MIL-F-8785C's low-altitude model, below 1,000 ft).
    pub height_m: f64,
}

impl Default for TurbulenceParams {
    fn default() -> Self {
        Self {
            severity: Severity::None,
            height_m: 60.0,
        }
    }
}

const FT: f64 = 0.3048;

impl TurbulenceParams {
    /// Checks the section's values.
    pub fn validate(&self) -> Result<Self, Invalid> {
        positive("height_m", self.height_m)?;
        if self.height_m > 1000.0 * FT {
            return Err(Invalid::new(
                "height_m",
                format!(
                    "{} m is above MIL-F-8785C's low-altitude model (1,000 ft, 304.8 m)",
                    self.height_m
                ),
            ));
        }
        Ok(*self)
    }

    /// The horizontal gusts' intensity σ_u = σ_v, m/s: `0.1 W20 / (0.177 +
    /// 0.000823 h)^0.4`, h in ft.
    pub fn sigma(&self) -> f64 {
        let h = (self.height_m / FT).max(10.0);
        0.1 * self.severity.w20_mps() / (0.177 + 0.000823 * h).powf(0.4)
    }

    /// The horizontal scale L_u = L_v, m: `h / (0.177 + 0.000823 h)^1.2`, h in ft.
    pub fn scale_m(&self) -> f64 {
        let h = (self.height_m / FT).max(10.0);
        h / (0.177 + 0.000823 * h).powf(1.2) * FT
    }
}

/// One UAV's gust generator: its own seeded noise and the filters' states,
/// stepped by `h` at the airspeed `V` it was made for (the frozen field of
/// MIL-F-8785C is flown through at a constant V: the cruise speed).
#[derive(Debug, Clone)]
pub struct Gusts {
    rng: ChaCha8Rng,
    /// A second normal deviate left by the last Box–Muller draw.
    spare: Option<f64>,
    /// The filters' constants over one step: the decay, the noise scales of
    /// u and z₁, and z₂'s weights of z₁ before and after the step.
    decay: f64,
    q_u: f64,
    q_z: f64,
    before: f64,
    after: f64,
    /// The longitudinal process, and the lateral's two states.
    u: f64,
    z1: f64,
    z2: f64,
}

impl Gusts {
    /// The generator of `p` for the UAV `id` of a run seeded `seed`, stepped
    /// by `h` s at airspeed `v`: the same seed and id give the same gusts,
    /// on any thread.
    pub fn new(p: &TurbulenceParams, seed: u64, id: usize, v: f64, h: f64) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x9e37_79b9_7f4a_7c15);
        rng.set_stream(id as u64 + 1);
        let sigma = p.sigma();
        let t = p.scale_m() / v.max(1e-3);
        let a = (-h / t).exp();
        let q = sigma * (1.0 - a * a).sqrt();
        // z₂: the exact response of 1/(1 + T s) to z₁ taken linear over the step.
        let b = 1.0 - a;
        let c = 1.0 - t / h * b;
        let mut g = Self {
            rng,
            spare: None,
            decay: a,
            q_u: q,
            q_z: q * std::f64::consts::FRAC_1_SQRT_2,
            before: b - c,
            after: c,
            u: 0.0,
            z1: 0.0,
            z2: 0.0,
        };
        // Start in (or, for z₂, near) the stationary state, not at rest.
        g.u = sigma * g.normal();
        g.z1 = sigma * std::f64::consts::FRAC_1_SQRT_2 * g.normal();
        g.z2 = g.z1;
        g
    }

    /// A standard normal deviate (Box–Muller, both of each pair used).
    fn normal(&mut self) -> f64 {
        if let Some(x) = self.spare.take() {
            return x;
        }
        let a: f64 = 1.0 - self.rng.random::<f64>();
        let b: f64 = self.rng.random::<f64>();
        let r = (-2.0 * a.ln()).sqrt();
        let (s, c) = (std::f64::consts::TAU * b).sin_cos();
        self.spare = Some(r * s);
        r * c
    }

    /// Advances one step; the gust now as (longitudinal, lateral), m/s.
    pub fn step(&mut self) -> (f64, f64) {
        let a = self.decay;
        // u (variance σ²) and z₁ (σ²/2): Ornstein–Uhlenbeck, stepped exactly.
        self.u = a * self.u + self.q_u * self.normal();
        let z1_old = self.z1;
        self.z1 = a * self.z1 + self.q_z * self.normal();
        self.z2 = a * self.z2 + self.before * z1_old + self.after * self.z1;
        const SQRT3: f64 = 1.732_050_807_568_877_2;
        (self.u, SQRT3 * self.z1 + (1.0 - SQRT3) * self.z2)
    }

    /// The gust over the ground for a UAV heading `theta` after one step, m/s.
    pub fn vector(&mut self, theta: f64) -> DVec2 {
        let (u, w) = self.step();
        let (s, c) = theta.sin_cos();
        DVec2::new(u * c - w * s, u * s + w * c)
    }
}

#[cfg(test)]
mod tests;
