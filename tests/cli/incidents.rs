//! Incidents from the command line: `--lose` and the incident built-ins,
//! with what the metrics JSON says of them.

use crate::common;

#[test]
fn losing_a_uav_of_the_paper_run_from_the_command_line() {
    let dir = common::tmp("incidents-cli");
    common::surveil(
        &dir,
        &[
            "run",
            "--lose",
            "2@1200",
            "--no-viz",
            "-q",
            "--metrics",
            "m.json",
        ],
    );
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("m.json")).unwrap()).unwrap();
    assert_eq!(m["uavs_lost"], 1);
    assert_eq!(m["collisions"], 0);
    assert_eq!(m["incursions"], 0);
    assert_eq!(m["incidents"][0]["kind"], "lose");
    assert_eq!(m["incidents"][0]["at_s"].as_f64(), Some(1200.0));
    let (before, after) = (&m["incidents"][0]["before"], &m["incidents"][0]["after"]);
    assert_eq!(
        (before["uavs"].as_u64(), after["uavs"].as_u64()),
        (Some(6), Some(5))
    );
    // One fewer disk: less area sensed at once.
    assert!(after["sensed_area_mean_m2"].as_f64() < before["sensed_area_mean_m2"].as_f64());
    for name in ["incident-loss", "incident-no-fly"] {
        let out = common::surveil(
            &dir,
            &["run", name, "--no-viz", "-q", "--metrics", "n.json"],
        );
        assert!(out.status.success());
        let m: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("n.json")).unwrap()).unwrap();
        assert_eq!(
            (m["collisions"].as_u64(), m["incursions"].as_u64()),
            (Some(0), Some(0)),
            "{name}"
        );
        assert!(!m["incidents"].as_array().unwrap().is_empty(), "{name}");
    }
}
