//! Scenarios from the command line: a file or a built-in name, with the
//! flags that override its values. A flag the file's content would silently
//! override is an error; a value that no longer follows a flag is a note;
//! and an error caused by a flag names the flag, not a line of a file the
//! user may never have opened.

use crate::cli::Overrides;
use anyhow::{Result, anyhow, bail};
use std::path::Path;
use surveil::named::Named;
use surveil::scenario::builtin;
use surveil::scenario::file::IncidentFile;
use surveil::scenario::profile::Profile;
use surveil::{Scenario, ScenarioError, ScenarioFile};

/// A scenario as read: its file form, the name it was given by, and its text
/// (for the line numbers of errors).
pub struct Loaded {
    /// The file form.
    pub file: ScenarioFile,
    /// The path or built-in name.
    pub source: String,
    /// The TOML text.
    pub text: String,
}

/// Reads a scenario file or a built-in scenario's file form.
pub fn load(name: &str) -> Result<Loaded> {
    let path = Path::new(name);
    if path.is_file() {
        let bytes = std::fs::read(path).map_err(|e| anyhow!("cannot read {name}: {e}"))?;
        let text = String::from_utf8(bytes)
            .map_err(|_| anyhow!("{name}: not a text file (not UTF-8): a scenario is TOML text"))?;
        return Ok(Loaded {
            file: ScenarioFile::from_toml(&text, name)?,
            source: name.to_string(),
            text,
        });
    }
    if let Some(text) = builtin::text(name) {
        return Ok(Loaded {
            file: builtin::file(name)?,
            source: name.to_string(),
            text: text.to_string(),
        });
    }
    if name.ends_with(".toml") || name.contains('/') {
        bail!("{name}: no such file");
    }
    bail!(
        "no scenario file or built-in scenario named `{name}` (built-in: {})",
        builtin::names()
    )
}

/// A flag that set a key of the scenario.
struct Set {
    /// The dotted key.
    key: String,
    /// The flag as typed, e.g. `--speed 5`.
    flag: String,
}

/// A parameter profile: a file, or a built-in profile's name.
pub fn profile(name: &str) -> Result<Profile> {
    let path = Path::new(name);
    if path.is_file() {
        let text = std::fs::read_to_string(path).map_err(|e| anyhow!("cannot read {name}: {e}"))?;
        return Ok(Profile::from_toml(&text, name)?);
    }
    if let Some(p) = Profile::builtin(name) {
        return Ok(p?);
    }
    let known: Vec<&str> = surveil::scenario::profile::BUILTIN
        .iter()
        .map(|(n, _)| *n)
        .collect();
    bail!(
        "--params {name}: no such file, nor a built-in profile (built-in: {})",
        known.join(", ")
    )
}

/// Applies the overrides to `file`: the profile first, then the flags;
/// returns which flag set which key. Fails where the file's content would
/// override a flag.
fn apply(file: &mut ScenarioFile, source: &str, o: &Overrides) -> Result<Vec<Set>> {
    if let Some(name) = &o.params {
        *file = profile(name)?.apply(file)?;
    }
    let mut set = Vec::new();
    let mut note = |key: &str, flag: String| {
        set.push(Set {
            key: key.into(),
            flag,
        })
    };
    if let Some(s) = o.scheme {
        file.scheme = s.name().into();
        note("scheme", format!("--scheme {s}"));
    }
    if let Some(n) = o.uavs {
        if let Some(starts) = &file.swarm.starts {
            bail!(
                "--uavs {n}: {source} lists {} explicit starts (swarm.starts), which fix the \
                 number of UAVs; drop --uavs, or edit the starts in a copy \
                 (surveil scenarios --dump {source} > mine.toml)",
                starts.len()
            );
        }
        file.swarm.uavs = Some(n);
        note("swarm.uavs", format!("--uavs {n}"));
    }
    if let Some(rc) = o.rc {
        file.sensing.rc_m = rc;
        note("sensing.rc_m", format!("--rc {rc}"));
        if let Some(size) = file.cells.size_m {
            eprintln!(
                "note: {source} sets cells.size_m = {size}; the cell-based planner's cells keep \
                 that size under --rc {rc}"
            );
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
            eprintln!(
                "note: {source} sets {}; those intervals do not scale with --speed {v}",
                pinned.join(", ")
            );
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
fn blame(e: ScenarioError, set: &[Set], loaded: &Loaded) -> anyhow::Error {
    let Some(key) = e.key().map(str::to_string) else {
        return e.into();
    };
    let message = e.message();
    if let Some(s) = set.iter().find(|s| s.key == key) {
        // The flag is the key, for the incidents --lose wrote.
        if key.starts_with("incidents[") {
            return anyhow!("{}: {message}", s.flag);
        }
        return anyhow!("{}: `{key}`: {message}", s.flag);
    }
    if follows_duration(&key)
        && let Some(d) = set.iter().find(|s| s.key == "duration_s")
    {
        let located = e.with_line_from(&loaded.text);
        return anyhow!("{}: {located}", d.flag);
    }
    if follows_speed(&key)
        && let Some(speed) = set.iter().find(|s| s.key == "swarm.speed_mps")
    {
        let located = e.with_line_from(&loaded.text);
        let place = match &located {
            ScenarioError::Invalid {
                line: Some(line), ..
            } => format!("{}:{line}", loaded.source),
            _ => loaded.source.clone(),
        };
        if key == "dt_s" {
            let dt = loaded.file.dt_s.unwrap_or_default();
            return anyhow!(
                "{}: {place} pins dt_s = {dt} s, too long a step at that speed ({message}); lower \
                 dt_s there, leave it out (the time-step rule then picks one), or pass --dt",
                speed.flag
            );
        }
        return anyhow!("{}: {place}: `{key}`: {message}", speed.flag);
    }
    e.with_line_from(&loaded.text).into()
}

/// Loads, overrides and validates.
pub fn scenario(name: Option<&str>, o: &Overrides) -> Result<Scenario> {
    let loaded = load(name.unwrap_or(builtin::DEFAULT))?;
    let mut file = loaded.file.clone();
    let set = apply(&mut file, &loaded.source, o)?;
    Scenario::from_file(&file, &loaded.source).map_err(|e| blame(e, &set, &loaded))
}

/// The file form with the overrides applied, for commands that build many
/// scenarios from one (`size`): the same rules as [`scenario`].
pub fn with_overrides(name: &str, o: &Overrides) -> Result<ScenarioFile> {
    let loaded = load(name)?;
    let mut file = loaded.file.clone();
    let set = apply(&mut file, &loaded.source, o)?;
    // Checked once here, so that a flag's error names the flag.
    Scenario::from_file(&file, &loaded.source).map_err(|e| blame(e, &set, &loaded))?;
    Ok(file)
}

/// Every run of a sweep grid, each scenario under the grid's profile if it
/// names one (`params`).
pub fn grid_runs(
    grid: &surveil::batch::sweep::Grid,
) -> Result<Vec<surveil::batch::sweep::RunSpec>> {
    let profile = grid.params.as_deref().map(profile).transpose()?;
    grid.expand(
        |name| -> Result<_> {
            let file = load(name)?.file;
            match &profile {
                Some(p) => Ok(p.apply(&file)?),
                None => Ok(file),
            }
        },
        builtin::DEFAULT,
    )
}
