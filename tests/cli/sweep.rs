//! `surveil sweep` end to end: threads and shards never change the results.

use crate::common;

use std::process::Command;

fn sweep(extra: &[&str], dir: &std::path::Path, out: &str) -> Vec<serde_json::Value> {
    let status = Command::new(common::bin())
        .args([
            "sweep",
            "paper-two-obstacles",
            "paper-five-obstacles",
            "--schemes",
            "to-and-fro,composite",
        ])
        .args([
            "--uavs",
            "3,6",
            "--seeds",
            "1..3",
            "--duration",
            "300",
            "-q",
            "--out",
            out,
        ])
        .args(extra)
        .current_dir(dir)
        .status()
        .unwrap();
    assert!(status.success());
    std::fs::read_to_string(dir.join(out))
        .unwrap()
        .lines()
        .map(|l| {
            // Timing is the one thing allowed to differ.
            surveil_core::metrics::without_timing(serde_json::from_str(l).unwrap())
        })
        .collect()
}

#[test]
fn one_and_two_threads_and_any_sharding_give_the_same_lines() {
    let dir = common::tmp("sweep");
    let one = sweep(&["--threads", "1"], &dir, "one.jsonl");
    let two = sweep(&["--threads", "2"], &dir, "two.jsonl");
    assert_eq!(one.len(), 2 * 2 * 2 * 3);
    assert_eq!(one, two);
    let runs: Vec<u64> = one.iter().map(|v| v["run"].as_u64().unwrap()).collect();
    assert_eq!(
        runs,
        (0..24).collect::<Vec<_>>(),
        "lines come in grid order"
    );
    assert_eq!(one[0]["scheme"], "to-and-fro");
    assert_eq!(one[23]["scenario"], "paper-five-obstacles");
    assert_eq!(one[23]["uavs"], 6);
    assert_eq!(one[23]["seed"], 3);

    let mut union = Vec::new();
    for k in 1..=3 {
        let part = sweep(
            &["--shard", &format!("{k}/3"), "--threads", "2"],
            &dir,
            &format!("s{k}.jsonl"),
        );
        assert!(part.iter().all(|v| v["run"].as_u64().unwrap() % 3 == k - 1));
        union.extend(part);
    }
    union.sort_by_key(|v| v["run"].as_u64().unwrap());
    assert_eq!(union, one, "the shards together are the whole sweep");
}

