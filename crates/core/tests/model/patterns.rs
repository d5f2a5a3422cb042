//! The planned patterns flown (docs/MODEL.md §4d) on the paper's two-obstacle
//! layout with 6 UAVs over 4800 s, at Rc 70 and 100 m: no collision or
//! incursion, 99 % coverage, the freshness ratio to the bound (§9c) and the
//! mean age near what the plan predicts before it is flown
//! ([`predicted_age`]: the UAVs on their paths at the speed the pull holds,
//! no field): the lawnmower within 10 % and 2× the bound, the loop within
//! 15 % and 1.6×. The 1.25× for the loop is not met
//! (docs/MODEL.md §4d says why).

use crate::common;
use surveil_core::scenario::file::IncidentFile;
use surveil_core::sim::predicted_age;
use surveil_core::{Scheme, Simulation};

/// The run of `scheme` at `rc`, and the mean age its plan predicts.
fn fly(scheme: Scheme, rc: f64) -> (surveil_core::Summary, f64) {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.scheme = scheme;
        f.sensing.rc_m = rc;
    });
    let predicted = predicted_age(&sc).expect("a plan");
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    (sim.summary(), predicted)
}

/// Flies `scheme` at both radii; each run safe, covering, within
/// `ratio_max` of the bound and `off_max` of its prediction.
fn check(scheme: Scheme, ratio_max: f64, off_max: f64) {
    for rc in [70.0, 100.0] {
        let (s, predicted) = fly(scheme, rc);
        let m = &s.cover;
        let ratio = m.age_vs_bound.unwrap();
        println!(
            "{scheme}, Rc {rc}: mean age {:.0} s, predicted {predicted:.0} s ({:.2}× of the bound), \
             bound {:.0} s, ratio {ratio:.3}; coverage {:.4}; collisions {}, incursions {}",
            m.age_mean_time_avg_s,
            predicted / m.age_bound_s,
            m.age_bound_s,
            m.coverage_final,
            s.safety.collisions,
            s.safety.incursions
        );
        assert_eq!(
            (s.safety.collisions, s.safety.incursions),
            (0, 0),
            "Rc {rc}"
        );
        assert!(m.coverage_final >= 0.99, "Rc {rc}: {}", m.coverage_final);
        assert!(ratio <= ratio_max, "Rc {rc}: {ratio}");
        let off = (m.age_mean_time_avg_s - predicted).abs() / predicted;
        assert!(
            off <= off_max,
            "Rc {rc}: {} vs {predicted} predicted",
            m.age_mean_time_avg_s
        );
    }
}

#[test]
fn the_loop_flies_near_its_plan_and_within_1_6_of_the_bound() {
    // The loop flies above its plan by the cells the obstacle field keeps
    // it from (it holds the UAVs about 55 m off the paper's obstacles).
    check(Scheme::Loop, 1.6, 0.15);
}

#[test]
fn the_lawnmower_flies_near_its_plan_and_within_twice_the_bound() {
    check(Scheme::Lawnmower, 2.0, 0.10);
}

/// The paper layout flying `scheme` with UAV 1 lost at 600 s.
fn losing(scheme: Scheme) -> Simulation {
    let sc = common::scenario("paper-two-obstacles", |f| {
        f.scheme = scheme;
        f.duration_s = 3000.0;
        f.incidents = vec![IncidentFile::Lose {
            at_s: 600.0,
            uav: 1,
        }];
    });
    Simulation::new(&sc)
}

#[test]
fn a_loop_respaces_its_uavs_after_a_loss() {
    let mut sim = losing(Scheme::Loop);
    // The gaps along the loop between the UAVs left, largest over smallest.
    let spread = |sim: &Simulation| {
        let p = sim.pattern().unwrap();
        let ids: Vec<usize> = (0..6).filter(|&id| p.path_of(id).is_some()).collect();
        let len = p.paths()[p.path_of(ids[0]).unwrap()].length();
        let mut arcs: Vec<f64> = ids
            .iter()
            .map(|&id| p.arc_of(id).unwrap().rem_euclid(len))
            .collect();
        arcs.sort_by(f64::total_cmp);
        let gaps: Vec<f64> = (0..arcs.len())
            .map(|k| (arcs[(k + 1) % arcs.len()] - arcs[k]).rem_euclid(len))
            .collect();
        (
            ids.len(),
            gaps.iter().cloned().fold(0.0, f64::max)
                / gaps.iter().cloned().fold(f64::INFINITY, f64::min),
        )
    };
    sim.advance(6010);
    let (n, just_after) = spread(&sim);
    assert_eq!(n, 5);
    // The lost UAV's slot is a double gap at first.
    assert!(just_after > 1.8, "{just_after}");
    sim.run_to_end();
    let (_, later) = spread(&sim);
    assert!(
        later < 1.3,
        "2400 s after the loss the gaps are {later}× apart"
    );
    assert_eq!(sim.summary().safety.collisions, 0);
}

#[test]
fn a_lawnmower_cuts_its_strips_again_for_the_uavs_left() {
    let mut sim = losing(Scheme::Lawnmower);
    assert_eq!(sim.pattern().unwrap().strips().len(), 6);
    sim.run_to_end();
    let p = sim.pattern().unwrap();
    let strips = p.strips();
    assert_eq!(strips.len(), 5);
    assert!(
        strips.iter().all(|(id, _)| *id != 1),
        "the lost UAV keeps no strip"
    );
    let height: f64 = strips.iter().map(|(_, r)| r.roi.height).sum();
    assert!(
        (height - 2000.0).abs() < 1e-9,
        "the strips still tile the ROI: {height}"
    );
    let s = sim.summary();
    assert!(
        s.cover.coverage_final >= 0.99 && s.safety.collisions == 0,
        "{:?}",
        s.cover
    );
}
