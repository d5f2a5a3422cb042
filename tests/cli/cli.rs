//! The command line, end to end: `run --no-viz` with its outputs, `scenarios`, `validate`.

use crate::common;

use std::process::Command;

#[test]
fn run_no_viz_writes_metrics_json_and_timeseries_csv() {
    let dir = common::tmp("cli-run");
    let out = common::output(
        &dir,
        &[
            "run",
            "--no-viz",
            "--duration",
            "300",
            "--uavs",
            "3",
            "--seed",
            "4",
            "--metrics",
            "m.json",
            "--timeseries",
            "t.csv",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    for row in [
        "coverage",
        "sensed area",
        "time to 90 %",
        "turns per UAV",
        "min separation",
        "collisions",
        "mean age (time avg) / bound",
        "longest unseen / bound",
    ] {
        assert!(stdout.contains(row), "summary lacks {row}: {stdout}");
    }
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("m.json")).unwrap()).unwrap();
    let keys = [
        "scenario",
        "scheme",
        "uavs",
        "seed",
        "duration_s",
        "dt_s",
        "rc_m",
        "speed_mps",
        "coverage_final",
        "time_to_90_s",
        "sensed_area_mean_m2",
        "age_mean_s",
        "age_max_s",
        "revisit_gap_max_s",
        "revisit_gap_p95_s",
        "unseen_max_s",
        "age_bound_s",
        "age_vs_bound",
        "revisit_gap_bound_s",
        "revisit_gap_vs_bound",
        "turns_90_per_uav",
        "turns_180_per_uav",
        "min_separation_m",
        "min_clearance_m",
        "collisions",
        "incursions",
        "bank_saturation_fraction",
        "max_turn_rate_ratio",
    ]
    .into_iter()
    .chain(surveil_core::metrics::TIMING_KEYS);
    for k in keys {
        assert!(m.get(k).is_some(), "metrics lack {k}");
    }
    assert_eq!(m["scenario"], "paper-two-obstacles");
    assert_eq!(m["scheme"], "composite");
    assert_eq!(m["uavs"], 3);
    assert_eq!(m["seed"], 4);
    assert_eq!(m["duration_s"].as_f64().unwrap(), 300.0);
    assert!(m["time_to_90_s"].is_null(), "300 s cannot reach 90 %");
    assert_eq!(m["turns_90_per_uav"].as_array().unwrap().len(), 3);
    let cov = m["coverage_final"].as_f64().unwrap();
    assert!(cov > 0.05 && cov < 0.9, "{cov}");
    assert!(m["uav_steps_per_s"].as_f64().unwrap() > 0.0);
    assert_eq!(m["interrupted"], false);

    let csv = std::fs::read_to_string(dir.join("t.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "t_s,coverage,sensed_area_m2,age_mean_s,age_max_s,min_separation_m,min_clearance_m,age_bound_s"
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 30, "a row every 10 s");
    assert_eq!(rows.last().unwrap()[0], 300.0);
    assert!((rows.last().unwrap()[1] - cov).abs() < 1e-12);
    assert!(
        rows.windows(2).all(|w| w[1][1] >= w[0][1]),
        "coverage never falls"
    );
    // The bound (docs/MODEL.md §9c): under the mean age at every row, and
    // the JSON's ratio is the mean age over it.
    assert!(rows.iter().all(|r| r[7] > 0.0 && r[7] <= r[3]), "{rows:?}");
    let (age, bound) = (
        m["age_mean_time_avg_s"].as_f64().unwrap(),
        m["age_bound_s"].as_f64().unwrap(),
    );
    assert!(bound > 0.0 && age >= bound, "{age} vs {bound}");
    assert_eq!(m["age_vs_bound"].as_f64().unwrap(), age / bound);
    assert!(
        !dir.join("surveil.rrd").exists(),
        "--no-viz writes no recording"
    );
}

#[test]
fn scenarios_lists_and_dumps_the_builtins() {
    let dir = common::tmp("cli-scenarios");
    let out = common::output(&dir, &["scenarios"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success());
    assert!(text.contains("paper-two-obstacles") && text.contains("paper-five-obstacles"));
    let out = common::output(&dir, &["scenarios", "--dump", "paper-five-obstacles"]);
    assert!(out.status.success());
    std::fs::write(dir.join("five.toml"), &out.stdout).unwrap();
    let out = common::output(&dir, &["validate", "five.toml"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = common::output(&dir, &["scenarios", "--dump", "nope"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("paper-two-obstacles"));
}

#[test]
fn validate_names_the_file_and_key_and_exits_1() {
    let dir = common::tmp("cli-validate");
    std::fs::write(
        dir.join("bad.toml"),
        "name = \"x\"\n[swarm]\nspeed_mps = -3.0\n",
    )
    .unwrap();
    std::fs::write(dir.join("typo.toml"), "name = \"x\"\n[swarm]\nuavz = 3\n").unwrap();
    let out = common::output(
        &dir,
        &["validate", "bad.toml", "typo.toml", "paper-two-obstacles"],
    );
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.toml:3: `swarm.speed_mps`: must be greater than 0"),
        "{err}"
    );
    assert!(err.contains("typo.toml") && err.contains("uavz"), "{err}");
    assert!(String::from_utf8_lossy(&out.stdout).contains("paper-two-obstacles: ok"));
    let out = common::output(&dir, &["run", "--no-viz", "missing.toml"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("missing.toml: no such file"));
}

#[test]
fn unwritable_outputs_fail_before_the_simulation() {
    let dir = common::tmp("cli-unwritable");
    let out = common::output(
        &dir,
        &["run", "--no-viz", "--metrics", "no/such/dir/m.json"],
    );
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("cannot write no/such/dir/m.json"), "{err}");
    assert!(
        !String::from_utf8_lossy(&out.stdout).contains("coverage"),
        "no simulation ran"
    );
}

#[test]
fn a_closed_pipe_ends_quietly_without_a_panic() {
    let mut child = Command::new(common::bin())
        .args(["sweep", "--seeds", "1..40", "--duration", "50", "-q"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
}

/// The article's speeds straight from the command line: the built-ins leave
/// the time step to the rule, which picks 0.05 s at 5 m/s and 0.1 s above.
#[test]
fn the_articles_speeds_run_from_the_command_line() {
    let dir = common::tmp("cli-speeds");
    for (v, dt) in [("5", 0.05), ("20", 0.1)] {
        let file = format!("m{v}.json");
        common::surveil(
            &dir,
            &[
                "run",
                "--speed",
                v,
                "--duration",
                "60",
                "--no-viz",
                "-q",
                "--metrics",
                &file,
            ],
        );
        let m: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join(&file)).unwrap()).unwrap();
        assert_eq!(m["dt_s"], dt, "{v} m/s");
        assert_eq!(m["speed_mps"].as_f64().unwrap(), v.parse::<f64>().unwrap());
    }
    let out = common::surveil(
        &dir,
        &[
            "compare",
            "--speed",
            "5",
            "--duration",
            "60",
            "--no-viz",
            "--metrics",
            "c.jsonl",
        ],
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("| composite |"));
    let lines = std::fs::read_to_string(dir.join("c.jsonl")).unwrap();
    assert!(
        lines.lines().all(|l| l.contains("\"dt_s\":0.05")),
        "{lines}"
    );
    // A file that pins a step too long for the flag's speed: the error names both.
    std::fs::write(dir.join("pinned.toml"), "name = \"p\"\ndt_s = 0.1\n").unwrap();
    let out = common::output(&dir, &["run", "pinned.toml", "--speed", "5", "--no-viz"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--speed 5: pinned.toml:2 pins dt_s = 0.1 s") && err.contains("--dt"),
        "{err}"
    );
    let out = common::output(
        &dir,
        &[
            "run",
            "pinned.toml",
            "--speed",
            "5",
            "--dt",
            "0.05",
            "--no-viz",
            "-q",
            "--duration",
            "10",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn params_fly_a_scenario_under_a_profile() {
    let dir = common::tmp("cli-params");
    let metrics = |extra: &[&str], out: &str| {
        let mut args = vec![
            "run",
            "--duration",
            "600",
            "--no-viz",
            "-q",
            "--metrics",
            out,
        ];
        args.extend(extra);
        common::surveil(&dir, &args);
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join(out)).unwrap()).unwrap();
        surveil_core::metrics::without_timing(v)
    };
    let plain = metrics(&[], "a.json");
    // The default is the built-in `article`: the same run; the built-in
    // reconstruction flies another.
    assert_eq!(plain, metrics(&["--params", "article"], "b.json"));
    assert_ne!(
        plain["speed_mps"],
        metrics(&["--params", "reconstruction"], "b.json")["speed_mps"]
    );
    // A profile file replaces the scenario's keys, and a flag beats the profile.
    std::fs::write(
        dir.join("lanes.toml"),
        "[schedule]\ncomposite_goal = \"lanes\"\nquarter_crossings = 1.8\n",
    )
    .unwrap();
    let lanes = metrics(&["--params", "lanes.toml"], "c.json");
    assert_ne!(plain["coverage_final"], lanes["coverage_final"]);
    let seeded = metrics(&["--params", "lanes.toml", "--seed", "7"], "d.json");
    assert_eq!(seeded["seed"], 7);
    // A section a profile may not set, and an unknown name, are refused.
    std::fs::write(dir.join("bad.toml"), "[roi]\nwidth_m = 10.0\n").unwrap();
    let out = common::output(&dir, &["run", "--params", "bad.toml", "--no-viz"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("`roi` is not a section a profile sets"),
        "{err}"
    );
    let out = common::output(&dir, &["run", "--params", "nope", "--no-viz"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--params nope: no such file, nor a built-in profile"),
        "{err}"
    );
}

/// The backticked words of `docs/ARCHITECTURE.md`'s section headed `heading`.
fn documented(heading: &str) -> Vec<String> {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/ARCHITECTURE.md"),
    )
    .unwrap();
    let start = text.find(heading).expect(heading);
    let body = &text[start + heading.len()..];
    let body = &body[..body.find("\n#").unwrap_or(body.len())];
    body.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

#[test]
fn the_architecture_documents_the_contracts_the_binary_keeps() {
    let dir = common::tmp("contracts");
    common::surveil(
        &dir,
        &[
            "run",
            "--duration",
            "30",
            "--no-viz",
            "-q",
            "--metrics",
            "m.json",
            "--timeseries",
            "t.csv",
        ],
    );
    // Every key of the metrics JSON is documented, and every documented one
    // is there (`groups` only with [[groups]]; the rest are names in the text).
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("m.json")).unwrap()).unwrap();
    let mut keys: Vec<&String> = m.as_object().unwrap().keys().collect();
    // A run at altitude adds its keys (and has every 2D one).
    common::surveil(
        &dir,
        &[
            "run",
            "paper-two-obstacles-3d",
            "--duration",
            "30",
            "--no-viz",
            "-q",
            "--metrics",
            "m3.json",
        ],
    );
    let m3: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("m3.json")).unwrap()).unwrap();
    let keys3: Vec<&String> = m3.as_object().unwrap().keys().collect();
    assert!(
        keys.iter().all(|k| keys3.contains(k)),
        "a 3D run has every 2D key"
    );
    assert_eq!(keys3.len(), keys.len() + 4, "and four of its own");
    keys = keys3;
    let doc = documented("### 5.1");
    for k in &keys {
        assert!(
            doc.contains(k),
            "metrics key `{k}` is not in docs/ARCHITECTURE.md §5.1"
        );
    }
    for k in doc
        .iter()
        .filter(|k| !k.contains(':') && !k.contains('.') && !k.contains('['))
    {
        assert!(
            keys.contains(&k) || k == "groups" || k.starts_with("--"),
            "docs/ARCHITECTURE.md §5.1 lists `{k}`, which the metrics lack"
        );
    }
    // The time series' columns, in order.
    let csv = std::fs::read_to_string(dir.join("t.csv")).unwrap();
    let header: Vec<String> = csv
        .lines()
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let doc: Vec<String> = documented("### 5.2")
        .into_iter()
        .filter(|c| !c.starts_with("--") && !c.contains('.'))
        .collect();
    assert_eq!(doc, header, "docs/ARCHITECTURE.md §5.2");
    // The entity paths, in order.
    let paths: Vec<String> = surveil::viz::layout::ENTITIES
        .iter()
        .map(|(p, _)| p.to_string())
        .collect();
    let doc = documented("### 5.3");
    let listed: Vec<String> = doc
        .iter()
        .filter(|p| {
            p.as_str() == "world" || p.as_str() == "events" || (p.contains('/') && !p.contains('.'))
        })
        .cloned()
        .collect();
    assert_eq!(listed, paths, "docs/ARCHITECTURE.md §5.3");
}
