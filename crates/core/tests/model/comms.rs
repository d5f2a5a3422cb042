//! Links between the UAVs (docs/MODEL.md §9f): a perfect link flies today's
//! run bit for bit, a dead one leaves the fields no neighbour and nothing to
//! divide by, and a stale estimate makes a near miss that a fresh one avoids.

use super::common;
use glam::DVec2;
use surveil_core::Simulation;
use surveil_core::swarm::comms::CommsParams;
use surveil_core::swarm::wind::WindParams;

fn json(m: &surveil_core::Summary) -> serde_json::Value {
    let mut v = surveil_core::metrics::without_timing(serde_json::to_value(m).unwrap());
    let o = v.as_object_mut().unwrap();
    for k in [
        "messages_sent",
        "messages_received",
        "links_lost",
        "links_regained",
        "estimate_error_mean_m",
        "estimate_error_max_m",
        "near_miss_message_age_mean_s",
        "near_miss_message_age_max_s",
        "near_misses_unlinked",
        "loss",
        "latency_s",
    ] {
        o.remove(k);
    }
    v
}

fn run(name: &str, edit: impl FnOnce(&mut surveil_core::ScenarioFile)) -> surveil_core::Summary {
    let sc = common::scenario(name, edit);
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    sim.summary()
}

#[test]
fn a_perfect_link_flies_todays_run_bit_for_bit() {
    for scheme in [
        surveil_core::Scheme::Composite,
        surveil_core::Scheme::Quarter,
    ] {
        let edit = |f: &mut surveil_core::ScenarioFile| {
            f.scheme = scheme;
            f.duration_s = 1500.0;
        };
        let today = run("paper-two-obstacles", edit);
        let linked = run("paper-two-obstacles", |f| {
            edit(f);
            f.comms = Some(CommsParams::default());
        });
        let c = linked.comms.clone().unwrap();
        assert_eq!(c.estimate_error_max_m, 0.0);
        assert_eq!(c.messages_sent, c.messages_received);
        assert_eq!(c.messages_sent, 6 * 5 * 15_001);
        assert_eq!(json(&today), json(&linked), "{scheme:?}");
        assert!(today.comms.is_none());
    }
}

#[test]
fn with_every_packet_lost_the_fields_see_no_neighbour() {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.duration_s = 600.0;
        f.comms = Some(CommsParams {
            loss: 1.0,
            ..CommsParams::default()
        });
    });
    let mut sim = Simulation::new(&sc);
    while !sim.finished() {
        sim.step();
        let frame = sim.frame(false);
        for f in &frame.forces {
            assert_eq!((f.collision, f.formation), (DVec2::ZERO, DVec2::ZERO));
            assert!(f.total().is_finite());
        }
    }
    let m = sim.summary();
    let c = m.comms.unwrap();
    assert_eq!((c.messages_received, c.estimate_error_mean_m), (0, None));
    assert!(c.messages_sent > 0);
}

/// Two UAVs set on crossing tracks 20 m apart, each starting at right angles
/// to its goal: the first messages say "flying north" and "flying south".
fn crossing(comms: CommsParams) -> surveil_core::Summary {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.scheme = surveil_core::Scheme::External;
        f.duration_s = 150.0;
        f.obstacles.clear();
        f.swarm.uavs = Some(2);
        f.swarm.starts = Some(vec![[300.0, 1000.0, 90.0], [1700.0, 1005.0, 90.0]]);
        f.comms = Some(comms);
    });
    let mut sim = Simulation::new(&sc);
    let ids = sim.uav_ids().to_vec();
    sim.set_uav_goals(&[
        (ids[0], DVec2::new(1950.0, 1000.0)),
        (ids[1], DVec2::new(50.0, 1005.0)),
    ])
    .unwrap();
    sim.run_to_end();
    sim.summary()
}

#[test]
fn a_stale_estimate_makes_the_near_miss_a_fresh_one_avoids() {
    let fresh = crossing(CommsParams::default());
    let stale = crossing(CommsParams {
        rate_hz: Some(0.01),
        timeout_s: Some(500.0),
        ..CommsParams::default()
    });
    let near = |m: &surveil_core::Summary| m.events.get("near_miss").copied().unwrap_or(0);
    assert_eq!(near(&fresh), 0, "{:?}", fresh.safety);
    assert!(near(&stale) >= 1, "{:?}", stale.safety);
    assert_eq!(fresh.safety.collisions, 0);
    assert!(fresh.safety.min_separation_m.unwrap() > 80.0);
    let c = stale.comms.unwrap();
    assert!(c.near_miss_message_age_max_s.unwrap() > 30.0, "{c:?}");
    assert!(c.estimate_error_max_m > 100.0, "{c:?}");
}

