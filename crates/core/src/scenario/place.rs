//! `[place]`: a scenario on the Earth (docs/MODEL.md §9). Its ROI and
//! buildings from a GeoJSON file (WGS84 longitude and latitude, as
//! OpenStreetMap exports them), projected to local metres about the ROI's
//! centre; or only that centre, for a scenario drawn in metres whose paths
//! are exported in longitude and latitude.
//!
//! Reading puts what the file holds into the scenario itself (the ROI's
//! size, each polygon an obstacle, the frame's centre and offset), so the
//! resolved scenario needs the file no more: `--dump`, a replay's log and a
//! profile see metres.

use crate::world::geo::{self, LocalFrame};
use glam::DVec2;
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};

/// The `[place]` section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlaceFile {
    /// A GeoJSON FeatureCollection, relative to the scenario file: its
    /// polygons become obstacles, and the ROI is the bounding box of the
    /// feature whose property `surveil` is `"roi"` (else of every polygon),
    /// grown by `margin_m`. Read once: the resolved scenario holds the rest.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub geojson: Option<String>,
    /// Metres added around the ROI's bounding box on every side (default 50).
    #[serde(default = "d_margin")]
    pub margin_m: f64,
    /// The frame's centre: its longitude, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub centre_lon_deg: Option<f64>,
    /// The frame's centre: its latitude, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub centre_lat_deg: Option<f64>,
    /// Where the centre sits in the scenario's metres, `[x, y]` (default the
    /// ROI's middle).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub centre_at_m: Option<[f64; 2]>,
}

fn d_margin() -> f64 {
    50.0
}

/// A polygon of the file, in local metres.
#[derive(Debug, Clone, PartialEq)]
pub struct Building {
    /// Its `name` property, if any.
    pub name: Option<String>,
    /// The outer ring, without its closing repeat.
    pub outline: Vec<[f64; 2]>,
    /// Its height, m: the `height` property (a number, or text such as
    /// `"12 m"`), else `building:levels` × [`LEVEL_M`], as OpenStreetMap
    /// exports them.
    pub height_m: Option<f64>,
}

/// The height of one storey, m, for `building:levels`.
pub const LEVEL_M: f64 = 3.0;

/// A property as a number: a JSON number, or text that begins with one.
fn number(v: &serde_json::Value) -> Option<f64> {
    match v {
        serde_json::Value::Number(n) => n.as_f64(),
        serde_json::Value::String(s) => s.trim().trim_end_matches('m').trim().parse::<f64>().ok(),
        _ => None,
    }
}

/// What a GeoJSON file places: the frame, the ROI's size and the buildings.
#[derive(Debug, Clone, PartialEq)]
pub struct Place {
    /// Local metres: the ROI from `(0, 0)` to `roi`.
    pub frame: LocalFrame,
    /// The ROI's width and height, m.
    pub roi: [f64; 2],
    /// The polygons, in local metres.
    pub buildings: Vec<Building>,
}

/// Why a GeoJSON file was refused: its message names the line (serde's),
/// or the feature.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct PlaceError(pub String);

/// A position: `[lon, lat]` or `[lon, lat, alt]`, checked as it is read (so
/// its error names its line).
#[derive(Debug, Clone, Copy)]
struct LonLat(f64, f64);

/// GeoJSON's nested coordinate arrays, any depth, positions at the leaves.
#[derive(Debug, Clone)]
enum Nested {
    Position(LonLat),
    List(Vec<Nested>),
}

impl<'de> Deserialize<'de> for Nested {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        /// One element of an array: a number, or a deeper array.
        enum Elem {
            Num(f64),
            Deeper(Nested),
        }
        impl<'de> Deserialize<'de> for Elem {
            fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
                struct E;
                impl<'de> Visitor<'de> for E {
                    type Value = Elem;
                    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                        f.write_str("a number or an array of coordinates")
                    }
                    fn visit_f64<Er: de::Error>(self, v: f64) -> Result<Elem, Er> {
                        Ok(Elem::Num(v))
                    }
                    fn visit_i64<Er: de::Error>(self, v: i64) -> Result<Elem, Er> {
                        Ok(Elem::Num(v as f64))
                    }
                    fn visit_u64<Er: de::Error>(self, v: u64) -> Result<Elem, Er> {
                        Ok(Elem::Num(v as f64))
                    }
                    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Elem, A::Error> {
                        V.visit_seq(seq).map(Elem::Deeper)
                    }
                }
                d.deserialize_any(E)
            }
        }
        impl<'de> Visitor<'de> for V {
            type Value = Nested;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("GeoJSON coordinates: nested arrays of [longitude, latitude]")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Nested, A::Error> {
                let (mut nums, mut lists) = (Vec::new(), Vec::new());
                while let Some(e) = seq.next_element::<Elem>()? {
                    match e {
                        Elem::Num(v) => nums.push(v),
                        Elem::Deeper(n) => lists.push(n),
                    }
                }
                match (nums.as_slice(), lists.is_empty()) {
                    ([], _) => Ok(Nested::List(lists)),
                    ([lon, lat] | [lon, lat, _], true) => {
                        let lon = geo::longitude(*lon).map_err(de::Error::custom)?;
                        let lat = geo::latitude(*lat).map_err(de::Error::custom)?;
                        Ok(Nested::Position(LonLat(lon, lat)))
                    }
                    _ => Err(de::Error::custom(format!(
                        "a position is [longitude, latitude] or with an altitude, got {} numbers{}",
                        nums.len(),
                        if lists.is_empty() {
                            ""
                        } else {
                            " beside arrays"
                        }
                    ))),
                }
            }
        }
        d.deserialize_seq(V)
    }
}

