//! Helpers shared by the integration tests.
#![allow(dead_code)]

use surveil::scenario::builtin;
use surveil::{Scenario, ScenarioFile};

/// A built-in scenario's file form with a few values changed.
pub fn file(name: &str, edit: impl FnOnce(&mut ScenarioFile)) -> ScenarioFile {
    let mut f = builtin::file(name).unwrap_or_else(|e| panic!("{e}"));
    edit(&mut f);
    f
}

/// A built-in scenario with a few values changed, validated.
pub fn scenario(name: &str, edit: impl FnOnce(&mut ScenarioFile)) -> Scenario {
    Scenario::from_file(&file(name, edit), name).unwrap_or_else(|e| panic!("{e}"))
}

/// The path of the built binary.
pub fn bin() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_BIN_EXE_surveil"))
}

/// A fresh folder of this test process, named for the test.
pub fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("surveil-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the binary with `args` in `dir` and checks that it succeeded (the
/// failure shows its standard error).
pub fn surveil(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    let out = std::process::Command::new(bin())
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "surveil {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}
