//! `compare`: every scheme under its own root, the overlay plots' series and
//! the summary panel, in one recording (memory sink); and the command line.

use crate::common;
use surveil_core::named::Named;

use rerun::log::{Chunk, LogMsg};
use std::collections::BTreeSet;
use surveil::experiments::compare::{CompareOptions, DEFAULT_SCHEMES, compare};
use surveil::viz::VizOptions;

#[test]
fn a_short_comparison_logs_every_scheme_root_and_the_summary() {
    let sc = common::scenario("paper-two-obstacles", |f| f.duration_s = 120.0);
    let (rec, storage) = rerun::RecordingStreamBuilder::new("surveil-test")
        .memory()
        .unwrap();
    let opts = CompareOptions {
        viz: VizOptions::default(),
        pace: surveil_core::driver::Pace::Max,
        control: None,
    };
    let rows = compare(&sc, &DEFAULT_SCHEMES, Some(&rec), &opts, &|| false).unwrap();
    assert_eq!(rows.len(), DEFAULT_SCHEMES.len());
    assert!(DEFAULT_SCHEMES.contains(&surveil::Scheme::AgeSeeking));
    for (row, s) in rows.iter().zip(DEFAULT_SCHEMES) {
        assert_eq!(row.run.scheme, s.name());
    }
    rec.flush_blocking().unwrap();
    let mut paths = BTreeSet::new();
    let mut blueprint_rows = 0;
    for msg in storage.take() {
        let LogMsg::ArrowMsg(store, arrow) = &msg else {
            continue;
        };
        let chunk = Chunk::from_arrow_msg(arrow).unwrap();
        if store.is_blueprint() {
            blueprint_rows += chunk.num_rows();
            continue;
        }
        paths.insert(chunk.entity_path().to_string());
    }
    assert!(blueprint_rows > 0, "a blueprint was sent");
    for s in DEFAULT_SCHEMES {
        for rel in [
            "world/uavs",
            "world/paths",
            "metrics/coverage",
            "metrics/sensed_area_m2",
        ] {
            let p = format!("/{}/{rel}", s.name());
            assert!(paths.contains(&p), "{p} missing");
        }
    }
    assert!(paths.contains("/summary"));
    assert!(paths.contains("/cell-based/world/targets"));
}

#[test]
fn compare_runs_from_the_command_line_and_checks_its_flags() {
    let dir = common::tmp("compare");
    let args = "compare --schemes quarter,cell-based --duration 60 --metrics m.jsonl";
    let out = common::surveil(&dir, &args.split(' ').collect::<Vec<_>>());
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(
        table.contains("| quarter |") && table.contains("| cell-based |"),
        "{table}"
    );
    assert!(dir.join("compare.rrd").metadata().unwrap().len() > 10_000);
    let lines = std::fs::read_to_string(dir.join("m.jsonl")).unwrap();
    assert_eq!(lines.lines().count(), 2);
    let bad = std::process::Command::new(common::bin())
        .args(["compare", "--schemes", "quarter,spiral", "--no-viz"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("unknown scheme `spiral`"));
}

#[test]
fn compare_flies_the_default_schemes_age_seeking_among_them() {
    let dir = common::tmp("compare-default");
    common::surveil(
        &dir,
        &[
            "compare",
            "--duration",
            "60",
            "--no-viz",
            "-q",
            "--metrics",
            "m.jsonl",
        ],
    );
    let lines = std::fs::read_to_string(dir.join("m.jsonl")).unwrap();
    let flown: Vec<String> = lines
        .lines()
        .map(|l| {
            serde_json::from_str::<serde_json::Value>(l).unwrap()["scheme"]
                .as_str()
                .unwrap()
                .to_string()
        })
        .collect();
    let want: Vec<String> = DEFAULT_SCHEMES
        .iter()
        .map(|s| s.name().to_string())
        .collect();
    assert_eq!(flown, want);
    assert!(flown.iter().any(|s| s == "age-seeking"), "{flown:?}");
}
