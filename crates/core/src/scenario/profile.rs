//! Parameter profiles: a TOML file of the model's sections (`[schedule]`,
//! `[fields]`, …) whose keys override any scenario's, so that one set of
//! reconstructed choices can be flown on every scenario (`--params FILE`).
//! The built-in profiles are the files of `crates/core/scenarios/params/`.

use super::{ScenarioError, ScenarioFile};

/// The sections a profile may set: the model's parameters, not a scenario's
/// world (its ROI, obstacles, starts and incidents stay the scenario's).
pub const SECTIONS: [&str; 8] = [
    "swarm", "sensing", "fields", "schedule", "cells", "pattern", "metrics", "events",
];

/// The fitted profile (docs/MODEL.md §9a): the values every section's
/// `Default` holds, so a scenario flies them wherever it leaves a key out.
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

/// The file form of a scenario with no key written, under the first
/// reconstruction (`reconstruction.toml`): the values the model's unit tests
/// pin docs/MODEL.md §2–§6's equations at.
#[cfg(test)]
pub(crate) fn reconstruction() -> ScenarioFile {
    let plain = ScenarioFile::from_toml("name = \"t\"", "t").expect("a plain file");
    let p = Profile::builtin("reconstruction")
        .expect("built in")
        .expect("parses");
    p.apply(&plain).expect("applies")
}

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
    fn the_article_profile_is_the_codes_defaults_and_reconstruction_covers_it() {
        // Every key the fitted profile sets holds the code's own default
        // (what a file gets without any profile): `--params article` names
        // them and changes nothing.
        let d = Profile::builtin(DEFAULT).unwrap().unwrap();
        let plain: ScenarioFile = toml::from_str("name = \"t\"").unwrap();
        let code = toml::Table::try_from(&plain).unwrap();
        assert!(!keys(&d).is_empty());
        for (section, key) in keys(&d) {
            assert_eq!(
                d.table()[&section][&key],
                code[&section][&key],
                "{section}.{key}"
            );
        }
        // The first reconstruction names every key the fit set (so that
        // `--params reconstruction` flies it whatever the defaults are).
        let r = Profile::builtin("reconstruction").unwrap().unwrap();
        let all = keys(&r);
        for k in keys(&d) {
            assert!(
                all.contains(&k),
                "reconstruction.toml lacks {}.{}",
                k.0,
                k.1
            );
        }
        assert_eq!(reconstruction().swarm.speed_mps, 10.0);
    }

    #[test]
    fn every_sections_default_is_what_a_scenario_without_its_keys_flies() {
        use crate::metrics::{EventParams, MetricParams};
        use crate::swarm::cell_based::CellParams;
        use crate::swarm::dynamics::DynamicsParams;
        use crate::swarm::fields::FieldParams;
        use crate::swarm::schedule::ScheduleParams;
        use crate::swarm::sensing::SensingParams;
        let plain = ScenarioFile::from_toml("name = \"t\"\n", "t.toml").unwrap();
        assert_eq!(plain.sensing, SensingParams::default());
        assert_eq!(plain.fields, FieldParams::default());
        assert_eq!(plain.schedule, ScheduleParams::default());
        assert_eq!(plain.cells, CellParams::default());
        assert_eq!(
            plain.pattern,
            crate::swarm::pattern::PatternParams::default()
        );
        assert_eq!(plain.metrics, MetricParams::default());
        assert_eq!(plain.events, EventParams::default());
        assert_eq!(plain.swarm, crate::scenario::file::SwarmFile::default());
        // The scenario flies them: its dynamics are `DynamicsParams`'s
        // default, at the fitted cruise.
        let sc = crate::Scenario::from_file(&plain, "t.toml").unwrap();
        assert_eq!(*sc.dynamics(), DynamicsParams::default());
        assert_eq!(sc.dynamics().cruise_speed, 14.8);
        // A key written is the file's; a group's own [schedule] takes the
        // defaults for the keys it leaves out.
        let mine =
            ScenarioFile::from_toml("name = \"t\"\n[swarm]\nspeed_mps = 7.0\n", "t.toml").unwrap();
        assert_eq!(mine.swarm.speed_mps, 7.0);
        let groups = ScenarioFile::from_toml(
            "name = \"g\"\n[[groups]]\nuavs = 2\n[groups.schedule]\nquarter_s = 300.0\n\
             [[groups]]\nuavs = 2\n[groups.schedule]\nto_and_fro_crossings = 2.0\n",
            "g.toml",
        )
        .unwrap();
        let s0 = groups.groups[0].schedule.as_ref().unwrap();
        let s1 = groups.groups[1].schedule.as_ref().unwrap();
        let tf = ScheduleParams::default().to_and_fro_crossings;
        assert_eq!((s0.quarter_s, s0.to_and_fro_crossings), (Some(300.0), tf));
        assert_eq!(s1.to_and_fro_crossings, 2.0);
        // A dict (JSON) is read the same way.
        let json =
            ScenarioFile::from_json(r#"{"name": "j", "swarm": {"uavs": 3}}"#, "dict").unwrap();
        assert_eq!(json.swarm.speed_mps, 14.8);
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
