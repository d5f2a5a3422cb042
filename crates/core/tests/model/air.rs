//! Flight at altitude (docs/MODEL.md §9b), end to end: the floor kept and
//! the ground never touched on `hills` and `city` at every speed the article
//! flies, by the vertical field's climb (never faster than its limit: no
//! clamp holds the floor); no collision on the new built-ins under the
//! article's three schemes; a UAV over a low building and around a tall one;
//! a 2D scenario's metrics without the 3D keys; the 3D sections' refusals.

use crate::common;
use glam::DVec2;
use surveil_core::scenario::file::ObstacleFile;
use surveil_core::swarm::schedule::Scheme;
use surveil_core::{Scenario, Simulation};

/// How far below `min_agl_m` a UAV may dip, m: the vertical field holds the
/// floor between steps, so none.
const FLOOR_TOLERANCE_M: f64 = 0.0;

/// Flies `sc` to its end step by step; returns the least height above the
/// ground seen and checks every step's climb against the limit.
fn fly_checking_the_climb(sc: &Scenario) -> f64 {
    let air = sc.air().expect("a 3D scenario");
    let limit = air.altitude.max_climb * sc.dt() * (1.0 + 1e-9);
    let mut sim = Simulation::new(sc);
    let mut least = f64::INFINITY;
    let mut before: Vec<f64> = sim.alts().to_vec();
    while !sim.finished() {
        sim.step();
        for (i, (s, &z)) in sim.states().iter().zip(sim.alts()).enumerate() {
            least = least.min(z - air.terrain.height_at(s.pos()));
            assert!(
                (z - before[i]).abs() <= limit,
                "{}: UAV {i} climbed {} m in one step at t = {} s",
                sc.name(),
                z - before[i],
                sim.time()
            );
        }
        before.clear();
        before.extend_from_slice(sim.alts());
    }
    let m = sim.summary();
    let a = m.air.as_ref().expect("3D metrics");
    assert_eq!(a.terrain_contacts, 0, "{}", sc.name());
    assert_eq!(m.safety.collisions, 0, "{}", sc.name());
    assert_eq!(m.safety.incursions, 0, "{}", sc.name());
    assert!(
        (a.min_agl_m - least).abs() < 1e-9,
        "the metric is the least height seen"
    );
    least
}

#[test]
fn hills_and_city_keep_the_floor_at_5_to_20_mps_over_4800_s() {
    for name in ["hills", "city"] {
        for v in [5.0, 10.0, 15.0, 20.0] {
            let sc = common::scenario(name, |f| f.swarm.speed_mps = v);
            assert_eq!(sc.duration(), 4800.0);
            let floor = sc.air().unwrap().altitude.min_agl;
            let least = fly_checking_the_climb(&sc);
            assert!(
                least >= floor - FLOOR_TOLERANCE_M,
                "{name} at {v} m/s: {least} m above the ground, under the floor {floor} m"
            );
        }
    }
}

#[test]
fn the_three_schemes_fly_the_new_builtins_without_a_collision() {
    for name in ["hills", "city", "debug-ridge", "paper-two-obstacles-3d"] {
        for scheme in [Scheme::ToAndFro, Scheme::Quarter, Scheme::Composite] {
            let sc = common::scenario(name, |f| f.scheme = scheme);
            let mut sim = Simulation::new(&sc);
            sim.run_to_end();
            let m = sim.summary();
            let a = m.air.as_ref().unwrap();
            let what = format!("{name} under {scheme}");
            assert_eq!(
                (m.safety.collisions, m.safety.incursions, a.terrain_contacts),
                (0, 0, 0),
                "{what}"
            );
            assert!(
                a.min_agl_m >= sc.air().unwrap().altitude.min_agl,
                "{what}: {}",
                a.min_agl_m
            );
            assert!(m.cover.coverage_final > 0.1, "{what}: it surveyed");
        }
    }
}

#[test]
fn the_city_hides_streets_behind_its_towers_and_the_coverage_says_so() {
    let sc = common::scenario("city", |f| f.duration_s = 2400.0);
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    let a = sim.summary().air.unwrap();
    assert!(a.occluded_fraction > 0.001, "{}", a.occluded_fraction);
    // Without its buildings nothing is hidden.
    let open = common::scenario("city", |f| {
        f.duration_s = 2400.0;
        f.obstacles.clear();
    });
    let mut sim = Simulation::new(&open);
    sim.run_to_end();
    assert_eq!(sim.summary().air.unwrap().occluded_fraction, 0.0);
}

/// One UAV flying east along y = 750 m to the east side's midpoint, with a
/// building on its track.
fn over_or_around(height: f64) -> (Scenario, f64) {
    let sc = common::scenario("city", |f| {
        f.scheme = Scheme::Fixed;
        f.duration_s = 150.0;
        f.swarm.uavs = None;
        f.swarm.starts = Some(vec![[100.0, 750.0, 0.0]]);
        f.obstacles = vec![ObstacleFile {
            name: "on the track".into(),
            vertices: vec![
                [700.0, 690.0],
                [800.0, 690.0],
                [800.0, 810.0],
                [700.0, 810.0],
            ],
            height_m: Some(height),
            top_m: None,
            floor_m: None,
        }];
    });
    (sc, height)
}

