//! The cost of logging: the default run (6 UAVs, 4800 s, a frame every 2 s)
//! with its recording written to a file sink, against logging the very same
//! frames, captured beforehand, with no simulation at all. Prints both, the
//! ratio (the target is ≤ 1.5×) and the recording's size.
//!
//! Run: `cargo bench --bench logging`.

use std::time::Instant;
use surveil::run::{RunOptions, Sinks, open_stream, run};
use surveil::scenario::builtin;
use surveil::sim::{Frame, Simulation};
use surveil::viz::{Logger, VizOptions, layout};

fn main() {
    let sc = builtin::scenario(builtin::DEFAULT).expect("the default scenario validates");
    let viz = VizOptions::default();
    let dir = std::env::temp_dir().join(format!("surveil-bench-logging-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");

    // The frames the run would send, captured once (the same cadence as `run`).
    let frame_steps = (viz.log_every / sc.dt).round() as u64;
    let grid_frames = (viz.heatmap_every / viz.log_every).round() as u64;
    let mut sim = Simulation::new(&sc);
    let mut frames: Vec<Frame> = vec![sim.frame(true)];
    while !sim.finished() {
        sim.step();
        if sim.step_count().is_multiple_of(frame_steps) || sim.finished() {
            let grid = sim.finished() || (frames.len() as u64).is_multiple_of(grid_frames);
            frames.push(sim.frame(grid));
        }
    }

    let mut best_log = f64::INFINITY;
    let mut best_run = f64::INFINITY;
    let mut size = 0;
    for round in 0..3 {
        let path = dir.join(format!("log-only-{round}.rrd"));
        let t = Instant::now();
        let rec = open_stream(
            "surveil",
            &Sinks {
                save: Some(path.clone()),
                ..Sinks::default()
            },
        )
        .expect("sink");
        layout::send_run_blueprint(&rec, &sc, None).expect("blueprint");
        let mut logger = Logger::new(rec.clone(), "", &sc, viz).expect("logger");
        for f in &frames {
            logger.log_frame(f).expect("log");
        }
        logger
            .finish(frames.last().expect("frames"))
            .expect("finish");
        rec.flush_blocking().ok();
        rec.finalize_deferred_sinks();
        best_log = best_log.min(t.elapsed().as_secs_f64());

        let path = dir.join(format!("run-{round}.rrd"));
        let t = Instant::now();
        let rec = open_stream(
            "surveil",
            &Sinks {
                save: Some(path.clone()),
                ..Sinks::default()
            },
        )
        .expect("sink");
        let opts = RunOptions {
            viz,
            progress: false,
            threads: 1,
        };
        run(&sc, Some(rec), &opts, &|| false).expect("run");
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
