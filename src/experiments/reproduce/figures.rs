//! The figures of `surveil reproduce` (Figures 8–12 and the robustness
//! figures), each with its CSV, and the tables the claims are judged on.

use super::ReproduceError;
use super::claims::{self, CoverageRow, Turns};
use super::claims::{Fig11, T90};
use super::runs::{
    FIG11_LENGTH, FIG12_UAVS, LAYOUTS, RC_AREA, RCS, Results, RunSpec, SCHEMES, SPEEDS,
    coverage_runs, mean_sd,
};
use crate::experiments::plots::{Series, line_chart};
use crate::experiments::table::Table;
use crate::viz::colors;
use std::collections::BTreeMap;
use std::path::Path;
use surveil_core::named::Named;
use surveil_core::swarm::schedule::Scheme;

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

/// The short name of a layout in file names: `two-obstacles`.
fn short(layout: &str) -> &str {
    layout.trim_start_matches("paper-")
}

/// Writes the figures and CSVs into `dir`, one after the other.
pub(super) struct Figures<'a> {
    pub(super) dir: &'a Path,
    pub(super) r: &'a Results,
    /// Simulated seconds of a run (Figure 11's: [`FIG11_LENGTH`] times it).
    pub(super) duration: f64,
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
                            speed: None,
                            lost: 0,
                            long: false,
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
                            points: h.iter().map(|&(t, m, _)| (t, 100.0 * m)).collect(),
                            color: color(s, uavs),
                            markers: false,
                            line: true,
                        });
                    }
                }
                // The article's Figure 8 is Rc = 70 m, Figure 9 Rc = 100 m, each (a) and (b) the layouts.
                let fig = if rc == RCS[0] { "fig8" } else { "fig9" };
                self.plot(
                    &format!("{fig}_coverage_{}_rc{rc}.png", short(layout)),
                    &format!("Cumulative coverage, {label}, Rc = {rc} m"),
                    "time (s)",
                    "coverage (%)",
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

    /// Figure 10, at Rc 100 m on each layout: real-time sensed area; returns
    /// mean ± sd by (layout, UAVs, scheme).
    pub(super) fn sensed(&self) -> Result<claims::Sensed, ReproduceError> {
        let mut csv = Table::new(&[
            "layout",
            "uavs",
            "scheme",
            "t_s",
            "sensed_area_m2_mean",
            "sensed_area_m2_sd",
        ]);
        let mut out = BTreeMap::new();
        for (layout, label) in LAYOUTS {
            let mut series = Vec::new();
            for uavs in [3, 6] {
                for s in SCHEMES {
                    let cfg = RunSpec::area(layout, s, uavs);
                    let h = self.r.history(cfg, |x| x.sensed_area_m2);
                    for (t, m, sd) in &h {
                        csv.row([
                            layout.to_string(),
                            uavs.to_string(),
                            s.to_string(),
                            t.to_string(),
                            format!("{m:.1}"),
                            format!("{sd:.1}"),
                        ]);
                    }
                    out.insert(
                        (label, uavs, s),
                        self.r.stat(cfg, |o| o.cover.sensed_area_mean_m2),
                    );
                    series.push(Series {
                        label: format!("{s}, {uavs} UAVs"),
                        points: h.iter().map(|&(t, m, _)| (t, m)).collect(),
                        color: color(s, uavs),
                        markers: false,
                        line: true,
                    });
                }
            }
            self.plot(
                &format!("fig10_sensed_area_{}.png", short(layout)),
                &format!("Real-time sensed area, {label}, Rc = {RC_AREA} m"),
                "time (s)",
                "real-time sensed area (m²)",
                &series,
            )?;
        }
        write(self.dir, "fig10_sensed_area.csv", &csv.csv())?;
        Ok(out)
    }

    /// Figure 11, on each layout with 3 and 6 UAVs: time to 90 % against
    /// speed. A cell some run of which never reached 90 % is drawn at the
    /// runs' length, with a black cross, and reported with its coverage.
    pub(super) fn time_to_90(&self) -> Result<Fig11, ReproduceError> {
        let cap = self.duration * FIG11_LENGTH;
        let mut csv = Table::new(&[
            "layout",
            "uavs",
            "speed_mps",
            "scheme",
            "runs",
            "reached",
            "time_to_90_s_mean",
            "time_to_90_s_sd",
            "coverage_final_mean",
        ]);
        let mut out = BTreeMap::new();
        for (layout, label) in LAYOUTS {
            let (mut series, mut never) = (Vec::new(), Vec::new());
            for uavs in [3, 6] {
                for s in SCHEMES {
                    let mut pts = Vec::new();
                    for v in SPEEDS {
                        let cfg = RunSpec::fig11(layout, s, uavs, v);
                        let runs = self.r.select(cfg);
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
                        let coverage = self.r.stat(cfg, |o| o.cover.coverage_final).0;
                        csv.row([
                            layout.to_string(),
                            uavs.to_string(),
                            v.to_string(),
                            s.to_string(),
                            runs.len().to_string(),
                            reached.len().to_string(),
                            format!("{m:.1}"),
                            format!("{sd:.1}"),
                            format!("{coverage:.4}"),
                        ]);
                        out.insert(
                            (label, uavs, s, v as u32),
                            T90 {
                                time: all.then_some(m),
                                coverage,
                            },
                        );
                        if all {
                            pts.push((v, m));
                        } else {
                            pts.push((v, cap));
                            never.push((v, cap));
                        }
                    }
                    series.push(Series {
                        label: format!("{s}, {uavs} UAVs"),
                        points: pts,
                        color: color(s, uavs),
                        markers: true,
                        line: true,
                    });
                }
            }
            if !never.is_empty() {
                series.push(Series {
                    label: format!("never reached in {cap} s (drawn at {cap} s)"),
                    points: never,
                    color: [0, 0, 0, 255],
                    markers: true,
                    line: false,
                });
            }
            self.plot(
                &format!("fig11_time_to_90_{}.png", short(layout)),
                &format!("Time to 90 % coverage, {label}, Rc = {} m", RCS[0]),
                "velocity (m/s)",
                "time to 90 % coverage (s)",
                &series,
            )?;
        }
        write(self.dir, "fig11_time_to_90.csv", &csv.csv())?;
        Ok(out)
    }

    /// Figure 12, at Rc 100 m on each layout: average real-time sensed area
    /// against the number of UAVs, the cell-based method beside the schemes.
    pub(super) fn versus_cell_based(
        &self,
    ) -> Result<BTreeMap<(claims::Layout, Scheme, u32), f64>, ReproduceError> {
        let mut csv = Table::new(&["layout", "uavs", "scheme", "sensed_area_mean_m2", "sd"]);
        let mut out = BTreeMap::new();
        for (layout, label) in LAYOUTS {
            let mut series = Vec::new();
            for s in SCHEMES.iter().copied().chain([Scheme::CellBased]) {
                let mut pts = Vec::new();
                for uavs in FIG12_UAVS {
                    let (m, sd) = self.r.stat(RunSpec::area(layout, s, uavs), |o| {
                        o.cover.sensed_area_mean_m2
                    });
                    csv.row([
                        layout.to_string(),
                        uavs.to_string(),
                        s.to_string(),
                        format!("{m:.1}"),
                        format!("{sd:.1}"),
                    ]);
                    out.insert((label, s, uavs), m);
                    pts.push((f64::from(uavs), m));
                }
                series.push(Series {
                    label: s.name().into(),
                    points: pts,
                    color: color(s, 6),
                    markers: true,
                    line: true,
                });
            }
            self.plot(
                &format!("fig12_vs_cell_based_{}.png", short(layout)),
                &format!("Average real-time covered area, {label}, Rc = {RC_AREA} m"),
                "number of UAVs",
                "average real-time covered area (m²)",
                &series,
            )?;
        }
        write(self.dir, "fig12_vs_cell_based.csv", &csv.csv())?;
        Ok(out)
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

mod robustness;
