//! Overrides of a scenario's values ([`Overrides`]: the command line's flags,
//! the Python package's keywords), and [`resolve`]: a scenario as read, under
//! a profile and the overrides, validated, with an error that names the
//! override that caused it (or the line of the file). The core names an
//! override by its [`Knob`] and value only; each edge spells it its own way
//! ([`OverrideError::render`]: `--speed 5` on the command line, `speed=5` in
//! Python), so a bad scenario reads the same from both but for that spelling.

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
    pub notes: Vec<Note>,
}

/// An override, by name: what the command line writes `--speed` and Python
/// `speed=`. [`Knob::name`] is the name both build their spelling from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, strum::IntoStaticStr, strum::VariantArray)]
#[strum(serialize_all = "kebab-case")]
#[non_exhaustive]
pub enum Knob {
    /// The parameter profile.
    Params,
    /// [`Overrides::scheme`].
    Scheme,
    /// [`Overrides::uavs`].
    Uavs,
    /// [`Overrides::rc`].
    Rc,
    /// [`Overrides::speed`].
    Speed,
    /// [`Overrides::dt`].
    Dt,
    /// [`Overrides::duration`].
    Duration,
    /// [`Overrides::seed`].
    Seed,
    /// [`Overrides::lose`].
    Lose,
}

impl Knob {
    /// Its name: `speed`, `uavs`, `params`.
    pub fn name(self) -> &'static str {
        self.into()
    }
}

/// An override as given: its knob and its value as text (`5`, `3@600`).
#[derive(Debug, Clone, PartialEq)]
pub struct Given {
    /// Which override.
    pub knob: Knob,
    /// Its value, as text.
    pub value: String,
}

/// How an edge writes an override: `knob` with `value` (`None`: the knob
/// alone, as in "or pass --dt").
pub type Spell<'a> = &'a dyn Fn(Knob, Option<&str>) -> String;

/// The spelling of [`OverrideError`]'s `Display`: `speed = 5`.
pub fn plain(knob: Knob, value: Option<&str>) -> String {
    match value {
        Some(v) => format!("{} = {v}", knob.name()),
        None => knob.name().to_string(),
    }
}

impl Given {
    fn new(knob: Knob, value: impl std::fmt::Display) -> Self {
        Self {
            knob,
            value: value.to_string(),
        }
    }

    /// As `spell` writes it.
    pub fn spelled(&self, spell: Spell<'_>) -> String {
        spell(self.knob, Some(&self.value))
    }
}

/// Why a scenario could not be resolved: the file's own error, or the
/// override that caused one. [`render`](Self::render) writes it with an
/// edge's spelling of the overrides; `Display` with [`plain`].
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum OverrideError {
    /// The scenario (or the profile) is wrong as read: no override is to blame.
    Scenario(ScenarioError),
    /// A value an override set was rejected.
    Rejected {
        /// The override.
        by: Given,
        /// The key it set.
        key: String,
        /// Why.
        message: String,
    },
    /// A loss the override added was rejected (its keys are the override's).
    Lose {
        /// The override.
        by: Given,
        /// Why.
        message: String,
    },
    /// The scenario's own value became wrong under the override (an
    /// incident after a shorter end, an interval shorter than a step at
    /// another speed).
    Under {
        /// The override.
        by: Given,
        /// The scenario's error.
        error: ScenarioError,
    },
    /// The scenario pins a time step too long at the speed the override set.
    StepTooLong {
        /// The override (the speed).
        by: Given,
        /// `file:line` of the pinned step.
        place: String,
        /// The pinned step, s.
        dt: f64,
        /// The check's message.
        message: String,
    },
    /// A count of UAVs asked of a scenario whose explicit starts fix it.
    StartsFixCount {
        /// The override (the count).
        by: Given,
        /// The scenario's name.
        source: String,
        /// How many starts it lists.
        starts: usize,
    },
}

impl OverrideError {
    /// The message with the overrides written as `spell` writes them.
    pub fn render(&self, spell: Spell<'_>) -> String {
        match self {
            OverrideError::Scenario(e) => e.to_string(),
            OverrideError::Rejected { by, key, message } => {
                format!("{}: `{key}`: {message}", by.spelled(spell))
            }
            OverrideError::Lose { by, message } => format!("{}: {message}", by.spelled(spell)),
            OverrideError::Under { by, error } => format!("{}: {error}", by.spelled(spell)),
            OverrideError::StepTooLong {
                by,
                place,
                dt,
                message,
            } => format!(
                "{}: {place} pins dt_s = {dt} s, too long a step at that speed ({message}); lower \
                 dt_s there, leave it out (the time-step rule then picks one), or pass {}",
                by.spelled(spell),
                spell(Knob::Dt, None)
            ),
            OverrideError::StartsFixCount { by, source, starts } => format!(
                "{}: {source} lists {starts} explicit starts (swarm.starts), which fix the \
                 number of UAVs; drop {}, or edit the starts in a copy of the file",
                by.spelled(spell),
                spell(Knob::Uavs, None)
            ),
        }
    }

    /// The override to blame, if one is.
    pub fn given(&self) -> Option<&Given> {
        match self {
            OverrideError::Scenario(_) => None,
            OverrideError::Rejected { by, .. }
            | OverrideError::Lose { by, .. }
            | OverrideError::Under { by, .. }
            | OverrideError::StepTooLong { by, .. }
            | OverrideError::StartsFixCount { by, .. } => Some(by),
        }
    }
}

