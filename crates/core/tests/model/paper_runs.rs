//! The twelve paper configurations (docs/MODEL.md §7–8): three schemes × 3 and 6 UAVs
//! × two and five obstacles, 4800 s each, under each built-in profile of the
//! paper (`reconstruction`, and `article`, the default): collision-free, no incursion, a
//! quiet event log, and every metric equal to the committed values in
//! `crates/core/tests/expected/paper_runs.jsonl` (reconstruction) and
//! `paper_runs_article.jsonl` (so a refactor that changes a result fails
//! here). `SURVEIL_BLESS=1 cargo test --release` rewrites those files: only
//! for a change of the model itself, said in its commit. The turn bound,
//! measured from the ground track, is `dynamics`'s.

use crate::common;

use serde_json::Value;
use surveil_core::Simulation;
use surveil_core::scenario::profile::Profile;

/// (profile, its expected file's name, the file's text).
const PROFILES: [(&str, &str, &str); 2] = [
    (
        "reconstruction",
        "paper_runs.jsonl",
        include_str!("../expected/paper_runs.jsonl"),
    ),
    (
        "article",
        "paper_runs_article.jsonl",
        include_str!("../expected/paper_runs_article.jsonl"),
    ),
];

/// Keys that may differ between runs of the same model: timing, and the debug
/// events whose thresholds were calibrated after the file was written.
const UNCOMPARED: [&str; 3] = ["wall_time_s", "uav_steps_per_s", "events"];

/// Relative tolerance of the comparison (a change of floating-point order is
/// allowed up to this).
const TOLERANCE: f64 = 1e-9;

/// The twelve runs' summaries under the built-in profile `profile`.
fn paper_runs(profile: &str) -> Vec<surveil_core::Summary> {
    let profile = Profile::builtin(profile).unwrap().unwrap();
    let mut out = Vec::new();
    for layout in ["paper-two-obstacles", "paper-five-obstacles"] {
        for uavs in [3u32, 6] {
            for scheme in ["to-and-fro", "quarter", "composite"] {
                let mut f = profile.apply(&common::file(layout, |_| {})).unwrap();
                f.scheme = surveil_core::named::Named::parse(scheme).unwrap();
                f.swarm.uavs = Some(uavs);
                let sc = surveil_core::Scenario::from_file(&f, layout).unwrap();
                let mut sim = Simulation::new(&sc);
                sim.run_to_end();
                out.push(sim.summary());
            }
        }
    }
    out
}

/// Where `got` differs from `want` (numbers beyond [`TOLERANCE`]), as `key: want → got`.
fn differences(path: &str, want: &Value, got: &Value, out: &mut Vec<String>) {
    match (want, got) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (
                a.as_f64().unwrap_or(f64::NAN),
                b.as_f64().unwrap_or(f64::NAN),
            );
            if (a - b).abs() > TOLERANCE * a.abs().max(b.abs()) {
                out.push(format!("{path}: {a} → {b}"));
            }
        }
        (Value::Array(a), Value::Array(b)) if a.len() == b.len() => {
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                differences(&format!("{path}[{i}]"), x, y, out);
            }
        }
        (Value::Object(a), Value::Object(b)) => {
            for (k, x) in a {
                if UNCOMPARED.contains(&k.as_str()) {
                    continue;
                }
                match b.get(k) {
                    Some(y) => differences(&format!("{path}.{k}"), x, y, out),
                    None => out.push(format!("{path}.{k}: missing")),
                }
            }
        }
        (a, b) if a != b => out.push(format!("{path}: {a} → {b}")),
        _ => {}
    }
}

#[test]
fn twelve_paper_configurations_are_safe_and_keep_their_metrics_under_the_reconstruction() {
    check(PROFILES[0]);
}

#[test]
fn twelve_paper_configurations_are_safe_and_keep_their_metrics_under_the_article_profile() {
    check(PROFILES[1]);
}

/// The paper's built-in scenarios fly the fitted `article` profile by
/// default (docs/MODEL.md §9a): it changes nothing in them, and
/// `reconstruction` does (back to the first reconstruction, pinned above).
#[test]
fn the_paper_built_ins_fly_the_article_profile_by_default() {
    let article = Profile::builtin("article").unwrap().unwrap();
    let recon = Profile::builtin("reconstruction").unwrap().unwrap();
    for layout in ["paper-two-obstacles", "paper-five-obstacles"] {
        let f = common::file(layout, |_| {});
        assert_eq!(article.apply(&f).unwrap(), f, "{layout}");
        assert_ne!(recon.apply(&f).unwrap(), f, "{layout}");
    }
}

fn check((profile, name, expected): (&str, &str, &str)) {
    let runs = paper_runs(profile);
    if std::env::var_os("SURVEIL_BLESS").is_some() {
        let text: String = runs.iter().map(|s| s.to_json_line() + "\n").collect();
        let path = format!("{}/tests/expected/{name}", env!("CARGO_MANIFEST_DIR"));
        std::fs::write(path, text).unwrap();
        return;
    }
    let mut failures = Vec::new();
    for s in &runs {
        println!(
            "{} {} {}: coverage {:.3}, collisions {}, incursions {}, min sep {:.1}, \
             min clearance {:.1}, step ratio {:.4}, events {:?}",
            s.run.scenario,
            s.run.scheme,
            s.run.uavs,
            s.cover.coverage_final,
            s.safety.collisions,
            s.safety.incursions,
            s.safety.min_separation_m.unwrap_or(f64::NAN),
            s.safety.min_clearance_m.unwrap_or(f64::NAN),
            s.safety.max_step_turn_ratio,
            s.events
        );
        if s.safety.collisions != 0 || s.safety.incursions != 0 {
            failures.push(format!(
                "{} {} {}: unsafe",
                s.run.scenario, s.run.scheme, s.run.uavs
            ));
        }
    }
    // The event log of healthy runs is quiet: the debug events' thresholds
    // (scenarios/README.md) let at most 24 warnings through in all twelve.
    let warnings: u64 = runs
        .iter()
        .flat_map(|s| {
            ["near_miss", "stuck", "oscillation"].map(|k| s.events.get(k).copied().unwrap_or(0))
        })
        .sum();
    if warnings > 24 {
        failures.push(format!(
            "{warnings} warnings in the twelve paper runs (at most 24)"
        ));
    }
    let expected: Vec<Value> = expected
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(
        expected.len(),
        12,
        "the expected file holds the twelve runs"
    );
    for (want, s) in expected.iter().zip(&runs) {
        let got: Value = serde_json::from_str(&s.to_json_line()).unwrap();
        let name = format!("{} {} {}", s.run.scenario, s.run.scheme, s.run.uavs);
        differences(&name, want, &got, &mut failures);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
