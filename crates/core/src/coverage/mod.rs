//! The coverage grid (docs/MODEL.md §5): which cells the downward sensors have seen,
//! when, and the metrics that follow (cumulative coverage, real-time sensed
//! area, age map, revisit gaps).
//!
//! Time is kept in steps (1, 2, …). Each cell counts the disks it lies in now
//! (`inside`); a cell outside every disk keeps the last step it was seen
//! (`last_seen`, 0 = never, i.e. "seen at t = 0" for the age map). Stamping a
//! step visits only the cells a disk newly enters or leaves (row-span
//! differences, see [`spans`]), so its cost follows the disk's perimeter, not
//! its area; the tests check it against a full scan of every disk.

mod bands;
mod blocks;
mod cameras;
pub use blocks::region_cells;
pub mod spans;

use crate::world::World;
use bands::{Band, Tally};
use glam::DVec2;
use spans::DiskSpans;

/// One piece of a stamp's work, for a runner that may run several at once.
pub type Task<'a> = &'a mut (dyn FnMut() + Send);

/// Hands `jobs` to `run` as [`Task`]s.
pub fn run_each<F: FnMut() + Send>(run: &dyn Fn(&mut [Task<'_>]), jobs: &mut [F]) {
    run(&mut jobs.iter_mut().map(|j| j as Task<'_>).collect::<Vec<_>>());
}

/// Advances the disks `first..` of a chunk: `(first, new spans, old spans)`.
type Advance<'a> = dyn Fn(usize, &mut [DiskSpans], &[DiskSpans]) + Sync + 'a;

/// `last_seen` value of a blocked cell (or one whose centre is outside the ROI).
const BLOCKED: u32 = u32::MAX;

/// One grid cell: the last step it was seen while outside every disk
/// ([`BLOCKED`] for a blocked cell), and how many disks it lies in now.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(super) struct Cell {
    pub(super) last_seen: u32,
    pub(super) inside: u32,
}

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

/// The grid of square cells over the ROI.
#[derive(Debug, Clone)]
pub struct CoverageGrid {
    nx: usize,
    ny: usize,
    cell: f64,
    /// Row-major from y = 0; one cache line serves both fields of a cell.
    cells: Vec<Cell>,
    surveyable: usize,
    covered: usize,
    /// Cells inside at least one disk now.
    inside_now: usize,
    /// Σ last_seen over the surveyable cells outside every disk.
    sum_outside: u64,
    /// Histogram of revisit gaps, in steps.
    gaps: Vec<u64>,
    gap_count: u64,
    /// Each disk's cells at the last stamp, and the new ones being computed.
    disks: Vec<DiskSpans>,
    /// The cameras' runs of the last stamp ([`stamp_runs`](Self::stamp_runs)).
    sets: Vec<Vec<crate::air::Run>>,
    next: Vec<DiskSpans>,
    /// Each band's list of gaps, kept between stamps.
    band_gaps: Vec<Vec<u32>>,
    last_step: u32,
    /// How many surveyable cells outside every disk were last seen at each
    /// step from `seen_from` on (none before it): the oldest cell's step is
    /// `seen_from`, which only moves forward, so the samples' age max needs
    /// no scan of the grid.
    outside_by_seen: std::collections::VecDeque<u32>,
    seen_from: u32,
}

impl CoverageGrid {
    /// A grid of `world.cell` cells over the ROI; cells whose centre lies inside an
    /// obstacle, or beyond the ROI's edge, are blocked.
    pub fn new(world: &World) -> Self {
        let cell = world.cell;
        let nx = (world.roi.width / cell - 1e-9).ceil().max(1.0) as usize;
        let ny = (world.roi.height / cell - 1e-9).ceil().max(1.0) as usize;
        let mut last_seen = vec![0u32; nx * ny];
        let centre =
            |i: usize, j: usize| DVec2::new((i as f64 + 0.5) * cell, (j as f64 + 0.5) * cell);
        for j in 0..ny {
            for i in 0..nx {
                if !world.roi.contains(centre(i, j)) {
                    last_seen[j * nx + i] = BLOCKED;
                }
            }
        }
        // Each obstacle blocks cells within its own box only.
        let index = |x: f64, n: usize| ((x / cell - 0.5).max(0.0) as usize).min(n - 1);
        // No-fly zones come and go: the cells under them stay surveyable.
        for o in world.obstacles.iter().filter(|o| !o.is_zone()) {
            let (lo, hi) = o.vertices.iter().fold(
                (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
                |(lo, hi), &v| (lo.min(v), hi.max(v)),
            );
            for j in index(lo.y, ny)..=index(hi.y, ny) + 1 {
                for i in index(lo.x, nx)..=index(hi.x, nx) + 1 {
                    if i < nx && j < ny && o.contains(centre(i, j)) {
                        last_seen[j * nx + i] = BLOCKED;
                    }
                }
            }
        }
        let surveyable = last_seen.iter().filter(|&&s| s != BLOCKED).count();
        let cells = last_seen
            .into_iter()
            .map(|last_seen| Cell {
                last_seen,
                inside: 0,
            })
            .collect();
        Self {
            nx,
            ny,
            cell,
            cells,
            surveyable,
            covered: 0,
            inside_now: 0,
            sum_outside: 0,
            gaps: Vec::new(),
            gap_count: 0,
            disks: Vec::new(),
            sets: Vec::new(),
            next: Vec::new(),
            band_gaps: Vec::new(),
            last_step: 0,
            outside_by_seen: [surveyable as u32].into(),
            seen_from: 0,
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
        self.cells[j * self.nx + i].last_seen == BLOCKED
    }
    /// Whether cell `idx` (row-major from y = 0) has ever been seen.
    pub fn was_seen(&self, idx: usize) -> bool {
        let c = self.cells[idx];
        c.last_seen != BLOCKED && (c.last_seen != 0 || c.inside > 0)
    }
    /// Whether cell `idx` lies in at least one disk at the last stamp.
    #[inline]
    pub fn inside_now(&self, idx: usize) -> bool {
        self.cells[idx].inside > 0
    }

    /// Age of cell `idx` at the last stamped step, in steps (`None` if blocked).
    #[inline]
    pub fn age_steps(&self, idx: usize) -> Option<u32> {
        let Cell {
            last_seen: l,
            inside,
        } = self.cells[idx];
        if l == BLOCKED {
            None
        } else if inside > 0 {
            Some(0)
        } else {
            Some(self.last_step.saturating_sub(l))
        }
    }

    /// Stamps the disks of radius `rc` about `positions` as seen at `step`
    /// (greater than the previous stamp's): every cell whose centre is within
    /// `rc`. Disk `k` is compared with disk `k` of the previous stamp, and only
    /// the cells it entered or left are touched.
    pub fn stamp(&mut self, step: u32, positions: &[DVec2], rc: f64) {
        self.stamp_with(step, positions, rc, 1, &|jobs| {
            jobs.iter_mut().for_each(|job| job());
        });
    }

    /// [`stamp`](Self::stamp) with its work cut into `parts` jobs (chunks of
    /// disks, then bands of rows, see [`bands`]) handed to `run`, which may
    /// run them at once: the same grid, bit for bit, for any `parts`.
    pub fn stamp_with(
        &mut self,
        step: u32,
        positions: &[DVec2],
        rc: f64,
        parts: usize,
        run: &dyn Fn(&mut [Task<'_>]),
    ) {
        debug_assert!(step > self.last_step);
        let prev_step = self.last_step;
        let mut next = std::mem::take(&mut self.next);
        let n = positions.len().max(self.disks.len());
        self.disks.resize_with(n, DiskSpans::default);
        next.resize_with(n, DiskSpans::default);
        let parts = parts.clamp(1, n.clamp(1, self.ny));
        let (cell, nx, ny) = (self.cell, self.nx, self.ny);
        let advance = |first: usize, new: &mut [DiskSpans], old: &[DiskSpans]| {
            for (k, (spans, prev)) in new.iter_mut().zip(old).enumerate() {
                match positions.get(first + k) {
                    Some(&p) => {
                        spans.advance(prev, p, rc, cell, nx, ny);
                    }
                    // A disk no longer flown (a UAV lost) leaves all its cells.
                    None => spans.vacate(prev),
                }
            }
        };
        let old_disks = std::mem::take(&mut self.disks);
        let mut gaps = std::mem::take(&mut self.band_gaps);
        if parts == 1 {
            // One band over the whole grid, with nothing to allocate.
            advance(0, &mut next, &old_disks);
            let mut tally_gaps = gaps.pop().unwrap_or_default();
            tally_gaps.clear();
            let mut band = Band {
                row0: 0,
                rows: ny as i64,
                nx: nx as i64,
                cells: &mut self.cells,
                tally: Tally {
                    gaps: tally_gaps,
                    ..Tally::default()
                },
            };
            band.stamp(&next, &old_disks, step, prev_step);
            let tally = band.tally;
            gaps.clear();
            gaps.push(self.absorb(tally, step, prev_step));
        } else {
            self.stamp_bands(&mut gaps, parts, &mut next, &old_disks, step, run, &advance);
        }
        self.band_gaps = gaps;
        next.truncate(positions.len());
        self.disks = next;
        self.next = old_disks;
        self.last_step = step;
        // The oldest step still held by a cell outside every disk.
        while self.seen_from < step && self.outside_by_seen.front().is_none_or(|&n| n == 0) {
            self.outside_by_seen.pop_front();
            self.seen_from += 1;
        }
    }

    /// The count of cells outside every disk last seen at `step`.
    fn outside_seen_at(&mut self, step: u32) -> &mut u32 {
        let k = (step - self.seen_from) as usize;
        if self.outside_by_seen.len() <= k {
            self.outside_by_seen.resize(k + 1, 0);
        }
        &mut self.outside_by_seen[k]
    }

    /// Adds a band's tally of the stamp at `step` (after `prev`) to the
    /// grid's; hands back its gap list, to reuse.
    fn absorb(&mut self, t: Tally, step: u32, prev: u32) -> Vec<u32> {
        self.inside_now = (self.inside_now as i64 + t.inside_now) as usize;
        self.sum_outside = (self.sum_outside as i64 + t.sum_outside) as u64;
        self.covered += t.covered as usize;
        // Cells that entered a disk leave their step's count, those that left
        // join the previous stamp's.
        if t.covered > 0 {
            *self.outside_seen_at(0) -= t.covered as u32;
        }
        *self.outside_seen_at(prev) += t.left as u32;
        for &gap in &t.gaps {
            *self.outside_seen_at(step - gap) -= 1;
            let gap = gap as usize;
            if self.gaps.len() <= gap {
                self.gaps.resize(gap + 1, 0);
            }
            self.gaps[gap] += 1;
        }
        self.gap_count += t.gaps.len() as u64;
        t.gaps
    }

    /// The stamp cut into `parts` jobs for `run`: the disks advanced in
    /// chunks, then the cells stamped in bands of rows.
    #[allow(clippy::too_many_arguments)]
    fn stamp_bands(
        &mut self,
        gaps: &mut Vec<Vec<u32>>,
        parts: usize,
        next: &mut [DiskSpans],
        old_disks: &[DiskSpans],
        step: u32,
        run: &dyn Fn(&mut [Task<'_>]),
        advance: &Advance<'_>,
    ) {
        let (nx, ny, n) = (self.nx, self.ny, next.len());
        let prev_step = self.last_step;
        gaps.resize_with(parts, Vec::new);
        let rows = ny.div_ceil(parts);
        let mut bands: Vec<Band<'_>> = self
            .cells
            .chunks_mut(rows * nx)
            .zip(gaps.drain(..))
            .enumerate()
            .map(|(b, (cells, mut gaps))| {
                gaps.clear();
                Band {
                    row0: (b * rows) as i64,
                    rows: (cells.len() / nx) as i64,
                    nx: nx as i64,
                    cells,
                    tally: Tally {
                        gaps,
                        ..Tally::default()
                    },
                }
            })
            .collect();
        let chunk = n.div_ceil(parts);
        let mut jobs: Vec<_> = next
            .chunks_mut(chunk)
            .zip(old_disks.chunks(chunk))
            .enumerate()
            .map(|(k, (new, old))| move || advance(k * chunk, new, old))
            .collect();
        run_each(run, &mut jobs);
        let new = &*next;
        let mut jobs: Vec<_> = bands
            .iter_mut()
            .map(|band| move || band.stamp(new, old_disks, step, prev_step))
            .collect();
        run_each(run, &mut jobs);
        let tallies: Vec<Tally> = bands.into_iter().map(|b| b.tally).collect();
        for t in tallies {
            let list = self.absorb(t, step, prev_step);
            gaps.push(list);
        }
    }

    /// Cells seen in the last stamped step.
    pub fn seen_now(&self) -> usize {
        self.inside_now
    }
    /// Real-time sensed area of the last stamped step, m².
    pub fn sensed_area(&self) -> f64 {
        self.inside_now as f64 * self.cell * self.cell
    }
    /// Cumulative coverage C(t): seen-at-least-once / surveyable.
    pub fn coverage(&self) -> f64 {
        if self.surveyable == 0 {
            0.0
        } else {
            self.covered as f64 / self.surveyable as f64
        }
    }
    /// Mean age at the last stamped step, s (O(1)).
    pub fn mean_age(&self, dt: f64) -> f64 {
        if self.surveyable == 0 {
            return 0.0;
        }
        let step = u64::from(self.last_step);
        let sum_last = self.sum_outside + self.inside_now as u64 * step;
        (step as f64 - sum_last as f64 / self.surveyable as f64) * dt
    }

    /// Mean, max and stale fraction at the last stamped step (full scans of
    /// the grid, for the run's summary).
    pub fn age_stats(&self, dt: f64, age_threshold: f64) -> AgeStats {
        if self.surveyable == 0 {
            return AgeStats::default();
        }
        let threshold_steps = (age_threshold / dt).round() as u64;
        let step = self.last_step;
        let old = self
            .cells
            .iter()
            .filter(|c| c.inside == 0 && c.last_seen != BLOCKED)
            .filter(|c| u64::from(step - c.last_seen.min(step)) > threshold_steps)
            .count();
        AgeStats {
            mean: self.mean_age(dt),
            max: self.age_max(dt),
            old_fraction: old as f64 / self.surveyable as f64,
        }
    }

    /// The largest age at the last stamped step, s: the age of the oldest
    /// cell outside every disk (0 with none), from the counts kept by step,
    /// with no pass over the grid. What the time samples read, and
    /// [`age_stats`](Self::age_stats)'s `max`.
    pub fn age_max(&self, dt: f64) -> f64 {
        if self.inside_now >= self.surveyable {
            return 0.0;
        }
        f64::from(self.last_step - self.seen_from) * dt
    }

    /// [`age_max`](Self::age_max) by a pass over every cell, for the tests.
    #[cfg(test)]
    fn age_max_by_scan(&self, dt: f64) -> f64 {
        let oldest = self
            .cells
            .iter()
            .map(|c| if c.inside > 0 { BLOCKED } else { c.last_seen })
            .fold(BLOCKED, u32::min);
        if oldest == BLOCKED {
            return 0.0;
        }
        f64::from(self.last_step - oldest.min(self.last_step)) * dt
    }

    /// Ages of every cell at the last stamped step, s, row-major from y = 0 (NaN for blocked cells).
    pub fn ages(&self, dt: f64) -> Vec<f32> {
        (0..self.cells.len())
            .map(|idx| {
                self.age_steps(idx)
                    .map_or(f32::NAN, |a| (f64::from(a) * dt) as f32)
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
mod tests;
