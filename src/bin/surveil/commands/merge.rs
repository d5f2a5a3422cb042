//! `surveil merge`: a sweep's shards back into one file, in grid order.

use super::sweep::load_grid;
use crate::cli::MergeArgs;
use crate::output::write_atomic;
use anyhow::{Context, Result, bail};
use surveil::experiments::merge::{self, shards_of};
use surveil_core::scenario::builtin;

/// `surveil merge`.
pub fn merge(args: &MergeArgs) -> Result<i32> {
    let mut lines = Vec::new();
    for f in &args.files {
        let text =
            std::fs::read_to_string(f).with_context(|| format!("cannot read {}", f.display()))?;
        lines.extend(merge::read(&f.display().to_string(), &text)?);
    }
    let total = match &args.grid {
        Some(path) => {
            let grid = load_grid(path)?;
            Some(
                grid.expand(
                    |name| crate::load::load(name).map(|l| l.file),
                    builtin::DEFAULT,
                )?
                .len(),
            )
        }
        None => None,
    };
    let m = merge::merge(lines, total);
    let clashes: Vec<String> = m
        .duplicated
        .iter()
        .filter(|d| d.2)
        .map(|d| format!("run {} ({} lines)", d.0, d.1))
        .collect();
    if !clashes.is_empty() {
        bail!(
            "runs with different results in different lines: {} (the shards flew other grids?)",
            clashes.join(", ")
        );
    }
    for (run, copies, _) in &m.duplicated {
        eprintln!("note: run {run} is there {copies} times with the same results; kept once");
    }
    if !m.missing.is_empty() {
        let list = |runs: &[usize]| {
            runs.iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        };
        match args.shards {
            Some(n) => {
                for (k, runs) in shards_of(&m.missing, n) {
                    eprintln!(
                        "missing: runs {} — re-fly them with `surveil sweep --grid ... --shard {k}/{n} --out runs-{k}.jsonl`",
                        list(&runs)
                    );
                }
            }
            None => eprintln!(
                "missing: runs {} (give --shards N to name their shards)",
                list(&m.missing)
            ),
        }
        bail!(
            "{} of {} runs missing; {} not written",
            m.missing.len(),
            m.missing.len() + m.lines.len(),
            args.out.display()
        );
    }
    let text: String = m.lines.iter().map(|l| l.text.clone() + "\n").collect();
    write_atomic(&args.out, &text)?;
    eprintln!(
        "{} runs from {} files merged into {}, in grid order",
        m.lines.len(),
        args.files.len(),
        args.out.display()
    );
    Ok(0)
}
