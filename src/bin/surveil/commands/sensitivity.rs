//! `surveil sensitivity SPEC.toml`: the design, its runs, the screening.

use crate::cli::SensitivityArgs;
use crate::load;
use crate::output::{Stop, say, write_atomic};
use anyhow::{Context, Result, bail};
use surveil::experiments::sensitivity as report;
use surveil_core::batch::sensitivity::{Study, StudyFile};
use surveil_core::batch::sweep::{self, Shard};

/// `surveil sensitivity`.
pub fn sensitivity(args: &SensitivityArgs, stop: &Stop) -> Result<i32> {
    let name = args.spec.display().to_string();
    let text =
        std::fs::read_to_string(&args.spec).with_context(|| format!("cannot read {name}"))?;
    let file: StudyFile = toml::from_str(&text).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    let study = Study::new(file).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    let grid_runs = load::grid_runs(&study.file.grid)?;
    let all = study.runs(&grid_runs)?;
    if let Some(shards) = args.sbatch {
        // Every run is checked before the job is written.
        sweep::check_all(&all)?;
        return sbatch(args, &text, shards, all.len());
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    write_atomic(&args.out.join("design.csv"), &report::design_csv(&study))?;
    let lines = if args.from.is_empty() {
        let shard = args.shard.unwrap_or(Shard::ALL);
        let mine: Vec<_> = all.into_iter().filter(|r| shard.holds(r.index)).collect();
        // Every run is checked before any is flown.
        let runs = sweep::check_all(&mine)?;
        let flown = fly(args, &runs, stop)?;
        let Some(flown) = flown else {
            return Ok(stop.code());
        };
        let text: String = flown.iter().map(|l| l.to_string() + "\n").collect();
        if shard != Shard::ALL {
            let path = args.out.join(format!("runs-{}.jsonl", shard.k));
            write_atomic(&path, &text)?;
            say!(
                "{} runs (shard {}/{}) written to {}; analyse with --from once every shard is flown",
                flown.len(),
                shard.k,
                shard.count,
                path.display()
            );
            return Ok(0);
        }
        write_atomic(&args.out.join("runs.jsonl"), &text)?;
        flown
    } else {
        read_lines(&args.from, all.len())?
    };
    let values = study.metric_values(&lines);
    write_atomic(
        &args.out.join("outputs.csv"),
        &report::outputs_csv(&study, &values),
    )?;
    let results = study.analyse(&lines);
    let md = report::markdown(&study, &results);
    write_atomic(&args.out.join("sensitivity.md"), &md)?;
    write_atomic(&args.out.join("sensitivity.csv"), &report::csv(&results))?;
    report::plots(&args.out, &results).map_err(anyhow::Error::msg)?;
    say!("{}", md.trim_end());
    Ok(0)
}

/// `--sbatch N`: the study (its scenario files by absolute path), the job
/// array and the analysis job in `--sbatch-dir`.
fn sbatch(args: &SensitivityArgs, text: &str, shards: usize, runs: usize) -> Result<i32> {
    use surveil::experiments::sbatch::{analyse_script, sensitivity_script};
    if shards == 0 || shards > runs.max(1) {
        bail!("--sbatch {shards}: from 1 to the study's {runs} runs");
    }
    write_job(
        &JobFiles {
            dir: &args.sbatch_dir,
            cpus: args.cpus_per_task.or(args.threads),
            shards,
            count: runs,
            spec: (
                "study.toml",
                format!("The study of study.sbatch ({runs} runs)."),
            ),
            array: ("study.sbatch", sensitivity_script),
            last: ("analyse.sbatch", analyse_script),
        },
        text,
    )
}

/// The files of a job array and the job that runs after it.
pub(crate) struct JobFiles<'a> {
    /// `--sbatch-dir`.
    pub(crate) dir: &'a std::path::Path,
    /// CPUs per task (`--cpus-per-task`, else `--threads`; default 2).
    pub(crate) cpus: Option<usize>,
    /// Array tasks.
    pub(crate) shards: usize,
    /// What the shards split (runs, starts), for the scripts' comments.
    pub(crate) count: usize,
    /// The spec's file name in the folder, and its first comment line.
    pub(crate) spec: (&'a str, String),
    /// The array's script: its name and how it is written.
    pub(crate) array: (&'a str, fn(&surveil::experiments::sbatch::Job) -> String),
    /// The job after it (`--dependency=afterok`).
    pub(crate) last: (&'a str, fn(&surveil::experiments::sbatch::Job) -> String),
}

/// Writes a job's folder: the spec (its scenario files by absolute path),
/// the array and the job after it; says how to submit them.
pub(crate) fn write_job(f: &JobFiles, text: &str) -> Result<i32> {
    let shown = f.dir;
    std::fs::create_dir_all(shown).with_context(|| format!("cannot create {}", shown.display()))?;
    let dir =
        std::fs::canonicalize(shown).with_context(|| format!("cannot find {}", shown.display()))?;
    let table = job_spec(text)?;
    let surveil = std::env::current_exe().context("cannot find the surveil binary")?;
    let job = surveil::experiments::sbatch::Job {
        shards: f.shards,
        cpus: f.cpus.unwrap_or(2).max(1),
        dir: &dir,
        surveil: &surveil,
        runs: f.count,
    };
    write_atomic(
        &dir.join(f.spec.0),
        &format!("# {}\n{}", f.spec.1, toml::to_string(&table)?),
    )?;
    let script = (f.array.1)(&job);
    write_atomic(&dir.join(f.array.0), &script)?;
    write_atomic(&dir.join(f.last.0), &(f.last.1)(&job))?;
    say!("{}", script.trim_end());
    eprintln!(
        "wrote {d}/{}, {d}/{} and {d}/{}; submit with\n  \
         jid=$(sbatch --parsable {d}/{}) && sbatch --dependency=afterok:$jid {d}/{}",
        f.spec.0,
        f.array.0,
        f.last.0,
        f.array.0,
        f.last.0,
        d = shown.display()
    );
    Ok(0)
}

/// A study's or calibration's text for a job's folder: its grid's scenario
/// files by absolute path, so the jobs run from anywhere.
pub(crate) fn job_spec(text: &str) -> Result<toml::Table> {
    let mut table: toml::Table = toml::from_str(text)?;
    if let Some(toml::Value::Array(list)) =
        table.get_mut("grid").and_then(|g| g.get_mut("scenarios"))
    {
        for s in list.iter_mut() {
            if let Some(name) = s.as_str()
                && std::path::Path::new(name).is_file()
            {
                *s = toml::Value::String(std::fs::canonicalize(name)?.display().to_string());
            }
        }
    }
    Ok(table)
}

/// Flies `runs` with a progress bar; `None` when stopped.
fn fly(
    args: &SensitivityArgs,
    runs: &[(usize, String, surveil::Scenario)],
    stop: &Stop,
) -> Result<Option<Vec<serde_json::Value>>> {
    let threads = super::threads(args.threads.unwrap_or(0));
    let pb = crate::output::runs_bar("sensitivity", runs.len(), args.quiet);
    let mut out = Vec::with_capacity(runs.len());
    let mut on_line = |line: &sweep::SweepLine| {
        out.push(serde_json::to_value(line).unwrap_or_default());
        pb.inc(1);
    };
    sweep::fly(runs, threads, &|| stop.any(), &mut on_line);
    pb.finish_and_clear();
    Ok((!stop.any()).then_some(out))
}

/// The lines of `files`, which must hold every one of the `count` runs once.
fn read_lines(files: &[std::path::PathBuf], count: usize) -> Result<Vec<serde_json::Value>> {
    let mut lines = Vec::new();
    let mut seen = vec![false; count];
    for f in files {
        let text =
            std::fs::read_to_string(f).with_context(|| format!("cannot read {}", f.display()))?;
        for (i, l) in text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
        {
            let v: serde_json::Value = serde_json::from_str(l)
                .with_context(|| format!("{}:{}: not a JSON line", f.display(), i + 1))?;
            let Some(run) = v["run"].as_u64().map(|r| r as usize).filter(|&r| r < count) else {
                bail!("{}:{}: no run index of this study", f.display(), i + 1);
            };
            if std::mem::replace(&mut seen[run], true) {
                bail!("{}:{}: run {run} is there twice", f.display(), i + 1);
            }
            lines.push(v);
        }
    }
    let missing = seen.iter().filter(|s| !**s).count();
    if missing > 0 {
        bail!("{missing} of the study's {count} runs are missing from the --from files");
    }
    Ok(lines)
}
