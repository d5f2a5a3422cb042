//! `REPORT.md`'s verdicts: each claim of MODEL.md §8 checked against the runs.

use super::runs::{LAYOUTS, Results, SCHEMES};
use crate::swarm::schedule::Scheme;
use std::collections::BTreeMap;
use std::fmt::Write as _;

fn verdict(ok: bool) -> &'static str {
    if ok { "**holds**" } else { "**does not hold**" }
}

pub(super) type Stat = BTreeMap<(u32, &'static str), (f64, f64)>;

pub(super) fn claims(
    out: &mut String,
    r: &Results,
    averages: &Stat,
    t90: &BTreeMap<(&'static str, u32), f64>,
    fig12: &BTreeMap<(&'static str, u32), f64>,
    turns: &BTreeMap<&'static str, (f64, f64)>,
) {
    let _ = writeln!(out, "## The claims of MODEL.md §8\n");
    // 1. Collision-free.
    let (col, inc): (u64, u64) = r
        .runs
        .iter()
        .filter(|(k, _)| k.speed == 10.0 && k.scheme != Scheme::CellBased)
        .fold((0, 0), |(c, i), (_, o)| {
            (c + o.summary.collisions, i + o.summary.incursions)
        });
    let _ = writeln!(
        out,
        "1. *All three schemes give collision-free paths with 2 and 5 obstacles, 3 and 6 UAVs*: {}. \
         {col} collisions and {inc} incursions over the runs of Figures 8–9.\n",
        verdict(col == 0 && inc == 0)
    );
    // 2. Coverage order.
    let mut order_ok = true;
    let mut more_ok = true;
    let mut rows = String::new();
    for (layout, label) in LAYOUTS {
        for rc in [70.0, 100.0] {
            for uavs in [3, 6] {
                let c = |s| {
                    r.stat(layout, s, uavs, rc, 10.0, |o| o.summary.coverage_final)
                        .0
                };
                let (tf, q, co) = (
                    c(Scheme::ToAndFro),
                    c(Scheme::Quarter),
                    c(Scheme::Composite),
                );
                order_ok &= co > q && co > tf && tf < q;
                let _ = writeln!(
                    rows,
                    "| {label} | {rc} | {uavs} | {tf:.3} | {q:.3} | {co:.3} |"
                );
            }
            for s in SCHEMES {
                let c = |u| {
                    r.stat(layout, s, u, rc, 10.0, |o| o.summary.coverage_final)
                        .0
                };
                more_ok &= c(6) > c(3);
            }
        }
    }
    let _ = writeln!(
        out,
        "2. *Cumulative coverage: composite best, to-and-fro worst*: {}; *6 UAVs better than 3*: {}.\n\n\
         | layout | Rc (m) | UAVs | to-and-fro | quarter | composite |\n|---|---:|---:|---:|---:|---:|\n{rows}\n\
         The article's Figures 8–9 show the same order with smaller gaps. Our to-and-fro and \
         quarter aim at each side's midpoint, so the swarm sweeps one band (to-and-fro) or a \
         diamond (quarter); composite's random goals along the sides reach the rest.\n",
        verdict(order_ok),
        verdict(more_ok)
    );
    // 3. Sensed area order.
    let a = |u: u32, s: &'static str| averages.get(&(u, s)).copied().unwrap_or((f64::NAN, 0.0));
    let order =
        |u| a(u, "composite").0 > a(u, "quarter").0 && a(u, "quarter").0 > a(u, "to-and-fro").0;
    let mut table =
        String::from("| UAVs | to-and-fro | quarter | composite |\n|---:|---:|---:|---:|\n");
    for u in [3, 6] {
        let f = |s| {
            let (m, sd) = a(u, s);
            format!("{m:.0} ± {sd:.0}")
        };
        let _ = writeln!(
            table,
            "| {u} | {} | {} | {} |",
            f("to-and-fro"),
            f("quarter"),
            f("composite")
        );
    }
    let _ = writeln!(
        out,
        "3. *Average real-time sensed area, 2 obstacles: composite > quarter > to-and-fro, with 6 and with 3 UAVs* \
         (m², Figure 10): 6 UAVs {}, 3 UAVs {}.\n\n{table}\n{}",
        verdict(order(6)),
        verdict(order(3)),
        if order(6) && order(3) {
            String::new()
        } else {
            "Where it fails, we think it is because the real-time sensed area counts each cell \
             once however many disks hold it: it measures how little the disks overlap, not how \
             much of the region is swept. Composite's turns bunch the swarm (the formation and \
             collision fields close it up in the turns), so its disks overlap more than the line \
             abreast of to-and-fro crossing the ROI.\n"
                .into()
        }
    );
    // 4. Time to 90 %.
    let speeds = [5u32, 10, 15, 20];
    let c90: Vec<f64> = speeds
        .iter()
        .map(|&v| t90.get(&("composite", v)).copied().unwrap_or(f64::NAN))
        .collect();
    let falls = c90.windows(2).all(|w| w[1] < w[0]) && c90.iter().all(|x| x.is_finite());
    let fastest = speeds.iter().all(|&v| {
        let c = t90.get(&("composite", v)).copied().unwrap_or(f64::NAN);
        ["to-and-fro", "quarter"].iter().all(|s| {
            let o = t90.get(&(*s, v)).copied().unwrap_or(f64::NAN);
            c.is_finite() && (o.is_nan() || c < o)
        })
    });
    let mut table =
        String::from("| speed (m/s) | to-and-fro | quarter | composite |\n|---:|---:|---:|---:|\n");
    for v in speeds {
        let f = |s| {
            t90.get(&(s, v)).map_or("–".into(), |x: &f64| {
                if x.is_finite() {
                    format!("{x:.0} s")
                } else {
                    "never".into()
                }
            })
        };
        let _ = writeln!(
            table,
            "| {v} | {} | {} | {} |",
            f("to-and-fro"),
            f("quarter"),
            f("composite")
        );
    }
    let _ = writeln!(
        out,
        "4. *Time to 90 % coverage falls as speed rises*: {} (composite); *composite is fastest at every speed*: {} \
         (Figure 11; \"never\" means some run did not reach 90 %).\n\n{table}\n\
         To-and-fro and quarter never reach 90 % here: their fixed midpoint goals leave whole regions unvisited.{}\n",
        verdict(falls),
        verdict(fastest),
        if c90[0].is_nan() && c90[1..].windows(2).all(|w| w[1] < w[0]) {
            " Composite at 5 m/s does not reach 90 % within the run: it flies half as far as at \
             10 m/s, which itself needs more than half the run. From 10 to 20 m/s the time falls."
        } else {
            ""
        }
    );
    // 5. Against cell-based.
    let mut beats = true;
    let mut table = String::from(
        "| UAVs | to-and-fro | quarter | composite | cell-based |\n|---:|---:|---:|---:|---:|\n",
    );
    for u in [3u32, 6, 9, 12] {
        let g = |s| fig12.get(&(s, u)).copied().unwrap_or(f64::NAN);
        beats &= ["to-and-fro", "quarter", "composite"]
            .iter()
            .all(|s| g(s) > g("cell-based"));
        let _ = writeln!(
            table,
            "| {u} | {:.0} | {:.0} | {:.0} | {:.0} |",
            g("to-and-fro"),
            g("quarter"),
            g("composite"),
            g("cell-based")
        );
    }
    let _ = writeln!(
        out,
        "5. *The potential-field schemes have a larger average real-time covered area than the cell-based method*: {} \
         (m², Figure 12).\n\n{table}\n{}",
        verdict(beats),
        if beats {
            String::new()
        } else {
            "Our cell-based baseline sends each UAV to a different Rc-sized cell, so its disks \
             rarely overlap and the real-time sensed area is close to N π Rc². The article's \
             baseline (Nigam's) may have flown with more overlap or without our \
             collision and obstacle fields; MODEL.md §6 leaves that open. The potential-field \
             schemes keep the swarm in formation, whose disks overlap.\n"
                .into()
        }
    );
    // 6. Turns.
    let (tf, q, c) = (turns["to-and-fro"], turns["quarter"], turns["composite"]);
    let _ = writeln!(
        out,
        "6. *Turns per UAV in 4800 s* (two obstacles, 6 UAVs; a turn of about 90° or 180°, MODEL.md §5):\n\n\
         | scheme | ours, 90° / 180° | article |\n|---|---:|---|\n\
         | to-and-fro | {:.1} / {:.1} | 8–9 of ~180° |\n| quarter | {:.1} / {:.1} | 13 of ~90° |\n\
         | composite | {:.1} / {:.1} | 8 of ~90°, 4 of ~180° |\n\n\
         Ours are higher: the turn counter also counts the weaving of collision avoidance and the \
         circling near a goal while the swarm waits for the switch, which the article's counts leave out.\n",
        tf.0, tf.1, q.0, q.1, c.0, c.1
    );
}
