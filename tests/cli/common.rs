//! Helpers shared by the command-line tests: the built binary, a folder
//! removed when the test ends, and a run of the binary through assert_cmd;
//! plus the core tests' helpers (built-in scenarios edited, the ground track).
#![allow(dead_code)]

pub use surveil_testkit::scenarios::*;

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

/// The binary with `args`, run in `dir`, not yet checked (for the tests that
/// spawn it and signal it).
pub fn command(dir: &Path, args: &[&str]) -> Command {
    let mut c = Command::new(bin());
    c.args(args).current_dir(dir);
    c
}

/// The binary with `args` in `dir`, as assert_cmd runs it.
pub fn cmd(dir: &Path, args: &[&str]) -> assert_cmd::Command {
    let mut c = assert_cmd::Command::new(bin());
    c.args(args).current_dir(dir);
    c
}

/// The binary's output with `args` in `dir`, succeeding or not (the caller
/// checks which).
pub fn output(dir: &Path, args: &[&str]) -> Output {
    cmd(dir, args).output().expect("the binary starts")
}

/// Writes `grid` as `dir/grid.toml`, flies it as two shards and merges
/// them into `dir/all.jsonl` (each step must succeed).
pub fn sweep_shards_merged(dir: &Path, grid: &str) {
    std::fs::write(dir.join("grid.toml"), grid).unwrap();
    for k in ["1/2", "2/2"] {
        let out = format!("s{}.jsonl", &k[..1]);
        let args = [
            "sweep",
            "--grid",
            "grid.toml",
            "--shard",
            k,
            "-q",
            "--out",
            &out,
        ];
        assert!(output(dir, &args).status.success(), "shard {k}");
    }
    let args = [
        "merge",
        "s1.jsonl",
        "s2.jsonl",
        "--out",
        "all.jsonl",
        "--grid",
        "grid.toml",
    ];
    assert!(output(dir, &args).status.success(), "merge");
}

/// Runs the study `command` twice in `dir`: reading `all.jsonl` into
/// `read/` and flying `grid.toml` into `flown/`; asserts both succeeded and
/// that `doc` in each is the same after its heading and the line that says
/// how the runs came; returns that body.
pub fn read_as_flown(dir: &Path, command: &str, doc: &str) -> String {
    let read: &[&str] = &[command, "all.jsonl", "--out", "read", "-q"];
    let flown: &[&str] = &[command, "--grid", "grid.toml", "--out", "flown", "-q"];
    for args in [read, flown] {
        let out = output(dir, args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let body = |d: &str| {
        let text = std::fs::read_to_string(dir.join(d).join(doc)).unwrap();
        text.lines().skip(3).collect::<Vec<_>>().join("\n")
    };
    let read = body("read");
    assert_eq!(read, body("flown"));
    read
}

/// Runs the binary with `args` in `dir` and asserts that it succeeded
/// (assert_cmd's failure shows the command, its code and both streams).
pub fn surveil(dir: &Path, args: &[&str]) -> Output {
    cmd(dir, args).assert().success().get_output().clone()
}
