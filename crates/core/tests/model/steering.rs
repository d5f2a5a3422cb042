//! The field steered from outside: scheme `external` with the caller's
//! goals and losses, their action log flown again bit for bit, and the
//! `age-seeking` scheme's decisions.

use super::common::{file, scenario};
use glam::DVec2;
use surveil_core::Simulation;
use surveil_core::metrics::EventKind;
use surveil_core::sim::SteerError;
use surveil_core::sim::actions::{ActionLog, Order, Replayer, Steered};
use surveil_core::swarm::schedule::Scheme;
use surveil_core::world::Side;

/// The summary as JSON (no wall time: `summary()` leaves it at zero).
fn untimed(sim: &Simulation) -> String {
    sim.summary().to_json()
}

#[test]
fn an_action_log_flies_again_bit_for_bit() {
    let f = file("paper-two-obstacles", |f| {
        f.scheme = surveil_core::Scheme::External;
        f.duration_s = 400.0;
    });
    let sc = surveil_core::Scenario::from_file(&f, "test").unwrap();
    let mut st = Steered::new(&sc, &f, "test");
    let orders = [
        (
            0,
            Order::Side {
                side: "north".into(),
                at: 0.3,
            },
        ),
        (
            500,
            Order::Goal {
                goal: [1999.25, 1234.5678901234567],
            },
        ),
        (
            900,
            Order::UavGoals {
                goals: vec![(1, [0.1, 2000.0]), (4, [1e-7, 3.3333333333333335])],
            },
        ),
        (900, Order::Lose { uav: 2 }),
        (
            1500,
            Order::UavGoals {
                goals: vec![(5, [std::f64::consts::PI, 1000.0])],
            },
        ),
        (
            2100,
            Order::Side {
                side: "west".into(),
                at: 1.0,
            },
        ),
    ];
    for (step, order) in orders {
        while st.sim.step_count() < step {
            st.sim.step();
        }
        st.order(order).unwrap();
    }
    for _ in 0..700 {
        st.sim.step();
    }
    let log = ActionLog::parse(&st.log().to_jsonl()).unwrap();
    assert_eq!(log.end_step(), Some(2800));
    let mut again = Simulation::new(&log.scenario().unwrap());
    let mut r = Replayer::new(log);
    while r.before_step(&mut again).unwrap() {
        again.step();
    }
    assert_eq!(again.step_count(), 2800);
    assert_eq!(untimed(&again), untimed(&st.sim));
    assert_eq!(again.states(), st.sim.states());
    // The orders moved the run: the same flight without them differs.
    let mut plain = Simulation::new(&sc);
    (0..2800).for_each(|_| plain.step());
    assert_ne!(plain.states(), st.sim.states());
}

#[test]
fn orders_are_refused_with_reasons() {
    let mut sim = Simulation::new(&scenario("paper-two-obstacles", |f| f.duration_s = 60.0));
    assert!(matches!(
        sim.set_goal(DVec2::new(10.0, 10.0)),
        Err(SteerError::NotExternal(_))
    ));
    let mut ext = Simulation::new(&scenario("paper-two-obstacles", |f| {
        f.duration_s = 60.0;
        f.scheme = surveil_core::Scheme::External;
    }));
    assert!(matches!(
        ext.set_goal(DVec2::new(2000.5, 10.0)),
        Err(SteerError::OutsideRoi { .. })
    ));
    assert!(ext.set_goal(DVec2::new(f64::NAN, 10.0)).is_err());
    assert!(matches!(
        ext.set_goal_on_side(Side::North, 1.5),
        Err(SteerError::Along(_))
    ));
    assert!(matches!(
        ext.set_uav_goal(9, DVec2::new(5.0, 5.0)),
        Err(SteerError::NotFlying { .. })
    ));
    for uav in 0..5 {
        ext.lose_uav(uav).unwrap();
    }
    assert!(matches!(ext.lose_uav(5), Err(SteerError::Last(5))));
    ext.run_to_end();
    assert!(matches!(ext.lose_uav(5), Err(SteerError::Ended(_))));
}

#[test]
fn external_with_no_order_flies_as_fixed() {
    let run = |scheme: &str| {
        let mut sim = Simulation::new(&scenario("paper-five-obstacles", |f| {
            f.duration_s = 300.0;
            f.scheme = surveil_core::named::Named::parse(scheme).unwrap();
        }));
        sim.run_to_end();
        let mut s = sim.summary();
        s.run.scheme.clear();
        (s, sim.states().to_vec())
    };
    assert_eq!(run("external"), run("fixed"));
}

#[test]
fn age_seeking_flies_both_layouts_safely_never_back_to_the_same_side() {
    for layout in ["paper-two-obstacles", "paper-five-obstacles"] {
        let mut sim = Simulation::new(&scenario(layout, |f| {
            f.scheme = surveil_core::Scheme::AgeSeeking
        }));
        assert_eq!(sim.scenario().scheme(), Scheme::AgeSeeking);
        let entry = sim.scenario().world().entry;
        sim.run_to_end();
        let s = sim.summary();
        assert_eq!(s.safety.collisions, 0, "{layout}");
        assert_eq!(s.safety.incursions, 0, "{layout}");
        let sides: Vec<Side> = sim
            .events()
            .iter()
            .filter_map(|e| match &e.kind {
                EventKind::SchemeSwitch(sw) => Some(sw.side),
                _ => None,
            })
            .collect();
        assert_eq!(
            sides[0],
            entry.opposite(),
            "{layout}: the first leg crosses"
        );
        assert!(sides.len() > 15, "{layout}: {} legs", sides.len());
        assert!(
            sides.windows(2).all(|w| w[0] != w[1]),
            "{layout}: {sides:?}"
        );
        // All four sides are visited, not a back-and-forth.
        for side in [Side::South, Side::East, Side::North, Side::West] {
            assert!(sides.contains(&side), "{layout}: {side:?} never");
        }
    }
}
