//! Steady wind (docs/MODEL.md §9e): air-relative flight against its closed
//! forms (a straight drift, a trochoid), the wind triangle holding a ground
//! track across a crosswind, and bad input refused at its line.

use super::common;
use glam::DVec2;
use surveil_core::Simulation;
use surveil_core::swarm::UavState;
use surveil_core::swarm::dynamics::{DynamicsParams, Rk4Scratch, rk4_step};
use surveil_core::swarm::wind::WindParams;

fn windy(w: DVec2) -> DynamicsParams {
    DynamicsParams {
        wind: w,
        ..DynamicsParams::default()
    }
}

#[test]
fn at_zero_bank_a_uav_drifts_exactly_wind_times_t() {
    let w = DVec2::new(3.0, -4.0);
    let p = windy(w);
    let theta = 0.7_f64;
    let mut s = [UavState {
        v: p.cruise_speed,
        theta,
        x: 100.0,
        y: 200.0,
    }];
    let mut scratch = Rk4Scratch::default();
    let (h, steps) = (0.1, 600);
    for _ in 0..steps {
        rk4_step(
            &mut s,
            h,
            &p,
            &mut scratch,
            |_, _, _, out| out.fill(DVec2::ZERO),
            |_, _, _| {},
        );
    }
    let t = h * steps as f64;
    let air = p.cruise_speed * DVec2::new(theta.cos(), theta.sin());
    let expected = DVec2::new(100.0, 200.0) + (air + w) * t;
    assert!(
        (s[0].pos() - expected).length() < 1e-9,
        "{:?} vs {expected}",
        s[0].pos()
    );
    assert_eq!((s[0].v, s[0].theta), (p.cruise_speed, theta));
}

#[test]
fn a_steady_turn_traces_the_trochoid_of_its_closed_form() {
    let w = DVec2::new(5.0, 1.5);
    let p = windy(w);
    let tan = 0.3_f64;
    let (v, theta0) = (p.cruise_speed, 0.2_f64);
    let omega = p.gravity * tan / v;
    let mut s = [UavState {
        v,
        theta: theta0,
        x: 0.0,
        y: 0.0,
    }];
    let mut scratch = Rk4Scratch::default();
    let (h, steps) = (0.05, 2400);
    // A field across the heading, to its left, that banks tan γ = 0.3 (a
    // hair of it ahead, so that rounding never reads it as behind).
    for _ in 0..steps {
        rk4_step(
            &mut s,
            h,
            &p,
            &mut scratch,
            |_, _, states, out| {
                for (o, st) in out.iter_mut().zip(states) {
                    let (sin, cos) = st.theta.sin_cos();
                    *o = p.gravity * tan * DVec2::new(-sin, cos) + 1e-9 * DVec2::new(cos, sin);
                }
            },
            |_, _, _| {},
        );
    }
    let t = h * steps as f64;
    let r = v / omega;
    let expected = DVec2::new(
        r * ((theta0 + omega * t).sin() - theta0.sin()),
        -r * ((theta0 + omega * t).cos() - theta0.cos()),
    ) + w * t;
    let err = (s[0].pos() - expected).length();
    assert!(
        err < 1e-6,
        "{err} m after {t} s: {:?} vs {expected}",
        s[0].pos()
    );
    // Over the ground it is no circle: a full turn later it has moved w·T.
    assert!(expected.length() > 100.0);
}

/// One UAV crossing an empty ROI west to east toward the fixed goal, a
/// crosswind from the south: the angle between its ground velocity and the
/// way to its goal after 90 s, degrees.
fn crossing(estimate_error: f64) -> f64 {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.scheme = surveil_core::Scheme::Fixed;
        f.duration_s = 90.0;
        f.obstacles.clear();
        f.swarm.uavs = Some(1);
        f.swarm.starts = Some(vec![[10.0, 1000.0, 0.0]]);
        f.wind = Some(WindParams {
            speed_mps: 5.0,
            from_deg: 180.0,
            estimate_error,
            ..WindParams::default()
        });
    });
    let wind = sc.dynamics().wind;
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    let s = sim.states()[0];
    let ground = s.v * DVec2::new(s.theta.cos(), s.theta.sin()) + wind;
    let to_goal = sim.frame(false).goal - s.pos();
    ground.angle_to(to_goal).to_degrees().abs()
}

#[test]
fn the_wind_triangle_holds_the_ground_track_across_a_crosswind() {
    let held = crossing(0.0);
    let blind = crossing(-1.0);
    assert!(
        held < 0.5,
        "the track is {held}° off the goal with a perfect estimate"
    );
    // Without one the heading follows the field and the wind carries it
    // off: the crab angle it lacks, asin(5 / 15.4) ≈ 19°.
    assert!(
        (15.0..25.0).contains(&blind),
        "{blind}° off without an estimate"
    );
}

#[test]
fn a_paper_run_flies_in_a_wind_and_still_air_is_left_alone() {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.duration_s = 1200.0;
        f.wind = Some(WindParams {
            speed_mps: 5.0,
            from_deg: 300.0,
            ..WindParams::default()
        });
    });
    assert!((sc.dynamics().wind.length() - 5.0).abs() < 1e-12);
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    let m = sim.summary();
    assert!(m.cover.coverage_final > 0.5, "{}", m.cover.coverage_final);
    let still = common::scenario("paper-two-obstacles", |_| {});
    assert!(still.wind().is_none() && still.dynamics().wind == DVec2::ZERO);
}

