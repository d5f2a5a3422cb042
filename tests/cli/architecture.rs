//! The shape of the root crate's sources, checked from their text: neither
//! its library nor its binary has a module cycle, and its edges are a ladder
//! of their own (viz → session → experiments), each rung importing only the
//! rungs below it. The graph reader is surveil-testkit's `modules`.

use std::path::{Path, PathBuf};
use surveil_testkit::modules::{Crate, above_rung, cycles};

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
    let g = edges().graph();
    assert!(g.len() > 25, "found only {} modules", g.len());
    let found = cycles(&g);
    assert!(found.is_empty(), "module cycles in the root: {found:?}");
}

#[test]
fn the_binary_has_no_module_cycles() {
    let root = repo("src/bin/surveil");
    let g = Crate::read(&root, "main.rs").graph();
    assert!(g.len() > 8, "found only {} modules", g.len());
    let found = cycles(&g);
    assert!(found.is_empty(), "module cycles in the binary: {found:?}");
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
