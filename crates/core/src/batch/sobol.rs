//! Variance-based sensitivity: Saltelli's sampling and the first-order and
//! total Sobol indices, with bootstrap confidence intervals. The estimators
//! are SALib's `sobol.analyze` without second order (Saltelli et al. 2010,
//! outputs normalised by their deviation; the interval `Z · sd` of the
//! bootstrap's estimates), so that CI can check one against the other on the
//! same outputs (`scripts/salib-check.py`).
//!
//! The sample is `n` blocks of `d + 2` points in the unit cube: a row `A` of
//! a first matrix, the `d` rows `AB_j` (A with its coordinate j from B), then
//! the row `B` of a second matrix: SALib's layout for
//! `calc_second_order=False`. A and B are drawn from the study's seeded RNG.

use rand::Rng;

/// The normal quantile of a 95 % interval.
const Z95: f64 = 1.959_963_984_540_054;

/// One factor's indices.
#[derive(Debug, Clone, PartialEq)]
pub struct Indices {
    /// The factor's key.
    pub key: String,
    /// First-order index S1: the share of the variance the factor alone explains.
    pub s1: f64,
    /// Half-width of S1's 95 % interval.
    pub s1_conf: f64,
    /// Total index ST: its share with every interaction it takes part in.
    pub st: f64,
    /// Half-width of ST's 95 % interval.
    pub st_conf: f64,
}

/// Why a Sobol design cannot be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SobolError {
    /// No factor.
    #[error("a Sobol study needs at least one parameter")]
    NoFactor,
    /// Too few base samples for a variance (or a bootstrap).
    #[error("samples = {0}: a Sobol study needs at least 2 base samples (64 or more to mean much)")]
    TooFewSamples(usize),
}

/// Points per base sample: A, the d rows AB_j, B.
pub fn block_len(d: usize) -> usize {
    d + 2
}

/// The Saltelli sample of `n` blocks over `d` factors, in SALib's order.
pub fn sample(d: usize, n: usize, rng: &mut impl Rng) -> Result<Vec<Vec<f64>>, SobolError> {
    if d == 0 {
        return Err(SobolError::NoFactor);
    }
    if n < 2 {
        return Err(SobolError::TooFewSamples(n));
    }
    let mut points = Vec::with_capacity(n * block_len(d));
    for _ in 0..n {
        let a: Vec<f64> = (0..d).map(|_| rng.random::<f64>()).collect();
        let b: Vec<f64> = (0..d).map(|_| rng.random::<f64>()).collect();
        points.push(a.clone());
        for j in 0..d {
            let mut ab = a.clone();
            ab[j] = b[j];
            points.push(ab);
        }
        points.push(b);
    }
    Ok(points)
}

/// The outputs of one block: A, AB_1..AB_d, B.
struct Block<'a>(&'a [f64]);

impl Block<'_> {
    fn a(&self) -> f64 {
        self.0[0]
    }
    fn ab(&self, j: usize) -> f64 {
        self.0[1 + j]
    }
    fn b(&self) -> f64 {
        self.0[self.0.len() - 1]
    }
}

/// S1 and ST of factor `j` over `blocks` (SALib's `first_order` and
/// `total_order`): 0 where the outputs do not vary.
fn estimate(blocks: &[Block<'_>], j: usize) -> (f64, f64) {
    let n = blocks.len() as f64;
    let y: Vec<f64> = blocks.iter().flat_map(|b| [b.a(), b.b()]).collect();
    let (lo, hi) = y
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
            (l.min(v), h.max(v))
        });
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    let var = y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / y.len() as f64;
    if hi - lo <= f64::EPSILON || var <= f64::EPSILON {
        return (0.0, 0.0);
    }
    let first = blocks
        .iter()
        .map(|b| b.b() * (b.ab(j) - b.a()))
        .sum::<f64>()
        / n;
    let total = blocks
        .iter()
        .map(|b| (b.a() - b.ab(j)).powi(2))
        .sum::<f64>()
        / n;
    (first / var, 0.5 * total / var)
}

/// The sample standard deviation (n − 1) of `v`.
fn sd(v: &[f64]) -> f64 {
    super::stats::mean_sd(v).1
}

