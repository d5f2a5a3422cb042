//! Morris screening: which of many parameters move a metric, from a few runs
//! each. A design of `r` trajectories through a grid of `p` levels in the
//! unit cube, each changing one factor at a time by Δ = p / (2 (p − 1));
//! every step gives one elementary effect `EE = (y(x ± Δ e_i) − y(x)) / ±Δ`.
//! Per factor: μ* (the mean |EE|: how much it matters), μ (the mean EE: its
//! direction), σ (the sample deviation of the EEs: how much it interacts or
//! bends), and a bootstrap confidence interval of μ*, as Morris (1991) and
//! Campolongo et al. (2007) define them and SALib computes them.
//!
//! Sampling, evaluating and analysing are separate steps: [`sample`] gives
//! the points, the caller flies them (one run per point, the same seeds at
//! every point), and [`analyse`] reads the outputs back in the points' order.

use rand::Rng;
use rand::seq::SliceRandom;

/// What a factor's unit coordinate means.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    /// A number in `[lo, hi]`, uniform in its logarithm when `log`.
    Real {
        /// Lower bound.
        lo: f64,
        /// Upper bound.
        hi: f64,
        /// Levels spaced evenly in the logarithm (both bounds > 0).
        log: bool,
    },
    /// A whole number in `[lo, hi]`.
    Integer {
        /// Lower bound.
        lo: i64,
        /// Upper bound.
        hi: i64,
    },
    /// One of these values (the unit interval cut into as many parts).
    Choice(Vec<String>),
}

/// One factor of the design: a scenario key and what its values are.
#[derive(Debug, Clone, PartialEq)]
pub struct Factor {
    /// The dotted scenario key, e.g. `schedule.quarter_s`.
    pub key: String,
    /// Its values.
    pub kind: Kind,
}

/// A factor's value at a unit coordinate.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A real number.
    Real(f64),
    /// A whole number.
    Integer(i64),
    /// A choice.
    Choice(String),
}

impl Factor {
    /// The value at unit coordinate `u ∈ [0, 1]`.
    pub fn value(&self, u: f64) -> Value {
        let u = u.clamp(0.0, 1.0);
        match &self.kind {
            Kind::Real { lo, hi, log: false } => Value::Real(lo + u * (hi - lo)),
            Kind::Real { lo, hi, log: true } => {
                Value::Real((lo.ln() + u * (hi.ln() - lo.ln())).exp())
            }
            Kind::Integer { lo, hi } => Value::Integer(lo + (u * (hi - lo) as f64).round() as i64),
            Kind::Choice(values) => {
                let k = ((u * values.len() as f64) as usize).min(values.len() - 1);
                Value::Choice(values[k].clone())
            }
        }
    }
}

/// Why a design cannot be sampled.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DesignError {
    /// Levels must be even and at least 2.
    #[error("levels = {0}: the grid needs an even number of levels, at least 2")]
    Levels(usize),
    /// No factor, or no trajectory.
    #[error("a design needs at least one factor and one trajectory")]
    Empty,
    /// A factor's bounds are not a range.
    #[error(
        "`{0}`: its bounds are not a range (lo < hi, both > 0 on a log scale; a choice needs two values)"
    )]
    Bounds(String),
    /// The grid's levels cannot reach every value of a choice.
    #[error(
        "`{key}`: the grid's {levels} levels reach {reached} of its {values} values (never {missing}); \
         give the study `levels` of {need} or more"
    )]
    Unreachable {
        /// The factor.
        key: String,
        /// The grid's levels.
        levels: usize,
        /// How many of its values the grid reaches.
        reached: usize,
        /// How many it has.
        values: usize,
        /// The first value never reached.
        missing: String,
        /// The fewest even levels that reach them all.
        need: usize,
    },
}

/// A Morris design: the factors, the grid's levels `p`, and `r` trajectories.
#[derive(Debug, Clone, PartialEq)]
pub struct Design {
    /// The factors.
    pub factors: Vec<Factor>,
    /// Levels of the grid, even (4 is usual).
    pub levels: usize,
    /// Trajectories.
    pub trajectories: usize,
}

impl Design {
    /// The step Δ = p / (2 (p − 1)) in unit coordinates.
    pub fn delta(&self) -> f64 {
        self.levels as f64 / (2.0 * (self.levels as f64 - 1.0))
    }

    /// Points per trajectory: one more than the factors.
    pub fn trajectory_len(&self) -> usize {
        self.factors.len() + 1
    }

