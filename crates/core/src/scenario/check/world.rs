//! The `[roi]` section and the `[[obstacles]]`.

use super::rules::Check;
use crate::scenario::file::ScenarioFile;
use crate::scenario::{MAX_OBSTACLES, MAX_VERTICES, ScenarioError};
use crate::world::{Obstacle, Roi, Side};

/// The checked `[roi]`.
pub(super) struct RoiPart {
    pub(super) roi: Roi,
    pub(super) entry: Side,
    pub(super) cell: f64,
}

pub(super) fn roi(check: &Check, file: &ScenarioFile) -> Result<RoiPart, ScenarioError> {
    let (roi, entry, cell) = file.roi.validate().map_err(check.under("roi"))?;
    Ok(RoiPart { roi, entry, cell })
}

pub(super) fn obstacles(
    check: &Check,
    file: &ScenarioFile,
) -> Result<Vec<Obstacle>, ScenarioError> {
    if file.obstacles.len() > MAX_OBSTACLES {
        return Err(check.err(
            "obstacles",
            format!(
                "{} obstacles, more than the limit of {MAX_OBSTACLES}",
                file.obstacles.len()
            ),
        ));
    }
    let mut out = Vec::with_capacity(file.obstacles.len());
    for (i, o) in file.obstacles.iter().enumerate() {
        let name = if o.name.is_empty() {
            format!("obstacle-{i}")
        } else {
            o.name.clone()
        };
        let key = format!("obstacles[{i}].vertices");
        if o.vertices.len() > MAX_VERTICES {
            return Err(check.err(
                &key,
                format!(
                    "`{name}` has {} vertices, more than the limit of {MAX_VERTICES}",
                    o.vertices.len()
                ),
            ));
        }
        let obstacle = Obstacle::new(name.clone(), &o.vertices)
            .map_err(|e| check.err(&key, format!("`{name}`: {e}")))?;
        out.push(obstacle);
    }
    Ok(out)
}

/// The `[place]`: its frame, or none. A GeoJSON not yet read (a dict, or
/// text without its folder) is refused: the file is read with the scenario's.
pub(super) fn place(
    check: &Check,
    file: &ScenarioFile,
) -> Result<Option<crate::world::geo::LocalFrame>, ScenarioError> {
    let Some(p) = &file.place else {
        return Ok(None);
    };
    if let Some(g) = &p.geojson {
        return Err(check.err(
            "place.geojson",
            format!(
                "`{g}` is read with a scenario file (relative to it), not from a dict or a text"
            ),
        ));
    }
    check.non_negative("place.margin_m", p.margin_m)?;
    let (lon, lat) = match (p.centre_lon_deg, p.centre_lat_deg) {
        (Some(lon), Some(lat)) => (lon, lat),
        (None, None) => {
            return Err(check.err(
                "place",
                "needs `geojson`, or `centre_lon_deg` and `centre_lat_deg`",
            ));
        }
        (Some(_), None) => {
            return Err(check.err("place.centre_lat_deg", "missing: set both or neither"));
        }
        (None, Some(_)) => {
            return Err(check.err("place.centre_lon_deg", "missing: set both or neither"));
        }
    };
    let at = match p.centre_at_m {
        Some([x, y]) => glam::DVec2::new(
            check.finite("place.centre_at_m", x)?,
            check.finite("place.centre_at_m", y)?,
        ),
        None => 0.5 * glam::DVec2::new(file.roi.width_m, file.roi.height_m),
    };
    crate::world::geo::LocalFrame::new(lon, lat, at)
        .map(Some)
        .map_err(|e| {
            let key = match e {
                crate::world::geo::GeoError::Longitude(_) => "place.centre_lon_deg",
                _ => "place.centre_lat_deg",
            };
            check.err(key, e.to_string())
        })
}
