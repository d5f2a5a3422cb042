//! `surveil bench`: the step's throughput against swarm size, with and
//! without coverage, on one thread and on several, as UAV-steps per second and
//! as a real-time factor (simulated seconds per wall second).
//!
//! N = 6 is the paper's default scenario; larger N are
//! [`stress::toml(N)`](crate::scenario::stress::toml) scenarios, at the same
//! density of UAVs and obstacles at every size, so the cost per UAV-step
//! should not grow with N.

use crate::driver::threads::Threads;
use crate::scenario::{Scenario, ScenarioError, stress};
use crate::sim::{Executor, SimOptions, Simulation};
use std::sync::Arc;
use std::time::Instant;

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
    let mut sim = Simulation::with_options(sc, SimOptions { coverage });
    let exec = Arc::new(Threads::new(threads));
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
        dt: sc.dt,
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
    let mut s = String::from(
        "| UAVs | coverage | threads | UAV-steps/s | µs per UAV-step | real time × | peak memory |\n\
         |---:|:---:|---:|---:|---:|---:|---:|\n",
    );
    for r in rows {
        s += &format!(
            "| {} | {} | {} | {:.2} M | {:.2} | {:.1} | {} |\n",
            r.uavs,
            if r.coverage { "on" } else { "off" },
            r.threads,
            r.uav_steps_per_s() / 1e6,
            r.us_per_uav_step(),
            r.realtime(),
            r.peak_rss
                .map_or_else(|| "–".into(), |b| format!("{:.0} MB", b as f64 / 1e6)),
        );
    }
    s
}
