//! Endurance (docs/MODEL.md §9d, *beyond* the article): the `[energy]`
//! section, the power a fixed-wing draws from its drag polar at the speed,
//! bank and climb it flies, and the store (battery or fuel) it draws from.

use crate::rules::{Invalid, in_open_closed, positive};
use serde::{Deserialize, Serialize};

/// What the airframe carries its energy in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Store {
    /// A battery of `battery_wh`, of which `usable_fraction` may be drawn.
    #[default]
    Battery,
    /// `fuel_kg` of fuel burnt at `sfc_kg_per_kwh` of shaft energy.
    Fuel,
}

/// `[energy]`: the airframe, its store and the watch it keeps
/// (docs/MODEL.md §9d). `Default` is docs/MODEL.md's: the Skywalker X8 of
/// Gryte et al. (2018) with a 148 Wh pack.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EnergyParams {
    /// Battery or fuel.
    pub store: Store,
    /// The battery's energy, Wh.
    pub battery_wh: f64,
    /// The share of the store that may be drawn, (0, 1].
    pub usable_fraction: f64,
    /// The fuel carried, kg (`store = "fuel"`).
    pub fuel_kg: f64,
    /// Specific fuel consumption, kg per kWh of shaft energy (`store = "fuel"`).
    pub sfc_kg_per_kwh: f64,
    /// All-up mass, kg.
    pub mass_kg: f64,
    /// Wing area S, m².
    pub wing_area_m2: f64,
    /// Wing span b, m (aspect ratio b²/S).
    pub span_m: f64,
    /// Zero-lift drag coefficient C_D0.
    pub cd0: f64,
    /// Oswald efficiency e.
    pub oswald: f64,
    /// Propulsive efficiency η (propeller × motor × controller), (0, 1].
    pub efficiency: f64,
    /// The payload's and avionics' draw, W.
    pub payload_w: f64,
    /// Air density ρ, kg/m³.
    pub air_density: f64,
    /// The share of the usable store kept beyond what flying home needs
    /// when a UAV turns for home, [0, 1).
    pub reserve_fraction: f64,
    /// UAVs wanted over the ROI (`None`: the swarm's `n`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub on_station: Option<usize>,
    /// Airframes in all, the spares waiting at the bases (`None`: the swarm's `n`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fleet: Option<usize>,
    /// How much sooner than its transit a spare is launched, s: the slack
    /// for a later launch (the base's spacing) and for the leaver's
    /// threshold, which moves as it flies.
    pub handover_margin_s: f64,
    /// Whether the UAVs that start in the air start with their charge
    /// staggered (so that they leave one at a time), not all full.
    pub stagger: bool,
}

impl Default for EnergyParams {
    fn default() -> Self {
        Self {
            store: Store::Battery,
            battery_wh: 148.0,
            usable_fraction: 0.9,
            fuel_kg: 1.0,
            sfc_kg_per_kwh: 0.6,
            mass_kg: 3.364,
            wing_area_m2: 0.75,
            span_m: 2.1,
            cd0: 0.0197,
            oswald: 0.83,
            efficiency: 0.5,
            payload_w: 10.0,
            air_density: 1.225,
            reserve_fraction: 0.2,
            on_station: None,
            fleet: None,
            handover_margin_s: 60.0,
            stagger: true,
        }
    }
}

/// Joules in a watt-hour.
pub const J_PER_WH: f64 = 3600.0;

