//! The README says what the program does: every command line in its `sh`
//! blocks runs as printed (in order, in one folder that sees the
//! repository's `scenarios/`, with the files its `<!-- file: NAME -->`
//! blocks hold), its synopses name exactly the flags
//! of each command's `--help`, its table lists exactly the built-in
//! scenarios, and it stays short enough to read in ten minutes.

use crate::common;

use std::collections::BTreeSet;
use std::io::{BufRead, BufReader};
use std::process::Stdio;
use std::time::{Duration, Instant};
use surveil_core::scenario::builtin;

/// How long a command that serves (`--web`) may take to print its URL
/// before the test calls it hung (a guard, not a speed check).
const HANG_GUARD: Duration = Duration::from_secs(120);

fn readme() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap()
}

/// The bodies of the README's fenced blocks in `lang`, in order.
fn blocks(lang: &str) -> Vec<String> {
    let text = readme();
    let fence = format!("```{lang}\n");
    text.split(&fence)
        .skip(1)
        .map(|b| b.split("```").next().unwrap().to_string())
        .collect()
}

/// The block that follows `<!-- file: NAME -->`.
pub fn file_block(name: &str) -> String {
    let text = readme();
    let marker = format!("<!-- file: {name} -->\n");
    let after = text
        .split(&marker)
        .nth(1)
        .unwrap_or_else(|| panic!("the README has no block for {name}"));
    let body = after.split_once("\n").unwrap().1;
    body.split("```").next().unwrap().to_string()
}

/// Every file block's name.
fn file_names() -> Vec<String> {
    readme()
        .split("<!-- file: ")
        .skip(1)
        .map(|s| s.split(" -->").next().unwrap().to_string())
        .collect()
}

/// A command line split into words, as a shell does for these lines:
/// white space separates, double quotes group, `#` starts a comment.
fn words(line: &str) -> Vec<String> {
    let (mut out, mut word, mut quoted, mut any) = (Vec::new(), String::new(), false, false);
    for c in line.chars() {
        match c {
            '"' => {
                quoted = !quoted;
                any = true;
            }
            '#' if !quoted && !any => break,
            c if c.is_whitespace() && !quoted => {
                if any {
                    out.push(std::mem::take(&mut word));
                    any = false;
                }
            }
            c => {
                word.push(c);
                any = true;
            }
        }
    }
    if any {
        out.push(word);
    }
    out
}

#[test]
fn the_words_of_a_line_are_a_shells() {
    assert_eq!(
        words(r#"surveil size --target "coverage>=0.9@3600" -q   # a comment"#),
        ["surveil", "size", "--target", "coverage>=0.9@3600", "-q"]
    );
}

/// Runs a command that serves until stopped: it must print its URL (on
/// standard error), then it is killed.
fn serve(dir: &std::path::Path, args: &[String]) {
    let mut child = common::command(dir, &args.iter().map(String::as_str).collect::<Vec<_>>())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let out = child.stderr.take().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(out).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                return;
            }
        }
    });
    let started = Instant::now();
    let url = loop {
        match rx.recv_timeout(Duration::from_millis(200)) {
            Ok(line) if line.contains("http://") => break Some(line),
            Ok(_) | Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
            Err(_) => break None,
        }
        if started.elapsed() > HANG_GUARD {
            break None;
        }
    };
    child.kill().ok();
    child.wait().ok();
    assert!(url.is_some(), "`{}` printed no URL", args.join(" "));
}

