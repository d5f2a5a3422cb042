//! The default profile from the command line: `surveil run` with no flags
//! flies the fitted `article` profile, and `--params reconstruction` flies
//! the first reconstruction, each equal (but for the timing keys) to the
//! core's own run of the default scenario (two obstacles, 6 UAVs,
//! composite) under that profile: the run the core's paper-run snapshots pin.

use crate::common;
use serde_json::Value;
use surveil_core::Simulation;
use surveil_core::metrics::without_timing;
use surveil_core::scenario::profile::Profile;

/// The core's run of the default scenario under the built-in `profile`.
fn in_process(profile: &str) -> Value {
    let p = Profile::builtin(profile).unwrap().unwrap();
    let f = p
        .apply(&common::file("paper-two-obstacles", |_| {}))
        .unwrap();
    let sc = surveil_core::Scenario::from_file(&f, "paper-two-obstacles").unwrap();
    assert_eq!(
        (sc.uavs(), sc.scheme()),
        (6, surveil_core::Scheme::Composite)
    );
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    sim.summary().results()
}

/// `surveil run` with `extra` flags: its metrics without the timing keys.
fn run(dir: &std::path::Path, extra: &[&str]) -> Value {
    let mut args = vec!["run", "--no-viz", "-q", "--metrics", "m.json"];
    args.extend_from_slice(extra);
    common::surveil(dir, &args);
    let text = std::fs::read_to_string(dir.join("m.json")).unwrap();
    without_timing(serde_json::from_str(&text).unwrap())
}

#[test]
fn run_flies_the_article_profile_and_params_reconstruction_the_first_reconstruction() {
    let dir = common::tmp("profiles");
    let default = run(&dir, &[]);
    assert_eq!(default, in_process("article"));
    assert_eq!(run(&dir, &["--params", "article"]), default);
    let recon = run(&dir, &["--params", "reconstruction"]);
    assert_eq!(recon, in_process("reconstruction"));
    assert_ne!(recon["speed_mps"], default["speed_mps"]);
}