    /// Checks the design.
    pub fn check(&self) -> Result<(), DesignError> {
        if self.levels < 2 || !self.levels.is_multiple_of(2) {
            return Err(DesignError::Levels(self.levels));
        }
        if self.factors.is_empty() || self.trajectories == 0 {
            return Err(DesignError::Empty);
        }
        for f in &self.factors {
            let ok = match &f.kind {
                Kind::Real { lo, hi, log } => {
                    lo.is_finite() && hi.is_finite() && lo < hi && (!log || *lo > 0.0)
                }
                Kind::Integer { lo, hi } => lo < hi,
                Kind::Choice(v) => v.len() >= 2,
            };
            if !ok {
                return Err(DesignError::Bounds(f.key.clone()));
            }
            if let Kind::Choice(values) = &f.kind {
                let reached = |levels: usize| -> Vec<String> {
                    let mut seen: Vec<String> = (0..levels)
                        .filter_map(|l| match f.value(l as f64 / (levels - 1) as f64) {
                            Value::Choice(v) => Some(v),
                            _ => None,
                        })
                        .collect();
                    seen.sort();
                    seen.dedup();
                    seen
                };
                let seen = reached(self.levels);
                if seen.len() < values.len() {
                    let missing = values.iter().find(|v| !seen.contains(v)).cloned();
                    // 2 n levels, 1 / (2 n − 1) apart, put a point in each
                    // value's n-th of [0, 1]: the search ends by there.
                    let need = (2..=2 * values.len())
                        .step_by(2)
                        .find(|&l| reached(l).len() == values.len())
                        .unwrap_or(2 * values.len());
                    return Err(DesignError::Unreachable {
                        key: f.key.clone(),
                        levels: self.levels,
                        reached: seen.len(),
                        values: values.len(),
                        missing: missing.unwrap_or_default(),
                        need,
                    });
                }
            }
        }
        Ok(())
    }
}

/// The design's points in the unit cube: `r` trajectories of `k + 1` points,
/// one after the other. Each starts on the grid at a point from which every
/// factor can move by Δ, and moves the factors one at a time, in a random
/// order, each up or down by Δ.
pub fn sample(design: &Design, rng: &mut impl Rng) -> Result<Vec<Vec<f64>>, DesignError> {
    design.check()?;
    let (k, p, delta) = (design.factors.len(), design.levels, design.delta());
    let step = 1.0 / (p as f64 - 1.0);
    let mut points = Vec::with_capacity(design.trajectories * (k + 1));
    for _ in 0..design.trajectories {
        // Base levels 0 .. p/2 − 1, so that base + Δ stays on the grid.
        let up: Vec<bool> = (0..k).map(|_| rng.random::<bool>()).collect();
        let mut x: Vec<f64> = (0..k)
            .map(|i| {
                let base = rng.random_range(0..p / 2) as f64 * step;
                if up[i] { base } else { base + delta }
            })
            .collect();
        let mut order: Vec<usize> = (0..k).collect();
        order.shuffle(rng);
        points.push(x.clone());
        for i in order {
            x[i] += if up[i] { delta } else { -delta };
            points.push(x.clone());
        }
    }
    Ok(points)
}

/// One factor's screening measures.
#[derive(Debug, Clone, PartialEq)]
pub struct Effects {
    /// The factor's key.
    pub key: String,
    /// Mean of |EE|.
    pub mu_star: f64,
    /// Mean of EE.
    pub mu: f64,
    /// Sample standard deviation of EE.
    pub sigma: f64,
    /// The bootstrap confidence interval of μ* at `level`: (low, high).
    pub mu_star_ci: (f64, f64),
}

