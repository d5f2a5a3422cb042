//! The Rerun recording: every entity of the layout with its archetype and frame
//! count (memory sink), a saved `.rrd` decoded with rerun's own decoder, Ctrl-C
//! during a run, and `--connect` to a dead port.

use crate::common;

use rerun::external::re_log_encoding::DecoderApp;
use rerun::log::{Chunk, LogMsg};
use std::collections::BTreeMap;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use surveil::session::{RunOptions, run};
use surveil::viz::{VizOptions, layout::ENTITIES};

/// How long a run may take to end before the test calls it hung (a guard, not a speed check).
const HANG_GUARD: Duration = Duration::from_secs(120);

/// entity path → (archetype names seen, rows on timelines)
type Inventory = BTreeMap<String, (Vec<String>, usize)>;

fn inventory(msgs: impl IntoIterator<Item = LogMsg>) -> Inventory {
    let mut inv = Inventory::new();
    for msg in msgs {
        let LogMsg::ArrowMsg(store, arrow) = &msg else {
            continue;
        };
        if store.is_blueprint() {
            continue;
        }
        let chunk = Chunk::from_arrow_msg(arrow).expect("chunk decodes");
        let path = chunk
            .entity_path()
            .to_string()
            .trim_start_matches('/')
            .to_string();
        let entry = inv.entry(path).or_default();
        for d in chunk.component_descriptors() {
            if let Some(a) = d.archetype {
                let name = a.short_name().to_string();
                if !entry.0.contains(&name) {
                    entry.0.push(name);
                }
            }
        }
        if !chunk.is_static() {
            entry.1 += chunk.num_rows();
        }
    }
    inv
}

fn short_run() -> surveil::Scenario {
    common::scenario("paper-five-obstacles", |f| f.duration_s = 120.0)
}

fn check_layout(inv: &Inventory) {
    for (path, archetype) in ENTITIES {
        let (archetypes, _) = inv
            .get(*path)
            .unwrap_or_else(|| panic!("{path} was not logged; got {:?}", inv.keys()));
        assert!(
            archetypes.iter().any(|a| a == archetype),
            "{path}: {archetypes:?}, expected {archetype}"
        );
    }
}

/// Runs `sc` into a memory sink with `viz` on `threads` threads; returns the
/// run and every message recorded.
fn record(
    sc: &surveil::Scenario,
    viz: VizOptions,
    threads: usize,
) -> (surveil::session::RunOutput, Vec<LogMsg>) {
    let (rec, storage) = rerun::RecordingStreamBuilder::new("surveil-test")
        .memory()
        .unwrap();
    let opts = RunOptions {
        viz,
        threads,
        ..RunOptions::default()
    };
    let out = run(sc, Some(rec), &opts, &|| false, &|_| {}).unwrap();
    (out, storage.take())
}

#[test]
fn memory_sink_holds_every_entity_with_the_expected_frames() {
    let sc = short_run();
    let (out, msgs) = record(&sc, VizOptions::default(), 1);
    assert!(!out.summary.interrupted);
    // Frames are the step's record: the fields are evaluated once per RK4
    // stage (and once at the start), however many frames are logged.
    assert_eq!(out.field_evaluations, 1 + 4 * sc.steps());
    let headless = run(&sc, None, &RunOptions::default(), &|| false, &|_| {}).unwrap();
    assert_eq!(headless.field_evaluations, out.field_evaluations);
    assert!(!msgs.is_empty(), "the memory sink holds the recording");
    let inv = inventory(msgs);
    check_layout(&inv);
    // 120 s at a frame every 2 s: t = 0, 2, …, 118, and the final frame at 120.
    let frames = 61;
    for path in [
        "world/uavs",
        "world/paths",
        "world/sensing/disks",
        "world/sensing/sectors",
        "world/forces/total",
        "metrics/coverage",
    ] {
        assert_eq!(inv[path].1, frames, "{path}");
    }
    // Heatmaps every 30 s: t = 0, 30, 60, 90 and the final frame.
    assert_eq!(inv["world/age"].1, 5);
    assert_eq!(
        inv["world/paths/full"].1, 1,
        "the full path once, at the end"
    );
    assert!(inv["events"].1 >= 1, "the first goal at least");
}

