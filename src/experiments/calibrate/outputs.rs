//! What a calibration leaves on disk besides its answer: the journals it
//! resumes from (its own, and each shard's), the history of every
//! evaluation as a table and the convergence chart. The binary only names
//! the files and writes them.

use super::{Calibration, Evaluation};
use crate::experiments::plots::{Series, line_chart};
use crate::experiments::table::Table;
use std::path::{Path, PathBuf};

/// The journals to read: `own` first, then the shards' (`journal-K.jsonl`)
/// in `dir`, in name order.
pub fn journal_files(dir: &Path, own: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut shards: Vec<PathBuf> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with("journal-") && n.ends_with(".jsonl"))
        })
        .filter(|p| p != own)
        .collect();
    shards.sort();
    let mut out = vec![own.to_path_buf()];
    out.extend(shards);
    Ok(out)
}

/// The evaluations a calibration resumes from, and what a user should read
/// about them (a line cut short, how many came from each file).
#[derive(Debug, Default)]
pub struct Resumed {
    /// Every evaluation read, in file order.
    pub evaluations: Vec<Evaluation>,
    /// One sentence each.
    pub notes: Vec<String>,
}

/// Reads the journals `paths` (a missing one is skipped). A line that does
/// not parse is one a kill cut short: it is left out, the rest stands.
pub fn read_journals(paths: &[PathBuf]) -> Resumed {
    let mut r = Resumed::default();
    for path in paths {
        let Ok(text) = std::fs::read_to_string(path) else {
            continue;
        };
        let before = r.evaluations.len();
        for (i, line) in text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
        {
            match serde_json::from_str::<Evaluation>(line) {
                Ok(e) => r.evaluations.push(e),
                Err(_) => r.notes.push(format!(
                    "note: {}:{}: an unfinished line, left out",
                    path.display(),
                    i + 1
                )),
            }
        }
        if r.evaluations.len() > before {
            r.notes.push(format!(
                "resuming: {} evaluations in {}",
                r.evaluations.len() - before,
                path.display()
            ));
        }
    }
    r
}

/// Every evaluation of `cal` as a row (`history.csv`: its number, phase,
/// objective, the best fit so far, the parameters in the unit cube), and
/// the best-so-far curve of the fit's evaluations.
pub fn history(cal: &Calibration) -> (Table, Vec<(f64, f64)>) {
    let mut head = vec![
        "evaluation".to_string(),
        "phase".into(),
        "objective".into(),
        "best".into(),
    ];
    head.extend(cal.factors.iter().map(|f| format!("{}_unit", f.key)));
    let mut t = Table::new(&head.iter().map(String::as_str).collect::<Vec<_>>());
    let (mut so_far, mut points) = (f64::INFINITY, Vec::new());
    for (i, e) in cal.history().iter().enumerate() {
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
    (t, points)
}

/// The convergence chart (`convergence.png`) of the best-so-far `points`.
pub fn convergence_chart(path: &Path, points: Vec<(f64, f64)>) -> Result<(), String> {
    line_chart(
        path,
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
}
