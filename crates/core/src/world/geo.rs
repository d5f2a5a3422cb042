//! Places on the Earth (docs/MODEL.md §9): a local frame in metres about a
//! centre, WGS84 longitude and latitude to it and back, by the azimuthal
//! equidistant projection on the ellipsoid (geodesics by GeographicLib's
//! algorithms, `geographiclib-rs`): a point's local position is its geodesic
//! distance from the centre along its azimuth, so distances from the centre
//! are exact and a round trip is exact to rounding.

use geographiclib_rs::{DirectGeodesic, Geodesic, InverseGeodesic};
use glam::DVec2;

/// A local frame: metres east (x) and north (y) of `offset` before the
/// centre (`lon_deg`, `lat_deg`), so that the centre sits at `offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalFrame {
    lon: f64,
    lat: f64,
    offset: DVec2,
}

/// Why a place cannot be a frame.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GeoError {
    /// A longitude outside [-180, 180] degrees.
    #[error("longitude {0}° is outside -180..180")]
    Longitude(f64),
    /// A latitude outside (-90, 90) degrees.
    #[error("latitude {0}° is outside -90..90 (the poles excluded)")]
    Latitude(f64),
}

/// `lon` if it is a longitude.
pub fn longitude(lon: f64) -> Result<f64, GeoError> {
    (-180.0..=180.0)
        .contains(&lon)
        .then_some(lon)
        .ok_or(GeoError::Longitude(lon))
}

/// `lat` if it is a latitude off the poles.
pub fn latitude(lat: f64) -> Result<f64, GeoError> {
    (lat > -90.0 && lat < 90.0)
        .then_some(lat)
        .ok_or(GeoError::Latitude(lat))
}

impl LocalFrame {
    /// The frame about (`lon_deg`, `lat_deg`), that point at `offset` (m).
    pub fn new(lon_deg: f64, lat_deg: f64, offset: DVec2) -> Result<Self, GeoError> {
        Ok(Self {
            lon: longitude(lon_deg)?,
            lat: latitude(lat_deg)?,
            offset,
        })
    }
    /// The centre's longitude and latitude, degrees.
    pub fn centre(&self) -> (f64, f64) {
        (self.lon, self.lat)
    }
    /// Where the centre sits in the frame, m.
    pub fn offset(&self) -> DVec2 {
        self.offset
    }

    /// The local position (m) of longitude `lon`, latitude `lat` (degrees).
    pub fn to_local(&self, lon: f64, lat: f64) -> DVec2 {
        let (s, azi, _, _): (f64, f64, f64, f64) =
            Geodesic::wgs84().inverse(self.lat, self.lon, lat, lon);
        let (sin, cos) = azi.to_radians().sin_cos();
        self.offset + s * DVec2::new(sin, cos)
    }

    /// The longitude and latitude (degrees) of local position `p` (m).
    pub fn to_lon_lat(&self, p: DVec2) -> (f64, f64) {
        let q = p - self.offset;
        let s = q.length();
        if s == 0.0 {
            return (self.lon, self.lat);
        }
        let azi = q.x.atan2(q.y).to_degrees();
        let (lat, lon): (f64, f64) = Geodesic::wgs84().direct(self.lat, self.lon, azi, s);
        (lon, lat)
    }
}

/// A flown path: the UAV's id and its positions, `(t_s, x_m, y_m, z_m)`
/// each (the height above the datum in 3D, none in 2D).
pub type Track = (usize, Vec<(f64, f64, f64, Option<f64>)>);

/// The paths as GeoJSON text: a FeatureCollection of one LineString per
/// UAV, positions `[longitude, latitude]` (degrees, 9 decimals: 0.1 mm),
/// its properties the UAV's id and the time of each position (`t_s`). In
/// 3D each position has its height above the datum as its third
/// coordinate (m, 3 decimals), as GeoJSON writes an altitude; in 2D none.
pub fn tracks_geojson(frame: &LocalFrame, tracks: &[Track]) -> String {
    let features: Vec<serde_json::Value> = tracks
        .iter()
        .map(|(id, points)| {
            let coords: Vec<serde_json::Value> = points
                .iter()
                .map(|&(_, x, y, z)| {
                    let (lon, lat) = frame.to_lon_lat(DVec2::new(x, y));
                    match z {
                        Some(z) => {
                            serde_json::json!([round9(lon), round9(lat), (z * 1e3).round() / 1e3])
                        }
                        None => serde_json::json!([round9(lon), round9(lat)]),
                    }
                })
                .collect();
            let times: Vec<f64> = points.iter().map(|p| round9(p.0)).collect();
            serde_json::json!({
                "type": "Feature",
                "properties": {"uav": id, "t_s": times},
                "geometry": {"type": "LineString", "coordinates": coords},
            })
        })
        .collect();
    let (lon, lat) = frame.centre();
    let offset = frame.offset();
    serde_json::json!({
        "type": "FeatureCollection",
        "surveil": {"centre_lon_deg": lon, "centre_lat_deg": lat, "centre_at_m": [offset.x, offset.y]},
        "features": features,
    })
    .to_string()
}

fn round9(x: f64) -> f64 {
    (x * 1e9).round() / 1e9
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_round_trip_is_within_a_millimetre_over_ten_kilometres() {
        // Mid-latitude, near the equator, near a pole, across the antimeridian.
        for (lon, lat) in [(7.45, 46.95), (-78.5, -0.2), (25.0, 78.2), (179.99, -16.5)] {
            let f = LocalFrame::new(lon, lat, DVec2::new(5000.0, 5000.0)).unwrap();
            for k in 0..=20 {
                for m in 0..=20 {
                    let p = DVec2::new(k as f64 * 500.0, m as f64 * 500.0);
                    let (lo, la) = f.to_lon_lat(p);
                    let back = f.to_local(lo, la);
                    assert!(
                        back.distance(p) < 1e-3,
                        "({lon}, {lat}) {p}: back at {back}"
                    );
                }
            }
        }
    }

    #[test]
    fn local_metres_are_east_and_north_and_true_to_scale() {
        let f = LocalFrame::new(7.45, 46.95, DVec2::ZERO).unwrap();
        // A minute of latitude is about 1,852 m; of longitude, that times cos(lat).
        let north = f.to_local(7.45, 46.95 + 1.0 / 60.0);
        assert!(
            north.x.abs() < 1e-6 && (north.y - 1853.2).abs() < 2.0,
            "{north}"
        );
        let east = f.to_local(7.45 + 1.0 / 60.0, 46.95);
        assert!(
            east.y.abs() < 1.0 && (east.x - 1853.2 * 46.95_f64.to_radians().cos()).abs() < 5.0,
            "{east}"
        );
        assert_eq!(f.to_lon_lat(DVec2::ZERO), (7.45, 46.95));
        assert_eq!(
            LocalFrame::new(181.0, 0.0, DVec2::ZERO),
            Err(GeoError::Longitude(181.0))
        );
        assert_eq!(
            LocalFrame::new(0.0, 90.0, DVec2::ZERO),
            Err(GeoError::Latitude(90.0))
        );
    }
}