#[derive(Deserialize)]
struct Collection {
    #[serde(rename = "type")]
    kind: String,
    features: Vec<Feature>,
}

#[derive(Deserialize)]
struct Feature {
    geometry: Option<Geometry>,
    #[serde(default)]
    properties: Option<serde_json::Map<String, serde_json::Value>>,
}

#[derive(Deserialize)]
struct Geometry {
    #[serde(rename = "type")]
    kind: String,
    #[serde(default)]
    coordinates: Option<Nested>,
}

/// The outer rings of a Polygon's or a MultiPolygon's coordinates.
fn outer_rings(kind: &str, c: &Nested) -> Option<Vec<Vec<LonLat>>> {
    let ring = |r: &Nested| -> Option<Vec<LonLat>> {
        match r {
            Nested::List(ps) => ps
                .iter()
                .map(|p| match p {
                    Nested::Position(ll) => Some(*ll),
                    Nested::List(_) => None,
                })
                .collect(),
            Nested::Position(_) => None,
        }
    };
    let polygon = |p: &Nested| match p {
        Nested::List(rings) => rings.first().and_then(ring),
        Nested::Position(_) => None,
    };
    match (kind, c) {
        ("Polygon", p) => polygon(p).map(|r| vec![r]),
        ("MultiPolygon", Nested::List(ps)) => ps.iter().map(polygon).collect(),
        _ => None,
    }
}

/// Reads a GeoJSON FeatureCollection's `text`: its polygons, and the ROI
/// (see [`PlaceFile::geojson`]) grown by `margin` m. Other geometries
/// (points, lines) are left out; a polygon's holes too.
pub fn read_geojson(text: &str, margin: f64) -> Result<Place, PlaceError> {
    let c: Collection = serde_json::from_str(text).map_err(|e| PlaceError(e.to_string()))?;
    if c.kind != "FeatureCollection" {
        return Err(PlaceError(format!(
            "the file's type is `{}`: a FeatureCollection is read",
            c.kind
        )));
    }
    let mut rings: Vec<(Option<String>, Option<f64>, Vec<LonLat>)> = Vec::new();
    let mut roi: Option<Vec<LonLat>> = None;
    for (k, f) in c.features.iter().enumerate() {
        let Some(g) = &f.geometry else { continue };
        if g.kind != "Polygon" && g.kind != "MultiPolygon" {
            continue;
        }
        let found = g.coordinates.as_ref().and_then(|c| outer_rings(&g.kind, c));
        let Some(found) = found.filter(|r| !r.is_empty()) else {
            return Err(PlaceError(format!(
                "features[{k}]: a {} needs rings of [longitude, latitude] positions",
                g.kind
            )));
        };
        let prop = |key: &str| f.properties.as_ref().and_then(|p| p.get(key));
        if prop("surveil").and_then(|v| v.as_str()) == Some("roi") {
            roi = Some(found.into_iter().flatten().collect());
            continue;
        }
        let name = prop("name").and_then(|v| v.as_str()).map(str::to_string);
        let height = prop("height").and_then(number).or_else(|| {
            prop("building:levels")
                .and_then(number)
                .map(|l| l * LEVEL_M)
        });
        if let Some(h) = height.filter(|h| !(h.is_finite() && *h > 0.0)) {
            return Err(PlaceError(format!(
                "features[{k}]: a height of {h} m: a building's height must be a positive number"
            )));
        }
        for mut r in found {
            if r.len() > 1 && r.first().map(|p| (p.0, p.1)) == r.last().map(|p| (p.0, p.1)) {
                r.pop();
            }
            if r.len() < 3 {
                return Err(PlaceError(format!(
                    "features[{k}]: a ring of {} distinct positions: a polygon needs 3",
                    r.len()
                )));
            }
            rings.push((name.clone(), height, r));
        }
    }
    let extent: Vec<LonLat> = match &roi {
        Some(r) => r.clone(),
        None => rings
            .iter()
            .flat_map(|(_, _, r)| r.iter().copied())
            .collect(),
    };
    if extent.is_empty() {
        return Err(PlaceError(
            "no Polygon or MultiPolygon: nothing to take the ROI from".into(),
        ));
    }
    let (lo, hi) = extent.iter().fold(
        (
            (f64::INFINITY, f64::INFINITY),
            (f64::NEG_INFINITY, f64::NEG_INFINITY),
        ),
        |(lo, hi), p| {
            (
                (lo.0.min(p.0), lo.1.min(p.1)),
                (hi.0.max(p.0), hi.1.max(p.1)),
            )
        },
    );
    let centre = (0.5 * (lo.0 + hi.0), 0.5 * (lo.1 + hi.1));
    let about =
        LocalFrame::new(centre.0, centre.1, DVec2::ZERO).map_err(|e| PlaceError(e.to_string()))?;
    let local: Vec<DVec2> = extent.iter().map(|p| about.to_local(p.0, p.1)).collect();
    let min = local.iter().fold(DVec2::INFINITY, |a, &p| a.min(p)) - DVec2::splat(margin);
    let max = local.iter().fold(DVec2::NEG_INFINITY, |a, &p| a.max(p)) + DVec2::splat(margin);
    let frame = LocalFrame::new(centre.0, centre.1, -min).map_err(|e| PlaceError(e.to_string()))?;
    let buildings = rings
        .into_iter()
        .map(|(name, height_m, r)| Building {
            name,
            height_m,
            outline: r
                .iter()
                .map(|p| frame.to_local(p.0, p.1).to_array())
                .collect(),
        })
        .collect();
    Ok(Place {
        frame,
        roi: (max - min).to_array(),
        buildings,
    })
}

#[cfg(test)]
mod tests;
