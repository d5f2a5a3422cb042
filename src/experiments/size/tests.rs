//! Tests of target parsing, the grow-then-bisect search and the table.

use super::*;

#[test]
fn targets_parse_and_say_what_is_wrong() {
    let t: Target = "coverage>=0.9@3600".parse().unwrap();
    assert_eq!(
        (t.metric, t.at_least, t.inclusive, t.value, t.at),
        (Metric::Coverage, true, true, 0.9, Some(3600.0))
    );
    assert_eq!(t.to_string(), "coverage>=0.9@3600");
    let t: Target = "age_mean <= 600".parse().unwrap();
    assert_eq!(
        (t.metric, t.at_least, t.value, t.at),
        (Metric::AgeMean, false, 600.0, None)
    );
    assert!(t.met_by(600.0) && !t.met_by(600.1));
    let t: Target = "coverage>90%".parse().unwrap();
    assert!(t.met_by(0.91) && !t.met_by(0.9));
    for (bad, why) in [
        ("coverage=0.9", "no comparison"),
        ("speed>=3", "unknown metric `speed`"),
        ("coverage>=lots", "`lots` is not a number"),
        ("coverage>=0.9@soon", "`soon` is not a time"),
        ("time_to_90<=100@50", "a figure of the whole run"),
        ("coverage>=0.9@-5", "not a positive time"),
    ] {
        let e = bad.parse::<Target>().unwrap_err();
        assert!(
            e.starts_with(&format!("`{bad}` is not a target")) && e.contains(why),
            "{e}"
        );
    }
}

#[test]
fn a_share_of_the_seeds_may_be_asked_for() {
    let mut s = Sizing {
        file: surveil_core::scenario::builtin::default_file(),
        source: "t".into(),
        target: "coverage>=0.5".parse().unwrap(),
        seeds: vec![1, 2, 3, 4, 5],
        share: 1.0,
        min: 1,
        max: 8,
    };
    let values = vec![0.6, 0.7, 0.4, 0.8, 0.9];
    assert!(!s.row(3, values.clone()).meets);
    s.share = 0.8;
    let r = s.row(3, values);
    assert!(r.meets && r.met == 4);
    assert!(!s.row(3, vec![0.6, 0.4, 0.4, 0.8, 0.9]).meets);
}
