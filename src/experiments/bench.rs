//! `surveil bench`: the step's throughput against swarm size, with and
//! without coverage, on one thread and on several, as UAV-steps per second and
//! as a real-time factor (simulated seconds per wall second).
//!
//! N = 6 is the paper's default scenario; larger N are
//! [`stress::toml(N)`](surveil_core::scenario::stress::toml) scenarios, at the same
//! density of UAVs and obstacles at every size, so the cost per UAV-step
//! should not grow with N.

use super::table::Table;
use std::sync::Arc;
use std::time::Instant;
use surveil_core::scenario::{Scenario, ScenarioError, stress};
use surveil_core::sim::exec::Threads;
use surveil_core::sim::{SimOptions, Simulation};

/// One measured configuration.
#[derive(Debug, Clone)]
pub struct BenchRow {
    /// UAVs.
    pub uavs: usize,
    /// Coverage bookkeeping on.
    pub coverage: bool,
    /// Threads stepping the swarm.
    pub threads: usize,
    /// Steps timed.
    pub steps: u64,
    /// Wall time of those steps, s.
    pub wall_s: f64,
    /// Peak resident memory of the process while this size ran, bytes (Linux).
    pub peak_rss: Option<u64>,
    /// Simulated time per step, s.
    pub dt: f64,
}

impl BenchRow {
    /// UAV-steps per wall second.
    pub fn uav_steps_per_s(&self) -> f64 {
        (self.uavs as u64 * self.steps) as f64 / self.wall_s
    }
    /// Simulated seconds per wall second.
    pub fn realtime(&self) -> f64 {
        self.steps as f64 * self.dt / self.wall_s
    }
    /// Wall microseconds per UAV-step.
    pub fn us_per_uav_step(&self) -> f64 {
        1e6 / self.uav_steps_per_s()
    }
}

/// The scenario benchmarked at `n` UAVs ([`stress::bench_scenario`]).
pub fn scenario(n: usize) -> Result<Scenario, ScenarioError> {
    stress::bench_scenario(n)
}

/// Steps `sc` for at least `seconds` of wall time and `min_steps` steps,
/// after 5 untimed steps.
pub fn measure(
    sc: &Scenario,
    coverage: bool,
    threads: usize,
    seconds: f64,
    min_steps: u64,
) -> BenchRow {
    measure_on(
        sc,
        coverage,
        Arc::new(Threads::new(threads)),
        seconds,
        min_steps,
    )
}

/// [`measure`] on the executor `exec` (the core's threads, or a rayon
/// [`Pool`](super::pool::Pool)).
pub fn measure_on(
    sc: &Scenario,
    coverage: bool,
    exec: Arc<dyn surveil_core::sim::Executor>,
    seconds: f64,
    min_steps: u64,
) -> BenchRow {
    let mut sim = Simulation::with_options(sc, SimOptions { coverage });
    let threads = exec.threads();
    sim.set_executor(exec);
    for _ in 0..5 {
        sim.step();
    }
    let started = Instant::now();
    let mut steps = 0;
    while steps < min_steps || started.elapsed().as_secs_f64() < seconds {
        sim.step();
        steps += 1;
    }
    BenchRow {
        uavs: sc.uavs(),
        coverage,
        threads,
        steps,
        wall_s: started.elapsed().as_secs_f64(),
        peak_rss: None,
        dt: sc.dt(),
    }
}

/// Resets the process's peak-memory mark (Linux; elsewhere nothing).
pub fn reset_peak_rss() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

/// The process's peak resident memory since the last reset, bytes (Linux).
pub fn peak_rss() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// The rows as a Markdown table.
pub fn table(rows: &[BenchRow]) -> String {
    let mut t = Table::new(&[
        "UAVs>",
        "coverage",
        "threads>",
        "UAV-steps/s>",
        "µs per UAV-step>",
        "real time ×>",
        "peak memory>",
    ]);
    for r in rows {
        t.row([
            r.uavs.to_string(),
            if r.coverage { "on" } else { "off" }.to_string(),
            r.threads.to_string(),
            format!("{:.2} M", r.uav_steps_per_s() / 1e6),
            format!("{:.2}", r.us_per_uav_step()),
            format!("{:.1}", r.realtime()),
            r.peak_rss
                .map_or_else(|| "–".into(), |b| format!("{:.0} MB", b as f64 / 1e6)),
        ]);
    }
    t.markdown()
}

