//! The claims on the time to 90 % coverage (Figure 11).

use super::{Claim, Inputs, LAYOUT_NAMES, Layout, Role, T90, THREE, verdict};
use crate::experiments::table::Table;
use surveil_core::swarm::schedule::Scheme;

/// Claim 4, Figure 11: every scheme reaches 90 %; the time falls as the speed
/// rises; composite is fastest at every speed; larger groups take longer.
pub(super) fn time_to_90(i: &Inputs) -> Claim {
    let speeds: Vec<u32> = {
        let mut v: Vec<u32> = i.t90.keys().map(|k| k.3).collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    let at = |l: Layout, u: u32, s: Scheme, v: u32| i.t90.get(&(l, u, s, v)).and_then(|c| c.time);
    let groups: Vec<(Layout, u32)> = LAYOUT_NAMES
        .iter()
        .flat_map(|&l| [6, 3].map(|u| (l, u)))
        .collect();
    let mut never = Vec::new();
    let (mut falls, mut fastest, mut longer) = (!speeds.is_empty(), !speeds.is_empty(), true);
    let mut table = Table::new(&[
        "layout",
        "UAVs>",
        "speed (m/s)>",
        "to-and-fro>",
        "quarter>",
        "composite>",
    ]);
    for &(l, u) in &groups {
        for s in THREE {
            let t: Vec<Option<f64>> = speeds.iter().map(|&v| at(l, u, s, v)).collect();
            falls &= t.iter().all(Option::is_some) && t.windows(2).all(|w| w[1] < w[0]);
        }
        for &v in &speeds {
            let c = at(l, u, Scheme::Composite, v);
            fastest &= c.is_some_and(|c| {
                [Scheme::ToAndFro, Scheme::Quarter]
                    .iter()
                    .all(|&s| at(l, u, s, v).is_none_or(|o| c < o))
            });
            if u == 6 {
                for s in THREE {
                    longer &= match (at(l, 6, s, v), at(l, 3, s, v)) {
                        (Some(six), Some(three)) => six > three,
                        _ => false,
                    };
                }
            }
            let mut f = |s: Scheme| match i.t90.get(&(l, u, s, v)) {
                Some(T90 { time: Some(x), .. }) => format!("{x:.0} s"),
                Some(T90 { coverage, .. }) => {
                    never.push(format!("{s}, {l}, {u} UAVs, {v} m/s"));
                    format!("never ({:.0} %)", 100.0 * coverage)
                }
                None => "—".into(),
            };
            table.row([
                l.to_string(),
                u.to_string(),
                v.to_string(),
                f(Scheme::ToAndFro),
                f(Scheme::Quarter),
                f(Scheme::Composite),
            ]);
        }
    }
    let reached = never.is_empty() && !speeds.is_empty();
    let which = if never.is_empty() {
        "Every scheme reached 90 % at every speed.".to_string()
    } else {
        format!(
            "Not reached within {} s ({} of the {} cells): {}.",
            i.fig11_duration,
            never.len(),
            groups.len() * speeds.len() * 3,
            never.join("; ")
        )
    };
    Claim {
        title: "time to 90 % coverage (Figure 11)",
        verdicts: vec![
            (
                "every scheme reaches 90 % at every speed",
                Role::Holdout,
                reached,
            ),
            ("the time falls as the speed rises", Role::Holdout, falls),
            ("composite fastest at every speed", Role::Holdout, fastest),
            ("6 UAVs take longer than 3", Role::Holdout, longer),
        ],
        text: format!(
            "*Every scheme reaches 90 %* (Figure 11 gives a time for each): {}; *the time to 90 % \
             falls as the speed rises* (every scheme, layout and size): {}; *composite is fastest \
             at every speed*: {}; *the times with the large groups are longer than with the small \
             groups* (l.86): {} (Rc = 70 m, runs of {} s; \"never (x %)\": some run of that cell \
             did not reach 90 %, x the mean coverage reached). {which}\n\n{}",
            verdict(reached),
            verdict(falls),
            verdict(fastest),
            verdict(longer),
            i.fig11_duration,
            table.markdown()
        ),
    }
}
