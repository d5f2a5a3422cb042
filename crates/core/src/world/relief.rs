//! Generated terrain (docs/MODEL.md §9): hills, a ridge with a pass, a
//! valley, over the ROI, drawn from a seed.

use super::{Roi, Terrain, TerrainError};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The shape of a generated terrain.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, strum::Display, strum::IntoStaticStr, strum::VariantArray,
)]
#[strum(serialize_all = "kebab-case")]
#[non_exhaustive]
pub enum Relief {
    /// Level ground at 0 m.
    Flat,
    /// Six to ten round hills (Gaussian bumps) at places drawn from the seed.
    Hills,
    /// A ridge running south to north across the ROI's middle, with one pass
    /// (80 % lower) at a latitude drawn from the seed.
    Ridge,
    /// A valley running south to north: high ground east and west of it.
    Valley,
}

/// The terrain of `relief` over `roi`: posts `post_m` apart from `(0, 0)`
/// reaching at least to `(W, H)`, heights up to about `height_m`, drawn
/// from `seed` (the same seed, the same ground).
pub fn generate(
    relief: Relief,
    roi: &Roi,
    height_m: f64,
    post_m: f64,
    seed: u64,
) -> Result<Terrain, TerrainError> {
    if !(post_m.is_finite() && post_m > 0.0) {
        return Err(TerrainError::Spacing(post_m));
    }
    let count = |len: f64| (len / post_m).ceil().max(1.0) as usize + 1;
    let (nx, ny) = (count(roi.width), count(roi.height));
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (w, h) = (roi.width, roi.height);
    let side = w.min(h);
    let bump = |dx: f64, dy: f64, s: f64| (-(dx * dx + dy * dy) / (2.0 * s * s)).exp();
    let shape: Box<dyn Fn(f64, f64) -> f64> = match relief {
        Relief::Flat => Box::new(|_, _| 0.0),
        Relief::Hills => {
            let k = rng.random_range(6..=10);
            let hills: Vec<[f64; 4]> = (0..k)
                .map(|_| {
                    [
                        rng.random_range(0.0..w),
                        rng.random_range(0.0..h),
                        rng.random_range(0.06..0.16) * side,
                        rng.random_range(0.4..1.0) * height_m,
                    ]
                })
                .collect();
            Box::new(move |x, y| {
                let sum: f64 = hills
                    .iter()
                    .map(|&[cx, cy, s, a]| a * bump(x - cx, y - cy, s))
                    .sum();
                sum.min(height_m)
            })
        }
        Relief::Ridge => {
            let pass_y = rng.random_range(0.3..0.7) * h;
            let (crest, spread, pass_w) = (0.5 * w, 0.08 * w, 0.06 * h);
            Box::new(move |x, y| {
                let pass = 0.8 * bump(0.0, y - pass_y, pass_w);
                height_m * bump(x - crest, 0.0, spread) * (1.0 - pass)
            })
        }
        Relief::Valley => {
            let spread = 0.2 * w;
            Box::new(move |x, _| height_m * (1.0 - bump(x - 0.5 * w, 0.0, spread)))
        }
    };
    let heights = (0..ny)
        .flat_map(|j| (0..nx).map(move |i| (i, j)))
        .map(|(i, j)| shape(i as f64 * post_m, j as f64 * post_m))
        .collect();
    Terrain::new(glam::DVec2::ZERO, post_m, nx, ny, heights)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;
    use strum::VariantArray;

    const ROI: Roi = Roi {
        width: 2000.0,
        height: 1500.0,
    };

    #[test]
    fn each_relief_covers_the_roi_and_the_same_seed_gives_the_same_ground() {
        for &relief in Relief::VARIANTS {
            let t = generate(relief, &ROI, 120.0, 25.0, 3).unwrap();
            assert!(
                super::super::dem::check_covers(&t, &ROI).is_ok(),
                "{relief}"
            );
            assert!(
                t.max_height() <= 120.0 + 1e-9,
                "{relief}: {}",
                t.max_height()
            );
            assert_eq!(
                t,
                generate(relief, &ROI, 120.0, 25.0, 3).unwrap(),
                "{relief}"
            );
        }
        let a = generate(Relief::Hills, &ROI, 120.0, 25.0, 3).unwrap();
        let b = generate(Relief::Hills, &ROI, 120.0, 25.0, 4).unwrap();
        assert_ne!(a, b, "another seed, other hills");
        assert!(a.max_height() > 40.0, "hills rise: {}", a.max_height());
    }

    #[test]
    fn the_ridge_has_one_pass_far_lower_than_its_crest() {
        let t = generate(Relief::Ridge, &ROI, 300.0, 20.0, 9).unwrap();
        let crest: Vec<f64> = (0..=150)
            .map(|k| t.height_at(DVec2::new(1000.0, k as f64 * 10.0)))
            .collect();
        let (low, high) = crest
            .iter()
            .fold((f64::INFINITY, 0.0_f64), |(l, h), &v| (l.min(v), h.max(v)));
        assert!(high > 290.0 && low < 0.25 * high, "crest {low}..{high}");
        // Far from the crest the ground is low.
        assert!(t.height_at(DVec2::new(100.0, 700.0)) < 5.0);
        assert!(generate(Relief::Ridge, &ROI, 300.0, 0.0, 9).is_err());
    }
}
