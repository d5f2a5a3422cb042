//! The coverage grid (MODEL.md §5): which cells the downward sensors have seen,
//! when, and the metrics that follow (cumulative coverage, real-time sensed
//! area, age map, revisit gaps).
//!
//! Time is kept in steps: a cell's `last_seen` is the step it was last seen
//! (0 = never, i.e. "seen at t = 0" for the age map); steps are 1, 2, …

use crate::world::World;
use glam::DVec2;

/// `last_seen` value of a blocked cell (or one whose centre is outside the ROI).
const BLOCKED: u32 = u32::MAX;

/// A value no cell holds (steps never reach it): disables the fast path.
const NO_STEP: u32 = u32::MAX - 1;

/// Age statistics of the surveyable cells at one moment.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AgeStats {
    /// Mean age, s.
    pub mean: f64,
    /// Max age, s.
    pub max: f64,
    /// Fraction of cells older than τ_age.
    pub old_fraction: f64,
}

/// `⌈x⌉` for |x| < 2⁶³ without a libm call (baseline x86-64 has no SSE4.1 `roundsd`).
#[inline]
fn ceil_i64(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) < x { t + 1 } else { t }
}

/// `⌊x⌋` for |x| < 2⁶³.
#[inline]
fn floor_i64(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) > x { t - 1 } else { t }
}

/// The grid of square cells over the ROI.
#[derive(Debug, Clone)]
pub struct CoverageGrid {
    nx: usize,
    ny: usize,
    cell: f64,
    last_seen: Vec<u32>,
    surveyable: usize,
    covered: usize,
    /// Σ last_seen over surveyable cells, for the mean age in O(1).
    sum_last_seen: u64,
    /// Histogram of revisit gaps, in steps.
    gaps: Vec<u64>,
    gap_count: u64,
    seen_now: usize,
    fresh: Vec<u32>,
}

impl CoverageGrid {
    /// A grid of `world.cell` cells over the ROI; cells whose centre lies inside an
    /// obstacle, or beyond the ROI's edge, are blocked.
    pub fn new(world: &World) -> Self {
        let cell = world.cell;
        let nx = (world.roi.width / cell - 1e-9).ceil().max(1.0) as usize;
        let ny = (world.roi.height / cell - 1e-9).ceil().max(1.0) as usize;
        let mut last_seen = vec![0u32; nx * ny];
        let mut surveyable = 0;
        for j in 0..ny {
            for i in 0..nx {
                let c = DVec2::new((i as f64 + 0.5) * cell, (j as f64 + 0.5) * cell);
                if !world.roi.contains(c) || world.obstacle_containing(c).is_some() {
                    last_seen[j * nx + i] = BLOCKED;
                } else {
                    surveyable += 1;
                }
            }
        }
        Self {
            nx,
            ny,
            cell,
            last_seen,
            surveyable,
            covered: 0,
            sum_last_seen: 0,
            gaps: Vec::new(),
            gap_count: 0,
            seen_now: 0,
            fresh: Vec::new(),
        }
    }

    /// Columns.
    pub fn nx(&self) -> usize {
        self.nx
    }
    /// Rows (row 0 at y = 0).
    pub fn ny(&self) -> usize {
        self.ny
    }
    /// Cell side, m.
    pub fn cell(&self) -> f64 {
        self.cell
    }
    /// Number of surveyable (not blocked) cells.
    pub fn surveyable(&self) -> usize {
        self.surveyable
    }
    /// Whether cell `(i, j)` is blocked.
    pub fn is_blocked(&self, i: usize, j: usize) -> bool {
        self.last_seen[j * self.nx + i] == BLOCKED
    }
    /// Raw last-seen steps, row-major from y = 0 (`u32::MAX` = blocked, 0 = never).
    pub fn last_seen(&self) -> &[u32] {
        &self.last_seen
    }

