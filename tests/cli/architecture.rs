//! The shape of the root crate's sources, checked from their text: neither
//! its library nor its binary has a module cycle, and its edges are a ladder
//! of their own (viz → session → experiments), each rung importing only the
//! rungs below it. The graph reader is surveil-testkit's `modules`.

use std::path::{Path, PathBuf};
use surveil_testkit::modules::{Crate, above_rung, assert_no_cycles};

/// The root crate's rungs above the core, lowest first.
const EDGES: [&str; 3] = ["viz", "session", "experiments"];

/// A folder of the root crate, from its top.
fn repo(dir: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(dir)
}

fn edges() -> Crate {
    Crate::read(&repo("src"), "lib.rs")
}

#[test]
fn the_library_has_no_module_cycles() {
    assert_no_cycles(&edges().graph(), 25, "the root");
}

#[test]
fn the_binary_has_no_module_cycles() {
    let root = repo("src/bin/surveil");
    assert_no_cycles(&Crate::read(&root, "main.rs").graph(), 8, "the binary");
}

#[test]
fn the_edges_are_a_ladder() {
    let g = edges().graph();
    assert!(
        g[&vec!["session".to_string()]]
            .iter()
            .any(|m| m[0] == "viz"),
        "the graph was not read"
    );
    let wrong = above_rung(&g, &EDGES);
    assert!(
        wrong.is_empty(),
        "an edge imports above its rung:\n{}",
        wrong.join("\n")
    );
}
