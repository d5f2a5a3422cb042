//! `surveil run`: one scenario, with its recording, metrics and time series.

use crate::cli::{FlightArgs, OnOff, ReplayArgs, RunArgs};
use crate::live::{Keys, ProgressLine};
use crate::load;
use crate::output::{Stop, positive, say, write_atomic};
use crate::sinks::Recording;
use anyhow::{Result, anyhow, bail};
use std::sync::Arc;
use surveil::Scenario;
use surveil::session::{self, RunOptions};
use surveil::viz::{VizOptions, default_log_every};
use surveil_core::driver::{Control, Pace};
use surveil_core::metrics::{Summary, TimeSample};
use surveil_core::sim::actions::{ActionLog, Replayer};
use surveil_core::world::geo::tracks_geojson;

/// `surveil run`.
pub fn run(args: &RunArgs, stop: &Stop) -> Result<i32> {
    let sc = load::scenario(args.scenario.as_deref(), &args.overrides)?;
    fly(&sc, &args.flight, "surveil.rrd", None, stop)
}

/// `surveil replay`: the log's scenario, its orders at their steps, to the
/// step its episode ended at.
pub fn replay(args: &ReplayArgs, stop: &Stop) -> Result<i32> {
    let name = args.log.display().to_string();
    let text =
        std::fs::read_to_string(&args.log).map_err(|e| anyhow!("cannot read {name}: {e}"))?;
    let log = ActionLog::parse(&text).map_err(|e| anyhow!("{name}: {e}"))?;
    let sc = log.scenario().map_err(|e| anyhow!("{name}: {e}"))?;
    fly(
        &sc,
        &args.flight,
        "replay.rrd",
        Some(Replayer::new(log)),
        stop,
    )
    .map_err(|e| anyhow!("{name}: {e}"))
}

/// Flies `sc` (with `replay`'s orders, if any) into the sinks of `args`.
fn fly(
    sc: &Scenario,
    args: &FlightArgs,
    default_file: &str,
    replay: Option<Replayer>,
    stop: &Stop,
) -> Result<i32> {
    if let Some(k) = args.focus
        && k >= sc.uavs()
    {
        bail!("--focus {k}: the scenario has UAVs 0 to {}", sc.uavs() - 1);
    }
    let place = match &args.export_paths {
        Some(path) => Some(*sc.place().ok_or_else(|| {
            anyhow!(
                "--export-paths {}: the scenario has no place on the Earth: give it a [place] \
                 (a geojson file, or centre_lon_deg and centre_lat_deg)",
                path.display()
            )
        })?),
        None => None,
    };
    if let Some(dir) = &args.export_mission {
        let n = super::mission::export(sc, dir, args.mission_alt)?;
        if !args.quiet {
            say!("{n} missions written to {}", dir.display());
        }
    }
    let recording = Recording::open(
        &args.sinks,
        "surveil",
        default_file,
        &[&args.metrics, &args.timeseries, &args.export_paths],
    )?;
    let viz = VizOptions {
        log_every: match args.log_every {
            Some(v) => positive("--log-every", v)?,
            None => default_log_every(sc.uavs()),
        },
        heatmap_every: positive("--heatmap-every", args.heatmap_every)?,
        trail_window: positive("--trail-window", args.trail_window)?,
        forces: args.forces == OnOff::On,
        focus: args.focus,
        live: recording.live(),
    };
    let threads = super::threads(args.threads);
    let pace = recording.pace(&args.pace);
    let bar = Arc::new(ProgressLine::new(sc.steps(), !args.quiet));
    let control = (pace != Pace::Max).then(|| Arc::new(Control::new(pace)));
    let keys = match &control {
        Some(c) if recording.live() => Keys::start(Arc::clone(c), stop, Arc::clone(&bar)),
        _ => None,
    };
    let replayed = replay.is_some();
    let opts = RunOptions {
        viz,
        threads,
        pace,
        control,
        replay,
        tracks_every: place.map(|_| 1.0),
    };
    let out = session::run(sc, recording.rec(), &opts, &|| stop.any(), &|p| {
        bar.update(p)
    });
    drop(keys);
    bar.finish();
    let out = out?;
    if let Some(path) = &args.metrics {
        write_atomic(path, &(out.summary.to_json() + "\n"))?;
    }
    if let Some(path) = &args.timeseries {
        write_atomic(path, &TimeSample::csv(&out.samples))?;
    }
    if let (Some(path), Some(frame)) = (&args.export_paths, &place) {
        write_atomic(path, &(tracks_geojson(frame, &out.tracks) + "\n"))?;
    }
    if !args.quiet {
        print_summary(&out.summary);
    }
    recording.report();
    // A replayed episode may end before the scenario's duration, by itself.
    if out.summary.interrupted && (!replayed || stop.any()) {
        eprintln!(
            "interrupted at t = {:.1} s; the outputs hold the run so far",
            out.summary.run.duration_s
        );
        return Ok(stop.code());
    }
    Ok(recording.serve_until_stopped(stop, 0))
}

