//! Helpers shared by the command-line tests: the built binary, a folder
//! removed when the test ends, and a run of the binary that must succeed;
//! plus the core tests' helpers (built-in scenarios edited, the ground track).
#![allow(dead_code)]

#[path = "../../crates/core/tests/model/common.rs"]
mod model;
pub use model::*;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The path of the built binary.
pub fn bin() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_surveil"))
}

/// A fresh folder, removed with everything in it when the value is dropped.
pub struct Tmp(tempfile::TempDir);

impl std::ops::Deref for Tmp {
    type Target = Path;
    fn deref(&self) -> &Path {
        self.0.path()
    }
}

impl AsRef<Path> for Tmp {
    fn as_ref(&self) -> &Path {
        self.0.path()
    }
}

/// A fresh folder for the test named `name` (the name prefixes the folder).
pub fn tmp(name: &str) -> Tmp {
    Tmp(tempfile::Builder::new()
        .prefix(&format!("surveil-{name}-"))
        .tempdir()
        .expect("a temporary folder"))
}

/// The binary with `args`, run in `dir`, not yet checked.
pub fn command(dir: &Path, args: &[&str]) -> Command {
    let mut c = Command::new(bin());
    c.args(args).current_dir(dir);
    c
}

/// The binary's output with `args` in `dir`, succeeding or not (the caller
/// checks which).
pub fn output(dir: &Path, args: &[&str]) -> Output {
    command(dir, args).output().expect("the binary starts")
}

/// Runs the binary with `args` in `dir` and checks that it succeeded (the
/// failure shows its standard error).
pub fn surveil(dir: &Path, args: &[&str]) -> Output {
    let out = output(dir, args);
    assert!(
        out.status.success(),
        "surveil {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}
