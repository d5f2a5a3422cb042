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

    /// The cameras' entries (cells of a `next` set not in the same slot's
    /// `old` set, both ascending), then their exits: the whole grid is one
    /// band.
    pub(super) fn stamp_sets(&mut self, next: &[Vec<u32>], old: &[Vec<u32>], step: u32, prev: u32) {
        let n = next.len().max(old.len());
        for k in 0..n {
            for_each_not_in(set(next, k), set(old, k), |c| self.enter(c as usize, step));
        }
        for k in 0..n {
            for_each_not_in(set(old, k), set(next, k), |c| self.leave(c as usize, prev));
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

/// Calls `f` with every element of ascending `a` that is not in ascending `b`.
fn for_each_not_in(a: &[u32], b: &[u32], mut f: impl FnMut(u32)) {
    let mut j = 0;
    for &x in a {
        while j < b.len() && b[j] < x {
            j += 1;
        }
        if j >= b.len() || b[j] != x {
            f(x);
        }
    }
}

/// Slot `k`'s set, empty past the end.
fn set(v: &[Vec<u32>], k: usize) -> &[u32] {
    v.get(k).map_or(&[], Vec::as_slice)
}
