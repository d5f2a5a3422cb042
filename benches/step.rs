//! `Simulation::step` throughput for N = 6, 100, 1000, 10000 UAVs (the
//! scenarios of `surveil bench`: the paper's default for 6, generated stress
//! layouts at one density for the rest), with and without coverage
//! bookkeeping, on one thread; the paper run (6 UAVs, 4800 s) whole; and the
//! speed targets' swarms: stress-10k with 1000 UAVs on one thread, stress-10k
//! on all cores. `surveil bench` also measures all threads, and
//! `surveil bench --targets` the paper run as a whole process.
//!
//! Run: `cargo bench --bench step`.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use surveil::Scenario;
use surveil_core::scenario::stress;
use surveil_core::sim::{SimOptions, Simulation};

fn scenario(uavs: usize) -> Scenario {
    stress::bench_scenario(uavs).unwrap_or_else(|e| panic!("{e}"))
}

fn step(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    for n in [6usize, 100, 1000, 10_000] {
        let sc = scenario(n);
        for coverage in [true, false] {
            let mut sim = Simulation::with_options(&sc, SimOptions { coverage });
            // A few steps past the start.
            for _ in 0..5 {
                sim.step();
            }
            g.throughput(Throughput::Elements(n as u64));
            g.sample_size(if n >= 10_000 { 10 } else { 50 });
            let id = BenchmarkId::new(if coverage { "coverage" } else { "no-coverage" }, n);
            g.bench_function(id, |b| b.iter(|| sim.step()));
        }
    }
    g.finish();
}

fn paper_run(c: &mut Criterion) {
    let sc = scenario(6);
    let mut g = c.benchmark_group("paper-run");
    g.sample_size(10);
    g.throughput(Throughput::Elements(6 * sc.steps()));
    g.bench_function("6-uavs-4800s", |b| {
        b.iter(|| {
            let mut sim = Simulation::new(&sc);
            sim.run_to_end();
            sim.summary()
        })
    });
    g.finish();
}

fn stress(uavs: u32) -> Scenario {
    let text = surveil_core::scenario::builtin::text("stress-10k").expect("built in");
    let mut file = surveil::ScenarioFile::from_toml(text, "stress-10k").expect("parses");
    file.swarm.uavs = Some(uavs);
    Scenario::from_file(&file, "stress-10k").unwrap_or_else(|e| panic!("{e}"))
}

fn targets(c: &mut Criterion) {
    use std::sync::Arc;
    use surveil_core::sim::exec::{Threads, available};
    let mut g = c.benchmark_group("targets");
    g.sample_size(10);
    for (uavs, threads) in [(1000, 1), (10_000, available())] {
        let sc = stress(uavs);
        let mut sim = Simulation::new(&sc);
        sim.set_executor(Arc::new(Threads::new(threads)));
        for _ in 0..5 {
            sim.step();
        }
        g.throughput(Throughput::Elements(u64::from(uavs)));
        let id = BenchmarkId::new(format!("stress-10k-{threads}-threads"), uavs);
        g.bench_function(id, |b| b.iter(|| sim.step()));
    }
    g.finish();
}

criterion_group!(benches, step, paper_run, targets);
criterion_main!(benches);
