//! Stamping the cameras of a run at altitude (docs/MODEL.md §9b.3): each
//! camera's cells as runs by row, compared with its runs of the last stamp;
//! the same cells' bookkeeping as the disks'.

use super::CoverageGrid;
use super::bands::{Band, Tally};
use crate::air::Run;

impl CoverageGrid {
    /// Stamps the cells each camera saw at `step` (greater than the previous
    /// stamp's): `sets[k]`, runs of cells by row then column, is slot k's,
    /// compared with slot k's runs of the previous stamp ([`stamp`](Self::stamp)
    /// for disks; a grid is stamped one way or the other for a whole run).
    /// Hands back the previous stamp's runs, to refill.
    pub fn stamp_runs(&mut self, step: u32, sets: Vec<Vec<Run>>) -> Vec<Vec<Run>> {
        debug_assert!(step > self.last_step);
        let prev_step = self.last_step;
        let old = std::mem::replace(&mut self.sets, sets);
        let mut gaps = std::mem::take(&mut self.band_gaps);
        let mut tally_gaps = gaps.pop().unwrap_or_default();
        tally_gaps.clear();
        let mut band = Band {
            row0: 0,
            rows: self.ny as i64,
            nx: self.nx as i64,
            cells: &mut self.cells,
            tally: Tally {
                gaps: tally_gaps,
                ..Tally::default()
            },
        };
        band.stamp_runs(&self.sets, &old, step, prev_step);
        let tally = band.tally;
        gaps.clear();
        gaps.push(self.absorb(tally, step, prev_step));
        self.band_gaps = gaps;
        self.last_step = step;
        while self.seen_from < step && self.outside_by_seen.front().is_none_or(|&n| n == 0) {
            self.outside_by_seen.pop_front();
            self.seen_from += 1;
        }
        old
    }
}
