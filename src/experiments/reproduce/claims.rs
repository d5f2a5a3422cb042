//! `REPORT.md`'s verdicts: each claim of docs/MODEL.md §8 judged on numbers
//! gathered from the runs ([`Inputs`]), each part marked `fit` (the
//! calibration saw its numbers) or `held out` (it did not). Every sentence
//! about the runs is computed from them; the tests judge made-up inputs and
//! flip each verdict.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use surveil_core::swarm::schedule::Scheme;

/// A layout's label: "two obstacles" or "five obstacles".
pub(super) type Layout = &'static str;

/// One row of Figures 8–9: a layout, Rc and swarm size, and each scheme's mean final coverage.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct CoverageRow {
    pub(super) layout: Layout,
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

/// Mean ± sd real-time sensed area by (layout, UAVs, scheme), Rc 100 m.
pub(super) type Sensed = BTreeMap<(Layout, u32, Scheme), (f64, f64)>;

/// One cell of Figure 11.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct T90 {
    /// The mean time to 90 %, when every run reached it.
    pub(super) time: Option<f64>,
    /// The mean final coverage.
    pub(super) coverage: f64,
}

/// Figure 11 by (layout, UAVs, scheme, speed in m/s).
pub(super) type Fig11 = BTreeMap<(Layout, u32, Scheme, u32), T90>;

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

/// The safety of every run of the reproduction.
#[derive(Debug, Clone, Default, PartialEq)]
pub(super) struct Safety {
    pub(super) runs: usize,
    pub(super) collisions: u64,
    pub(super) incursions: u64,
    /// The largest turn-rate ratio of any RK4 stage (≤ 1: the turn radius is respected).
    pub(super) max_turn_ratio: f64,
    /// The configurations with a collision or an incursion, as text.
    pub(super) unsafe_runs: Vec<String>,
    /// Collisions of the cell-based reference's runs (not the claim's).
    pub(super) baseline_collisions: u64,
    /// Obstacle incursions of the cell-based reference's runs (not the claim's:
    /// its UAVs may fly without the obstacle field, docs/MODEL.md §6).
    pub(super) baseline_incursions: u64,
}

/// What the claims are judged on.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Inputs {
    /// Simulated seconds per run, and of Figure 11's runs.
    pub(super) duration: f64,
    pub(super) fig11_duration: f64,
    /// Composite seeds.
    pub(super) seeds: u64,
    /// Figures 8–9.
    pub(super) coverage: Vec<CoverageRow>,
    /// Every run's safety.
    pub(super) safety: Safety,
    /// Figure 10.
    pub(super) sensed: Sensed,
    /// Figure 11.
    pub(super) t90: Fig11,
    /// Figure 12: mean sensed area by (layout, scheme, UAVs).
    pub(super) fig12: BTreeMap<(Layout, Scheme, u32), f64>,
    /// Turns by scheme: two obstacles, 6 UAVs, the profile's speed.
    pub(super) turns: BTreeMap<Scheme, Turns>,
    /// The robustness runs, and when their UAVs were lost.
    pub(super) robustness: Vec<Robust>,
    pub(super) loss_at: f64,
}

/// Whether a calibration saw a part's numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Role {
    /// Its numbers are calibration targets (scenarios/studies/article.toml).
    Fit,
    /// The calibration never read them.
    Holdout,
}

impl Role {
    pub(super) fn name(self) -> &'static str {
        match self {
            Role::Fit => "fit",
            Role::Holdout => "held out",
        }
    }
}

/// A claim: its title, its parts' verdicts, and its paragraph.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Claim {
    pub(super) title: &'static str,
    pub(super) verdicts: Vec<(&'static str, Role, bool)>,
    pub(super) text: String,
}

fn verdict(ok: bool) -> &'static str {
    if ok { "**holds**" } else { "**does not hold**" }
}

const THREE: [Scheme; 3] = [Scheme::ToAndFro, Scheme::Quarter, Scheme::Composite];
/// The layouts' labels.
pub(super) const LAYOUT_NAMES: [Layout; 2] = ["two obstacles", "five obstacles"];

