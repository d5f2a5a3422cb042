//! Force arrows: each field's vector per UAV, scaled to metres of arrow.

use super::colors::{self, Rgba};
use glam::DVec2;
use surveil_core::swarm::fields::Forces;

type Pick = fn(&Forces) -> DVec2;

/// The five arrow entities (relative path, colour, which vector), in the
/// article's Figure 1 colours.
pub const KINDS: [(&str, Rgba, Pick); 5] = [
    ("world/forces/goal", colors::GOAL, |f| f.goal),
    ("world/forces/obstacle", colors::OBSTACLE_FIELD, |f| {
        f.obstacle
    }),
    ("world/forces/collision", colors::COLLISION, |f| f.collision),
    ("world/forces/formation", colors::FORMATION, |f| f.formation),
    ("world/forces/total", colors::TOTAL, Forces::total),
];

/// The arrow vectors of every kind, `scale` metres per m/s², in the order of [`KINDS`].
pub fn arrows(forces: &[Forces], scale: f32) -> [Vec<[f32; 2]>; 5] {
    KINDS.map(|(_, _, pick)| {
        forces
            .iter()
            .map(|f| {
                let v = pick(f);
                [v.x as f32 * scale, v.y as f32 * scale]
            })
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_four_field_arrows_sum_to_the_total_arrow() {
        let f = Forces {
            goal: DVec2::new(1.2, -1.6),
            obstacle: DVec2::new(-30.0, 12.5),
            collision: DVec2::new(0.3, 4.0),
            formation: DVec2::new(0.01, -0.02),
        };
        let a = arrows(&[f, Forces::default()], 40.0);
        for (u, total) in a[4].iter().enumerate() {
            for (c, t) in total.iter().enumerate() {
                let sum: f32 = a[..4].iter().map(|kind| kind[u][c]).sum();
                assert!((sum - t).abs() < 1e-3, "{sum} vs {t}");
            }
        }
        assert_eq!(a[0][0], [48.0, -64.0]);
    }
}
