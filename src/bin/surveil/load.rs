//! Scenarios from the command line: a file or a built-in name, read here,
//! with the flags that override its values applied by the core
//! ([`surveil_core::scenario::overrides`]: an error caused by a flag names the
//! flag, not a line of a file the user may never have opened). The core
//! names an override by its knob; [`flag`] spells it as the command line does.

use crate::cli::Overrides;
use anyhow::{Result, anyhow};
use std::path::Path;
use surveil::{Scenario, ScenarioFile};
use surveil_core::scenario::builtin;
use surveil_core::scenario::overrides::{self, Knob, OverrideError};
use surveil_core::scenario::profile::Profile;
use surveil_core::scenario::source::{self, Loaded};

/// Reads `name` from the file system: `None` when it is not a file.
fn disk(name: &str) -> Option<Result<Vec<u8>, String>> {
    let path = Path::new(name);
    path.is_file()
        .then(|| std::fs::read(path).map_err(|e| e.to_string()))
}

/// Reads a scenario file or a built-in scenario's file form.
pub fn load(name: &str) -> Result<Loaded> {
    Ok(source::scenario(name, &disk)?)
}

/// A parameter profile: a file, or a built-in profile's name.
pub fn profile(name: &str) -> Result<Profile> {
    source::profile(name, &disk).map_err(|e| match e {
        source::SourceError::NoProfile { .. } => {
            anyhow!("{}: {e}", flag(Knob::Params, Some(name)))
        }
        e => e.into(),
    })
}

/// An override as the command line writes it: `--speed 5`, `--dt`.
pub fn flag(knob: Knob, value: Option<&str>) -> String {
    match value {
        Some(v) => format!("--{} {v}", knob.name()),
        None => format!("--{}", knob.name()),
    }
}

/// The core's error with the flags spelled, and the way out the command
/// line offers where there is one.
fn render(e: &OverrideError) -> String {
    let message = e.render(&flag);
    match e {
        OverrideError::StartsFixCount { source, .. } => {
            format!("{message} (surveil scenarios --dump {source} > mine.toml)")
        }
        _ => message,
    }
}

/// The core's overrides of the command line's flags (the profile apart).
fn core_overrides(o: &Overrides) -> overrides::Overrides {
    overrides::Overrides {
        scheme: o.scheme,
        uavs: o.uavs,
        rc: o.rc,
        speed: o.speed,
        dt: o.dt,
        duration: o.duration,
        seed: o.seed,
        lose: o.lose.clone(),
    }
}

/// Loads, overrides and validates (the notes go to stderr).
fn resolve(name: &str, o: &Overrides) -> Result<overrides::Resolved> {
    let loaded = load(name)?;
    let profile = o.params.as_deref().map(profile).transpose()?;
    let src = overrides::Source {
        name: &loaded.source,
        text: &loaded.text,
        file: &loaded.file,
    };
    let resolved = overrides::resolve(src, profile.as_ref(), &core_overrides(o))
        .map_err(|e| anyhow!(render(&e)))?;
    for n in &resolved.notes {
        eprintln!("note: {}", n.render(&flag));
    }
    Ok(resolved)
}

/// Loads, overrides and validates.
pub fn scenario(name: Option<&str>, o: &Overrides) -> Result<Scenario> {
    Ok(resolve(name.unwrap_or(builtin::DEFAULT), o)?.scenario)
}

/// The file form with the overrides applied, for commands that build many
/// scenarios from one (`size`): the same rules as [`scenario`].
pub fn with_overrides(name: &str, o: &Overrides) -> Result<ScenarioFile> {
    Ok(resolve(name, o)?.file)
}

/// Every run of a sweep grid, each scenario under the grid's profile if it
/// names one (`params`).
pub fn grid_runs(
    grid: &surveil_core::batch::sweep::Grid,
) -> Result<Vec<surveil_core::batch::sweep::RunSpec>> {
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
