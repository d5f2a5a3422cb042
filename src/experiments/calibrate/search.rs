//! The search of a calibration: one Nelder–Mead search (argmin) per start,
//! a start being one combination of the categorical parameters' values.
//! A simplex cannot move through a choice (its unit coordinate is a step
//! function), so each choice is fixed for a whole search and the searches
//! are compared by their best objective: the categorical readings of the
//! article are each tried, on the same seeds, as whole alternatives.

use super::{CalibrateError, Calibration};
use argmin::core::{CostFunction, Executor};
use argmin::solver::neldermead::NelderMead;
use surveil_core::batch::morris::{Factor, Kind};

/// The most starts (combinations of choices) a calibration may declare.
pub const MAX_STARTS: usize = 64;

/// How many combinations the categorical factors make (1 with none).
pub fn count_starts(factors: &[Factor]) -> usize {
    factors
        .iter()
        .filter_map(|f| match &f.kind {
            Kind::Choice(v) => Some(v.len().max(1)),
            _ => None,
        })
        .fold(1usize, |a, n| a.saturating_mul(n))
}

/// Every combination, the first factor's value changing slowest: per factor,
/// the fixed unit coordinate (the centre of its value's part of [0, 1]) or
/// `None` for a factor the simplex moves.
pub fn starts(factors: &[Factor]) -> Vec<Vec<Option<f64>>> {
    let mut out: Vec<Vec<Option<f64>>> = vec![Vec::new()];
    for f in factors {
        out = match &f.kind {
            Kind::Choice(values) => out
                .iter()
                .flat_map(|s| {
                    (0..values.len()).map(move |k| {
                        let mut s = s.clone();
                        s.push(Some((k as f64 + 0.5) / values.len() as f64));
                        s
                    })
                })
                .collect(),
            _ => out
                .into_iter()
                .map(|mut s| {
                    s.push(None);
                    s
                })
                .collect(),
        };
    }
    out
}

/// The whole point of a start at the free coordinates `y`.
fn point(start: &[Option<f64>], y: &[f64]) -> Vec<f64> {
    let mut free = y.iter();
    start
        .iter()
        .map(|s| s.unwrap_or_else(|| free.next().copied().unwrap_or(0.5)))
        .collect()
}

/// One start's search: the free coordinates from a simplex about the cube's
/// centre (each vertex a quarter further along one axis); with no free
/// coordinate, the start's one point.
pub fn nelder_mead(cal: &Calibration, start: &[Option<f64>]) -> Result<(), CalibrateError> {
    let k = start.iter().filter(|s| s.is_none()).count();
    if k == 0 {
        return cal.evaluate("fit", &point(start, &[])).map(|_| ());
    }
    let mut simplex = vec![vec![0.5; k]];
    for i in 0..k {
        let mut v = vec![0.5; k];
        v[i] = 0.75;
        simplex.push(v);
    }
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(1e-6)
        .map_err(|e| CalibrateError::Search(e.to_string()))?;
    let result = Executor::new(Objective { cal, start }, solver)
        .configure(|s| s.max_iters(cal.file.iterations))
        .run();
    if (cal.stop)() {
        return Err(CalibrateError::Stopped);
    }
    result
        .map(|_| ())
        .map_err(|e| CalibrateError::Search(e.to_string()))
}

/// The objective argmin minimises: the fit objective at a start's point.
struct Objective<'c, 'a> {
    cal: &'c Calibration<'a>,
    start: &'c [Option<f64>],
}

impl CostFunction for Objective<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, y: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        self.cal
            .evaluate("fit", &point(self.start, y))
            .map(|e| e.objective)
            .map_err(|e| argmin::core::Error::msg(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn choice(key: &str, n: usize) -> Factor {
        Factor {
            key: key.into(),
            kind: Kind::Choice((0..n).map(|i| i.to_string()).collect()),
        }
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

    #[test]
    fn every_combination_of_the_choices_is_a_start_and_each_picks_its_value() {
        let f = vec![choice("a.x", 3), real("a.y"), choice("a.z", 2)];
        let s = starts(&f);
        assert_eq!(s.len(), 6);
        assert_eq!(count_starts(&f), 6);
        let mut seen: Vec<(String, String)> = s
            .iter()
            .map(|s| {
                assert_eq!(s[1], None);
                let v = |i: usize| match f[i].value(s[i].unwrap_or(f64::NAN)) {
                    surveil_core::batch::morris::Value::Choice(c) => c,
                    other => panic!("{other:?}"),
                };
                (v(0), v(2))
            })
            .collect();
        seen.sort();
        seen.dedup();
        assert_eq!(seen.len(), 6, "{seen:?}");
        assert_eq!(point(&s[0], &[0.25]), vec![1.0 / 6.0, 0.25, 0.25]);
        assert_eq!(starts(&[real("a.y")]), vec![vec![None]]);
    }
}
