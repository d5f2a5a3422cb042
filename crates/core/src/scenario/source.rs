//! Where a scenario or a profile comes from: a file, else a built-in name,
//! with the messages both edges (the binary, the Python package) give when
//! it is neither. The core reads no file itself: the caller hands it a
//! [`Files`] function that does.

use super::profile::{self, Profile};
use super::{ScenarioFile, builtin};

/// How a caller reads a file: `None` when `name` is not a file; else its
/// bytes, or why they cannot be read.
pub type Files<'a> = &'a dyn Fn(&str) -> Option<Result<Vec<u8>, String>>;

/// A scenario as read: its file form, the name it was given by, and its text
/// (for the line numbers of errors).
#[derive(Debug, Clone)]
pub struct Loaded {
    /// The file form.
    pub file: ScenarioFile,
    /// The path or built-in name.
    pub source: String,
    /// The TOML text.
    pub text: String,
}

/// Why a name could not be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SourceError {
    /// The file exists but cannot be read.
    #[error("cannot read {name}: {why}")]
    Unreadable {
        /// The path.
        name: String,
        /// The reader's reason.
        why: String,
    },
    /// The file is not UTF-8 text.
    #[error("{name}: not a text file (not UTF-8): a scenario is TOML text")]
    NotText {
        /// The path.
        name: String,
    },
    /// A path that names no file.
    #[error("{name}: no such file")]
    NoFile {
        /// The path.
        name: String,
    },
    /// Neither a file nor a built-in scenario.
    #[error("no scenario file or built-in scenario named `{name}` (built-in: {known})")]
    NoScenario {
        /// What was asked for.
        name: String,
        /// The built-in names, comma separated.
        known: String,
    },
    /// Neither a file nor a built-in profile (the message leaves the name
    /// to the caller, who writes it as its override: `--params x: …`).
    #[error("no such file, nor a built-in profile (built-in: {known})")]
    NoProfile {
        /// What was asked for.
        name: String,
        /// The built-in names, comma separated.
        known: String,
    },
    /// The text is read but is not a valid scenario or profile.
    #[error(transparent)]
    Invalid(#[from] super::ScenarioError),
    /// The scenario's `[place]` GeoJSON cannot be read or is refused.
    #[error("{name}: `place.geojson`: {path}: {why}")]
    Place {
        /// The scenario file.
        name: String,
        /// The GeoJSON file, as found.
        path: String,
        /// Why.
        why: String,
    },
    /// The scenario's `[terrain]` DEM cannot be read or is refused.
    #[error("{name}: `terrain.dem`: {path}: {why}")]
    Dem {
        /// The scenario file.
        name: String,
        /// The DEM file, as found.
        path: String,
        /// Why (with the line of the DEM where it is at one).
        why: String,
    },
}

/// A scenario file (read by `files`) or a built-in scenario's file form.
pub fn scenario(name: &str, files: Files<'_>) -> Result<Loaded, SourceError> {
    if let Some(bytes) = files(name) {
        let bytes = bytes.map_err(|why| SourceError::Unreadable {
            name: name.into(),
            why,
        })?;
        let text =
            String::from_utf8(bytes).map_err(|_| SourceError::NotText { name: name.into() })?;
        let mut file = ScenarioFile::from_toml(&text, name)?;
        read_place(&mut file, name, files)?;
        read_dem(&mut file, name, files)?;
        return Ok(Loaded {
            file,
            source: name.to_string(),
            text,
        });
    }
    if let Some(text) = builtin::text(name) {
        return Ok(Loaded {
            file: builtin::file(name)?,
            source: name.to_string(),
            text: text.to_string(),
        });
    }
    if name.ends_with(".toml") || name.contains('/') {
        return Err(SourceError::NoFile { name: name.into() });
    }
    Err(SourceError::NoScenario {
        name: name.into(),
        known: builtin::names(),
    })
}

/// A parameter profile: a file (read by `files`), or a built-in profile's
/// name. The caller names the override it came from (`--params`,
/// `params=`) in front of the message.
pub fn profile(name: &str, files: Files<'_>) -> Result<Profile, SourceError> {
    if let Some(bytes) = files(name) {
        let bytes = bytes.map_err(|why| SourceError::Unreadable {
            name: name.into(),
            why,
        })?;
        let text = String::from_utf8_lossy(&bytes);
        return Ok(Profile::from_toml(&text, name)?);
    }
    if let Some(p) = Profile::builtin(name) {
        return Ok(p?);
    }
    let known: Vec<&str> = profile::BUILTIN.iter().map(|(n, _)| *n).collect();
    Err(SourceError::NoProfile {
        name: name.into(),
        known: known.join(", "),
    })
}

