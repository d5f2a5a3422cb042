//! Endurance (docs/MODEL.md §9d): the energy bookkeeping against its closed
//! forms, the sorties' events in order, a watch kept through handovers,
//! faults flown, and bad input refused at its line.

use super::common;
use surveil_core::metrics::{EventKind, Sortie};
use surveil_core::scenario::file::IncidentFile;
use surveil_core::sim::{Phase, Simulation};
use surveil_core::{Scenario, ScenarioFile};

/// watch-24h shortened to `hours`, with a pack of `wh` (short sorties).
fn watch(hours: f64, wh: f64, edit: impl FnOnce(&mut ScenarioFile)) -> Scenario {
    common::scenario("watch-24h", |f| {
        f.duration_s = hours * 3600.0;
        if let Some(e) = &mut f.energy {
            e.battery_wh = wh;
        }
        edit(f);
    })
}

fn sorties(sim: &Simulation) -> Vec<(f64, usize, Sortie)> {
    sim.events()
        .iter()
        .filter_map(|e| match e.kind {
            EventKind::Sortie { uav, what } => Some((e.t, uav, what)),
            _ => None,
        })
        .collect()
}

#[test]
fn the_integral_of_the_power_flown_is_the_energy_used() {
    // Each step's power from what the frame before it shows (the speed and
    // the bank command each UAV flies the step from), summed by the test.
    let sc = watch(1.0, 30.0, |f| f.bases[0].turnaround_s = 300.0);
    let (h, d) = (sc.dt(), *sc.dynamics());
    let polar = sc.endurance().unwrap().params.polar(d.gravity);
    let mut sim = Simulation::new(&sc);
    let mut integral = 0.0;
    while !sim.finished() {
        let frame = sim.frame(false);
        integral += frame
            .states
            .iter()
            .zip(&frame.bank)
            .map(|(s, bank)| polar.power(s.v, bank.tan(), 0.0) * h)
            .sum::<f64>();
        sim.step();
    }
    let used: f64 = sim.airframes().unwrap().iter().map(|a| a.used_j).sum();
    let reported = sim.summary().endurance.unwrap().energy_used_wh * 3600.0;
    assert!(used > 0.0 && sim.summary().endurance.unwrap().sorties > 0);
    assert!(
        ((integral - used) / used).abs() < 1e-6,
        "{integral} vs {used}"
    );
    assert!(
        ((reported - used) / used).abs() < 1e-9,
        "{reported} vs {used}"
    );
}

/// One UAV across an empty ROI toward a fixed goal straight ahead: no bank,
/// cruise speed.
fn straight(seconds: f64) -> Scenario {
    common::scenario("watch-24h", |f| {
        f.scheme = surveil_core::swarm::schedule::Scheme::Fixed;
        f.duration_s = seconds;
        f.obstacles.clear();
        f.swarm.uavs = Some(1);
        f.swarm.starts = Some(vec![[10.0, 1000.0, 0.0]]);
        let e = f.energy.as_mut().unwrap();
        (e.on_station, e.fleet, e.stagger) = (Some(1), Some(1), false);
    })
}

#[test]
fn a_straight_level_leg_draws_the_closed_form_of_the_polar() {
    let sc = straight(60.0);
    let d = *sc.dynamics();
    let e = sc.endurance().unwrap().params;
    let (s, cd0, rho) = (e.wing_area_m2, e.cd0, e.air_density);
    let w = e.mass_kg * d.gravity;
    let ar = e.span_m * e.span_m / s;
    let closed = |v: f64| {
        let aero = 0.5 * rho * v.powi(3) * s * cd0
            + 2.0 * w * w / (rho * v * s * std::f64::consts::PI * e.oswald * ar);
        aero / e.efficiency + e.payload_w
    };
    // The goal ahead holds the UAV above v_c (v_c + k_a / k_v): from 30 s
    // on, its speed is steady, and the leg draws P(v) for 30 s.
    let mut sim = Simulation::new(&sc);
    sim.advance(300);
    let (v, used0) = (sim.states()[0].v, sim.airframes().unwrap()[0].used_j);
    sim.run_to_end();
    let st = sim.states()[0];
    assert!(
        (st.v - v).abs() < 1e-9 && st.theta.abs() < 1e-12,
        "{st:?} from {v}"
    );
    assert!(v > d.cruise_speed, "{v}");
    let used = sim.airframes().unwrap()[0].used_j - used0;
    let expected = closed(v) * 30.0;
    assert!(
        ((used - expected) / expected).abs() < 1e-9,
        "{used} J vs {expected} J"
    );
}

