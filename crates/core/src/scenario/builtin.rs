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
    "incident-loss",
    "incident-no-fly",
    "stress-10k",
    "stress-100k",
    "hills",
    "city",
    "debug-ridge",
    "paper-two-obstacles-3d",
    "watch-24h",
    "watch-two-bases",
    "debug-stale-links",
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

/// The default scenario's file form.
pub fn default_file() -> ScenarioFile {
    // The built-in files are compiled in and parsed by `every_builtin_validates`.
    file(DEFAULT).unwrap_or_else(|e| panic!("the built-in default does not parse: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::named::Named;

    #[test]
    fn every_builtin_validates() {
        for (name, _) in BUILTIN {
            let s = scenario(name).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(s.name, *name);
        }
    }

    /// docs/MODEL.md §7's layouts, copied from its text.
    const TWO: [(&str, &[[f64; 2]]); 2] = [
        (
            "centre-rect",
            &[
                [931.1, 889.4],
                [1138.9, 1009.4],
                [1068.9, 1130.6],
                [861.1, 1010.6],
            ],
        ),
        (
            "sw-pentagon",
            &[
                [430.0, 440.0],
                [580.0, 405.0],
                [630.0, 520.0],
                [530.0, 595.0],
                [440.0, 560.0],
            ],
        ),
    ];
    const FIVE: [(&str, &[[f64; 2]]); 5] = [
        (
            "centre-L",
            &[
                [900.0, 900.0],
                [1100.0, 900.0],
                [1100.0, 980.0],
                [980.0, 980.0],
                [980.0, 1100.0],
                [900.0, 1100.0],
            ],
        ),
        TWO[1],
        (
            "se-triangle",
            &[[1380.0, 430.0], [1600.0, 470.0], [1470.0, 640.0]],
        ),
        (
            "ne-hexagon",
            &[
                [1601.4, 1527.2],
                [1527.2, 1601.4],
                [1425.8, 1574.2],
                [1398.6, 1472.8],
                [1472.8, 1398.6],
                [1574.2, 1425.8],
            ],
        ),
        (
            "nw-rect",
            &[
                [381.2, 1502.1],
                [561.4, 1375.9],
                [618.8, 1457.9],
                [438.6, 1584.1],
            ],
        ),
    ];

    #[test]
    fn paper_layouts_are_exactly_model_section_7() {
        for (name, layout) in [
            ("paper-two-obstacles", &TWO[..]),
            ("paper-five-obstacles", &FIVE[..]),
        ] {
            let f = file(name).unwrap();
            assert_eq!(f.obstacles.len(), layout.len(), "{name}");
            for (o, (want_name, want)) in f.obstacles.iter().zip(layout) {
                assert_eq!(o.name, *want_name, "{name}");
                assert_eq!(o.vertices, *want, "{name}: {want_name}");
            }
            let s = scenario(name).unwrap();
            assert_eq!(
                (s.uavs(), s.duration, s.scheme.name()),
                (6, 4800.0, "composite")
            );
            assert_eq!((s.world.roi.width, s.world.roi.height), (2000.0, 2000.0));
            assert_eq!(s.world.entry, crate::world::Side::West);
            // The line abreast: 10 m inside the west side, R_safe apart, UAV 0 at the south end.
            let ys: Vec<f64> = s.starts.iter().map(|u| u.y).collect();
            assert_eq!(ys, [625.0, 775.0, 925.0, 1075.0, 1225.0, 1375.0]);
            assert!(
                s.starts
                    .iter()
                    .all(|u| u.x == 10.0 && u.theta == 0.0 && u.v == s.dynamics.cruise_speed)
            );
        }
        let five = scenario("paper-five-obstacles").unwrap();
        assert!(
            five.world.obstacles[0].pieces.len() >= 2,
            "the L is split into convex pieces"
        );
    }
}