impl EnergyParams {
    /// Checks the section's own values (the scenario checks what it needs
    /// of the world: the bases, the way home).
    pub fn validate(&self) -> Result<Self, Invalid> {
        for (key, v) in [
            ("battery_wh", self.battery_wh),
            ("fuel_kg", self.fuel_kg),
            ("sfc_kg_per_kwh", self.sfc_kg_per_kwh),
            ("mass_kg", self.mass_kg),
            ("wing_area_m2", self.wing_area_m2),
            ("span_m", self.span_m),
            ("cd0", self.cd0),
            ("oswald", self.oswald),
            ("air_density", self.air_density),
        ] {
            positive(key, v)?;
        }
        in_open_closed("usable_fraction", self.usable_fraction, 0.0, 1.0)?;
        in_open_closed("efficiency", self.efficiency, 0.0, 1.0)?;
        crate::rules::non_negative("payload_w", self.payload_w)?;
        crate::rules::non_negative("handover_margin_s", self.handover_margin_s)?;
        crate::rules::finite("reserve_fraction", self.reserve_fraction)?;
        if !(0.0..1.0).contains(&self.reserve_fraction) {
            return Err(Invalid::new(
                "reserve_fraction",
                format!(
                    "must be at least 0 and less than 1 (a share of the usable store kept in \
                     reserve), got {}",
                    self.reserve_fraction
                ),
            ));
        }
        if self.oswald > 1.0 {
            return Err(Invalid::new(
                "oswald",
                format!("an Oswald efficiency is at most 1, got {}", self.oswald),
            ));
        }
        Ok(*self)
    }

    /// The store's usable energy, J.
    pub fn usable_j(&self) -> f64 {
        let whole = match self.store {
            Store::Battery => self.battery_wh * J_PER_WH,
            Store::Fuel => self.fuel_kg / self.sfc_kg_per_kwh * 1000.0 * J_PER_WH,
        };
        whole * self.usable_fraction
    }

    /// The airframe's drag polar at `gravity`.
    pub fn polar(&self, gravity: f64) -> Polar {
        let aspect = self.span_m * self.span_m / self.wing_area_m2;
        let weight = self.mass_kg * gravity;
        Polar {
            parasite: 0.5 * self.air_density * self.wing_area_m2 * self.cd0,
            induced: 2.0 * weight * weight
                / (self.air_density
                    * self.wing_area_m2
                    * std::f64::consts::PI
                    * self.oswald
                    * aspect),
            climb: weight,
            efficiency: self.efficiency,
            payload_w: self.payload_w,
        }
    }
}

/// The power a UAV draws, reduced to its constants:
/// `P = (a·v³ + n²·c/v + W·ż)⁺ / η + P_payload`, with `a = ½ρS·C_D0`,
/// `c = 2W²/(ρSπe·AR)` and the load factor `n² = 1 + tan²γ` of the bank
/// flown.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Polar {
    /// `½ρS·C_D0`, kg/m.
    pub parasite: f64,
    /// `2W²/(ρSπe·AR)`, W·m/s.
    pub induced: f64,
    /// The weight W = m·g, N (the climb's power is W·ż).
    pub climb: f64,
    /// η.
    pub efficiency: f64,
    /// P_payload, W.
    pub payload_w: f64,
}

impl Polar {
    /// The power drawn at airspeed `v` (m/s), bank `tan γ` and climb rate
    /// `climb` (m/s, 0 in 2D), W. The propulsive part never goes below 0:
    /// a descent recovers nothing.
    #[inline]
    pub fn power(&self, v: f64, tan_bank: f64, climb: f64) -> f64 {
        let n2 = 1.0 + tan_bank * tan_bank;
        let aero = self.parasite * v * v * v + n2 * self.induced / v + self.climb * climb;
        aero.max(0.0) / self.efficiency + self.payload_w
    }

    /// The power of level, straight flight at `v`, W.
    pub fn cruise_power(&self, v: f64) -> f64 {
        self.power(v, 0.0, 0.0)
    }
}

/// `[[bases]]`: where UAVs land, turn around and launch (docs/MODEL.md §9d).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaseParams {
    /// Name, shown in the viewer (default `base-K`).
    #[serde(default)]
    pub name: String,
    /// Where it is, m, in the scenario's frame (inside the ROI or outside it).
    pub x_m: f64,
    /// See `x_m`.
    pub y_m: f64,
    /// Chargers (or swap crews): how many UAVs turn around at once; one
    /// more that comes home loiters over the base until one is free.
    #[serde(default = "d_slots")]
    pub slots: usize,
    /// The time from landing to ready: a recharge, or a battery swap, s.
    #[serde(default = "d_turnaround")]
    pub turnaround_s: f64,
    /// The least time between two launches from it, s.
    #[serde(default = "d_spacing")]
    pub launch_spacing_s: f64,
    /// A UAV coming home lands once it is this close to the base, m.
    #[serde(default = "d_land_radius")]
    pub land_radius_m: f64,
}

