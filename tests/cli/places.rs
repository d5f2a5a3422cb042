//! Real places: a scenario whose ROI and buildings come from GeoJSON, flown,
//! and its paths exported in longitude and latitude; their bad inputs.

use crate::common::{output, surveil, tmp};
use std::path::Path;
use surveil_core::world::geo::LocalFrame;

/// The core's sample city (an ROI feature, a tower, a MultiPolygon, a point).
fn city_geojson() -> String {
    let root = env!("CARGO_MANIFEST_DIR");
    std::fs::read_to_string(format!(
        "{root}/crates/core/src/scenario/place/city.geojson"
    ))
    .unwrap()
}

/// The JSON file `name` in `dir`.
fn json(dir: &Path, name: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join(name)).unwrap()).unwrap()
}

/// Flies `city.toml` in `dir` headless, its paths exported to `p.geojson`,
/// with the `extra` flags.
fn fly_city(dir: &Path, extra: &[&str]) {
    let mut args = vec![
        "run",
        "city.toml",
        "--no-viz",
        "-q",
        "--export-paths",
        "p.geojson",
    ];
    args.extend_from_slice(extra);
    surveil(dir, &args);
}

fn write_city(dir: &Path, geojson: &str, place: &str) {
    std::fs::create_dir_all(dir.join("maps")).unwrap();
    std::fs::write(dir.join("maps/city.geojson"), geojson).unwrap();
    std::fs::write(
        dir.join("city.toml"),
        format!("name = \"city\"\nduration_s = 120\n\n[place]\n{place}\n"),
    )
    .unwrap();
}

#[test]
fn a_city_from_geojson_is_flown_and_its_paths_exported_in_longitude_and_latitude() {
    let d = tmp("places");
    write_city(&d, &city_geojson(), "geojson = \"maps/city.geojson\"");
    fly_city(&d, &["--metrics", "m.json"]);
    assert_eq!(json(&d, "m.json")["collisions"], 0);
    let g = json(&d, "p.geojson");
    let header = &g["surveil"];
    let at = header["centre_at_m"].as_array().unwrap();
    let frame = LocalFrame::new(
        header["centre_lon_deg"].as_f64().unwrap(),
        header["centre_lat_deg"].as_f64().unwrap(),
        glam::DVec2::new(at[0].as_f64().unwrap(), at[1].as_f64().unwrap()),
    )
    .unwrap();
    let features = g["features"].as_array().unwrap();
    assert_eq!(features.len(), 6, "a LineString per UAV");
    // The scenario as the binary read it: its starts, in metres.
    let loaded =
        surveil_core::scenario::source::scenario(d.join("city.toml").to_str().unwrap(), &|p| {
            std::fs::read(p).ok().map(Ok)
        })
        .unwrap();
    let sc = surveil_core::Scenario::from_file(&loaded.file, "city.toml").unwrap();
    assert_eq!(
        sc.world().obstacles.len(),
        3,
        "the tower and the MultiPolygon's two parts"
    );
    for (k, f) in features.iter().enumerate() {
        assert_eq!(f["geometry"]["type"], "LineString");
        assert_eq!(f["properties"]["uav"], k);
        let coords = f["geometry"]["coordinates"].as_array().unwrap();
        let times = f["properties"]["t_s"].as_array().unwrap();
        assert_eq!(
            (coords.len(), times.len()),
            (121, 121),
            "every sim second, 0 to 120 s"
        );
        assert_eq!(times[120], 120.0);
        // The first position, back in metres, is the UAV's start (9 decimals of a degree: 0.1 mm).
        let (lon, lat) = (
            coords[0][0].as_f64().unwrap(),
            coords[0][1].as_f64().unwrap(),
        );
        let back = frame.to_local(lon, lat);
        let start = sc.starts()[k];
        assert!(
            back.distance(glam::DVec2::new(start.x, start.y)) < 0.01,
            "UAV {k}: {back}"
        );
        // Every position lies about the city (within a kilometre of its centre).
        for c in coords {
            let p = frame.to_local(c[0].as_f64().unwrap(), c[1].as_f64().unwrap());
            assert!(p.distance(frame.offset()) < 1500.0, "UAV {k} at {p}");
        }
    }
}

#[test]
fn bad_places_are_refused_with_the_file_and_the_line() {
    let d = tmp("places-bad");
    let run = |args: &[&str]| {
        let o = output(&d, args);
        assert!(!o.status.success(), "{args:?} succeeded");
        String::from_utf8_lossy(&o.stderr).into_owned()
    };
    let e = run(&[
        "run",
        "paper-two-obstacles",
        "--no-viz",
        "-q",
        "--export-paths",
        "p.geojson",
    ]);
    assert!(
        e.contains("--export-paths p.geojson: the scenario has no place on the Earth"),
        "{e}"
    );
    assert!(!d.join("p.geojson").exists());

    write_city(
        &d,
        &city_geojson().replacen("46.947]", "146.947]", 1),
        "geojson = \"maps/city.geojson\"",
    );
    let e = run(&["run", "city.toml", "--no-viz", "-q"]);
    assert!(
        e.contains("city.toml: `place.geojson`: maps/city.geojson: latitude 146.947°")
            && e.contains("line 7"),
        "{e}"
    );

    write_city(&d, &city_geojson(), "geojson = \"maps/town.geojson\"");
    let e = run(&["run", "city.toml", "--no-viz", "-q"]);
    assert!(e.contains("maps/town.geojson: no such file"), "{e}");

    write_city(&d, &city_geojson(), "centre_lat_deg = 46.9");
    let e = run(&["run", "city.toml", "--no-viz", "-q"]);
    assert!(
        e.contains("`place.centre_lon_deg`: missing: set both or neither"),
        "{e}"
    );

    write_city(
        &d,
        &city_geojson(),
        "centre_lon_deg = 7.4\ncentre_lat_deg = 91",
    );
    let e = run(&["run", "city.toml", "--no-viz", "-q"]);
    assert!(
        e.contains("city.toml:6: `place.centre_lat_deg`: latitude 91°"),
        "{e}"
    );
}

#[test]
fn a_scenario_in_metres_with_a_centre_exports_its_paths_too() {
    let d = tmp("places-centre");
    write_city(&d, "{}", "centre_lon_deg = -70.67\ncentre_lat_deg = -33.45");
    fly_city(&d, &["--duration", "30"]);
    let g = json(&d, "p.geojson");
    let first = &g["features"][0]["geometry"]["coordinates"][0];
    // Santiago: the default 2 km ROI's west side is about a kilometre west of the centre.
    let (lon, lat) = (first[0].as_f64().unwrap(), first[1].as_f64().unwrap());
    assert!(
        (lon + 70.67 + 0.0105).abs() < 0.002 && (lat + 33.45).abs() < 0.01,
        "{lon}, {lat}"
    );
}
