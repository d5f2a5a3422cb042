//! `surveil leaderboard`: every strategy on one scale (docs/BENCHMARK.md),
//! flown through the sweep queue or read from a sweep's lines.

use super::sweep::{Study, study_lines};
use crate::cli::LeaderboardArgs;
use crate::output::{Stop, say, write_atomic};
use anyhow::{Result, anyhow, bail};
use surveil::experiments::leaderboard::{figure, learned, learned_section, report};

/// The built-in grid: scenarios/studies/leaderboard.toml.
const GRID: &str = include_str!("../../../../scenarios/studies/leaderboard.toml");

/// `--quick`: one seed, 1200 s.
const QUICK_S: f64 = 1200.0;

/// `surveil leaderboard`.
pub fn leaderboard(args: &LeaderboardArgs, stop: &Stop) -> Result<i32> {
    let study = Study {
        name: "leaderboard",
        files: &args.files,
        grid: args.grid.as_deref(),
        builtin: GRID,
        quick: args.quick,
        quick_s: QUICK_S,
        threads: args.threads,
        quiet: args.quiet,
        out: &args.out,
    };
    let (lines, came) = study_lines(&study, stop)?;
    let r = report(&lines);
    let source = match came.flown_by(&study) {
        Some(flown) => format!("{flown}."),
        None => format!("Read from {} run(s) of a sweep.", r.runs),
    };
    let learned = match std::fs::read_to_string(&args.learning) {
        Ok(text) => learned_section(&learned(&text), &lines),
        Err(_) => format!(
            "## The learned policies\n\n{} was not found: left out.\n",
            args.learning.display()
        ),
    };
    let doc = format!(
        "# Every strategy on one scale\n\n{source} {} runs; {} collision(s) and {} incursion(s) \
         in all; {} run(s) with a mean age under its bound (there can be none).\n\n{}\n{learned}",
        r.runs, r.unsafe_events.0, r.unsafe_events.1, r.beaten, r.markdown
    );
    write_atomic(&args.out.join("BENCHMARK.md"), &doc)?;
    write_atomic(&args.out.join("leaderboard.csv"), &r.csv)?;
    let png = args.out.join("leaderboard.png");
    figure(&png, &r).map_err(|e| anyhow!(e))?;
    say!(
        "{}",
        r.markdown
            .lines()
            .take_while(|l| !l.starts_with("A ratio"))
            .collect::<Vec<_>>()
            .join("\n")
            .trim_end()
    );
    eprintln!(
        "wrote {}/BENCHMARK.md, leaderboard.csv and leaderboard.png",
        args.out.display()
    );
    if r.beaten > 0 {
        bail!(
            "{} run(s) beat the bound: a bug in the bound or the metrics",
            r.beaten
        );
    }
    Ok(0)
}