/// The indices of each factor (`keys`, in the sample's order) from the
/// outputs `y` of [`sample`]'s points, with a bootstrap of `resamples`
/// draws of the blocks for the 95 % intervals. A block with an output that
/// is not finite is left out (with every one left out, the indices are NaN);
/// the second value is how many were.
pub fn analyse(
    keys: &[String],
    y: &[f64],
    resamples: usize,
    rng: &mut impl Rng,
) -> (Vec<Indices>, usize) {
    let d = keys.len();
    let all: Vec<&[f64]> = y.chunks_exact(block_len(d)).collect();
    let kept: Vec<&[f64]> = all
        .iter()
        .copied()
        .filter(|b| b.iter().all(|v| v.is_finite()))
        .collect();
    let dropped = all.len() - kept.len();
    if kept.len() < 2 {
        let nan = keys
            .iter()
            .map(|k| Indices {
                key: k.clone(),
                s1: f64::NAN,
                s1_conf: f64::NAN,
                st: f64::NAN,
                st_conf: f64::NAN,
            })
            .collect();
        return (nan, dropped);
    }
    // SALib normalises the outputs: (y − mean) / sd, with the population sd.
    let flat: Vec<f64> = kept.iter().flat_map(|b| b.iter().copied()).collect();
    let mean = flat.iter().sum::<f64>() / flat.len() as f64;
    let pop_sd = (flat.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / flat.len() as f64).sqrt();
    let scale = if pop_sd > 0.0 { pop_sd } else { 1.0 };
    let normal: Vec<f64> = flat.iter().map(|v| (v - mean) / scale).collect();
    let blocks: Vec<Block<'_>> = normal.chunks_exact(block_len(d)).map(Block).collect();
    let n = blocks.len();
    // One set of draws for every factor, as SALib's `r`.
    let draws: Vec<Vec<usize>> = (0..resamples)
        .map(|_| (0..n).map(|_| rng.random_range(0..n)).collect())
        .collect();
    let indices = keys
        .iter()
        .enumerate()
        .map(|(j, key)| {
            let (s1, st) = estimate(&blocks, j);
            let (boot_s1, boot_st): (Vec<f64>, Vec<f64>) = draws
                .iter()
                .map(|draw| {
                    let resampled: Vec<Block<'_>> =
                        draw.iter().map(|&i| Block(blocks[i].0)).collect();
                    estimate(&resampled, j)
                })
                .unzip();
            Indices {
                key: key.clone(),
                s1,
                s1_conf: Z95 * sd(&boot_s1),
                st,
                st_conf: Z95 * sd(&boot_st),
            }
        })
        .collect();
    (indices, dropped)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// The Ishigami function, whose indices are known in closed form.
    fn ishigami(u: &[f64]) -> f64 {
        let x: Vec<f64> = u
            .iter()
            .map(|v| -std::f64::consts::PI + 2.0 * std::f64::consts::PI * v)
            .collect();
        x[0].sin() + 7.0 * x[1].sin().powi(2) + 0.1 * x[2].powi(4) * x[0].sin()
    }

    #[test]
    fn the_layout_is_salibs() {
        let pts = sample(3, 4, &mut ChaCha8Rng::seed_from_u64(1)).unwrap();
        assert_eq!(pts.len(), 4 * 5);
        for block in pts.chunks(5) {
            let (a, b) = (&block[0], &block[4]);
            for j in 0..3 {
                for i in 0..3 {
                    let want = if i == j { b[i] } else { a[i] };
                    assert_eq!(block[1 + j][i], want);
                }
            }
        }
        assert!(sample(0, 4, &mut ChaCha8Rng::seed_from_u64(1)).is_err());
        assert!(sample(2, 1, &mut ChaCha8Rng::seed_from_u64(1)).is_err());
    }

    #[test]
    fn ishigamis_indices_are_found() {
        // Analytic: S1 = 0.314, 0.442, 0; ST = 0.558, 0.442, 0.244.
        let pts = sample(3, 8192, &mut ChaCha8Rng::seed_from_u64(7)).unwrap();
        let y: Vec<f64> = pts.iter().map(|p| ishigami(p)).collect();
        let keys: Vec<String> = ["x1", "x2", "x3"].map(String::from).to_vec();
        let (ix, dropped) = analyse(&keys, &y, 200, &mut ChaCha8Rng::seed_from_u64(2));
        assert_eq!(dropped, 0);
        let want = [(0.314, 0.558), (0.442, 0.442), (0.0, 0.244)];
        for (i, (s1, st)) in ix.iter().zip(want) {
            assert!((i.s1 - s1).abs() < 0.05, "{i:?}");
            assert!((i.st - st).abs() < 0.05, "{i:?}");
            assert!(i.s1_conf > 0.0 && i.s1_conf < 0.1, "{i:?}");
            assert!(i.st_conf > 0.0 && i.st_conf < 0.1, "{i:?}");
        }
    }

    #[test]
    fn a_factor_that_does_nothing_gets_nothing_and_bad_blocks_are_left_out() {
        let pts = sample(2, 512, &mut ChaCha8Rng::seed_from_u64(3)).unwrap();
        let mut y: Vec<f64> = pts.iter().map(|p| 3.0 * p[0]).collect();
        y[4] = f64::NAN;
        let keys: Vec<String> = ["on", "off"].map(String::from).to_vec();
        let (ix, dropped) = analyse(&keys, &y, 100, &mut ChaCha8Rng::seed_from_u64(2));
        assert_eq!(dropped, 1);
        assert!(
            (ix[0].s1 - 1.0).abs() < 0.1 && (ix[0].st - 1.0).abs() < 0.1,
            "{ix:?}"
        );
        assert_eq!((ix[1].s1, ix[1].st), (0.0, 0.0), "{ix:?}");
        let flat = vec![2.0; 512 * 4];
        let (ix, _) = analyse(&keys, &flat, 10, &mut ChaCha8Rng::seed_from_u64(2));
        assert!(ix.iter().all(|i| i.s1 == 0.0 && i.st == 0.0));
    }
}