#[test]
fn bad_wind_is_refused_at_its_line() {
    let text = surveil_core::scenario::builtin::text("paper-two-obstacles").unwrap();
    let with = |extra: &str| format!("{text}\n[wind]\n{extra}\n");
    let line = |t: &str, key: &str| 1 + t.lines().position(|l| l.starts_with(key)).unwrap();
    let t = with("speed_mps = 15.0");
    let e = surveil_core::Scenario::from_toml(&t, "w.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("wind.speed_mps") && e.contains(&format!(":{}", line(&t, "speed_mps = 15"))),
        "{e}"
    );
    let t = with("estimate_error = 2.0");
    let e = surveil_core::Scenario::from_toml(&t, "w.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("wind.estimate_error"), "{e}");
    let e = surveil_core::Scenario::from_toml(&with("speed_mps = 3.0\nshear = \"log\""), "w.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("wind.shear") && e.contains("needs heights"),
        "{e}"
    );
    // In 3D the wind at the ceiling must stay below the cruise airspeed.
    let t3 = surveil_core::scenario::builtin::text("hills").unwrap();
    let hills = |extra: &str| format!("{t3}\n[wind]\n{extra}\n");
    let e =
        surveil_core::Scenario::from_toml(&hills("speed_mps = 11.0\nshear = \"power\""), "h.toml")
            .unwrap_err()
            .to_string();
    assert!(
        e.contains("wind.speed_mps") && e.contains("at the ceiling"),
        "{e}"
    );
    assert!(surveil_core::Scenario::from_toml(&hills("speed_mps = 9.0"), "h.toml").is_ok());
}

#[test]
fn in_3d_a_sheared_wind_carries_each_uav_by_the_wind_at_its_height() {
    use surveil_core::swarm::wind::Shear;
    for shear in [Shear::Power, Shear::Log] {
        let sc = common::scenario("hills", |f| {
            f.duration_s = 120.0;
            f.wind = Some(WindParams {
                speed_mps: 4.0,
                shear,
                ..WindParams::default()
            });
        });
        let (w, air) = (*sc.wind().unwrap(), sc.air().unwrap().clone());
        let mut sim = Simulation::new(&sc);
        let mut checked = 0;
        while !sim.finished() {
            sim.step();
            let f = sim.frame(false);
            for ((s, g), &z) in f.states.iter().zip(&f.ground_velocity).zip(&f.alts) {
                let agl = z - air.terrain.height_at(s.pos());
                let carried = *g - s.v * DVec2::from_angle(s.theta);
                let expect = w.vector() * w.factor(agl);
                assert!(
                    (carried - expect).length() < 0.01,
                    "{shear:?} at {agl:.1} m: {carried} vs {expect}"
                );
                assert!(w.factor(agl) > 1.2, "{agl} m above the ground");
                checked += 1;
            }
        }
        assert!(checked > 1000);
        assert!(sim.summary().cover.coverage_final > 0.05);
    }
}

#[test]
fn discrete_gusts_push_the_uavs_and_repeat_with_the_seed() {
    let run = |gust_mps, seed| {
        let sc = common::scenario("paper-two-obstacles", |f| {
            f.duration_s = 600.0;
            f.seed = seed;
            f.wind = Some(WindParams {
                speed_mps: 2.0,
                gust_mps,
                gust_every_s: 30.0,
                ..WindParams::default()
            });
        });
        let mut sim = Simulation::new(&sc);
        sim.run_to_end();
        sim.states().to_vec()
    };
    let calm = run(0.0, 1);
    let gusty = run(4.0, 1);
    assert_ne!(calm, gusty);
    assert_eq!(gusty, run(4.0, 1));
    assert_ne!(gusty, run(4.0, 2));
}

#[test]
fn turbulence_is_seeded_per_uav_and_changes_the_flight() {
    let run = |severity, seed| {
        let sc = common::scenario("paper-two-obstacles", |f| {
            f.duration_s = 600.0;
            f.seed = seed;
            f.wind = Some(WindParams {
                speed_mps: 5.0,
                turbulence: severity,
                ..WindParams::default()
            });
        });
        let mut sim = Simulation::new(&sc);
        sim.run_to_end();
        let json = serde_json::to_value(sim.summary()).unwrap();
        (
            sim.states().to_vec(),
            surveil_core::metrics::without_timing(json),
        )
    };
    use surveil_core::swarm::turbulence::Severity;
    let a = run(Severity::Moderate, 1);
    assert_eq!(
        a,
        run(Severity::Moderate, 1),
        "the same seed, the same gusts"
    );
    let calm = run(Severity::None, 1);
    assert_ne!(a.0, calm.0, "moderate turbulence moves the UAVs");
    // The positions differ, but not by a wild walk: gusts of σ ≈ 2.4 m/s.
    let moved =
        a.0.iter()
            .zip(&calm.0)
            .map(|(x, y)| x.pos().distance(y.pos()))
            .fold(0.0, f64::max);
    assert!(moved > 1.0, "{moved}");
    assert_ne!(a.0, run(Severity::Moderate, 2).0);
}
