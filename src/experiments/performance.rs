//! `docs/PERFORMANCE.md`: the speed targets, and the document `surveil
//! bench --markdown` writes from the measurements, dated with the machine.

use super::bench::{BenchRow, PaceRow, pace_table, table};
use super::table::Table;
use surveil_core::scenario::{Scenario, ScenarioError};

/// How many times the paper run is timed as a whole process (the best counts).
pub const PAPER_RUN_TRIES: usize = 5;

/// The paces the document measures when none is asked for.
pub const DOCUMENT_PACES: [f64; 3] = [10.0, 30.0, 100.0];

/// A speed target: what is measured, and the figure it must reach.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// The paper run (6 UAVs, 4800 s) as a whole process, seconds.
    PaperRun,
    /// stress-10k with 1,000 UAVs on one thread, UAV-steps per second.
    Thousand,
    /// stress-10k, 10,000 UAVs on every core, times real time.
    TenThousand,
    /// stress-100k, 100,000 UAVs on every core, times real time.
    HundredThousand,
    /// The peak resident memory of the process while stress-100k was built
    /// and stepped, bytes.
    HundredThousandMemory,
    /// stress-100k's wall time per UAV-step over stress-10k's.
    CostRatio,
    /// stress-10k lifted over hills (docs/MODEL.md §9b) with 1,000 UAVs on
    /// one thread, UAV-steps per second.
    HillsThousand,
    /// That 3D row's wall time per UAV-step over the 2D row's ([`Target::Thousand`]).
    AirCostRatio,
    /// Laying the planned patterns (docs/MODEL.md §4d) of a paper layout,
    /// the slowest of loop and lawnmower on both, seconds.
    PlanPaper,
    /// Laying stress-10k's hundred groups as lawnmowers, seconds.
    PlanStress,
    /// A day of `watch-24h` (docs/MODEL.md §9d) as a whole process, seconds.
    WatchDay,
    /// The paper run's wall time per UAV-step in a 5 m/s wind with moderate
    /// turbulence (docs/MODEL.md §9e) and links with 10 % loss and 0.2 s of
    /// latency (§9f) over still air's with exact neighbours, one thread.
    WindCost,
    /// The throughput table's 10,000 UAVs on every core over one thread.
    GainTenThousand,
    /// The throughput table's 100,000 UAVs on every core over one thread.
    GainHundredThousand,
}

impl Target {
    /// The targets measured by stepping a stress scenario, in order.
    pub const STRESS: [Target; 4] = [
        Target::Thousand,
        Target::HillsThousand,
        Target::TenThousand,
        Target::HundredThousand,
    ];

    /// The scenario of a stress target (`None` for the others) and its
    /// thread count (`None`: every core).
    pub fn swarm(self) -> Option<(Result<Scenario, ScenarioError>, Option<usize>)> {
        match self {
            Target::Thousand => Some((stress(Some(1000)), Some(1))),
            Target::HillsThousand => Some((stress_over_hills(1000), Some(1))),
            Target::TenThousand => Some((stress(None), None)),
            Target::HundredThousand => Some((
                surveil_core::scenario::builtin::scenario("stress-100k"),
                None,
            )),
            _ => None,
        }
    }

    /// The swarm size of a gain target (`None` for the others): the
    /// throughput table's scenario of that size, timed on one thread and on
    /// every core.
    pub fn gain_uavs(self) -> Option<usize> {
        match self {
            Target::GainTenThousand => Some(10_000),
            Target::GainHundredThousand => Some(100_000),
            _ => None,
        }
    }

    /// The figure of a stress target's row.
    pub fn figure(self, row: &BenchRow) -> f64 {
        match self {
            Target::Thousand | Target::HillsThousand => row.uav_steps_per_s(),
            _ => row.realtime(),
        }
    }

