//! The built-in scenarios: the files of `scenarios/`, compiled into the binary.

use super::{Scenario, ScenarioError, ScenarioFile};

/// Name of the default scenario.
pub const DEFAULT: &str = "paper-two-obstacles";

macro_rules! builtin {
    ($($name:literal),* $(,)?) => {
        &[$(($name, include_str!(concat!("../../scenarios/", $name, ".toml")))),*]
    };
}

/// (name, TOML text) of every built-in scenario.
pub const BUILTIN: &[(&str, &str)] = builtin![
    "paper-two-obstacles",
    "paper-five-obstacles",
    "debug-narrow-gap",
    "debug-u-trap",
    "debug-head-on",
    "debug-dense",
    "stress-10k",
];

/// The TOML text of a built-in scenario.
pub fn text(name: &str) -> Option<&'static str> {
    BUILTIN.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// Names of the built-in scenarios, comma separated.
pub fn names() -> String {
    BUILTIN
        .iter()
        .map(|(n, _)| *n)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A built-in scenario's file form.
pub fn file(name: &str) -> Result<ScenarioFile, ScenarioError> {
    let text = text(name).ok_or_else(|| ScenarioError::Unknown {
        name: name.into(),
        known: names(),
    })?;
    ScenarioFile::from_toml(text, name)
}

/// A built-in scenario, validated.
pub fn scenario(name: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_file(&file(name)?, name)
}

/// The default scenario's file form (the built-in files are checked by the tests).
pub fn default_file() -> ScenarioFile {
    file(DEFAULT).unwrap_or_else(|_| {
        ScenarioFile::from_toml("name = \"default\"", DEFAULT).unwrap_or_else(|_| unreachable!())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_validates() {
        for (name, _) in BUILTIN {
            let s = scenario(name).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(s.name, *name);
        }
    }

    #[test]
    fn paper_layouts_are_exactly_model_section_7() {
        let two = scenario("paper-two-obstacles").unwrap();
        assert_eq!(two.world.obstacles.len(), 2);
        assert_eq!(two.world.obstacles[0].name, "centre-rect");
        let five = scenario("paper-five-obstacles").unwrap();
        let names: Vec<&str> = five
            .world
            .obstacles
            .iter()
            .map(|o| o.name.as_str())
            .collect();
        assert_eq!(
            names,
            [
                "centre-L",
                "sw-pentagon",
                "se-triangle",
                "ne-hexagon",
                "nw-rect"
            ]
        );
        assert!(
            five.world.obstacles[0].pieces.len() >= 2,
            "the L is split into convex pieces"
        );
        assert_eq!(five.world.obstacles[3].vertices.len(), 6);
        assert_eq!(five.uavs, 6);
        assert_eq!(five.duration, 4800.0);
    }
}
