//! `surveil calibrate`: the search never reads a holdout target (changing
//! one's value leaves the answer bit-identical), a stopped search resumes
//! from its journal to the very answer of one uninterrupted run, and the
//! outputs are written.

use crate::common;

const SPEC: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/scenarios/studies/calibrate-small.toml"
);

/// A profile's keys without its comment lines (the header names the folder).
fn body(text: &str) -> String {
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .collect::<Vec<_>>()
        .join("\n")
}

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
    let body = |p: &str| body(&read(p));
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
    let body = |p: &str| body(&read(p));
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

#[test]
fn shards_search_their_starts_and_the_whole_search_reads_them_back() {
    let dir = common::tmp("calibrate-shards");
    let spec = spec(&dir, "s.toml", |t| t);
    common::surveil(&dir, &["calibrate", &spec, "--out", "one", "-q"]);
    for k in ["1/2", "2/2"] {
        let out = common::surveil(
            &dir,
            &["calibrate", &spec, "--out", "two", "--shard", k, "-q"],
        );
        assert!(String::from_utf8_lossy(&out.stderr).contains("run without --shard"));
    }
    let read = |p: &str| std::fs::read_to_string(dir.join(p)).unwrap();
    assert!(!dir.join("two/best.toml").exists());
    // Each shard searched one start of the two: its own journal, fit evaluations only.
    for j in ["two/journal-1.jsonl", "two/journal-2.jsonl"] {
        let t = read(j);
        assert!(t.lines().count() > 3, "{j}");
        assert!(t.lines().all(|l| l.contains("\"phase\":\"fit\"")), "{j}");
    }
    assert_ne!(read("two/journal-1.jsonl"), read("two/journal-2.jsonl"));
    common::surveil(&dir, &["calibrate", &spec, "--out", "two", "-q"]);
    // The whole search found every fit evaluation in the shards' journals:
    // it flew only the leaders, and reached the one-process answer.
    assert!(
        read("two/journal.jsonl")
            .lines()
            .all(|l| l.contains("\"phase\":\"leader\""))
    );
    let body = |p: &str| body(&read(p));
    assert_eq!(body("one/best.toml"), body("two/best.toml"));
    assert_eq!(read("one/history.csv"), read("two/history.csv"));
    // Both readings were searched: the history's to-and-fro goal takes both units.
    let history = read("one/history.csv");
    let goals: std::collections::BTreeSet<&str> = history
        .lines()
        .skip(1)
        .filter_map(|l| l.split(',').nth(4))
        .collect();
    assert_eq!(goals.into_iter().collect::<Vec<_>>(), ["0.25", "0.75"]);
    // A shard beyond the starts is refused.
    let out = common::output(&dir, &["calibrate", &spec, "--out", "x", "--shard", "3/3"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("has 2 start(s)"));
}

#[test]
fn sbatch_writes_the_array_of_starts_and_the_final_job() {
    let dir = common::tmp("calibrate-sbatch");
    let spec = spec(&dir, "s.toml", |t| t);
    common::surveil(
        &dir,
        &[
            "calibrate",
            &spec,
            "--sbatch",
            "2",
            "--sbatch-dir",
            "job",
            "--cpus-per-task",
            "1",
        ],
    );
    let read = |p: &str| std::fs::read_to_string(dir.join(p)).unwrap();
    let array = read("job/calibrate.sbatch");
    for want in [
        "#SBATCH --array=1-2",
        "--shard \"$SLURM_ARRAY_TASK_ID/2\"",
        "calibration.toml",
    ] {
        assert!(array.contains(want), "{want}:\n{array}");
    }
    assert!(read("job/best.sbatch").contains("calibrate calibration.toml --out ."));
    assert!(read("job/calibration.toml").contains("to_and_fro_goal"));
    let out = common::output(&dir, &["calibrate", &spec, "--sbatch", "3"]);
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("from 1 to the calibration's 2 start(s)")
    );
}

#[test]
fn fixed_keys_are_flown_by_every_evaluation_and_kept_in_the_answer() {
    let dir = common::tmp("calibrate-fixed");
    let plain = spec(&dir, "plain.toml", |t| {
        t.replace("iterations = 6", "iterations = 1")
    });
    let fixed = spec(&dir, "fixed.toml", |t| {
        t.replace(
            "iterations = 6\n",
            "iterations = 1\n\n[fixed.fields]\nformation_gain = 0.0\n",
        )
    });
    common::surveil(&dir, &["calibrate", &plain, "--out", "plain", "-q"]);
    common::surveil(&dir, &["calibrate", &fixed, "--out", "fixed", "-q"]);
    let read = |p: &str| std::fs::read_to_string(dir.join(p)).unwrap();
    assert!(read("fixed/best.toml").contains("formation_gain = 0.0"));
    assert!(!read("plain/best.toml").contains("formation_gain"));
    // The same points, flown without the formation field: other objectives.
    assert_ne!(read("plain/history.csv"), read("fixed/history.csv"));
    // A fixed key the model does not know is refused, naming it.
    let bad = spec(&dir, "bad.toml", |t| {
        t.replace(
            "iterations = 6\n",
            "iterations = 6\n\n[fixed.fields]\nnope = 1.0\n",
        )
    });
    let out = common::output(&dir, &["calibrate", &bad, "--out", "bad"]);
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("nope"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_journal_of_another_spec_is_not_read_back() {
    let dir = common::tmp("calibrate-stale");
    let a = spec(&dir, "a.toml", |t| {
        t.replace("iterations = 6", "iterations = 2")
    });
    // The same search with a fit target's value changed: every objective differs.
    let b = spec(&dir, "b.toml", |t| {
        t.replace("iterations = 6", "iterations = 2")
            .replace("value = 0.695", "value = 0.75")
    });
    common::surveil(&dir, &["calibrate", &a, "--out", "d", "-q"]);
    let out = common::surveil(&dir, &["calibrate", &b, "--out", "d", "-q"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("left out"), "{err}");
    common::surveil(&dir, &["calibrate", &b, "--out", "fresh", "-q"]);
    let read = |p: &str| std::fs::read_to_string(dir.join(p)).unwrap();
    assert_eq!(read("d/history.csv"), read("fresh/history.csv"));
}
