//! Arbitrary bytes through parsing, validation and a short simulation: no
//! panic, and the state stays finite. Run: `cargo +nightly fuzz run scenario`.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(sc) = surveil_core::Scenario::from_toml(text, "fuzz.toml") else { return };
    // Keep each execution short: small swarms and grids only.
    let cells = (sc.world.roi.width / sc.world.cell) * (sc.world.roi.height / sc.world.cell);
    if sc.uavs() > 64 || cells > 250_000.0 || sc.world.obstacles.len() > 64 {
        return;
    }
    let mut sim = surveil_core::Simulation::new(&sc);
    for _ in 0..50 {
        if sim.finished() {
            break;
        }
        sim.step();
    }
    for s in sim.states() {
        assert!(s.v.is_finite() && s.theta.is_finite() && s.x.is_finite() && s.y.is_finite(), "{s:?}");
    }
    let _ = sim.frame(true);
    let _ = sim.summary().to_json();
});
