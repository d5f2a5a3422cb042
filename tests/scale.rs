//! Large swarms: the threaded step gives the same bits as the serial one, and
//! the neighbour-grid paths agree with the all-pairs ones where they overlap.

mod common;

use std::sync::Arc;
use surveil::driver::threads::Threads;
use surveil::scenario::stress;
use surveil::sim::{SimOptions, Simulation};
use surveil::{Scenario, ScenarioFile};

fn stress_scenario(n: usize, edit: impl FnOnce(&mut ScenarioFile)) -> Scenario {
    let mut f = ScenarioFile::from_toml(&stress::toml(n), "stress").unwrap();
    edit(&mut f);
    Scenario::from_file(&f, "stress").unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn parallel_and_serial_steps_are_identical_after_1000_steps() {
    let sc = stress_scenario(400, |_| {});
    let mut serial = Simulation::with_options(&sc, SimOptions { coverage: true });
    let mut threaded = Simulation::with_options(&sc, SimOptions { coverage: true });
    threaded.set_executor(Arc::new(Threads::new(3)));
    for _ in 0..1000 {
        serial.step();
        threaded.step();
    }
    assert_eq!(serial.states(), threaded.states());
    let (a, b) = (serial.summary(0.0), threaded.summary(0.0));
    assert_eq!(a.to_json(), b.to_json());
    assert_eq!(serial.events().len(), threaded.events().len());
    // The swarm really moved and interacted, so the comparison meant something.
    assert!(a.coverage_final > 0.1);
    assert!(a.min_separation_m.unwrap() < 150.0);
}

#[test]
fn a_large_swarm_keeps_its_safety_record_through_the_grid() {
    // 400 UAVs in 2 km: the safety monitor's grid path. Collisions and
    // separation agree with a brute-force check of the final positions.
    let sc = stress_scenario(400, |f| f.duration_s = 60.0);
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    let pos: Vec<_> = sim.states().iter().map(|s| s.pos()).collect();
    let mut brute = f64::INFINITY;
    for a in 0..pos.len() {
        for b in a + 1..pos.len() {
            brute = brute.min(pos[a].distance(pos[b]));
        }
    }
    let now = sim.samples().last().unwrap().min_separation_m;
    assert!((now - brute).abs() < 1e-9, "{now} vs {brute}");
    let s = sim.summary(0.0);
    assert!(s.min_separation_m.unwrap() <= now);
}

#[test]
fn formation_range_changes_only_large_swarms() {
    // Up to 64 UAVs the range is not used: all pairs, as MODEL.md writes it.
    let run = |n: u32, range: f64| {
        let mut f = surveil::scenario::builtin::default_file();
        f.swarm.uavs = Some(n);
        f.swarm.spacing_m = Some(25.0);
        f.duration_s = 120.0;
        f.fields.formation_range_m = Some(range);
        let sc = Scenario::from_file(&f, "t").unwrap();
        let mut sim = Simulation::new(&sc);
        sim.run_to_end();
        sim.states().to_vec()
    };
    assert_eq!(run(6, 500.0), run(6, 5000.0));
    assert_ne!(run(70, 500.0), run(70, 5000.0));
}

/// `surveil run --threads`: the same metrics on one thread and on two.
#[test]
fn run_threads_flag_does_not_change_the_metrics() {
    let dir = common::tmp("scale-threads");
    let metrics = |threads: &str| {
        let file = format!("m{threads}.json");
        let args = "run stress-10k --uavs 1000 --duration 10 --no-viz -q --metrics";
        let mut args: Vec<&str> = args.split(' ').collect();
        args.extend([&file, "--threads", threads]);
        common::surveil(&dir, &args);
        let mut v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join(&file)).unwrap()).unwrap();
        let m = v.as_object_mut().unwrap();
        m.remove("wall_time_s");
        m.remove("uav_steps_per_s");
        v
    };
    let one = metrics("1");
    assert_eq!(one["uavs"], 1000);
    assert_eq!(one, metrics("2"));
}

/// `surveil bench` prints a row per size, coverage setting and thread count.
#[test]
fn bench_prints_its_table_and_rejects_bad_sizes() {
    let args = "bench --sizes 6,100 --threads 1,2 --seconds 0.01 -q";
    let out = common::surveil(&std::env::temp_dir(), &args.split(' ').collect::<Vec<_>>());
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(
        table.contains("| UAVs | coverage | threads | UAV-steps/s |"),
        "{table}"
    );
    let rows = table
        .lines()
        .filter(|l| l.starts_with("| 6 ") || l.starts_with("| 100 "))
        .count();
    assert_eq!(rows, 2 * 2 * 2, "{table}");
    assert!(table.contains("| 100 | off | 2 |"), "{table}");
    let bad = std::process::Command::new(common::bin())
        .args(["bench", "--sizes", "0"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--sizes"));
}
