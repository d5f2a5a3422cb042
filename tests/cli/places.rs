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

/// The local frame an exported paths file names in its `surveil` member.
fn frame_of(g: &serde_json::Value) -> LocalFrame {
    let header = &g["surveil"];
    let at = header["centre_at_m"].as_array().unwrap();
    LocalFrame::new(
        header["centre_lon_deg"].as_f64().unwrap(),
        header["centre_lat_deg"].as_f64().unwrap(),
        glam::DVec2::new(at[0].as_f64().unwrap(), at[1].as_f64().unwrap()),
    )
    .unwrap()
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
    let frame = frame_of(&g);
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
        assert_eq!(coords[0].as_array().unwrap().len(), 2, "no height in 2D");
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

#[test]
fn a_city_flown_at_altitude_takes_its_heights_and_exports_them() {
    let d = tmp("places-3d");
    write_city(
        &d,
        &city_geojson(),
        "geojson = \"maps/city.geojson\"\n\n[altitude]\nmax_alt_m = 120.0",
    );
    fly_city(&d, &["--metrics", "m.json"]);
    let m = json(&d, "m.json");
    assert_eq!(
        (m["collisions"].as_u64(), m["terrain_contacts"].as_u64()),
        (Some(0), Some(0))
    );
    let loaded =
        surveil_core::scenario::source::scenario(d.join("city.toml").to_str().unwrap(), &|p| {
            std::fs::read(p).ok().map(Ok)
        })
        .unwrap();
    let heights: Vec<Option<f64>> = loaded.file.obstacles.iter().map(|o| o.height_m).collect();
    assert_eq!(
        heights,
        [Some(60.0), Some(6.0), Some(6.0)],
        "`height`, and 2 levels of 3 m"
    );
    let sc = surveil_core::Scenario::from_file(&loaded.file, "city.toml").unwrap();
    let air = sc.air().unwrap();
    let tops: Vec<f64> = air.volumes.iter().take(3).map(|v| v.top).collect();
    assert_eq!(tops, [60.0, 6.0, 6.0], "on level ground");
    let g = json(&d, "p.geojson");
    let frame = frame_of(&g);
    for (k, f) in g["features"].as_array().unwrap().iter().enumerate() {
        let coords = f["geometry"]["coordinates"].as_array().unwrap();
        for c in coords {
            let c = c.as_array().unwrap();
            assert_eq!(c.len(), 3, "longitude, latitude and height");
            let z = c[2].as_f64().unwrap();
            assert!((30.0..=120.0).contains(&z), "UAV {k} at {z} m");
        }
        // The first position: the start, at the cruise height over level ground.
        let first = coords[0].as_array().unwrap();
        let back = frame.to_local(first[0].as_f64().unwrap(), first[1].as_f64().unwrap());
        let start = sc.starts()[k];
        assert!(
            back.distance(glam::DVec2::new(start.x, start.y)) < 0.01,
            "UAV {k}: {back}"
        );
        assert_eq!(first[2].as_f64(), Some(60.0));
    }
}

/// An ESRI ASCII grid of 11 × 11 posts 50 m apart over a 500 m square, a
/// hill of `peak` m in its middle.
fn hill_asc(peak: f64) -> String {
    let mut text = String::from("ncols 11\nnrows 11\nxllcorner -25\nyllcorner -25\ncellsize 50\n");
    for j in (0..11).rev() {
        let row: Vec<String> = (0..11)
            .map(|i| {
                let (dx, dy) = (i as f64 - 5.0, j as f64 - 5.0);
                format!("{:.1}", peak * (-(dx * dx + dy * dy) / 8.0).exp())
            })
            .collect();
        text += &(row.join(" ") + "\n");
    }
    text
}

#[test]
fn a_dem_beside_the_scenario_is_flown_over_and_a_bad_one_is_refused_at_its_line() {
    let d = tmp("dem");
    let scenario = "name = \"dem\"\nduration_s = 600\n[roi]\nwidth_m = 500.0\nheight_m = 500.0\n\
                    [swarm]\nuavs = 2\n[altitude]\n[terrain]\ndem = \"ground/hill.asc\"\n";
    std::fs::create_dir_all(d.join("ground")).unwrap();
    std::fs::write(d.join("dem.toml"), scenario).unwrap();
    std::fs::write(d.join("ground/hill.asc"), hill_asc(80.0)).unwrap();
    surveil(
        &d,
        &["run", "dem.toml", "--no-viz", "-q", "--metrics", "m.json"],
    );
    let m = json(&d, "m.json");
    assert_eq!(m["terrain_contacts"], 0);
    assert!(
        m["min_agl_m"].as_f64().unwrap() >= 30.0,
        "{}",
        m["min_agl_m"]
    );
    let loaded =
        surveil_core::scenario::source::scenario(d.join("dem.toml").to_str().unwrap(), &|p| {
            std::fs::read(p).ok().map(Ok)
        })
        .unwrap();
    let sc = surveil_core::Scenario::from_file(&loaded.file, "dem.toml").unwrap();
    let peak = sc
        .air()
        .unwrap()
        .terrain
        .height_at(glam::DVec2::new(250.0, 250.0));
    assert_eq!(peak, 80.0, "the file's ground, its middle post");

    let refused = |asc: &str, says: &str| {
        std::fs::write(d.join("ground/hill.asc"), asc).unwrap();
        let o = output(&d, &["run", "dem.toml", "--no-viz", "-q"]);
        let e = String::from_utf8_lossy(&o.stderr).into_owned();
        assert!(!o.status.success() && e.contains(says), "{says}: {e}");
    };
    let good = hill_asc(80.0);
    refused(
        &good.replacen("ncols 11", "ncols eleven", 1),
        "dem.toml: `terrain.dem`: ground/hill.asc: line 1:",
    );
    let short: Vec<&str> = good.lines().collect();
    let mut rows = short.clone();
    let cut = rows[8].rsplit_once(' ').unwrap().0.to_string();
    rows[8] = &cut;
    refused(&(rows.join("\n") + "\n"), "line 9:");
    refused(&good.replacen("0.0 ", "nan ", 1), "line ");
    refused(
        &good.replacen("cellsize 50", "cellsize 40", 1),
        "does not cover the ROI",
    );
    std::fs::remove_file(d.join("ground/hill.asc")).unwrap();
    let o = output(&d, &["run", "dem.toml", "--no-viz", "-q"]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("ground/hill.asc: no such file"));
}
