//! Every input ends: files and flags that would make a run spin, allocate
//! without bound or never finish are rejected at once with one line naming
//! the key or flag, the value and the bound; the rest give a normal run. The
//! harness kills a case still running after five minutes (a hang guard, so a
//! spinning input fails the test instead of stalling it; no speed is asserted).

use crate::common;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// What a case must give.
enum Expect {
    /// Exit 1 with a message holding every fragment.
    Rejected(&'static [&'static str]),
    /// Exit 0 (a normal, short run), standard error holding every fragment.
    Runs(&'static [&'static str]),
}
use Expect::*;

/// How long a case may run before it counts as one that never ends.
const HANG_GUARD: Duration = Duration::from_secs(300);

/// (what, arguments, the scenario file `f.toml` if any, what must happen)
const CASES: &[(&str, &str, Option<&str>, Expect)] = &[
    (
        "a schedule interval far below the step",
        "run f.toml --no-viz -q",
        Some("name = \"t\"\nscheme = \"quarter\"\n[schedule]\nquarter_s = 1e-6\n"),
        Rejected(&[
            "`schedule.quarter_s`",
            "shorter than the time step dt_s = 0.1 s",
        ]),
    ),
    (
        "a speed so high the default intervals are below the step",
        "run f.toml --no-viz -q",
        Some(
            "name = \"t\"\nscheme = \"to-and-fro\"\n[roi]\nwidth_m = 10.0\nheight_m = 2000.0\n\
             [swarm]\nspeed_mps = 100.0\n[sensing]\nobstacle_range_turn_radii = 0.0\n\
             [fields]\nsafe_radius_turn_radii = 0.0\n[schedule]\nto_and_fro_crossings = 0.5\n",
        ),
        Rejected(&["`schedule.to_and_fro_s`", "defaults to 0.5 · W / v_c"]),
    ),
    (
        "a cruise speed of 10⁹ m/s",
        "run f.toml --no-viz -q",
        Some("name = \"t\"\n[swarm]\nspeed_mps = 1e9\n"),
        Rejected(&["f.toml:3: `swarm.speed_mps`", "from 1 to 100"]),
    ),
    (
        "--speed 0.001",
        "run --speed 0.001 --no-viz -q",
        None,
        Rejected(&["--speed 0.001: `swarm.speed_mps`", "from 1 to 100"]),
    ),
    (
        "a time step of a picosecond",
        "run f.toml --no-viz -q",
        Some("name = \"t\"\ndt_s = 1e-12\n"),
        Rejected(&["`dt_s`", "at least 0.001 s"]),
    ),
    (
        "a duration of 10¹⁵ s",
        "run --duration 1e15 --no-viz -q",
        None,
        Rejected(&[
            "--duration 1000000000000000",
            "more than the limit of 4000000000",
        ]),
    ),
    (
        "a duration that is no whole number of steps",
        "run --duration 60.05 --no-viz -q",
        None,
        Rejected(&[
            "--duration 60.05: `duration_s`",
            "not a whole number of time steps",
            "use 60 or 60.1",
        ]),
    ),
    (
        "samples every nanosecond",
        "run f.toml --no-viz -q",
        Some("name = \"t\"\n[metrics]\nsample_every_s = 1e-9\n"),
        Rejected(&["`metrics.sample_every_s`", "shorter than one time step"]),
    ),
    (
        "a near miss wider than the safety circle",
        "run f.toml --no-viz -q",
        Some("name = \"t\"\n[fields]\nsafe_radius_turn_radii = 0.0\n[events]\nnear_miss_m = 1e9\n"),
        Rejected(&["`events.near_miss_m`", "more than R_safe = 150 m"]),
    ),
    (
        "a safety radius of 10,000 km",
        "run f.toml --no-viz -q",
        Some("name = \"t\"\n[fields]\nsafe_radius_m = 1e7\n"),
        Rejected(&["`fields.safe_radius_m`", "more than 10000 m"]),
    ),
    (
        "a formation range of 10⁹ m",
        "run f.toml --no-viz -q",
        Some("name = \"t\"\n[fields]\nformation_range_m = 1e9\n"),
        Rejected(&["`fields.formation_range_m`", "more than 10000 m"]),
    ),
    (
        "a negative formation refresh distance",
        "run f.toml --no-viz -q",
        Some("name = \"t\"\n[fields]\nformation_refresh_m = -1.0\n"),
        Rejected(&["`fields.formation_refresh_m`"]),
    ),
    (
        "a formation refresh distance beyond any reach",
        "run f.toml --no-viz -q",
        Some("name = \"t\"\n[fields]\nformation_refresh_m = 1e300\n"),
        Rejected(&["`fields.formation_refresh_m`", "more than 10000 m"]),
    ),
    (
        "a grid start under an obstacle covering the ROI",
        "run f.toml --no-viz -q",
        Some(
            "name = \"t\"\n[swarm]\nuavs = 500\nstart = \"grid\"\n[[obstacles]]\nvertices = [[-10.0, -10.0], [2010.0, -10.0], [2010.0, 2010.0], [-10.0, 2010.0]]\n",
        ),
        Rejected(&["`swarm.uavs`", "leave no room for 500 UAVs"]),
    ),
    (
        "cell-based cells smaller than a coverage cell",
        "run f.toml --no-viz -q",
        Some("name = \"t\"\nscheme = \"cell-based\"\n[cells]\nsize_m = 1e-3\n"),
        Rejected(&["`cells.size_m`", "smaller than a coverage cell"]),
    ),
    (
        "an obstacle of 5,000 vertices",
        "run f.toml --no-viz -q",
        None, // written by the test: see `big_polygon`
        Rejected(&["`obstacles[0].vertices`", "more than the limit of 1000"]),
    ),
    (
        "--uavs with explicit starts",
        "run debug-head-on --uavs 6 --no-viz -q",
        None,
        Rejected(&["--uavs 6: debug-head-on lists 2 explicit starts"]),
    ),
    (
        "bench sizes beyond the limit, before any layout is built",
        "bench --sizes 6,5000000 -q --seconds 0.01",
        None,
        Rejected(&["--sizes: 5000000 is not a swarm size: from 1 to 100000"]),
    ),
    (
        "bench for a billion seconds a row",
        "bench --sizes 6 --seconds 1e9 -q",
        None,
        Rejected(&["--seconds must be from more than 0 to 3600"]),
    ),
    (
        "a sweep of 2⁶⁴ seeds",
        "sweep --seeds 0..18446744073709551615 -q",
        None,
        Rejected(&["--seeds 0..18446744073709551615: more than 1000000 seeds"]),
    ),
    (
        "a sweep of a billion runs",
        "sweep --uavs 1,2,3,4,5,6,7,8,9,10 --speeds 5,6,7,8,9,10,11,12,13,14 --seeds 1..100000 --dry-run",
        None,
        Rejected(&["the grid holds 10000000 runs, more than the limit of 1000000"]),
    ),
    (
        "a million threads for a sweep",
        "sweep --threads 1000000 --seeds 1..2 --duration 20 -q --out o.jsonl",
        None,
        Runs(&["note: --threads 1000000 is more than 256: using 256"]),
    ),
    (
        "a million threads for a run",
        "run stress-10k --uavs 200 --duration 1 --threads 1000000 --no-viz -q",
        None,
        Runs(&["note: --threads 1000000 is more than 256: using 256"]),
    ),
    (
        "a stuck window of 10¹² s",
        "run f.toml --no-viz -q --duration 60",
        Some("name = \"t\"\n[events]\nstuck_window_s = 1e12\noscillation_flips = 4294967295\n"),
        Runs(&[]),
    ),
    (
        "a frame every nanosecond",
        "run --duration 30 --log-every 1e-9 --heatmap-every 1e-9 -q --save f.rrd",
        None,
        Runs(&[]),
    ),
    (
        "--focus on a UAV that does not exist",
        "run --focus 4294967295 --no-viz -q",
        None,
        Rejected(&["--focus 4294967295: the scenario has UAVs 0 to 5"]),
    ),
];

