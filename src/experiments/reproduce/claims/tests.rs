//! Tests of the verdicts of REPORT.md flip with made-up runs: one input where each claim holds, one where it does not.

use super::*;

/// Inputs under which every claim holds.
fn holding() -> Inputs {
    let mut sensed = BTreeMap::new();
    let mut t90 = BTreeMap::new();
    let mut fig12 = BTreeMap::new();
    for (k, s) in THREE.iter().enumerate() {
        for u in [3, 6] {
            sensed.insert((u, *s), (1000.0 * (k as f64 + 1.0) + f64::from(u), 5.0));
        }
        for v in [5, 10, 15, 20] {
            t90.insert(
                (*s, v),
                Some(9000.0 / f64::from(v) + 100.0 * (2.0 - k as f64)),
            );
        }
    }
    for u in [3, 6, 9, 12] {
        for s in THREE {
            fig12.insert((s, u), 900.0 * f64::from(u));
        }
        fig12.insert((Scheme::CellBased, u), 800.0 * f64::from(u));
    }
    let coverage = ["two obstacles", "five obstacles"]
        .iter()
        .flat_map(|l| {
            [70.0, 100.0].into_iter().flat_map(move |rc| {
                [3u32, 6].into_iter().map(move |uavs| CoverageRow {
                    layout: l,
                    rc,
                    uavs,
                    coverage: [0.2, 0.4, 0.9].map(|c| c + 0.01 * f64::from(uavs)),
                })
            })
        })
        .collect();
    let turns = ARTICLE_TURNS
        .iter()
        .map(|&(s, a, b)| {
            (
                s,
                Turns {
                    t90: a,
                    t180: b,
                    switches: model_switches(s, 4800.0),
                },
            )
        })
        .collect();
    let robustness = vec![
        Robust {
            lost: 1,
            coverage: [0.95, 0.95],
            age_after: [800.0, 800.0],
            collisions: 0,
        },
        Robust {
            lost: 2,
            coverage: [0.93, 0.935],
            age_after: [1000.0, 1040.0],
            collisions: 0,
        },
    ];
    Inputs {
        duration: 4800.0,
        seeds: 5,
        coverage,
        safety: (48, 0, 0),
        sensed,
        t90,
        fig12,
        turns,
        robustness,
        loss_at: 1200.0,
    }
}

fn verdicts(i: &Inputs) -> Vec<Vec<bool>> {
    all(i)
        .iter()
        .map(|c| c.verdicts.iter().map(|v| v.1).collect())
        .collect()
}

#[test]
fn every_verdict_holds_on_holding_inputs() {
    for (n, v) in verdicts(&holding()).iter().enumerate() {
        assert!(v.iter().all(|&ok| ok), "claim {}: {v:?}", n + 1);
    }
    assert!(!section(&holding()).contains("does not hold"));
}

/// Changes one number of the holding inputs and checks that exactly the
/// named verdict of claim `claim` flips.
fn flips(claim: usize, part: usize, edit: impl FnOnce(&mut Inputs)) {
    let mut i = holding();
    edit(&mut i);
    let v = verdicts(&i);
    for (n, parts) in v.iter().enumerate() {
        for (k, ok) in parts.iter().enumerate() {
            assert_eq!(
                *ok,
                !(n == claim - 1 && k == part),
                "claim {}, part {k}: {v:?}",
                n + 1
            );
        }
    }
    assert!(all(&i)[claim - 1].text.contains("**does not hold**"));
}

#[test]
fn each_verdict_flips_on_the_input_it_judges() {
    flips(1, 0, |i| i.safety.1 = 1);
    flips(1, 0, |i| i.safety.2 = 2);
    flips(2, 0, |i| i.coverage[3].coverage = [0.5, 0.49, 0.99]);
    flips(2, 1, |i| i.coverage[1].coverage[1] = 0.3);
    flips(3, 0, |i| {
        i.sensed.insert((6, Scheme::ToAndFro), (9999.0, 1.0));
    });
    flips(3, 1, |i| {
        i.sensed.insert((3, Scheme::Quarter), (3500.0, 1.0));
    });
    flips(4, 0, |i| {
        i.t90.insert((Scheme::Composite, 15), Some(950.0));
        i.t90.insert((Scheme::ToAndFro, 15), None);
        i.t90.insert((Scheme::Quarter, 15), None);
    });
    flips(4, 1, |i| {
        i.t90.insert((Scheme::Quarter, 15), Some(10.0));
    });
    flips(5, 0, |i| {
        i.fig12.insert((Scheme::CellBased, 9), 1.0e6);
    });
    flips(6, 0, |i| {
        i.turns.get_mut(&Scheme::ToAndFro).unwrap().t90 = 20.0;
        i.turns.get_mut(&Scheme::ToAndFro).unwrap().t180 = 4.0;
        i.turns.get_mut(&Scheme::ToAndFro).unwrap().switches = 24.0 / (8.5 / 25.0);
    });
    flips(6, 1, |i| {
        i.turns.get_mut(&Scheme::Quarter).unwrap().t90 = 60.0
    });
}

#[test]
fn sentences_follow_the_numbers() {
    let mut i = holding();
    assert!(
        time_to_90(&i)
            .text
            .contains("Every scheme reached 90 % at every speed.")
    );
    i.t90.insert((Scheme::Quarter, 5), None);
    i.duration = 300.0;
    let text = time_to_90(&i).text;
    assert!(
        text.contains("Not every run reached 90 % within 300 s: quarter at 5 m/s."),
        "{text}"
    );
    let text = sensed_order(&holding()).text;
    assert!(
        text.contains(
            "With 6 UAVs: composite (3006 m²) > quarter (2006 m²) > to-and-fro (1006 m²)."
        ),
        "{text}"
    );
    assert!(
        collision_free(&holding())
            .text
            .contains("over the 48 runs of Figures 8–9")
    );
}

#[test]
fn model_switches_follow_the_default_intervals() {
    // 185 s legs: 25 whole legs in 4800 s; 130 s: 36; composite's 890 s cycle: 5 cycles and 2 legs.
    assert_eq!(model_switches(Scheme::ToAndFro, 4800.0), 25.0);
    assert_eq!(model_switches(Scheme::Quarter, 4800.0), 36.0);
    assert_eq!(model_switches(Scheme::Composite, 4800.0), 32.0);
}
