//! Bad scenario files: each is rejected with a message that names the file, the
//! key (and its line, where it is written) and what is wrong; none panics.

use surveil::Scenario;

const OK_HEAD: &str = "name = \"t\"\n";

/// (what it is, file text, what the message must contain)
const CASES: &[(&str, &str, &str)] = &[
    ("empty file", "", "the file is empty"),
    ("blank file", "  \n\n", "the file is empty"),
    ("not TOML", "this is not toml", "bad.toml: "),
    ("unterminated string", "name = \"t\n", "bad.toml: "),
    ("no name", "scheme = \"quarter\"\n", "missing field `name`"),
    (
        "unknown top-level key",
        "name = \"t\"\nspeed = 3\n",
        "unknown field `speed`",
    ),
    (
        "unknown key in a section",
        "name = \"t\"\n[swarm]\nuavz = 3\n",
        "unknown field `uavz`",
    ),
    (
        "unknown section",
        "name = \"t\"\n[weather]\nrain = 3\n",
        "unknown field `weather`",
    ),
    (
        "unknown key of a known section",
        "name = \"t\"\n[wind]\nspeed = 3\n",
        "unknown field `speed`, expected one of `speed_mps`, `from_deg`, `estimate_error`",
    ),
    (
        "wrong type",
        "name = \"t\"\nduration_s = \"long\"\n",
        "invalid type",
    ),
    (
        "an obstacle vertex of three numbers",
        "name = \"t\"\n[[obstacles]]\nvertices = [[0.0, 0.0, 5.0], [10.0, 0.0], [0.0, 10.0]]\n",
        "bad.toml:3: `obstacles[0].vertices`: invalid length 3, expected an array of 2 numbers",
    ),
    (
        "a start of two numbers",
        "name = \"t\"\n[swarm]\nstarts = [[10.0, 10.0]]\n",
        "invalid length 2, expected an array of 3 numbers",
    ),
    (
        "wrong type in a section",
        "name = \"t\"\n[swarm]\nuavs = 2.5\n",
        "invalid type",
    ),
    (
        "negative uavs",
        "name = \"t\"\n[swarm]\nuavs = -1\n",
        "bad.toml",
    ),
    (
        "NaN duration",
        "name = \"t\"\nduration_s = nan\n",
        "bad.toml:2: `duration_s`: must be a finite number",
    ),
    (
        "infinite speed",
        "name = \"t\"\n[swarm]\nspeed_mps = inf\n",
        "bad.toml:3: `swarm.speed_mps`: must be a finite number",
    ),
    (
        "zero speed",
        "name = \"t\"\n[swarm]\nspeed_mps = 0.0\n",
        "`swarm.speed_mps`: must be greater than 0",
    ),
    (
        "negative Rc",
        "name = \"t\"\n[sensing]\nrc_m = -70.0\n",
        "`sensing.rc_m`: must be greater than 0",
    ),
    (
        "zero duration",
        "name = \"t\"\nduration_s = 0.0\n",
        "`duration_s`: must be greater than 0",
    ),
    (
        "negative time step",
        "name = \"t\"\ndt_s = -0.1\n",
        "`dt_s`: must be greater than 0",
    ),
    (
        "zero cell",
        "name = \"t\"\n[roi]\ncell_m = 0.0\n",
        "`roi.cell_m`: must be greater than 0",
    ),
    (
        "negative gain",
        "name = \"t\"\n[fields]\ngoal_gain = -2.0\n",
        "`fields.goal_gain`: must be greater than 0",
    ),
    (
        "time step too large",
        "name = \"t\"\ndt_s = 0.5\n",
        "`dt_s`: 0.5 s is too large for these dynamics",
    ),
    (
        "zero uavs",
        "name = \"t\"\n[swarm]\nuavs = 0\n",
        "`swarm.uavs`: must be from 1 to 100000",
    ),
    (
        "too many uavs",
        "name = \"t\"\n[swarm]\nuavs = 500000\n",
        "must be from 1 to 100000",
    ),
    (
        "unknown scheme",
        "name = \"t\"\nscheme = \"spiral\"\n",
        "bad.toml:2: `scheme`: unknown scheme `spiral`",
    ),
    (
        "unknown side",
        "name = \"t\"\n[roi]\nentry_side = \"up\"\n",
        "bad.toml:3: `roi.entry_side`: unknown side `up`",
    ),
    (
        "unknown sensing mode",
        "name = \"t\"\n[sensing]\nobstacle_sensing = \"radar\"\n",
        "bad.toml:3: `sensing.obstacle_sensing`: unknown mode `radar`",
    ),
    (
        "unknown goal rule in a group's schedule",
        "name = \"t\"\n[[groups]]\nuavs = 3\n[groups.schedule]\nquarter_goal = \"edge\"\n",
        "bad.toml:5: `groups[0].schedule.quarter_goal`: unknown goal rule `edge`",
    ),
    (
        "an age-seeking band deeper than half the ROI",
        "name = \"t\"\n[schedule]\nage_band_fraction = 0.8\n",
        "bad.toml:3: `schedule.age_band_fraction`: must be in (0, 0.5], got 0.8",
    ),
    (
        "unknown side of a group",
        "name = \"t\"\n[[groups]]\nuavs = 3\nentry_side = \"up\"\n",
        "bad.toml:4: `groups[0].entry_side`: unknown side `up`",
    ),
    (
        "a formation law of the wrong type",
        "name = \"t\"\n[fields]\nformation_law = 2\n",
        "bad.toml:3: `fields.formation_law`: invalid type: integer `2`, expected a string",
    ),
    (
        "bank of 90°",
        "name = \"t\"\n[swarm]\nbank_max_deg = 90.0\n",
        "`swarm.bank_max_deg`: must be in (0, 80]",
    ),
    (
        "polygon of two vertices",
        "name = \"t\"\n[[obstacles]]\nname = \"a\"\nvertices = [[900.0, 900.0], [1000.0, 900.0]]\n",
        "bad.toml:4: `obstacles[0].vertices`: `a`: a polygon needs at least 3 vertices",
    ),
    (
        "zero-area polygon",
        "name = \"t\"\n[[obstacles]]\nvertices = [[900.0, 900.0], [1000.0, 900.0], [1100.0, 900.0]]\n",
        "zero area",
    ),
    (
        "repeated vertex",
        "name = \"t\"\n[[obstacles]]\nvertices = [[900.0, 900.0], [900.0, 900.0], [1000.0, 1000.0]]\n",
        "are the same point",
    ),
    (
        "self-intersecting polygon",
        "name = \"t\"\n[[obstacles]]\nvertices = [[900.0, 900.0], [1000.0, 1000.0], [1000.0, 900.0], [900.0, 1000.0]]\n",
        "cross: the polygon must be simple",
    ),
    (
        "NaN vertex",
        "name = \"t\"\n[[obstacles]]\nvertices = [[900.0, nan], [1000.0, 900.0], [1000.0, 1000.0]]\n",
        "vertex 0 is not a finite number",
    ),
    (
        "second obstacle bad, with its line",
        "name = \"t\"\n[[obstacles]]\nvertices = [[900.0, 900.0], [1000.0, 900.0], [1000.0, 1000.0]]\n[[obstacles]]\nname = \"b\"\nvertices = [[1.0, 1.0]]\n",
        "bad.toml:6: `obstacles[1].vertices`",
    ),
    (
        "obstacle over the start line",
        "name = \"t\"\n[swarm]\nuavs = 1\n[[obstacles]]\nname = \"wall\"\nvertices = [[0.0, 900.0], [100.0, 900.0], [100.0, 1100.0], [0.0, 1100.0]]\n",
        "bad.toml:4: `obstacles[0]`: UAV 0 would start inside `wall`",
    ),
    (
        "obstacle within R_safe of a start",
        "name = \"t\"\n[[obstacles]]\nname = \"near\"\nvertices = [[100.0, 900.0], [200.0, 900.0], [200.0, 1100.0], [100.0, 1100.0]]\n",
        "starts must be clear of obstacles by R_safe = 150 m",
    ),
    (
        "starts outside the ROI",
        "name = \"t\"\n[swarm]\nstarts = [[-50.0, 100.0, 0.0]]\n",
        "UAV 0 starts at (-50.0, 100.0), outside the ROI",
    ),
    (
        "overlapping starts",
        "name = \"t\"\n[swarm]\nstarts = [[500.0, 500.0, 0.0], [502.0, 500.0, 90.0]]\n",
        "UAVs 0 and 1 start 2.0 m apart",
    ),
    (
        "line abreast too long",
        "name = \"t\"\n[swarm]\nuavs = 20\n",
        "do not fit along the west side",
    ),
    (
        "Rc smaller than a cell",
        "name = \"t\"\n[sensing]\nrc_m = 5.0\n",
        "Rc = 5 m is smaller than a coverage cell",
    ),
    (
        "ROI too large for the grid",
        "name = \"t\"\n[roi]\nwidth_m = 100000.0\nheight_m = 100000.0\n",
        "more than the limit of 50000000",
    ),
    (
        "composite needs six",
        "name = \"t\"\n[schedule]\ncomposite_s = [10.0, 20.0]\n",
        "needs the six intervals t1..t6, got 2",
    ),
    (
        "oscillation flips of 1",
        "name = \"t\"\n[events]\noscillation_flips = 1\n",
        "`events.oscillation_flips`: must be at least 2",
    ),
    (
        "an incident of an unknown kind",
        "name = \"t\"\n[[incidents]]\nat_s = 10.0\nkind = \"explode\"\n",
        "bad.toml:4: `incidents[0].kind`: unknown variant `explode`, expected one of `lose`, `join`, `no_fly`",
    ),
    (
        "an incident after the run",
        "name = \"t\"\nduration_s = 100.0\n[[incidents]]\nat_s = 100.0\nkind = \"lose\"\nuav = 1\n",
        "`incidents[0].at_s`: 100 s is not inside the run",
    ),
    (
        "a loss without a UAV",
        "name = \"t\"\n[[incidents]]\nat_s = 10.0\nkind = \"lose\"\n",
        "bad.toml:2: `incidents[0]`: missing field `uav`",
    ),
    (
        "a loss of a UAV that does not exist",
        "name = \"t\"\n[[incidents]]\nat_s = 10.0\nkind = \"lose\"\nuav = 6\n",
        "no UAV 6 flies at 10 s (UAVs 0 to 5 start",
    ),
    (
        "a UAV lost twice",
        "name = \"t\"\n[[incidents]]\nat_s = 20.0\nkind = \"lose\"\nuav = 2\n[[incidents]]\nat_s = 10.0\nkind = \"lose\"\nuav = 2\n",
        "bad.toml:5: `incidents[0].uav`: UAV 2 is lost twice: at 10 s and at 20 s",
    ),
    (
        "the last UAV lost",
        "name = \"t\"\n[swarm]\nuavs = 1\n[[incidents]]\nat_s = 10.0\nkind = \"lose\"\nuav = 0\n",
        "UAV 0 is the last one flying at 10 s",
    ),
    (
        "a joining UAV that already flies",
        "name = \"t\"\n[[incidents]]\nat_s = 10.0\nkind = \"join\"\nuav = 3\n",
        "`incidents[0].uav`: UAV 3 is already flying at 10 s",
    ),
    (
        "a joining id out of order",
        "name = \"t\"\n[[incidents]]\nat_s = 10.0\nkind = \"join\"\nuav = 9\n",
        "a joining UAV is a new one, UAV 6, or one lost before; got 9",
    ),
    (
        "a join inside an obstacle",
        "name = \"t\"\n[[obstacles]]\nname = \"hill\"\nvertices = [[900.0, 900.0], [1100.0, 900.0], [1100.0, 1100.0]]\n[[incidents]]\nat_s = 10.0\nkind = \"join\"\nuav = 6\nstart = [1050.0, 950.0, 0.0]\n",
        "`incidents[0].start`: (1050.0, 950.0) is inside `hill` at 10 s",
    ),
    (
        "a no-fly zone without vertices",
        "name = \"t\"\n[[incidents]]\nat_s = 10.0\nkind = \"no_fly\"\n",
        "bad.toml:2: `incidents[0]`: missing field `vertices`",
    ),
    (
        "a no-fly zone that crosses itself",
        "name = \"t\"\n[[incidents]]\nat_s = 10.0\nkind = \"no_fly\"\nvertices = [[900.0, 900.0], [1000.0, 1000.0], [1000.0, 900.0], [900.0, 1000.0]]\n",
        "`incidents[0].vertices`: `no-fly-0`: edges 0 and 2 cross",
    ),
    (
        "a no-fly zone lifted before it appears",
        "name = \"t\"\n[[incidents]]\nat_s = 10.0\nkind = \"no_fly\"\nvertices = [[900.0, 900.0], [1000.0, 900.0], [1000.0, 1000.0]]\nuntil_s = 5.0\n",
        "`incidents[0].until_s`: 5 s is not after at_s = 10 s",
    ),
    (
        "a key a kind does not take",
        "name = \"t\"\n[[incidents]]\nat_s = 10.0\nkind = \"no_fly\"\nuav = 2\nvertices = [[900.0, 900.0], [1000.0, 900.0], [1000.0, 1000.0]]\n",
        "unknown field `uav`, expected one of `at_s`, `vertices`, `until_s`, `name`",
    ),
];

