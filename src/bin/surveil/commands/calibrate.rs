//! `surveil calibrate SPEC.toml`: the search, resumable from its journal.

use crate::cli::CalibrateArgs;
use crate::load;
use crate::output::{Stop, say, write_atomic};
use anyhow::{Context, Result};
use std::io::Write;
use std::path::{Path, PathBuf};
use surveil::experiments::calibrate::{
    CalibrateError, Calibration, CalibrationFile, Evaluation, report, with_seeds,
};
use surveil::experiments::plots::{Series, line_chart};
use surveil::experiments::table::Table;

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
    // A shard journals into its own file; the whole search reads them all.
    let journal_path = match args.shard {
        Some(s) => args.out.join(format!("journal-{}.jsonl", s.k)),
        None => args.out.join("journal.jsonl"),
    };
    let mut journal = Vec::new();
    for path in journals(&args.out, &journal_path)? {
        let Ok(text) = std::fs::read_to_string(&path) else {
            continue;
        };
        let before = journal.len();
        for (i, line) in text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
        {
            // A line cut short by a kill is the last one: the rest stands.
            match serde_json::from_str::<Evaluation>(line) {
                Ok(e) => journal.push(e),
                Err(_) => eprintln!(
                    "note: {}:{}: an unfinished line, left out",
                    path.display(),
                    i + 1
                ),
            }
        }
        if journal.len() > before {
            eprintln!(
                "resuming: {} evaluations in {}",
                journal.len() - before,
                path.display()
            );
        }
    }
    let mut out = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(&journal_path)
        .with_context(|| format!("cannot write {}", journal_path.display()))?;
    let pb = indicatif::ProgressBar::new_spinner();
    if args.quiet {
        pb.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    }
    let bar = pb.clone();
    let mut best = f64::INFINITY;
    let write = Box::new(move |e: &Evaluation| {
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
    });
    let threads = super::threads(args.threads.unwrap_or(0));
    let any = || stop.any();
    let cal = Calibration::new(file, fit_runs, leader_runs, journal, write, threads, &any)?;
    if cal.stale > 0 {
        eprintln!(
            "note: {} journal line(s) of another grid, fixed keys, parameters or fit targets left out; \
             they are flown again under this spec",
            cal.stale
        );
    }
    if let Some(shard) = args.shard {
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
        return match found {
            Ok(()) => {
                eprintln!(
                    "searched the starts of shard {}/{} into {}; run without --shard to report",
                    shard.k,
                    shard.count,
                    journal_path.display()
                );
                Ok(0)
            }
            Err(CalibrateError::Stopped) => Ok(stop.code()),
            Err(e) => Err(e.into()),
        };
    }
    let found = cal.run();
    pb.finish_and_clear();
    let best = match found {
        Ok(best) => best,
        Err(CalibrateError::Stopped) => {
            eprintln!(
                "stopped; the journal keeps {} evaluations: run the same command to resume",
                cal.history().len()
            );
            return Ok(stop.code());
        }
        Err(e) => return Err(e.into()),
    };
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
    let history = cal.history();
    let mut csv = vec![
        "evaluation".to_string(),
        "phase".into(),
        "objective".into(),
        "best".into(),
    ];
    csv.extend(cal.factors.iter().map(|f| format!("{}_unit", f.key)));
    let mut t = Table::new(&csv.iter().map(String::as_str).collect::<Vec<_>>());
    let (mut so_far, mut points) = (f64::INFINITY, Vec::new());
    for (i, e) in history.iter().enumerate() {
        if e.phase == "fit" {
            so_far = so_far.min(e.objective);
            points.push((i as f64 + 1.0, so_far));
        }
        let mut row = vec![
            (i + 1).to_string(),
            e.phase.clone(),
            e.objective.to_string(),
            so_far.to_string(),
        ];
        row.extend(e.x.iter().map(|v| v.to_string()));
        t.row(row);
    }
    write_atomic(&args.out.join("history.csv"), &t.csv())?;
    line_chart(
        &args.out.join("convergence.png"),
        "Calibration: the best objective so far",
        "evaluation",
        "objective (mean squared error, tolerances)",
        &[Series {
            label: "best so far".into(),
            points,
            color: [31, 119, 180, 255],
            markers: false,
            line: true,
        }],
    )
    .map_err(anyhow::Error::msg)?;
    let md = report(&cal.file, &best, &command);
    write_atomic(&args.out.join("report.md"), &md)?;
    say!("{}", md.trim_end());
    Ok(0)
}

/// The journals to read: `own` first, then the shards' (`journal-K.jsonl`) in `dir`.
fn journals(dir: &Path, own: &Path) -> Result<Vec<PathBuf>> {
    let mut out = vec![own.to_path_buf()];
    let mut shards: Vec<PathBuf> = std::fs::read_dir(dir)
        .with_context(|| format!("cannot read {}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("journal-") && n.ends_with(".jsonl"))
        })
        .filter(|p| p != own)
        .collect();
    shards.sort();
    out.extend(shards);
    Ok(out)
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
