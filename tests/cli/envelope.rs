//! `surveil envelope`: a small grid of wind, turbulence, loss and latency
//! flown through the sweep queue, or its shards merged and read, gives the
//! same report; each run's line names its air and links.

use super::common;

#[test]
fn the_envelope_reads_a_sweeps_shards_merged_as_it_flies_them() {
    let dir = common::tmp("envelope-shards");
    let grid = "scenarios = [\"paper-two-obstacles\"]\nschemes = [\"quarter\"]\n\
                wind = [0.0, 12.0]\nturbulence = [\"severe\"]\nloss = [0.0, 0.5]\n\
                latency = [2.0]\nseeds = [1, 2]\nduration = 600.0\n";
    common::sweep_shards_merged(&dir, grid);
    let lines = std::fs::read_to_string(dir.join("all.jsonl")).unwrap();
    let first: serde_json::Value = serde_json::from_str(lines.lines().next().unwrap()).unwrap();
    assert_eq!(
        (
            &first["wind_mps"],
            &first["turbulence"],
            &first["loss"],
            &first["latency_s"]
        ),
        (
            &serde_json::json!(0.0),
            &serde_json::json!("severe"),
            &serde_json::json!(0.0),
            &serde_json::json!(2.0)
        )
    );
    assert!(first["messages_sent"].as_u64().unwrap() > 0);
    let read = common::read_as_flown(&dir, "envelope", "ENVELOPE.md");
    assert!(read.contains("4 cells, 8 runs."), "{read}");
    assert!(
        read.contains("| scheme | turbulence | 0 m/s | 12 m/s |"),
        "{read}"
    );
    assert!(read.contains("| quarter | severe | "), "{read}");
    let csv = std::fs::read_to_string(dir.join("read/envelope.csv")).unwrap();
    assert_eq!(csv.lines().count(), 5, "{csv}");
    assert!(
        csv.lines()
            .nth(4)
            .unwrap()
            .starts_with("quarter,12,severe,0.5,2,2,"),
        "{csv}"
    );
    assert!(dir.join("read/envelope.png").exists());
}

#[test]
fn a_wind_as_fast_as_the_cruise_airspeed_stops_the_envelope_before_it_flies() {
    let dir = common::tmp("envelope-bad");
    std::fs::write(
        dir.join("grid.toml"),
        "schemes = [\"quarter\"]\nwind = [3.0, 20.0]\n",
    )
    .unwrap();
    let out = common::output(
        &dir,
        &["envelope", "--grid", "grid.toml", "--out", "e", "-q"],
    );
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("wind.speed_mps") && err.contains("run 1"),
        "{err}"
    );
    assert!(!dir.join("e/runs.jsonl").exists());
}
