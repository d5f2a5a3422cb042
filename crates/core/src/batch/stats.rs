//! Statistics over runs.

/// Mean and sample standard deviation of `v` (the deviation 0 for one value;
/// both NaN for none). Infinities are kept: a caller that wants them out
/// filters first.
pub fn mean_sd(v: &[f64]) -> (f64, f64) {
    if v.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    if v.len() == 1 {
        return (m, 0.0);
    }
    let var = v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0);
    (m, var.sqrt())
}

#[cfg(test)]
mod tests {
    use super::mean_sd;

    #[test]
    fn mean_and_sample_deviation() {
        let (m, sd) = mean_sd(&[0.4, 0.6]);
        assert!((m - 0.5).abs() < 1e-12 && (sd - 0.02f64.sqrt()).abs() < 1e-12);
        assert_eq!(mean_sd(&[3.0]), (3.0, 0.0));
        assert!(mean_sd(&[]).0.is_nan());
    }
}
