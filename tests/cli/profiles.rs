//! The default profile from the command line: `surveil run` with no flags
//! flies the fitted `article` profile, and `--params reconstruction` flies
//! the first reconstruction, each equal to the model's pinned paper run of
//! the default scenario (two obstacles, 6 UAVs, composite: the sixth line of
//! each of `crates/core/tests/expected/paper_runs*.jsonl`).

use crate::common;
use serde_json::Value;

const RECONSTRUCTION: &str = include_str!("../../crates/core/tests/expected/paper_runs.jsonl");
const ARTICLE: &str = include_str!("../../crates/core/tests/expected/paper_runs_article.jsonl");

/// Keys that differ between runs of one model (timing, and the debug events
/// the pinned files do not compare).
const UNCOMPARED: [&str; 3] = ["wall_time_s", "uav_steps_per_s", "events"];

/// The pinned line of the default scenario in `expected`.
fn pinned(expected: &str) -> serde_json::Map<String, Value> {
    let line = expected.lines().nth(5).unwrap();
    let v: Value = serde_json::from_str(line).unwrap();
    assert_eq!(
        (&v["scenario"], &v["scheme"], &v["uavs"]),
        (
            &Value::from("paper-two-obstacles"),
            &Value::from("composite"),
            &Value::from(6)
        ),
    );
    v.as_object().unwrap().clone()
}

fn run(dir: &std::path::Path, extra: &[&str]) -> serde_json::Map<String, Value> {
    let mut args = vec!["run", "--no-viz", "-q", "--metrics", "m.json"];
    args.extend_from_slice(extra);
    common::surveil(dir, &args);
    let text = std::fs::read_to_string(dir.join("m.json")).unwrap();
    serde_json::from_str::<Value>(&text)
        .unwrap()
        .as_object()
        .unwrap()
        .clone()
}

fn assert_same(got: &serde_json::Map<String, Value>, want: &serde_json::Map<String, Value>) {
    for (k, v) in want {
        if UNCOMPARED.contains(&k.as_str()) {
            continue;
        }
        assert_eq!(got.get(k), Some(v), "{k}");
    }
}

#[test]
fn run_flies_the_article_profile_and_params_reconstruction_the_first_reconstruction() {
    let dir = common::tmp("profiles");
    let default = run(&dir, &[]);
    assert_same(&default, &pinned(ARTICLE));
    assert_same(&run(&dir, &["--params", "article"]), &default);
    let recon = run(&dir, &["--params", "reconstruction"]);
    assert_same(&recon, &pinned(RECONSTRUCTION));
    assert_ne!(recon["speed_mps"], default["speed_mps"]);
}
