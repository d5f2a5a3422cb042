//! Large swarms from the command line: `--threads` changes no metric, and
//! `bench` prints its table and rejects bad sizes.

use crate::common;

/// `surveil run --threads`: the same metrics on one thread and on two.
#[test]
fn run_threads_flag_does_not_change_the_metrics() {
    let dir = common::tmp("scale-threads");
    let metrics = |threads: &str| {
        let file = format!("m{threads}.json");
        let args = "run stress-10k --uavs 1000 --duration 10 --no-viz -q --metrics";
        let mut args: Vec<&str> = args.split(' ').collect();
        args.extend([&file, "--threads", threads]);
        common::surveil(&dir, &args);
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join(&file)).unwrap()).unwrap();
        surveil_core::metrics::without_timing(v)
    };
    let one = metrics("1");
    assert_eq!(one["uavs"], 1000);
    assert_eq!(one, metrics("2"));
}

/// `surveil bench` prints a row per size, coverage setting and thread count.
#[test]
fn bench_prints_its_table_and_rejects_bad_sizes() {
    let args = "bench --sizes 6,100 --threads 1,2 --seconds 0.01 -q";
    let out = common::surveil(&std::env::temp_dir(), &args.split(' ').collect::<Vec<_>>());
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(
        table.contains("| UAVs | coverage | threads | UAV-steps/s |"),
        "{table}"
    );
    let rows = table
        .lines()
        .filter(|l| l.starts_with("| 6 ") || l.starts_with("| 100 "))
        .count();
    assert_eq!(rows, 2 * 2 * 2, "{table}");
    assert!(table.contains("| 100 | off | 2 |"), "{table}");
    let bad = std::process::Command::new(common::bin())
        .args(["bench", "--sizes", "0"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--sizes"));
}

/// `bench --executor` runs the same swarm on each executor: the pool, a
/// scoped thread per chunk, and a rayon pool, each split in two (800 UAVs).
#[test]
fn bench_measures_every_executor() {
    for executor in ["threads", "scoped", "rayon"] {
        let out = std::process::Command::new(common::bin())
            .args([
                "bench",
                "--sizes",
                "800",
                "--threads",
                "2",
                "--coverage",
                "on",
            ])
            .args(["--seconds", "0.05", "--executor", executor, "-q"])
            .output()
            .unwrap();
        let table = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{executor}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(table.contains("| 800 | on | 2 |"), "{executor}: {table}");
    }
}

/// `stress-10k` flies as a mission of groups: with 1,000 UAVs its 100 groups
/// of 10 fly 300 s with no collision and no incursion, and every group's
/// square is being covered (the whole 10,000: docs/PERFORMANCE.md's run).
#[test]
fn stress_flies_as_groups_safely_covering_every_square() {
    let dir = common::tmp("scale-groups");
    let args = "run stress-10k --uavs 1000 --duration 300 --no-viz -q --metrics m.json";
    common::surveil(&dir, &args.split(' ').collect::<Vec<_>>());
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("m.json")).unwrap()).unwrap();
    assert_eq!(m["collisions"], 0);
    assert_eq!(m["incursions"], 0);
    let groups = m["groups"].as_array().unwrap();
    assert_eq!(groups.len(), 100);
    for g in groups {
        assert_eq!(g["uavs"], 10, "{g}");
        assert!(g["coverage_final"].as_f64().unwrap() > 0.1, "{g}");
    }
}
