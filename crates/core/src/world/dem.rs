//! Elevation files (docs/MODEL.md §9): the ESRI ASCII grid (`.asc`), read
//! from its text into a [`Terrain`]; each refusal names its line.
//!
//! The format: a header of `ncols`, `nrows`, `xllcorner` or `xllcenter`,
//! `yllcorner` or `yllcenter`, `cellsize` and an optional `NODATA_value`
//! (any case, any order), then `nrows` rows of `ncols` heights, the northern
//! row first. A value is a post at its cell's centre. A no-data post takes
//! the highest height the file gives (nothing flies into ground the file
//! does not show); a file of no data at all is refused.

use super::{Roi, Terrain};
use glam::DVec2;

/// Why an elevation file was refused: the line (1-based) where it was
/// found, if it is at one, and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{why}", .line.map(|l| format!("line {l}: ")).unwrap_or_default())]
#[non_exhaustive]
pub struct DemError {
    /// The line of the file.
    pub line: Option<usize>,
    /// What is wrong, and what is allowed.
    pub why: String,
}

fn at(line: usize, why: impl Into<String>) -> DemError {
    DemError {
        line: Some(line),
        why: why.into(),
    }
}

/// The most posts a file may hold (a 4,000 × 4,000 grid).
pub const MAX_POSTS: usize = 16_000_000;

/// The header's values, by key.
#[derive(Default)]
struct Header {
    ncols: Option<usize>,
    nrows: Option<usize>,
    x: Option<(f64, bool)>,
    y: Option<(f64, bool)>,
    cellsize: Option<f64>,
    nodata: Option<f64>,
}

/// Reads an ESRI ASCII grid's `text` (see the module's doc).
pub fn read_esri_ascii(text: &str) -> Result<Terrain, DemError> {
    let mut lines = text.lines().enumerate().map(|(k, l)| (k + 1, l));
    let mut h = Header::default();
    let mut first_row = None;
    for (n, line) in lines.by_ref() {
        let mut words = line.split_whitespace();
        let Some(key) = words.next() else { continue };
        if key.parse::<f64>().is_ok() || key.eq_ignore_ascii_case("nan") {
            first_row = Some((n, line));
            break;
        }
        let value = words
            .next()
            .ok_or_else(|| at(n, format!("`{key}` has no value")))?;
        if words.next().is_some() {
            return Err(at(n, format!("`{key}` takes one value: `{}`", line.trim())));
        }
        let number = |v: &str| -> Result<f64, DemError> {
            v.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| at(n, format!("`{key}` must be a finite number, got `{v}`")))
        };
        let count = |v: &str| -> Result<usize, DemError> {
            v.parse::<usize>().ok().filter(|&c| c >= 2).ok_or_else(|| {
                at(
                    n,
                    format!("`{key}` must be a whole number of at least 2, got `{v}`"),
                )
            })
        };
        match key.to_ascii_lowercase().as_str() {
            "ncols" => h.ncols = Some(count(value)?),
            "nrows" => h.nrows = Some(count(value)?),
            "xllcorner" => h.x = Some((number(value)?, false)),
            "xllcenter" => h.x = Some((number(value)?, true)),
            "yllcorner" => h.y = Some((number(value)?, false)),
            "yllcenter" => h.y = Some((number(value)?, true)),
            "cellsize" => {
                let c = number(value)?;
                if c <= 0.0 {
                    return Err(at(n, format!("`cellsize` must be greater than 0, got {c}")));
                }
                h.cellsize = Some(c);
            }
            "nodata_value" => h.nodata = Some(number(value)?),
            _ => {
                return Err(at(
                    n,
                    format!(
                        "unknown header key `{key}`: the header holds ncols, nrows, xllcorner \
                         (or xllcenter), yllcorner (or yllcenter), cellsize and NODATA_value"
                    ),
                ));
            }
        }
    }
    let end = text.lines().count().max(1);
    let missing = |name: &str| at(end, format!("the header has no `{name}`"));
    let nx = h.ncols.ok_or_else(|| missing("ncols"))?;
    let ny = h.nrows.ok_or_else(|| missing("nrows"))?;
    let (x0, xc) = h.x.ok_or_else(|| missing("xllcorner"))?;
    let (y0, yc) = h.y.ok_or_else(|| missing("yllcorner"))?;
    let cell = h.cellsize.ok_or_else(|| missing("cellsize"))?;
    if nx.checked_mul(ny).is_none_or(|p| p > MAX_POSTS) {
        return Err(at(end, format!("{nx} × {ny} posts: at most {MAX_POSTS}")));
    }
    let mut rows: Vec<Vec<Option<f64>>> = Vec::with_capacity(ny);
    for (n, line) in first_row.into_iter().chain(lines) {
        if line.trim().is_empty() {
            continue;
        }
        if rows.len() == ny {
            return Err(at(n, format!("more than the header's {ny} rows")));
        }
        let mut row = Vec::with_capacity(nx);
        for word in line.split_whitespace() {
            let v: f64 = word
                .parse()
                .map_err(|_| at(n, format!("`{word}` is not a number")))?;
            if v.is_nan() {
                return Err(at(
                    n,
                    "a height is NaN: use the NODATA_value for a missing post",
                ));
            }
            row.push((Some(v) != h.nodata).then_some(v));
        }
        if row.len() != nx {
            return Err(at(
                n,
                format!(
                    "row {} has {} values where ncols is {nx}",
                    rows.len() + 1,
                    row.len()
                ),
            ));
        }
        if let Some(v) = row.iter().flatten().find(|v| !v.is_finite()) {
            return Err(at(
                n,
                format!("a height is {v}: every height must be finite"),
            ));
        }
        rows.push(row);
    }
    if rows.len() != ny {
        return Err(at(end, format!("{} rows where nrows is {ny}", rows.len())));
    }
    let highest = rows
        .iter()
        .flatten()
        .flatten()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    if highest == f64::NEG_INFINITY {
        return Err(at(
            end,
            "every post is NODATA_value: the file holds no height",
        ));
    }
    // The file's rows run north to south; the terrain's from the south.
    let heights = rows
        .iter()
        .rev()
        .flatten()
        .map(|v| v.unwrap_or(highest))
        .collect();
    let half = |centred: bool| if centred { 0.0 } else { 0.5 * cell };
    let origin = DVec2::new(x0 + half(xc), y0 + half(yc));
    Terrain::new(origin, cell, nx, ny, heights).map_err(|e| at(end, e.to_string()))
}

