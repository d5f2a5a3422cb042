//! Steady wind (docs/MODEL.md §9e, *beyond* the article): the `[wind]`
//! section, the wind vector, and the wind triangle that turns the ground
//! track the fields ask for into the heading a UAV flies through the air.

use crate::rules::{Invalid, finite, in_closed, non_negative, positive};
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// `[wind]`: a steady wind, its speed and the direction it blows from, as
/// ArduPilot's simulator sets them (`SIM_WIND_SPD`, `SIM_WIND_DIR`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WindParams {
    /// The wind's speed, m/s.
    pub speed_mps: f64,
    /// The direction it blows from, degrees clockwise from north (+y): 270
    /// is a west wind, blowing toward +x.
    pub from_deg: f64,
    /// The UAVs' estimate of the wind is `(1 + estimate_error) ·` the wind
    /// (0: perfect; −1: no estimate, the fields' track flown as a heading).
    pub estimate_error: f64,
    /// Dryden turbulence on top (MIL-F-8785C): `none`, `light`, `moderate`,
    /// `severe`; each UAV its own seeded gusts, unknown to its guidance.
    pub turbulence: crate::swarm::turbulence::Severity,
    /// The height the turbulence's scales and intensities are taken at, m.
    pub turbulence_height_m: f64,
    /// Discrete "1 − cosine" gusts (MIL-F-8785C §3.7.4): their peak V_m,
    /// m/s (0: none).
    pub gust_mps: f64,
    /// Their length d_m, m (up over d_m of air flown, down over the next).
    pub gust_length_m: f64,
    /// The mean time between two gusts met by one UAV, s.
    pub gust_every_s: f64,
    /// How the wind grows with the height above the ground, in 3D:
    /// `none` (the same at every height), `power` or `log`.
    pub shear: Shear,
    /// The power law's exponent α (1/7: neutral air over open ground).
    pub shear_exponent: f64,
    /// The log law's roughness length z₀, m (0.03: open flat terrain).
    pub roughness_m: f64,
    /// The height `speed_mps` is measured at, m above the ground (10: the
    /// meteorological standard's anemometer height).
    pub reference_height_m: f64,
}

/// The wind's growth with height (docs/MODEL.md §9e).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Shear {
    /// The same wind at every height.
    #[default]
    None,
    /// `w(z) = w_ref (z / z_ref)^α`.
    Power,
    /// `w(z) = w_ref ln(z / z₀) / ln(z_ref / z₀)` (0 at and below z₀).
    Log,
}

impl Default for WindParams {
    fn default() -> Self {
        Self {
            speed_mps: 0.0,
            from_deg: 270.0,
            estimate_error: 0.0,
            turbulence: crate::swarm::turbulence::Severity::None,
            turbulence_height_m: 60.0,
            // The gust length of Simulink's Discrete Wind Gust Model
            // (MIL-F-8785C) along x; gusts are off unless `gust_mps` is set.
            gust_mps: 0.0,
            gust_length_m: 120.0,
            gust_every_s: 60.0,
            shear: Shear::None,
            shear_exponent: 1.0 / 7.0,
            roughness_m: 0.03,
            reference_height_m: 10.0,
        }
    }
}

impl WindParams {
    /// Checks the section; `v_c` is the cruise airspeed: a wind at least
    /// that fast would leave a UAV at cruise no heading that holds every
    /// track. (Slower, where the speed hold slows it, a crosswind above the
    /// airspeed is met heading into it: [`steer`].)
    pub fn validate(&self, v_c: f64) -> Result<Self, Invalid> {
        non_negative("speed_mps", self.speed_mps)?;
        finite("from_deg", self.from_deg)?;
        finite("estimate_error", self.estimate_error)?;
        if self.speed_mps >= v_c {
            return Err(Invalid::new(
                "speed_mps",
                format!(
                    "a wind of {} m/s is at least the cruise airspeed ({v_c:.2} m/s): \
                     a UAV could not hold every ground track",
                    self.speed_mps
                ),
            ));
        }
        if !(-1.0..=1.0).contains(&self.estimate_error) {
            return Err(Invalid::new(
                "estimate_error",
                format!("must be from −1 to 1, got {}", self.estimate_error),
            ));
        }
        self.gusts()
            .validate()
            .map_err(|e| Invalid::new("turbulence_height_m", e.why))?;
        non_negative("gust_mps", self.gust_mps)?;
        positive("gust_length_m", self.gust_length_m)?;
        positive("gust_every_s", self.gust_every_s)?;
        in_closed("shear_exponent", self.shear_exponent, 0.0, 1.0)?;
        positive("roughness_m", self.roughness_m)?;
        positive("reference_height_m", self.reference_height_m)?;
        if self.reference_height_m <= self.roughness_m {
            return Err(Invalid::new(
                "reference_height_m",
                format!(
                    "{} m is not above the roughness length ({} m)",
                    self.reference_height_m, self.roughness_m
                ),
            ));
        }
        Ok(*self)
    }

    /// The wind at `agl` m above the ground over the wind at the reference
    /// height: 1 without shear.
    pub fn factor(&self, agl: f64) -> f64 {
        let z = agl.max(0.0);
        match self.shear {
            Shear::None => 1.0,
            Shear::Power => (z / self.reference_height_m).powf(self.shear_exponent),
            Shear::Log => {
                if z <= self.roughness_m {
                    0.0
                } else {
                    (z / self.roughness_m).ln() / (self.reference_height_m / self.roughness_m).ln()
                }
            }
        }
    }

