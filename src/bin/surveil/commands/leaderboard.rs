//! `surveil leaderboard`: every strategy on one scale (docs/BENCHMARK.md),
//! flown through the sweep queue or read from a sweep's lines.

use super::summarize::read_lines;
use super::sweep::study_grid;
use crate::cli::LeaderboardArgs;
use crate::output::{Stop, say, write_atomic};
use anyhow::{Context, Result, anyhow, bail};
use surveil::experiments::leaderboard::{figure, learned, learned_section, report};

/// The built-in grid: scenarios/studies/leaderboard.toml.
const GRID: &str = include_str!("../../../../scenarios/studies/leaderboard.toml");

/// `--quick`: one seed, 1200 s.
const QUICK_S: f64 = 1200.0;

/// `surveil leaderboard`.
pub fn leaderboard(args: &LeaderboardArgs, stop: &Stop) -> Result<i32> {
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    if args.threads == Some(0) {
        bail!("--threads must be at least 1");
    }
    let threads = super::threads(args.threads.unwrap_or(0));
    let t = std::time::Instant::now();
    let lines = if args.files.is_empty() {
        super::sweep::fly_lines(
            &study_grid(args.grid.as_deref(), GRID, args.quick, QUICK_S)?,
            "leaderboard",
            threads,
            args.quiet,
            &args.out,
            stop,
        )?
    } else {
        read_lines(&args.files)?
    };
    let r = report(&lines);
    let source = if args.files.is_empty() {
        format!(
            "Flown by `surveil leaderboard{}` in {:.0} s on {} thread(s).",
            if args.quick { " --quick" } else { "" },
            t.elapsed().as_secs_f64(),
            threads
        )
    } else {
        format!("Read from {} run(s) of a sweep.", r.runs)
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