/// Refuses a terrain whose posts do not reach over the whole ROI (from
/// `(0, 0)` to `(W, H)`): beyond its posts the heights would be made up.
pub fn check_covers(t: &Terrain, roi: &Roi) -> Result<(), DemError> {
    let (lo, hi) = (t.origin(), t.far_corner());
    let eps = 1e-9 * t.spacing();
    if lo.x > eps || lo.y > eps || hi.x < roi.width - eps || hi.y < roi.height - eps {
        return Err(DemError {
            line: None,
            why: format!(
                "the grid's posts span x {:.1}..{:.1} m, y {:.1}..{:.1} m, which does not cover \
                 the ROI, x 0..{} m, y 0..{} m",
                lo.x, hi.x, lo.y, hi.y, roi.width, roi.height
            ),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = "ncols 3\nnrows 2\nxllcorner -5\nyllcorner -5\ncellsize 10\nNODATA_value -9999\n\
                        10 20 30\n1 2 -9999\n";

    #[test]
    fn a_grid_is_read_south_row_first_posts_at_cell_centres() {
        let t = read_esri_ascii(GOOD).unwrap();
        assert_eq!(t.posts(), (3, 2));
        assert_eq!(t.origin(), DVec2::new(0.0, 0.0));
        assert_eq!(t.spacing(), 10.0);
        // The file's last row is the south one; its no-data post takes the highest height.
        assert_eq!([t.post(0, 0), t.post(1, 0), t.post(2, 0)], [1.0, 2.0, 30.0]);
        assert_eq!([t.post(0, 1), t.post(2, 1)], [10.0, 30.0]);
        let centred = read_esri_ascii(&GOOD.replace("xllcorner -5", "XLLCENTER 3")).unwrap();
        assert_eq!(centred.origin(), DVec2::new(3.0, 0.0));
    }

    #[test]
    fn a_bad_file_is_refused_at_its_line() {
        let cases = [
            (
                GOOD.replace("ncols 3", "ncols three"),
                "line 1: `ncols` must be a whole number",
            ),
            (
                GOOD.replace("cellsize 10", "cellsize -1"),
                "line 5: `cellsize` must be greater than 0",
            ),
            (
                GOOD.replace("cellsize 10", "cellsise 10"),
                "line 5: unknown header key `cellsise`",
            ),
            (GOOD.replace("nrows 2\n", ""), "the header has no `nrows`"),
            (
                GOOD.replace("10 20 30", "10 20"),
                "line 7: row 1 has 2 values where ncols is 3",
            ),
            (
                GOOD.replace("10 20 30", "10 NaN 30"),
                "line 7: a height is NaN",
            ),
            (
                GOOD.replace("10 20 30", "10 x 30"),
                "line 7: `x` is not a number",
            ),
            (
                GOOD.replace("10 20 30", "10 inf 30"),
                "line 7: a height is inf",
            ),
            (
                format!("{GOOD}4 5 6\n"),
                "line 9: more than the header's 2 rows",
            ),
            (GOOD.replace("1 2 -9999\n", ""), "1 rows where nrows is 2"),
            (
                GOOD.replace(
                    "10 20 30\n1 2 -9999",
                    "-9999 -9999 -9999\n-9999 -9999 -9999",
                ),
                "every post is NODATA_value",
            ),
        ];
        for (text, want) in cases {
            let e = read_esri_ascii(&text).unwrap_err().to_string();
            assert!(e.contains(want), "{want:?} not in {e:?}");
        }
    }

    #[test]
    fn a_grid_that_does_not_cover_the_roi_is_refused() {
        let t = read_esri_ascii(GOOD).unwrap();
        assert!(
            check_covers(
                &t,
                &Roi {
                    width: 20.0,
                    height: 10.0
                }
            )
            .is_ok()
        );
        let e = check_covers(
            &t,
            &Roi {
                width: 25.0,
                height: 10.0,
            },
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("does not cover the ROI, x 0..25 m"),
            "{e}"
        );
    }
}
