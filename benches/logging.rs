//! The cost of logging: the default run (6 UAVs, 4800 s, a frame every 2 s)
//! with its recording written to a file sink, against logging the very same
//! frames, captured beforehand through the same driver and cadence, with no
//! simulation at all. Prints both, the ratio (the target is ≤ 1.5×) and the
//! recording's size.
//!
//! Run: `cargo bench --bench logging`.

use std::time::Instant;
use surveil::session::{RunOptions, run};
use surveil::viz::stream::{self, Sinks};
use surveil::viz::{Logger, VizOptions, layout};
use surveil_core::driver::{Cadence, Drive, FrameSink, Frames, drive};
use surveil_core::scenario::builtin;
use surveil_core::sim::Simulation;

fn main() {
    let sc = builtin::scenario(builtin::DEFAULT).expect("the default scenario validates");
    let viz = VizOptions::default();
    let dir = std::env::temp_dir().join(format!("surveil-bench-logging-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let sinks = |path: std::path::PathBuf| Sinks {
        save: Some(path),
        ..Sinks::default()
    };

    // The frames the run sends, captured once by the driver `run` uses.
    let mut sim = Simulation::new(&sc);
    let mut how = Drive::headless(&|| false);
    how.cadence = Some(Cadence::new(sc.dt(), viz.log_every, viz.heatmap_every));
    let mut captured = Frames::default();
    let Ok(_) = drive(&mut sim, &mut how, &mut captured);
    let frames = captured.frames;

    let mut best_log = f64::INFINITY;
    let mut best_run = f64::INFINITY;
    let mut size = 0;
    for round in 0..3 {
        let path = dir.join(format!("log-only-{round}.rrd"));
        let t = Instant::now();
        let rec = stream::open("surveil", &sinks(path)).expect("sink").rec;
        layout::send_run_blueprint(&rec, &sc, &viz).expect("blueprint");
        let mut logger = Logger::new(rec.clone(), "", &sc, viz).expect("logger");
        let (last, rest) = frames.split_last().expect("frames");
        for f in rest {
            logger.frame(f.clone()).expect("log");
        }
        logger.last(last.clone()).expect("finish");
        stream::finish(&rec);
        best_log = best_log.min(t.elapsed().as_secs_f64());

        let path = dir.join(format!("run-{round}.rrd"));
        let t = Instant::now();
        let rec = stream::open("surveil", &sinks(path.clone()))
            .expect("sink")
            .rec;
        let opts = RunOptions {
            viz,
            ..RunOptions::default()
        };
        run(&sc, Some(rec), &opts, &|| false, &|_| {}).expect("run");
        best_run = best_run.min(t.elapsed().as_secs_f64());
        size = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    }
    println!("frames logged                    {}", frames.len());
    println!("logging the frames only          {best_log:.3} s");
    println!("simulating and logging (run)     {best_run:.3} s");
    println!(
        "ratio                            {:.2}x (target <= 1.5x)",
        best_run / best_log
    );
    println!(
        "recording size                   {:.1} MB (target <= 40 MB)",
        size as f64 / 1e6
    );
    std::fs::remove_dir_all(&dir).ok();
}