    /// What is measured, for the table.
    fn what(self) -> &'static str {
        match self {
            Target::PaperRun => {
                "the paper run (6 UAVs, 4800 s), whole process: `surveil run --no-viz -q`, best of 5"
            }
            Target::Thousand => "stress-10k with 1,000 UAVs, 1 thread, coverage on",
            Target::TenThousand => "stress-10k (10,000 UAVs), every core, coverage on",
            Target::HundredThousand => "stress-100k (100,000 UAVs), every core, coverage on",
            Target::HundredThousandMemory => {
                "stress-100k: peak resident memory of the process, built and stepped"
            }
            Target::CostRatio => "stress-100k's µs per UAV-step over stress-10k's",
            Target::HillsThousand => {
                "stress-10k over hills (3D: altitude, terrain, cameras) with 1,000 UAVs, 1 thread, coverage on"
            }
            Target::AirCostRatio => "that 3D row's µs per UAV-step over the 2D 1,000-UAV row's",
            Target::PlanPaper => {
                "laying a paper layout's plan (loop or lawnmower, both layouts, the slowest)"
            }
            Target::PlanStress => "laying stress-10k's 100 groups as lawnmowers (10,000 strips)",
            Target::WatchDay => {
                "a day of watch-24h (a fleet of 10 with batteries and a base), whole process: `surveil run watch-24h --no-viz -q`"
            }
            Target::WindCost => {
                "the paper run in a 5 m/s wind, moderate Dryden turbulence and links (10 % loss, 0.2 s) over still air and exact neighbours, µs per UAV-step, 1 thread"
            }
            Target::GainTenThousand => {
                "10,000 UAVs (the throughput table's), every core over 1 thread, coverage on"
            }
            Target::GainHundredThousand => {
                "100,000 UAVs (the throughput table's), every core over 1 thread, coverage on"
            }
        }
    }

    /// The figure as the table prints it, the target, and whether it is met.
    fn judge(self, figure: f64) -> (String, &'static str, bool) {
        match self {
            Target::PaperRun => (format!("{figure:.3} s"), "≤ 0.06 s", figure <= 0.06),
            Target::Thousand => (
                format!("{:.2} M UAV-steps/s", figure / 1e6),
                "≥ 2.5 M UAV-steps/s",
                figure >= 2.5e6,
            ),
            Target::TenThousand => (
                format!("{figure:.1}× real time"),
                "≥ 12× real time",
                figure >= 12.0,
            ),
            Target::HundredThousand => (
                format!("{figure:.2}× real time"),
                "≥ 3× real time",
                figure >= 3.0,
            ),
            Target::HundredThousandMemory => (
                format!("{:.2} GB", figure / 1e9),
                "≤ 1.5 GB",
                figure <= 1.5e9,
            ),
            Target::CostRatio => (format!("{figure:.2}×"), "≤ 1.5×", figure <= 1.5),
            Target::HillsThousand => (
                format!("{:.2} M UAV-steps/s", figure / 1e6),
                "≥ 1.2 M UAV-steps/s",
                figure >= 1.2e6,
            ),
            Target::AirCostRatio => (format!("{figure:.2}×"), "≤ 2.5×", figure <= 2.5),
            Target::PlanPaper => (format!("{:.1} ms", figure * 1e3), "≤ 50 ms", figure <= 0.05),
            Target::PlanStress => (format!("{figure:.2} s"), "≤ 2 s", figure <= 2.0),
            Target::WatchDay => (format!("{figure:.2} s"), "≤ 5 s", figure <= 5.0),
            Target::WindCost => (format!("{figure:.2}×"), "≤ 1.5×", figure <= 1.5),
            Target::GainTenThousand | Target::GainHundredThousand => {
                (format!("{figure:.2}×"), "≥ 1.8×", figure >= 1.8)
            }
        }
    }
}

