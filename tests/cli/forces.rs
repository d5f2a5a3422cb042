//! The logged force arrows are the core's field vectors, and the four parts
//! sum to the total arrow.

use rerun::log::{Chunk, LogMsg};
use surveil::Simulation;
use surveil::viz::{Logger, VizOptions};
use surveil_core::scenario::builtin;

#[test]
fn logged_force_arrows_are_the_core_vectors_and_sum_to_the_total() {
    let sc = builtin::scenario("debug-dense").unwrap();
    let mut sim = Simulation::new(&sc);
    // Run until some UAV senses an obstacle, so the obstacle arrows are not all zero.
    let frame = loop {
        sim.step();
        let f = sim.frame(false);
        if f.forces.iter().any(|f| f.obstacle.length() > 0.1)
            && f.forces.iter().any(|f| f.formation.length() > 0.0)
        {
            break f;
        }
        assert!(!sim.finished());
    };
    let (rec, storage) = rerun::RecordingStreamBuilder::new("surveil-test")
        .memory()
        .unwrap();
    let mut logger = Logger::new(rec.clone(), "", &sc, VizOptions::default()).unwrap();
    logger.log_frame(&frame).unwrap();
    let scale = Logger::force_scale(&sc);
    let component = rerun::Arrows2D::descriptor_vectors().component;
    let mut arrows = std::collections::BTreeMap::new();
    for msg in storage.take() {
        let LogMsg::ArrowMsg(store, arrow) = &msg else {
            continue;
        };
        if store.is_blueprint() {
            continue;
        }
        let chunk = Chunk::from_arrow_msg(arrow).unwrap();
        let path = chunk.entity_path().to_string();
        if let Some(kind) = path.strip_prefix("/world/forces/") {
            let v: Vec<[f32; 2]> = chunk
                .iter_component::<rerun::components::Vector2D>(component)
                .flat_map(|row| row.iter().map(|v| v.0.0).collect::<Vec<_>>())
                .collect();
            arrows.insert(kind.to_string(), v);
        }
    }
    assert_eq!(arrows.len(), 5, "{:?}", arrows.keys());
    for (i, f) in frame.forces.iter().enumerate() {
        let expect = [
            ("goal", f.goal),
            ("obstacle", f.obstacle),
            ("collision", f.collision),
            ("formation", f.formation),
            ("total", f.total()),
        ];
        for (kind, v) in expect {
            let got = arrows[kind][i];
            assert!(
                (got[0] - v.x as f32 * scale).abs() < 1e-3
                    && (got[1] - v.y as f32 * scale).abs() < 1e-3,
                "{kind} of UAV {i}: {got:?} vs {v}"
            );
        }
        let total = arrows["total"][i];
        for (c, t) in total.iter().enumerate() {
            let parts = ["goal", "obstacle", "collision", "formation"];
            let sum: f32 = parts.iter().map(|k| arrows[*k][i][c]).sum();
            assert!((sum - t).abs() < 1e-2, "UAV {i}: {sum} vs {t}");
        }
    }
}