/// The measures of each factor from the outputs `y` at the design's
/// `points` (in the order [`sample`] gave them), with a bootstrap of
/// `resamples` draws for the confidence interval of μ* at 95 %. Elementary
/// effects whose outputs are not finite are left out.
pub fn analyse(
    design: &Design,
    points: &[Vec<f64>],
    y: &[f64],
    resamples: usize,
    rng: &mut impl Rng,
) -> Vec<Effects> {
    let k = design.factors.len();
    let mut ee: Vec<Vec<f64>> = vec![Vec::new(); k];
    for (traj, ys) in points.chunks(k + 1).zip(y.chunks(k + 1)) {
        for j in 0..traj.len().saturating_sub(1) {
            let (a, b) = (&traj[j], &traj[j + 1]);
            let Some(i) = (0..k).find(|&i| a[i] != b[i]) else {
                continue;
            };
            let e = (ys[j + 1] - ys[j]) / (b[i] - a[i]);
            if e.is_finite() {
                ee[i].push(e);
            }
        }
    }
    design
        .factors
        .iter()
        .zip(ee)
        .map(|(f, e)| {
            let abs: Vec<f64> = e.iter().map(|x| x.abs()).collect();
            let (mu_star, _) = super::stats::mean_sd(&abs);
            let (mu, sigma) = super::stats::mean_sd(&e);
            let boot: Vec<f64> = (0..resamples)
                .map(|_| {
                    let draw: Vec<f64> = (0..abs.len())
                        .map(|_| abs[rng.random_range(0..abs.len())])
                        .collect();
                    super::stats::mean_sd(&draw).0
                })
                .collect();
            // The normal interval of SALib: μ* ± 1.96 × the bootstrap deviation.
            let half = 1.959_963_984_540_054 * super::stats::mean_sd(&boot).1;
            Effects {
                key: f.key.clone(),
                mu_star,
                mu,
                sigma,
                mu_star_ci: (mu_star - half, mu_star + half),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn a_choice_the_grid_cannot_reach_whole_is_refused_with_the_levels_it_needs() {
        let choice = |n: usize| Factor {
            key: "schedule.to_and_fro_goal".into(),
            kind: Kind::Choice((0..n).map(|i| format!("v{i}")).collect()),
        };
        let d = |n, levels| Design {
            factors: vec![choice(n), real("x")],
            levels,
            trajectories: 2,
        };
        // Four levels reach four values, not five (0, 1/3, 2/3, 1 → v0, v1, v3, v4).
        assert!(d(4, 4).check().is_ok());
        let e = d(5, 4).check().unwrap_err();
        assert_eq!(
            e.to_string(),
            "`schedule.to_and_fro_goal`: the grid's 4 levels reach 4 of its 5 values (never v2); \
             give the study `levels` of 6 or more"
        );
        assert!(d(5, 6).check().is_ok());
        assert!(d(2, 2).check().is_ok());
        assert!(d(3, 2).check().is_err());
    }

    fn real(key: &str) -> Factor {
        Factor {
            key: key.into(),
            kind: Kind::Real {
                lo: 0.0,
                hi: 1.0,
                log: false,
            },
        }
    }

    fn design(k: usize, r: usize) -> Design {
        Design {
            factors: (0..k).map(|i| real(&format!("x{i}"))).collect(),
            levels: 4,
            trajectories: r,
        }
    }

    #[test]
    fn trajectories_move_one_factor_by_delta_on_the_grid() {
        let d = design(5, 20);
        let pts = sample(&d, &mut ChaCha8Rng::seed_from_u64(3)).unwrap();
        assert_eq!(pts.len(), 20 * 6);
        let grid =
            |v: f64| ((v * 3.0) - (v * 3.0).round()).abs() < 1e-12 && (0.0..=1.0).contains(&v);
        for traj in pts.chunks(6) {
            let mut moved = [false; 5];
            for w in traj.windows(2) {
                let changed: Vec<usize> = (0..5).filter(|&i| w[0][i] != w[1][i]).collect();
                assert_eq!(changed.len(), 1);
                let i = changed[0];
                assert!(((w[1][i] - w[0][i]).abs() - d.delta()).abs() < 1e-12);
                assert!(!moved[i], "a factor moves once per trajectory");
                moved[i] = true;
            }
            assert!(traj.iter().flatten().all(|&v| grid(v)));
        }
    }

    #[test]
    fn effects_of_a_known_function() {
        // y = 4 x0 − 2 x1 + 0 x2 + 3 x3²: EE of x0 is 4 exactly, of x1 −2,
        // of x2 0; x3's depends on where it is taken (σ > 0).
        let d = design(4, 40);
        let mut rng = ChaCha8Rng::seed_from_u64(9);
        let pts = sample(&d, &mut rng).unwrap();
        let y: Vec<f64> = pts
            .iter()
            .map(|x| 4.0 * x[0] - 2.0 * x[1] + 3.0 * x[3] * x[3])
            .collect();
        let e = analyse(&d, &pts, &y, 200, &mut rng);
        assert!((e[0].mu_star - 4.0).abs() < 1e-9 && (e[0].mu - 4.0).abs() < 1e-9);
        assert!(e[0].sigma < 1e-9);
        assert!((e[1].mu_star - 2.0).abs() < 1e-9 && (e[1].mu + 2.0).abs() < 1e-9);
        assert!(e[2].mu_star < 1e-12);
        assert!(e[3].sigma > 0.1 && e[3].mu_star > 1.0);
        let (lo, hi) = e[3].mu_star_ci;
        assert!(lo < e[3].mu_star && e[3].mu_star < hi);
    }

    #[test]
    fn values_follow_each_kind() {
        let log = Factor {
            key: "g".into(),
            kind: Kind::Real {
                lo: 1.0,
                hi: 100.0,
                log: true,
            },
        };
        assert_eq!(log.value(0.5), Value::Real(10.000000000000002));
        let int = Factor {
            key: "n".into(),
            kind: Kind::Integer { lo: 3, hi: 12 },
        };
        assert_eq!(int.value(1.0 / 3.0), Value::Integer(6));
        let choice = Factor {
            key: "rule".into(),
            kind: Kind::Choice(vec!["midpoint".into(), "lanes".into()]),
        };
        assert_eq!(choice.value(1.0 / 3.0), Value::Choice("midpoint".into()));
        assert_eq!(choice.value(1.0), Value::Choice("lanes".into()));
        assert!(
            Design {
                factors: vec![choice],
                levels: 3,
                trajectories: 1
            }
            .check()
            .is_err()
        );
    }
}
