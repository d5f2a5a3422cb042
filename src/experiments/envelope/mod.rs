//! `surveil envelope`: where the article's claim of collision-free paths
//! stops holding once the air and the radios are real (docs/MODEL.md §9e,
//! §9f). A sweep's lines grouped into cells of (scheme, wind, turbulence,
//! loss, latency); each cell's collisions, incursions, near misses, least
//! separation and coverage over its seeds; the mildest failing cell of each
//! scheme, a table of failing cells by wind and turbulence, and a heatmap.

mod heatmap;

use super::table::Table;
pub use heatmap::heatmap;
use serde_json::Value;
use std::collections::BTreeMap;

/// The built-in grid: the three schemes over wind, turbulence, loss and
/// latency, five seeds in each cell.
pub const GRID: &str = include_str!("../../../scenarios/studies/envelope.toml");

/// The article's three schemes, in the tables' order.
pub const SCHEMES: [&str; 3] = ["to-and-fro", "quarter", "composite"];

/// The turbulence severities, mildest first.
const SEVERITIES: [&str; 4] = ["none", "light", "moderate", "severe"];

/// One cell of the envelope: its axes' values (wind and loss in thousandths,
/// latency in milliseconds, so that they order and compare exactly).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Key {
    /// Index into [`SCHEMES`] (or past it for another scheme).
    pub scheme: usize,
    /// Wind, mm/s.
    pub wind: i64,
    /// Index into the severities, mildest first.
    pub turbulence: usize,
    /// Loss, in thousandths.
    pub loss: i64,
    /// Latency, ms.
    pub latency: i64,
}

impl Key {
    /// Its wind (m/s), turbulence, loss and latency (s), as the tables write them.
    fn axes(&self) -> [String; 4] {
        [
            format!("{}", self.wind as f64 / 1000.0),
            SEVERITIES[self.turbulence].to_string(),
            format!("{}", self.loss as f64 / 1000.0),
            format!("{}", self.latency as f64 / 1000.0),
        ]
    }
}

/// What makes a cell fail, for [`Envelope::first_failing_table`].
type Fails = fn(&Cell) -> bool;

/// What the runs of one cell did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Cell {
    /// Runs (seeds).
    pub runs: usize,
    /// Σ collisions and Σ incursions.
    pub collisions: u64,
    /// See `collisions`.
    pub incursions: u64,
    /// Σ near misses.
    pub near_misses: u64,
    /// The least separation of any run, m.
    pub min_separation: f64,
    /// The mean final coverage.
    pub coverage: f64,
}

impl Cell {
    /// Its runs, collisions, incursions and near misses, as the tables write them.
    fn counts(&self) -> [String; 4] {
        [
            self.runs as u64,
            self.collisions,
            self.incursions,
            self.near_misses,
        ]
        .map(|n| n.to_string())
    }

    /// A collision or an incursion in any of its runs.
    pub fn fails(&self) -> bool {
        self.collisions + self.incursions > 0
    }
}

/// The envelope read from a sweep's lines.
#[derive(Debug, Clone, Default)]
pub struct Envelope {
    /// Every cell.
    pub cells: BTreeMap<Key, Cell>,
    /// The levels of each axis seen, ascending (wind mm/s, severity index,
    /// loss ‰, latency ms).
    pub winds: Vec<i64>,
    /// See `winds`.
    pub severities: Vec<usize>,
    /// See `winds`.
    pub losses: Vec<i64>,
    /// See `winds`.
    pub latencies: Vec<i64>,
    /// The scheme names by index.
    pub schemes: Vec<String>,
}

fn num(v: &Value, key: &str) -> Option<f64> {
    v.get(key).and_then(Value::as_f64)
}

fn milli(x: f64) -> i64 {
    (x * 1000.0).round() as i64
}

