//! The `age-seeking` scheme's choice (docs/MODEL.md §4b): which side's band
//! of the age map is oldest, and which third of that band. A scheme beyond
//! the article, on the same fields and dynamics as its three.

use crate::coverage::{CoverageGrid, region_cells};
use crate::world::{Region, Roi, Side};
use glam::DVec2;

/// Into how many equal segments a band is cut along its side.
pub const SEGMENTS: usize = 3;

/// The sides considered at a decision, after the swarm flew toward
/// `current`: the three others, counter-clockwise from its neighbour (ties go
/// to the first).
pub fn candidates(current: Side) -> [Side; 3] {
    let b = current.ccw_next();
    [b, b.ccw_next(), b.ccw_next().ccw_next()]
}

/// Where a point lies along `side`, as a fraction in `[0, 1]` counter-clockwise
/// (the parameter of [`Roi::point_on_side`]).
fn along(roi: &Roi, side: Side, p: DVec2) -> f64 {
    let s = match side {
        Side::South => p.x / roi.width,
        Side::East => p.y / roi.height,
        Side::North => (roi.width - p.x) / roi.width,
        Side::West => (roi.height - p.y) / roi.height,
    };
    s.clamp(0.0, 1.0)
}

/// The ROI's extent across `side` (the distance to the opposite side).
fn across(roi: &Roi, side: Side) -> f64 {
    match side {
        Side::South | Side::North => roi.height,
        Side::East | Side::West => roi.width,
    }
}

/// The next target of a swarm keeping `region` (the ROI, or a group's) under
/// watch: among its sides other than `current`, the one whose band has the
/// greatest mean age (over its surveyable cells), and the fraction along it
/// of the centre of its oldest segment. A band reaches `band` of the
/// region's extent across its side. With no surveyable cell in any band:
/// the first candidate's midpoint.
pub fn choose(grid: &CoverageGrid, region: &Region, current: Side, band: f64) -> (Side, f64) {
    let roi = &region.roi;
    let sides = candidates(current);
    // (sum of ages in steps, cells) per side and segment.
    let mut tally = [[(0.0_f64, 0_u64); SEGMENTS]; 3];
    for (idx, c) in region_cells(region, grid.cell(), grid.nx(), grid.ny()) {
        let Some(age) = grid.age_steps(idx) else {
            continue;
        };
        let c = region.local(c);
        for (k, &side) in sides.iter().enumerate() {
            if roi.distance_to_side(side, c) < band * across(roi, side) {
                let seg = ((along(roi, side, c) * SEGMENTS as f64) as usize).min(SEGMENTS - 1);
                let t = &mut tally[k][seg];
                t.0 += f64::from(age);
                t.1 += 1;
            }
        }
    }
    let mean = |(sum, n): (f64, u64)| (n > 0).then(|| sum / n as f64);
    let band = |k: usize| {
        let (sum, n) = tally[k]
            .iter()
            .fold((0.0, 0), |(s, m), &(a, b)| (s + a, m + b));
        mean((sum, n))
    };
    let mut best: Option<(usize, f64)> = None;
    for k in 0..3 {
        if let Some(a) = band(k)
            && best.is_none_or(|(_, b)| a > b)
        {
            best = Some((k, a));
        }
    }
    let Some((k, _)) = best else {
        return (sides[0], 0.5);
    };
    let mut seg: Option<(usize, f64)> = None;
    for (m, &t) in tally[k].iter().enumerate() {
        if let Some(a) = mean(t)
            && seg.is_none_or(|(_, b)| a > b)
        {
            seg = Some((m, a));
        }
    }
    let m = seg.map_or(1, |(m, _)| m);
    (sides[k], (m as f64 + 0.5) / SEGMENTS as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::World;

    fn world() -> World {
        World {
            roi: Roi {
                width: 2000.0,
                height: 2000.0,
            },
            entry: Side::South,
            cell: 100.0,
            obstacles: Vec::new(),
        }
    }

    #[test]
    fn the_band_the_swarm_last_saw_is_not_chosen_and_the_oldest_third_is() {
        let w = world();
        let mut grid = CoverageGrid::new(&w);
        let (wd, ht) = (w.roi.width, w.roi.height);
        // At step 100 the swarm sees the whole south half and the east
        // side's northern end: the north band is the oldest, then the west
        // band's northern two thirds.
        let mut seen = Vec::new();
        let mut y = 50.0;
        while y < ht / 2.0 {
            let mut x = 50.0;
            while x < wd {
                seen.push(DVec2::new(x, y));
                x += 100.0;
            }
            y += 100.0;
        }
        grid.stamp(100, &seen, 60.0);
        grid.stamp(150, &[DVec2::new(wd - 50.0, ht - 50.0)], 60.0);
        let (side, s) = choose(&grid, &Region::whole(w.roi), Side::South, 0.25);
        assert_eq!(side, Side::North);
        // North runs from (W, H) to (0, H): its eastern third was just seen.
        assert!(s > 1.0 / 3.0, "{s}");
        // Flown toward the north, the choice is among the other three.
        let (side, _) = choose(&grid, &Region::whole(w.roi), Side::North, 0.25);
        assert_eq!(side, Side::West);
    }

    #[test]
    fn a_deeper_band_sees_the_old_cells_a_shallow_one_leaves_out() {
        // Everything seen at step 100 but a strip 600–800 m from the north
        // side, seen at step 1: the oldest cells lie 30–40 % into the ROI
        // from the north.
        let w = world();
        let mut grid = CoverageGrid::new(&w);
        let (mut recent, mut old) = (Vec::new(), Vec::new());
        for i in 0..20 {
            for j in 0..20 {
                let p = DVec2::new(50.0 + 100.0 * i as f64, 50.0 + 100.0 * j as f64);
                if (1200.0..1400.0).contains(&p.y) {
                    old.push(p);
                } else {
                    recent.push(p);
                }
            }
        }
        grid.stamp(1, &old, 60.0);
        grid.stamp(100, &recent, 60.0);
        let region = Region::whole(w.roi);
        // A quarter deep, the north band holds none of them: the bands tie
        // and the first candidate (east) wins.
        assert_eq!(choose(&grid, &region, Side::South, 0.25).0, Side::East);
        // Half deep, the north band holds them all.
        assert_eq!(choose(&grid, &region, Side::South, 0.45).0, Side::North);
    }
}