#[test]
fn a_steady_turn_at_full_bank_draws_the_load_factor_squared_of_the_induced_power() {
    // The goal straight behind: the UAV turns at the bank limit.
    let sc = common::scenario("watch-24h", |f| {
        f.scheme = surveil_core::swarm::schedule::Scheme::Fixed;
        f.duration_s = 2.0;
        f.obstacles.clear();
        f.swarm.uavs = Some(1);
        f.swarm.starts = Some(vec![[1990.0, 1000.0, 0.0]]);
        f.roi.entry_side = surveil_core::world::Side::East;
        let e = f.energy.as_mut().unwrap();
        (e.on_station, e.fleet, e.stagger) = (Some(1), Some(1), false);
    });
    let d = *sc.dynamics();
    let e = sc.endurance().unwrap().params;
    let polar = e.polar(d.gravity);
    let mut sim = Simulation::new(&sc);
    sim.step();
    let frame = sim.frame(false);
    let power = frame.fleet.unwrap().power[0];
    // The step's power at its start: speed v_c and the saturated bank.
    let (v0, tan) = (d.cruise_speed, d.tan_bank_max);
    let induced_level = polar.induced / v0;
    let parasite = polar.parasite * v0.powi(3);
    let n2 = 1.0 / (tan.atan().cos().powi(2));
    let expected = (parasite + n2 * induced_level) / polar.efficiency + polar.payload_w;
    assert!(
        ((power - expected) / expected).abs() < 1e-9,
        "{power} W vs {expected} W"
    );
    assert!(n2 > 1.3, "a 30° bank: n² = {n2}");
}

#[test]
fn every_sortie_goes_home_lands_turns_around_and_launches_in_order() {
    let mut sim = Simulation::new(&watch(3.0, 30.0, |f| f.bases[0].turnaround_s = 300.0));
    sim.run_to_end();
    let log = sorties(&sim);
    let m = sim.summary().endurance.unwrap();
    assert_eq!(m.energy_exhausted, 0, "{log:?}");
    assert!(m.sorties >= 6, "{m:?}");
    // Each airframe's sortie steps in order.
    for uav in 0..m.fleet {
        let steps: Vec<Sortie> = log.iter().filter(|e| e.1 == uav).map(|e| e.2).collect();
        for pair in steps.windows(2) {
            let ok = matches!(
                pair,
                [Sortie::LowEnergy, Sortie::Returning]
                    | [Sortie::Returning, Sortie::Landed | Sortie::Holding]
                    | [Sortie::Holding, Sortie::Landed]
                    | [Sortie::Landed, Sortie::TurnedAround]
                    | [Sortie::TurnedAround, Sortie::Launched]
                    | [Sortie::Launched, Sortie::OnStation | Sortie::Returning]
                    | [Sortie::OnStation, Sortie::LowEnergy | Sortie::Returning]
            );
            assert!(ok, "UAV {uav}: {pair:?} in {steps:?}");
        }
    }
    assert!(m.handovers > 0 && m.handover_age_cost_s.is_some(), "{m:?}");
}

#[test]
fn a_uav_lost_on_its_way_home_is_a_spare_fewer_and_the_watch_goes_on() {
    // First find when UAV 0 turns home, then lose it just after.
    let quick = |f: &mut ScenarioFile| f.bases[0].turnaround_s = 300.0;
    let mut probe = Simulation::new(&watch(1.0, 30.0, quick));
    probe.run_to_end();
    let (t_home, _, _) = *sorties(&probe)
        .iter()
        .find(|e| e.1 == 0 && e.2 == Sortie::Returning)
        .expect("UAV 0 goes home within the hour");
    let at = ((t_home + 5.0) / 0.1).round() * 0.1;
    let sc = watch(1.0, 30.0, |f| {
        quick(f);
        f.incidents.push(IncidentFile::Lose { at_s: at, uav: 0 })
    });
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    assert_eq!(sim.airframes().unwrap()[0].phase, Phase::Gone);
    assert!(
        !sorties(&sim)
            .iter()
            .any(|e| e.1 == 0 && e.2 == Sortie::Landed)
    );
    let m = sim.summary();
    assert_eq!(m.uavs_lost, 1);
    assert_eq!(m.endurance.unwrap().energy_exhausted, 0);
}

