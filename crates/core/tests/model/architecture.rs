//! The shape of the core's sources, checked from their text: its module
//! graph has no cycle, and it is a ladder (rules → named → shape → world →
//! air → coverage → swarm → metrics → scenario → sim → driver → batch) where
//! each rung imports only the rungs below it, so that the model can be read
//! without the file format (only `sim` reads a `Scenario`). The root crate's
//! edges are checked by its own tests (tests/cli/architecture.rs). That the
//! core imports no edge the compiler checks: it does not depend on the root
//! crate. The graph reader is surveil-testkit's `modules`.

use std::path::Path;
use surveil_testkit::modules::{Crate, above_rung, assert_no_cycles, code, cycles};

/// The core's rungs, lowest first.
const CORE: [&str; 12] = [
    "rules", "named", "shape", "world", "air", "coverage", "swarm", "metrics", "scenario", "sim",
    "driver", "batch",
];

fn lib() -> Crate {
    Crate::read(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src"), "lib.rs")
}

#[test]
fn the_core_has_no_module_cycles() {
    assert_no_cycles(&lib().graph(), 40, "the core");
}

#[test]
fn the_core_is_a_ladder() {
    let g = lib().graph();
    // The rungs do import each other downwards (so the graph was read).
    assert!(g[&vec!["sim".to_string()]].contains(&vec!["scenario".to_string()]));
    assert!(
        g[&vec!["swarm".into(), "fields".into()]]
            .iter()
            .any(|m| m[0] == "world")
    );
    let wrong = above_rung(&g, &CORE);
    assert!(
        wrong.is_empty(),
        "the core imports above its rung:\n{}",
        wrong.join("\n")
    );
}

/// a brace group, and a `super::` path.
#[test]
fn the_checker_sees_cycles_through_reexports_and_groups() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::create_dir_all(dir.join("viz")).unwrap();
    std::fs::write(dir.join("lib.rs"), "pub mod viz;\n").unwrap();
    std::fs::write(
        dir.join("viz/mod.rs"),
        "pub mod logger;\npub mod events;\npub use logger::{Logger, f2};\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("viz/logger.rs"),
        "use super::events::log;\npub fn f2() {}\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("viz/events.rs"),
        "use crate::viz::{f2, other::*};\n// use super::logger::nothing;\n",
    )
    .unwrap();
    let g = Crate::read(dir, "lib.rs").graph();
    let found = cycles(&g);
    assert_eq!(found.len(), 1, "{g:?}");
    let mut cycle = found[0].clone();
    cycle.sort();
    assert_eq!(cycle, ["viz/events", "viz/logger"]);
    std::fs::write(dir.join("viz/events.rs"), "pub fn log() {}\n").unwrap();
    assert!(cycles(&Crate::read(dir, "lib.rs").graph()).is_empty());
    // A core rung importing a higher one, through `super::super`.
    std::fs::create_dir_all(dir.join("world")).unwrap();
    std::fs::write(
        dir.join("lib.rs"),
        "pub mod viz;\npub mod world;\npub mod sim;\n",
    )
    .unwrap();
    std::fs::write(dir.join("sim.rs"), "pub struct Simulation;\n").unwrap();
    std::fs::write(dir.join("world/mod.rs"), "pub mod index;\n").unwrap();
    std::fs::write(
        dir.join("world/index.rs"),
        "use super::super::sim::Simulation;\n",
    )
    .unwrap();
    let wrong = above_rung(&Crate::read(dir, "lib.rs").graph(), &CORE);
    assert_eq!(wrong, ["world/index imports sim"]);
}

/// Where the core's code (not its comments or tests) writes a command-line
/// flag (`--speed`): the core names a key and an override's knob, and each
/// edge spells its own (docs/ARCHITECTURE.md, "errors").
fn flags_spelled(text: &str) -> Vec<String> {
    text.lines()
        .filter(|l| l.contains('"'))
        .filter(|l| {
            l.match_indices("--")
                .any(|(i, _)| l[i + 2..].starts_with(|c: char| c.is_ascii_lowercase()))
        })
        .map(|l| l.trim().to_string())
        .collect()
}

#[test]
fn no_core_string_spells_a_command_line_flag() {
    let core = lib();
    let mut found = Vec::new();
    for path in core.files.values() {
        for line in flags_spelled(&code(path)) {
            found.push(format!("{}: {line}", path.display()));
        }
    }
    assert!(
        found.is_empty(),
        "the core spells flags:\n{}",
        found.join("\n")
    );
    // The check sees one.
    assert_eq!(
        flags_spelled("let m = format!(\"--speed {v}: too fast\");").len(),
        1
    );
}
