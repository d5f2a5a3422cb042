//! `surveil calibrate`: the search never reads a holdout target (changing
//! one's value leaves the answer bit-identical), a stopped search resumes
//! from its journal to the very answer of one uninterrupted run, and the
//! outputs are written.

use crate::common;

const SPEC: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/scenarios/studies/calibrate-small.toml"
);

fn spec(dir: &std::path::Path, name: &str, edit: impl Fn(String) -> String) -> String {
    let text = edit(std::fs::read_to_string(SPEC).unwrap());
    std::fs::write(dir.join(name), text).unwrap();
    name.to_string()
}

#[test]
fn a_holdout_target_never_moves_the_answer() {
    let dir = common::tmp("calibrate-holdout");
    let a = spec(&dir, "a.toml", |t| t);
    let b = spec(&dir, "b.toml", |t| {
        t.replace("value = 0.3\n", "value = 0.9\n")
    });
    assert_ne!(
        std::fs::read_to_string(dir.join(&a)).unwrap(),
        std::fs::read_to_string(dir.join(&b)).unwrap()
    );
    common::surveil(&dir, &["calibrate", &a, "--out", "a", "-q"]);
    common::surveil(&dir, &["calibrate", &b, "--out", "b", "-q"]);
    let read = |p: &str| std::fs::read_to_string(dir.join(p)).unwrap();
    let body = |p: &str| {
        read(p)
            .lines()
            .filter(|l| !l.starts_with('#'))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(body("a/best.toml"), body("b/best.toml"));
    assert_eq!(read("a/history.csv"), read("b/history.csv"));
    // The report judges the holdout against each its own value.
    assert!(read("a/report.md").contains("| holdout | 0.3 |"));
    assert!(read("b/report.md").contains("| holdout | 0.9 |"));
    for f in ["journal.jsonl", "convergence.png"] {
        assert!(dir.join("a").join(f).exists(), "{f}");
    }
}

#[test]
fn a_stopped_search_resumes_to_the_same_answer() {
    let dir = common::tmp("calibrate-resume");
    let full = spec(&dir, "full.toml", |t| t);
    let short = spec(&dir, "short.toml", |t| {
        t.replace("iterations = 6", "iterations = 2")
    });
    common::surveil(&dir, &["calibrate", &full, "--out", "one", "-q"]);
    // Stopped early (a shorter search), its last journal line cut short as a kill leaves it.
    common::surveil(&dir, &["calibrate", &short, "--out", "two", "-q"]);
    let journal = dir.join("two/journal.jsonl");
    let text = std::fs::read_to_string(&journal).unwrap();
    let flown_before = text.lines().count();
    std::fs::write(&journal, &text[..text.len() - 20]).unwrap();
    let out = common::surveil(&dir, &["calibrate", &full, "--out", "two", "-q"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("resuming:"), "{err}");
    let read = |p: &str| std::fs::read_to_string(dir.join(p)).unwrap();
    let body = |p: &str| {
        read(p)
            .lines()
            .filter(|l| !l.starts_with('#'))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(body("one/best.toml"), body("two/best.toml"));
    assert_eq!(read("one/history.csv"), read("two/history.csv"));
    // Only what the journal did not hold was flown: the search's evaluations
    // are one uninterrupted run's, the cut line flown again (the shorter run
    // also flew leaders of its own, which stay in its journal).
    let fits = |p: &str| {
        read(p)
            .lines()
            .filter(|l| l.ends_with('}') && l.contains("\"phase\":\"fit\""))
            .count()
    };
    assert_eq!(fits("one/journal.jsonl"), fits("two/journal.jsonl"));
    assert!(flown_before < read("one/journal.jsonl").lines().count());
}
