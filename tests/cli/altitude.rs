//! The commands on scenarios at altitude (docs/MODEL.md §9b): `compare`,
//! `sweep`, `size` and groups fly them, and their outputs carry the 3D
//! metrics.

use crate::common::{surveil, tmp};

fn lines(path: &std::path::Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn compare_sweep_size_and_groups_fly_at_altitude() {
    let d = tmp("altitude");
    surveil(
        &d,
        &[
            "compare",
            "hills",
            "--duration",
            "300",
            "--no-viz",
            "-q",
            "--metrics",
            "c.jsonl",
        ],
    );
    let runs = lines(&d.join("c.jsonl"));
    assert!(runs.len() >= 3, "one line per scheme");
    for r in &runs {
        assert_eq!(r["terrain_contacts"], 0, "{}", r["scheme"]);
        assert!(r["min_agl_m"].as_f64().unwrap() >= 30.0);
    }
    surveil(
        &d,
        &[
            "sweep",
            "city",
            "debug-ridge",
            "--schemes",
            "quarter",
            "--duration",
            "300",
            "-q",
            "--out",
            "s.jsonl",
        ],
    );
    let runs = lines(&d.join("s.jsonl"));
    assert_eq!(runs.len(), 2);
    assert!(runs.iter().all(|r| r["occluded_fraction"].is_number()));
    surveil(
        &d,
        &[
            "size",
            "city",
            "--target",
            "coverage>=0.5@600",
            "--seeds",
            "2",
            "--max-uavs",
            "4",
            "--duration",
            "600",
            "--out",
            "sizing",
            "-q",
        ],
    );
    assert!(d.join("sizing/size.csv").exists());
    std::fs::write(
        d.join("groups.toml"),
        "name = \"hills-groups\"\nduration_s = 300\n[swarm]\nuavs = 6\n[split]\ngroups = 2\n\
         [altitude]\n[terrain]\nrelief = \"hills\"\n[camera]\n",
    )
    .unwrap();
    surveil(
        &d,
        &[
            "run",
            "groups.toml",
            "--no-viz",
            "-q",
            "--metrics",
            "g.json",
        ],
    );
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("g.json")).unwrap()).unwrap();
    assert_eq!(m["groups"].as_array().unwrap().len(), 2);
    assert_eq!(
        (m["collisions"].as_u64(), m["terrain_contacts"].as_u64()),
        (Some(0), Some(0))
    );
}
