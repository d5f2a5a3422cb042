//! `surveil size` on a small, fast field: the N it returns meets the target
//! for every seed and N − 1 does not, each checked by flying `surveil run`
//! itself; the table, CSV and PNG are written; the sharded scan picks the
//! same N, and a missing shard is reported.

use crate::common;

use std::path::Path;

const FIELD: &str = "name = \"small-field\"\nscheme = \"composite\"\nduration_s = 600.0\n\
                     [roi]\nwidth_m = 800.0\nheight_m = 800.0\n[swarm]\nspacing_m = 120.0\n";

/// The picked N from `size`'s output.
fn picked(stdout: &str) -> u32 {
    let line = stdout
        .lines()
        .find(|l| l.starts_with("N = "))
        .expect("a pick");
    line[4..].split(':').next().unwrap().parse().unwrap()
}

/// One run's metrics JSON through `surveil run`.
fn metrics(dir: &Path, uavs: u32, seed: u64) -> serde_json::Value {
    let file = format!("m-{uavs}-{seed}.json");
    let (n, s) = (uavs.to_string(), seed.to_string());
    common::surveil(
        dir,
        &[
            "run",
            "field.toml",
            "--uavs",
            &n,
            "--seed",
            &s,
            "--no-viz",
            "-q",
            "--metrics",
            &file,
        ],
    );
    serde_json::from_str(&std::fs::read_to_string(dir.join(file)).unwrap()).unwrap()
}

#[test]
fn the_fleet_it_picks_meets_the_target_and_one_fewer_does_not() {
    let dir = common::tmp("size");
    std::fs::write(dir.join("field.toml"), FIELD).unwrap();
    let out = common::surveil(
        &dir,
        &[
            "size",
            "field.toml",
            "--target",
            "age_mean<=120",
            "--seeds",
            "3",
            "-q",
            "--out",
            "out",
        ],
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    let n = picked(&stdout);
    assert!(n > 1, "{stdout}");
    let age = |uavs, seed| {
        metrics(&dir, uavs, seed)["age_mean_time_avg_s"]
            .as_f64()
            .unwrap()
    };
    for seed in 1..=3 {
        assert!(
            age(n, seed) <= 120.0,
            "N = {n}, seed {seed}: {}",
            age(n, seed)
        );
    }
    assert!(
        (1..=3).any(|seed| age(n - 1, seed) > 120.0),
        "N − 1 = {} meets it too",
        n - 1
    );
    assert!(stdout.contains(&format!("with {} UAVs", n - 1)), "{stdout}");
    let csv = std::fs::read_to_string(dir.join("out/size.csv")).unwrap();
    assert!(csv.starts_with("uavs,seeds,mean,sd,min,max,seeds_meeting,meets\n"));
    assert!(csv.contains(&format!("\n{n},3,")), "{csv}");
    let png = std::fs::read(dir.join("out/size.png")).unwrap();
    assert!(png.starts_with(b"\x89PNG") && png.len() > 10_000);

    // A coverage target read at a time: the same rule.
    let out = common::surveil(
        &dir,
        &[
            "size",
            "field.toml",
            "--target",
            "coverage>=0.85@400",
            "--seeds",
            "2",
            "-q",
            "--out",
            "cov",
        ],
    );
    let n = picked(&String::from_utf8_lossy(&out.stdout));
    assert!(n > 1, "the target is met by one UAV: it tells nothing");
    let cov = |uavs: u32, seed: u64| {
        let csv = format!("t-{uavs}-{seed}.csv");
        let (u, s) = (uavs.to_string(), seed.to_string());
        common::surveil(
            &dir,
            &[
                "run",
                "field.toml",
                "--uavs",
                &u,
                "--seed",
                &s,
                "--duration",
                "400",
                "--no-viz",
                "-q",
                "--timeseries",
                &csv,
            ],
        );
        let text = std::fs::read_to_string(dir.join(csv)).unwrap();
        let last = text.lines().last().unwrap().to_string();
        last.split(',').nth(1).unwrap().parse::<f64>().unwrap()
    };
    assert!((1..=2).all(|s| cov(n, s) >= 0.85), "N = {n}");
    assert!(
        (1..=2).any(|s| cov(n - 1, s) < 0.85),
        "N − 1 = {} meets it",
        n - 1
    );
}

#[test]
fn shards_of_the_scan_pick_the_same_and_a_missing_one_is_named() {
    let dir = common::tmp("size-shards");
    std::fs::write(dir.join("field.toml"), FIELD).unwrap();
    let base = [
        "size",
        "field.toml",
        "--target",
        "age_mean<=120",
        "--seeds",
        "2",
        "--max-uavs",
        "7",
        "-q",
    ];
    let run = |extra: &[&str]| {
        let mut args = base.to_vec();
        args.extend(extra);
        common::surveil(&dir, &args)
    };
    let whole = picked(&String::from_utf8_lossy(&run(&["--out", "a"]).stdout));
    for k in ["1/2", "2/2"] {
        let file = format!("part-{}.jsonl", &k[..1]);
        run(&["--shard", k, "--lines", &file]);
    }
    let merged = run(&["--from", "part-1.jsonl", "part-2.jsonl", "--out", "b"]);
    assert_eq!(picked(&String::from_utf8_lossy(&merged.stdout)), whole);
    let mut args = base.to_vec();
    args.extend(["--from", "part-1.jsonl", "--out", "c"]);
    let out = std::process::Command::new(common::bin())
        .args(&args)
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("a shard is missing"), "{err}");
    // A target that is not one names its text.
    let out = std::process::Command::new(common::bin())
        .args(["size", "--target", "coverage=0.9"])
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&out.stderr).contains("`coverage=0.9` is not a target"));
}