fn d_slots() -> usize {
    2
}
fn d_turnaround() -> f64 {
    1800.0
}
fn d_spacing() -> f64 {
    30.0
}
fn d_land_radius() -> f64 {
    100.0
}

impl BaseParams {
    /// The base's position.
    pub fn at(&self) -> glam::DVec2 {
        glam::DVec2::new(self.x_m, self.y_m)
    }

    /// Checks its own values (the scenario checks where it is).
    pub fn validate(&self) -> Result<(), Invalid> {
        crate::rules::finite("x_m", self.x_m)?;
        crate::rules::finite("y_m", self.y_m)?;
        if self.slots == 0 {
            return Err(Invalid::new("slots", "a base needs at least one slot"));
        }
        crate::rules::non_negative("turnaround_s", self.turnaround_s)?;
        crate::rules::non_negative("launch_spacing_s", self.launch_spacing_s)?;
        positive("land_radius_m", self.land_radius_m)?;
        Ok(())
    }
}

/// A scenario's endurance, checked: the airframe and its store, the bases,
/// and the watch to keep.
#[derive(Debug, Clone, PartialEq)]
pub struct Endurance {
    /// `[energy]`.
    pub params: EnergyParams,
    /// `[[bases]]`, at least one.
    pub bases: Vec<BaseParams>,
    /// UAVs wanted over the ROI.
    pub on_station: usize,
    /// Airframes in all.
    pub fleet: usize,
}

impl Endurance {
    /// The flight time from a full store to the reserve at cruise `v`, s:
    /// the E of the fleet bound.
    pub fn endurance_s(&self, v: f64, gravity: f64) -> f64 {
        let p = self.params.polar(gravity).cruise_power(v);
        self.params.usable_j() * (1.0 - self.params.reserve_fraction) / p
    }

    /// The base nearest `roi` and its distance to the ROI's edge, m.
    pub fn nearest_base(&self, roi: &crate::world::Roi) -> (usize, f64) {
        (self.bases.iter().enumerate())
            .map(|(k, b)| (k, roi.distance(b.at())))
            .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a })
    }

    /// docs/MODEL.md §9d's lower bound on the fleet that keeps `on_station`
    /// over `roi`: `on_station · (E + t_turn) / (E − 2·t_transit)`, with
    /// `t_transit` from the nearest base to the ROI's edge at cruise `v`
    /// (`None` where a sortie cannot reach the ROI and come back).
    pub fn fleet_bound(&self, roi: &crate::world::Roi, v: f64, gravity: f64) -> Option<f64> {
        let e = self.endurance_s(v, gravity);
        let transit = self.nearest_base(roi).1 / v;
        let turn = self
            .bases
            .iter()
            .map(|b| b.turnaround_s)
            .fold(f64::INFINITY, f64::min);
        (e > 2.0 * transit).then(|| self.on_station as f64 * (e + turn) / (e - 2.0 * transit))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_airframe_flies_about_ninety_minutes_at_the_fitted_cruise() {
        let e = EnergyParams::default();
        let p = e.polar(9.81).cruise_power(14.8);
        let minutes = e.usable_j() / p / 60.0;
        assert!((85.0..95.0).contains(&minutes), "{minutes} min at {p} W");
    }

    #[test]
    fn a_bank_scales_the_induced_power_by_the_load_factor_squared() {
        let polar = EnergyParams::default().polar(9.81);
        let (v, phi) = (14.8_f64, 30f64.to_radians());
        let induced = |tan: f64| {
            (polar.power(v, tan, 0.0) - polar.payload_w) * polar.efficiency
                - polar.parasite * v.powi(3)
        };
        let ratio = induced(phi.tan()) / induced(0.0);
        assert!((ratio - 1.0 / phi.cos().powi(2)).abs() < 1e-12, "{ratio}");
    }

    #[test]
    fn the_reserve_must_leave_something_to_fly_on() {
        let bad = EnergyParams {
            reserve_fraction: 1.0,
            ..EnergyParams::default()
        };
        assert_eq!(bad.validate().unwrap_err().key, "reserve_fraction");
    }
}