/// A measure beside the least any strategy could reach (docs/MODEL.md §9c).
fn bounded(v: f64, bound: f64, ratio: Option<f64>) -> String {
    match ratio {
        Some(r) => format!("{v:.0} s / {bound:.0} s ({r:.2}×)"),
        None => format!("{v:.0} s / —"),
    }
}

fn opt(v: Option<f64>, unit: &str) -> String {
    v.map_or("—".into(), |v| format!("{v:.1} {unit}"))
}

/// The short summary table on stdout.
pub fn print_summary(s: &Summary) {
    let mean = |v: &[u32]| v.iter().sum::<u32>() as f64 / v.len().max(1) as f64;
    say!(
        "{} · {} · {} UAVs · {:.0} s · seed {}",
        s.run.scenario,
        s.run.scheme,
        s.run.uavs,
        s.run.duration_s,
        s.run.seed
    );
    let rows = [
        (
            "coverage",
            format!("{:.1} %", 100.0 * s.cover.coverage_final),
        ),
        ("time to 90 %", opt(s.cover.time_to_90_s, "s")),
        (
            "sensed area (mean)",
            format!("{:.0} m²", s.cover.sensed_area_mean_m2),
        ),
        ("mean age (end)", format!("{:.0} s", s.cover.age_mean_s)),
        (
            "mean age (time avg) / bound",
            bounded(
                s.cover.age_mean_time_avg_s,
                s.cover.age_bound_s,
                s.cover.age_vs_bound,
            ),
        ),
        (
            "longest unseen / bound",
            bounded(
                s.cover.unseen_max_s,
                s.cover.revisit_gap_bound_s,
                s.cover.revisit_gap_vs_bound,
            ),
        ),
        (
            "revisit gap max / p95",
            format!(
                "{:.0} s / {:.0} s",
                s.cover.revisit_gap_max_s, s.cover.revisit_gap_p95_s
            ),
        ),
        (
            "turns per UAV ~90° / ~180°",
            format!(
                "{:.1} / {:.1}",
                mean(&s.turns.turns_90_per_uav),
                mean(&s.turns.turns_180_per_uav)
            ),
        ),
        ("min separation", opt(s.safety.min_separation_m, "m")),
        ("min clearance", opt(s.safety.min_clearance_m, "m")),
        (
            "collisions / incursions",
            format!("{} / {}", s.safety.collisions, s.safety.incursions),
        ),
        (
            "max turn-rate ratio",
            format!("{:.3}", s.safety.max_turn_rate_ratio),
        ),
        (
            "speed",
            format!(
                "{:.2} M UAV-steps/s ({:.2} s wall)",
                s.timing.uav_steps_per_s / 1e6,
                s.timing.wall_time_s
            ),
        ),
    ];
    for (k, v) in rows {
        say!("  {k:<28} {v}");
    }
    // A fleet with endurance (docs/MODEL.md §9d).
    if let Some(e) = &s.endurance {
        let fleet = [
            (
                "on station (share / least)",
                format!(
                    "{:.1} % with ≥ {} / {}",
                    100.0 * e.on_station_fraction,
                    e.on_station_target,
                    e.on_station_min
                ),
            ),
            (
                "fleet / analytic bound",
                format!(
                    "{} / {}",
                    e.fleet,
                    e.fleet_bound.map_or("—".into(), |b| format!("{b:.2}"))
                ),
            ),
            (
                "sorties / exhausted",
                format!("{} / {}", e.sorties, e.energy_exhausted),
            ),
            ("energy used", format!("{:.0} Wh", e.energy_used_wh)),
        ];
        for (k, v) in fleet {
            say!("  {k:<28} {v}");
        }
    }
}