/// Claim 1: all three schemes give collision-free paths, and respect the turn radius.
pub(super) fn collision_free(i: &Inputs) -> Claim {
    let s = &i.safety;
    let ok = s.collisions == 0 && s.incursions == 0 && s.runs > 0;
    let radius = s.max_turn_ratio <= 1.0 + 1e-9 && s.runs > 0;
    let which = if s.unsafe_runs.is_empty() {
        String::new()
    } else {
        format!(
            " Runs with a collision or an incursion: {}.",
            s.unsafe_runs.join("; ")
        )
    };
    Claim {
        title: "collision-free paths within the turn radius",
        verdicts: vec![
            ("no collision, no incursion", Role::Holdout, ok),
            ("the turn radius respected", Role::Holdout, radius),
        ],
        text: format!(
            "*All three schemes give collision-free paths with 2 and 5 obstacles, 3 and 6 UAVs* \
             (Figures 5-6): {}. {} collisions and {} incursions over all {} runs of the three \
             schemes in this report (every figure, speeds 5 to 20 m/s).{which} *All UAVs respect the turn radius \
             constraint* (l.74): {}; the largest turn rate of any RK4 stage is {:.4} of g tan γ_max / v. \
             (The cell-based reference's runs, which the claim is not about (\"all the three \
             schemes\", l.74): {} collisions, {} incursions.)\n",
            verdict(ok),
            s.collisions,
            s.incursions,
            s.runs,
            verdict(radius),
            s.max_turn_ratio,
            s.baseline_collisions,
            s.baseline_incursions
        ),
    }
}

/// Claim 2: coverage: composite best, to-and-fro worst; 6 UAVs better than 3;
/// composite with 3 above to-and-fro with 6 at Rc 100 m.
pub(super) fn coverage_order(i: &Inputs) -> Claim {
    let rows = &i.coverage;
    let ordered = |r: &CoverageRow| {
        let [tf, q, c] = r.coverage;
        c > q && c > tf && tf < q
    };
    let order_n = rows.iter().filter(|r| ordered(r)).count();
    let (mut more, mut pairs, mut cross, mut cross_n) = (0, 0, 0, 0);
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
            if r.rc == 100.0 {
                cross_n += 1;
                cross += usize::from(three.coverage[2] > r.coverage[0]);
            }
        }
    }
    let a = order_n == rows.len() && !rows.is_empty();
    let b = more == pairs && pairs > 0;
    let c = cross == cross_n && cross_n > 0;
    Claim {
        title: "cumulative coverage (Figures 8-9)",
        verdicts: vec![
            ("composite best, to-and-fro worst", Role::Holdout, a),
            ("6 UAVs better than 3", Role::Holdout, b),
            (
                "composite with 3 above to-and-fro with 6, Rc 100 m",
                Role::Holdout,
                c,
            ),
        ],
        text: format!(
            "*Cumulative coverage: composite best, to-and-fro worst* (l.78): {} (in {order_n} of {} \
             configurations); *6 UAVs better than 3*: {} (in {more} of {pairs} layout, Rc and \
             scheme pairs); *composite with three UAVs better than to-and-fro with six* at Rc = \
             100 m (l.78): {} (in {cross} of {cross_n} layouts).\n\n{table}",
            verdict(a),
            rows.len(),
            verdict(b),
            verdict(c)
        ),
    }
}

/// The article's turns per UAV in 4800 s: (~90°, ~180°) for to-and-fro, quarter, composite.
pub(super) const ARTICLE_TURNS: [(Scheme, f64, f64); 3] = [
    (Scheme::ToAndFro, 0.0, 8.5),
    (Scheme::Quarter, 13.0, 0.0),
    (Scheme::Composite, 8.0, 4.0),
];

/// How far from the article's a turn count may be: ±2 turns per UAV.
pub(super) const TURN_TOLERANCE: f64 = 2.0;

