//! `--pace`: a paced run and a paced compare take at least the wall time
//! their pace asks (a lower bound: the sleep makes it, a busy machine cannot
//! break it), and a bad pace is refused.

use crate::common;

/// `--pace`: a paced run takes at least its sim time over the pace in wall
/// time (it sleeps to the schedule); `--no-viz` alone runs as fast as it can.
#[test]
fn pace_slows_run_and_compare_to_the_asked_rate() {
    let dir = common::tmp("cli-pace");
    let timed = |args: &[&str]| {
        let t = std::time::Instant::now();
        common::surveil(&dir, args);
        t.elapsed().as_secs_f64()
    };
    let paced = timed(&[
        "run",
        "--pace",
        "100",
        "--duration",
        "300",
        "--no-viz",
        "-q",
    ]);
    assert!(paced >= 2.9, "300 s at 100× took {paced} s");
    let compared = timed(&[
        "compare",
        "--pace",
        "100",
        "--duration",
        "300",
        "--no-viz",
        "-q",
    ]);
    assert!(compared >= 2.9, "compare: 300 s at 100× took {compared} s");
    for bad in ["0", "fast", "1e9"] {
        let out = common::output(&dir, &["run", "--pace", bad, "--no-viz"]);
        assert_eq!(out.status.code(), Some(2), "--pace {bad}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("is not a pace"),
            "--pace {bad}"
        );
    }
}
