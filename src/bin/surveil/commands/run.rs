//! The commands: resolve the scenario, run, write the outputs, print the summary.

use crate::cli::{Overrides, RunArgs, SweepArgs, Switch};
use crate::output::{check_writable, write_atomic};
use anyhow::{Context, Result, bail};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use surveil::metrics::{Summary, TimeSample};
use surveil::run::{RunOptions, Sinks};
use surveil::scenario::builtin;
use surveil::viz::VizOptions;
use surveil::{Scenario, ScenarioFile};

/// Exit code when the reader of standard output has gone away (128 + SIGPIPE).
pub const EXIT_BROKEN_PIPE: i32 = 141;

/// Writes one line to standard output. When the reader has gone away
/// (`surveil sweep | head`), leaves quietly instead of panicking as `println!`
/// would. (SIGPIPE stays ignored, as Rust sets it, so that a viewer's closed
/// socket is an error to handle, not a signal that kills the run.)
pub fn say_line(args: std::fmt::Arguments) {
    use std::io::Write;
    if let Err(e) = writeln!(std::io::stdout().lock(), "{args}")
        && e.kind() == std::io::ErrorKind::BrokenPipe
    {
        std::process::exit(EXIT_BROKEN_PIPE);
    }
}

/// `println!` through [`say_line`].
macro_rules! say {
    ($($t:tt)*) => {
        say_line(format_args!($($t)*))
    };
}

/// Exit code of a run stopped by Ctrl-C (SIGINT).
pub const EXIT_INTERRUPTED: i32 = 130;
/// Exit code of a run stopped by SIGTERM.
pub const EXIT_TERMINATED: i32 = 143;

/// The stop flags of the two signals.
pub struct Stop<'a> {
    /// Set by SIGINT.
    pub int: &'a AtomicBool,
    /// Set by SIGTERM.
    pub term: &'a AtomicBool,
}

impl Stop<'_> {
    /// Whether either signal arrived.
    pub fn any(&self) -> bool {
        self.int.load(Ordering::SeqCst) || self.term.load(Ordering::SeqCst)
    }
    /// The exit code for the signal that arrived.
    pub fn code(&self) -> i32 {
        if self.term.load(Ordering::SeqCst) {
            EXIT_TERMINATED
        } else {
            EXIT_INTERRUPTED
        }
    }
}

/// Reads a scenario file or a built-in scenario's file form.
/// (Its file form, its name and its text, for the line numbers of errors.)
fn load_text(name: &str) -> Result<(ScenarioFile, String, String)> {
    let path = Path::new(name);
    if path.is_file() {
        let bytes = std::fs::read(path).with_context(|| format!("cannot read {name}"))?;
        let text = String::from_utf8(bytes).map_err(|_| {
            anyhow::anyhow!("{name}: not a text file (not UTF-8): a scenario is TOML text")
        })?;
        return Ok((
            ScenarioFile::from_toml(&text, name)?,
            name.to_string(),
            text,
        ));
    }
    if let Some(text) = builtin::text(name) {
        return Ok((builtin::file(name)?, name.to_string(), text.to_string()));
    }
    if name.ends_with(".toml") || name.contains('/') {
        bail!("{name}: no such file");
    }
    bail!(
        "no scenario file or built-in scenario named `{name}` (built-in: {})",
        builtin::names()
    )
}

/// Applies the command-line overrides to a scenario file.
pub fn apply(file: &mut ScenarioFile, o: &Overrides) {
    if let Some(s) = &o.scheme {
        file.scheme = s.clone();
    }
    if let Some(n) = o.uavs {
        file.swarm.uavs = n;
    }
    if let Some(rc) = o.rc {
        file.sensing.rc_m = rc;
    }
    if let Some(v) = o.speed {
        file.swarm.speed_mps = v;
    }
    if let Some(d) = o.duration {
        file.duration_s = d;
    }
    if let Some(s) = o.seed {
        file.seed = s;
    }
}

/// Loads, overrides and validates.
pub fn load_scenario(name: Option<&str>, o: &Overrides) -> Result<Scenario> {
    let (mut file, source, text) = load_text(name.unwrap_or(builtin::DEFAULT))?;
    apply(&mut file, o);
    Ok(Scenario::from_file(&file, &source).map_err(|e| e.with_line_from(&text))?)
}