#[test]
fn every_bad_file_gets_its_message() {
    assert!(CASES.len() >= 25, "the table holds {} cases", CASES.len());
    let mut wrong = Vec::new();
    for (what, text, expected) in CASES {
        let result = std::panic::catch_unwind(|| Scenario::from_toml(text, "bad.toml"));
        match result {
            Err(_) => wrong.push(format!("{what}: panicked")),
            Ok(Ok(_)) => wrong.push(format!("{what}: accepted")),
            Ok(Err(e)) => {
                let msg = e.to_string();
                if !msg.contains(expected) || !msg.starts_with("bad.toml") {
                    wrong.push(format!("{what}: got «{msg}», expected «{expected}»"));
                }
                if msg.lines().count() > 2 {
                    wrong.push(format!("{what}: more than two lines: «{msg}»"));
                }
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {} cases wrong:\n{}",
        wrong.len(),
        CASES.len(),
        wrong.join("\n")
    );
}

#[test]
fn a_good_file_passes() {
    let ok = format!("{OK_HEAD}[swarm]\nuavs = 3\n");
    assert!(Scenario::from_toml(&ok, "ok.toml").is_ok());
}

#[test]
fn binary_and_missing_files_are_reported_by_the_command() {
    let dir = crate::common::tmp("bad");
    std::fs::write(dir.join("blob.toml"), [0u8, 159, 146, 150, 255, 0, 1]).unwrap();
    let out = crate::common::command(&dir, &["validate", "blob.toml", "nope.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("blob.toml: not a text file"), "{err}");
    assert!(err.contains("nope.toml: no such file"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}