#[test]
fn every_command_line_runs_as_printed() {
    let dir = common::tmp("readme");
    // As from the repository's top: its scenario files are where the lines say.
    std::os::unix::fs::symlink(
        concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios"),
        dir.join("scenarios"),
    )
    .unwrap();
    for name in file_names() {
        std::fs::write(dir.join(&name), file_block(&name)).unwrap();
    }
    let ci = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/.ci/run")).unwrap();
    let mut ran = 0;
    for line in blocks("sh")
        .iter()
        .flat_map(|b| b.lines().map(str::to_string).collect::<Vec<_>>())
    {
        let w = words(&line);
        let args: Vec<String> = match w.iter().map(String::as_str).collect::<Vec<_>>().as_slice() {
            [] => continue,
            // This very test's command: CI must run it as the README prints it.
            ["cargo", "test", ..] => {
                let command = w.join(" ");
                assert!(ci.contains(&command), ".ci/run does not run `{command}`");
                continue;
            }
            // The Python package's lines: CI installs it as the README does,
            // and the package's tests run the example the README runs.
            ["python3", "-m", "venv", ..] => {
                assert!(line.contains("pip install './python[all]'"), "{line}");
                assert!(ci.contains("python3 -m venv") && ci.contains("'./python[all]'"));
                continue;
            }
            [".venv/bin/python", script, ..] => {
                let root = env!("CARGO_MANIFEST_DIR");
                assert!(
                    std::path::Path::new(root).join(script).is_file(),
                    "{script}"
                );
                let tests = std::fs::read_to_string(format!("{root}/python/tests/test_example.py"))
                    .unwrap();
                let name = script.rsplit('/').next().unwrap_or(script);
                assert!(tests.contains(name), "no Python test runs {script}");
                continue;
            }
            ["cargo", "run", "--release", "--", ..] => w[4..].to_vec(),
            ["surveil", ..] => w[1..].to_vec(),
            _ => panic!("a README command line this test cannot run: {line}"),
        };
        if args.iter().any(|a| a == "--web") {
            serve(&dir, &args);
        } else {
            let refs: Vec<&str> = args.iter().map(String::as_str).collect();
            common::surveil(&dir, &refs);
        }
        ran += 1;
    }
    assert!(ran >= 10, "only {ran} command lines found");
    // What the lines say they write is there.
    for file in [
        "surveil.rrd",
        "m.json",
        "t.csv",
        "loss.rrd",
        "report/REPORT.md",
        "runs.jsonl",
    ] {
        assert!(dir.join(file).exists(), "{file} was not written");
    }
}

/// The flags a synopsis names (`-q` as `--quiet`).
fn flags(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for token in text.split(|c: char| !(c.is_alphanumeric() || c == '-')) {
        if token == "-q" {
            out.insert("--quiet".to_string());
        } else if token.starts_with("--") && token.len() > 2 {
            out.insert(token.to_string());
        }
    }
    out
}

/// The flags a `--help` lists: the first long flag of each option line.
fn help_flags(help: &str) -> BTreeSet<String> {
    help.lines()
        .map(str::trim_start)
        .filter(|l| l.starts_with('-'))
        .filter_map(|l| l.split([' ', ',']).find(|t| t.starts_with("--")))
        .filter(|f| *f != "--help" && *f != "--version")
        .map(str::to_string)
        .collect()
}

#[test]
fn the_synopses_name_exactly_each_commands_flags() {
    let block = &blocks("text")[0];
    let mut synopses: Vec<(String, String)> = Vec::new();
    for line in block.lines() {
        if let Some(rest) = line.strip_prefix("surveil ") {
            let name = rest.split_whitespace().next().unwrap().to_string();
            synopses.push((name, rest.to_string()));
        } else if let Some(last) = synopses.last_mut() {
            last.1 += line;
        }
    }
    let help = common::output(std::path::Path::new("."), &["--help"]);
    let commands: BTreeSet<String> = String::from_utf8_lossy(&help.stdout)
        .split("Commands:")
        .nth(1)
        .unwrap()
        .split("Options:")
        .next()
        .unwrap()
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(str::to_string)
        .collect();
    let listed: BTreeSet<String> = synopses.iter().map(|(n, _)| n.clone()).collect();
    assert_eq!(
        listed, commands,
        "the README's commands against `surveil --help`"
    );
    let mut wrong = Vec::new();
    for (name, synopsis) in &synopses {
        let out = common::output(std::path::Path::new("."), &[name, "--help"]);
        let theirs = help_flags(&String::from_utf8_lossy(&out.stdout));
        let ours = flags(synopsis);
        if ours != theirs {
            wrong.push(format!(
                "{name}: the README lacks {:?}, names {:?} that it does not have",
                theirs.difference(&ours).collect::<Vec<_>>(),
                ours.difference(&theirs).collect::<Vec<_>>()
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn the_scenario_table_lists_every_builtin_and_only_them() {
    let text = readme();
    let table = text.split("## Built-in scenarios").nth(1).unwrap();
    let listed: BTreeSet<&str> = table
        .lines()
        .take_while(|l| !l.starts_with("## "))
        .filter_map(|l| l.strip_prefix("| `"))
        .filter_map(|l| l.split('`').next())
        .collect();
    let builtins: BTreeSet<&str> = builtin::BUILTIN.iter().map(|(n, _)| *n).collect();
    assert_eq!(listed, builtins);
}

#[test]
fn the_readme_is_read_in_ten_minutes() {
    let lines = readme().lines().count();
    assert!(lines <= 250, "the README has {lines} lines");
}
