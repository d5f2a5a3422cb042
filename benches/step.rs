//! `Simulation::step` throughput for N = 6, 100, 1000 UAVs, with and without
//! coverage bookkeeping, and the paper run (6 UAVs, 4800 s, Rc 70 m) whole.
//!
//! Run: `cargo bench --bench step`.

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use surveil::sim::{SimOptions, Simulation};
use surveil::{Scenario, scenario::builtin};

fn scenario(uavs: u32) -> Scenario {
    let mut f = builtin::default_file();
    f.swarm.uavs = uavs;
    if uavs > 6 {
        // A larger swarm does not fit in a line along one 2 km side: widen the ROI
        // and pack the line tighter, obstacles as in the paper layout.
        let side = (uavs as f64 * 40.0).max(2000.0);
        f.roi.width_m = side;
        f.roi.height_m = side;
        f.swarm.spacing_m = Some(30.0);
    }
    Scenario::from_file(&f, "bench").unwrap_or_else(|e| panic!("{e}"))
}

fn step(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    for n in [6u32, 100, 1000] {
        let sc = scenario(n);
        for coverage in [true, false] {
            let mut sim = Simulation::with_options(&sc, SimOptions { coverage });
            // Warm up past the start so the swarm is spread out.
            for _ in 0..200 {
                sim.step();
            }
            g.throughput(Throughput::Elements(u64::from(n)));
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
            sim.summary(0.0)
        })
    });
    g.finish();
}

criterion_group!(benches, step, paper_run);
criterion_main!(benches);