#[test]
fn links_are_refused_where_they_are_not_flown() {
    let text = surveil_core::scenario::builtin::text("paper-two-obstacles").unwrap();
    let e = surveil_core::Scenario::from_toml(&format!("{text}\n[comms]\nloss = 1.2\n"), "c.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("comms.loss"), "{e}");
    let t3 = surveil_core::scenario::builtin::text("hills").unwrap();
    let e = surveil_core::Scenario::from_toml(&format!("{t3}\n[comms]\nloss = 0.1\n"), "h.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("2D only"), "{e}");
    let big = surveil_core::scenario::builtin::text("stress-10k").unwrap();
    let e = surveil_core::Scenario::from_toml(&format!("{big}\n[comms]\n"), "s.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("at most 64 UAVs"), "{e}");
}

#[test]
fn the_schemes_stay_apart_in_wind_turbulence_loss_and_latency() {
    for scheme in [
        surveil_core::Scheme::ToAndFro,
        surveil_core::Scheme::Quarter,
        surveil_core::Scheme::Composite,
    ] {
        let m = run("paper-two-obstacles", |f| {
            f.scheme = scheme;
            f.wind = Some(WindParams {
                speed_mps: 5.0,
                turbulence: surveil_core::swarm::turbulence::Severity::Moderate,
                ..WindParams::default()
            });
            f.comms = Some(CommsParams {
                loss: 0.1,
                latency_s: 0.2,
                ..CommsParams::default()
            });
        });
        let c = m.comms.clone().unwrap();
        assert!(c.estimate_error_mean_m.unwrap() > 0.0);
        assert_eq!(
            (m.safety.collisions, m.safety.incursions),
            (0, 0),
            "{scheme:?}: {:?}",
            m.safety
        );
    }
}

#[test]
fn debug_stale_links_meets_on_old_news_and_fresh_news_keeps_them_apart() {
    let stale = run("debug-stale-links", |_| {});
    let c = stale.comms.clone().unwrap();
    assert!(stale.safety.collisions >= 1, "{:?}", stale.safety);
    assert!(c.near_miss_message_age_max_s.unwrap() > 20.0, "{c:?}");
    let fresh = run("debug-stale-links", |f| f.comms = None);
    assert_eq!(fresh.safety.collisions, 0, "{:?}", fresh.safety);
    assert!(fresh.comms.is_none());
}

/// Steps of a cell-based run (targets not shared) at which two UAVs
/// targeted the same cell.
fn shared_target_steps(comms: Option<CommsParams>) -> usize {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.scheme = surveil_core::Scheme::CellBased;
        f.duration_s = 600.0;
        f.cells.shared_targets = false;
        f.comms = comms;
    });
    let mut sim = Simulation::new(&sc);
    let mut shared = 0;
    while !sim.finished() {
        sim.step();
        let p = sim.planner().unwrap();
        let mut cells: Vec<usize> = (0..sim.states().len())
            .filter_map(|i| p.target(i))
            .collect();
        let n = cells.len();
        cells.sort_unstable();
        cells.dedup();
        shared += usize::from(cells.len() < n);
    }
    shared
}

#[test]
fn the_cell_based_planners_claims_travel_by_the_links() {
    assert_eq!(shared_target_steps(None), 0);
    let deaf = shared_target_steps(Some(CommsParams {
        loss: 1.0,
        ..CommsParams::default()
    }));
    assert!(deaf > 100, "{deaf} steps with a cell targeted twice");
    // Heard every step, a claim is at most a step old: rarely two on one cell.
    let heard = shared_target_steps(Some(CommsParams::default()));
    assert!(heard * 10 < deaf, "{heard} against {deaf}");
}

#[test]
fn a_range_limited_run_logs_its_links_lost_and_regained() {
    let m = run("paper-two-obstacles", |f| {
        f.duration_s = 1200.0;
        f.comms = Some(CommsParams {
            range_m: Some(400.0),
            ..CommsParams::default()
        });
    });
    let c = m.comms.clone().unwrap();
    let count = |k: &str| m.events.get(k).copied().unwrap_or(0);
    assert!(c.links_lost > 0 && c.links_regained > 0, "{c:?}");
    assert_eq!(
        (count("link_lost"), count("link_regained")),
        (c.links_lost, c.links_regained)
    );
    // Out of range, fewer messages arrive than were due in a full swarm.
    assert!(c.messages_sent < 6 * 5 * 12_001, "{c:?}");
}