    /// Stamps the disks of radius `rc` about `positions` as seen at `step`
    /// (≥ 1): every cell whose centre is within `rc`. Work is one row span per
    /// disk row, so in proportion to the disk's cells; a cell seen in the step
    /// before (the bulk of a moving disk) costs one compare and one store.
    pub fn stamp(&mut self, step: u32, positions: &[DVec2], rc: f64) {
        debug_assert!(step >= 1);
        let (nx, ny, c) = (self.nx as i64, self.ny as i64, self.cell);
        let inv = 1.0 / c;
        let rc2 = rc * rc;
        // At step 1 the step before is "never" (0), which must take the slow path.
        let prev = if step > 1 { step - 1 } else { NO_STEP };
        let mut continuing = 0usize;
        // Cells newly entering a visit, by their previous `last_seen`.
        let mut fresh = std::mem::take(&mut self.fresh);
        for p in positions {
            let j0 = ceil_i64((p.y - rc) * inv - 0.5).max(0);
            let j1 = floor_i64((p.y + rc) * inv - 0.5).min(ny - 1);
            for j in j0..=j1 {
                let dy = (j as f64 + 0.5) * c - p.y;
                let half2 = rc2 - dy * dy;
                if half2 < 0.0 {
                    continue;
                }
                let half = half2.sqrt();
                let i0 = ceil_i64((p.x - half) * inv - 0.5).max(0);
                let i1 = floor_i64((p.x + half) * inv - 0.5).min(nx - 1);
                if i0 > i1 {
                    continue;
                }
                let row = (j * nx) as usize;
                let span = &mut self.last_seen[row + i0 as usize..=row + i1 as usize];
                for last in span.iter_mut() {
                    if *last == prev {
                        // The visit goes on: age 1 step → 0.
                        *last = step;
                        continuing += 1;
                    } else if *last != step && *last != BLOCKED {
                        fresh.push(*last);
                        *last = step;
                    }
                }
            }
        }
        self.seen_now = continuing + fresh.len();
        self.sum_last_seen += continuing as u64;
        for &last in fresh.iter() {
            self.sum_last_seen += u64::from(step - last);
            if last == 0 {
                self.covered += 1;
            } else {
                let gap = (step - last) as usize;
                if self.gaps.len() <= gap {
                    self.gaps.resize(gap + 1, 0);
                }
                self.gaps[gap] += 1;
                self.gap_count += 1;
            }
        }
        fresh.clear();
        self.fresh = fresh;
    }

    /// Cells seen in the last stamped step.
    pub fn seen_now(&self) -> usize {
        self.seen_now
    }
    /// Real-time sensed area of the last stamped step, m².
    pub fn sensed_area(&self) -> f64 {
        self.seen_now as f64 * self.cell * self.cell
    }
    /// Cumulative coverage C(t): seen-at-least-once / surveyable.
    pub fn coverage(&self) -> f64 {
        if self.surveyable == 0 {
            0.0
        } else {
            self.covered as f64 / self.surveyable as f64
        }
    }
    /// Mean age at `step`, s (O(1)).
    pub fn mean_age(&self, step: u32, dt: f64) -> f64 {
        if self.surveyable == 0 {
            return 0.0;
        }
        let mean_last = self.sum_last_seen as f64 / self.surveyable as f64;
        (step as f64 - mean_last) * dt
    }

    /// Mean, max and stale fraction at `step` (a full scan of the grid).
    pub fn age_stats(&self, step: u32, dt: f64, age_threshold: f64) -> AgeStats {
        let mut min_last = u32::MAX;
        let mut old = 0usize;
        let threshold_steps = (age_threshold / dt).round() as i64;
        for &l in &self.last_seen {
            if l == BLOCKED {
                continue;
            }
            min_last = min_last.min(l);
            if i64::from(step) - i64::from(l) > threshold_steps {
                old += 1;
            }
        }
        if self.surveyable == 0 {
            return AgeStats::default();
        }
        AgeStats {
            mean: self.mean_age(step, dt),
            max: (step - min_last.min(step)) as f64 * dt,
            old_fraction: old as f64 / self.surveyable as f64,
        }
    }

    /// Ages of every cell at `step`, s, row-major from y = 0 (NaN for blocked cells).
    pub fn ages(&self, step: u32, dt: f64) -> Vec<f32> {
        self.last_seen
            .iter()
            .map(|&l| {
                if l == BLOCKED {
                    f32::NAN
                } else {
                    ((step - l.min(step)) as f64 * dt) as f32
                }
            })
            .collect()
    }

    /// Largest revisit gap so far, s (0 with none).
    pub fn gap_max(&self, dt: f64) -> f64 {
        self.gaps
            .iter()
            .rposition(|&n| n > 0)
            .map_or(0.0, |g| g as f64 * dt)
    }

    /// 95th percentile (nearest rank) of the revisit gaps, s (0 with none).
    pub fn gap_p95(&self, dt: f64) -> f64 {
        if self.gap_count == 0 {
            return 0.0;
        }
        let rank = ((0.95 * self.gap_count as f64).ceil() as u64).max(1);
        let mut acc = 0;
        for (g, &n) in self.gaps.iter().enumerate() {
            acc += n;
            if acc >= rank {
                return g as f64 * dt;
            }
        }
        0.0
    }

