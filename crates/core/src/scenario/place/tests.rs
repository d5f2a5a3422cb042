use super::*;

/// A small city: an ROI of about 1 km × 800 m and two buildings, one a
/// MultiPolygon, and a point, as an OpenStreetMap export would write them
/// (the command line's tests fly it).
fn city() -> String {
    include_str!("city.geojson").to_string()
}

#[test]
fn a_city_is_read_into_local_metres_about_the_rois_centre() {
    let p = read_geojson(&city(), 50.0).unwrap();
    // 0.013° of longitude at 46.95° N is about 990 m; 0.007° of latitude about 778 m.
    let [w, h] = p.roi;
    assert!(
        (w - (990.0 + 100.0)).abs() < 5.0 && (h - (778.0 + 100.0)).abs() < 5.0,
        "{w} × {h}"
    );
    assert_eq!(
        p.buildings.len(),
        3,
        "the tower and the MultiPolygon's two; no bench, no ROI"
    );
    assert_eq!(p.buildings[0].name.as_deref(), Some("tower"));
    assert_eq!(
        p.buildings[0].outline.len(),
        4,
        "the closing repeat dropped"
    );
    assert_eq!(p.buildings[1].outline.len(), 3);
    // The ROI's corner is at (margin, margin) and its centre where the frame says.
    let sw = p.frame.to_local(7.440, 46.945);
    assert!(
        (sw.x - 50.0).abs() < 3.0 && (sw.y - 50.0).abs() < 1.0,
        "{sw}"
    );
    let [x, y] = p.buildings[0].outline[0];
    let back = p.frame.to_lon_lat(DVec2::new(x, y));
    assert!(
        (back.0 - 7.445).abs() < 1e-9 && (back.1 - 46.947).abs() < 1e-9,
        "{back:?}"
    );
    // Without an ROI feature, the polygons' own extent.
    let no_roi = city().replace(r#""surveil": "roi""#, r#""surveil": "park""#);
    assert!(read_geojson(&no_roi, 0.0).unwrap().buildings.len() == 4);
}

#[test]
fn a_bad_file_is_refused_at_its_line_or_its_feature() {
    let cases = [
        (city().replace("[7.445, 46.947], [7.446", "[7.445, 96.947], [7.446"), "line 7", "latitude 96.947°"),
        (city().replace("[7.445, 46.947], [7.446", "[7.445], [7.446"), "line 7", "got 1 numbers"),
        (city().replace(r#""FeatureCollection""#, r#""Feature""#), "", "a FeatureCollection is read"),
        (city().replace("[7.4495, 46.950]", "[7.449, 46.949]"), "", "features[2]: a ring of 2 distinct positions"),
        (city().replace(r#""features": ["#, r#""features": [,"#), "line 3", "expected value"),
        (
            city().replace(
                "[[[7.445, 46.947], [7.446, 46.947], [7.446, 46.948], [7.445, 46.948], [7.445, 46.947]]]",
                "[7.445, 46.947]",
            ),
            "",
            "features[1]: a Polygon needs rings",
        ),
    ];
    for (text, line, why) in cases {
        let e = read_geojson(&text, 50.0).unwrap_err().to_string();
        assert!(
            e.contains(why) && e.contains(line),
            "{why:?} / {line:?} not in {e:?}"
        );
    }
    let e = read_geojson(r#"{"type": "FeatureCollection", "features": []}"#, 0.0).unwrap_err();
    assert!(e.0.contains("no Polygon"), "{e}");
}
