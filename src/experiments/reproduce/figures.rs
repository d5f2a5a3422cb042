//! The figures of `surveil reproduce` (Figures 8–12 and the robustness
//! figures), each with its CSV, and the tables the claims are judged on.

use super::ReproduceError;
use super::claims::{self, CoverageRow, Turns};
use super::runs::{
    FIG12_UAVS, LAYOUTS, LOSSES, RCS, Results, RunSpec, SCHEMES, SPEEDS, coverage_runs, mean_sd,
};
use crate::experiments::plots::{Series, line_chart};
use crate::experiments::table::Table;
use crate::named::Named;
use crate::swarm::schedule::Scheme;
use crate::viz::colors;
use std::collections::BTreeMap;
use std::path::Path;

pub(super) fn write(dir: &Path, name: &str, text: &str) -> Result<(), ReproduceError> {
    let path = dir.join(name);
    std::fs::write(&path, text).map_err(|e| ReproduceError::Write(path, e))
}

/// A scheme's colour, lighter for its 3-UAV series.
fn color(s: Scheme, uavs: u32) -> [u8; 4] {
    let c = colors::scheme(s);
    if uavs == 3 { colors::lighter(c) } else { c }
}

/// The mean of a per-UAV count.
fn per_uav(v: &[u32]) -> f64 {
    v.iter().map(|&x| f64::from(x)).sum::<f64>() / v.len().max(1) as f64
}

/// Writes the figures and CSVs into `dir`, one after the other.
pub(super) struct Figures<'a> {
    pub(super) dir: &'a Path,
    pub(super) r: &'a Results,
}

