//! `surveil compare`: schemes side by side, in parallel, in one recording.

use crate::cli::CompareArgs;
use crate::live::{Keys, ProgressLine};
use crate::load;
use crate::output::{Stop, positive, say, write_atomic};
use crate::sinks::Recording;
use anyhow::{Context, Result, bail};
use std::sync::Arc;
use surveil::Scheme;
use surveil::experiments::compare::{self, CompareOptions};
use surveil::viz::VizOptions;
use surveil_core::driver::{Control, Pace};
use surveil_core::named::Named;

/// `surveil compare`.
pub fn compare(args: &CompareArgs, stop: &Stop) -> Result<i32> {
    if args.overrides.scheme.is_some() {
        bail!("compare takes --schemes A,B,.. (it flies each of them), not --scheme");
    }
    let mut schemes = Vec::new();
    for name in &args.schemes {
        let s = Scheme::parse(name).map_err(|e| anyhow::anyhow!("--schemes: {e}"))?;
        if schemes.contains(&s) {
            bail!("--schemes names `{name}` twice");
        }
        schemes.push(s);
    }
    if schemes.is_empty() {
        bail!("--schemes needs at least one scheme");
    }
    let sc = load::scenario(args.scenario.as_deref(), &args.overrides)?;
    let recording = Recording::open(
        &args.sinks,
        "surveil-compare",
        "compare.rrd",
        &[&args.metrics],
    )?;
    let viz = VizOptions {
        log_every: positive("--log-every", args.log_every.unwrap_or(10.0))?,
        // Four small views: no force arrows, fewer heatmaps; a light recording.
        heatmap_every: 60.0,
        forces: false,
        live: recording.live(),
        ..VizOptions::default()
    };
    let rec = recording.rec();
    let rec = rec.as_ref();
    if !args.quiet {
        eprintln!(
            "flying {} schemes on {} ({} UAVs, {:.0} s) in parallel…",
            schemes.len(),
            sc.name(),
            sc.uavs(),
            sc.duration()
        );
    }
    let pace = recording.pace(&args.pace);
    let control = (pace != Pace::Max).then(|| Arc::new(Control::new(pace)));
    let bar = Arc::new(ProgressLine::new(0, false));
    let keys = match &control {
        Some(c) if recording.live() => Keys::start(Arc::clone(c), stop, Arc::clone(&bar)),
        _ => None,
    };
    let opts = CompareOptions {
        viz,
        pace,
        control: control.as_deref(),
    };
    let rows = compare::compare(&sc, &schemes, rec, &opts, &|| stop.any());
    drop(keys);
    let rows = rows.context("comparison failed")?;
    if let Some(rec) = rec {
        surveil::viz::stream::finish(rec);
    }
    if let Some(path) = &args.metrics {
        let lines: String = rows.iter().map(|r| r.to_json_line() + "\n").collect();
        write_atomic(path, &lines)?;
    }
    if !args.quiet {
        say!("{}", compare::summary_table(&sc, &rows).trim_end());
    }
    recording.report();
    if stop.any() {
        return Ok(stop.code());
    }
    Ok(recording.serve_until_stopped(stop, 0))
}
