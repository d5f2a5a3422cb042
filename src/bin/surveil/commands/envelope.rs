//! `surveil envelope`: the article's three schemes over wind, turbulence,
//! loss and latency (docs/MODEL.md §9e, §9f), flown through the sweep queue
//! or read from a sweep's lines; ENVELOPE.md, envelope.csv, envelope.png.

use super::sweep::{Study, study_lines};
use crate::cli::EnvelopeArgs;
use crate::output::{Stop, say, write_atomic};
use anyhow::{Result, anyhow, bail};
use surveil::experiments::envelope::{GRID, heatmap, read};

/// `--quick`: one seed, 1200 s.
const QUICK_S: f64 = 1200.0;

/// `surveil envelope`.
pub fn envelope(args: &EnvelopeArgs, stop: &Stop) -> Result<i32> {
    let study = Study {
        name: "envelope",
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
    let e = read(&lines);
    if e.cells.is_empty() {
        bail!("no runs to read");
    }
    let source = match came.flown_by(&study) {
        Some(flown) => format!("{flown}, under the fitted defaults."),
        None => format!("Read from {} run(s) of a sweep.", lines.len()),
    };
    let doc = format!(
        "# The envelope of the claim\n\n{source} The article claims collision-free paths for \
         its three schemes; here they fly in wind (from the west), Dryden turbulence \
         (docs/MODEL.md §9e) and over lossy, delayed links (§9f).\n\n{}\n\
         ![Collisions and incursions per run](envelope.png)\n",
        e.markdown()
    );
    write_atomic(&args.out.join("ENVELOPE.md"), &doc)?;
    write_atomic(&args.out.join("envelope.csv"), &e.csv())?;
    heatmap(&args.out.join("envelope.png"), &e).map_err(|x| anyhow!(x))?;
    say!("{}", e.first_failing_table().trim_end());
    eprintln!(
        "wrote {}/ENVELOPE.md, envelope.csv and envelope.png",
        args.out.display()
    );
    Ok(0)
}
