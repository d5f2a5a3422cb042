//! The command line's overrides of a scenario's values ([`Overrides`]), and
//! [`resolve`]: a scenario as read, under a profile and the overrides,
//! validated, with an error that names the flag that caused it (or the line
//! of the file). The binary and the Python package share it, so a bad
//! scenario reads the same from both.

use super::file::IncidentFile;
use super::profile::Profile;
use super::{Scenario, ScenarioError, ScenarioFile};
use crate::swarm::schedule::Scheme;

/// Values that replace a scenario's (the CLI's `--scheme`, `--uavs`, …).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    /// The scheme.
    pub scheme: Option<Scheme>,
    /// Number of UAVs.
    pub uavs: Option<u32>,
    /// Downward sensor radius Rc, m.
    pub rc: Option<f64>,
    /// Cruise speed, m/s.
    pub speed: Option<f64>,
    /// Time step h, s.
    pub dt: Option<f64>,
    /// Simulated time, s.
    pub duration: Option<f64>,
    /// Seed of the run's RNG.
    pub seed: Option<u64>,
    /// Losses: UAV id at a time, s.
    pub lose: Vec<(u32, f64)>,
}

/// A scenario as read, before any override.
#[derive(Debug, Clone, Copy)]
pub struct Source<'a> {
    /// The path or built-in name (prefixes every error).
    pub name: &'a str,
    /// Its TOML text (for the line numbers of errors).
    pub text: &'a str,
    /// Its file form.
    pub file: &'a ScenarioFile,
}

/// A scenario resolved: its file form with every override applied, the
/// validated scenario, and the notes a user should read (values that no
/// longer follow a flag).
#[derive(Debug, Clone)]
pub struct Resolved {
    /// The file form, overrides applied.
    pub file: ScenarioFile,
    /// The checked scenario.
    pub scenario: Scenario,
    /// Notes, one sentence each.
    pub notes: Vec<String>,
}

/// Why a scenario could not be resolved: the message a user reads, naming the
/// flag or the file's line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct OverrideError(pub String);

/// A flag that set a key of the scenario.
struct Set {
    /// The dotted key.
    key: String,
    /// The flag as typed, e.g. `--speed 5`.
    flag: String,
}

/// `src` under `profile` (first) and the overrides `o` (on top), validated.
pub fn resolve(
    src: Source<'_>,
    profile: Option<&Profile>,
    o: &Overrides,
) -> Result<Resolved, OverrideError> {
    let mut file = src.file.clone();
    let mut notes = Vec::new();
    let set = apply(&mut file, src, profile, o, &mut notes)?;
    let scenario = Scenario::from_file(&file, src.name).map_err(|e| blame(e, &set, src))?;
    Ok(Resolved {
        file,
        scenario,
        notes,
    })
}

