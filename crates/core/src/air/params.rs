//! The 3D sections of a scenario file as written (docs/MODEL.md §9b):
//! `[altitude]`, `[camera]` and `[terrain]`, each with its `validate()`.

use crate::rules::{Invalid, in_open_closed, non_negative, positive};
use crate::world::relief::Relief;

/// `[altitude]`: the band the UAVs fly in and how fast they climb
/// (docs/MODEL.md §9b.2). Its presence makes a scenario 3D.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AltitudeParams {
    /// The floor: the least height above the ground, m.
    pub min_agl_m: f64,
    /// The height above the surface the vertical field pulls to, m.
    pub cruise_agl_m: f64,
    /// The ceiling, m above the datum (the terrain's zero).
    pub max_alt_m: f64,
    /// The climb-rate limit, m/s (default a quarter of the cruise speed: a
    /// climb angle of 14°).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_climb_mps: Option<f64>,
    /// The vertical field's gain k_z, 1/s: the commanded climb rate is k_z
    /// times the height still to climb.
    pub gain_per_s: f64,
    /// How far ahead the surface is felt, s of flight at the top speed
    /// (default: the time to climb the ground's relief, so a UAV reaches the
    /// highest ground it can fly over with its height to spare).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lookahead_s: Option<f64>,
}

impl Default for AltitudeParams {
    fn default() -> Self {
        Self {
            min_agl_m: 30.0,
            cruise_agl_m: 60.0,
            max_alt_m: 250.0,
            max_climb_mps: None,
            gain_per_s: 0.5,
            lookahead_s: None,
        }
    }
}

/// The climb limit when `max_climb_mps` is not given, as a fraction of v_c.
pub const CLIMB_FRACTION: f64 = 0.25;

/// The shortest and longest look-ahead the relief's default gives, s.
pub const LOOKAHEAD_RANGE_S: [f64; 2] = [5.0, 600.0];

impl Altitude {
    /// The look-ahead flown over ground from `low` to `high` m: the one
    /// given, or the time to climb from the lowest ground to the highest
    /// that can be flown over (`max_alt_m − min_agl_m` at most), within
    /// [`LOOKAHEAD_RANGE_S`].
    pub fn lookahead_over(&self, low: f64, high: f64) -> f64 {
        self.lookahead.unwrap_or_else(|| {
            let top = high.min(self.max_alt - self.min_agl);
            ((top - low).max(0.0) / self.max_climb)
                .clamp(LOOKAHEAD_RANGE_S[0], LOOKAHEAD_RANGE_S[1])
        })
    }
}

/// The checked `[altitude]`, with its defaults filled in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Altitude {
    /// Floor above the ground, m.
    pub min_agl: f64,
    /// Cruise height above the surface, m.
    pub cruise_agl: f64,
    /// Ceiling, m.
    pub max_alt: f64,
    /// Climb and descent limit, m/s.
    pub max_climb: f64,
    /// k_z, 1/s.
    pub gain: f64,
    /// Look-ahead, s (`None`: from the ground's relief, see
    /// [`Altitude::lookahead_over`]).
    pub lookahead: Option<f64>,
}

impl AltitudeParams {
    /// Checks the section for cruise speed `v_c` and step `dt`.
    pub fn validate(&self, v_c: f64, dt: f64) -> Result<Altitude, Invalid> {
        let min_agl = positive("min_agl_m", self.min_agl_m)?;
        let cruise_agl = positive("cruise_agl_m", self.cruise_agl_m)?;
        if cruise_agl < min_agl {
            return Err(Invalid::new(
                "cruise_agl_m",
                format!("{cruise_agl} m is below the floor min_agl_m = {min_agl} m"),
            ));
        }
        let max_alt = positive("max_alt_m", self.max_alt_m)?;
        if max_alt < min_agl {
            return Err(Invalid::new(
                "max_alt_m",
                format!("the ceiling {max_alt} m is below the floor min_agl_m = {min_agl} m"),
            ));
        }
        in_open_closed("max_alt_m", max_alt, 0.0, 20_000.0)?;
        let max_climb = match self.max_climb_mps {
            Some(c) => in_open_closed("max_climb_mps", positive("max_climb_mps", c)?, 0.0, v_c)?,
            None => CLIMB_FRACTION * v_c,
        };
        let gain = positive("gain_per_s", self.gain_per_s)?;
        // RK4 on ż = −k_z z is stable for k_z h < 2.78; a tenth of that
        // keeps the climb smooth.
        if gain * dt > 0.5 {
            return Err(Invalid::new(
                "gain_per_s",
                format!(
                    "{gain} 1/s is too stiff for the step dt_s = {dt} s: k_z · dt_s must be at most 0.5"
                ),
            ));
        }
        let lookahead = match self.lookahead_s {
            Some(t) => Some(in_open_closed(
                "lookahead_s",
                non_negative("lookahead_s", t)?,
                0.0,
                600.0,
            )?),
            None => None,
        };
        Ok(Altitude {
            min_agl,
            cruise_agl,
            max_alt,
            max_climb,
            gain,
            lookahead,
        })
    }
}