#[test]
fn a_large_swarm_is_logged_decimated() {
    // 400 UAVs (above LARGE_SWARM): no sectors, no force arrows, and trails
    // for at most TRACKED_MAX UAVs.
    let mut f =
        surveil::ScenarioFile::from_toml(&surveil_core::scenario::stress::toml(400), "stress")
            .unwrap();
    f.duration_s = 40.0;
    let sc = surveil::Scenario::from_file(&f, "stress").unwrap();
    let (_, msgs) = record(&sc, VizOptions::default(), 2);
    let mut strips = 0;
    for msg in &msgs {
        let LogMsg::ArrowMsg(store, arrow) = msg else {
            continue;
        };
        if store.is_blueprint() {
            continue;
        }
        let chunk = Chunk::from_arrow_msg(arrow).unwrap();
        if chunk.entity_path().to_string() == "/world/paths" {
            let component = rerun::LineStrips2D::descriptor_strips().component;
            for row in chunk.iter_component::<rerun::components::LineStrip2D>(component) {
                strips = strips.max(row.len());
            }
        }
    }
    let inv = inventory(msgs);
    assert!(!inv.contains_key("world/sensing/sectors"));
    assert!(!inv.contains_key("world/forces/total"));
    assert_eq!(inv["world/uavs"].1, 21);
    assert!(
        (1..=surveil::viz::options::TRACKED_MAX).contains(&strips),
        "{strips} trails"
    );
    assert!(inv.contains_key("world/sensing/disks"));
    assert!(inv["events"].1 >= 1, "the note of what is left out");

    // Above HUGE_SWARM UAVs the disks go too.
    let n = surveil::viz::options::HUGE_SWARM + 1;
    let mut f =
        surveil::ScenarioFile::from_toml(&surveil_core::scenario::stress::toml(n), "stress")
            .unwrap();
    f.duration_s = 0.3;
    let sc = surveil::Scenario::from_file(&f, "stress").unwrap();
    let opts = VizOptions {
        log_every: 0.1,
        ..VizOptions::default()
    };
    let (_, msgs) = record(&sc, opts, 2);
    let inv = inventory(msgs);
    assert!(inv["world/uavs"].1 >= 3);
    assert!(!inv.contains_key("world/sensing/disks"));
}

