//! `surveil reproduce --quick` writes every figure, CSV and the report.

use crate::common;

#[test]
fn quick_reproduce_writes_every_figure_csv_and_the_report() {
    let dir = common::tmp("reproduce");
    common::surveil(&dir, &["reproduce", "--quick", "-q", "--out", "."]);
    for name in [
        "fig8_coverage_two-obstacles_rc70.png",
        "fig8_coverage_two-obstacles_rc100.png",
        "fig9_coverage_five-obstacles_rc70.png",
        "fig9_coverage_five-obstacles_rc100.png",
        "fig10_sensed_area.png",
        "fig11_time_to_90.png",
        "fig12_vs_cell_based.png",
        "robustness_coverage.png",
        "robustness_age.png",
    ] {
        let bytes = std::fs::read(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(
            bytes.starts_with(b"\x89PNG") && bytes.len() > 10_000,
            "{name}"
        );
    }
    for (name, header) in [
        ("fig8_9_coverage.csv", "layout,rc_m,uavs,scheme,t_s"),
        ("fig10_sensed_area.csv", "uavs,scheme,t_s"),
        ("fig11_time_to_90.csv", "speed_mps,scheme"),
        ("fig12_vs_cell_based.csv", "uavs,scheme"),
        ("turns.csv", "scheme,"),
        ("robustness.csv", "run,t_s,coverage_mean"),
    ] {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(text.starts_with(header), "{name}");
        assert!(text.lines().count() > 3, "{name}");
    }
    let report = std::fs::read_to_string(dir.join("REPORT.md")).unwrap();
    for claim in 1..=7 {
        assert!(
            report.contains(&format!("\n{claim}. *")),
            "claim {claim} missing"
        );
    }
    // The header says what was flown: --quick is 300 s and one seed.
    assert!(
        report.contains("runs of 300 s each; composite over 1 seed(s)"),
        "{report}"
    );
    assert!(!report.contains("4800 s each"));
    // Claim 1 sums the 24 runs of Figures 8–9 (2 × 2 × 2 × 3, one seed), not every 10 m/s run.
    assert!(
        report.contains("over the 24 runs of Figures 8–9"),
        "{report}"
    );
    // Every claim has a verdict (the verdicts themselves are tested on
    // made-up inputs in src/experiments/reproduce/claims.rs, both ways).
    let verdicts =
        report.matches("**holds**").count() + report.matches("**does not hold**").count();
    assert_eq!(verdicts, 1 + 2 + 2 + 2 + 1 + 2 + 1, "{report}");
    // The losses happen at a quarter of the run: 75 s of --quick's 300.
    assert!(report.contains("lose 1 or 2 at 75 s"), "{report}");
}
