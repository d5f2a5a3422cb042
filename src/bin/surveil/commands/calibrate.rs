//! `surveil calibrate SPEC.toml`: the search, resumable from its journal.

use crate::cli::CalibrateArgs;
use crate::load;
use crate::output::{Stop, say, write_atomic};
use anyhow::{Context, Result};
use std::io::Write;
use std::path::{Path, PathBuf};
use surveil::experiments::calibrate::{
    CalibrateError, Calibration, CalibrationFile, Evaluation, outputs, report, with_seeds,
};
use surveil_core::batch::sweep::Shard;

/// `surveil calibrate`.
pub fn calibrate(args: &CalibrateArgs, stop: &Stop) -> Result<i32> {
    let name = args.spec.display().to_string();
    let text =
        std::fs::read_to_string(&args.spec).with_context(|| format!("cannot read {name}"))?;
    let file: CalibrationFile =
        toml::from_str(&text).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    let fit_runs = load::grid_runs(&file.grid)?;
    let leader_runs = load::grid_runs(&with_seeds(&file.grid, &file.leader_seeds))?;
    if let Some(shards) = args.sbatch {
        return sbatch(args, &text, shards, &file);
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    let Journal { path, out, resumed } = Journal::open(args)?;
    let pb = indicatif::ProgressBar::new_spinner();
    if args.quiet {
        pb.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let write = journal_writer(out, pb.clone());
    let threads = super::threads(args.threads.unwrap_or(0));
    let any = || stop.any();
    let cal = Calibration::new(file, fit_runs, leader_runs, resumed, write, threads, &any)?;
    if cal.stale > 0 {
        eprintln!(
            "note: {} journal line(s) of another grid, fixed keys, parameters or fit targets left out; \
             they are flown again under this spec",
            cal.stale
        );
    }
    if let Some(shard) = args.shard {
        return search_shard(&cal, shard, &pb, &path, stop);
    }
    let found = cal.run();
    pb.finish_and_clear();
    match found {
        Ok(best) => write_outputs(args, &name, &cal, &best),
        Err(CalibrateError::Stopped) => {
            eprintln!(
                "stopped; the journal keeps {} evaluations: run the same command to resume",
                cal.history().len()
            );
            Ok(stop.code())
        }
        Err(e) => Err(e.into()),
    }
}

/// The journal this process appends to (a shard's own, or the whole
/// search's) and the evaluations every journal in `--out` already holds.
struct Journal {
    path: PathBuf,
    out: std::fs::File,
    resumed: Vec<Evaluation>,
}

impl Journal {
    fn open(args: &CalibrateArgs) -> Result<Self> {
        // A shard journals into its own file; the whole search reads them all.
        let path = match args.shard {
            Some(s) => args.out.join(format!("journal-{}.jsonl", s.k)),
            None => args.out.join("journal.jsonl"),
        };
        let files = outputs::journal_files(&args.out, &path)
            .with_context(|| format!("cannot read {}", args.out.display()))?;
        let resumed = outputs::read_journals(&files);
        for note in &resumed.notes {
            eprintln!("{note}");
        }
        let out = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&path)
            .with_context(|| format!("cannot write {}", path.display()))?;
        Ok(Self {
            path,
            out,
            resumed: resumed.evaluations,
        })
    }
}

/// What the search calls after each evaluation: one line appended to `out`,
/// and the spinner's best objective so far.
fn journal_writer(
    mut out: std::fs::File,
    bar: indicatif::ProgressBar,
) -> Box<dyn FnMut(&Evaluation) + Send> {
    let mut best = f64::INFINITY;
    Box::new(move |e: &Evaluation| {
        let line = serde_json::to_string(e).unwrap_or_default();
        // A failed write loses one evaluation of the record, which a resume flies again.
        let _ = writeln!(out, "{line}").and_then(|()| out.flush());
        if e.phase == "fit" {
            best = best.min(e.objective);
        }
        bar.set_message(format!(
            "calibrate: {} evaluation, best objective {best:.4}",
            e.phase
        ));
        bar.tick();
    })
}

/// `--shard K/N`: searches the shard's starts into its journal, no report.
fn search_shard(
    cal: &Calibration,
    shard: Shard,
    pb: &indicatif::ProgressBar,
    journal: &Path,
    stop: &Stop,
) -> Result<i32> {
    let starts = cal.starts().len();
    if shard.count > starts {
        anyhow::bail!(
            "--shard {}/{}: the calibration has {starts} start(s)",
            shard.k,
            shard.count
        );
    }
    let found = cal.search(shard);
    pb.finish_and_clear();
    match found {
        Ok(()) => {
            eprintln!(
                "searched the starts of shard {}/{} into {}; run without --shard to report",
                shard.k,
                shard.count,
                journal.display()
            );
            Ok(0)
        }
        Err(CalibrateError::Stopped) => Ok(stop.code()),
        Err(e) => Err(e.into()),
    }
}

/// The finished search's files in `--out`: best.toml, history.csv,
/// convergence.png and report.md (printed too).
fn write_outputs(
    args: &CalibrateArgs,
    name: &str,
    cal: &Calibration,
    best: &Evaluation,
) -> Result<i32> {
    let command = format!("surveil calibrate {name} --out {}", args.out.display());
    let header = format!(
        "The parameters `{command}` found (objective {:.4}, on the leaders' seeds).\nFly any command under them with --params {}/best.toml.",
        best.objective,
        args.out.display()
    );
    write_atomic(
        &args.out.join("best.toml"),
        &cal.profile_text(&best.x, &header),
    )?;
    let (history, points) = outputs::history(cal);
    write_atomic(&args.out.join("history.csv"), &history.csv())?;
    outputs::convergence_chart(&args.out.join("convergence.png"), points)
        .map_err(anyhow::Error::msg)?;
    let md = report(&cal.file, best, &command);
    write_atomic(&args.out.join("report.md"), &md)?;
    say!("{}", md.trim_end());
    Ok(0)
}

/// `--sbatch N`: the calibration (its scenario files by absolute path), the
/// job array of the starts' searches and the final job in `--sbatch-dir`.
fn sbatch(args: &CalibrateArgs, text: &str, shards: usize, file: &CalibrationFile) -> Result<i32> {
    use super::sensitivity::{JobFiles, write_job};
    use surveil::experiments::sbatch::{best_script, calibrate_script};
    let starts = surveil::experiments::calibrate::starts_of(file)?;
    if shards == 0 || shards > starts {
        anyhow::bail!("--sbatch {shards}: from 1 to the calibration's {starts} start(s)");
    }
    write_job(
        &JobFiles {
            dir: &args.sbatch_dir,
            cpus: args.cpus_per_task.or(args.threads),
            shards,
            count: starts,
            spec: (
                "calibration.toml",
                format!("The calibration of calibrate.sbatch ({starts} starts)."),
            ),
            array: ("calibrate.sbatch", calibrate_script),
            last: ("best.sbatch", best_script),
        },
        text,
    )
}