/// How well a paced run keeps its pace: one row of `surveil bench --pace`.
#[derive(Debug, Clone, Copy)]
pub struct PaceRow {
    /// The pace asked for, sim s per wall s.
    pub pace: f64,
    /// Simulated seconds run.
    pub sim_s: f64,
    /// Wall seconds they took.
    pub wall_s: f64,
    /// Frames handed to the sink.
    pub frames: usize,
    /// The wall time between frames the pace asks for, s.
    pub interval_s: f64,
    /// The largest wall time between two frames, s.
    pub max_gap_s: f64,
    /// The 99th percentile of the wall times between two frames, s.
    pub p99_gap_s: f64,
    /// Gaps between two frames longer than two frame intervals.
    pub long_gaps: usize,
    /// The largest gap of a thread sleeping 1 ms at a time beside the run, s:
    /// how long the machine itself stalled.
    pub machine_gap_s: f64,
}

impl PaceRow {
    /// Sim seconds per wall second reached.
    pub fn reached(&self) -> f64 {
        self.sim_s / self.wall_s
    }
}

/// A sink that keeps when each frame came, and nothing else.
#[derive(Default)]
struct Arrivals(Vec<Instant>);

impl surveil_core::driver::FrameSink for Arrivals {
    type Error = std::convert::Infallible;
    fn frame(&mut self, _: surveil_core::sim::Frame) -> Result<(), Self::Error> {
        self.0.push(Instant::now());
        Ok(())
    }
}

/// Runs `sc` at `pace` for `seconds` of wall time (its duration set to
/// `pace · seconds`), frames every `log_every` sim seconds handed to a sink
/// that notes when they come; measures the pace reached and the largest gap
/// between frames.
pub fn pace(
    sc: &Scenario,
    pace: f64,
    seconds: f64,
    log_every: f64,
    stop: &(dyn Fn() -> bool + Sync),
) -> PaceRow {
    use surveil_core::driver::{Cadence, Drive, Pace, drive};
    let sc = sc.with_duration(pace * seconds);
    let mut sim = Simulation::new(&sc);
    let mut how = Drive {
        cadence: Some(Cadence::new(sc.dt(), log_every, f64::INFINITY)),
        pace: Pace::Rate(pace),
        stop,
        control: None,
        progress: None,
        steer: None,
        clock: surveil_core::Clock::real(),
    };
    let mut sink = Arrivals::default();
    let started = Instant::now();
    // Beside the run, a thread that only sleeps 1 ms at a time: its largest
    // gap is what the machine itself stalls, with no simulation in the way.
    let done = std::sync::atomic::AtomicBool::new(false);
    let machine_gap_s = std::thread::scope(|s| {
        let sleeper = s.spawn(|| {
            let (mut last, mut worst) = (Instant::now(), 0.0f64);
            while !done.load(std::sync::atomic::Ordering::Relaxed) {
                std::thread::sleep(std::time::Duration::from_millis(1));
                let now = Instant::now();
                worst = worst.max((now - last).as_secs_f64());
                last = now;
            }
            worst
        });
        let Ok(_) = drive(&mut sim, &mut how, &mut sink);
        done.store(true, std::sync::atomic::Ordering::Relaxed);
        sleeper.join().unwrap_or(f64::NAN)
    });
    let wall_s = started.elapsed().as_secs_f64();
    let mut gaps: Vec<f64> = sink
        .0
        .windows(2)
        .map(|w| (w[1] - w[0]).as_secs_f64())
        .collect();
    gaps.sort_by(f64::total_cmp);
    let interval_s = log_every / pace;
    let at = |q: f64| {
        gaps.get(((gaps.len() as f64 - 1.0) * q).round() as usize)
            .copied()
            .unwrap_or(0.0)
    };
    PaceRow {
        pace,
        sim_s: sim.time(),
        wall_s,
        frames: sink.0.len(),
        interval_s,
        max_gap_s: at(1.0),
        p99_gap_s: at(0.99),
        long_gaps: gaps.iter().filter(|&&g| g > 2.0 * interval_s).count(),
        machine_gap_s,
    }
}

/// The pace rows as a Markdown table.
pub fn pace_table(rows: &[PaceRow]) -> String {
    let mut t = Table::new(&[
        "pace>",
        "sim s>",
        "wall s>",
        "reached>",
        "error>",
        "frames>",
        "frame interval>",
        "largest gap>",
        "gap / interval>",
        "99th pct gap / interval>",
        "gaps over 2 intervals>",
        "a 1 ms sleeper's largest gap>",
    ]);
    for r in rows {
        t.row([
            format!("{}×", r.pace),
            format!("{:.0}", r.sim_s),
            format!("{:.2}", r.wall_s),
            format!("{:.2}×", r.reached()),
            format!("{:+.2} %", 100.0 * (r.reached() / r.pace - 1.0)),
            r.frames.to_string(),
            format!("{:.3} s", r.interval_s),
            format!("{:.3} s", r.max_gap_s),
            format!("{:.2}", r.max_gap_s / r.interval_s),
            format!("{:.2}", r.p99_gap_s / r.interval_s),
            r.long_gaps.to_string(),
            format!("{:.3} s", r.machine_gap_s),
        ]);
    }
    t.markdown()
}