#[test]
fn a_uav_flies_over_a_low_building_and_around_a_tall_one() {
    for (sc, height) in [over_or_around(25.0), over_or_around(300.0)] {
        let outline = &sc.world().obstacles[0];
        let mut sim = Simulation::new(&sc);
        let (mut over, mut highest) = (0, 0.0f64);
        while !sim.finished() {
            sim.step();
            let (p, z) = (sim.states()[0].pos(), sim.alts()[0]);
            highest = highest.max(z);
            if outline.contains(p) {
                over += 1;
                assert!(z > height, "inside the building at {p}, {z} m");
            }
        }
        let x = sim.states()[0].x;
        assert!(x > 900.0, "the UAV got past the building: x = {x}");
        let m = sim.summary();
        assert_eq!((m.safety.incursions, m.safety.collisions), (0, 0));
        if height < 100.0 {
            assert!(over > 20, "flown over: {over} steps above its roof");
            assert!(
                highest >= height + 30.0,
                "it climbed over the roof with its floor: {highest}"
            );
        } else {
            assert_eq!(over, 0, "a tower above the ceiling is flown around");
            let clearance = m.safety.min_clearance_m.unwrap();
            assert!(
                clearance > 0.0 && clearance < 120.0,
                "it went around, near: {clearance}"
            );
        }
    }
}

#[test]
fn a_2d_run_has_no_3d_metrics_and_a_3d_run_has_them() {
    let keys = |sc: &Scenario| {
        let mut sim = Simulation::new(&sc.with_duration(60.0));
        sim.run_to_end();
        let v = serde_json::to_value(sim.summary()).unwrap();
        [
            "min_agl_m",
            "min_terrain_clearance_m",
            "terrain_contacts",
            "occluded_fraction",
        ]
        .map(|k| v.get(k).is_some())
    };
    assert_eq!(
        keys(&common::scenario("paper-two-obstacles", |_| {})),
        [false; 4]
    );
    assert_eq!(
        keys(&common::scenario("paper-two-obstacles-3d", |_| {})),
        [true; 4]
    );
}

#[test]
fn a_uav_lost_or_joining_in_3d_keeps_its_height_with_it() {
    let sc = common::scenario("hills", |f| {
        f.duration_s = 900.0;
        f.incidents = surveil_core::ScenarioFile::from_toml(
            "name = \"x\"\n[[incidents]]\nkind = \"lose\"\nuav = 2\nat_s = 300.0\n\
             [[incidents]]\nkind = \"join\"\nuav = 6\nat_s = 600.0\nstart = [20.0, 1000.0, 0.0]\n",
            "x",
        )
        .unwrap()
        .incidents;
    });
    let mut sim = Simulation::new(&sc);
    while !sim.finished() {
        sim.step();
        assert_eq!(sim.alts().len(), sim.states().len(), "t = {}", sim.time());
    }
    let m = sim.summary();
    assert_eq!((m.uavs_lost, m.uavs_joined), (1, 1));
    assert!(m.air.unwrap().min_agl_m >= 30.0);
}

#[test]
fn the_3d_keys_are_refused_where_they_mean_nothing() {
    let err = |text: &str| Scenario::from_toml(text, "t.toml").unwrap_err().to_string();
    let base = "name = \"t\"\n";
    for (extra, says) in [
        (
            "[terrain]\nrelief = \"hills\"\n",
            "add an [altitude] section",
        ),
        (
            "[camera]\nhalf_angle_deg = 40.0\n",
            "add an [altitude] section",
        ),
        (
            "[[obstacles]]\nvertices = [[0.0, 0.0], [10.0, 0.0], [0.0, 10.0]]\nheight_m = 20.0\n",
            "in 2D an obstacle is a wall",
        ),
        (
            "[altitude]\nmin_agl_m = 80.0\ncruise_agl_m = 60.0\n",
            "below the floor",
        ),
        ("[altitude]\nmax_alt_m = 20.0\n", "below the floor"),
        (
            "[altitude]\n[camera]\nhalf_angle_deg = 85.0\n",
            "(0, 80) degrees",
        ),
        (
            "[altitude]\n[[obstacles]]\nvertices = [[900.0, 900.0], [950.0, 900.0], [900.0, 950.0]]\nfloor_m = 20.0\n",
            "needs its top_m",
        ),
        (
            "[altitude]\n[[obstacles]]\nvertices = [[900.0, 900.0], [950.0, 900.0], [900.0, 950.0]]\ntop_m = 50.0\nfloor_m = 60.0\n",
            "not below the top",
        ),
        (
            "[altitude]\nmax_alt_m = 100.0\n[terrain]\nrelief = \"valley\"\nheight_m = 300.0\n",
            "above the ceiling",
        ),
        (
            "[altitude]\n[terrain]\ndem = \"ground.asc\"\n",
            "read with the scenario file",
        ),
    ] {
        let e = err(&format!("{base}{extra}"));
        assert!(e.contains(says), "{extra}: {e}");
    }
}

#[test]
fn the_obstacle_heights_stand_on_the_ground_under_them() {
    let sc = common::scenario("hills", |_| {});
    let air = sc.air().unwrap();
    let barn = sc
        .world()
        .obstacles
        .iter()
        .position(|o| o.name == "barn")
        .unwrap();
    let o = &sc.world().obstacles[barn];
    let ground = o
        .vertices
        .iter()
        .map(|&v| air.terrain.height_at(v))
        .fold(air.terrain.height_at(o.centre), f64::max);
    assert!((air.volumes[barn].top - (ground + 12.0)).abs() < 1e-9);
    assert!(ground > 1.0, "the barn stands on a slope: {ground}");
    let _ = DVec2::ZERO;
}
