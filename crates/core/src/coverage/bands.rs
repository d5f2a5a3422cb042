//! Stamping in row bands: each band's cells are touched by one job, which
//! keeps its own tallies, so the bands of a step can run at once and give the
//! grid one band would.
//!
//! A step's entries all come before its exits (a cell handed from one disk to
//! another stays seen); after that a cell's state does not depend on the
//! order of its entries or exits, and the tallies are integer sums, so the
//! result is the same bits for any number of bands in any order.

use super::spans::DiskSpans;
use super::{BLOCKED, Cell};
use crate::air::Run;

/// What a band's stamp changed in the grid's tallies.
#[derive(Debug, Default)]
pub(super) struct Tally {
    pub(super) inside_now: i64,
    pub(super) covered: u64,
    pub(super) sum_outside: i64,
    /// Cells whose visit ended (last seen at the previous stamp).
    pub(super) left: u64,
    /// The revisit gaps that ended, in steps.
    pub(super) gaps: Vec<u32>,
}

/// Rows `row0..row0 + rows` of the grid's cells, and their tally.
pub(super) struct Band<'a> {
    pub(super) row0: i64,
    pub(super) rows: i64,
    pub(super) nx: i64,
    pub(super) cells: &'a mut [Cell],
    pub(super) tally: Tally,
}

impl Band<'_> {
    /// Every disk's entries into this band (cells of `next` not in `old`, in
    /// the rows it changed), then every disk's exits.
    pub(super) fn stamp(&mut self, next: &[DiskSpans], old: &[DiskSpans], step: u32, prev: u32) {
        let (lo, hi) = (self.row0, self.row0 + self.rows);
        let nx = self.nx;
        for (new, old) in next.iter().zip(old) {
            let rows = new
                .changed()
                .iter()
                .copied()
                .filter(|j| (lo..hi).contains(j));
            new.for_each_in_rows_not_in(old, rows, |j, i| {
                self.enter(((j - lo) * nx + i) as usize, step);
            });
        }
        for (new, old) in next.iter().zip(old) {
            let rows = new
                .changed()
                .iter()
                .copied()
                .filter(|j| (lo..hi).contains(j));
            old.for_each_in_rows_not_in(new, rows, |j, i| {
                self.leave(((j - lo) * nx + i) as usize, prev);
            });
        }
    }

    /// The cameras' entries (cells of a `next` slot's runs not in the same
    /// slot's `old` runs; each list by row, then column), then their exits:
    /// the whole grid is one band. A row whose runs did not change is
    /// skipped.
    pub(super) fn stamp_runs(&mut self, next: &[Vec<Run>], old: &[Vec<Run>], step: u32, prev: u32) {
        let n = next.len().max(old.len());
        let nx = self.nx as usize;
        for k in 0..n {
            for_each_not_in(runs(next, k), runs(old, k), |j, i| {
                self.enter(j * nx + i, step)
            });
        }
        for k in 0..n {
            for_each_not_in(runs(old, k), runs(next, k), |j, i| {
                self.leave(j * nx + i, prev)
            });
        }
    }

    #[inline]
    fn enter(&mut self, idx: usize, step: u32) {
        let cell = &mut self.cells[idx];
        let last = cell.last_seen;
        if last == BLOCKED {
            return;
        }
        cell.inside += 1;
        if cell.inside > 1 {
            return;
        }
        // A new visit begins.
        let t = &mut self.tally;
        t.inside_now += 1;
        t.sum_outside -= i64::from(last);
        if last == 0 {
            t.covered += 1;
        } else {
            t.gaps.push(step - last);
        }
    }

    #[inline]
    fn leave(&mut self, idx: usize, prev: u32) {
        let cell = &mut self.cells[idx];
        if cell.last_seen == BLOCKED {
            return;
        }
        cell.inside -= 1;
        if cell.inside == 0 {
            // The visit ended: last seen at the previous stamp.
            cell.last_seen = prev;
            self.tally.inside_now -= 1;
            self.tally.sum_outside += i64::from(prev);
            self.tally.left += 1;
        }
    }
}

/// Slot `k`'s runs, none past the end.
fn runs(v: &[Vec<Run>], k: usize) -> &[Run] {
    v.get(k).map_or(&[], Vec::as_slice)
}

/// Calls `f(j, i)` with every cell of the runs `a` that is not in the runs
/// `b` (both by row, then column), row by row; a row with the same runs in
/// both is skipped.
fn for_each_not_in(a: &[Run], b: &[Run], mut f: impl FnMut(usize, usize)) {
    let (mut x, mut y) = (0, 0);
    while x < a.len() {
        let j = a[x].0;
        let xe = x + a[x..].iter().take_while(|r| r.0 == j).count();
        while y < b.len() && b[y].0 < j {
            y += 1;
        }
        let ye = y + b[y..].iter().take_while(|r| r.0 == j).count();
        let (row_a, row_b) = (&a[x..xe], &b[y..ye]);
        if let ([(_, a0, a1)], [(_, b0, b1)]) = (row_a, row_b) {
            // One run in each (a footprint's row seen whole): the ends that moved.
            let (a0, a1, b0, b1) = (*a0, *a1, *b0, *b1);
            for i in a0..=a1.min(b0.saturating_sub(1)) {
                if i < b0 {
                    f(j as usize, i as usize);
                }
            }
            for i in a0.max(b1 + 1)..=a1 {
                f(j as usize, i as usize);
            }
        } else if row_a != row_b {
            let mut m = 0;
            for &(_, i0, i1) in row_a {
                for i in i0..=i1 {
                    while m < row_b.len() && row_b[m].2 < i {
                        m += 1;
                    }
                    if m >= row_b.len() || row_b[m].1 > i {
                        f(j as usize, i as usize);
                    }
                }
            }
        }
        x = xe;
        y = ye;
    }
}
