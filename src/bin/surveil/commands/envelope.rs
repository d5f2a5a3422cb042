//! `surveil envelope`: the article's three schemes over wind, turbulence,
//! loss and latency (docs/MODEL.md §9e, §9f), flown through the sweep queue
//! or read from a sweep's lines; ENVELOPE.md, envelope.csv, envelope.png.

use super::summarize::read_lines;
use super::sweep::{fly_lines, study_grid};
use crate::cli::EnvelopeArgs;
use crate::output::{Stop, say, write_atomic};
use anyhow::{Context, Result, anyhow, bail};
use surveil::experiments::envelope::{GRID, heatmap, read};

/// `--quick`: one seed, 1200 s.
const QUICK_S: f64 = 1200.0;

/// `surveil envelope`.
pub fn envelope(args: &EnvelopeArgs, stop: &Stop) -> Result<i32> {
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    if args.threads == Some(0) {
        bail!("--threads must be at least 1");
    }
    let threads = super::threads(args.threads.unwrap_or(0));
    let t = std::time::Instant::now();
    let lines = if args.files.is_empty() {
        fly_lines(
            &study_grid(args.grid.as_deref(), GRID, args.quick, QUICK_S)?,
            "envelope",
            threads,
            args.quiet,
            &args.out,
            stop,
        )?
    } else {
        read_lines(&args.files)?
    };
    let e = read(&lines);
    if e.cells.is_empty() {
        bail!("no runs to read");
    }
    let source = if args.files.is_empty() {
        format!(
            "Flown by `surveil envelope{}` in {:.0} s on {} thread(s), under the fitted defaults.",
            if args.quick { " --quick" } else { "" },
            t.elapsed().as_secs_f64(),
            threads
        )
    } else {
        format!("Read from {} run(s) of a sweep.", lines.len())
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