pub fn positive(flag: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        bail!("{flag} must be a positive number of seconds, got {v}")
    }
}

/// The recording a command writes or streams, from its sink flags.
pub struct Recording {
    /// The stream (none with `--no-viz`).
    pub stream: Option<rerun::RecordingStream>,
    sinks: Sinks,
    defaulted: bool,
}

impl Recording {
    /// Opens the sinks `args` ask for, or `default_file` when none is given
    /// (not with `--no-viz`), after checking that it and every path of
    /// `outputs` can be written.
    pub fn open(
        args: &crate::cli::SinkArgs,
        app: &'static str,
        default_file: &str,
        outputs: &[&Option<PathBuf>],
    ) -> Result<Self> {
        let mut sinks = Sinks {
            save: args.save.clone(),
            spawn: args.spawn,
            connect: args.connect.clone(),
        };
        let defaulted = !args.no_viz && !sinks.any();
        if defaulted {
            sinks.save = Some(PathBuf::from(default_file));
        }
        for path in outputs.iter().copied().chain([&sinks.save]).flatten() {
            check_writable(path)?;
        }
        let stream = if args.no_viz {
            None
        } else {
            Some(surveil::run::open_stream(app, &sinks)?)
        };
        Ok(Self {
            stream,
            sinks,
            defaulted,
        })
    }

    /// Says where the recording was written, if it was.
    pub fn report(&self) {
        if let Some(path) = &self.sinks.save {
            eprintln!(
                "recording written to {}{}; open it with `rerun {}` (pip install rerun-sdk==0.36.3)",
                path.display(),
                if self.defaulted {
                    " (the default; --save FILE.rrd to choose, --no-viz for none)"
                } else {
                    ""
                },
                path.display()
            );
        }
    }
}

/// `surveil run`.
pub fn run(args: &RunArgs, stop: &Stop) -> Result<i32> {
    let sc = load_scenario(args.scenario.as_deref(), &args.overrides)?;
    let viz = VizOptions {
        log_every: match args.log_every {
            Some(v) => positive("--log-every", v)?,
            None => surveil::viz::default_log_every(sc.uavs),
        },
        heatmap_every: positive("--heatmap-every", args.heatmap_every)?,
        trail_window: positive("--trail-window", args.trail_window)?,
        forces: args.forces == Switch::On,
        focus: args.focus,
    };
    if let Some(k) = args.focus
        && k >= sc.uavs
    {
        bail!("--focus {k}: the scenario has UAVs 0 to {}", sc.uavs - 1);
    }
    let recording = Recording::open(
        &args.sinks,
        "surveil",
        "surveil.rrd",
        &[&args.metrics, &args.timeseries],
    )?;
    let rec = recording.stream.clone();
    let opts = RunOptions {
        viz,
        progress: !args.quiet,
        threads: args.threads,
    };
    let out = surveil::run::run(&sc, rec, &opts, &|| stop.any())?;
    if let Some(path) = &args.metrics {
        write_atomic(path, &(out.summary.to_json() + "\n"))?;
    }
    if let Some(path) = &args.timeseries {
        write_atomic(path, &csv(&out.samples))?;
    }
    if !args.quiet {
        print_summary(&out.summary);
    }
    recording.report();
    if out.summary.interrupted {
        eprintln!(
            "interrupted at t = {:.1} s; the outputs hold the run so far",
            out.summary.duration_s
        );
        return Ok(stop.code());
    }
    Ok(0)
}

/// The time series as CSV text.
pub fn csv(samples: &[TimeSample]) -> String {
    let mut s = String::from(TimeSample::CSV_HEADER);
    s.push('\n');
    for row in samples {
        s.push_str(&row.csv_row());
        s.push('\n');
    }
    s
}

fn opt(v: Option<f64>, unit: &str) -> String {
    v.map_or("—".into(), |v| format!("{v:.1} {unit}"))
}

