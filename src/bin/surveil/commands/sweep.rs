//! `surveil sweep`: a grid of runs in parallel, one JSON line per run.

use crate::cli::SweepArgs;
use crate::load;
use crate::output::{Stop, check_writable, say, write_atomic};
use anyhow::{Context, Result, bail};
use surveil::driver::threads;
use surveil::experiments::sweep::{self, Grid, MAX_RUNS, Shard};
use surveil::scenario::builtin;

/// `--seeds`: a list `1,2,5` or an inclusive range `1..10`.
pub fn parse_seeds(s: &str) -> Result<Vec<u64>> {
    if let Some((a, b)) = s.split_once("..") {
        let (a, b): (u64, u64) = (
            a.trim()
                .parse()
                .with_context(|| format!("--seeds {s}: `{a}` is not a seed"))?,
            b.trim()
                .parse()
                .with_context(|| format!("--seeds {s}: `{b}` is not a seed"))?,
        );
        if b < a {
            bail!("--seeds {s}: the range is empty");
        }
        if b - a >= MAX_RUNS as u64 {
            bail!("--seeds {s}: more than {MAX_RUNS} seeds");
        }
        return Ok((a..=b).collect());
    }
    s.split(',')
        .map(|x| {
            x.trim()
                .parse()
                .with_context(|| format!("--seeds {s}: `{x}` is not a seed"))
        })
        .collect()
}

/// The grid of a sweep: the `--grid` file, then the flags over it.
pub fn grid(args: &SweepArgs) -> Result<Grid> {
    let mut grid = match &args.grid {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("cannot read {}", path.display()))?;
            toml::from_str::<Grid>(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?
        }
        None => Grid::default(),
    };
    grid.scenarios.extend(args.scenarios.iter().cloned());
    fn set<T: Clone>(axis: &mut Vec<T>, flag: &[T]) {
        if !flag.is_empty() {
            *axis = flag.to_vec();
        }
    }
    set(&mut grid.schemes, &args.schemes);
    set(&mut grid.uavs, &args.uavs);
    set(&mut grid.speeds, &args.speeds);
    set(&mut grid.rc, &args.rc);
    if let Some(s) = &args.seeds {
        grid.seeds = parse_seeds(s)?;
    }
    if args.duration.is_some() {
        grid.duration = args.duration;
    }
    Ok(grid)
}

/// `surveil sweep`.
pub fn sweep(args: &SweepArgs, stop: &Stop) -> Result<i32> {
    let grid = grid(args)?;
    if grid.count() > MAX_RUNS {
        bail!(
            "the grid holds {} runs, more than the limit of {MAX_RUNS}: split it, or narrow an axis",
            grid.count()
        );
    }
    let all = grid.expand(|name| load::load(name).map(|l| l.file), builtin::DEFAULT)?;
    let shard = args.shard.unwrap_or(Shard::ALL);
    let mine: Vec<_> = all.into_iter().filter(|r| shard.holds(r.index)).collect();
    let runs = sweep::check_all(&mine)?;
    if args.dry_run {
        let steps: u64 = runs
            .iter()
            .map(|(_, _, sc)| sc.steps() * sc.uavs() as u64)
            .sum();
        say!(
            "{} runs checked{}, {:.2e} UAV-steps in all; none flown (--dry-run)",
            runs.len(),
            if shard == Shard::ALL {
                String::new()
            } else {
                format!(" in shard {}/{}", shard.k, shard.count)
            },
            steps as f64
        );
        return Ok(0);
    }
    if let Some(path) = &args.out {
        check_writable(path)?;
    }
    let (threads, note) = threads::resolve(args.threads.unwrap_or(0));
    if args.threads == Some(0) {
        bail!("--threads must be at least 1");
    }
    if let Some(note) = note {
        eprintln!("note: {note}");
    }
    let pb = indicatif::ProgressBar::new(runs.len() as u64);
    if args.quiet {
        pb.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    } else {
        pb.set_style(
            indicatif::ProgressStyle::with_template("sweep [{bar:30}] {pos}/{len} runs, eta {eta}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
    }
    let mut text = String::new();
    let mut on_line = |line: &sweep::SweepLine| {
        let json = serde_json::to_string(line).unwrap_or_default();
        if args.out.is_some() {
            text.push_str(&json);
            text.push('\n');
        } else {
            say!("{json}");
        }
        pb.inc(1);
    };
    let done = sweep::fly(&runs, threads, &|| stop.any(), &mut on_line);
    pb.finish_and_clear();
    if let Some(path) = &args.out {
        write_atomic(path, &text)?;
    }
    eprintln!(
        "{done} of {} runs{} written{}",
        runs.len(),
        if shard == Shard::ALL {
            String::new()
        } else {
            format!(" (shard {}/{})", shard.k, shard.count)
        },
        args.out
            .as_ref()
            .map(|p| format!(" to {}", p.display()))
            .unwrap_or_default()
    );
    if stop.any() {
        return Ok(stop.code());
    }
    Ok(0)
}
