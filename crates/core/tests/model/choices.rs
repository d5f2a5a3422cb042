//! The reconstructed choices as scenario keys (docs/MODEL.md §3, §4, §6):
//! each one does what its key says, measured from the fields and the paths,
//! each against the first reconstruction's choices (`--params
//! reconstruction`; the paper runs' pinned metrics are `paper_runs`'s).

use crate::common;

use glam::DVec2;
use surveil_core::Simulation;
use surveil_core::metrics::EventKind;
use surveil_core::scenario::profile::Profile;
use surveil_core::world::Side;
use surveil_core::{Scenario, ScenarioFile};

/// A built-in's file under the first reconstruction, edited.
fn file(name: &str, edit: impl FnOnce(&mut ScenarioFile)) -> ScenarioFile {
    let recon = Profile::builtin("reconstruction").unwrap().unwrap();
    let mut f = recon.apply(&common::file(name, |_| {})).unwrap();
    edit(&mut f);
    f
}

/// A built-in under the first reconstruction, edited and validated.
fn scenario(name: &str, edit: impl FnOnce(&mut ScenarioFile)) -> Scenario {
    Scenario::from_file(&file(name, edit), name).unwrap_or_else(|e| panic!("{e}"))
}

/// The goal sides of the first `n` switches of a run (the first leg first).
fn switch_sides(sim: &mut Simulation, n: usize) -> Vec<Side> {
    while sim
        .events()
        .iter()
        .filter(|e| matches!(e.kind, EventKind::SchemeSwitch(_)))
        .count()
        < n
        && !sim.finished()
    {
        sim.step();
    }
    sim.events()
        .iter()
        .filter_map(|e| match e.kind {
            EventKind::SchemeSwitch(s) => Some(s.side),
            _ => None,
        })
        .take(n)
        .collect()
}

#[test]
fn a_lane_field_points_each_uav_straight_at_the_side() {
    let sc = scenario("paper-two-obstacles", |f| {
        f.scheme = surveil_core::Scheme::ToAndFro;
        f.schedule.to_and_fro_goal = surveil_core::swarm::schedule::GoalRule::Lanes;
        f.duration_s = 60.0;
    });
    let mut sim = Simulation::new(&sc);
    for _ in 0..50 {
        sim.step();
    }
    let f = sim.frame(false);
    // The first target is the east side: every goal field points along +x
    // with the full gain, whatever the UAV's height.
    for (k, force) in f.forces.iter().enumerate() {
        let g = force.goal;
        assert!(
            (g - DVec2::new(sc.fields().goal_gain, 0.0)).length() < 1e-9,
            "UAV {k}: {g}"
        );
    }
    // Under the midpoint rule the same UAVs aim at one point: the fields differ.
    let mid = scenario("paper-two-obstacles", |f| {
        f.scheme = surveil_core::Scheme::ToAndFro;
        f.duration_s = 60.0;
    });
    let mut sim = Simulation::new(&mid);
    sim.step();
    let f = sim.frame(false);
    assert!(f.forces.iter().any(|force| force.goal.y.abs() > 0.1));
}

#[test]
fn per_uav_goals_are_points_of_the_side_one_for_each_uav() {
    let sc = scenario("paper-two-obstacles", |f| {
        f.scheme = surveil_core::Scheme::Quarter;
        f.schedule.quarter_goal = surveil_core::swarm::schedule::GoalRule::PerUav;
        f.duration_s = 600.0;
    });
    let mut sim = Simulation::new(&sc);
    let roi = sc.world().roi;
    let mut seen = Vec::new();
    while !sim.finished() {
        sim.step();
        let f = sim.frame(false);
        assert_eq!(f.targets.len(), sc.uavs());
        for t in &f.targets {
            assert!(
                roi.distance_to_side(f.target_side, *t).abs() < 1e-9,
                "{t} off the side"
            );
        }
        if seen.last() != Some(&f.targets) {
            seen.push(f.targets.clone());
        }
    }
    // Distinct points, and new ones at each switch (600 s holds four legs of 130 s).
    assert!(seen.len() >= 4, "{} sets of goals", seen.len());
    let first = &seen[0];
    assert!(first.windows(2).all(|w| w[0] != w[1]));
}

#[test]
fn the_first_target_is_the_neighbour_or_the_far_side() {
    let sides = |first: &str, scheme: &str| {
        let sc = scenario("paper-two-obstacles", |f| {
            f.scheme = surveil_core::named::Named::parse(scheme).unwrap();
            f.schedule.first_target = surveil_core::named::Named::parse(first).unwrap();
            f.duration_s = 1500.0;
        });
        switch_sides(&mut Simulation::new(&sc), 7)
    };
    use Side::*;
    // Entry west: b = south, c = east, d = north.
    assert_eq!(
        sides("neighbour", "quarter")[..4],
        [South, East, North, West]
    );
    assert_eq!(sides("far", "quarter")[..4], [East, North, West, South]);
    // Composite: the quarter legs, then to-and-fro from where they ended.
    assert_eq!(
        sides("neighbour", "composite"),
        [South, East, North, West, East, West, South]
    );
    assert_eq!(
        sides("far", "composite"),
        [East, North, West, South, North, South, East]
    );
}

