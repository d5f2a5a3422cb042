//! PNG line charts with plotters (title, labelled axes, legend), in the
//! bundled DejaVu Sans font so that they draw the same on any machine.

use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};
use std::path::Path;
use std::sync::Once;

/// One line of a chart: its legend label, its points and its colour.
pub struct Series {
    /// Legend label.
    pub label: String,
    /// (x, y) points; NaN y values are left out.
    pub points: Vec<(f64, f64)>,
    /// Line colour (RGBA; alpha ignored).
    pub color: [u8; 4],
    /// Draw markers at the points (for sparse data).
    pub markers: bool,
    /// Join the points with a line (off: markers alone, crosses when `markers`).
    pub line: bool,
}

pub(super) fn fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let font: &'static [u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
        // Registering a valid bundled font cannot fail; if it did, text would be missing.
        let _ = register_font("sans-serif", FontStyle::Normal, font);
    });
}

/// Draws `series` into a 1000 × 620 PNG at `path`.
pub fn line_chart(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<(), String> {
    fonts();
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let points = series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.1.is_finite());
    let (mut x0, mut x1, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for &(x, y) in points {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y1 = y1.max(y);
    }
    if !x0.is_finite() {
        (x0, x1) = (0.0, 1.0);
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    let y1 = if y1 > 0.0 { y1 * 1.08 } else { 1.0 };
    // Whole-number x (UAV counts, seeds): one label per value, no fractions.
    let whole = series
        .iter()
        .flat_map(|s| s.points.iter())
        .all(|p| p.0.fract() == 0.0);
    let x_labels = if whole && x1 - x0 <= 20.0 {
        (x1 - x0) as usize + 1
    } else {
        10
    };
    let x_format = |x: &f64| {
        if whole {
            format!("{x:.0}")
        } else {
            let s = format!("{x:.4}");
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        }
    };
    let root = BitMapBackend::new(path, (1000, 620)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 26))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, 0.0..y1)
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_labels(x_labels)
        .x_label_formatter(&x_format)
        .y_label_formatter(&tick)
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .draw()
        .map_err(|e| err(&e))?;
    for s in series {
        let color = RGBColor(s.color[0], s.color[1], s.color[2]);
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|p| p.1.is_finite())
            .collect();
        if !s.line {
            // Markers alone: a cross at each point (e.g. "never reached").
            let drawn = chart
                .draw_series(pts.iter().map(|&p| Cross::new(p, 7, color.stroke_width(3))))
                .map_err(|e| err(&e))?;
            if !s.label.is_empty() {
                drawn
                    .label(s.label.clone())
                    .legend(move |(x, y)| Cross::new((x + 12, y), 6, color.stroke_width(3)));
            }
            continue;
        }
        let drawn = chart
            .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
            .map_err(|e| err(&e))?;
        // A series without a label draws no legend entry.
        if !s.label.is_empty() {
            drawn.label(s.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(3))
            });
        }
        if s.markers {
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 4, color.filled())))
                .map_err(|e| err(&e))?;
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 16))
        .position(legend_corner(series, (x0, x1), y1))
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// The corner of the plot whose quarter holds the fewest points, for the
/// legend (the lower right on a tie): the legend covers as little as it can.
fn legend_corner(series: &[Series], (x0, x1): (f64, f64), y1: f64) -> SeriesLabelPosition {
    let (xm, ym) = ((x0 + x1) / 2.0, y1 / 2.0);
    let mut count = [0usize; 4]; // lower right, upper right, lower left, upper left
    for &(x, y) in series.iter().flat_map(|s| s.points.iter()) {
        if y.is_finite() {
            count[usize::from(x < xm) * 2 + usize::from(y >= ym)] += 1;
        }
    }
    let best = (0..4).min_by_key(|&k| count[k]).unwrap_or(0);
    [
        SeriesLabelPosition::LowerRight,
        SeriesLabelPosition::UpperRight,
        SeriesLabelPosition::LowerLeft,
        SeriesLabelPosition::UpperLeft,
    ][best]
        .clone()
}

/// A tick label without spurious decimals: `5000`, not `5000.0`; `0.25`.
fn tick(v: &f64) -> String {
    let s = format!("{v:.4}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// One labelled point of a scatter chart.
pub struct Labelled {
    /// Its label, drawn beside it.
    pub label: String,
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
}

/// Draws labelled points into a 1000 × 620 PNG at `path`, both axes from 0.
pub fn scatter(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    points: &[Labelled],
) -> Result<(), String> {
    fonts();
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let finite = points.iter().filter(|p| p.x.is_finite() && p.y.is_finite());
    let (x1, y1) = finite.fold((0.0f64, 0.0f64), |(x, y), p| (x.max(p.x), y.max(p.y)));
    // Room on the right for the last point's label.
    let (x1, y1) = (
        if x1 > 0.0 { x1 * 1.35 } else { 1.0 },
        if y1 > 0.0 { y1 * 1.15 } else { 1.0 },
    );
    let root = BitMapBackend::new(path, (1000, 620)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 26))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..x1, 0.0..y1)
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style(("sans-serif", 16))
        .axis_desc_style(("sans-serif", 18))
        .draw()
        .map_err(|e| err(&e))?;
    let blue = RGBColor(31, 119, 180);
    for p in points.iter().filter(|p| p.x.is_finite() && p.y.is_finite()) {
        chart
            .draw_series([Circle::new((p.x, p.y), 5, blue.filled())])
            .map_err(|e| err(&e))?;
        chart
            .draw_series([Text::new(
                format!("  {}", p.label),
                (p.x, p.y),
                ("sans-serif", 15).into_font(),
            )])
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
