//! `REPORT.md`'s verdicts: each claim of docs/MODEL.md §8 judged on numbers
//! gathered from the runs ([`Inputs`]). Every sentence about the runs is
//! computed from them; the tests judge made-up inputs and flip each verdict.

use crate::swarm::schedule::{ScheduleParams, Scheme};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// One row of Figures 8–9: a layout, Rc and swarm size, and each scheme's mean final coverage.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct CoverageRow {
    pub(super) layout: &'static str,
    pub(super) rc: f64,
    pub(super) uavs: u32,
    /// To-and-fro, quarter, composite.
    pub(super) coverage: [f64; 3],
}

/// Turns per UAV and goal switches of one scheme's runs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Turns {
    pub(super) t90: f64,
    pub(super) t180: f64,
    /// Goal switches in the run (the first goal not counted).
    pub(super) switches: f64,
}

/// Mean ± sd real-time sensed area by (UAVs, scheme).
pub(super) type Sensed = BTreeMap<(u32, Scheme), (f64, f64)>;

/// One row of the robustness claim: 6 UAVs with `lost` of them lost, against
/// `6 − lost` from the start.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Robust {
    pub(super) lost: u32,
    /// Final coverage: [with the loss, fewer from the start].
    pub(super) coverage: [f64; 2],
    /// Mean age after the loss, time-averaged: [with the loss, fewer from the start].
    pub(super) age_after: [f64; 2],
    /// Collisions in the runs with the loss.
    pub(super) collisions: u64,
}

/// How much worse than flying fewer from the start a loss may leave the
/// swarm and still count as not affecting it: 0.01 of final coverage, 5 % of mean age.
pub(super) const ROBUST_TOLERANCE: (f64, f64) = (0.01, 0.05);

/// What the claims are judged on.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Inputs {
    /// Simulated seconds per run.
    pub(super) duration: f64,
    /// Composite seeds.
    pub(super) seeds: u64,
    /// Figures 8–9, and their runs' safety: (runs, collisions, incursions).
    pub(super) coverage: Vec<CoverageRow>,
    pub(super) safety: (usize, u64, u64),
    /// Figure 10: mean ± sd real-time sensed area by (UAVs, scheme), two obstacles.
    pub(super) sensed: Sensed,
    /// Figure 11: mean time to 90 % by (scheme, speed), `None` where a run never reached it.
    pub(super) t90: BTreeMap<(Scheme, u32), Option<f64>>,
    /// Figure 12: mean sensed area by (scheme, UAVs).
    pub(super) fig12: BTreeMap<(Scheme, u32), f64>,
    /// Turns by scheme: two obstacles, 6 UAVs, 10 m/s.
    pub(super) turns: BTreeMap<Scheme, Turns>,
    /// The robustness runs, and when their UAVs were lost.
    pub(super) robustness: Vec<Robust>,
    pub(super) loss_at: f64,
}

/// A claim's verdicts (each part of it, holds or not) and its paragraph.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Claim {
    pub(super) verdicts: Vec<(&'static str, bool)>,
    pub(super) text: String,
}

fn verdict(ok: bool) -> &'static str {
    if ok { "**holds**" } else { "**does not hold**" }
}

const THREE: [Scheme; 3] = [Scheme::ToAndFro, Scheme::Quarter, Scheme::Composite];

/// Claim 1: all three schemes give collision-free paths.
pub(super) fn collision_free(i: &Inputs) -> Claim {
    let (runs, col, inc) = i.safety;
    let ok = col == 0 && inc == 0;
    Claim {
        verdicts: vec![("collision-free", ok)],
        text: format!(
            "*All three schemes give collision-free paths with 2 and 5 obstacles, 3 and 6 UAVs*: {}. \
             {col} collisions and {inc} incursions over the {runs} runs of Figures 8–9 (two layouts \
             × Rc 70 and 100 m × 3 and 6 UAVs × three schemes at 10 m/s; composite over {} seed(s)).\n",
            verdict(ok),
            i.seeds
        ),
    }
}

