//! The freshness no strategy can beat (docs/MODEL.md §9c): a lower bound on
//! the time-averaged mean age and on the longest time a cell goes unseen,
//! from the area the footprints could have swept along the paths flown.
//!
//! Every cell a UAV sees at a step has its centre within `r` of the UAV, so
//! its square (side `s`) lies in `p ⊕ B`, `B` the disk of radius `r` grown
//! by the square. The squares are disjoint, so the cells seen at the steps
//! `k − j ..= k` by one UAV number at most `area(polyline ⊕ B) / s²`, and
//! the polyline through those positions sweeps at most
//! `area(B) + Σ (2 r |d| + s (|dx| + |dy|))` over its chords `d`. The
//! ledger keeps the two sums of the chords, per step, for the whole swarm.

use glam::DVec2;

/// The bound on a run so far ([`SweepLedger::bound`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Bound {
    /// No run flying these paths has a time-averaged mean age below this, s.
    pub age_mean_s: f64,
    /// No run flying these paths keeps every cell's age at or below less
    /// than this at every step, s (the largest revisit gap, the open gaps
    /// counted).
    pub unseen_max_s: f64,
}

/// What the footprints could have swept, step by step: the chords flown
/// and the largest footprint.
#[derive(Debug, Clone, Default)]
pub struct SweepLedger {
    /// Cell side s, m.
    cell: f64,
    /// Surveyable cells M.
    cells: usize,
    /// The largest footprint radius flown so far, m.
    radius: f64,
    /// Tracks begun (UAVs at the first step, and each later one that joins
    /// or launches).
    tracks: usize,
    /// The UAVs at each step, and the tracks begun by each step (cumulative).
    alive: Vec<u64>,
    begun: Vec<u64>,
    /// Each UAV's last position, by id, and the step it was seen at (0: never).
    last: Vec<DVec2>,
    seen_at: Vec<u64>,
    /// Steps observed.
    step: u64,
    /// Σ|d| over the swarm's chords up to each step (index k − 1 for step k).
    length: Vec<f64>,
    /// Σ(|dx| + |dy|) likewise.
    taxi: Vec<f64>,
}

impl SweepLedger {
    /// A ledger for a grid of `cells` surveyable cells of side `cell`.
    pub fn new(cell: f64, cells: usize) -> Self {
        Self {
            cell,
            cells,
            ..Self::default()
        }
    }

    /// Adds one step's positions (`ids[k]` the UAV at `positions[k]`;
    /// empty: `k`) and its largest footprint radius: the chord of each UAV
    /// that flew the step before too, and a new track for each that did not
    /// (a start, a join, a launch). A UAV is followed by its id, so that a
    /// slot that leaves (a loss, a landing) moves no one else's chord.
    pub fn observe(&mut self, positions: &[DVec2], ids: &[usize], radius: f64) {
        self.radius = self.radius.max(radius);
        let (mut len, mut taxi) = (
            self.length.last().copied().unwrap_or(0.0),
            self.taxi.last().copied().unwrap_or(0.0),
        );
        self.step += 1;
        for (k, p) in positions.iter().enumerate() {
            let id = ids.get(k).copied().unwrap_or(k);
            if id >= self.last.len() {
                self.last.resize(id + 1, DVec2::ZERO);
                self.seen_at.resize(id + 1, 0);
            }
            if self.step > 1 && self.seen_at[id] == self.step - 1 {
                let d = *p - self.last[id];
                len += d.length();
                taxi += d.x.abs() + d.y.abs();
            } else {
                self.tracks += 1;
            }
            self.last[id] = *p;
            self.seen_at[id] = self.step;
        }
        self.length.push(len);
        self.taxi.push(taxi);
        self.alive.push(positions.len() as u64);
        self.begun.push(self.tracks as u64);
    }

    fn steps(&self) -> usize {
        self.length.len()
    }

    /// The cells the swarm could have seen at the steps `k − j ..= k`
    /// (1-based `k`), as a fraction of the surveyable cells.
    fn reach(&self, k: usize, j: usize) -> f64 {
        let at = |v: &[f64], k: usize| v[k - 1];
        self.reach_of(
            self.tracks_in(k, j),
            at(&self.length, k) - at(&self.length, k - j),
            at(&self.taxi, k) - at(&self.taxi, k - j),
        )
    }

    /// The tracks that fly some step of `k − j ..= k`: those at its first
    /// step, and those begun after it (a join, a launch).
    fn tracks_in(&self, k: usize, j: usize) -> f64 {
        let first = k - j - 1;
        (self.alive[first] + self.begun[k - 1] - self.begun[first]) as f64
    }