/// The slowest time to lay the plan of each of `scenarios`, seconds.
pub fn plan_time(scenarios: &[Scenario]) -> f64 {
    scenarios
        .iter()
        .map(|sc| {
            let started = std::time::Instant::now();
            let plan = surveil_core::sim::plan(sc);
            let t = started.elapsed().as_secs_f64();
            drop(plan);
            t
        })
        .fold(0.0, f64::max)
}

/// stress-10k, with `uavs` UAVs where given.
pub fn stress(uavs: Option<u32>) -> Result<Scenario, ScenarioError> {
    let text = surveil_core::scenario::builtin::text("stress-10k").unwrap_or_default();
    let mut file = crate::ScenarioFile::from_toml(text, "stress-10k")?;
    if let Some(n) = uavs {
        file.swarm.uavs = Some(n);
    }
    Scenario::from_file(&file, "stress-10k")
}

/// stress-10k with `uavs` UAVs lifted into 3D: the defaults of
/// `[altitude]`, generated hills 60 m high on posts 50 m apart, and cameras
/// of half-angle 45° (docs/MODEL.md §9b).
pub fn stress_over_hills(uavs: u32) -> Result<Scenario, ScenarioError> {
    let text = surveil_core::scenario::builtin::text("stress-10k").unwrap_or_default();
    let lifted = format!(
        "{text}\n[altitude]\n\n[terrain]\nrelief = \"hills\"\nheight_m = 60.0\npost_m = 50.0\n\n[camera]\nhalf_angle_deg = 45.0\n"
    );
    let mut file = crate::ScenarioFile::from_toml(&lifted, "stress-10k-hills")?;
    file.name = "stress-10k-hills".into();
    file.swarm.uavs = Some(uavs);
    Scenario::from_file(&file, "stress-10k-hills")
}

/// This machine in one line: the processor, its cores, its memory (Linux;
/// "unknown" where it cannot tell).
pub fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown processor".into());
    let mem = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| {
            let kb: f64 = s
                .lines()
                .find(|l| l.starts_with("MemTotal:"))?
                .split_whitespace()
                .nth(1)?
                .parse()
                .ok()?;
            Some(format!("{:.0} GiB", kb / (1024.0 * 1024.0)))
        })
        .unwrap_or_else(|| "unknown memory".into());
    format!(
        "{cpu}, {} cores, {mem}",
        surveil_core::sim::exec::available()
    )
}

/// Today's date (UTC), `YYYY-MM-DD`.
pub fn today() -> String {
    let days = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() / 86_400) as i64;
    // Civil date from days since 1970-01-01 (Howard Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}")
}

/// The heading of the section `python/benches/envs.py` writes into the document.
pub const PYTHON_SECTION: &str = "## The Python environments";

/// The heading of the profile (where the time goes, from `perf record`),
/// written by hand and kept, like the Python section, when the command
/// writes the document again.
pub const PROFILE_SECTION: &str = "## Where the time goes";

/// The heading of the record of how the step's threads were chosen (the
/// measurements behind `sim::exec`), written by hand and kept.
pub const THREADS_SECTION: &str = "## How the threads were chosen";

/// The section of `old` under `heading` (to the next `## ` heading), kept
/// when the document is written again; empty if there is none.
pub fn kept_section(old: &str, heading: &str) -> String {
    let Some(start) = old.find(&format!("{heading}\n")) else {
        return String::new();
    };
    let body = &old[start..];
    let end = body[heading.len()..]
        .find("\n## ")
        .map_or(body.len(), |i| i + heading.len() + 1);
    let mut s = format!("\n{}", body[..end].trim_end());
    s.push('\n');
    s
}

/// The dating line under each table.
fn dated(machine: &str) -> String {
    format!("Measured {} on {machine}.\n\n", today())
}

