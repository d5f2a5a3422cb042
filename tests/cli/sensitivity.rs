//! `surveil sensitivity`: a small study writes its design, runs, table and
//! charts; shards analysed with `--from` give the very table one process
//! gives; a bad study is refused with its reason.

use crate::common;

const SPEC: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/studies/small.toml");

#[test]
fn a_small_study_screens_its_parameters_and_shards_agree() {
    let dir = common::tmp("sensitivity");
    common::surveil(&dir, &["sensitivity", SPEC, "--out", "one", "-q"]);
    for f in [
        "design.csv",
        "runs.jsonl",
        "outputs.csv",
        "sensitivity.md",
        "sensitivity.csv",
        "coverage.png",
    ] {
        assert!(dir.join("one").join(f).exists(), "{f}");
    }
    let table = std::fs::read_to_string(dir.join("one/sensitivity.csv")).unwrap();
    // Two metrics × three parameters, and the design's 4 × (3 + 1) points × 2 runs flown.
    assert_eq!(table.lines().count(), 1 + 2 * 3, "{table}");
    let runs = std::fs::read_to_string(dir.join("one/runs.jsonl")).unwrap();
    assert_eq!(runs.lines().count(), 4 * 4 * 2);
    for k in ["1/2", "2/2"] {
        common::surveil(
            &dir,
            &["sensitivity", SPEC, "--out", "sh", "--shard", k, "-q"],
        );
    }
    common::surveil(
        &dir,
        &[
            "sensitivity",
            SPEC,
            "--out",
            "sh",
            "--from",
            "sh/runs-1.jsonl",
            "sh/runs-2.jsonl",
            "-q",
        ],
    );
    let sharded = std::fs::read_to_string(dir.join("sh/sensitivity.csv")).unwrap();
    assert_eq!(table, sharded);
    // One shard alone is not the study.
    let out = common::output(
        &dir,
        &[
            "sensitivity",
            SPEC,
            "--out",
            "sh",
            "--from",
            "sh/runs-1.jsonl",
        ],
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("runs are missing"));
}

#[test]
fn a_parameter_outside_the_model_is_refused() {
    let dir = common::tmp("sensitivity-bad");
    let spec = std::fs::read_to_string(SPEC)
        .unwrap()
        .replace("key = \"fields.goal_gain\"", "key = \"roi.width_m\"");
    std::fs::write(dir.join("bad.toml"), spec).unwrap();
    let out = common::output(&dir, &["sensitivity", "bad.toml", "-q"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("parameter `roi.width_m`: not a section of the model's parameters"),
        "{err}"
    );
}

#[test]
fn the_slurm_job_array_and_its_analysis_give_the_same_screening() {
    let dir = common::tmp("sensitivity-sbatch");
    common::surveil(&dir, &["sensitivity", SPEC, "--out", "one", "-q"]);
    let out = common::surveil(
        &dir,
        &[
            "sensitivity",
            SPEC,
            "--sbatch",
            "3",
            "--sbatch-dir",
            "job",
            "--cpus-per-task",
            "1",
        ],
    );
    let script = String::from_utf8_lossy(&out.stdout);
    assert!(script.contains("#SBATCH --array=1-3"), "{script}");
    // The array's tasks and then the analysis, as Slurm would run them.
    for k in 1..=3 {
        let status = std::process::Command::new("bash")
            .arg(dir.join("job/study.sbatch"))
            .env("SLURM_ARRAY_TASK_ID", k.to_string())
            .env("SLURM_CPUS_PER_TASK", "1")
            .status()
            .unwrap();
        assert!(status.success(), "task {k}");
    }
    let status = std::process::Command::new("bash")
        .arg(dir.join("job/analyse.sbatch"))
        .status()
        .unwrap();
    assert!(status.success());
    let read = |p: &str| std::fs::read_to_string(dir.join(p)).unwrap();
    assert_eq!(read("job/sensitivity.csv"), read("one/sensitivity.csv"));
}

const SOBOL: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/scenarios/studies/small-sobol.toml"
);

#[test]
fn a_sobol_study_gives_indices_per_parameter_and_shards_agree() {
    let dir = common::tmp("sensitivity-sobol");
    common::surveil(&dir, &["sensitivity", SOBOL, "--out", "one", "-q"]);
    let table = std::fs::read_to_string(dir.join("one/sensitivity.csv")).unwrap();
    let mut lines = table.lines();
    assert_eq!(
        lines.next(),
        Some("metric,parameter,S1,S1_conf,ST,ST_conf"),
        "{table}"
    );
    // Two metrics × three parameters; 64 base samples × (3 + 2) points × 2 runs.
    assert_eq!(table.lines().count(), 1 + 2 * 3, "{table}");
    let runs = std::fs::read_to_string(dir.join("one/runs.jsonl")).unwrap();
    assert_eq!(runs.lines().count(), 64 * 5 * 2);
    // The to-and-fro interval moves the to-and-fro runs' coverage: its total
    // index is well above 0, and every index is a number.
    for row in table.lines().skip(1) {
        let cells: Vec<&str> = row.split(',').collect();
        let nums: Vec<f64> = cells[2..].iter().map(|c| c.parse().unwrap()).collect();
        assert!(nums.iter().all(|v| v.is_finite()), "{row}");
        if cells[0] == "coverage" && cells[1] == "schedule.to_and_fro_s" {
            assert!(nums[2] > 0.05, "{row}");
        }
    }
    let md = std::fs::read_to_string(dir.join("one/sensitivity.md")).unwrap();
    assert!(md.contains("Sobol indices of 3 parameters"), "{md}");
    for k in ["1/3", "2/3", "3/3"] {
        common::surveil(
            &dir,
            &["sensitivity", SOBOL, "--out", "sh", "--shard", k, "-q"],
        );
    }
    common::surveil(
        &dir,
        &[
            "sensitivity",
            SOBOL,
            "--out",
            "sh",
            "--from",
            "sh/runs-1.jsonl",
            "sh/runs-2.jsonl",
            "sh/runs-3.jsonl",
            "-q",
        ],
    );
    let sharded = std::fs::read_to_string(dir.join("sh/sensitivity.csv")).unwrap();
    assert_eq!(table, sharded);
    // Too few base samples is refused with its reason.
    let spec = std::fs::read_to_string(SOBOL)
        .unwrap()
        .replace("samples = 64", "samples = 1");
    std::fs::write(dir.join("bad.toml"), spec).unwrap();
    let out = common::output(&dir, &["sensitivity", "bad.toml", "-q"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("samples = 1"), "{err}");
}