impl std::fmt::Display for OverrideError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.render(&plain))
    }
}

impl std::error::Error for OverrideError {}

/// A note a user should read: a value of the scenario that no longer follows
/// an override.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Note {
    /// Intervals the scenario sets in seconds do not scale with the speed.
    Pinned {
        /// The override (the speed).
        by: Given,
        /// The scenario's name.
        source: String,
        /// The keys it sets.
        keys: Vec<&'static str>,
    },
    /// The planner's cell size the scenario sets does not follow Rc.
    CellsKept {
        /// The override (Rc).
        by: Given,
        /// The scenario's name.
        source: String,
        /// `cells.size_m`.
        size: f64,
    },
}

impl Note {
    /// The note with the override written as `spell` writes it.
    pub fn render(&self, spell: Spell<'_>) -> String {
        match self {
            Note::Pinned { by, source, keys } => format!(
                "{source} sets {}; those intervals do not scale with {}",
                keys.join(", "),
                by.spelled(spell)
            ),
            Note::CellsKept { by, source, size } => format!(
                "{source} sets cells.size_m = {size}; the cell-based planner's cells keep \
                 that size under {}",
                by.spelled(spell)
            ),
        }
    }
}

impl std::fmt::Display for Note {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.render(&plain))
    }
}

/// An override that set a key of the scenario.
struct Set {
    /// The dotted key.
    key: String,
    /// The override.
    by: Given,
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
    notes: &mut Vec<Note>,
) -> Result<Vec<Set>, OverrideError> {
    let source = src.name;
    if let Some(p) = profile {
        *file = p.apply(file).map_err(OverrideError::Scenario)?;
    }
    let mut set = Vec::new();
    let mut note = |key: &str, by: Given| {
        set.push(Set {
            key: key.into(),
            by,
        })
    };
    if let Some(s) = o.scheme {
        file.scheme = s;
        note("scheme", Given::new(Knob::Scheme, s));
    }
    if let Some(n) = o.uavs {
        if let Some(starts) = &file.swarm.starts {
            return Err(OverrideError::StartsFixCount {
                by: Given::new(Knob::Uavs, n),
                source: source.into(),
                starts: starts.len(),
            });
        }
        file.swarm.uavs = Some(n);
        note("swarm.uavs", Given::new(Knob::Uavs, n));
    }
    if let Some(rc) = o.rc {
        file.sensing.rc_m = rc;
        note("sensing.rc_m", Given::new(Knob::Rc, rc));
        if let Some(size) = file.cells.size_m {
            notes.push(Note::CellsKept {
                by: Given::new(Knob::Rc, rc),
                source: source.into(),
                size,
            });
        }
    }
    if let Some(v) = o.speed {
        file.swarm.speed_mps = v;
        note("swarm.speed_mps", Given::new(Knob::Speed, v));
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
            notes.push(Note::Pinned {
                by: Given::new(Knob::Speed, v),
                source: source.into(),
                keys: pinned,
            });
        }
    }
    if let Some(dt) = o.dt {
        file.dt_s = Some(dt);
        note("dt_s", Given::new(Knob::Dt, dt));
    }
    if let Some(d) = o.duration {
        file.duration_s = d;
        note("duration_s", Given::new(Knob::Duration, d));
    }
    if let Some(s) = o.seed {
        file.seed = s;
        note("seed", Given::new(Knob::Seed, s));
    }
    for &(uav, at) in &o.lose {
        file.incidents.push(IncidentFile::Lose { at_s: at, uav });
        // Its keys are the flag's: an error in them names it.
        let k = file.incidents.len() - 1;
        for key in ["at_s", "uav", "kind"] {
            set.push(Set {
                key: format!("incidents[{k}].{key}"),
                by: Given::new(Knob::Lose, format!("{uav}@{at}")),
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

/// The error a user should read: the override that caused it, or the file's line.
fn blame(e: ScenarioError, set: &[Set], src: Source<'_>) -> OverrideError {
    let Some(key) = e.key().map(str::to_string) else {
        return OverrideError::Scenario(e);
    };
    let message = e.message();
    if let Some(s) = set.iter().find(|s| s.key == key) {
        // The override is the key, for the incidents `lose` wrote.
        if key.starts_with("incidents[") {
            return OverrideError::Lose {
                by: s.by.clone(),
                message,
            };
        }
        return OverrideError::Rejected {
            by: s.by.clone(),
            key,
            message,
        };
    }
    if follows_duration(&key)
        && let Some(d) = set.iter().find(|s| s.key == "duration_s")
    {
        return OverrideError::Under {
            by: d.by.clone(),
            error: e.with_line_from(src.text),
        };
    }
    if follows_speed(&key)
        && let Some(speed) = set.iter().find(|s| s.key == "swarm.speed_mps")
    {
        let located = e.with_line_from(src.text);
        if key == "dt_s" {
            let place = match &located {
                ScenarioError::Invalid {
                    line: Some(line), ..
                } => format!("{}:{line}", src.name),
                _ => src.name.to_string(),
            };
            return OverrideError::StepTooLong {
                by: speed.by.clone(),
                place,
                dt: src.file.dt_s.unwrap_or_default(),
                message,
            };
        }
        return OverrideError::Under {
            by: speed.by.clone(),
            error: located,
        };
    }
    OverrideError::Scenario(e.with_line_from(src.text))
}