    /// Its discrete gusts, if it has any.
    pub fn discrete(&self) -> Option<crate::swarm::gust::GustParams> {
        (self.gust_mps > 0.0).then_some(crate::swarm::gust::GustParams {
            peak_mps: self.gust_mps,
            length_m: self.gust_length_m,
            every_s: self.gust_every_s,
        })
    }

    /// The turbulence it carries.
    pub fn gusts(&self) -> crate::swarm::turbulence::TurbulenceParams {
        crate::swarm::turbulence::TurbulenceParams {
            severity: self.turbulence,
            height_m: self.turbulence_height_m,
        }
    }

    /// The wind's velocity over the ground, m/s (x east, y north).
    pub fn vector(&self) -> DVec2 {
        let from = self.from_deg.to_radians();
        // Blowing from `from` (clockwise from north) toward the opposite side.
        -self.speed_mps * DVec2::new(from.sin(), from.cos())
    }

    /// What the UAVs estimate it to be, m/s.
    pub fn estimate(&self) -> DVec2 {
        (1.0 + self.estimate_error) * self.vector()
    }
}

/// The field `f` turned by the wind triangle: the same magnitude, pointing
/// along the heading whose air velocity (airspeed `v`) plus the estimated
/// wind `w` lies along `f`, the ground track the fields ask for. A
/// crosswind above `v` (a UAV slowed below a checked wind's speed) is met
/// with the heading square into it.
#[inline]
pub fn steer(f: DVec2, v: f64, w: DVec2) -> DVec2 {
    let m = f.length();
    if m == 0.0 || v <= 0.0 {
        return f;
    }
    let u = f / m;
    // The crosswind across the track, cancelled by flying into it:
    // v sin(ψ − χ) = −w·n, n the track's left normal; the turn from the
    // track to the heading has that sine and a cosine ≥ 0 (|ψ − χ| ≤ 90°),
    // so no angle is taken.
    let cross = w.dot(u.perp());
    let s = (-cross / v).clamp(-1.0, 1.0);
    let c = (1.0 - s * s).sqrt();
    m * DVec2::new(u.x * c - u.y * s, u.x * s + u.y * c)
}

/// [`steer`] for slot `k`, whose estimate of the wind is `w` grown by its
/// shear factor `shear[k]` (docs/MODEL.md §9e; `shear` empty: `w` itself).
#[inline]
pub fn steer_at(f: DVec2, v: f64, w: DVec2, shear: &[f64], k: usize) -> DVec2 {
    steer(f, v, shear.get(k).map_or(w, |&s| s * w))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shear_laws_grow_the_wind_with_height() {
        let w = |shear| WindParams {
            speed_mps: 5.0,
            shear,
            ..WindParams::default()
        };
        assert_eq!(w(Shear::None).factor(80.0), 1.0);
        let p = w(Shear::Power);
        assert!((p.factor(10.0) - 1.0).abs() < 1e-15);
        assert!((p.factor(80.0) - 8f64.powf(1.0 / 7.0)).abs() < 1e-12);
        assert_eq!(p.factor(-5.0), 0.0);
        let l = w(Shear::Log);
        assert!((l.factor(10.0) - 1.0).abs() < 1e-12);
        let expect = (80.0f64 / 0.03).ln() / (10.0f64 / 0.03).ln();
        assert!(
            (l.factor(80.0) - expect).abs() < 1e-12,
            "{}",
            l.factor(80.0)
        );
        assert_eq!(l.factor(0.01), 0.0);
        let bad = WindParams {
            reference_height_m: 0.01,
            ..l
        };
        assert_eq!(bad.validate(15.0).unwrap_err().key, "reference_height_m");
    }

    #[test]
    fn a_west_wind_blows_toward_east() {
        let w = WindParams {
            speed_mps: 5.0,
            ..WindParams::default()
        };
        assert!((w.vector() - DVec2::new(5.0, 0.0)).length() < 1e-12);
        let n = WindParams { from_deg: 0.0, ..w };
        assert!((n.vector() - DVec2::new(0.0, -5.0)).length() < 1e-12);
    }

    #[test]
    fn the_heading_steered_makes_the_ground_velocity_lie_along_the_field() {
        let v = 15.0;
        for (f, w) in [
            (DVec2::new(1.0, 0.0), DVec2::new(0.0, 6.0)),
            (DVec2::new(0.3, -2.0), DVec2::new(-4.0, 3.0)),
            (DVec2::new(-1.0, 1.0), DVec2::new(7.0, 0.0)),
        ] {
            let h = steer(f, v, w);
            assert!((h.length() - f.length()).abs() < 1e-12);
            let ground = v * h.normalize() + w;
            // The ground velocity is parallel to f (no cross component).
            assert!(
                ground.perp_dot(f).abs() < 1e-9 * f.length() * ground.length(),
                "{f} {w}"
            );
        }
        // No wind: the field as it is.
        let same = steer(DVec2::new(2.0, 1.0), v, DVec2::ZERO);
        assert!((same - DVec2::new(2.0, 1.0)).length() < 1e-15);
    }

    #[test]
    fn a_wind_as_fast_as_the_cruise_airspeed_is_refused() {
        let w = WindParams {
            speed_mps: 14.8,
            ..WindParams::default()
        };
        assert_eq!(w.validate(14.8).unwrap_err().key, "speed_mps");
        assert!(w.validate(15.0).is_ok());
    }
}
