//! Parameter profiles: a TOML file of the model's sections (`[schedule]`,
//! `[fields]`, …) whose keys override any scenario's, so that one set of
//! reconstructed choices can be flown on every scenario (`--params FILE`).
//! The built-in profiles are the files of `scenarios/params/`.

use super::{ScenarioError, ScenarioFile};

/// The sections a profile may set: the model's parameters, not a scenario's
/// world (its ROI, obstacles, starts and incidents stay the scenario's).
pub const SECTIONS: [&str; 7] = [
    "swarm", "sensing", "fields", "schedule", "cells", "metrics", "events",
];

/// (name, TOML text) of every built-in profile.
pub const BUILTIN: &[(&str, &str)] = &[
    (
        "reconstruction",
        include_str!("../../../../scenarios/params/reconstruction.toml"),
    ),
    (
        "article",
        include_str!("../../../../scenarios/params/article.toml"),
    ),
];

/// A parsed profile.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    /// The file or built-in name it came from.
    pub source: String,
    table: toml::Table,
}

impl Profile {
    /// Parses a profile: sections of [`SECTIONS`] only, each a table whose
    /// keys are the scenario file's (checked by applying it to the default
    /// scenario).
    pub fn from_toml(text: &str, source: &str) -> Result<Self, ScenarioError> {
        let parse_err = |message: String| ScenarioError::Parse {
            source_name: source.to_string(),
            message,
        };
        let table: toml::Table = toml::from_str(text)
            .map_err(|e| parse_err(super::error::one_paragraph(&e.to_string())))?;
        for (key, value) in &table {
            if !SECTIONS.contains(&key.as_str()) {
                return Err(parse_err(format!(
                    "`{key}` is not a section a profile sets (it sets {})",
                    SECTIONS.join(", ")
                )));
            }
            if !value.is_table() {
                return Err(parse_err(format!("`{key}` must be a table ([{key}])")));
            }
        }
        let profile = Self {
            source: source.to_string(),
            table,
        };
        profile.apply(&super::builtin::default_file())?;
        Ok(profile)
    }

    /// A profile of `table` (sections of keys) as it is; [`apply`](Self::apply)
    /// checks its keys.
    pub fn from_table(table: toml::Table, source: &str) -> Self {
        Self {
            source: source.to_string(),
            table,
        }
    }

    /// The sections of keys it sets.
    pub fn table(&self) -> &toml::Table {
        &self.table
    }

    /// The built-in profile `name`, if there is one.
    pub fn builtin(name: &str) -> Option<Result<Self, ScenarioError>> {
        BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(n, text)| Self::from_toml(text, n))
    }

    /// `file` with the profile's keys in place of its own.
    pub fn apply(&self, file: &ScenarioFile) -> Result<ScenarioFile, ScenarioError> {
        let err = |message: String| ScenarioError::Parse {
            source_name: format!("{} under the profile {}", file.name, self.source),
            message,
        };
        let mut base = toml::Table::try_from(file).map_err(|e| err(e.to_string()))?;
        for (section, keys) in &self.table {
            let into = base
                .entry(section.clone())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            if let (Some(into), Some(keys)) = (into.as_table_mut(), keys.as_table()) {
                for (k, v) in keys {
                    into.insert(k.clone(), v.clone());
                }
            }
        }
        base.try_into()
            .map_err(|e: toml::de::Error| err(super::error::one_paragraph(&e.to_string())))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::builtin;

    #[test]
    fn the_reconstruction_profile_changes_nothing() {
        let p = Profile::builtin("reconstruction").unwrap().unwrap();
        for (name, _) in builtin::BUILTIN {
            let f = builtin::file(name).unwrap();
            assert_eq!(p.apply(&f).unwrap(), f, "{name}");
        }
    }

    #[test]
    fn a_profile_sets_its_keys_and_refuses_others() {
        let p = Profile::from_toml(
            "[schedule]\nto_and_fro_s = 550.0\nquarter_goal = \"lanes\"\n",
            "p.toml",
        )
        .unwrap();
        let f = p
            .apply(&builtin::file("paper-two-obstacles").unwrap())
            .unwrap();
        assert_eq!(f.schedule.to_and_fro_s, Some(550.0));
        assert_eq!(f.schedule.quarter_goal, "lanes");
        assert_eq!(f.name, "paper-two-obstacles");
        for bad in [
            "name = \"x\"\n",
            "[[obstacles]]\nvertices = []\n",
            "[schedule]\nquartr_goal = \"lanes\"\n",
            "[fields]\ngoal_gain = \"big\"\n",
        ] {
            assert!(Profile::from_toml(bad, "p.toml").is_err(), "{bad}");
        }
    }
}