    /// The fraction of the surveyable cells a window of `tracks` tracks
    /// could reach whose chords sum to `length` (Σ|d|) and `taxi` (Σ(|dx| + |dy|)).
    fn reach_of(&self, tracks: f64, length: f64, taxi: f64) -> f64 {
        let swept = 2.0 * self.radius * length + self.cell * taxi;
        (self.start_area(tracks) + swept) / self.area()
    }

    /// area(B) for each of `tracks`: what they see with no chord flown, m².
    fn start_area(&self, tracks: f64) -> f64 {
        let (s, r) = (self.cell, self.radius);
        tracks * (std::f64::consts::PI * r * r + 4.0 * r * s + s * s)
    }

    /// The surveyable area M s², m².
    fn area(&self) -> f64 {
        self.cells as f64 * self.cell * self.cell
    }

    /// The bound on the steps observed, each `h` s long.
    pub fn bound(&self, h: f64) -> Bound {
        let k = self.steps();
        if k == 0 || self.cells == 0 {
            return Bound::default();
        }
        Bound {
            age_mean_s: self.age_mean_bound(h),
            unseen_max_s: self.unseen_max_bound() as f64 * h,
        }
    }

    /// The least mean age at the last step observed, s: `h Σ_{j<k} (1 −
    /// reach(k, j))⁺` (the reach grows with j, so the sum stops where it
    /// is whole). What the viewer draws under the mean age.
    pub fn age_now(&self, h: f64) -> f64 {
        let k = self.steps();
        if self.cells == 0 {
            return 0.0;
        }
        let mut sum = 0.0;
        for j in 0..k {
            let reach = self.reach(k, j);
            if reach >= 1.0 {
                break;
            }
            sum += 1.0 - reach;
        }
        h * sum
    }

    /// The time-averaged mean age's bound (§9c): at step k the mean age is
    /// `h Σ_{j<k} P(age > j h)`, and `P(age > j h) ≥ (1 − reach(k, j))⁺`;
    /// over the steps, for each lag `j`, the mean of a convex function is
    /// at least the function of the mean reach, which prefix sums give.
    fn age_mean_bound(&self, h: f64) -> f64 {
        let k = self.steps();
        let prefix = |v: &[f64]| {
            let mut p = Vec::with_capacity(v.len() + 1);
            p.push(0.0);
            let mut acc = 0.0;
            for &x in v {
                acc += x;
                p.push(acc);
            }
            p
        };
        let (pl, pt) = (prefix(&self.length), prefix(&self.taxi));
        let whole = |v: &[u64]| {
            let mut p = Vec::with_capacity(v.len() + 1);
            p.push(0u64);
            for &x in v {
                p.push(p[p.len() - 1] + x);
            }
            p
        };
        let (pa, pb) = (whole(&self.alive), whole(&self.begun));
        let (s, r, area) = (self.cell, self.radius, self.area());
        let mut sum = 0.0;
        for j in 0..k {
            let n = (k - j) as f64;
            // The tracks of the n windows of lag j, on average (tracks_in's
            // count summed over them): the UAVs at each window's first step
            // and those begun after it.
            let tracks = (pa[k - j] + (pb[k] - pb[j]) - pb[k - j]) as f64 / n;
            let start = self.start_area(tracks) / area;
            // The mean reach over the n windows of lag j (reach_of's
            // formula, in the order the snapshots were pinned in):
            // Σ_{m=j+1}^{k} X_m − Σ_{m=1}^{k−j} X_m, for X the two sums.
            let window = |p: &[f64]| (p[k] - p[j]) - p[k - j];
            let swept = 2.0 * r * window(&pl) + s * window(&pt);
            let reach = start + swept / (n * area);
            sum += n * (1.0 - reach).max(0.0);
        }
        h * sum / k as f64
    }

    /// The least g (steps) such that every window of steps `k − g ..= k`
    /// could reach every cell: a run whose ages all stay at or below g − 1
    /// steps is impossible, so the largest age reached is at least g steps.
    fn unseen_max_bound(&self) -> usize {
        let k = self.steps();
        let covers = |g: usize| (g + 1..=k).all(|m| self.reach(m, g) >= 1.0);
        // `covers` only turns true as g grows (each window's reach grows
        // with g, and there are fewer windows): the first g by bisection.
        let (mut lo, mut hi) = (0, k);
        while lo < hi {
            let mid = (lo + hi) / 2;
            if covers(mid) { hi = mid } else { lo = mid + 1 }
        }
        lo
    }
}

#[cfg(test)]
mod tests;