#[test]
fn a_bad_run_in_the_grid_is_reported_before_any_is_flown() {
    let out = Command::new(common::bin())
        .args(["sweep", "--uavs", "3,0", "-q"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("(run 1)") && err.contains("swarm.uavs"),
        "{err}"
    );
    assert!(out.stdout.is_empty(), "nothing flown");
}

#[test]
fn the_readme_sweep_grid_runs_as_printed() {
    let dir = common::tmp("sweep-readme");
    std::fs::write(
        dir.join("sweep.toml"),
        crate::readme::file_block("sweep.toml"),
    )
    .unwrap();
    // Every one of its runs validates, the article's speeds 5 to 20 m/s among them.
    let out = common::surveil(&dir, &["sweep", "--grid", "sweep.toml", "--dry-run"]);
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(said.contains("240 runs checked"), "{said}");
    // A seventh of them flown (every speed and scheme appears in it).
    common::surveil(
        &dir,
        &[
            "sweep",
            "--grid",
            "sweep.toml",
            "--shard",
            "3/7",
            "-q",
            "--out",
            "part.jsonl",
        ],
    );
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(dir.join("part.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 34);
    for v in [5.0, 10.0, 15.0, 20.0] {
        let at: Vec<_> = lines.iter().filter(|l| l["speed_mps"] == v).collect();
        assert!(!at.is_empty(), "no run at {v} m/s");
        // The time-step rule: 0.05 s at 5 m/s, 0.1 s from 10 m/s.
        let dt = if v == 5.0 { 0.05 } else { 0.1 };
        assert!(
            at.iter()
                .all(|l| l["dt_s"] == dt && l["duration_s"] == 4800.0),
            "{v} m/s"
        );
    }
}

/// `--sbatch`: the job array's script, run as Slurm would run each task (its
/// environment variables set), flies the shards; `merge` puts them back in
/// grid order (equal to a one-process sweep) and names a missing shard;
/// `summarize` reads the result.
#[test]
fn the_sbatch_script_flies_the_shards_and_merge_and_summarize_read_them() {
    let dir = common::tmp("sweep-sbatch");
    let grid = [
        "sweep",
        "paper-two-obstacles",
        "--schemes",
        "quarter,composite",
        "--uavs",
        "3",
        "--speeds",
        "10,15",
        "--seeds",
        "1..2",
        "--duration",
        "120",
    ];
    let mut args = grid.to_vec();
    args.extend([
        "--sbatch",
        "3",
        "--sbatch-dir",
        "job",
        "--cpus-per-task",
        "1",
    ]);
    let out = common::surveil(&dir, &args);
    let script = String::from_utf8_lossy(&out.stdout);
    assert!(
        script.contains("#SBATCH --array=1-3") && script.contains("#SBATCH --cpus-per-task=1"),
        "{script}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("job/sweep.sbatch"))
            .unwrap()
            .trim_end(),
        script.trim_end()
    );
    assert!(
        std::fs::read_to_string(dir.join("job/sweep.toml"))
            .unwrap()
            .contains("speeds = [10.0, 15.0]")
    );
    for k in 1..=3 {
        let status = std::process::Command::new("bash")
            .arg(dir.join("job/sweep.sbatch"))
            .env("SLURM_ARRAY_TASK_ID", k.to_string())
            .env("SLURM_CPUS_PER_TASK", "1")
            .status()
            .unwrap();
        assert!(status.success(), "task {k}");
    }
    let mut one = grid.to_vec();
    one.extend(["-q", "--out", "one.jsonl"]);
    common::surveil(&dir, &one);
    let merge = |files: &[&str]| {
        let mut args = vec!["merge"];
        args.extend(files);
        args.extend([
            "--grid",
            "job/sweep.toml",
            "--shards",
            "3",
            "--out",
            "merged.jsonl",
        ]);
        std::process::Command::new(common::bin())
            .args(&args)
            .current_dir(&dir)
            .output()
            .unwrap()
    };
    // The shards given in any order.
    let out = merge(&["job/runs-3.jsonl", "job/runs-1.jsonl", "job/runs-2.jsonl"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let strip = |path: &str| -> Vec<serde_json::Value> {
        std::fs::read_to_string(dir.join(path))
            .unwrap()
            .lines()
            .map(|l| surveil_core::metrics::without_timing(serde_json::from_str(l).unwrap()))
            .collect()
    };
    assert_eq!(strip("merged.jsonl"), strip("one.jsonl"));
    assert_eq!(strip("merged.jsonl").len(), 8);
    // Shard 2 lost: its runs (1, 4, 7) are named, with the --shard to re-fly.
    std::fs::remove_file(dir.join("merged.jsonl")).unwrap();
    let out = merge(&["job/runs-1.jsonl", "job/runs-3.jsonl"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("missing: runs 1, 4, 7") && err.contains("--shard 2/3"),
        "{err}"
    );
    assert!(
        err.contains("3 of 8 runs missing") && !dir.join("merged.jsonl").exists(),
        "{err}"
    );
    // summarize: a row per group (scheme × speed), mean ± sd over the 2 seeds.
    let out = common::surveil(
        &dir,
        &[
            "summarize",
            "one.jsonl",
            "--csv",
            "s.csv",
            "--plot",
            "coverage_final:speed_mps",
            "--plot-dir",
            "plots",
        ],
    );
    let table = String::from_utf8_lossy(&out.stdout);
    let rows = table
        .lines()
        .filter(|l| l.starts_with("| paper-two-obstacles |"))
        .count();
    assert_eq!(rows, 4, "{table}");
    assert!(
        table.contains("| quarter | 3 | 15.0 |") && table.contains(" ± "),
        "{table}"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("s.csv"))
            .unwrap()
            .lines()
            .count(),
        5
    );
    let png = std::fs::read(dir.join("plots/coverage_final-vs-speed_mps.png")).unwrap();
    assert!(png.starts_with(b"\x89PNG") && png.len() > 10_000);
}

#[test]
fn the_leaderboard_reads_a_sweeps_shards_merged() {
    // Two shards of a small grid, merged, read by the leaderboard: the same
    // table as the leaderboard flying the grid itself.
    let dir = common::tmp("leaderboard-shards");
    let grid = "scenarios = [\"paper-two-obstacles\"]\nschemes = [\"composite\", \"loop\"]\n\
                uavs = [3]\nseeds = [1, 2]\nduration = 600.0\n";
    common::sweep_shards_merged(&dir, grid);
    let read = common::read_as_flown(&dir, "leaderboard", "BENCHMARK.md");
    assert!(
        read.contains("| loop | paper-two-obstacles | 3 | 70 | 2 |"),
        "{read}"
    );
    assert!(
        read.contains("| composite | paper-two-obstacles | 3 | 70 | 2 |"),
        "{read}"
    );
    let head = std::fs::read_to_string(dir.join("read/BENCHMARK.md")).unwrap();
    assert!(
        head.contains("4 runs;") && head.contains("0 run(s) with a mean age under its bound"),
        "{head}"
    );
    assert!(dir.join("read/leaderboard.png").exists() && dir.join("read/leaderboard.csv").exists());
}