/// With `[energy]` N is the fleet: `size` searches airframes from the UAVs
/// in the air up, counts a run whose stores ran out as a miss, and prints
/// docs/MODEL.md §9d's analytic bound beside the pick.
#[test]
fn with_energy_it_sizes_the_fleet_and_prints_the_analytic_bound() {
    let dir = common::tmp("size-energy");
    // Two hours of watch-24h with 40 Wh packs (sorties of about 20 minutes),
    // 10-minute recharges and chargers enough for them.
    let dump = common::surveil(&dir, &["scenarios", "--dump", "watch-24h"]).stdout;
    let text = String::from_utf8_lossy(&dump)
        .replace("duration_s = 86400.0", "duration_s = 7200.0")
        .replace("battery_wh = 148.0", "battery_wh = 40.0")
        .replace("turnaround_s = 1800.0", "turnaround_s = 600.0")
        .replace("slots = 4 ", "slots = 8 ");
    assert!(
        text.contains("battery_wh = 40.0")
            && text.contains("duration_s = 7200.0")
            && text.contains("slots = 8 ")
    );
    std::fs::write(dir.join("watch.toml"), text).unwrap();
    let out = common::surveil(
        &dir,
        &[
            "size",
            "watch.toml",
            "--target",
            "on_station>=0.95",
            "--seeds",
            "1",
            "-q",
            "--out",
            "out",
        ],
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    let pick = picked(&stdout);
    let bound_line = stdout
        .lines()
        .find(|l| l.starts_with("The analytic bound"))
        .unwrap_or_else(|| panic!("{stdout}"));
    let bound: f64 = bound_line
        .split("at least ")
        .nth(1)
        .and_then(|r| r.split(',').next())
        .and_then(|x| x.parse().ok())
        .unwrap_or_else(|| panic!("{bound_line}"));
    // Six start in the air and none is spare at six: the pick is more,
    // and never beats the bound.
    assert!(pick > 6 && f64::from(pick) >= bound, "{stdout}");
    let csv = std::fs::read_to_string(dir.join("out/size.csv")).unwrap();
    let below: Vec<&str> = csv
        .lines()
        .skip(1)
        .filter(|l| l.starts_with(&format!("{},", pick - 1)))
        .collect();
    assert!(
        !below.is_empty() && below.iter().all(|l| l.ends_with(",false")),
        "{pick} airframes met it but the row below should not: {csv}"
    );
}
