//! The claims on the real-time sensed area: Figure 10 (the order of the
//! schemes, the article's values, the large groups above the small) and
//! Figure 12 (the cell-based method the least).

use super::{Claim, Inputs, LAYOUT_NAMES, Layout, Role, THREE, verdict};
use std::fmt::Write as _;
use surveil_core::swarm::schedule::Scheme;

/// The schemes of `values` from the largest value to the smallest, as `a (x) > b (y) > …`.
fn ranking(values: &[(Scheme, f64)], unit: &str) -> String {
    let mut v = values.to_vec();
    v.sort_by(|a, b| b.1.total_cmp(&a.1));
    v.iter()
        .map(|(s, x)| format!("{s} ({x:.0}{unit})"))
        .collect::<Vec<_>>()
        .join(" > ")
}

/// The article's Figure 10 averages, two obstacles (l.83), m².
pub(super) const ARTICLE_SENSED: [(u32, Scheme, f64); 6] = [
    (6, Scheme::ToAndFro, 112_000.0),
    (6, Scheme::Quarter, 119_840.0),
    (6, Scheme::Composite, 124_450.0),
    (3, Scheme::ToAndFro, 52_460.0),
    (3, Scheme::Quarter, 61_120.0),
    (3, Scheme::Composite, 65_480.0),
];

/// How near the article's Figure 10 values a model's must be: 5 %.
pub(super) const SENSED_TOLERANCE: f64 = 0.05;

/// Claim 3, Figure 10 at Rc 100 m: composite > quarter > to-and-fro with 6
/// and with 3 UAVs, on each layout; the two-obstacle values within 5 % of the
/// article's; the larger group above the smaller in every scheme.
pub(super) fn sensed_order(i: &Inputs) -> Claim {
    let get =
        |l: Layout, u: u32, s: Scheme| i.sensed.get(&(l, u, s)).copied().unwrap_or((f64::NAN, 0.0));
    let holds = |l: Layout| {
        [6, 3].iter().all(|&u| {
            get(l, u, Scheme::Composite).0 > get(l, u, Scheme::Quarter).0
                && get(l, u, Scheme::Quarter).0 > get(l, u, Scheme::ToAndFro).0
        })
    };
    let mut table = String::from(
        "| layout | UAVs | to-and-fro | quarter | composite |\n|---|---:|---:|---:|---:|\n",
    );
    let mut orders = String::new();
    let mut bigger = true;
    for l in LAYOUT_NAMES {
        for u in [6, 3] {
            let f = |s| {
                let (m, sd) = get(l, u, s);
                format!("{m:.0} ± {sd:.0}")
            };
            let _ = writeln!(
                table,
                "| {l} | {u} | {} | {} | {} |",
                f(Scheme::ToAndFro),
                f(Scheme::Quarter),
                f(Scheme::Composite)
            );
            let values: Vec<_> = THREE.iter().map(|&s| (s, get(l, u, s).0)).collect();
            let _ = write!(orders, " {l}, {u} UAVs: {}.", ranking(&values, " m²"));
        }
        bigger &= THREE.iter().all(|&s| get(l, 6, s).0 > get(l, 3, s).0);
    }
    let _ = writeln!(
        table,
        "| the article, two obstacles | 6 | 112000 | 119840 | 124450 |\n| the article, two obstacles | 3 | 52460 | 61120 | 65480 |"
    );
    let mut off = Vec::new();
    for (u, s, a) in ARTICLE_SENSED {
        let m = get(LAYOUT_NAMES[0], u, s).0;
        let e = (m - a) / a;
        if e.is_nan() || e.abs() > SENSED_TOLERANCE {
            off.push(format!("{s} with {u} UAVs {:+.1} %", 100.0 * e));
        }
    }
    let within = off.is_empty();
    let (two, five) = (holds(LAYOUT_NAMES[0]), holds(LAYOUT_NAMES[1]));
    let misses = if within {
        String::new()
    } else {
        format!(" Outside 5 %: {}.", off.join(", "))
    };
    Claim {
        title: "average real-time sensed area (Figure 10)",
        verdicts: vec![
            (
                "composite > quarter > to-and-fro, two obstacles",
                Role::Fit,
                two,
            ),
            (
                "the six values within 5 %, two obstacles",
                Role::Fit,
                within,
            ),
            (
                "composite > quarter > to-and-fro, five obstacles",
                Role::Holdout,
                five,
            ),
            ("6 UAVs above 3 in every scheme", Role::Holdout, bigger),
        ],
        text: format!(
            "*Average real-time sensed area: composite > quarter > to-and-fro, with 6 and with 3 \
             UAVs* (m², Figure 10, Rc = 100 m): two obstacles {}, five obstacles (\"similar \
             results\", l.83) {}; *the two-obstacle values within 5 % of the article's*: {}; *the \
             big groups above the small in all three schemes*: {}.{orders}{misses}\n\n{table}",
            verdict(two),
            verdict(five),
            verdict(within),
            verdict(bigger)
        ),
    }
}

/// Claim 5, Figure 12: the cell-based method senses the least at every swarm size, on both layouts.
pub(super) fn versus_cell_based(i: &Inputs) -> Claim {
    let sizes: Vec<u32> = {
        let mut v: Vec<u32> = i.fig12.keys().map(|k| k.2).collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let g = |l: Layout, s: Scheme, u: u32| i.fig12.get(&(l, s, u)).copied().unwrap_or(f64::NAN);
    let mut table = String::from(
        "| layout | UAVs | to-and-fro | quarter | composite | cell-based |\n|---|---:|---:|---:|---:|---:|\n",
    );
    let (mut beat, mut cells) = (0, 0);
    for l in LAYOUT_NAMES {
        for &u in &sizes {
            cells += 1;
            beat += usize::from(
                THREE
                    .iter()
                    .all(|&s| g(l, s, u) > g(l, Scheme::CellBased, u)),
            );
            let _ = writeln!(
                table,
                "| {l} | {u} | {:.0} | {:.0} | {:.0} | {:.0} |",
                g(l, Scheme::ToAndFro, u),
                g(l, Scheme::Quarter, u),
                g(l, Scheme::Composite, u),
                g(l, Scheme::CellBased, u)
            );
        }
    }
    let ok = beat == cells && cells > 0;
    Claim {
        title: "against the cell-based method (Figure 12)",
        verdicts: vec![("cell-based the least at every size", Role::Holdout, ok)],
        text: format!(
            "*The average real-time covered areas by the cell-based method are the least in the \
             four schemes, no matter how many UAVs are deployed* (l.89): {} (m², Figure 12, Rc = \
             100 m): every potential-field scheme senses more in {beat} of {cells} layouts and \
             sizes.\n\n{table}",
            verdict(ok)
        ),
    }
}