/// Groups `lines` into cells.
pub fn read(lines: &[Value]) -> Envelope {
    let mut e = Envelope {
        schemes: SCHEMES.iter().map(|s| s.to_string()).collect(),
        ..Envelope::default()
    };
    for v in lines {
        let scheme = v.get("scheme").and_then(Value::as_str).unwrap_or("?");
        let s = match e.schemes.iter().position(|n| n == scheme) {
            Some(k) => k,
            None => {
                e.schemes.push(scheme.to_string());
                e.schemes.len() - 1
            }
        };
        let turbulence = v
            .get("turbulence")
            .and_then(Value::as_str)
            .unwrap_or("none");
        let key = Key {
            scheme: s,
            wind: milli(num(v, "wind_mps").unwrap_or(0.0)),
            turbulence: SEVERITIES
                .iter()
                .position(|&n| n == turbulence)
                .unwrap_or(0),
            loss: milli(num(v, "loss").unwrap_or(0.0)),
            latency: milli(num(v, "latency_s").unwrap_or(0.0)),
        };
        let c = e.cells.entry(key).or_insert_with(|| Cell {
            min_separation: f64::INFINITY,
            ..Cell::default()
        });
        let count = |k: &str| v.get(k).and_then(Value::as_u64).unwrap_or(0);
        c.runs += 1;
        c.collisions += count("collisions");
        c.incursions += count("incursions");
        c.near_misses += v
            .get("events")
            .and_then(|ev| ev.get("near_miss"))
            .and_then(Value::as_u64)
            .unwrap_or(0);
        c.min_separation = c
            .min_separation
            .min(num(v, "min_separation_m").unwrap_or(f64::INFINITY));
        c.coverage += num(v, "coverage_final").unwrap_or(0.0);
    }
    for c in e.cells.values_mut() {
        c.coverage /= c.runs.max(1) as f64;
    }
    let levels = |f: fn(&Key) -> i64| {
        let mut v: Vec<i64> = e.cells.keys().map(f).collect();
        v.sort_unstable();
        v.dedup();
        v
    };
    e.winds = levels(|k| k.wind);
    e.severities = levels(|k| k.turbulence as i64)
        .into_iter()
        .map(|x| x as usize)
        .collect();
    e.losses = levels(|k| k.loss);
    e.latencies = levels(|k| k.latency);
    e
}

impl Envelope {
    /// How harsh a cell is: each axis's rank over its levels, as a fraction
    /// of its range, summed (0: the mildest cell of the grid).
    pub fn harshness(&self, k: &Key) -> f64 {
        fn rank<T: PartialEq>(levels: &[T], x: &T) -> f64 {
            let i = levels.iter().position(|l| l == x).unwrap_or(0);
            if levels.len() > 1 {
                i as f64 / (levels.len() - 1) as f64
            } else {
                0.0
            }
        }
        rank(&self.winds, &k.wind)
            + rank(&self.severities, &k.turbulence)
            + rank(&self.losses, &k.loss)
            + rank(&self.latencies, &k.latency)
    }

    /// Each scheme's mildest failing cell (by [`harshness`](Self::harshness),
    /// ties in axis order), or `None` where every cell held.
    pub fn first_failing(&self) -> Vec<(String, Option<(Key, Cell)>)> {
        self.first_where(Cell::fails)
    }

    /// Each scheme's mildest cell where `fails` holds.
    fn first_where(&self, fails: Fails) -> Vec<(String, Option<(Key, Cell)>)> {
        (0..self.schemes.len())
            .filter(|&s| self.cells.keys().any(|k| k.scheme == s))
            .map(|s| {
                let first = self
                    .cells
                    .iter()
                    .filter(|(k, c)| k.scheme == s && fails(c))
                    .min_by(|a, b| self.harshness(a.0).total_cmp(&self.harshness(b.0)));
                (self.schemes[s].clone(), first.map(|(k, c)| (*k, c.clone())))
            })
            .collect()
    }

    /// The table of each scheme's mildest failing cell, then its mildest
    /// cell with a collision and its mildest with an incursion.
    pub fn first_failing_table(&self) -> String {
        let mut t = Table::new(&[
            "scheme",
            "first",
            "wind (m/s)",
            "turbulence",
            "loss",
            "latency (s)",
            "runs",
            "collisions",
            "incursions",
            "near misses",
            "least separation (m)",
            "coverage",
        ]);
        let kinds: [(&str, Fails); 3] = [
            ("failure", Cell::fails),
            ("collision", |c| c.collisions > 0),
            ("incursion", |c| c.incursions > 0),
        ];
        let mut rows = Vec::new();
        for (what, pred) in kinds {
            for (s, (name, first)) in self.first_where(pred).into_iter().enumerate() {
                rows.push((s, what, name, first));
            }
        }
        rows.sort_by_key(|r| r.0);
        for (_, what, name, first) in rows {
            match first {
                Some((k, c)) => t.row(
                    [name, what.to_string()]
                        .into_iter()
                        .chain(k.axes())
                        .chain(c.counts())
                        .chain([
                            format!("{:.1}", c.min_separation),
                            format!("{:.3}", c.coverage),
                        ]),
                ),
                None => t.row([
                    name,
                    what.to_string(),
                    "none".into(),
                    "".into(),
                    "".into(),
                    "".into(),
                    "".into(),
                    "0".into(),
                    "0".into(),
                    "".into(),
                    "".into(),
                    "".into(),
                ]),
            }
        }
        t.markdown()
    }