/// The document's head: what it is and how it is regenerated.
pub fn document_head(machine: &str) -> String {
    format!(
        "# How fast surveil runs\n\n\
         Written by `surveil bench --markdown docs/PERFORMANCE.md` (every figure \
         below is measured by that command; none is edited by hand), on {machine}. \
         A virtual machine's speed drifts between runs minutes apart, so compare \
         rows of one document. `cargo bench` measures the step and the logging \
         with criterion.\n\n"
    )
}

/// The targets table: each figure against its target.
pub fn targets_section(measured: &[(Target, f64)], seconds: f64) -> String {
    let machine = machine();
    let mut s = format!(
        "## Speed targets\n\n`surveil bench --targets --seconds {seconds}`: each stress row \
         steps for at least {seconds} s of wall time.\n\n{}",
        dated(&machine)
    );
    let mut t = Table::new(&["measure", "figure>", "target>", "met"]);
    for &(target, figure) in measured {
        let (shown, goal, met) = target.judge(figure);
        t.row([
            target.what().to_string(),
            shown,
            goal.to_string(),
            if met { "yes" } else { "**no**" }.to_string(),
        ]);
    }
    s += &t.markdown();
    s + "\n"
}

/// The throughput table, with what it measures.
pub fn sizes_section(rows: &[BenchRow], seconds: f64, cores: usize) -> String {
    format!(
        "## Throughput against swarm size\n\n`surveil bench --seconds {seconds}`: each \
         row steps the swarm for at least {seconds} s (and 10 steps) after 5 untimed \
         steps, on {cores} cores. N = 6 is the paper's default scenario; larger N are \
         generated at stress-10k's density (100 UAVs and 2 obstacles per km²), so the \
         cost per UAV-step should not grow with N.\n\n{}{}\n",
        dated(&machine()),
        table(rows)
    )
}

/// The pacing table, with what it measures.
pub fn pace_section(rows: &[PaceRow], scenario: &str, seconds: f64) -> String {
    format!(
        "## Keeping the pace of a live run\n\n`surveil bench --pace X,..`: {scenario} \
         played at each pace for {seconds} s of wall time, a frame every 2 sim s; the \
         gaps are between two frames, and a 1 ms sleeper's largest gap is the \
         machine's own stall over the same time.\n\n{}{}\n",
        dated(&machine()),
        pace_table(rows)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_targets_are_the_speed_issues_thresholds() {
        // Each target just met and just missed (issue "speed, third round").
        let cases = [
            (Target::PaperRun, 0.06, 0.061),
            (Target::Thousand, 2.5e6, 2.49e6),
            (Target::HillsThousand, 1.2e6, 1.19e6),
            (Target::HundredThousand, 3.0, 2.99),
            (Target::GainTenThousand, 1.8, 1.79),
            (Target::GainHundredThousand, 1.8, 1.79),
        ];
        for (target, met, missed) in cases {
            assert!(target.judge(met).2, "{target:?} at {met}");
            assert!(!target.judge(missed).2, "{target:?} at {missed}");
        }
        let table = targets_section(&[(Target::GainTenThousand, 1.62)], 2.0);
        assert!(table.contains("| 1.62× | ≥ 1.8× | **no** |"), "{table}");
        assert_eq!(Target::GainHundredThousand.gain_uavs(), Some(100_000));
        assert_eq!(Target::PaperRun.gain_uavs(), None);
    }

    #[test]
    fn the_python_section_is_kept_to_the_next_heading() {
        let old = "# Doc\n\n## Speed targets\n\nold table\n\n## The Python environments\n\n| a | b |\n\n## Later\n\nx\n";
        assert_eq!(
            kept_section(old, PYTHON_SECTION),
            "\n## The Python environments\n\n| a | b |\n"
        );
        let last = "# Doc\n\n## The Python environments\n\nrows\n";
        assert_eq!(
            kept_section(last, PYTHON_SECTION),
            "\n## The Python environments\n\nrows\n"
        );
        assert_eq!(
            kept_section("# Doc\n\n## Speed targets\n", PYTHON_SECTION),
            ""
        );
    }
}
