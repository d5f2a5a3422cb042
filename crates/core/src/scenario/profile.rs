//! Parameter profiles: a TOML file of the model's sections (`[schedule]`,
//! `[fields]`, …) whose keys override any scenario's, so that one set of
//! reconstructed choices can be flown on every scenario (`--params FILE`).
//! The built-in profiles are the files of `scenarios/params/`.

use super::{ScenarioError, ScenarioFile};

/// The sections a profile may set: the model's parameters, not a scenario's
/// world (its ROI, obstacles, starts and incidents stay the scenario's).
pub const SECTIONS: [&str; 8] = [
    "swarm", "sensing", "fields", "schedule", "cells", "pattern", "metrics", "events",
];

/// The profile whose keys a scenario flies wherever its own text leaves them
/// out (docs/MODEL.md §9a): the fitted `article`.
pub const DEFAULT: &str = "article";

/// (name, TOML text) of every built-in profile.
pub const BUILTIN: &[(&str, &str)] = &[
    (
        "reconstruction",
        include_str!("../../scenarios/params/reconstruction.toml"),
    ),
    (
        "article",
        include_str!("../../scenarios/params/article.toml"),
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

    /// `file`, parsed from `text`, with the profile's keys wherever the text
    /// leaves them out: in its model sections, and in the `[schedule]` of each
    /// of its `[[groups]]` that writes one.
    pub fn under(
        &self,
        text: &toml::Table,
        file: ScenarioFile,
    ) -> Result<ScenarioFile, ScenarioError> {
        let err = |message: String| ScenarioError::Parse {
            source_name: format!("{} under the profile {}", file.name, self.source),
            message,
        };
        let written = |table: &toml::Table, section: &str, key: &str| {
            table
                .get(section)
                .and_then(toml::Value::as_table)
                .is_some_and(|t| t.contains_key(key))
        };
        let mut base = toml::Table::try_from(&file).map_err(|e| err(e.to_string()))?;
        let mut changed = false;
        for (section, keys) in &self.table {
            let Some(keys) = keys.as_table() else {
                continue;
            };
            for (k, v) in keys {
                if written(text, section, k) {
                    continue;
                }
                if let Some(into) = base.get_mut(section).and_then(toml::Value::as_table_mut) {
                    into.insert(k.clone(), v.clone());
                    changed = true;
                }
            }
        }
        if let (Some(keys), Some(groups), Some(written_groups)) = (
            self.table.get("schedule").and_then(toml::Value::as_table),
            base.get_mut("groups").and_then(toml::Value::as_array_mut),
            text.get("groups").and_then(toml::Value::as_array),
        ) {
            for (group, written_group) in groups.iter_mut().zip(written_groups) {
                let (Some(group), Some(written_group)) =
                    (group.as_table_mut(), written_group.as_table())
                else {
                    continue;
                };
                let Some(into) = group
                    .get_mut("schedule")
                    .and_then(toml::Value::as_table_mut)
                else {
                    continue;
                };
                for (k, v) in keys {
                    if !written(written_group, "schedule", k) {
                        into.insert(k.clone(), v.clone());
                        changed = true;
                    }
                }
            }
        }
        if !changed {
            return Ok(file);
        }
        base.try_into()
            .map_err(|e: toml::de::Error| err(super::error::one_paragraph(&e.to_string())))
    }

    /// The default profile ([`DEFAULT`]), as compiled in.
    pub fn default_profile() -> Self {
        let text = BUILTIN
            .iter()
            .find(|(n, _)| *n == DEFAULT)
            .map_or("", |(_, t)| *t);
        // Compiled in and checked by `the_default_profile_parses_and_names_every_key`;
        // parsed here without the check against the default scenario, which
        // is itself read under this profile.
        Self {
            source: DEFAULT.to_string(),
            table: toml::from_str(text).unwrap_or_default(),
        }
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

    /// The keys `(section, key)` a profile sets.
    fn keys(p: &Profile) -> Vec<(String, String)> {
        p.table()
            .iter()
            .flat_map(|(s, t)| {
                t.as_table()
                    .into_iter()
                    .flat_map(move |t| t.keys().map(move |k| (s.clone(), k.clone())))
            })
            .collect()
    }

    #[test]
    fn the_reconstruction_profile_is_the_codes_defaults_and_covers_the_default_profile() {
        let p = Profile::builtin("reconstruction").unwrap().unwrap();
        // Every key it sets holds the code's own default (`ScenarioFile`'s
        // serde defaults, what a file gets without any profile).
        let plain: ScenarioFile = toml::from_str("name = \"t\"").unwrap();
        let code = toml::Table::try_from(plain).unwrap();
        for (section, key) in keys(&p) {
            assert_eq!(
                p.table()[&section][&key],
                code[&section][&key],
                "{section}.{key}"
            );
        }
        // It names every key the default profile sets, so that
        // `--params reconstruction` flies the code's defaults whatever the
        // default profile is: each built-in under it equals its text read
        // without the default profile.
        let d = Profile::builtin(DEFAULT).unwrap().unwrap();
        let all = keys(&p);
        for k in keys(&d) {
            assert!(
                all.contains(&k),
                "reconstruction.toml lacks {}.{}",
                k.0,
                k.1
            );
        }
        for (name, text) in builtin::BUILTIN {
            let plain: ScenarioFile = toml::from_str(text).unwrap();
            assert_eq!(
                p.apply(&builtin::file(name).unwrap()).unwrap(),
                plain,
                "{name}"
            );
        }
    }

    #[test]
    fn the_default_profile_fills_what_a_scenario_leaves_out() {
        let d = Profile::builtin(DEFAULT).unwrap().unwrap();
        assert!(!keys(&d).is_empty());
        // Every built-in flies it wherever its text leaves a key out (the
        // stress missions write their own speed).
        for (name, text) in builtin::BUILTIN {
            let written: toml::Table = toml::from_str(text).unwrap();
            let f = toml::Table::try_from(builtin::file(name).unwrap()).unwrap();
            for (section, key) in keys(&d) {
                let mine = written
                    .get(&section)
                    .and_then(|t| t.as_table())
                    .is_some_and(|t| t.contains_key(&key));
                if !mine {
                    assert_eq!(
                        f[&section][&key],
                        d.table()[&section][&key],
                        "{name}: {section}.{key}"
                    );
                }
            }
        }
        let stress = builtin::file("stress-10k").unwrap();
        assert_eq!(stress.swarm.speed_mps, 10.0);
        assert_eq!(stress.fields.safe_radius_turn_radii, 8.5);
        // Its cruise speed, unless a scenario writes its own, in the scenario
        // or in a group's schedule section.
        let want = d.table()["swarm"]["speed_mps"].as_float().unwrap();
        assert_ne!(
            want, 10.0,
            "the default profile should not be the reconstruction's speed"
        );
        let left_out = ScenarioFile::from_toml("name = \"t\"\n", "t.toml").unwrap();
        assert_eq!(left_out.swarm.speed_mps, want);
        let mine =
            ScenarioFile::from_toml("name = \"t\"\n[swarm]\nspeed_mps = 7.0\n", "t.toml").unwrap();
        assert_eq!(mine.swarm.speed_mps, 7.0);
        let tf = d.table()["schedule"]["to_and_fro_crossings"]
            .as_float()
            .unwrap();
        let groups = ScenarioFile::from_toml(
            "name = \"g\"\n[[groups]]\nuavs = 2\n[groups.schedule]\nquarter_s = 300.0\n\
             [[groups]]\nuavs = 2\n[groups.schedule]\nto_and_fro_crossings = 2.0\n",
            "g.toml",
        )
        .unwrap();
        let s0 = groups.groups[0].schedule.as_ref().unwrap();
        let s1 = groups.groups[1].schedule.as_ref().unwrap();
        assert_eq!((s0.quarter_s, s0.to_and_fro_crossings), (Some(300.0), tf));
        assert_eq!(s1.to_and_fro_crossings, 2.0);
        // A dict (JSON) is read the same way.
        let json =
            ScenarioFile::from_json(r#"{"name": "j", "swarm": {"uavs": 3}}"#, "dict").unwrap();
        assert_eq!(json.swarm.speed_mps, want);
        let json = ScenarioFile::from_json(
            r#"{"name": "j", "dt_s": null, "swarm": {"speed_mps": 7.0}}"#,
            "dict",
        )
        .unwrap();
        assert_eq!(json.swarm.speed_mps, 7.0);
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
        assert_eq!(
            f.schedule.quarter_goal,
            crate::swarm::schedule::GoalRule::Lanes
        );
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