/// The file `rel` beside the scenario file `name` (by `files`): its path,
/// and its text or why it cannot be read.
fn beside(name: &str, rel: &str, files: Files<'_>) -> (String, Result<String, String>) {
    let dir = std::path::Path::new(name)
        .parent()
        .unwrap_or(std::path::Path::new(""));
    let path = dir.join(rel).to_string_lossy().into_owned();
    let text = match files(&path) {
        None => Err("no such file".to_string()),
        Some(bytes) => {
            bytes.and_then(|b| String::from_utf8(b).map_err(|_| "not UTF-8 text".into()))
        }
    };
    (path, text)
}

/// Reads the `[place]` GeoJSON of the scenario file `name` (relative to
/// it, by `files`) into the file itself: the ROI's size, the buildings as
/// obstacles (after the file's own), the frame's centre; `geojson` is then
/// dropped, so the resolved scenario stands alone.
fn read_place(file: &mut ScenarioFile, name: &str, files: Files<'_>) -> Result<(), SourceError> {
    let Some(place) = file.place.as_mut() else {
        return Ok(());
    };
    let Some(rel) = place.geojson.take() else {
        return Ok(());
    };
    let (path, text) = beside(name, &rel, files);
    let fail = |why: String| SourceError::Place {
        name: name.into(),
        path: path.clone(),
        why,
    };
    let text = text.map_err(&fail)?;
    let found = super::place::read_geojson(&text, place.margin_m).map_err(|e| fail(e.0))?;
    let (lon, lat) = found.frame.centre();
    place.centre_lon_deg = Some(lon);
    place.centre_lat_deg = Some(lat);
    place.centre_at_m = Some(found.frame.offset().to_array());
    file.roi.width_m = found.roi[0];
    file.roi.height_m = found.roi[1];
    let first = file.obstacles.len();
    // Heights are flown only in 3D; a 2D scenario keeps its walls.
    let heights = file.altitude.is_some();
    file.obstacles
        .extend(
            found
                .buildings
                .into_iter()
                .enumerate()
                .map(|(k, b)| super::file::ObstacleFile {
                    name: b.name.unwrap_or_else(|| format!("building-{}", first + k)),
                    vertices: b.outline,
                    height_m: b.height_m.filter(|_| heights),
                    top_m: None,
                    floor_m: None,
                }),
        );
    Ok(())
}

/// Reads the `[terrain]` DEM named by `file` (beside the scenario `name`)
/// into its grid.
fn read_dem(file: &mut ScenarioFile, name: &str, files: Files<'_>) -> Result<(), SourceError> {
    let Some(terrain) = file.terrain.as_mut() else {
        return Ok(());
    };
    let Some(rel) = terrain.dem.clone() else {
        return Ok(());
    };
    let (path, text) = beside(name, &rel, files);
    let fail = |why: String| SourceError::Dem {
        name: name.into(),
        path: path.clone(),
        why,
    };
    let text = text.map_err(&fail)?;
    let grid = crate::world::dem::read_esri_ascii(&text).map_err(|e| fail(e.to_string()))?;
    terrain.grid = Some(grid);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn none(_: &str) -> Option<Result<Vec<u8>, String>> {
        None
    }

    #[test]
    fn a_name_is_a_file_first_then_a_built_in() {
        let mine =
            |n: &str| (n == "paper-two-obstacles").then(|| Ok(b"name = \"mine\"\n".to_vec()));
        assert_eq!(
            scenario("paper-two-obstacles", &mine).unwrap().file.name,
            "mine"
        );
        assert_eq!(
            scenario("paper-two-obstacles", &none).unwrap().file.name,
            "paper-two-obstacles"
        );
        let e = scenario("nope", &none).unwrap_err().to_string();
        assert!(
            e.contains("built-in: ") && e.contains("paper-five-obstacles"),
            "{e}"
        );
        assert_eq!(
            scenario("a/b.toml", &none).unwrap_err().to_string(),
            "a/b.toml: no such file"
        );
        let bad = |_: &str| Some(Ok(vec![0xff, 0xfe]));
        assert!(
            scenario("x", &bad)
                .unwrap_err()
                .to_string()
                .contains("not UTF-8")
        );
        let denied = |_: &str| Some(Err("permission denied".to_string()));
        assert_eq!(
            scenario("x", &denied).unwrap_err().to_string(),
            "cannot read x: permission denied"
        );
        assert!(profile("article", &none).is_ok());
        assert!(
            profile("nope", &none)
                .unwrap_err()
                .to_string()
                .contains("nor a built-in profile")
        );
    }
}
