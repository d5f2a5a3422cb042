//! REPORT.md's table of the fitted parameters: each one's value under each
//! profile flown, the range the calibration searched
//! (`scenarios/studies/article.toml`), and the article's words that leave it
//! open (docs/MODEL.md §9a).

use super::Flown;
use crate::experiments::calibrate::CalibrationFile;

/// The calibration whose parameters the table lists.
const SPEC: &str = include_str!("../../../scenarios/studies/article.toml");

/// The words of the article that leave each fitted parameter open.
const WORDS: &[(&str, &str)] = &[
    (
        "schedule.to_and_fro_goal",
        "\"the orientation is set toward one side of the ROI\" (Tradition to-and-fro scheme): a side, not a point on it",
    ),
    (
        "schedule.quarter_goal",
        "\"the orientation of attractive potential field is altered toward the side c\" (Quarter scheme): a side, not a point on it",
    ),
    (
        "schedule.composite_goal",
        "\"the attractive goal is randomly located in any position of the corresponding side\" (Composite scheme): one point for the swarm, or one each",
    ),
    (
        "fields.formation_law",
        "\"to maintain the distances between UAVs neither too close nor too far\" (l.89); equation (5) is lost",
    ),
    (
        "swarm.speed_mps",
        "\"we also change the velocities of UAVs from 5 to 20 m/s\" (l.86): no speed is stated for the other figures; Table 1 is lost",
    ),
    (
        "schedule.to_and_fro_crossings",
        "\"we alter the orientation periodically\" (Tradition to-and-fro scheme); the interval was in the lost Table 1",
    ),
    (
        "schedule.quarter_crossings",
        "\"when the UAV flies for a predefined interval t1\" (Quarter scheme); Table 1 is lost",
    ),
    (
        "schedule.composite_quarter_crossings",
        "\"t1, t2, t3, t4, t5, and t6 are the intervals of alteration\" (Composite scheme), t1..t4 its quarter period; Table 1 is lost",
    ),
    (
        "schedule.composite_to_and_fro_crossings",
        "the same words, t5 and t6 its to-and-fro period",
    ),
    (
        "fields.formation_gain",
        "\"the force of draw is generated to make the UAVs fly toward the others\" (Formation potential field); its gain is lost with equation (5)",
    ),
    (
        "fields.formation_radius_m",
        "\"neither too close nor too far\" (l.89): the distance is not given",
    ),
    (
        "fields.goal_gain",
        "\"we only artificially alter the orientation … rather than the magnitude\" (Alterable potential field method): the magnitude is not given",
    ),
];

/// The value of `section.key` under `f`, on the default scenario.
fn value(f: &Flown, key: &str) -> String {
    let (section, name) = key.split_once('.').unwrap_or((key, ""));
    surveil_core::scenario::builtin::file(surveil_core::scenario::builtin::DEFAULT)
        .and_then(|b| f.profile.apply(&b))
        .ok()
        .and_then(|file| toml::Table::try_from(&file).ok())
        .and_then(|t| t.get(section).and_then(|s| s.get(name)).cloned())
        .map_or("—".into(), |v| match v {
            toml::Value::String(s) => format!("`{s}`"),
            v => v.to_string(),
        })
}

/// The section: a row per fitted parameter.
pub(super) fn section(flown: &[Flown]) -> String {
    let Ok(spec) = toml::from_str::<CalibrationFile>(SPEC) else {
        return String::new();
    };
    let mut out = String::from(
        "## The fitted parameters\n\n\
         What `surveil calibrate scenarios/studies/article.toml` searched (a categorical \
         parameter: each value a search of its own), each one's value under each profile, and \
         the article's words that leave it open (docs/MODEL.md §9a). The fitted numbers are \
         kept to three significant digits: every evaluation flew them so.\n\n| parameter | \
         searched |",
    );
    for f in flown {
        out += &format!(" `{}` |", f.name);
    }
    out += " the words that leave it open |\n|---|---|";
    out += &"---:|".repeat(flown.len());
    out += "---|\n";
    for p in &spec.parameters {
        let range = match (&p.values, p.lo, p.hi) {
            (Some(v), _, _) => v.join(", "),
            (None, Some(lo), Some(hi)) => {
                format!("{lo} – {hi}{}", if p.log { " (log)" } else { "" })
            }
            _ => String::new(),
        };
        let words = WORDS
            .iter()
            .find(|(k, _)| *k == p.key)
            .map_or("", |(_, w)| *w);
        out += &format!("| `{}` | {range} |", p.key);
        for f in flown {
            out += &format!(" {} |", value(f, &p.key));
        }
        out += &format!(" {words} |\n");
    }
    out + "\n"
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_fitted_parameter_has_its_words() {
        let spec: super::CalibrationFile = toml::from_str(super::SPEC).unwrap();
        for p in &spec.parameters {
            assert!(
                super::WORDS
                    .iter()
                    .any(|(k, w)| *k == p.key && !w.is_empty()),
                "{} has no words in REPORT.md's table",
                p.key
            );
        }
    }
}