/// Applies the overrides to `file`; returns which flag set which key.
fn apply(
    file: &mut ScenarioFile,
    src: Source<'_>,
    profile: Option<&Profile>,
    o: &Overrides,
    notes: &mut Vec<String>,
) -> Result<Vec<Set>, OverrideError> {
    let source = src.name;
    if let Some(p) = profile {
        *file = p.apply(file).map_err(|e| OverrideError(e.to_string()))?;
    }
    let mut set = Vec::new();
    let mut note = |key: &str, flag: String| {
        set.push(Set {
            key: key.into(),
            flag,
        })
    };
    if let Some(s) = o.scheme {
        file.scheme = s;
        note("scheme", format!("--scheme {s}"));
    }
    if let Some(n) = o.uavs {
        if let Some(starts) = &file.swarm.starts {
            return Err(OverrideError(format!(
                "--uavs {n}: {source} lists {} explicit starts (swarm.starts), which fix the \
                 number of UAVs; drop --uavs, or edit the starts in a copy \
                 (surveil scenarios --dump {source} > mine.toml)",
                starts.len()
            )));
        }
        file.swarm.uavs = Some(n);
        note("swarm.uavs", format!("--uavs {n}"));
    }
    if let Some(rc) = o.rc {
        file.sensing.rc_m = rc;
        note("sensing.rc_m", format!("--rc {rc}"));
        if let Some(size) = file.cells.size_m {
            notes.push(format!(
                "{source} sets cells.size_m = {size}; the cell-based planner's cells keep \
                 that size under --rc {rc}"
            ));
        }
    }
    if let Some(v) = o.speed {
        file.swarm.speed_mps = v;
        note("swarm.speed_mps", format!("--speed {v}"));
        let sc = &file.schedule;
        let pinned: Vec<&str> = [
            ("schedule.to_and_fro_s", sc.to_and_fro_s.is_some()),
            ("schedule.quarter_s", sc.quarter_s.is_some()),
            ("schedule.composite_s", sc.composite_s.is_some()),
        ]
        .into_iter()
        .filter_map(|(k, p)| p.then_some(k))
        .collect();
        if !pinned.is_empty() {
            notes.push(format!(
                "{source} sets {}; those intervals do not scale with --speed {v}",
                pinned.join(", ")
            ));
        }
    }
    if let Some(dt) = o.dt {
        file.dt_s = Some(dt);
        note("dt_s", format!("--dt {dt}"));
    }
    if let Some(d) = o.duration {
        file.duration_s = d;
        note("duration_s", format!("--duration {d}"));
    }
    if let Some(s) = o.seed {
        file.seed = s;
        note("seed", format!("--seed {s}"));
    }
    for &(uav, at) in &o.lose {
        file.incidents.push(IncidentFile::Lose { at_s: at, uav });
        // Its keys are the flag's: an error in them names it.
        let k = file.incidents.len() - 1;
        for key in ["at_s", "uav", "kind"] {
            set.push(Set {
                key: format!("incidents[{k}].{key}"),
                flag: format!("--lose {uav}@{at}"),
            });
        }
    }
    Ok(set)
}

/// Keys whose checks depend on the cruise speed (the time-step rule, the
/// default intervals): an error there under `--speed` is the flag's doing.
fn follows_speed(key: &str) -> bool {
    key == "dt_s" || key.starts_with("schedule.")
}

/// Keys whose checks depend on the duration (an incident after the end).
fn follows_duration(key: &str) -> bool {
    key.starts_with("incidents[") && (key.ends_with(".at_s") || key.ends_with(".until_s"))
}

/// The error a user should read: the flag that caused it, or the file's line.
fn blame(e: ScenarioError, set: &[Set], src: Source<'_>) -> OverrideError {
    let Some(key) = e.key().map(str::to_string) else {
        return OverrideError(e.to_string());
    };
    let message = e.message();
    if let Some(s) = set.iter().find(|s| s.key == key) {
        // The flag is the key, for the incidents --lose wrote.
        if key.starts_with("incidents[") {
            return OverrideError(format!("{}: {message}", s.flag));
        }
        return OverrideError(format!("{}: `{key}`: {message}", s.flag));
    }
    if follows_duration(&key)
        && let Some(d) = set.iter().find(|s| s.key == "duration_s")
    {
        let located = e.with_line_from(src.text);
        return OverrideError(format!("{}: {located}", d.flag));
    }
    if follows_speed(&key)
        && let Some(speed) = set.iter().find(|s| s.key == "swarm.speed_mps")
    {
        let located = e.with_line_from(src.text);
        let place = match &located {
            ScenarioError::Invalid {
                line: Some(line), ..
            } => format!("{}:{line}", src.name),
            _ => src.name.to_string(),
        };
        if key == "dt_s" {
            let dt = src.file.dt_s.unwrap_or_default();
            return OverrideError(format!(
                "{}: {place} pins dt_s = {dt} s, too long a step at that speed ({message}); lower \
                 dt_s there, leave it out (the time-step rule then picks one), or pass --dt",
                speed.flag
            ));
        }
        return OverrideError(format!("{}: {place}: `{key}`: {message}", speed.flag));
    }
    OverrideError(e.with_line_from(src.text).to_string())
}
