//! Tests of the verdicts of REPORT.md flip with made-up runs: one input where each claim holds, one where it does not.

use super::*;

/// Inputs under which every claim holds.
fn holding() -> Inputs {
    let mut sensed = BTreeMap::new();
    let mut t90 = BTreeMap::new();
    let mut fig12 = BTreeMap::new();
    for l in LAYOUT_NAMES {
        for (u, s, a) in ARTICLE_SENSED {
            sensed.insert((l, u, s), (a + 10.0, 5.0));
        }
        for (k, s) in THREE.iter().enumerate() {
            for u in [3u32, 6] {
                for v in [5u32, 10, 15, 20] {
                    let time = 9000.0 / f64::from(v) + 100.0 * (2.0 - k as f64) + f64::from(u);
                    t90.insert(
                        (l, u, *s, v),
                        T90 {
                            time: Some(time),
                            coverage: 0.95,
                        },
                    );
                }
            }
        }
        for u in [3, 6, 9, 12] {
            for s in THREE {
                fig12.insert((l, s, u), 900.0 * f64::from(u));
            }
            fig12.insert((l, Scheme::CellBased, u), 800.0 * f64::from(u));
        }
    }
    let coverage = LAYOUT_NAMES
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
                    t90: a + 1.5,
                    t180: b + 0.5,
                    switches: 9.0,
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
        fig11_duration: 19200.0,
        seeds: 5,
        coverage,
        safety: Safety {
            runs: 48,
            max_turn_ratio: 1.0,
            ..Safety::default()
        },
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
        .map(|c| c.verdicts.iter().map(|v| v.2).collect())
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

fn t90(i: &mut Inputs, l: usize, u: u32, s: Scheme, v: u32) -> &mut T90 {
    i.t90.get_mut(&(LAYOUT_NAMES[l], u, s, v)).unwrap()
}

#[test]
fn each_verdict_flips_on_the_input_it_judges() {
    let two = LAYOUT_NAMES[0];
    let five = LAYOUT_NAMES[1];
    flips(1, 0, |i| i.safety.collisions = 1);
    flips(1, 0, |i| i.safety.incursions = 2);
    flips(1, 1, |i| i.safety.max_turn_ratio = 1.01);
    flips(2, 0, |i| i.coverage[3].coverage = [0.5, 0.49, 0.99]);
    flips(2, 1, |i| i.coverage[1].coverage[1] = 0.3);
    // Rc 100 m, two obstacles: composite with 3 (0.93) below to-and-fro with 6.
    // Rc 100 m, two obstacles: composite with 3 below to-and-fro with 6, each row still in order.
    flips(2, 2, |i| {
        i.coverage[2].coverage = [0.1, 0.2, 0.3];
        i.coverage[3].coverage = [0.4, 0.5, 0.6];
    });
    // Quarter below to-and-fro with 6 UAVs, two obstacles, both still within 5 %.
    flips(3, 0, |i| {
        i.sensed.insert((two, 6, Scheme::Quarter), (116_000.0, 1.0));
        i.sensed
            .insert((two, 6, Scheme::ToAndFro), (116_500.0, 1.0));
    });
    flips(3, 1, |i| {
        i.sensed.insert((two, 3, Scheme::ToAndFro), (49_000.0, 1.0));
    });
    flips(3, 2, |i| {
        i.sensed.insert((five, 3, Scheme::Quarter), (70_000.0, 1.0));
    });
    flips(3, 3, |i| {
        i.sensed
            .insert((five, 3, Scheme::ToAndFro), (114_000.0, 1.0));
        i.sensed
            .insert((five, 3, Scheme::Quarter), (115_000.0, 1.0));
        i.sensed
            .insert((five, 3, Scheme::Composite), (130_000.0, 1.0));
    });
    // Slower at 15 m/s than at 10, still reached and still slower than composite.
    flips(4, 1, |i| {
        t90(i, 0, 6, Scheme::ToAndFro, 15).time = Some(1200.0);
    });
    flips(4, 2, |i| {
        t90(i, 0, 6, Scheme::Composite, 15).time = Some(800.0);
    });
    flips(4, 3, |i| {
        t90(i, 1, 3, Scheme::Composite, 10).time = Some(1000.0);
    });
    flips(5, 0, |i| {
        i.fig12.insert((five, Scheme::CellBased, 9), 1.0e6);
    });
    flips(6, 0, |i| {
        let t = i.turns.get_mut(&Scheme::ToAndFro).unwrap();
        t.t90 = 9.0;
        t.t180 = 8.0;
    });
    flips(6, 1, |i| {
        i.turns.get_mut(&Scheme::Quarter).unwrap().t90 = 15.5
    });
    flips(6, 1, |i| {
        i.turns.get_mut(&Scheme::Composite).unwrap().t180 = 1.9
    });
    flips(7, 0, |i| i.robustness[1].collisions = 1);
}

#[test]
fn a_never_reached_cell_fails_every_part_that_needs_its_time() {
    let mut i = holding();
    let c = t90(&mut i, 1, 3, Scheme::ToAndFro, 20);
    c.time = None;
    c.coverage = 0.87;
    let v = &verdicts(&i)[3];
    assert_eq!(v, &vec![false, false, true, false], "{v:?}");
    let text = time_to_90(&i).text;
    assert!(
        text.contains("Not reached within 19200 s (1 of the 48 cells): to-and-fro, five obstacles, 3 UAVs, 20 m/s."),
        "{text}"
    );
    assert!(text.contains("never (87 %)"), "{text}");
}

#[test]
fn sentences_follow_the_numbers() {
    let i = holding();
    assert!(
        time_to_90(&i)
            .text
            .contains("Every scheme reached 90 % at every speed.")
    );
    let text = sensed_order(&holding()).text;
    assert!(
        text.contains(
            "two obstacles, 6 UAVs: composite (124460 m²) > quarter (119850 m²) > to-and-fro (112010 m²)."
        ),
        "{text}"
    );
    let mut off = holding();
    off.sensed
        .insert((LAYOUT_NAMES[0], 3, Scheme::ToAndFro), (55_000.0, 1.0));
    let text = sensed_order(&off).text;
    assert!(!text.contains("Outside 5 %"), "{text}");
    off.sensed
        .insert((LAYOUT_NAMES[0], 3, Scheme::ToAndFro), (56_000.0, 1.0));
    let text = sensed_order(&off).text;
    assert!(
        text.contains("Outside 5 %: to-and-fro with 3 UAVs +6.7 %."),
        "{text}"
    );
    assert!(
        collision_free(&holding())
            .text
            .contains("over all 48 runs of the three schemes in this report")
    );
}

#[test]
fn the_side_by_side_table_marks_roles_and_counts_held_out_parts() {
    let good = holding();
    let mut bad = holding();
    bad.safety.collisions = 3;
    bad.fig12
        .insert((LAYOUT_NAMES[0], Scheme::CellBased, 3), 1.0e9);
    bad.turns.get_mut(&Scheme::Quarter).unwrap().t90 = 30.0;
    bad.robustness[0].collisions = 1;
    let sbs = side_by_side(&["a", "b"], &[good.clone(), bad]);
    let (table, held) = (&sbs.table, &sbs.held);
    let parts: usize = all(&holding())
        .iter()
        .flat_map(|c| c.verdicts.iter())
        .filter(|v| v.1 == Role::Holdout)
        .count();
    assert_eq!(sbs.parts, parts);
    assert_eq!(held, &vec![parts, parts - 3], "{table}");
    assert!(
        table.contains("| 1. collision-free paths within the turn radius | no collision, no incursion | held out | holds | **no** |"),
        "{table}"
    );
    assert!(
        table.contains("| 6. turns per UAV (l.74) | each count within ±2 | fit | holds | **no** |"),
        "{table}"
    );
    assert!(sbs.nowhere.is_empty(), "{:?}", sbs.nowhere);
    // A part that fails under both profiles is named as holding under none.
    let mut worse = good.clone();
    worse.robustness[1].collisions = 2;
    let mut also = good;
    also.robustness[0].collisions = 1;
    let sbs = side_by_side(&["a", "b"], &[worse, also]);
    assert_eq!(
        sbs.nowhere,
        vec!["7. robustness to losses (introduction): a loss costs no more than flying fewer"]
    );
}
