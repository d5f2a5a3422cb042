//! The twelve paper configurations (docs/MODEL.md §7–8): three schemes × 3 and 6 UAVs
//! × two and five obstacles, 4800 s each, under each built-in profile of the
//! paper (`reconstruction`, and `article`, the default): collision-free, no incursion, a
//! quiet event log, and every metric (the event counts among them; the
//! timing keys left out, [`TIMING_KEYS`]) equal, bit for bit, to the insta
//! snapshots in `snapshots/` (so a refactor that changes a result fails
//! here). A change of the model itself is re-pinned with `cargo insta review`
//! (or `INSTA_UPDATE=always cargo test`, then a look at the diff), said in
//! its commit. The turn bound, measured from the ground track, is `dynamics`'s.

use crate::common;

use surveil_core::Simulation;
use surveil_core::metrics::TIMING_KEYS;
use surveil_core::scenario::profile::Profile;

/// The twelve runs' summaries under the built-in profile `profile`.
pub fn paper_runs(profile: &str) -> Vec<surveil_core::Summary> {
    let profile = Profile::builtin(profile).unwrap().unwrap();
    let mut out = Vec::new();
    for layout in ["paper-two-obstacles", "paper-five-obstacles"] {
        for uavs in [3u32, 6] {
            for scheme in ["to-and-fro", "quarter", "composite"] {
                let mut f = profile.apply(&common::file(layout, |_| {})).unwrap();
                f.scheme = surveil_core::named::Named::parse(scheme).unwrap();
                f.swarm.uavs = Some(uavs);
                let sc = surveil_core::Scenario::from_file(&f, layout).unwrap();
                let mut sim = Simulation::new(&sc);
                sim.run_to_end();
                out.push(sim.summary());
            }
        }
    }
    out
}

#[test]
fn twelve_paper_configurations_are_safe_and_keep_their_metrics_under_the_reconstruction() {
    check("reconstruction");
}

#[test]
fn twelve_paper_configurations_are_safe_and_keep_their_metrics_under_the_article_profile() {
    check("article");
}

/// The paper's built-in scenarios fly the fitted `article` profile by
/// default (docs/MODEL.md §9a): it changes nothing in them, and
/// `reconstruction` does (back to the first reconstruction, pinned above).
#[test]
fn the_paper_built_ins_fly_the_article_profile_by_default() {
    let article = Profile::builtin("article").unwrap().unwrap();
    let recon = Profile::builtin("reconstruction").unwrap().unwrap();
    for layout in ["paper-two-obstacles", "paper-five-obstacles"] {
        let f = common::file(layout, |_| {});
        assert_eq!(article.apply(&f).unwrap(), f, "{layout}");
        assert_ne!(recon.apply(&f).unwrap(), f, "{layout}");
    }
}

fn check(profile: &str) {
    let runs = paper_runs(profile);
    let mut failures = Vec::new();
    for s in &runs {
        println!(
            "{} {} {}: coverage {:.3}, collisions {}, incursions {}, min sep {:.1}, \
             min clearance {:.1}, step ratio {:.4}, events {:?}",
            s.run.scenario,
            s.run.scheme,
            s.run.uavs,
            s.cover.coverage_final,
            s.safety.collisions,
            s.safety.incursions,
            s.safety.min_separation_m.unwrap_or(f64::NAN),
            s.safety.min_clearance_m.unwrap_or(f64::NAN),
            s.safety.max_step_turn_ratio,
            s.events
        );
        if s.safety.collisions != 0 || s.safety.incursions != 0 {
            failures.push(format!(
                "{} {} {}: unsafe",
                s.run.scenario, s.run.scheme, s.run.uavs
            ));
        }
    }
    // The event log of healthy runs is quiet: the debug events' thresholds
    // (scenarios/README.md) let at most 24 warnings through in all twelve.
    let warnings: u64 = runs
        .iter()
        .flat_map(|s| {
            ["near_miss", "stuck", "oscillation"].map(|k| s.events.get(k).copied().unwrap_or(0))
        })
        .sum();
    if warnings > 24 {
        failures.push(format!(
            "{warnings} warnings in the twelve paper runs (at most 24)"
        ));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // Every metric but the timing, pinned: the twelve runs as one JSON array.
    let results: Vec<_> = runs.iter().map(|r| r.results()).collect();
    for r in &results {
        assert!(TIMING_KEYS.iter().all(|k| r.get(k).is_none()));
    }
    let text = serde_json::to_string_pretty(&results).unwrap();
    insta::assert_snapshot!(format!("paper_runs_{profile}"), text);
}
