//! Speed and turn-rate bounds at every step of long runs with random goals,
//! measured from the ground track alone.

use crate::common;

use surveil_core::Simulation;

#[test]
fn the_ground_track_keeps_the_physical_limits_at_every_step() {
    // Measured from the positions only: the speed the UAV covers ground at
    // stays in [v_min, v_max], and the turn between two successive chords
    // stays within g tan γ_max / v at the slower chord's speed, so no path
    // turns tighter than R_min. (The state's own speed is clamped by the
    // code, so checking it would check nothing.)
    for seed in [3u64, 11] {
        let sc = common::scenario("paper-five-obstacles", |f| {
            f.seed = seed;
            f.duration_s = 3000.0;
            f.swarm.uavs = Some(5);
        });
        let d = sc.dynamics();
        let h = sc.dt();
        let mut sim = Simulation::new(&sc);
        let n = sc.uavs();
        let mut history: Vec<Vec<_>> = vec![sim.states().iter().map(|s| s.pos()).collect()];
        let (mut worst_turn, mut fastest, mut slowest) = (0.0f64, 0.0f64, f64::INFINITY);
        while !sim.finished() {
            sim.step();
            history.push(sim.states().iter().map(|s| s.pos()).collect());
            if history.len() < 3 {
                continue;
            }
            let [a, b, c] = [&history[0], &history[1], &history[2]];
            for i in 0..n {
                let t = common::track(a[i], b[i], c[i], h);
                // A chord is a little shorter than the arc it cuts: 0.1 % at these turn rates.
                assert!(
                    t.faster <= d.max_speed * (1.0 + 1e-9),
                    "{} m/s over the ground",
                    t.faster
                );
                assert!(
                    t.slower >= d.min_speed * 0.999,
                    "{} m/s over the ground",
                    t.slower
                );
                let ratio = t.turn_rate / d.max_turn_rate(t.slower);
                assert!(
                    ratio <= 1.005,
                    "the track turns {ratio} times as fast as R_min allows"
                );
                worst_turn = worst_turn.max(ratio);
                fastest = fastest.max(t.faster);
                slowest = slowest.min(t.slower);
            }
            history.remove(0);
        }
        // The limits were reached, so the checks above were not empty.
        assert!(
            worst_turn > 0.95,
            "the turn-rate limit was never approached: {worst_turn}"
        );
        assert!(
            fastest > 1.2 * d.cruise_speed && slowest < 0.8 * d.cruise_speed,
            "the speed hardly moved: {slowest}..{fastest}"
        );
        println!(
            "seed {seed}: track turn ratio up to {worst_turn:.4}, ground speed {slowest:.2}..{fastest:.2} m/s"
        );
    }
}
