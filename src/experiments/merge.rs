//! `surveil merge`: the JSON lines of a sweep's shards put back in grid
//! order, with the runs that are missing (a shard that failed or was
//! cancelled) or there twice, and the `--shard` that re-flies them.

use std::collections::BTreeMap;

/// A line of a sweep: its run index and its text as written.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Index in the whole grid.
    pub run: usize,
    /// The line, exactly as the shard wrote it.
    pub text: String,
}

/// Why lines could not be read.
#[derive(Debug, thiserror::Error)]
pub enum MergeError {
    /// A line is not a sweep's JSON line.
    #[error("{file}:{line}: not a line of surveil sweep ({reason})")]
    NotALine {
        /// The file.
        file: String,
        /// Its line number.
        line: usize,
        /// Why.
        reason: String,
    },
}

/// Reads the lines of one file (`name` for errors).
pub fn read(name: &str, text: &str) -> Result<Vec<Line>, MergeError> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| {
            let err = |reason: String| MergeError::NotALine {
                file: name.into(),
                line: i + 1,
                reason,
            };
            let v: serde_json::Value = serde_json::from_str(l).map_err(|e| err(e.to_string()))?;
            let run = v
                .get("run")
                .and_then(serde_json::Value::as_u64)
                .ok_or_else(|| err("no `run` index".into()))?;
            Ok(Line {
                run: run as usize,
                text: l.to_string(),
            })
        })
        .collect()
}

/// The merged sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Merged {
    /// One line per run, in grid order.
    pub lines: Vec<Line>,
    /// Runs of `0..total` with no line.
    pub missing: Vec<usize>,
    /// Runs with more than one line: (run, copies, whether the copies differ
    /// in more than their timing).
    pub duplicated: Vec<(usize, usize, bool)>,
}

/// A line's content without its timing keys, for telling a re-flown run
/// (the same results) from a clash (other results).
fn results(text: &str) -> serde_json::Value {
    surveil_core::metrics::without_timing(serde_json::from_str(text).unwrap_or_default())
}

/// Puts `lines` in grid order; `total` (the grid's size, if known) finds
/// the runs missing at the end too.
pub fn merge(lines: Vec<Line>, total: Option<usize>) -> Merged {
    let mut by_run: BTreeMap<usize, Vec<Line>> = BTreeMap::new();
    for l in lines {
        by_run.entry(l.run).or_default().push(l);
    }
    let end = total.unwrap_or_else(|| by_run.keys().next_back().map_or(0, |r| r + 1));
    let missing = (0..end).filter(|r| !by_run.contains_key(r)).collect();
    let mut duplicated = Vec::new();
    let mut out = Vec::new();
    for (run, mut copies) in by_run {
        if copies.len() > 1 {
            let first = results(&copies[0].text);
            let differ = copies.iter().any(|c| results(&c.text) != first);
            duplicated.push((run, copies.len(), differ));
        }
        out.push(copies.swap_remove(0));
    }
    Merged {
        lines: out,
        missing,
        duplicated,
    }
}

/// Runs grouped by the shard `K/N` that flies them (`run % N == K - 1`).
pub fn shards_of(runs: &[usize], count: usize) -> BTreeMap<usize, Vec<usize>> {
    let mut out: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for &r in runs {
        out.entry(r % count.max(1) + 1).or_default().push(r);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(run: usize, coverage: f64, wall: f64) -> Line {
        Line {
            run,
            text: format!("{{\"run\":{run},\"coverage_final\":{coverage},\"wall_time_s\":{wall}}}"),
        }
    }

    #[test]
    fn lines_come_back_in_order_with_the_gaps_and_the_copies() {
        let lines = vec![
            line(3, 0.3, 1.0),
            line(0, 0.1, 1.0),
            line(3, 0.3, 2.0),
            line(5, 0.5, 1.0),
            line(1, 0.2, 1.0),
            line(5, 0.9, 1.0),
        ];
        let m = merge(lines, Some(8));
        assert_eq!(
            m.lines.iter().map(|l| l.run).collect::<Vec<_>>(),
            [0, 1, 3, 5]
        );
        assert_eq!(m.missing, [2, 4, 6, 7]);
        // Run 3 was flown twice with the same results (only its timing differs); run 5 clashes.
        assert_eq!(m.duplicated, [(3, 2, false), (5, 2, true)]);
        let shards = shards_of(&m.missing, 4);
        assert_eq!(
            shards.into_iter().collect::<Vec<_>>(),
            [(1, vec![4]), (3, vec![2, 6]), (4, vec![7])]
        );
    }

    #[test]
    fn a_line_that_is_not_a_sweeps_is_named() {
        let e = read("runs-2.jsonl", "{\"run\":1}\nnot json\n").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("runs-2.jsonl:2: not a line of surveil sweep")
        );
        let e = read("x", "{\"coverage\":1}\n").unwrap_err();
        assert!(e.to_string().contains("no `run` index"));
    }
}
