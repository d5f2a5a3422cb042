//! `surveil replay` and `surveil view`: an action log flown again into a
//! recording and metrics, its errors with their lines; a recording served,
//! and a file that is not one refused.

use super::common::{output, surveil, tmp};
use std::io::{BufRead, BufReader};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use surveil_core::scenario::builtin;
use surveil_core::sim::actions::{Order, Steered};

/// An episode of 300 s under `external` with a goal, per-UAV goals and a
/// loss, as the Python package would log it; and its metrics.
fn episode() -> (String, serde_json::Value) {
    let mut f = builtin::file("paper-two-obstacles").unwrap();
    f.scheme = surveil::Scheme::External;
    f.duration_s = 300.0;
    let sc = surveil::Scenario::from_file(&f, "paper-two-obstacles").unwrap();
    let mut st = Steered::new(&sc, &f, "paper-two-obstacles");
    st.order(Order::Side {
        side: "north".into(),
        at: 0.2,
    })
    .unwrap();
    (0..800).for_each(|_| st.sim.step());
    st.order(Order::UavGoals {
        goals: vec![(0, [1000.0, 0.0]), (3, [1733.3333333333333, 17.0])],
    })
    .unwrap();
    st.order(Order::Lose { uav: 5 }).unwrap();
    st.sim.run_to_end();
    let m = serde_json::from_str(&st.sim.summary().to_json()).unwrap();
    (st.log().to_jsonl(), m)
}

fn untimed(v: serde_json::Value) -> serde_json::Value {
    surveil_core::metrics::without_timing(v)
}

#[test]
fn a_log_replays_into_the_same_metrics_and_a_recording() {
    let dir = tmp("replay");
    let (log, want) = episode();
    std::fs::write(dir.join("ep.jsonl"), log).unwrap();
    surveil(
        &dir,
        &[
            "replay",
            "ep.jsonl",
            "-q",
            "--metrics",
            "m.json",
            "--log-every",
            "10",
        ],
    );
    let got: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("m.json")).unwrap()).unwrap();
    assert_eq!(untimed(got), untimed(want));
    let rrd = std::fs::metadata(dir.join("replay.rrd")).unwrap();
    assert!(rrd.len() > 50_000, "{} bytes", rrd.len());
}

#[test]
fn a_bad_log_is_refused_at_its_line() {
    let dir = tmp("replay-bad");
    let (log, _) = episode();
    let lines: Vec<&str> = log.lines().collect();
    let cases = [
        (
            "not json\n".to_string(),
            "line 1: not an action log's header",
        ),
        (
            format!("{}\n{}\n{}\n", lines[0], lines[2], lines[1]),
            "line 3: step 0 comes after step 800",
        ),
        (
            format!(
                "{}\n{}\n",
                lines[0], r#"{"step":5,"t":0.5,"order":"goal","goal":[-1.0,3.0]}"#
            ),
            "line 2: goal (-1, 3) lies outside the ROI",
        ),
        (
            format!(
                "{}\n{}\n",
                lines[0], r#"{"step":99999,"t":9999.9,"order":"lose","uav":1}"#
            ),
            "line 2: an order after the end of the scenario's run",
        ),
        (
            format!("{}\n{}\n", lines[0], r#"{"step":5,"t":0.5,"order":"jump"}"#),
            "line 2: unknown variant `jump`",
        ),
    ];
    for (text, want) in cases {
        std::fs::write(dir.join("bad.jsonl"), &text).unwrap();
        let out = output(&dir, &["replay", "bad.jsonl", "--no-viz", "-q"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{want}: {err}");
        assert!(err.contains(want), "wanted `{want}` in: {err}");
        assert!(err.contains("bad.jsonl"), "{err}");
    }
}

#[test]
fn view_refuses_what_is_not_a_recording() {
    let dir = tmp("view-bad");
    std::fs::write(dir.join("notes.rrd"), "hello, not a recording").unwrap();
    let out = output(&dir, &["view", "notes.rrd"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(err.contains("notes.rrd is not a Rerun recording"), "{err}");
    let out = output(&dir, &["view", "missing.rrd"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read missing.rrd"));
}

#[test]
fn view_serves_a_recording_until_interrupted() {
    let dir = tmp("view");
    surveil(&dir, &["run", "--duration", "120", "-q", "--save", "a.rrd"]);
    let port = |l: std::net::TcpListener| l.local_addr().unwrap().port();
    let free = || port(std::net::TcpListener::bind("127.0.0.1:0").unwrap());
    let (page, grpc) = (free().to_string(), free().to_string());
    let mut child = Command::new(super::common::bin())
        .args([
            "view",
            "a.rrd",
            "--web-port",
            &page,
            "--web-grpc-port",
            &grpc,
        ])
        .current_dir(&*dir)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut lines = BufReader::new(child.stderr.take().unwrap()).lines();
    let said = lines.next().unwrap().unwrap();
    assert!(said.starts_with("serving a.rrd ("), "{said}");
    assert!(
        said.contains(&format!("http://127.0.0.1:{page}/?url=")),
        "{said}"
    );
    // The page and the stream answer.
    for p in [&page, &grpc] {
        let t0 = Instant::now();
        while std::net::TcpStream::connect(format!("127.0.0.1:{p}")).is_err() {
            assert!(
                t0.elapsed() < Duration::from_secs(10),
                "port {p} never opened"
            );
            std::thread::sleep(Duration::from_millis(50));
        }
    }
    // SIGINT ends it with the interrupted code.
    unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
}