/// A valid 5,000-vertex polygon (a star), over the vertex limit.
fn big_polygon() -> String {
    let v: Vec<String> = (0..5000)
        .map(|k| {
            let a = std::f64::consts::TAU * f64::from(k) / 5000.0;
            let r = if k % 2 == 0 { 100.0 } else { 90.0 };
            format!("[{:.3}, {:.3}]", 1000.0 + r * a.cos(), 1000.0 + r * a.sin())
        })
        .collect();
    format!(
        "name = \"t\"\n[[obstacles]]\nvertices = [{}]\n",
        v.join(", ")
    )
}

#[test]
fn every_input_ends_with_a_message_or_a_normal_run() {
    assert!(CASES.len() >= 15, "{} cases", CASES.len());
    let mut wrong = Vec::new();
    for (i, (what, args, file, expect)) in CASES.iter().enumerate() {
        let dir = common::tmp(&format!("bounded-{i}"));
        match file {
            Some(text) => std::fs::write(dir.join("f.toml"), text).unwrap(),
            None if args.contains("f.toml") && !args.contains("f.rrd") => {
                std::fs::write(dir.join("f.toml"), big_polygon()).unwrap()
            }
            None => {}
        }
        let started = Instant::now();
        let mut child = Command::new(common::bin())
            .args(args.split(' '))
            .current_dir(&dir)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let status = loop {
            if let Some(s) = child.try_wait().unwrap() {
                break Some(s);
            }
            if started.elapsed() > HANG_GUARD {
                child.kill().ok();
                break None;
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        let out = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        let Some(status) = status else {
            wrong.push(format!("{what}: still running after {HANG_GUARD:?}"));
            continue;
        };
        let (code, fragments) = match expect {
            Rejected(f) => (1, *f),
            Runs(f) => (0, *f),
        };
        if status.code() != Some(code) {
            wrong.push(format!(
                "{what}: exit {:?}, expected {code}: {err}",
                status.code()
            ));
        }
        for f in fragments {
            if !err.contains(f) {
                wrong.push(format!("{what}: «{f}» not in «{}»", err.trim()));
            }
        }
        if matches!(expect, Rejected(_)) && err.trim().lines().count() != 1 {
            wrong.push(format!("{what}: not one line: «{}»", err.trim()));
        }
        if err.contains("panicked") {
            wrong.push(format!("{what}: panicked: {err}"));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
