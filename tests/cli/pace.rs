//! `--pace`: a paced run and a paced compare fly to the end and say so, and
//! a bad pace is refused. That a pace takes its wall time, that a pause
//! stops the sim and `+` doubles the pace is tested exactly in the core, on
//! a mock clock (`crates/core/src/driver/tests.rs`): nothing here measures time.

use crate::common;

#[test]
fn a_paced_run_and_compare_fly_to_the_end_and_a_bad_pace_is_refused() {
    let dir = common::tmp("cli-pace");
    for command in ["run", "compare"] {
        let out = common::output(
            &dir,
            &[
                command,
                "--pace",
                "1000",
                "--duration",
                "60",
                "--no-viz",
                "--metrics",
                "m.json",
            ],
        );
        assert!(out.status.success(), "{command}: {out:?}");
        // run: one JSON object; compare: one JSON line per scheme. Each flown to 60 s.
        let text = std::fs::read_to_string(dir.join("m.json")).unwrap();
        let runs: Vec<serde_json::Value> = match serde_json::from_str(&text) {
            Ok(one) => vec![one],
            Err(_) => text
                .lines()
                .map(|l| serde_json::from_str(l).unwrap())
                .collect(),
        };
        assert_eq!(runs.len(), if command == "run" { 1 } else { 5 }, "{text}");
        for m in runs {
            assert_eq!(m["duration_s"], 60.0, "{command}: {m}");
            assert_eq!(m["interrupted"], false, "{command}: {m}");
        }
        assert!(!text.is_empty(), "{command}");
    }
    for bad in ["0", "fast", "1e9"] {
        let out = common::output(&dir, &["run", "--pace", bad, "--no-viz"]);
        assert_eq!(out.status.code(), Some(2), "--pace {bad}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("is not a pace"),
            "--pace {bad}"
        );
    }
}
