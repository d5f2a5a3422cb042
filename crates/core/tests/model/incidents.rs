//! Incidents mid-mission: a lost UAV leaves the others' fields (the
//! formation normalised by the UAVs still flying), never collides again and
//! keeps its turn record; a joining UAV enters; a no-fly zone that appears
//! over UAVs pushes them out within the grace (an incursion only once it has
//! passed); the metrics say what each incident did.

use crate::common;

use glam::DVec2;
use surveil_core::metrics::EventKind;
use surveil_core::scenario::file::IncidentFile;
use surveil_core::swarm::fields::{Forces, swarm_fields};
use surveil_core::{Scenario, Simulation};

fn lose(at_s: f64, uav: u32) -> IncidentFile {
    IncidentFile::Lose { at_s, uav }
}

#[test]
fn a_lost_uav_leaves_the_fields_and_the_formation_counts_the_rest() {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.duration_s = 600.0;
        f.incidents.push(lose(300.0, 2));
    });
    let mut sim = Simulation::new(&sc);
    while sim.time() < 300.0 - 1e-9 {
        assert_eq!(sim.frame(false).ids, [0, 1, 2, 3, 4, 5]);
        sim.step();
    }
    // The step that reaches 300 s applies the loss; its record is the next step's stage 0.
    let f = sim.frame(false);
    assert_eq!(f.ids, [0, 1, 3, 4, 5]);
    assert_eq!(f.states.len(), 5);
    // The collision and formation fields are those of the five alone: the
    // same formula over their positions, normalised by N − 1 = 4.
    let positions: Vec<DVec2> = f.states.iter().map(|s| s.pos()).collect();
    let mut alone = vec![Forces::default(); 5];
    swarm_fields(&positions, sc.fields(), &mut alone);
    for (got, want) in f.forces.iter().zip(&alone) {
        assert_eq!(
            (got.collision, got.formation),
            (want.collision, want.formation)
        );
    }
    let lost_at = sim
        .events()
        .iter()
        .find_map(|e| matches!(e.kind, EventKind::UavLost { uav: 2 }).then_some(e.t))
        .unwrap();
    assert_eq!(lost_at, 300.0);
    while !sim.finished() {
        sim.step();
    }
    // It never appears in a later event, and its turn record stays in the summary.
    for e in sim.events().iter().filter(|e| e.t > lost_at) {
        let (a, b) = e.kind.uavs();
        assert!(a != Some(2) && b != Some(2), "{e:?}");
    }
    let s = sim.summary();
    assert_eq!((s.run.uavs, s.uavs_lost, s.uavs_joined), (6, 1, 0));
    assert_eq!(s.turns.turns_90_per_uav.len(), 6);
    assert_eq!(s.incidents.len(), 1);
    let i = &s.incidents[0];
    assert_eq!((i.at_s, i.kind.as_str(), i.uav), (300.0, "lose", Some(2)));
    assert_eq!(i.before.unwrap().uavs, 6);
    assert_eq!(i.after.unwrap().uavs, 5);
    assert_eq!(s.phases.len(), 2);
    assert_eq!((s.phases[0].uavs, s.phases[1].uavs), (6, 5));
    assert_eq!((s.phases[0].to_s, s.phases[1].from_s), (300.0, 300.0));
}

#[test]
fn a_replacement_joins_flies_and_is_counted() {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.duration_s = 900.0;
        f.incidents.push(lose(200.0, 0));
        f.incidents.push(IncidentFile::Join {
            at_s: 400.0,
            uav: 6,
            start: Some([10.0, 1000.0, 0.0]),
        });
        // UAV 0 returns too.
        f.incidents.push(IncidentFile::Join {
            at_s: 600.0,
            uav: 0,
            start: None,
        });
    });
    assert_eq!(sc.uav_ids(), 7);
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    let f = sim.frame(false);
    assert_eq!(f.ids, [1, 2, 3, 4, 5, 6, 0]);
    let s = sim.summary();
    assert_eq!((s.uavs_lost, s.uavs_joined), (1, 2));
    assert_eq!(s.turns.turns_90_per_uav.len(), 7);
    assert_eq!(s.safety.collisions, 0);
    // The replacement moved from its start.
    assert!(f.states[5].pos().distance(DVec2::new(10.0, 1000.0)) > 100.0);
    assert_eq!(
        s.phases.iter().map(|p| p.uavs).collect::<Vec<_>>(),
        [6, 5, 6, 7]
    );
}

/// The incident-no-fly layout with `grace` seconds to get out.
fn no_fly(grace: f64) -> Scenario {
    common::scenario("incident-no-fly", |f| {
        f.duration_s = 300.0;
        f.metrics.no_fly_grace_s = grace;
    })
}

#[test]
fn a_zone_over_the_swarm_pushes_its_uavs_out_within_the_grace() {
    let sc = no_fly(60.0);
    let zone = sc.world().obstacles.len() - 1;
    assert!(sc.world().obstacles[zone].is_zone());
    let mut sim = Simulation::new(&sc);
    let mut caught = Vec::new();
    while !sim.finished() {
        sim.step();
        let t = sim.time();
        let f = sim.frame(false);
        let inside: Vec<usize> = f
            .states
            .iter()
            .zip(&f.ids)
            .filter(|(s, _)| sc.world().obstacles[zone].contains(s.pos()))
            .map(|(_, &id)| id)
            .collect();
        if (t - 60.0).abs() < 1e-9 {
            caught = inside.clone();
            assert_eq!(f.zones, [zone], "the zone is there from 60 s");
        }
        if t > 60.0 + 60.0 {
            assert!(inside.is_empty(), "UAVs {inside:?} still inside at {t} s");
        }
        if t < 60.0 - 1e-9 {
            assert!(f.zones.is_empty());
        }
    }
    assert!(caught.len() >= 2, "the zone appears over UAVs: {caught:?}");
    let s = sim.summary();
    assert_eq!(s.safety.incursions, 0, "out within the grace: no incursion");
    let exits: Vec<usize> = sim
        .events()
        .iter()
        .filter_map(|e| match e.kind {
            EventKind::ZoneExit { uav, after, .. } => {
                assert!(after > 0.0 && after < 60.0);
                Some(uav)
            }
            _ => None,
        })
        .collect();
    let mut sorted = exits.clone();
    sorted.sort_unstable();
    caught.sort_unstable();
    assert_eq!(sorted, caught, "each caught UAV's exit is in the log");
    // No grace: every caught UAV is an incursion at once.
    let strict = {
        let mut sim = Simulation::new(&no_fly(0.0));
        sim.run_to_end();
        sim.summary()
    };
    assert_eq!(strict.safety.incursions, caught.len() as u64);
}