#[test]
fn intervals_in_crossings_scale_with_the_speed_and_seconds_do_not() {
    let first_switch = |edit: &dyn Fn(&mut surveil_core::ScenarioFile)| {
        let sc = scenario("paper-two-obstacles", |f| {
            f.scheme = surveil_core::Scheme::ToAndFro;
            f.duration_s = 1200.0;
            edit(f);
        });
        let mut sim = Simulation::new(&sc);
        switch_sides(&mut sim, 2);
        sim.events()
            .iter()
            .filter_map(|e| match e.kind {
                EventKind::SchemeSwitch(s) => Some(s.t),
                _ => None,
            })
            .nth(1)
            .unwrap()
    };
    let t = first_switch(&|f| f.schedule.to_and_fro_crossings = 2.0);
    assert!(
        (t - 400.0).abs() < 1e-6,
        "2 crossings of 2 km at 10 m/s: {t}"
    );
    let t = first_switch(&|f| {
        f.schedule.to_and_fro_crossings = 2.0;
        f.swarm.speed_mps = 20.0;
    });
    assert!((t - 200.0).abs() < 1e-6, "at 20 m/s: {t}");
    let t = first_switch(&|f| {
        f.schedule.to_and_fro_s = Some(550.0);
        f.swarm.speed_mps = 20.0;
    });
    assert!((t - 550.0).abs() < 1e-6, "seconds stay seconds: {t}");
}

#[test]
fn the_spring_pushes_apart_inside_its_rest_length_and_the_pull_does_not() {
    let formation = |law: &str| {
        let sc = scenario("debug-head-on", |f| {
            f.fields.formation_law = surveil_core::named::Named::parse(law).unwrap();
            // Two UAVs 200 m apart: outside R_safe, inside R_f.
            f.swarm.starts = Some(vec![[500.0, 500.0, 0.0], [700.0, 500.0, 180.0]]);
            f.swarm.uavs = None;
        });
        let mut sim = Simulation::new(&sc);
        sim.step();
        sim.frame(false).forces[0].formation
    };
    assert_eq!(formation("pull"), DVec2::ZERO);
    let f = formation("spring");
    assert!(
        f.x < 0.0 && f.y.abs() < 1e-3 * f.x.abs(),
        "UAV 0 is pushed away from UAV 1: {f}"
    );
}

#[test]
fn near_its_goal_the_goal_field_falls_off_linearly() {
    use surveil_core::swarm::fields::goal_field;
    let (p, goal) = (DVec2::ZERO, DVec2::new(30.0, 40.0));
    assert!((goal_field(p, goal, 2.0, 0.0).length() - 2.0).abs() < 1e-12);
    assert!((goal_field(p, goal, 2.0, 100.0).length() - 1.0).abs() < 1e-12);
    assert!((goal_field(p, goal, 2.0, 40.0).length() - 2.0).abs() < 1e-12);
}

#[test]
fn the_cell_based_options_change_what_the_planner_does() {
    let run = |edit: &dyn Fn(&mut surveil_core::ScenarioFile)| {
        let sc = scenario("paper-two-obstacles", |f| {
            f.scheme = surveil_core::Scheme::CellBased;
            f.duration_s = 300.0;
            edit(f);
        });
        let mut sim = Simulation::new(&sc);
        let mut shared = 0;
        let mut collision = 0.0f64;
        while !sim.finished() {
            sim.step();
            let f = sim.frame(false);
            let t = &f.targets;
            shared += (0..t.len()).filter(|&i| t[..i].contains(&t[i])).count();
            collision = collision.max(
                f.forces
                    .iter()
                    .map(|x| x.collision.length())
                    .fold(0.0, f64::max),
            );
        }
        (shared, collision)
    };
    let (shared, collision) = run(&|_| {});
    assert_eq!(shared, 0, "targets are exclusive by default");
    let (shared_on, _) = run(&|f| f.cells.shared_targets = true);
    assert!(shared_on > 0, "with shared targets two UAVs pick one cell");
    let (_, off) = run(&|f| f.cells.uav_repulsion = false);
    assert!(
        collision > 0.0 && off == 0.0,
        "repulsion {collision}, without {off}"
    );
}

#[test]
fn a_spread_entry_gives_each_uav_the_middle_of_its_part_of_the_side() {
    for n in [3u32, 6] {
        let sc = scenario("paper-two-obstacles", |f| {
            f.swarm.uavs = Some(n);
            f.swarm.start = surveil_core::scenario::starts::StartLayout::Spread;
        });
        let mut ys: Vec<f64> = sc.starts().iter().map(|s| s.y).collect();
        ys.sort_by(f64::total_cmp);
        let part = 2000.0 / f64::from(n);
        for (k, y) in ys.iter().enumerate() {
            assert!(
                (y - part * (k as f64 + 0.5)).abs() < 1e-9,
                "{n} UAVs: {ys:?}"
            );
        }
        assert!(
            sc.starts()
                .iter()
                .all(|s| (s.x - 10.0).abs() < 1e-9 && s.theta == 0.0)
        );
    }
    // A line abreast keeps R_safe between neighbours about the midpoint.
    let line = scenario("paper-two-obstacles", |_| {});
    let mut ys: Vec<f64> = line.starts().iter().map(|s| s.y).collect();
    ys.sort_by(f64::total_cmp);
    assert!(
        (ys[1] - ys[0] - line.fields().safe_radius_m).abs() < 1e-9,
        "{ys:?}"
    );
    // Too many UAVs for the side: refused, naming the count.
    let mut f = file("paper-two-obstacles", |f| {
        f.swarm.uavs = Some(1000);
        f.swarm.start = surveil_core::scenario::starts::StartLayout::Spread;
    });
    f.name = "spread".into();
    let err = surveil_core::Scenario::from_file(&f, "spread")
        .unwrap_err()
        .to_string();
    assert!(err.contains("swarm.uavs"), "{err}");
}