/// `[camera]`: a downward camera (docs/MODEL.md §9b.3). Without it a 3D
/// scenario keeps the 2D disk of Rc.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CameraParams {
    /// The half-angle of its cone, degrees.
    pub half_angle_deg: f64,
    /// The largest footprint radius, m (default `sensing.rc_m`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rc_max_m: Option<f64>,
}

impl Default for CameraParams {
    fn default() -> Self {
        Self {
            half_angle_deg: 45.0,
            rc_max_m: None,
        }
    }
}

/// The checked `[camera]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// Half-angle, rad.
    pub half_angle: f64,
    /// Footprint cap, m.
    pub rc_max: f64,
}

impl CameraParams {
    /// Checks the section over cells `cell` m wide, with Rc = `rc` m and
    /// sensors reaching at most `max_reach` m.
    pub fn validate(&self, rc: f64, cell: f64, max_reach: f64) -> Result<Camera, Invalid> {
        let half = self.half_angle_deg;
        if !(half.is_finite() && half > 0.0 && half < 80.0) {
            return Err(Invalid::new(
                "half_angle_deg",
                format!("must lie in (0, 80) degrees, got {half}"),
            ));
        }
        let rc_max = positive("rc_max_m", self.rc_max_m.unwrap_or(rc))?;
        if rc_max < cell {
            return Err(Invalid::new(
                "rc_max_m",
                format!("{rc_max} m is smaller than a coverage cell ({cell} m)"),
            ));
        }
        in_open_closed("rc_max_m", rc_max, 0.0, max_reach)?;
        Ok(Camera {
            half_angle: half.to_radians(),
            rc_max,
        })
    }
}

impl crate::named::Named for Relief {
    const WHAT: &str = "relief";
}
crate::named::named_serde!(Relief);

/// `[terrain]`: the ground under the ROI (docs/MODEL.md §9b.1), generated
/// from a seed or read from an ESRI ASCII grid (`dem`, a path beside the
/// scenario file). Without it a 3D scenario flies over level ground at 0 m.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TerrainParams {
    /// `flat`, `hills`, `ridge` or `valley` (ignored with `dem`).
    pub relief: Relief,
    /// The generator's highest ground, m.
    pub height_m: f64,
    /// The generator's post spacing, m.
    pub post_m: f64,
    /// The generator's seed (the ground is the same for every run seed).
    pub seed: u64,
    /// An ESRI ASCII grid (`.asc`) in the ROI's metres, instead of a generator.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dem: Option<String>,
    /// The grid read from `dem` (filled by the reader of the scenario).
    #[serde(skip)]
    pub grid: Option<crate::world::Terrain>,
}

impl Default for TerrainParams {
    fn default() -> Self {
        Self {
            relief: Relief::Hills,
            height_m: 60.0,
            post_m: 25.0,
            seed: 1,
            dem: None,
            grid: None,
        }
    }
}

/// The most posts a generated terrain may have (a 2,000 × 2,000 grid).
const MAX_POSTS: f64 = 4.0e6;

impl TerrainParams {
    /// The ground over `roi`: the grid read from `dem`, or the generator's.
    pub fn validate(&self, roi: &crate::world::Roi) -> Result<crate::world::Terrain, Invalid> {
        if let Some(path) = &self.dem {
            let Some(grid) = &self.grid else {
                return Err(Invalid::new(
                    "dem",
                    format!("`{path}` is read with the scenario file: give the scenario as a file"),
                ));
            };
            crate::world::dem::check_covers(grid, roi)
                .map_err(|e| Invalid::new("dem", format!("`{path}`: {e}")))?;
            return Ok(grid.clone());
        }
        let height = in_open_closed(
            "height_m",
            non_negative("height_m", self.height_m)?,
            0.0,
            9000.0,
        )?;
        let post = positive("post_m", self.post_m)?;
        let posts = (roi.width / post + 2.0) * (roi.height / post + 2.0);
        if posts > MAX_POSTS {
            return Err(Invalid::new(
                "post_m",
                format!("{posts:.0} posts over the ROI, more than {MAX_POSTS:.0}: use wider posts"),
            ));
        }
        crate::world::relief::generate(self.relief, roi, height, post, self.seed)
            .map_err(|e| Invalid::new("post_m", e.to_string()))
    }
}
