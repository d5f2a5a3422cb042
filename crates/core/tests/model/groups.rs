//! Groups (docs/MODEL.md §4c): one group over the whole ROI is the single
//! swarm bit for bit; two groups keep their own halves; the collision field
//! acts across groups; bad `[[groups]]` are refused with the key.

use super::common::file;
use glam::DVec2;
use surveil_core::scenario::file::{GroupFile, SplitFile};
use surveil_core::{Scenario, ScenarioFile, Simulation};

fn group(uavs: u32, region: Option<[f64; 4]>) -> GroupFile {
    GroupFile {
        name: None,
        uavs,
        region,
        entry_side: None,
        scheme: None,
        schedule: None,
    }
}

fn check(f: &ScenarioFile) -> Scenario {
    Scenario::from_file(f, "test").unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn one_group_over_the_whole_roi_is_the_single_swarm_bit_for_bit() {
    for (layout, scheme) in [
        ("paper-two-obstacles", "composite"),
        ("paper-five-obstacles", "quarter"),
        ("paper-two-obstacles", "age-seeking"),
    ] {
        let plain = file(layout, |f| {
            f.duration_s = 900.0;
            f.scheme = surveil_core::named::Named::parse(scheme).unwrap();
        });
        let mut grouped = plain.clone();
        grouped.groups = vec![group(6, None)];
        let (mut a, mut b) = (
            Simulation::new(&check(&plain)),
            Simulation::new(&check(&grouped)),
        );
        a.run_to_end();
        b.run_to_end();
        assert_eq!(a.states(), b.states(), "{layout} {scheme}");
        let (sa, mut sb) = (a.summary(), b.summary());
        assert_eq!(sb.groups.len(), 1);
        assert_eq!(sb.groups[0].coverage_final, sa.cover.coverage_final);
        sb.groups.clear();
        assert_eq!(sa, sb, "{layout} {scheme}");
    }
}

#[test]
fn two_groups_keep_their_own_halves() {
    let f = file("paper-two-obstacles", |f| {
        f.duration_s = 1800.0;
        f.scheme = surveil_core::Scheme::Quarter;
        f.obstacles.clear();
        f.roi.entry_side = surveil_core::world::Side::South;
        f.groups = vec![
            group(3, Some([0.0, 0.0, 1000.0, 2000.0])),
            group(3, Some([1000.0, 0.0, 2000.0, 2000.0])),
        ];
    });
    let sc = check(&f);
    let mut sim = Simulation::new(&sc);
    let (mut inside, mut all) = ([0u64; 2], [0u64; 2]);
    while !sim.finished() {
        sim.step();
        for (s, &g) in sim.states().iter().zip(sim.group_of()) {
            all[g] += 1;
            // A margin for the turns, which overshoot a side by a turn radius or two.
            let r = sc.groups()[g].region;
            let grown = surveil_core::world::Region {
                origin: r.origin - DVec2::splat(150.0),
                roi: surveil_core::world::Roi {
                    width: r.roi.width + 300.0,
                    height: r.roi.height + 300.0,
                },
            };
            inside[g] += u64::from(grown.contains(s.pos()));
        }
    }
    let s = sim.summary();
    for g in 0..2 {
        let share = inside[g] as f64 / all[g] as f64;
        assert!(
            share > 0.95,
            "group {g} flew {share} of its time in its half"
        );
        assert!(s.groups[g].coverage_final > 0.3, "{:?}", s.groups[g]);
    }
    // Each half's schedule is its own: the quarter legs go to its own sides.
    let goals: Vec<DVec2> = sim.schedules().iter().map(|s| s.goal()).collect();
    assert!(goals[0].x <= 1000.0 && goals[1].x >= 1000.0, "{goals:?}");
    assert_eq!(s.safety.collisions, 0);
}

#[test]
fn groups_whose_paths_cross_do_not_collide() {
    // Two groups in touching halves, each sent (fixed scheme) to a goal in the
    // other's half: they fly head on at each other across the boundary, and
    // only the collision field between groups keeps them apart (they meet and
    // hold each other off there, the fields' symmetric standoff).
    let mut f = file("paper-two-obstacles", |f| {
        f.duration_s = 400.0;
        f.scheme = surveil_core::Scheme::Fixed;
        f.obstacles.clear();
    });
    let mut west = group(3, Some([0.0, 0.0, 1000.0, 2000.0]));
    west.entry_side = Some(surveil_core::world::Side::West);
    let mut east = group(3, Some([1000.0, 0.0, 2000.0, 2000.0]));
    east.entry_side = Some(surveil_core::world::Side::East);
    let (mut sw, mut se) = (f.schedule.clone(), f.schedule.clone());
    sw.fixed_goal = Some([1600.0, 1000.0]);
    se.fixed_goal = Some([400.0, 1000.0]);
    west.schedule = Some(sw);
    east.schedule = Some(se);
    f.groups = vec![west, east];
    let sc = check(&f);
    let mut sim = Simulation::new(&sc);
    let mut closest = f64::INFINITY;
    while !sim.finished() {
        sim.step();
        let s = sim.states();
        for i in 0..3 {
            for j in 3..6 {
                closest = closest.min(s[i].pos().distance(s[j].pos()));
            }
        }
    }
    let m = sim.summary();
    assert_eq!(m.safety.collisions, 0);
    // They met: within the collision field's reach of each other, not closer
    // than the collision distance.
    assert!(
        closest < sc.fields().safe_radius_m,
        "closest {closest} m: they never met"
    );
    assert!(
        closest > sc.metrics().collide_distance_m,
        "closest {closest} m"
    );
}

/// A change to a scenario file.
type Edit = Box<dyn Fn(&mut ScenarioFile)>;

#[test]
fn bad_groups_are_refused_with_their_key() {
    let base = file("paper-two-obstacles", |f| f.swarm.uavs = None);
    let cases: Vec<(Edit, &str)> = vec![
        (
            Box::new(|f| f.groups = vec![group(0, None)]),
            "groups[0].uavs",
        ),
        (
            Box::new(|f| f.groups = vec![group(3, Some([-1.0, 0.0, 500.0, 500.0]))]),
            "groups[0].region",
        ),
        (
            Box::new(|f| f.groups = vec![group(3, Some([0.0, 0.0, 2500.0, 500.0]))]),
            "groups[0].region",
        ),
        (
            Box::new(|f| {
                f.swarm.uavs = Some(5);
                f.groups = vec![group(3, None), group(3, None)];
            }),
            "swarm.uavs",
        ),
        (
            Box::new(|f| {
                f.groups = vec![group(3, None), group(3, None)];
                f.groups[1].scheme = Some(surveil_core::Scheme::CellBased);
            }),
            "groups[1].scheme",
        ),
        (
            Box::new(|f| {
                f.groups = vec![group(3, None)];
                f.split = Some(SplitFile { groups: 2 });
            }),
            "split",
        ),
        (
            Box::new(|f| f.split = Some(SplitFile { groups: 0 })),
            "split.groups",
        ),
        (
            Box::new(|f| f.split = Some(SplitFile { groups: 7 })),
            "split.groups",
        ),
    ];
    for (edit, key) in cases {
        let mut f = base.clone();
        edit(&mut f);
        let e = Scenario::from_file(&f, "test").expect_err(key);
        assert_eq!(e.key(), Some(key), "{e}");
    }
}

#[test]
fn large_groups_fly_on_the_neighbour_grid_without_collisions() {
    // 80 UAVs: above the all-pairs limit, the formation field from the grid.
    let f = file("paper-two-obstacles", |f| {
        f.duration_s = 120.0;
        f.scheme = surveil_core::Scheme::ToAndFro;
        f.obstacles.clear();
        f.roi.width_m = 6000.0;
        f.roi.height_m = 4000.0;
        f.roi.entry_side = surveil_core::world::Side::South;
        f.swarm.start = surveil_core::scenario::starts::StartLayout::Spread;
        f.swarm.uavs = None;
        f.groups = vec![
            group(40, Some([0.0, 0.0, 3000.0, 4000.0])),
            group(40, Some([3000.0, 0.0, 6000.0, 4000.0])),
        ];
    });
    let sc = check(&f);
    assert_eq!(sc.uavs(), 80);
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    let s = sim.summary();
    assert_eq!(s.safety.collisions, 0);
    assert_eq!(s.groups.len(), 2);
    assert!(
        s.groups.iter().all(|g| g.coverage_final > 0.0),
        "{:?}",
        s.groups
    );
    // Every UAV kept to its half (a margin for the turns).
    for (u, &g) in sim.states().iter().zip(sim.group_of()) {
        let x0 = 3000.0 * g as f64;
        assert!(
            u.x > x0 - 200.0 && u.x < x0 + 3200.0,
            "group {g} UAV at x = {}",
            u.x
        );
    }
}

#[test]
fn a_split_tiles_the_roi_and_shares_the_uavs() {
    let f = file("paper-two-obstacles", |f| {
        f.swarm.uavs = Some(14);
        f.swarm.start = surveil_core::scenario::starts::StartLayout::Grid;
        f.duration_s = 300.0;
        f.split = Some(SplitFile { groups: 6 });
    });
    let sc = check(&f);
    assert_eq!(sc.groups().len(), 6);
    // 6 = 2 rows × 3 columns; 14 UAVs: 3, 3, 2, 2, 2, 2.
    let counts: Vec<usize> = sc.groups().iter().map(|g| g.uavs.len()).collect();
    assert_eq!(counts, [3, 3, 2, 2, 2, 2]);
    let area: f64 = sc
        .groups()
        .iter()
        .map(|g| g.region.roi.width * g.region.roi.height)
        .sum();
    assert!((area - 2000.0 * 2000.0).abs() < 1e-6, "{area}");
    for g in sc.groups() {
        assert!((g.region.roi.width - 2000.0 / 3.0).abs() < 1e-9);
        assert!((g.region.roi.height - 1000.0).abs() < 1e-9);
        // Each group starts on a lattice inside its own tile.
        for id in g.uavs.clone() {
            assert!(
                g.region.contains(sc.starts()[id].pos()),
                "{} UAV {id}",
                g.name
            );
        }
    }
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    let s = sim.summary();
    assert_eq!(s.safety.collisions, 0);
    assert!(
        s.groups.iter().all(|g| g.coverage_final > 0.05),
        "{:?}",
        s.groups
    );
}