#[test]
fn uavs_that_find_their_base_full_hold_over_it_until_a_charger_is_free() {
    let sc = watch(2.0, 30.0, |f| {
        f.bases[0].slots = 1;
        f.bases[0].turnaround_s = 120.0;
        f.energy.as_mut().unwrap().stagger = false;
    });
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    let log = sorties(&sim);
    let held: Vec<_> = log.iter().filter(|e| e.2 == Sortie::Holding).collect();
    assert!(!held.is_empty(), "{log:?}");
    // UAVs that held land later, one at a time as the charger frees.
    let landed_after = held
        .iter()
        .filter(|&&&(t, uav, _)| {
            log.iter()
                .any(|e| e.1 == uav && e.2 == Sortie::Landed && e.0 > t)
        })
        .count();
    assert!(landed_after > 0, "{log:?}");
}

fn refusal(edit: impl FnOnce(&mut String)) -> String {
    let mut text = surveil_core::scenario::builtin::text("watch-24h")
        .unwrap()
        .to_string();
    edit(&mut text);
    Scenario::from_toml(&text, "watch.toml")
        .unwrap_err()
        .to_string()
}

#[test]
fn bad_endurance_input_is_refused_at_its_line() {
    let line_of = |text: &str, key: &str| {
        1 + text
            .lines()
            .position(|l| l.trim_start().starts_with(key))
            .unwrap()
    };
    let base = surveil_core::scenario::builtin::text("watch-24h").unwrap();
    // A base inside an obstacle.
    let e = refusal(|t| *t = t.replace("x_m = -1000.0", "x_m = 1000.0"));
    assert!(
        e.contains("bases[0].x_m")
            && e.contains("inside obstacle")
            && e.contains(&format!(":{}", line_of(base, "x_m = -1000.0"))),
        "{e}"
    );
    // A reserve of 1.
    let e = refusal(|t| *t = t.replace("reserve_fraction = 0.2", "reserve_fraction = 1.0"));
    assert!(
        e.contains("energy.reserve_fraction")
            && e.contains(&format!(":{}", line_of(base, "reserve_fraction"))),
        "{e}"
    );
    // A pack too small to reach the ROI and come back.
    let e = refusal(|t| *t = t.replace("battery_wh = 148.0", "battery_wh = 1.0"));
    assert!(
        e.contains("energy.battery_wh") && e.contains("come back"),
        "{e}"
    );
    // More on station than the fleet.
    let e = refusal(|t| *t = t.replace("on_station = 6", "on_station = 12"));
    assert!(
        e.contains("energy.on_station") && e.contains("fleet = 10"),
        "{e}"
    );
}

#[test]
fn a_scenario_without_energy_has_no_fleet_and_no_endurance_metrics() {
    let sc = common::scenario("paper-two-obstacles", |f| f.duration_s = 10.0);
    assert!(sc.endurance().is_none());
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    assert!(sim.frame(false).fleet.is_none() && sim.summary().endurance.is_none());
    let json = serde_json::to_string(&sim.summary()).unwrap();
    assert!(!json.contains("on_station"), "{json}");
}

#[test]
fn a_day_of_watch_24h_keeps_six_on_station_and_one_airframe_fewer_does_not() {
    let day = |fleet: usize| {
        let sc = common::scenario("watch-24h", |f| {
            f.energy.as_mut().unwrap().fleet = Some(fleet)
        });
        let mut sim = Simulation::new(&sc);
        sim.run_to_end();
        (sim.summary(), sc)
    };
    let (m, sc) = day(10);
    let e = m.endurance.clone().unwrap();
    assert_eq!(m.run.duration_s, 86400.0);
    assert_eq!((e.energy_exhausted, m.safety.collisions), (0, 0), "{e:?}");
    assert!(e.on_station_fraction >= 0.99, "{e:?}");
    assert!(e.handovers >= 100, "{e:?}");
    // Tight: nine airframes miss the watch.
    let (fewer, _) = day(9);
    assert!(fewer.endurance.unwrap().on_station_fraction < 0.99);
    // Within one of the analytic bound, which the fleet never beats.
    let bound = e.fleet_bound.unwrap();
    let transit = 1000.0 / sc.dynamics().cruise_speed;
    let e_s = e.endurance_s;
    let by_hand = 6.0 * (e_s + 1800.0) / (e_s - 2.0 * transit);
    assert!((bound - by_hand).abs() < 1e-9, "{bound} vs {by_hand}");
    assert!(bound <= 10.0 && 10.0 - bound.ceil() <= 1.0, "{bound}");
    // No UAV is ever counted on station above the fleet's airframes.
    assert!(e.on_station_min <= 6 && e.fleet == 10);
}