/// Claim 2: coverage: composite best, to-and-fro worst; 6 UAVs better than 3.
pub(super) fn coverage_order(i: &Inputs) -> Claim {
    let rows = &i.coverage;
    let ordered = |r: &CoverageRow| {
        let [tf, q, c] = r.coverage;
        c > q && c > tf && tf < q
    };
    let order_n = rows.iter().filter(|r| ordered(r)).count();
    let (mut more, mut pairs) = (0, 0);
    let mut table = String::from(
        "| layout | Rc (m) | UAVs | to-and-fro | quarter | composite |\n|---|---:|---:|---:|---:|---:|\n",
    );
    for r in rows {
        let [tf, q, c] = r.coverage;
        let _ = writeln!(
            table,
            "| {} | {} | {} | {tf:.3} | {q:.3} | {c:.3} |",
            r.layout, r.rc, r.uavs
        );
        if r.uavs == 6
            && let Some(three) = rows
                .iter()
                .find(|o| o.uavs == 3 && o.layout == r.layout && o.rc == r.rc)
        {
            for k in 0..3 {
                pairs += 1;
                more += usize::from(r.coverage[k] > three.coverage[k]);
            }
        }
    }
    let (a, b) = (
        order_n == rows.len() && !rows.is_empty(),
        more == pairs && pairs > 0,
    );
    Claim {
        verdicts: vec![
            ("composite best, to-and-fro worst", a),
            ("6 better than 3", b),
        ],
        text: format!(
            "*Cumulative coverage: composite best, to-and-fro worst*: {} (in {order_n} of {} \
             configurations); *6 UAVs better than 3*: {} (in {more} of {pairs} layout, Rc and \
             scheme pairs).\n\n{table}",
            verdict(a),
            rows.len(),
            verdict(b)
        ),
    }
}

/// The schemes of `values` from the largest value to the smallest, as `a (x) > b (y) > …`.
fn ranking(values: &[(Scheme, f64)], unit: &str) -> String {
    let mut v = values.to_vec();
    v.sort_by(|a, b| b.1.total_cmp(&a.1));
    v.iter()
        .map(|(s, x)| format!("{s} ({x:.0}{unit})"))
        .collect::<Vec<_>>()
        .join(" > ")
}

/// Claim 3: real-time sensed area, two obstacles: composite > quarter > to-and-fro, for 6 and for 3 UAVs.
pub(super) fn sensed_order(i: &Inputs) -> Claim {
    let get = |u: u32, s: Scheme| i.sensed.get(&(u, s)).copied().unwrap_or((f64::NAN, 0.0));
    let holds = |u| {
        get(u, Scheme::Composite).0 > get(u, Scheme::Quarter).0
            && get(u, Scheme::Quarter).0 > get(u, Scheme::ToAndFro).0
    };
    let mut table =
        String::from("| UAVs | to-and-fro | quarter | composite |\n|---:|---:|---:|---:|\n");
    let mut orders = String::new();
    for u in [6, 3] {
        let f = |s| {
            let (m, sd) = get(u, s);
            format!("{m:.0} ± {sd:.0}")
        };
        let _ = writeln!(
            table,
            "| {u} | {} | {} | {} |",
            f(Scheme::ToAndFro),
            f(Scheme::Quarter),
            f(Scheme::Composite)
        );
        let values: Vec<_> = THREE.iter().map(|&s| (s, get(u, s).0)).collect();
        let _ = write!(orders, " With {u} UAVs: {}.", ranking(&values, " m²"));
    }
    let (six, three) = (holds(6), holds(3));
    Claim {
        verdicts: vec![("6 UAVs", six), ("3 UAVs", three)],
        text: format!(
            "*Average real-time sensed area, 2 obstacles: composite > quarter > to-and-fro, with 6 \
             and with 3 UAVs* (m², Figure 10): 6 UAVs {}, 3 UAVs {}.{orders}\n\n{table}",
            verdict(six),
            verdict(three)
        ),
    }
}

