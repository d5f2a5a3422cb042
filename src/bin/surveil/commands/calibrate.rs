//! `surveil calibrate SPEC.toml`: the search, resumable from its journal.

use crate::cli::CalibrateArgs;
use crate::load;
use crate::output::{Stop, say, write_atomic};
use anyhow::{Context, Result};
use std::io::Write;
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
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    let journal_path = args.out.join("journal.jsonl");
    let mut journal = Vec::new();
    if let Ok(text) = std::fs::read_to_string(&journal_path) {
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
                    journal_path.display(),
                    i + 1
                ),
            }
        }
        if !journal.is_empty() {
            eprintln!(
                "resuming: {} evaluations in {}",
                journal.len(),
                journal_path.display()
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
        }],
    )
    .map_err(anyhow::Error::msg)?;
    let md = report(&cal.file, &best, &command);
    write_atomic(&args.out.join("report.md"), &md)?;
    say!("{}", md.trim_end());
    Ok(0)
}