    /// Number of revisit gaps recorded.
    pub fn gap_count(&self) -> u64 {
        self.gap_count
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::{Obstacle, Roi, Side};

    fn world(obstacles: Vec<Obstacle>) -> World {
        World {
            roi: Roi {
                width: 1000.0,
                height: 1000.0,
            },
            entry: Side::West,
            cell: 10.0,
            obstacles,
        }
    }

    #[test]
    fn one_disk_stamps_pi_rc_squared() {
        for rc in [70.0, 100.0] {
            let mut g = CoverageGrid::new(&world(vec![]));
            g.stamp(1, &[DVec2::new(503.0, 497.0)], rc);
            let area = g.sensed_area();
            let exact = std::f64::consts::PI * rc * rc;
            assert!(
                (area - exact).abs() / exact < 0.02,
                "Rc {rc}: {area} vs {exact}"
            );
            assert_eq!(g.coverage(), g.seen_now() as f64 / 10_000.0);
        }
    }

    #[test]
    fn disk_outside_the_roi_counts_only_its_inside_part() {
        let mut g = CoverageGrid::new(&world(vec![]));
        g.stamp(1, &[DVec2::new(0.0, 500.0)], 70.0);
        let half = std::f64::consts::PI * 70.0 * 70.0 / 2.0;
        assert!((g.sensed_area() - half).abs() / half < 0.04);
        g.stamp(2, &[DVec2::new(-500.0, -500.0)], 70.0);
        assert_eq!(g.seen_now(), 0);
    }

    #[test]
    fn blocked_cells_never_count() {
        let sq = Obstacle::new(
            "sq",
            &[
                [400.0, 400.0],
                [600.0, 400.0],
                [600.0, 600.0],
                [400.0, 600.0],
            ],
        )
        .unwrap();
        let mut g = CoverageGrid::new(&world(vec![sq]));
        assert_eq!(g.surveyable(), 10_000 - 400);
        // A disk wholly inside the obstacle sees nothing.
        g.stamp(1, &[DVec2::new(500.0, 500.0)], 70.0);
        assert_eq!(g.seen_now(), 0);
        assert_eq!(g.coverage(), 0.0);
        // Covering everything gives exactly 100 %.
        let all: Vec<DVec2> = (0..10)
            .flat_map(|i| {
                (0..10).map(move |j| DVec2::new(50.0 + 100.0 * i as f64, 50.0 + 100.0 * j as f64))
            })
            .collect();
        g.stamp(2, &all, 75.0);
        assert_eq!(g.coverage(), 1.0);
        assert_eq!(g.seen_now(), 9600);
    }

    #[test]
    fn age_map_and_revisit_gaps_on_a_two_visit_trace() {
        let mut g = CoverageGrid::new(&world(vec![]));
        let here = [DVec2::new(505.0, 505.0)];
        let away = [DVec2::new(-900.0, -900.0)];
        let dt = 0.5;
        // Visit 1: steps 1–3; away 4–9; visit 2: steps 10–11; away after.
        for step in 1..=14u32 {
            let p: &[DVec2] = if (1..=3).contains(&step) || (10..=11).contains(&step) {
                &here
            } else {
                &away
            };
            g.stamp(step, p, 12.0);
        }
        // The disk of 12 m covers the cell of (505, 505) and its 4 neighbours: 5 cells.
        let cells = 5.0;
        assert_eq!(g.coverage(), cells / 10_000.0);
        // One gap per cell, from step 3 to step 10: 7 steps = 3.5 s.
        assert_eq!(g.gap_count(), 5);
        assert_eq!(g.gap_max(dt), 3.5);
        assert_eq!(g.gap_p95(dt), 3.5);
        // At step 14 those cells are 3 steps old (1.5 s), the others 14 steps (7 s).
        let ages = g.ages(14, dt);
        assert_eq!(ages[50 * 100 + 50], 1.5);
        assert_eq!(ages[0], 7.0);
        let stats = g.age_stats(14, dt, 5.0);
        let mean = (cells * 1.5 + (10_000.0 - cells) * 7.0) / 10_000.0;
        assert!((stats.mean - mean).abs() < 1e-12);
        assert_eq!(stats.max, 7.0);
        assert_eq!(stats.old_fraction, (10_000.0 - cells) / 10_000.0);
    }
}