/// Claim 4: time to 90 % falls as speed rises; composite is fastest at every speed.
pub(super) fn time_to_90(i: &Inputs) -> Claim {
    let speeds: Vec<u32> = {
        let mut v: Vec<u32> = i.t90.keys().map(|k| k.1).collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let at = |s: Scheme, v: u32| i.t90.get(&(s, v)).copied().flatten();
    let composite: Vec<Option<f64>> = speeds.iter().map(|&v| at(Scheme::Composite, v)).collect();
    let falls = composite.iter().all(Option::is_some)
        && composite.windows(2).all(|w| w[1] < w[0])
        && !composite.is_empty();
    let fastest = speeds.iter().all(|&v| {
        at(Scheme::Composite, v).is_some_and(|c| {
            [Scheme::ToAndFro, Scheme::Quarter]
                .iter()
                .all(|&s| at(s, v).is_none_or(|o| c < o))
        })
    }) && !speeds.is_empty();
    let mut table =
        String::from("| speed (m/s) | to-and-fro | quarter | composite |\n|---:|---:|---:|---:|\n");
    let mut never = Vec::new();
    for &v in &speeds {
        let mut f = |s| match at(s, v) {
            Some(x) => format!("{x:.0} s"),
            None => {
                never.push(format!("{s} at {v} m/s"));
                "never".into()
            }
        };
        let row = [
            f(Scheme::ToAndFro),
            f(Scheme::Quarter),
            f(Scheme::Composite),
        ];
        let _ = writeln!(table, "| {v} | {} | {} | {} |", row[0], row[1], row[2]);
    }
    let reached = if never.is_empty() {
        "Every scheme reached 90 % at every speed.".to_string()
    } else {
        format!(
            "Not every run reached 90 % within {} s: {}.",
            i.duration,
            never.join(", ")
        )
    };
    Claim {
        verdicts: vec![("falls with speed", falls), ("composite fastest", fastest)],
        text: format!(
            "*Time to 90 % coverage falls as speed rises*: {} (composite); *composite is fastest at \
             every speed*: {} (Figure 11; \"never\" means some run of that scheme did not reach \
             90 %). {reached}\n\n{table}",
            verdict(falls),
            verdict(fastest)
        ),
    }
}

/// Claim 5: the potential-field schemes sense more area than the cell-based method.
pub(super) fn versus_cell_based(i: &Inputs) -> Claim {
    let sizes: Vec<u32> = {
        let mut v: Vec<u32> = i.fig12.keys().map(|k| k.1).collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let g = |s: Scheme, u: u32| i.fig12.get(&(s, u)).copied().unwrap_or(f64::NAN);
    let mut table = String::from(
        "| UAVs | to-and-fro | quarter | composite | cell-based |\n|---:|---:|---:|---:|---:|\n",
    );
    let mut beat = 0;
    for &u in &sizes {
        beat += usize::from(THREE.iter().all(|&s| g(s, u) > g(Scheme::CellBased, u)));
        let _ = writeln!(
            table,
            "| {u} | {:.0} | {:.0} | {:.0} | {:.0} |",
            g(Scheme::ToAndFro, u),
            g(Scheme::Quarter, u),
            g(Scheme::Composite, u),
            g(Scheme::CellBased, u)
        );
    }
    let ok = beat == sizes.len() && !sizes.is_empty();
    Claim {
        verdicts: vec![("more than cell-based", ok)],
        text: format!(
            "*The potential-field schemes have a larger average real-time covered area than the \
             cell-based method*: {} (m², Figure 12): every potential-field scheme senses more at \
             {beat} of {} swarm sizes.\n\n{table}",
            verdict(ok),
            sizes.len()
        ),
    }
}

/// The article's turns per UAV in 4800 s: (~90°, ~180°) for to-and-fro, quarter, composite.
pub(super) const ARTICLE_TURNS: [(Scheme, f64, f64); 3] = [
    (Scheme::ToAndFro, 0.0, 8.5),
    (Scheme::Quarter, 13.0, 0.0),
    (Scheme::Composite, 8.0, 4.0),
];

/// Goal switches of `scheme` in `t` seconds under docs/MODEL.md's default intervals.
pub(super) fn model_switches(scheme: Scheme, t: f64) -> f64 {
    let p = ScheduleParams::default();
    let legs: Vec<f64> = match scheme {
        Scheme::ToAndFro => vec![p.to_and_fro],
        Scheme::Quarter => vec![p.quarter],
        Scheme::Composite => p.composite.to_vec(),
        Scheme::Fixed | Scheme::CellBased => return 0.0,
    };
    let (mut elapsed, mut n) = (0.0, 0.0);
    for leg in legs.iter().cycle() {
        elapsed += leg;
        if elapsed > t + 1e-9 {
            return n;
        }
        n += 1.0;
    }
    n
}

/// Claim 6, turns per UAV: the mix of ~90° and ~180° turns of each scheme
/// against the article's, and the turns per goal switch against the article's
/// counts over the switches docs/MODEL.md's intervals make in 4800 s (within a factor 2).
pub(super) fn turns(i: &Inputs) -> Claim {
    let mut table = String::from(
        "| scheme | ours, ~90° / ~180° per UAV | goal switches | per switch | article, ~90° / ~180° | article per switch |\n\
         |---|---:|---:|---:|---:|---:|\n",
    );
    let (mut mix_ok, mut rate_ok) = (true, true);
    for (s, a90, a180) in ARTICLE_TURNS {
        let t = i.turns.get(&s).copied().unwrap_or(Turns {
            t90: f64::NAN,
            t180: f64::NAN,
            switches: f64::NAN,
        });
        // The article's dominant kind of turn: 180° for to-and-fro, 90° for the others.
        let mix = if a180 > a90 {
            t.t180 > t.t90
        } else {
            t.t90 > t.t180
        } && (a180 == 0.0 || t.t180 > 0.0);
        let ours = (t.t90 + t.t180) / t.switches.max(1.0);
        let theirs = (a90 + a180) / model_switches(s, 4800.0);
        let rate = ours >= theirs / 2.0 && ours <= theirs * 2.0;
        mix_ok &= mix;
        rate_ok &= rate;
        let _ = writeln!(
            table,
            "| {s} | {:.1} / {:.1} | {:.0} | {ours:.2} | {a90} / {a180} | {theirs:.2} |",
            t.t90, t.t180, t.switches
        );
    }
    Claim {
        verdicts: vec![("mix", mix_ok), ("rate per switch", rate_ok)],
        text: format!(
            "*Turns per UAV in 4800 s: to-and-fro ≈ 8–9 of ~180°; quarter ≈ 13 of ~90°; composite \
             ≈ 8 of ~90° and 4 of ~180°* (two obstacles, 6 UAVs, 10 m/s; a turn as docs/MODEL.md §5 \
             counts it). The mix (each scheme's dominant kind of turn as the article's): {}; the \
             turns per goal switch within a factor 2 of the article's counts over the {} / {} / {} \
             switches docs/MODEL.md's intervals make in 4800 s: {}.\n\n{table}",
            verdict(mix_ok),
            model_switches(Scheme::ToAndFro, 4800.0),
            model_switches(Scheme::Quarter, 4800.0),
            model_switches(Scheme::Composite, 4800.0),
            verdict(rate_ok)
        ),
    }
}

/// Claim 7, the article's robustness argument ("the loss or damage of
/// individual UAV does not affect the performance of the system"): a swarm
/// that loses UAVs mid-mission does as well as one that flew the smaller
/// count from the start (final coverage within 0.01, mean age after the loss
/// within 5 %), and still flies collision-free.
pub(super) fn robustness(i: &Inputs) -> Claim {
    let (dc, da) = ROBUST_TOLERANCE;
    let mut table = String::from(
        "| UAVs lost | final coverage, lost / fewer from the start | mean age after the loss (s), lost / fewer | collisions |\n\
         |---:|---:|---:|---:|\n",
    );
    let mut ok = !i.robustness.is_empty();
    let mut failed = Vec::new();
    for r in &i.robustness {
        let cov = r.coverage[0] >= r.coverage[1] - dc;
        let age = r.age_after[0] <= r.age_after[1] * (1.0 + da);
        let safe = r.collisions == 0;
        if !(cov && age && safe) {
            failed.push(r.lost);
        }
        ok &= cov && age && safe;
        let _ = writeln!(
            table,
            "| {} | {:.3} / {:.3} | {:.0} / {:.0} | {} |",
            r.lost, r.coverage[0], r.coverage[1], r.age_after[0], r.age_after[1], r.collisions
        );
    }
    let outcome = if failed.is_empty() {
        "Each swarm with a loss is within both tolerances of the smaller swarm, and collision-free."
            .to_string()
    } else {
        format!(
            "Outside a tolerance or with a collision: {} lost.",
            failed
                .iter()
                .map(u32::to_string)
                .collect::<Vec<_>>()
                .join(" and ")
        )
    };
    Claim {
        verdicts: vec![("a loss costs no more than flying fewer", ok)],
        text: format!(
            "*The loss or damage of individual UAV does not affect the performance of the system* \
             (the article's introduction; robustness figures): {}. Judged as: 6 composite UAVs that \
             lose 1 or 2 at {} s end with a final coverage within {dc} of, and a mean age after \
             the loss within {:.0} % of, a swarm that flew 5 or 4 from the start, without a \
             collision. {outcome}\n\n{table}",
            verdict(ok),
            i.loss_at,
            100.0 * da
        ),
    }
}

/// Every claim, in docs/MODEL.md §8's order, and the robustness claim.
pub(super) fn all(i: &Inputs) -> Vec<Claim> {
    vec![
        collision_free(i),
        coverage_order(i),
        sensed_order(i),
        time_to_90(i),
        versus_cell_based(i),
        turns(i),
        robustness(i),
    ]
}

/// The report's claims section.
pub(super) fn section(i: &Inputs) -> String {
    let mut out = String::from("## The claims of docs/MODEL.md §8\n\n");
    for (n, c) in all(i).iter().enumerate() {
        let _ = writeln!(out, "{}. {}", n + 1, c.text);
    }
    out
}

#[cfg(test)]
mod tests;
