//! The keys of a paced live run, driven for real: the binary runs in a
//! pseudo-terminal (openpty) with `--web` as its live sink; space pauses and
//! resumes, `+` doubles the pace, and `q` ends the run as Ctrl-C does (exit
//! 130, the metrics written with `interrupted`, the recording finalised). No
//! timing is asserted: the waits are hang guards (what a pause does to the
//! sim time is the core's mock-clock tests').

use crate::common;

use std::io::{Read, Write};
use std::os::fd::{FromRawFd, OwnedFd};
use std::os::unix::process::CommandExt;
use std::process::{Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// A pseudo-terminal of 160 × 40: (master, slave).
fn openpty() -> (std::fs::File, OwnedFd) {
    let (mut master, mut slave) = (0, 0);
    let size = libc::winsize {
        ws_row: 40,
        ws_col: 160,
        ws_xpixel: 0,
        ws_ypixel: 0,
    };
    // SAFETY: openpty writes two new descriptors into the integers we pass;
    // the name and termios pointers may be null.
    let r = unsafe {
        libc::openpty(
            &mut master,
            &mut slave,
            std::ptr::null_mut(),
            std::ptr::null(),
            &size,
        )
    };
    assert_eq!(r, 0, "openpty failed");
    // SAFETY: both descriptors are fresh and owned by nothing else.
    unsafe {
        (
            std::fs::File::from_raw_fd(master),
            OwnedFd::from_raw_fd(slave),
        )
    }
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// Waits up to `secs` for `pred` over the screen; returns the screen's length then.
fn wait_for(screen: &Mutex<String>, secs: u64, pred: impl Fn(&str) -> bool) -> usize {
    let at = Instant::now();
    loop {
        let s = screen.lock().unwrap().clone();
        if pred(&s) {
            return s.len();
        }
        assert!(
            at.elapsed() < Duration::from_secs(secs),
            "timed out; screen:\n{s}"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
}

#[test]
fn space_pauses_plus_speeds_up_and_q_ends_the_run_in_a_real_terminal() {
    let dir = common::tmp("terminal");
    let (mut master, slave) = openpty();
    let io = |fd: &OwnedFd| Stdio::from(fd.try_clone().unwrap());
    let mut cmd = Command::new(common::bin());
    cmd.args([
        "run",
        "--web",
        "--pace",
        "20",
        "--save",
        "k.rrd",
        "--metrics",
        "m.json",
    ])
    .args(["--web-port", &free_port().to_string()])
    .args(["--web-grpc-port", &free_port().to_string()])
    .current_dir(&dir)
    .stdin(io(&slave))
    .stdout(io(&slave))
    .stderr(io(&slave));
    // SAFETY: only async-signal-safe calls between fork and exec: a new
    // session, with the pty (standard input) as its controlling terminal.
    unsafe {
        cmd.pre_exec(|| {
            libc::setsid();
            libc::ioctl(0, libc::TIOCSCTTY, 0);
            Ok(())
        });
    }
    let mut child = cmd.spawn().unwrap();
    drop(slave);
    let screen = Arc::new(Mutex::new(String::new()));
    {
        let (screen, mut reader) = (Arc::clone(&screen), master.try_clone().unwrap());
        std::thread::spawn(move || {
            let mut buf = [0u8; 4096];
            while let Ok(n) = reader.read(&mut buf) {
                if n == 0 {
                    break;
                }
                screen
                    .lock()
                    .unwrap()
                    .push_str(&String::from_utf8_lossy(&buf[..n]));
            }
        });
    }
    // The status line comes up after 2 s, with the keys.
    wait_for(&screen, 20, |s| {
        s.contains("[space] pause") && s.contains("20×")
    });
    // The keys: space pauses and resumes, + doubles the pace. That a pause
    // stops the sim time and a pace change holds is tested exactly in the
    // core on a mock clock; here only that each key reaches the run.
    master.write_all(b" ").unwrap();
    let from = wait_for(&screen, 5, |s| s.contains("PAUSED"));
    master.write_all(b" ").unwrap();
    wait_for(&screen, 5, |s| s[from..].contains("running"));
    master.write_all(b"+").unwrap();
    wait_for(&screen, 5, |s| s.contains("40×"));
    // q ends the run as Ctrl-C does.
    master.write_all(b"q").unwrap();
    let at = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        assert!(
            at.elapsed() < Duration::from_secs(15),
            "q did not end the run"
        );
        std::thread::sleep(Duration::from_millis(50));
    };
    assert_eq!(status.code(), Some(130));
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("m.json")).unwrap()).unwrap();
    assert_eq!(m["interrupted"], true);
    let t = m["duration_s"].as_f64().unwrap();
    assert!(t > 0.0 && t < 4800.0, "{t}");
    // The recording was finalised: rerun's own decoder reads it to the end.
    let file = std::fs::File::open(dir.join("k.rrd")).unwrap();
    let msgs =
        rerun::external::re_log_encoding::DecoderApp::decode_lazy(std::io::BufReader::new(file))
            .filter(|m| {
                assert!(m.is_ok(), "the .rrd decodes");
                true
            })
            .count();
    assert!(msgs > 10, "{msgs} messages");
}
