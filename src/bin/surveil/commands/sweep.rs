//! `surveil sweep`: a grid of runs in parallel, one JSON line per run.

use crate::cli::SweepArgs;
use crate::load;
use crate::output::{Stop, check_writable, say, write_atomic};
use anyhow::{Context, Result, bail};
use surveil::experiments::sweep::{self, Grid, MAX_RUNS, Shard};
use surveil_core::scenario::builtin;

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

/// A sweep file.
pub fn load_grid(path: &std::path::Path) -> Result<Grid> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    toml::from_str::<Grid>(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}

/// The grid of a sweep: the `--grid` file, then the flags over it.
pub fn grid(args: &SweepArgs) -> Result<Grid> {
    let mut grid = match &args.grid {
        Some(path) => load_grid(path)?,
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
    if args.params.is_some() {
        grid.params = args.params.clone();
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
    let all = load::grid_runs(&grid)?;
    let shard = args.shard.unwrap_or(Shard::ALL);
    let mine: Vec<_> = all.into_iter().filter(|r| shard.holds(r.index)).collect();
    let runs = sweep::check_all(&mine)?;
    if let Some(shards) = args.sbatch {
        return sbatch(args, grid, shards, runs.len());
    }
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
    if args.threads == Some(0) {
        bail!("--threads must be at least 1");
    }
    let threads = super::threads(args.threads.unwrap_or(0));
    let pb = crate::output::runs_bar("sweep", runs.len(), args.quiet);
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

/// `--sbatch N`: the grid, the job array and the merge job in `--sbatch-dir`.
fn sbatch(args: &SweepArgs, mut grid: Grid, shards: usize, runs: usize) -> Result<i32> {
    use surveil::experiments::sbatch::{Job, merge_script, sweep_script};
    if shards == 0 || shards > runs.max(1) {
        bail!("--sbatch {shards}: from 1 to the grid's {runs} runs");
    }
    let dir = &args.sbatch_dir;
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let dir =
        std::fs::canonicalize(dir).with_context(|| format!("cannot find {}", dir.display()))?;
    // Scenario files by absolute path: the jobs run in the job's folder.
    for s in &mut grid.scenarios {
        let p = std::path::Path::new(s.as_str());
        if p.is_file() {
            *s = std::fs::canonicalize(p)?.display().to_string();
        }
    }
    if grid.scenarios.is_empty() {
        grid.scenarios.push(builtin::DEFAULT.into());
    }
    let surveil = std::env::current_exe().context("cannot find the surveil binary")?;
    let job = Job {
        shards,
        cpus: args.cpus_per_task.or(args.threads).unwrap_or(2).max(1),
        dir: &dir,
        surveil: &surveil,
        runs,
    };
    let toml = toml::to_string(&grid).context("cannot write the grid")?;
    write_atomic(
        &dir.join("sweep.toml"),
        &format!("# The grid of sweep.sbatch ({runs} runs).\n{toml}"),
    )?;
    let script = sweep_script(&job);
    write_atomic(&dir.join("sweep.sbatch"), &script)?;
    write_atomic(&dir.join("merge.sbatch"), &merge_script(&job))?;
    say!("{}", script.trim_end());
    eprintln!(
        "wrote {0}/sweep.toml, {0}/sweep.sbatch and {0}/merge.sbatch; submit with\n  \
         jid=$(sbatch --parsable {0}/sweep.sbatch) && sbatch --dependency=afterok:$jid {0}/merge.sbatch",
        dir.display()
    );
    Ok(0)
}

/// Flies `grid` through the sweep queue on `threads` (a progress bar named
/// `what` unless `quiet`), every run in grid order, and writes the lines
/// to `out/runs.jsonl`; nothing is written if it is stopped.
fn fly_lines(
    grid: &Grid,
    what: &str,
    threads: usize,
    quiet: bool,
    out: &std::path::Path,
    stop: &crate::output::Stop,
) -> Result<Vec<serde_json::Value>> {
    use surveil::experiments::sweep;
    if grid.count() > sweep::MAX_RUNS {
        anyhow::bail!(
            "the grid holds {} runs, more than {}",
            grid.count(),
            sweep::MAX_RUNS
        );
    }
    let runs = sweep::check_all(&crate::load::grid_runs(grid)?)?;
    let pb = crate::output::runs_bar(what, runs.len(), quiet);
    let mut lines = Vec::with_capacity(runs.len());
    let mut on_line = |line: &sweep::SweepLine| {
        lines.push(serde_json::to_value(line).unwrap_or_default());
        pb.inc(1);
    };
    let done = sweep::fly(&runs, threads, &|| stop.any(), &mut on_line);
    pb.finish_and_clear();
    if done < runs.len() {
        anyhow::bail!(
            "stopped after {done} of {} runs: nothing written",
            runs.len()
        );
    }
    let text: String = lines.iter().map(|l| format!("{l}\n")).collect();
    crate::output::write_atomic(&out.join("runs.jsonl"), &text)?;
    Ok(lines)
}

/// A study's grid: the `--grid` file, else the `builtin` text; with
/// `--quick`, one seed and `quick_s` s a run.
fn study_grid(
    path: Option<&std::path::Path>,
    builtin: &str,
    quick: bool,
    quick_s: f64,
) -> Result<Grid> {
    let mut grid = match path {
        Some(path) => load_grid(path)?,
        None => toml::from_str(builtin).map_err(|e| anyhow::anyhow!("the built-in grid: {e}"))?,
    };
    if quick {
        grid.seeds.truncate(1);
        grid.duration = Some(quick_s);
    }
    Ok(grid)
}

/// What a study command (`leaderboard`, `envelope`) reads: the sweep lines
/// given, or else its grid (the `--grid` file, or `builtin`), flown.
pub struct Study<'a> {
    /// The command's name, for its progress bar and its source line.
    pub name: &'a str,
    pub files: &'a [std::path::PathBuf],
    pub grid: Option<&'a std::path::Path>,
    pub builtin: &'a str,
    pub quick: bool,
    /// `--quick`'s seconds a run.
    pub quick_s: f64,
    pub threads: Option<usize>,
    pub quiet: bool,
    /// Where the flown lines go (`runs.jsonl`), made if missing.
    pub out: &'a std::path::Path,
}

/// How a study's runs came: flown (in `seconds`, on `threads`), or read.
pub enum Came {
    Flown { seconds: f64, threads: usize },
    Read,
}

impl Came {
    /// "Flown by `surveil NAME[ --quick]` in S s on T thread(s)", without a
    /// full stop; `None` for lines read.
    pub fn flown_by(&self, study: &Study<'_>) -> Option<String> {
        match *self {
            Came::Flown { seconds, threads } => Some(format!(
                "Flown by `surveil {}{}` in {seconds:.0} s on {threads} thread(s)",
                study.name,
                if study.quick { " --quick" } else { "" },
            )),
            Came::Read => None,
        }
    }
}

/// A study's lines: `study.out` made, the lines read, or its grid flown on
/// `--threads` (every core by default).
pub fn study_lines(
    study: &Study<'_>,
    stop: &crate::output::Stop,
) -> Result<(Vec<serde_json::Value>, Came)> {
    std::fs::create_dir_all(study.out)
        .with_context(|| format!("cannot create {}", study.out.display()))?;
    if study.threads == Some(0) {
        anyhow::bail!("--threads must be at least 1");
    }
    if !study.files.is_empty() {
        return Ok((super::summarize::read_lines(study.files)?, Came::Read));
    }
    let threads = super::threads(study.threads.unwrap_or(0));
    let t = std::time::Instant::now();
    let grid = study_grid(study.grid, study.builtin, study.quick, study.quick_s)?;
    let lines = fly_lines(&grid, study.name, threads, study.quiet, study.out, stop)?;
    let seconds = t.elapsed().as_secs_f64();
    Ok((lines, Came::Flown { seconds, threads }))
}