impl Figures<'_> {
    fn plot(
        &self,
        name: &str,
        title: &str,
        x: &str,
        y: &str,
        series: &[Series],
    ) -> Result<(), ReproduceError> {
        line_chart(&self.dir.join(name), title, x, y, series).map_err(ReproduceError::Plot)
    }

    /// Figures 8 and 9: coverage histories; returns the table of final coverage.
    pub(super) fn coverage(&self) -> Result<Vec<CoverageRow>, ReproduceError> {
        let mut csv = Table::new(&[
            "layout",
            "rc_m",
            "uavs",
            "scheme",
            "t_s",
            "coverage_mean",
            "coverage_sd",
        ]);
        for (layout, label) in LAYOUTS {
            for rc in RCS {
                let mut series = Vec::new();
                for uavs in [3, 6] {
                    for s in SCHEMES {
                        let cfg = RunSpec {
                            layout,
                            scheme: s,
                            uavs,
                            rc,
                            speed: 10.0,
                            lost: 0,
                        };
                        let h = self.r.history(cfg, |x| x.coverage);
                        for (t, m, sd) in &h {
                            csv.row([
                                layout.to_string(),
                                rc.to_string(),
                                uavs.to_string(),
                                s.to_string(),
                                t.to_string(),
                                format!("{m:.5}"),
                                format!("{sd:.5}"),
                            ]);
                        }
                        series.push(Series {
                            label: format!("{s}, {uavs} UAVs"),
                            points: h.iter().map(|&(t, m, _)| (t, m)).collect(),
                            color: color(s, uavs),
                            markers: false,
                        });
                    }
                }
                let fig = if layout == LAYOUTS[0].0 {
                    "fig8"
                } else {
                    "fig9"
                };
                self.plot(
                    &format!(
                        "{fig}_coverage_{}_rc{rc}.png",
                        layout.trim_start_matches("paper-")
                    ),
                    &format!("Cumulative coverage, {label}, Rc = {rc} m"),
                    "time (s)",
                    "coverage (fraction)",
                    &series,
                )?;
            }
        }
        write(self.dir, "fig8_9_coverage.csv", &csv.csv())?;
        let rows = coverage_runs()
            .chunks(3)
            .map(|c| CoverageRow {
                layout: LAYOUTS
                    .iter()
                    .find(|l| l.0 == c[0].layout)
                    .map_or("", |l| l.1),
                rc: c[0].rc,
                uavs: c[0].uavs,
                coverage: [0, 1, 2].map(|k| self.r.stat(c[k], |s| s.cover.coverage_final).0),
            })
            .collect();
        Ok(rows)
    }

    /// Figure 10: real-time sensed area; returns mean ± sd by (UAVs, scheme).
    pub(super) fn sensed(&self) -> Result<claims::Sensed, ReproduceError> {
        let mut csv = Table::new(&[
            "uavs",
            "scheme",
            "t_s",
            "sensed_area_m2_mean",
            "sensed_area_m2_sd",
        ]);
        let mut series = Vec::new();
        let mut out = BTreeMap::new();
        for uavs in [3, 6] {
            for s in SCHEMES {
                let cfg = RunSpec::base(s, uavs);
                let h = self.r.history(cfg, |x| x.sensed_area_m2);
                for (t, m, sd) in &h {
                    csv.row([
                        uavs.to_string(),
                        s.to_string(),
                        t.to_string(),
                        format!("{m:.1}"),
                        format!("{sd:.1}"),
                    ]);
                }
                out.insert((uavs, s), self.r.stat(cfg, |o| o.cover.sensed_area_mean_m2));
                series.push(Series {
                    label: format!("{s}, {uavs} UAVs"),
                    points: h.iter().map(|&(t, m, _)| (t, m)).collect(),
                    color: color(s, uavs),
                    markers: false,
                });
            }
        }
        write(self.dir, "fig10_sensed_area.csv", &csv.csv())?;
        self.plot(
            "fig10_sensed_area.png",
            "Real-time sensed area, two obstacles",
            "time (s)",
            "sensed area (m²)",
            &series,
        )?;
        Ok(out)
    }

    /// Figure 11: time to 90 % against speed; `None` where some run never reached it.
    pub(super) fn time_to_90(
        &self,
    ) -> Result<BTreeMap<(Scheme, u32), Option<f64>>, ReproduceError> {
        let mut csv = Table::new(&[
            "speed_mps",
            "scheme",
            "runs",
            "reached",
            "time_to_90_s_mean",
            "time_to_90_s_sd",
        ]);
        let mut series = Vec::new();
        let mut out = BTreeMap::new();
        for s in SCHEMES {
            let mut pts = Vec::new();
            for v in SPEEDS {
                let runs = self.r.select(RunSpec {
                    speed: v,
                    ..RunSpec::base(s, 6)
                });
                let reached: Vec<f64> = runs
                    .iter()
                    .filter_map(|o| o.summary.cover.time_to_90_s)
                    .collect();
                let all = reached.len() == runs.len() && !runs.is_empty();
                let (m, sd) = if all {
                    mean_sd(&reached)
                } else {
                    (f64::NAN, f64::NAN)
                };
                csv.row([
                    v.to_string(),
                    s.to_string(),
                    runs.len().to_string(),
                    reached.len().to_string(),
                    format!("{m:.1}"),
                    format!("{sd:.1}"),
                ]);
                out.insert((s, v as u32), all.then_some(m));
                pts.push((v, m));
            }
            series.push(Series {
                label: s.name().into(),
                points: pts,
                color: color(s, 6),
                markers: true,
            });
        }
        write(self.dir, "fig11_time_to_90.csv", &csv.csv())?;
        self.plot(
            "fig11_time_to_90.png",
            "Time to 90 % coverage, two obstacles, 6 UAVs (missing: never reached)",
            "speed (m/s)",
            "time to 90 % (s)",
            &series,
        )?;
        Ok(out)
    }

    /// Figure 12: average real-time sensed area against the cell-based method.
    pub(super) fn versus_cell_based(&self) -> Result<BTreeMap<(Scheme, u32), f64>, ReproduceError> {
        let mut csv = Table::new(&["uavs", "scheme", "sensed_area_mean_m2", "sd"]);
        let mut series = Vec::new();
        let mut out = BTreeMap::new();
        for s in SCHEMES.iter().copied().chain([Scheme::CellBased]) {
            let mut pts = Vec::new();
            for uavs in FIG12_UAVS {
                let (m, sd) = self
                    .r
                    .stat(RunSpec::base(s, uavs), |o| o.cover.sensed_area_mean_m2);
                csv.row([
                    uavs.to_string(),
                    s.to_string(),
                    format!("{m:.1}"),
                    format!("{sd:.1}"),
                ]);
                out.insert((s, uavs), m);
                pts.push((f64::from(uavs), m));
            }
            series.push(Series {
                label: s.name().into(),
                points: pts,
                color: color(s, 6),
                markers: true,
            });
        }
        write(self.dir, "fig12_vs_cell_based.csv", &csv.csv())?;
        self.plot(
            "fig12_vs_cell_based.png",
            "Average real-time sensed area against the cell-based method",
            "UAVs",
            "mean sensed area (m²)",
            &series,
        )?;
        Ok(out)
    }

    /// The robustness figure: 6 composite UAVs losing none, one and two at a
    /// quarter of the run, against 5 and 4 from the start; coverage and mean
    /// age over time, and the rows of claim 7.
    pub(super) fn robustness(&self, at: f64) -> Result<Vec<claims::Robust>, ReproduceError> {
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
                if lost == 0 && cfg.lost == 0 && label.contains("from the start") {
                    continue; // the same runs as "6 UAVs, 0 lost"
                }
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
                });
                age.push(Series {
                    label,
                    points: a.iter().map(|&(t, m, _)| (t, m)).collect(),
                    color,
                    markers: false,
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

    /// Turns per UAV and goal switches, two obstacles, 6 UAVs.
    pub(super) fn turns(&self) -> Result<BTreeMap<Scheme, Turns>, ReproduceError> {
        let mut csv = Table::new(&[
            "scheme",
            "turns_90_per_uav_mean",
            "turns_180_per_uav_mean",
            "goal_switches_mean",
        ]);
        let mut out = BTreeMap::new();
        for s in SCHEMES {
            let cfg = RunSpec::base(s, 6);
            let t = Turns {
                t90: self.r.stat(cfg, |o| per_uav(&o.turns.turns_90_per_uav)).0,
                t180: self.r.stat(cfg, |o| per_uav(&o.turns.turns_180_per_uav)).0,
                // The first goal is logged as a switch at t = 0: not a switch.
                switches: self
                    .r
                    .stat(cfg, |o| {
                        o.events.get("scheme_switch").copied().unwrap_or(1) as f64 - 1.0
                    })
                    .0,
            };
            csv.row([
                s.to_string(),
                format!("{:.1}", t.t90),
                format!("{:.1}", t.t180),
                format!("{:.1}", t.switches),
            ]);
            out.insert(s, t);
        }
        write(self.dir, "turns.csv", &csv.csv())?;
        Ok(out)
    }
}
