//! Debugging obstacle avoidance: the debug scenarios fire their events (the
//! paper runs' safety is `paper_runs`).

use surveil_core::metrics::EventKind;
use surveil_core::{Simulation, scenario::builtin};

fn run(name: &str) -> Simulation {
    let sc = builtin::scenario(name).unwrap_or_else(|e| panic!("{e}"));
    let mut sim = Simulation::new(&sc);
    sim.run_to_end();
    sim
}

fn count(sim: &Simulation, pred: impl Fn(&EventKind) -> bool) -> usize {
    sim.events().iter().filter(|e| pred(&e.kind)).count()
}

#[test]
fn head_on_fires_a_near_miss_and_counts_it() {
    let sim = run("debug-head-on");
    let s = sim.summary();
    let near = count(&sim, |k| matches!(k, EventKind::NearMiss { .. }));
    assert!(near >= 1, "no near miss in a head-on encounter");
    assert_eq!(
        s.safety.collisions, 0,
        "the collision field keeps them apart"
    );
    // Each near miss is a real approach: measured from the positions alone,
    // the pair is within the near-miss distance at the event's time.
    let sc = builtin::scenario("debug-head-on").unwrap();
    let mut replay = Simulation::new(&sc);
    for e in sim.events() {
        if let EventKind::NearMiss { a, b, .. } = e.kind {
            while replay.time() < e.t - 1e-9 {
                replay.step();
            }
            let p = replay.states();
            let d = p[a].pos().distance(p[b].pos());
            assert!(
                d < sc.events().near_miss(),
                "a near miss at {} s with the pair {d} m apart",
                e.t
            );
        }
    }
    let first = sim
        .events()
        .iter()
        .find(|e| matches!(e.kind, EventKind::NearMiss { .. }))
        .unwrap();
    // 600 m apart at 20 m/s closing: they cannot meet before 15 s. The first
    // pass is at about 25 s, the later ones as they circle the goal between them.
    assert!(
        first.t > 15.0,
        "a near miss before they met, at {}",
        first.t
    );
    let mut sim = Simulation::new(&sc);
    let mut closest_first_pass = f64::INFINITY;
    while sim.time() < 40.0 {
        sim.step();
        let p = sim.states();
        closest_first_pass = closest_first_pass.min(p[0].pos().distance(p[1].pos()));
    }
    assert!(
        closest_first_pass < sc.fields().safe_radius_m
            && closest_first_pass > sc.metrics().collide_distance_m,
        "the first pass comes inside R_safe and stops short of a collision: {closest_first_pass} m"
    );
}

#[test]
fn u_trap_is_reported_stuck_or_oscillating_and_escapes_follow_stucks() {
    let sim = run("debug-u-trap");
    let trapped = count(&sim, |k| {
        matches!(k, EventKind::Stuck { .. } | EventKind::Oscillation { .. })
    });
    assert!(
        trapped >= 1,
        "the U trap must be reported: {:?}",
        sim.summary().events
    );
    let mut stuck = false;
    for e in sim.events() {
        match e.kind {
            EventKind::Stuck { .. } => stuck = true,
            EventKind::Escape { .. } => {
                assert!(stuck, "an escape at {} without a stuck before it", e.t);
                stuck = false;
            }
            _ => {}
        }
    }
    // It is still inside the U's bounding box at the end unless it escaped.
    let p = sim.states()[0].pos();
    let inside = (650.0..1050.0).contains(&p.x) && (250.0..750.0).contains(&p.y);
    assert!(
        inside || count(&sim, |k| matches!(k, EventKind::Escape { .. })) > 0,
        "left without an escape event"
    );
}

#[test]
fn narrow_gap_traps_its_uavs_and_dense_makes_fields_add_up() {
    // The gap: both UAVs end up stuck (or weaving) in front of the wall.
    let sim = run("debug-narrow-gap");
    let s = sim.summary();
    assert_eq!((s.safety.collisions, s.safety.incursions), (0, 0));
    let trapped = count(&sim, |k| {
        matches!(k, EventKind::Stuck { .. } | EventKind::Oscillation { .. })
    });
    assert!(trapped >= 2, "{:?}", s.events);
    // Dense: a sector often holds several obstacles at once, and nothing collides.
    let sc = builtin::scenario("debug-dense").unwrap();
    let mut sim = Simulation::new(&sc);
    let mut several = 0;
    while !sim.finished() {
        sim.step();
        if sim.step_count().is_multiple_of(10) {
            several += sim
                .frame(false)
                .sensed
                .iter()
                .filter(|ids| ids.len() >= 2)
                .count();
        }
    }
    let s = sim.summary();
    assert_eq!((s.safety.collisions, s.safety.incursions), (0, 0));
    assert!(
        several > 10,
        "a sector held two obstacles or more only {several} times"
    );
}