/// The short summary table on stdout.
pub fn print_summary(s: &Summary) {
    let sum = |v: &[u32]| v.iter().sum::<u32>() as f64 / v.len().max(1) as f64;
    say!(
        "{} · {} · {} UAVs · {:.0} s · seed {}",
        s.scenario,
        s.scheme,
        s.uavs,
        s.duration_s,
        s.seed
    );
    let rows = [
        ("coverage", format!("{:.1} %", 100.0 * s.coverage_final)),
        ("time to 90 %", opt(s.time_to_90_s, "s")),
        (
            "sensed area (mean)",
            format!("{:.0} m²", s.sensed_area_mean_m2),
        ),
        ("mean age (end)", format!("{:.0} s", s.age_mean_s)),
        (
            "revisit gap max / p95",
            format!(
                "{:.0} s / {:.0} s",
                s.revisit_gap_max_s, s.revisit_gap_p95_s
            ),
        ),
        (
            "turns per UAV ~90° / ~180°",
            format!(
                "{:.1} / {:.1}",
                sum(&s.turns_90_per_uav),
                sum(&s.turns_180_per_uav)
            ),
        ),
        ("min separation", opt(s.min_separation_m, "m")),
        ("min clearance", opt(s.min_clearance_m, "m")),
        (
            "collisions / incursions",
            format!("{} / {}", s.collisions, s.incursions),
        ),
        (
            "max turn-rate ratio",
            format!("{:.3}", s.max_turn_rate_ratio),
        ),
        (
            "speed",
            format!(
                "{:.2} M UAV-steps/s ({:.2} s wall)",
                s.uav_steps_per_s / 1e6,
                s.wall_time_s
            ),
        ),
    ];
    for (k, v) in rows {
        say!("  {k:<28} {v}");
    }
}

fn plural(n: usize, what: &str) -> String {
    if n == 1 {
        format!("1 {what}")
    } else {
        format!("{n} {what}s")
    }
}

/// `surveil scenarios`.
pub fn scenarios(dump: Option<&str>) -> Result<i32> {
    match dump {
        Some(name) => {
            let text = builtin::text(name).ok_or_else(|| {
                anyhow::anyhow!(
                    "no built-in scenario named `{name}` (built-in: {})",
                    builtin::names()
                )
            })?;
            say!("{}", text.trim_end());
        }
        None => {
            for (name, _) in builtin::BUILTIN {
                let sc = builtin::scenario(name)?;
                say!(
                    "{name:<24} {}, {}, {}: {}",
                    plural(sc.uavs, "UAV"),
                    plural(sc.world.obstacles.len(), "obstacle"),
                    sc.scheme,
                    sc.description
                );
            }
        }
    }
    Ok(0)
}

/// `surveil validate`.
pub fn validate(files: &[String]) -> Result<i32> {
    let mut bad = 0;
    for f in files {
        match load_scenario(Some(f), &Overrides::default()) {
            Ok(sc) => say!(
                "{f}: ok ({}, {} UAVs, {} obstacles)",
                sc.name,
                sc.uavs,
                sc.world.obstacles.len()
            ),
            Err(e) => {
                bad += 1;
                eprintln!("{e:#}");
            }
        }
    }
    Ok(if bad > 0 { 1 } else { 0 })
}

fn parse_seeds(s: &str) -> Result<Vec<u64>> {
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

/// `surveil sweep`.
pub fn sweep(args: &SweepArgs, stop: &Stop) -> Result<i32> {
    use surveil::experiments::sweep::{self, Grid, Shard};
    let mut grid = match &args.grid {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("cannot read {}", path.display()))?;
            toml::from_str::<Grid>(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?
        }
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
    let all = grid.expand(|name| load_text(name).map(|(f, _, _)| f), builtin::DEFAULT)?;
    let shard = args.shard.unwrap_or(Shard::ALL);
    let mine: Vec<_> = all.into_iter().filter(|r| shard.holds(r.index)).collect();
    let runs = sweep::validate(&mine)?;
    if let Some(path) = &args.out {
        check_writable(path)?;
    }
    let threads = args
        .threads
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    if threads == 0 {
        bail!("--threads must be at least 1");
    }
    let pb = indicatif::ProgressBar::new(runs.len() as u64);
    if args.quiet {
        pb.set_draw_target(indicatif::ProgressDrawTarget::hidden());
    } else {
        pb.set_style(
            indicatif::ProgressStyle::with_template("sweep [{bar:30}] {pos}/{len} runs, eta {eta}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
    }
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
