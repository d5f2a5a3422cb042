//! `surveil reproduce --quick` writes every figure and CSV under both
//! profiles, and the report that judges each claim under each side by side.

use crate::common;

#[test]
fn quick_reproduce_writes_every_figure_csv_and_the_report() {
    let dir = common::tmp("reproduce");
    std::fs::write(
        dir.join("mine.toml"),
        "[schedule]\nto_and_fro_goal = \"per-uav\"\n",
    )
    .unwrap();
    common::surveil(
        &dir,
        &[
            "reproduce",
            "--quick",
            "-q",
            "--out",
            ".",
            "--params",
            "mine.toml",
        ],
    );
    for profile in ["reconstruction", "mine"] {
        let sub = dir.join(profile);
        for name in [
            "fig8_coverage_two-obstacles_rc70.png",
            "fig8_coverage_five-obstacles_rc70.png",
            "fig9_coverage_two-obstacles_rc100.png",
            "fig9_coverage_five-obstacles_rc100.png",
            "fig10_sensed_area_two-obstacles.png",
            "fig10_sensed_area_five-obstacles.png",
            "fig11_time_to_90_two-obstacles.png",
            "fig11_time_to_90_five-obstacles.png",
            "fig12_vs_cell_based_two-obstacles.png",
            "fig12_vs_cell_based_five-obstacles.png",
            "robustness_coverage.png",
            "robustness_age.png",
        ] {
            let bytes = std::fs::read(sub.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(
                bytes.starts_with(b"\x89PNG") && bytes.len() > 10_000,
                "{name}"
            );
        }
        for (name, header) in [
            ("fig8_9_coverage.csv", "layout,rc_m,uavs,scheme,t_s"),
            ("fig10_sensed_area.csv", "layout,uavs,scheme,t_s"),
            ("fig11_time_to_90.csv", "layout,uavs,speed_mps,scheme"),
            ("fig12_vs_cell_based.csv", "layout,uavs,scheme"),
            ("turns.csv", "scheme,"),
            ("robustness.csv", "run,t_s,coverage_mean"),
        ] {
            let text = std::fs::read_to_string(sub.join(name)).unwrap();
            assert!(text.starts_with(header), "{name}");
            assert!(text.lines().count() > 3, "{name}");
        }
        // Figure 10 is flown at Rc 100 m on both layouts.
        let fig10 = std::fs::read_to_string(sub.join("fig10_sensed_area.csv")).unwrap();
        assert!(
            fig10.contains("\npaper-five-obstacles,6,composite,"),
            "{profile}"
        );
    }
    let report = std::fs::read_to_string(dir.join("REPORT.md")).unwrap();
    // Each profile's paragraphs: seven claims each.
    for profile in ["reconstruction", "mine"] {
        let section = report
            .split(&format!("## The claims under `{profile}`\n"))
            .nth(1)
            .unwrap_or_else(|| panic!("no section for {profile}"));
        for claim in 1..=7 {
            assert!(
                section.contains(&format!("\n{claim}. *")),
                "{profile}: claim {claim} missing"
            );
        }
    }
    // The header says what was flown: --quick is 300 s and one seed;
    // Figure 11 four times as long, and Figure 10 at Rc 100 m.
    assert!(
        report.contains("runs under 2 profiles (`reconstruction` and `mine`"),
        "{report}"
    );
    assert!(report.contains("composite over 1 seed(s)"), "{report}");
    // Each profile's cruise speed is stated (the file sets none: the default
    // profile's, which the built-in scenario flies).
    let v = surveil_core::scenario::builtin::default_file()
        .swarm
        .speed_mps;
    assert!(
        report.contains(&format!("`reconstruction` 10 m/s, `mine` {v} m/s")),
        "{report}"
    );
    // The fitted parameters' table: each one's range and words.
    assert!(report.contains("## The fitted parameters"), "{report}");
    assert!(
        report.contains("| `schedule.composite_quarter_crossings` | 0.4 – 3 |"),
        "{report}"
    );
    assert!(report.contains("runs of 1200 s (4 × 300 s"), "{report}");
    assert!(
        report.contains("3 and 6 UAVs, v, 300 s, Rc = 100 m: six disks"),
        "{report}"
    );
    // The table: every part once, with its role and a verdict per profile.
    let rows: Vec<&str> = report
        .lines()
        .filter(|l| l.starts_with("| ") && (l.contains("| fit |") || l.contains("| held out |")))
        .collect();
    assert_eq!(rows.len(), 17, "{report}");
    for r in &rows {
        assert_eq!(
            r.matches("holds").count() + r.matches("**no**").count(),
            2,
            "{r}"
        );
    }
    // Every part of every claim has a verdict in each profile's paragraphs.
    let verdicts =
        report.matches("**holds**").count() + report.matches("**does not hold**").count();
    assert_eq!(verdicts, 2 * 17, "{report}");
    // The runs count every profile's: 100 configurations-and-seeds each at one seed.
    let runs: usize = report
        .split(" runs under")
        .next()
        .and_then(|h| h.rsplit('\n').next())
        .and_then(|n| n.trim().parse().ok())
        .unwrap_or(0);
    assert_eq!(runs, 2 * 100, "{report}");
    // The parts no profile holds are named, and the specification's evidence quoted.
    assert!(report.contains("Under no profile flown here: "), "{report}");
    assert!(
        report.contains("## What no profile reproduces (quoted from docs/MODEL.md §8a")
            && report.contains("The turn counts within ±2"),
        "{report}"
    );
    // The losses happen at a quarter of the run: 75 s of --quick's 300.
    assert!(report.contains("lose 1 or 2 at 75 s"), "{report}");
    beyond_the_article(&dir, &report);
    // The envelope of the claim: --quick flies its corners (3 schemes, still
    // air and 12 m/s, severe turbulence, perfect and the worst links).
    let at = report
        .find("## The envelope of the claim (beyond the article)")
        .unwrap_or_else(|| panic!("no envelope: {report}"));
    let envelope = &report[at..];
    assert!(envelope.contains("24 cells, 24 runs."), "{envelope}");
    for scheme in ["to-and-fro", "quarter", "composite"] {
        assert!(
            envelope.contains(&format!("| {scheme} | failure |")),
            "{envelope}"
        );
    }
    let csv = std::fs::read_to_string(dir.join("envelope.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 24, "{csv}");
    assert!(dir.join("envelope.png").exists());
}

/// The age-seeking section: a table per profile (also its CSV), and a
/// verdict against composite that its own table's numbers give.
fn beyond_the_article(dir: &std::path::Path, report: &str) {
    assert!(
        report.contains("## Beyond the article: age-seeking"),
        "{report}"
    );
    for profile in ["reconstruction", "mine"] {
        let head = format!("### Under `{profile}`");
        let at = report
            .find(&head)
            .unwrap_or_else(|| panic!("{head}: {report}"));
        let section = &report[at..];
        let verdict = section
            .lines()
            .find(|l| l.starts_with("Age-seeking against composite"))
            .unwrap();
        let csv = std::fs::read_to_string(dir.join(profile).join("beyond.csv")).unwrap();
        let rows: Vec<Vec<String>> = csv
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect();
        assert_eq!(rows.len(), 2 * 2 * 4, "{csv}");
        let mean = |cell: &str| -> f64 { cell.split(" ± ").next().unwrap().parse().unwrap() };
        // No scheme's mean age is under the bound (docs/MODEL.md §9c).
        for r in rows.iter().filter(|r| r[2] == "mean age / bound") {
            for cell in &r[3..] {
                assert!(mean(cell) >= 1.0, "{r:?}");
            }
        }
        for (metric, lower_wins) in [
            ("mean age (s)", true),
            ("mean age / bound", true),
            ("coverage", false),
        ] {
            let wins = rows
                .iter()
                .filter(|r| r[2] == metric)
                .filter(|r| {
                    let (composite, ours) = (mean(&r[5]), mean(&r[6]));
                    if lower_wins {
                        ours < composite
                    } else {
                        ours > composite
                    }
                })
                .count();
            let better = if lower_wins { "lower" } else { "higher" };
            assert!(
                verdict.contains(&format!("{metric} {better} in {wins} of 4")),
                "{verdict} / {csv}"
            );
        }
        assert!(
            verdict.contains("Its 4 runs had 0 collision(s)"),
            "{verdict}"
        );
    }
}

#[test]
fn reproduce_rejects_reconstruction_as_the_other_profile_and_a_missing_one() {
    let dir = common::tmp("reproduce-bad");
    for (arg, want) in [
        ("reconstruction", "reconstruction is flown anyway"),
        ("nope.toml", "no such file, nor a built-in profile"),
    ] {
        let out = common::output(&dir, &["reproduce", "--quick", "--params", arg]);
        assert_eq!(out.status.code(), Some(1), "{arg}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(want), "{arg}: {err}");
    }
}