    /// Failing cells of the loss × latency grid, by scheme, turbulence and wind.
    pub fn by_wind_table(&self) -> String {
        let mut head = vec!["scheme".to_string(), "turbulence".to_string()];
        head.extend(
            self.winds
                .iter()
                .map(|w| format!("{} m/s", *w as f64 / 1000.0)),
        );
        let head: Vec<&str> = head.iter().map(String::as_str).collect();
        let mut t = Table::new(&head);
        for (s, name) in self.schemes.iter().enumerate() {
            for &sev in &self.severities {
                if !self
                    .cells
                    .keys()
                    .any(|k| k.scheme == s && k.turbulence == sev)
                {
                    continue;
                }
                let mut row = vec![name.clone(), SEVERITIES[sev].to_string()];
                for &w in &self.winds {
                    let here: Vec<&Cell> = self
                        .cells
                        .iter()
                        .filter(|(k, _)| k.scheme == s && k.turbulence == sev && k.wind == w)
                        .map(|(_, c)| c)
                        .collect();
                    let failing = here.iter().filter(|c| c.fails()).count();
                    row.push(format!("{failing}/{}", here.len()));
                }
                t.row(row);
            }
        }
        t.markdown()
    }

    /// Every cell as CSV.
    pub fn csv(&self) -> String {
        let mut t = Table::new(&[
            "scheme",
            "wind_mps",
            "turbulence",
            "loss",
            "latency_s",
            "runs",
            "collisions",
            "incursions",
            "near_misses",
            "min_separation_m",
            "coverage",
        ]);
        for (k, c) in &self.cells {
            t.row(
                [self.schemes[k.scheme].clone()]
                    .into_iter()
                    .chain(k.axes())
                    .chain(c.counts())
                    .chain([
                        format!("{:.3}", c.min_separation),
                        format!("{:.4}", c.coverage),
                    ]),
            );
        }
        t.csv()
    }

    /// The Markdown of the envelope: the first failing cells, the failing
    /// cells by wind, and what a cell is.
    pub fn markdown(&self) -> String {
        let runs: usize = self.cells.values().map(|c| c.runs).sum();
        format!(
            "{} cells, {runs} runs. A cell fails if any of its runs has a collision \
             (two UAVs within d_collide) or an incursion (a UAV inside an obstacle). \
             The mildest failing cell of a scheme is the one whose axes' ranks, each as \
             a fraction of its range, sum least.\n\n\
             ### The mildest failing cell of each scheme\n\nFirst the mildest cell with \
             either, then the mildest with a collision, and with an incursion.\n\n{}\n\
             ### Failing cells of the loss × latency grid, by wind\n\n{}",
            self.cells.len(),
            self.first_failing_table(),
            self.by_wind_table()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn line(scheme: &str, wind: f64, turb: &str, loss: f64, lat: f64, coll: u64) -> Value {
        json!({"scheme": scheme, "wind_mps": wind, "turbulence": turb, "loss": loss,
               "latency_s": lat, "collisions": coll, "incursions": 0,
               "events": {"near_miss": coll * 2}, "min_separation_m": 40.0 - coll as f64,
               "coverage_final": 0.9})
    }

    #[test]
    fn the_mildest_failing_cell_is_found_and_a_safe_scheme_has_none() {
        let mut lines = Vec::new();
        for w in [0.0, 6.0, 12.0] {
            for loss in [0.0, 0.5] {
                for lat in [0.0, 2.0] {
                    // Quarter fails at 12 m/s, or at 6 m/s with the worst links.
                    let bad = w == 12.0 || (w == 6.0 && loss == 0.5 && lat == 2.0);
                    lines.push(line("quarter", w, "light", loss, lat, u64::from(bad)));
                    lines.push(line("composite", w, "light", loss, lat, 0));
                }
            }
        }
        let e = read(&lines);
        assert_eq!(e.winds, vec![0, 6000, 12000]);
        let first = e.first_failing();
        assert_eq!(first.len(), 2);
        let (name, q) = &first[0];
        assert_eq!(name, "quarter");
        let (k, c) = q.as_ref().unwrap();
        // 12 m/s with perfect links (rank 1) is milder than 6 m/s with the worst (0.5 + 1 + 1).
        assert_eq!((k.wind, k.loss, k.latency), (12000, 0, 0));
        assert_eq!((c.collisions, c.near_misses), (1, 2));
        assert!(first[1].1.is_none());
        let md = e.markdown();
        assert!(md.contains("| quarter | failure | 12 |"), "{md}");
        assert!(md.contains("| quarter | collision | 12 |"), "{md}");
        assert!(md.contains("| quarter | incursion | none |"), "{md}");
        assert!(md.contains("| composite | failure | none |"), "{md}");
        assert!(md.contains("| quarter | light | 0/4 | 1/4 | 4/4 |"), "{md}");
    }
}
