//! The envelope's heatmap (`envelope.png`): a panel per scheme and
//! turbulence, wind across, the (loss, latency) pairs down.

use super::{Envelope, Key, SEVERITIES};
use plotters::prelude::*;
use std::path::Path;

/// The heatmap: a panel per scheme (columns) and turbulence (rows); in
/// each, wind across and the (loss, latency) pairs down, each square the
/// cell's collisions and incursions per run (green: none; red: more).
pub fn heatmap(path: &Path, e: &Envelope) -> Result<(), String> {
    crate::experiments::plots::fonts();
    let err = |x: &dyn std::fmt::Display| format!("{}: {x}", path.display());
    let schemes: Vec<usize> = (0..e.schemes.len())
        .filter(|&s| e.cells.keys().any(|k| k.scheme == s))
        .collect();
    let (cols, rows) = (schemes.len().max(1), e.severities.len().max(1));
    let root =
        BitMapBackend::new(path, (440 * cols as u32, 360 * rows as u32 + 50)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| err(&x))?;
    let (title, body) = root.split_vertically(50);
    title
        .titled(
            "Collisions + incursions per run (green: none), by wind, loss and latency",
            ("sans-serif", 24),
        )
        .map_err(|x| err(&x))?;
    let panels = body.split_evenly((rows, cols));
    let pairs: Vec<(i64, i64)> = e
        .losses
        .iter()
        .flat_map(|&l| e.latencies.iter().map(move |&t| (l, t)))
        .collect();
    let worst = e
        .cells
        .values()
        .map(|c| (c.collisions + c.incursions) as f64 / c.runs.max(1) as f64)
        .fold(0.0f64, f64::max)
        .max(1.0);
    for (r, &sev) in e.severities.iter().enumerate() {
        for (c, &s) in schemes.iter().enumerate() {
            let area = &panels[r * cols + c];
            let nx = e.winds.len().max(1);
            let ny = pairs.len().max(1);
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!("{}, {} turbulence", e.schemes[s], SEVERITIES[sev]),
                    ("sans-serif", 17),
                )
                .margin(8)
                .x_label_area_size(34)
                .y_label_area_size(86)
                // A segmented 0..n holds n + 1 segments: one per level.
                .build_cartesian_2d(
                    (0..nx.max(2) - 1).into_segmented(),
                    (0..ny.max(2) - 1).into_segmented(),
                )
                .map_err(|x| err(&x))?;
            let winds = e.winds.clone();
            let labels = pairs.clone();
            chart
                .configure_mesh()
                .disable_mesh()
                .x_labels(nx)
                .y_labels(ny)
                .x_label_formatter(&|x| match x {
                    SegmentValue::CenterOf(i) => winds
                        .get(*i)
                        .map_or(String::new(), |w| format!("{}", *w as f64 / 1000.0)),
                    _ => String::new(),
                })
                .y_label_formatter(&|y| match y {
                    SegmentValue::CenterOf(j) => labels.get(*j).map_or(String::new(), |(l, t)| {
                        format!("{:.0}% {}s", *l as f64 / 10.0, *t as f64 / 1000.0)
                    }),
                    _ => String::new(),
                })
                .x_desc("wind (m/s)")
                .y_desc("loss, latency")
                .label_style(("sans-serif", 12))
                .axis_desc_style(("sans-serif", 13))
                .draw()
                .map_err(|x| err(&x))?;
            let squares = e.winds.iter().enumerate().flat_map(|(i, &w)| {
                pairs.iter().enumerate().filter_map(move |(j, &(l, t))| {
                    let k = Key {
                        scheme: s,
                        wind: w,
                        turbulence: sev,
                        loss: l,
                        latency: t,
                    };
                    let cell = e.cells.get(&k)?;
                    let bad = (cell.collisions + cell.incursions) as f64 / cell.runs.max(1) as f64;
                    let color = if bad == 0.0 {
                        RGBColor(120, 190, 120)
                    } else {
                        let f = (bad / worst).sqrt();
                        RGBColor(230, (170.0 * (1.0 - f)) as u8 + 40, 60)
                    };
                    use SegmentValue::Exact;
                    Some(Rectangle::new(
                        [(Exact(i), Exact(j)), (Exact(i + 1), Exact(j + 1))],
                        color.filled(),
                    ))
                })
            });
            chart.draw_series(squares).map_err(|x| err(&x))?;
        }
    }
    root.present().map_err(|x| err(&x))?;
    Ok(())
}