/// Claim 6, turns per UAV: the mix of ~90° and ~180° turns of each scheme as
/// the article's, and each count within ±2 of the article's.
pub(super) fn turns(i: &Inputs) -> Claim {
    let mut table = String::from(
        "| scheme | ours, ~90° / ~180° per UAV | goal switches | the article, ~90° / ~180° |\n\
         |---|---:|---:|---:|\n",
    );
    let (mut mix_ok, mut count_ok) = (true, true);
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
        let near = |ours: f64, theirs: f64| (ours - theirs).abs() <= TURN_TOLERANCE;
        // A kind the article does not count for a scheme is not judged.
        let count = (a90 == 0.0 || near(t.t90, a90)) && (a180 == 0.0 || near(t.t180, a180));
        mix_ok &= mix;
        count_ok &= count;
        let _ = writeln!(
            table,
            "| {s} | {:.1} / {:.1} | {:.0} | {a90} / {a180} |",
            t.t90, t.t180, t.switches
        );
    }
    Claim {
        title: "turns per UAV (l.74)",
        verdicts: vec![
            ("each scheme's dominant kind of turn", Role::Fit, mix_ok),
            ("each count within ±2", Role::Fit, count_ok),
        ],
        text: format!(
            "*Turns per UAV in 4800 s: to-and-fro ≈ 8–9 of ~180°; quarter ≈ 13 of ~90°; composite \
             ≈ 8 of ~90° and 4 of ~180°* (two obstacles, 6 UAVs, at v; a turn as docs/MODEL.md §5 \
             counts it). The mix (each scheme's dominant kind of turn as the article's): {}; each \
             count the article gives within ±{TURN_TOLERANCE} of it: {}.\n\n{table}",
            verdict(mix_ok),
            verdict(count_ok)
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
        title: "robustness to losses (introduction)",
        verdicts: vec![("a loss costs no more than flying fewer", Role::Holdout, ok)],
        text: format!(
            "*The loss or damage of individual UAV does not affect the performance of the system* \
             (the article's introduction): {}. Judged as: 6 composite UAVs that lose 1 or 2 at {} \
             s end with a final coverage within {dc} of, and a mean age after the loss within \
             {:.0} % of, a swarm that flew 5 or 4 from the start, without a collision. \
             {outcome}\n\n{table}",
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

/// The side-by-side verdicts of every profile.
pub(super) struct SideBySide {
    /// The Markdown table: a row per part, its role and a verdict per profile.
    pub(super) table: String,
    /// Per profile, how many held-out parts hold.
    pub(super) held: Vec<usize>,
    /// The held-out parts.
    pub(super) parts: usize,
    /// The parts (`claim. title: part`) that hold under no profile.
    pub(super) nowhere: Vec<String>,
}

/// The table of every part of every claim under each profile: its role and
/// its verdict per profile; how many held-out parts hold under each; and
/// which parts hold under none.
pub(super) fn side_by_side(names: &[&str], inputs: &[Inputs]) -> SideBySide {
    let claims: Vec<Vec<Claim>> = inputs.iter().map(all).collect();
    let mut out = SideBySide {
        table: format!(
            "| claim | part | | {} |\n|---|---|---|{}\n",
            names.join(" | "),
            "---|".repeat(names.len())
        ),
        held: vec![0; names.len()],
        parts: 0,
        nowhere: Vec::new(),
    };
    let Some(first) = claims.first() else {
        return out;
    };
    for (c, claim) in first.iter().enumerate() {
        for (p, (part, role, _)) in claim.verdicts.iter().enumerate() {
            let oks: Vec<bool> = claims.iter().map(|cs| cs[c].verdicts[p].2).collect();
            if *role == Role::Holdout {
                out.parts += 1;
                for (k, ok) in oks.iter().enumerate() {
                    out.held[k] += usize::from(*ok);
                }
            }
            if !oks.iter().any(|&ok| ok) {
                out.nowhere
                    .push(format!("{}. {}: {part}", c + 1, claim.title));
            }
            let cells: Vec<&str> = oks
                .iter()
                .map(|&ok| if ok { "holds" } else { "**no**" })
                .collect();
            let _ = writeln!(
                out.table,
                "| {}. {} | {part} | {} | {} |",
                c + 1,
                claim.title,
                role.name(),
                cells.join(" | ")
            );
        }
    }
    out
}

/// The report's claims section under one profile.
pub(super) fn section(i: &Inputs) -> String {
    let mut out = String::new();
    for (n, c) in all(i).iter().enumerate() {
        let _ = writeln!(out, "{}. {}", n + 1, c.text);
    }
    out
}

mod area;
mod time;

#[cfg(test)]
use area::ARTICLE_SENSED;
use area::{sensed_order, versus_cell_based};
use time::time_to_90;

#[cfg(test)]
mod tests;
