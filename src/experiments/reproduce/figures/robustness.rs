//! The robustness figures: coverage and mean age when UAVs are lost, against
//! a swarm that flew fewer from the start (claim 7's rows).

use super::{Figures, write};
use crate::experiments::plots::Series;
use crate::experiments::reproduce::ReproduceError;
use crate::experiments::reproduce::claims;
use crate::experiments::reproduce::runs::{LOSSES, RunSpec, mean_sd};
use crate::experiments::table::Table;
use crate::viz::colors;
use surveil_core::swarm::schedule::Scheme;

impl Figures<'_> {
    /// The robustness figure: 6 composite UAVs losing none, one and two at a
    /// quarter of the run, against 5 and 4 from the start; coverage and mean
    /// age over time, and the rows of claim 7.
    pub(in crate::experiments::reproduce) fn robustness(
        &self,
        at: f64,
    ) -> Result<Vec<claims::Robust>, ReproduceError> {
        let mut csv = Table::new(&[
            "run",
            "t_s",
            "coverage_mean",
            "coverage_sd",
            "age_mean_s_mean",
            "age_mean_s_sd",
        ]);
        let (mut cov, mut age) = (Vec::new(), Vec::new());
        let mut rows = Vec::new();
        let after = |cfg: RunSpec| {
            // The time average of the mean age after the loss, per run, then over the seeds.
            let per_run: Vec<f64> = self
                .r
                .select(cfg)
                .iter()
                .map(|o| {
                    let later: Vec<f64> = o
                        .samples
                        .iter()
                        .filter(|s| s.t_s >= at)
                        .map(|s| s.age_mean_s)
                        .collect();
                    mean_sd(&later).0
                })
                .collect();
            mean_sd(&per_run).0
        };
        let mut drawn: Vec<RunSpec> = Vec::new();
        for lost in LOSSES {
            for (cfg, label) in [
                (
                    RunSpec {
                        lost,
                        ..RunSpec::base(Scheme::Composite, 6)
                    },
                    match lost {
                        0 => "6 UAVs, none lost".to_string(),
                        n => format!("6 UAVs, {n} lost at {at:.0} s"),
                    },
                ),
                (
                    RunSpec::base(Scheme::Composite, 6 - lost),
                    format!("{} UAVs from the start", 6 - lost),
                ),
            ] {
                // With none lost, both lines are the same runs: drawn once.
                if drawn.contains(&cfg) {
                    continue;
                }
                drawn.push(cfg);
                let c = self.r.history(cfg, |x| x.coverage);
                let a = self.r.history(cfg, |x| x.age_mean_s);
                for ((t, cm, csd), (_, am, asd)) in c.iter().zip(&a) {
                    csv.row([
                        label.to_string(),
                        t.to_string(),
                        format!("{cm:.5}"),
                        format!("{csd:.5}"),
                        format!("{am:.1}"),
                        format!("{asd:.1}"),
                    ]);
                }
                let color = colors::scheme(match (cfg.lost, cfg.uavs) {
                    (0, 6) => Scheme::Composite,
                    (_, 6) => Scheme::ToAndFro,
                    _ => Scheme::Quarter,
                });
                let color = if lost == 2 {
                    colors::lighter(color)
                } else {
                    color
                };
                cov.push(Series {
                    label: label.clone(),
                    points: c.iter().map(|&(t, m, _)| (t, m)).collect(),
                    color,
                    markers: false,
                    line: true,
                });
                age.push(Series {
                    label,
                    points: a.iter().map(|&(t, m, _)| (t, m)).collect(),
                    color,
                    markers: false,
                    line: true,
                });
            }
            if lost > 0 {
                let lossy = RunSpec {
                    lost,
                    ..RunSpec::base(Scheme::Composite, 6)
                };
                let fewer = RunSpec::base(Scheme::Composite, 6 - lost);
                rows.push(claims::Robust {
                    lost,
                    coverage: [lossy, fewer].map(|c| self.r.stat(c, |s| s.cover.coverage_final).0),
                    age_after: [after(lossy), after(fewer)],
                    collisions: self
                        .r
                        .select(lossy)
                        .iter()
                        .map(|o| o.summary.safety.collisions)
                        .sum(),
                });
            }
        }
        write(self.dir, "robustness.csv", &csv.csv())?;
        self.plot(
            "robustness_coverage.png",
            &format!("Coverage when UAVs are lost at {at:.0} s (composite, two obstacles)"),
            "time (s)",
            "coverage (fraction)",
            &cov,
        )?;
        self.plot(
            "robustness_age.png",
            &format!("Mean cell age when UAVs are lost at {at:.0} s (composite, two obstacles)"),
            "time (s)",
            "mean age (s)",
            &age,
        )?;
        Ok(rows)
    }
}
