//! The Dryden generator against its spectra: a Welch estimate over 20
//! realisations within 10 % of Φ_u and Φ_v over a decade of frequency, the
//! intensities of MIL-F-8785C, and the same seed giving the same gusts.

use super::*;

const V: f64 = 15.0;
const H: f64 = 0.5;
const SEGMENT: usize = 2048;

fn moderate() -> TurbulenceParams {
    TurbulenceParams {
        severity: Severity::Moderate,
        height_m: 60.0,
    }
}

/// One-sided PSD per Hz of Dryden's u (`lateral = false`) or v at `f`.
fn dryden(p: &TurbulenceParams, f: f64, lateral: bool) -> f64 {
    let (s2, l) = (p.sigma().powi(2), p.scale_m());
    let x = l * std::f64::consts::TAU * f / V;
    let per_rad = if lateral {
        s2 * l / (std::f64::consts::PI * V) * (1.0 + 3.0 * x * x) / (1.0 + x * x).powi(2)
    } else {
        s2 * 2.0 * l / (std::f64::consts::PI * V) / (1.0 + x * x)
    };
    std::f64::consts::TAU * per_rad
}

/// Welch's one-sided PSD per Hz of `x` at the bins `bins` (Hann windows of
/// SEGMENT samples, half overlapping), summed into `out` (and counted).
fn welch(x: &[f64], bins: &[usize], out: &mut [f64], count: &mut usize) {
    let w: Vec<f64> = (0..SEGMENT)
        .map(|n| 0.5 - 0.5 * (std::f64::consts::TAU * n as f64 / SEGMENT as f64).cos())
        .collect();
    let norm: f64 = w.iter().map(|v| v * v).sum();
    let mut start = 0;
    while start + SEGMENT <= x.len() {
        let seg = &x[start..start + SEGMENT];
        let mean = seg.iter().sum::<f64>() / SEGMENT as f64;
        for (o, &k) in out.iter_mut().zip(bins) {
            let (mut re, mut im) = (0.0, 0.0);
            for (n, (&v, &wn)) in seg.iter().zip(&w).enumerate() {
                let a = std::f64::consts::TAU * (k * n) as f64 / SEGMENT as f64;
                re += (v - mean) * wn * a.cos();
                im -= (v - mean) * wn * a.sin();
            }
            *o += 2.0 * H * (re * re + im * im) / norm;
        }
        *count += 1;
        start += SEGMENT / 2;
    }
}

#[test]
fn the_spectra_are_drydens_within_ten_percent_over_a_decade() {
    let p = moderate();
    let t = p.scale_m() / V;
    let corner = 1.0 / (std::f64::consts::TAU * t);
    let df = 1.0 / (SEGMENT as f64 * H);
    // A decade about the corner frequency, in five log bands.
    let (lo, hi) = (corner / 3.16, corner * 3.17);
    let edges: Vec<f64> = (0..=5)
        .map(|i| lo * (hi / lo).powf(i as f64 / 5.0))
        .collect();
    let bins: Vec<usize> = ((lo / df).ceil() as usize..=(hi / df).floor() as usize).collect();
    assert!(
        hi / lo >= 9.9 && bins.len() > 20,
        "{lo}..{hi} Hz, {} bins",
        bins.len()
    );
    for lateral in [false, true] {
        let (mut sum, mut count) = (vec![0.0; bins.len()], 0);
        for realisation in 0..20 {
            let mut g = Gusts::new(&p, 7, realisation, V, H);
            // Warm-up, then 16,384 samples.
            (0..400).for_each(|_| {
                g.step();
            });
            let x: Vec<f64> = (0..16_384)
                .map(|_| {
                    let (u, v) = g.step();
                    if lateral { v } else { u }
                })
                .collect();
            welch(&x, &bins, &mut sum, &mut count);
        }
        for band in edges.windows(2) {
            let inside: Vec<usize> = (0..bins.len())
                .filter(|&i| (band[0]..band[1]).contains(&(bins[i] as f64 * df)))
                .collect();
            let est =
                inside.iter().map(|&i| sum[i] / count as f64).sum::<f64>() / inside.len() as f64;
            let want = inside
                .iter()
                .map(|&i| dryden(&p, bins[i] as f64 * df, lateral))
                .sum::<f64>()
                / inside.len() as f64;
            let ratio = est / want;
            eprintln!(
                "{} {:.4}-{:.4} Hz: x{ratio:.3}",
                if lateral { "v" } else { "u" },
                band[0],
                band[1]
            );
            assert!(
                (0.9..1.1).contains(&ratio),
                "{} gust, {:.4}–{:.4} Hz: {est:.4} against {want:.4} (×{ratio:.3})",
                if lateral { "lateral" } else { "longitudinal" },
                band[0],
                band[1]
            );
        }
    }
}

#[test]
fn the_intensities_are_mil_f_8785cs_and_the_same_seed_gives_the_same_gusts() {
    // 30 knots at 20 ft, 60 m up: σ_w = 1.54 m/s, σ_u = σ_w / (0.177 + 0.000823 h)^0.4.
    let p = moderate();
    let h_ft: f64 = 60.0 / 0.3048;
    let want = 0.1 * 30.0 * 0.514_444 / (0.177 + 0.000823 * h_ft).powf(0.4);
    assert!((p.sigma() - want).abs() < 1e-12 && (2.3..2.45).contains(&p.sigma()));
    assert!((p.scale_m() - h_ft / (0.177 + 0.000823 * h_ft).powf(1.2) * 0.3048).abs() < 1e-9);
    let light = TurbulenceParams {
        severity: Severity::Light,
        ..p
    };
    let severe = TurbulenceParams {
        severity: Severity::Severe,
        ..p
    };
    assert!((light.sigma() * 2.0 - p.sigma()).abs() < 1e-12);
    assert!((severe.sigma() * 2.0 - 3.0 * p.sigma()).abs() < 1e-12);
    let run = |seed, id| {
        let mut g = Gusts::new(&p, seed, id, V, 0.1);
        (0..100).map(|_| g.step()).collect::<Vec<_>>()
    };
    assert_eq!(run(3, 1), run(3, 1));
    assert_ne!(run(3, 1), run(3, 2));
    assert_ne!(run(3, 1), run(4, 1));
    assert!(
        TurbulenceParams {
            height_m: 400.0,
            ..p
        }
        .validate()
        .is_err()
    );
}
