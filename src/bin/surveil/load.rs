//! Scenarios from the command line: a file or a built-in name, with the
//! flags that override its values.

use crate::cli::Overrides;
use anyhow::{Result, bail};
use std::path::Path;
use surveil::scenario::builtin;
use surveil::{Scenario, ScenarioFile};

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
        let bytes = std::fs::read(path).map_err(|e| anyhow::anyhow!("cannot read {name}: {e}"))?;
        let text = String::from_utf8(bytes).map_err(|_| {
            anyhow::anyhow!("{name}: not a text file (not UTF-8): a scenario is TOML text")
        })?;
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

/// Applies the command-line overrides to a scenario file.
pub fn apply(file: &mut ScenarioFile, o: &Overrides) {
    if let Some(s) = &o.scheme {
        file.scheme = s.clone();
    }
    if let Some(n) = o.uavs {
        file.swarm.uavs = Some(n);
    }
    if let Some(rc) = o.rc {
        file.sensing.rc_m = rc;
    }
    if let Some(v) = o.speed {
        file.swarm.speed_mps = v;
    }
    if let Some(d) = o.duration {
        file.duration_s = d;
    }
    if let Some(s) = o.seed {
        file.seed = s;
    }
}

/// Loads, overrides and validates.
pub fn scenario(name: Option<&str>, o: &Overrides) -> Result<Scenario> {
    let mut loaded = load(name.unwrap_or(builtin::DEFAULT))?;
    apply(&mut loaded.file, o);
    Ok(Scenario::from_file(&loaded.file, &loaded.source)
        .map_err(|e| e.with_line_from(&loaded.text))?)
}