/// Starts a run far longer than the test, in a fresh folder, with `outputs` flags.
fn long_run(name: &str, outputs: &[&str]) -> (common::Tmp, std::process::Child) {
    let dir = common::tmp(&format!("rec-{name}"));
    let child = Command::new(common::bin())
        .args(["run", "--duration", "100000", "-q"])
        .args(outputs)
        .current_dir(&dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    (dir, child)
}

/// A metrics JSON file, parsed.
fn metrics(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Sends `signal` to `child` once `ready()` holds (the run is under way) and
/// waits for it to exit; the waits are hang guards of [`HANG_GUARD`], which
/// turn a run that never starts or ignores the signal into a failure.
fn signal_when(
    child: &mut std::process::Child,
    signal: &str,
    ready: impl Fn() -> bool,
) -> std::process::ExitStatus {
    let at = Instant::now();
    while !ready() {
        assert!(at.elapsed() < HANG_GUARD, "the run never got under way");
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before the signal"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let sent = Command::new("kill")
        .args([format!("-{signal}"), child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let at = Instant::now();
    loop {
        if let Some(s) = child.try_wait().unwrap() {
            return s;
        }
        assert!(
            at.elapsed() < HANG_GUARD,
            "still running {HANG_GUARD:?} after SIG{signal}"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}

/// Whether `path` holds more than `bytes` bytes: a recording under way.
fn grown(path: std::path::PathBuf, bytes: u64) -> impl Fn() -> bool {
    move || std::fs::metadata(&path).is_ok_and(|m| m.len() > bytes)
}

fn decode(path: &std::path::Path) -> Inventory {
    let file = std::fs::File::open(path).unwrap();
    let msgs = DecoderApp::decode_lazy(std::io::BufReader::new(file))
        .map(|m| m.expect("the .rrd decodes"));
    inventory(msgs)
}

#[test]
fn saved_rrd_decodes_with_the_same_entities() {
    let dir = common::tmp("rec-save");
    common::surveil(
        &dir,
        &[
            "run",
            "paper-five-obstacles",
            "--duration",
            "120",
            "--save",
            "x.rrd",
            "--quiet",
        ],
    );
    let inv = decode(&dir.join("x.rrd"));
    check_layout(&inv);
    assert_eq!(inv["world/uavs"].1, 61);
}

#[test]
fn default_run_saves_surveil_rrd_and_says_how_to_open_it() {
    let dir = common::tmp("rec-default");
    let out = common::surveil(&dir, &["run", "--duration", "20", "--quiet"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("rerun surveil.rrd"));
    check_layout(&decode(&dir.join("surveil.rrd")));
}

#[test]
fn ctrl_c_finalises_the_recording_and_the_metrics_and_exits_130() {
    let (dir, mut child) = long_run("sigint", &["--save", "i.rrd", "--metrics", "m.json"]);
    let status = signal_when(&mut child, "INT", grown(dir.join("i.rrd"), 100_000));
    assert_eq!(status.code(), Some(130));
    let m = metrics(&dir.join("m.json"));
    assert_eq!(m["interrupted"], true);
    let t = m["duration_s"].as_f64().unwrap();
    assert!(t > 0.0 && t < 100000.0, "{t}");
    let inv = decode(&dir.join("i.rrd"));
    check_layout(&inv);
}

#[test]
fn connect_to_a_dead_port_fails_with_a_message() {
    let port = {
        let l = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
        l.local_addr().unwrap().port()
    };
    let dir = common::tmp("rec-connect");
    let out = Command::new(common::bin())
        .args([
            "run",
            "--duration",
            "10",
            "--connect",
            &format!("rerun+http://127.0.0.1:{port}/proxy"),
        ])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no Rerun viewer answers at"), "{err}");
}

#[test]
fn focus_logs_one_uavs_series_and_ring() {
    let sc = common::scenario("debug-u-trap", |f| f.duration_s = 60.0);
    let viz = VizOptions {
        focus: Some(0),
        ..VizOptions::default()
    };
    let (_, msgs) = record(&sc, viz, 1);
    let inv = inventory(msgs);
    for path in [
        "focus/speed_mps",
        "focus/bank_deg",
        "focus/field/goal",
        "focus/field/obstacle",
        "focus/field/collision",
        "focus/field/formation",
        "focus/field/total",
    ] {
        assert_eq!(inv.get(path).map(|e| e.1), Some(31), "{path}");
    }
    assert!(inv["world/focus"].0.contains(&"Ellipses2D".to_string()));
    assert!(
        inv.contains_key("focus/clearance_m"),
        "the U is within sensing range"
    );
}

#[test]
fn focus_on_a_missing_uav_is_an_error() {
    let out = Command::new(common::bin())
        .args(["run", "debug-u-trap", "--focus", "3", "--no-viz"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("--focus 3: the scenario has UAVs 0 to 0")
    );
}

#[test]
fn sigterm_finalises_the_outputs_and_exits_143() {
    let (dir, mut child) = long_run(
        "sigterm",
        &[
            "--save",
            "t.rrd",
            "--metrics",
            "m.json",
            "--timeseries",
            "t.csv",
        ],
    );
    let status = signal_when(&mut child, "TERM", grown(dir.join("t.rrd"), 100_000));
    assert_eq!(status.code(), Some(143));
    let m = metrics(&dir.join("m.json"));
    assert_eq!(m["interrupted"], true);
    let csv = std::fs::read_to_string(dir.join("t.csv")).unwrap();
    assert!(csv.lines().count() > 2, "the time series so far");
    check_layout(&decode(&dir.join("t.rrd")));
    // Nothing half-written is left under a temporary name.
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn a_viewer_that_goes_away_does_not_hang_the_run_nor_spoil_the_file() {
    // A "viewer" that accepts the connection and then closes it at once.
    let listener = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let port = listener.local_addr().unwrap().port();
    std::thread::spawn(move || {
        for stream in listener.incoming() {
            drop(stream);
        }
    });
    let dir = common::tmp("rec-gone");
    let out = Command::new(common::bin())
        .args([
            "run",
            "paper-five-obstacles",
            "--duration",
            "600",
            "--save",
            "g.rrd",
            "-q",
        ])
        .args(["--connect", &format!("rerun+http://127.0.0.1:{port}/proxy")])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let inv = decode(&dir.join("g.rrd"));
    check_layout(&inv);
    assert_eq!(inv["world/uavs"].1, 301);
}

#[test]
fn run_gives_the_same_metrics_on_one_thread_and_on_two() {
    // --no-viz steps on the calling thread; with a recording, the simulation
    // has its own thread and the logger another.
    let sc = common::scenario("paper-five-obstacles", |f| {
        f.duration_s = 900.0;
        f.seed = 42;
    });
    let opts = RunOptions::default();
    let one = run(&sc, None, &opts, &|| false, &|_| {}).unwrap();
    let (rec, _storage) = rerun::RecordingStreamBuilder::new("surveil-test")
        .memory()
        .unwrap();
    let two = run(&sc, Some(rec), &opts, &|| false, &|_| {}).unwrap();
    assert_eq!(one.summary.results(), two.summary.results());
    assert_eq!(one.samples, two.samples);
}

#[test]
fn spawn_without_a_viewer_says_how_to_install_one() {
    let dir = common::tmp("rec-spawn");
    let out = Command::new(common::bin())
        .args(["run", "--duration", "10", "--spawn", "-q"])
        .env("PATH", "/nonexistent")
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("cannot start the Rerun viewer"), "{err}");
    assert!(err.contains("pip install rerun-sdk==0.36.3"), "{err}");
}

#[test]
fn log_every_sets_the_frame_rate_and_not_the_physics() {
    let dir = common::tmp("rec-log-every");
    let run = |every: &str, name: &str| {
        let out = Command::new(common::bin())
            .args([
                "run",
                "paper-five-obstacles",
                "--duration",
                "120",
                "-q",
                "--log-every",
                every,
            ])
            .args([
                "--save",
                &format!("{name}.rrd"),
                "--metrics",
                &format!("{name}.json"),
            ])
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let m = surveil_core::metrics::without_timing(
            serde_json::from_str(
                &std::fs::read_to_string(dir.join(format!("{name}.json"))).unwrap(),
            )
            .unwrap(),
        );
        (decode(&dir.join(format!("{name}.rrd")))["world/uavs"].1, m)
    };
    let (fast, m_fast) = run("0.5", "fast");
    let (slow, m_slow) = run("5", "slow");
    assert_eq!(fast, 241);
    assert_eq!(slow, 25);
    assert_eq!(
        m_fast, m_slow,
        "the physics does not change with the frame rate"
    );
}

#[test]
fn a_spawned_viewer_that_dies_at_once_is_noticed_and_web_suggested() {
    // A `rerun` that exits at once, as the real viewer does on a machine
    // without a display ("neither WAYLAND_DISPLAY nor DISPLAY is set").
    let dir = common::tmp("rec-spawn-dies");
    let bin = dir.join("bin");
    std::fs::create_dir_all(&bin).unwrap();
    let fake = bin.join("rerun");
    std::fs::write(
        &fake,
        "#!/bin/sh\n[ \"$1\" = --version ] && { echo 'rerun 0.36.3'; exit 0; }\n\
         echo 'neither WAYLAND_DISPLAY nor DISPLAY is set' >&2\nexit 1\n",
    )
    .unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    let out = Command::new(common::bin())
        .args(["run", "--duration", "10", "--spawn", "-q"])
        .env("PATH", format!("{}:/usr/bin:/bin", bin.display()))
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("the spawned Rerun viewer exited at once"),
        "{err}"
    );
    assert!(
        err.contains("no display") && err.contains("--web") && err.contains("--save"),
        "{err}"
    );
}

#[test]
fn web_serves_the_viewer_and_the_stream_and_keeps_the_page_until_ctrl_c() {
    let free = || {
        std::net::TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port()
    };
    let (port, grpc) = (free(), free());
    let dir = common::tmp("rec-web");
    let mut child = Command::new(common::bin())
        .args([
            "run",
            "--web",
            "--duration",
            "60",
            "-q",
            "--metrics",
            "m.json",
        ])
        .args([
            "--web-port",
            &port.to_string(),
            "--web-grpc-port",
            &grpc.to_string(),
        ])
        .current_dir(&dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The run is over quickly (--pace defaults to 30×: 2 s); the page stays up.
    let at = Instant::now();
    while !dir.join("m.json").exists() {
        assert!(at.elapsed() < HANG_GUARD, "the run did not finish");
        std::thread::sleep(Duration::from_millis(100));
    }
    assert!(
        child.try_wait().unwrap().is_none(),
        "the page did not stay up"
    );
    // The page: the viewer's HTML and its wasm, from the binary itself.
    let get = |path: &str| -> Vec<u8> {
        use std::io::{Read, Write};
        let mut s = std::net::TcpStream::connect(("127.0.0.1", port)).unwrap();
        write!(s, "GET {path} HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n").unwrap();
        let mut body = Vec::new();
        s.read_to_end(&mut body).unwrap();
        body
    };
    let index = String::from_utf8_lossy(&get("/")).to_string();
    assert!(
        index.starts_with("HTTP/1.1 200") || index.starts_with("HTTP/1.0 200"),
        "{index:.200}"
    );
    assert!(index.contains("Rerun"), "{index:.400}");
    assert!(
        get("/re_viewer_bg.wasm").len() > 10_000_000,
        "the viewer's wasm is served"
    );
    // The stream's port listens.
    std::net::TcpStream::connect(("127.0.0.1", grpc)).expect("the gRPC stream listens");
    let status = signal_when(&mut child, "INT", || true);
    assert_eq!(status.code(), Some(130));
    let err = {
        let mut e = String::new();
        use std::io::Read;
        child.stderr.take().unwrap().read_to_string(&mut e).unwrap();
        e
    };
    assert!(
        err.contains(&format!(
            "http://127.0.0.1:{port}/?url=rerun%2Bhttp%3A%2F%2F127.0.0.1%3A{grpc}%2Fproxy"
        )),
        "{err}"
    );
    assert!(err.contains("until Ctrl-C"), "{err}");
}

/// The most instances of `component` in one row of `path`, and in its last row.
fn rows_of<C: rerun::Component>(
    msgs: &[LogMsg],
    path: &str,
    component: rerun::ComponentIdentifier,
) -> (usize, usize) {
    let (mut most, mut last) = (0, 0);
    for msg in msgs {
        let LogMsg::ArrowMsg(store, arrow) = msg else {
            continue;
        };
        if store.is_blueprint() {
            continue;
        }
        let chunk = Chunk::from_arrow_msg(arrow).unwrap();
        if chunk.entity_path().to_string() == path {
            for row in chunk.iter_component::<C>(component) {
                most = most.max(row.len());
                last = row.len();
            }
        }
    }
    (most, last)
}

#[test]
fn incidents_are_drawn_lost_uavs_leave_and_zones_come_and_go() {
    let sc = common::scenario("incident-loss", |f| {
        f.duration_s = 1300.0;
        f.incidents.truncate(2); // the join is at 1800 s
    });
    let (_, msgs) = record(&sc, VizOptions::default(), 1);
    let points = rerun::Points2D::descriptor_positions().component;
    let (most, last) = rows_of::<rerun::components::Position2D>(&msgs, "/world/uavs", points);
    assert_eq!((most, last), (6, 4), "two UAVs lost by 1300 s");
    let (_, lost) = rows_of::<rerun::components::Position2D>(&msgs, "/world/lost", points);
    assert_eq!(lost, 2, "both losses marked where they happened");
    let disks = rerun::Ellipses2D::descriptor_centers().component;
    let (_, disks) = rows_of::<rerun::components::Position2D>(&msgs, "/world/sensing/disks", disks);
    assert_eq!(disks, 4, "no disk left behind");
    let inv = inventory(msgs);
    for path in [
        "metrics/incidents/coverage/0",
        "metrics/incidents/age_mean_s/1",
        "world/lost",
    ] {
        assert!(inv.contains_key(path), "{path}: {:?}", inv.keys());
    }
    assert!(inv["events"].1 >= 3);

    let sc = common::scenario("incident-no-fly", |f| f.duration_s = 1000.0);
    let (_, msgs) = record(&sc, VizOptions::default(), 1);
    let strips = rerun::LineStrips2D::descriptor_strips().component;
    let (most, last) = rows_of::<rerun::components::LineStrip2D>(&msgs, "/world/no_fly", strips);
    assert_eq!(
        (most, last),
        (1, 0),
        "the zone appears, then is lifted at 900 s"
    );
    let (_, fixed) = rows_of::<rerun::components::LineStrip2D>(&msgs, "/world/obstacles", strips);
    assert_eq!(fixed, 0, "the zone is not drawn among the obstacles");
}

#[test]
fn groups_are_outlined_and_their_coverage_plotted() {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.duration_s = 120.0;
        f.split = Some(surveil_core::scenario::file::SplitFile { groups: 2 });
        f.roi.entry_side = surveil_core::world::Side::South;
    });
    let (_, msgs) = record(&sc, VizOptions::default(), 1);
    // Each group's goal, and its target side drawn along its own half.
    let points = rerun::Points2D::descriptor_positions().component;
    let (_, goals) = rows_of::<rerun::components::Position2D>(&msgs, "/world/goal", points);
    assert_eq!(goals, 2, "a goal per group");
    let strips = rerun::LineStrips2D::descriptor_strips().component;
    let (_, sides) = rows_of::<rerun::components::LineStrip2D>(&msgs, "/world/goal/side", strips);
    assert_eq!(sides, 2, "a target side per group");
    let inv = inventory(msgs);
    check_layout(&inv);
    for k in 0..2 {
        let (a, _) = &inv[&format!("world/groups/{k}")];
        assert!(a.iter().any(|a| a == "LineStrips2D"), "{a:?}");
        // Heatmaps every 30 s: t = 0, 30, 60, 90 and the final frame.
        let (a, rows) = &inv[&format!("metrics/groups/{k}/coverage")];
        assert!(a.iter().any(|a| a == "Scalars"), "{a:?}");
        assert_eq!(*rows, 5);
    }
    // A scenario without groups logs none.
    let (_, msgs) = record(&short_run(), VizOptions::default(), 1);
    assert!(
        !inventory(msgs)
            .keys()
            .any(|k| k.starts_with("world/groups"))
    );
}

#[test]
fn a_run_at_altitude_adds_its_3d_view_and_a_2d_run_does_not() {
    let sc = common::scenario("hills", |f| f.duration_s = 120.0);
    let (_, msgs) = record(&sc, VizOptions::default(), 1);
    let inv = inventory(msgs);
    check_layout(&inv);
    for (path, archetype) in surveil::viz::layout::ENTITIES_3D {
        let (archetypes, _) = inv
            .get(*path)
            .unwrap_or_else(|| panic!("{path} was not logged; got {:?}", inv.keys()));
        assert!(
            archetypes.iter().any(|a| a == archetype),
            "{path}: {archetypes:?}"
        );
    }
    assert!(inv["world3d/buildings"].0.contains(&"Mesh3D".to_string()));
    for path in [
        "world3d/uavs",
        "world3d/paths",
        "world3d/footprints",
        "world3d/forces/total",
    ] {
        assert_eq!(inv[path].1, 61, "{path}: a frame every 2 s and the last");
    }
    // The ground's colours: the hill-shade at t = 0, then each heatmap (0, 30, 60, 90, 120 s).
    assert_eq!(inv["world3d/terrain"].1, 6);
    let (_, flat) = record(&short_run(), VizOptions::default(), 1);
    assert!(inventory(flat).keys().all(|p| !p.starts_with("world3d")));
}

#[test]
fn a_fleet_draws_its_bases_and_plots_and_a_wind_its_arrows() {
    // Forty minutes of watch-24h: handovers happen, the bases change.
    let sc = common::scenario("watch-24h", |f| f.duration_s = 2400.0);
    let (_, msgs) = record(&sc, VizOptions::default(), 1);
    let inv = inventory(msgs);
    check_layout(&inv);
    for (path, archetype) in surveil::viz::fleet::ENTITIES_FLEET {
        let found = inv
            .iter()
            .filter(|(p, _)| p.as_str() == *path || p.starts_with(&format!("{path}/")))
            .any(|(_, (archetypes, _))| archetypes.iter().any(|a| a == archetype));
        assert!(
            found,
            "{path} ({archetype}) was not logged; got {:?}",
            inv.keys()
        );
    }
    // Each airframe that flew has its energy series; the bases are drawn
    // again only when what stands on the ground changes.
    let energy = inv
        .keys()
        .filter(|p| p.starts_with("metrics/fleet/energy/"))
        .count();
    assert!(energy > 6, "{energy} energy series");
    let bases = inv["world/bases"].1;
    assert!(bases > 2 && bases < 200, "world/bases logged {bases} times");
    assert!(inv.keys().all(|p| p != surveil::viz::wind::ENTITY.0));
    // A wind's arrows, logged once; still air draws none.
    let windy = common::scenario("paper-two-obstacles", |f| {
        f.duration_s = 60.0;
        f.wind = Some(surveil_core::swarm::wind::WindParams {
            speed_mps: 4.0,
            ..Default::default()
        });
    });
    let inv = inventory(record(&windy, VizOptions::default(), 1).1);
    let (path, archetype) = surveil::viz::wind::ENTITY;
    assert!(
        inv[path].0.iter().any(|a| a == archetype),
        "{:?}",
        inv[path]
    );
    for (path, archetype) in surveil::viz::wind::VELOCITY {
        assert!(inv[path].0.iter().any(|a| a == archetype), "{path}");
        assert!(inv[path].1 > 20, "{path}: logged {} times", inv[path].1);
    }
    let still = inventory(record(&short_run(), VizOptions::default(), 1).1);
    assert!(still.keys().all(|p| p != path
        && !p.starts_with("world/bases")
        && !p.starts_with("world/velocity")
        && !p.starts_with("world/focus/ghosts")));
    // Links: the focused UAV's ghosts and the lines to the truth, each frame.
    let stale = common::scenario("debug-stale-links", |f| f.duration_s = 30.0);
    let focused = VizOptions {
        focus: Some(0),
        ..VizOptions::default()
    };
    let inv = inventory(record(&stale, focused, 1).1);
    for (path, archetype) in surveil::viz::focus::GHOSTS {
        assert!(
            inv.get(path)
                .is_some_and(|e| e.0.iter().any(|a| a == archetype) && e.1 > 10),
            "{path}: {:?}",
            inv.get(path)
        );
    }
}
