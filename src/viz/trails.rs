//! UAV trails for the viewer, by UAV id: a rolling window re-logged each
//! frame (bounded cost; only the UAVs still flying) and the full path, kept at
//! the same resolution, logged once at the end (lost UAVs' too).

use std::collections::VecDeque;

/// Trail points of every tracked UAV.
#[derive(Debug, Clone)]
pub struct Trails<P = [f32; 2]> {
    window: f64,
    recent: Vec<VecDeque<(f64, P)>>,
    full: Vec<Vec<P>>,
}

impl<P: Copy> Trails<P> {
    /// Trails of `n` tracked UAVs keeping the last `window` seconds.
    pub fn new(n: usize, window: f64) -> Self {
        Self {
            window,
            recent: vec![VecDeque::new(); n],
            full: vec![Vec::new(); n],
        }
    }

    /// Adds each `(tracked index, position)` at time `t`; drops the recent
    /// trails of those not given (no longer flying).
    pub fn push(&mut self, t: f64, positions: impl IntoIterator<Item = (usize, P)>) {
        let mut seen = vec![false; self.recent.len()];
        for (i, p) in positions {
            let (Some(recent), Some(full)) = (self.recent.get_mut(i), self.full.get_mut(i)) else {
                continue;
            };
            seen[i] = true;
            recent.push_back((t, p));
            while recent.front().is_some_and(|(t0, _)| t - t0 > self.window) {
                recent.pop_front();
            }
            full.push(p);
        }
        for (recent, seen) in self.recent.iter_mut().zip(seen) {
            if !seen {
                recent.clear();
            }
        }
    }

    /// The rolling window of each tracked UAV still flying, oldest point
    /// first, with its tracked index.
    pub fn recent(&self) -> impl Iterator<Item = (usize, Vec<P>)> + '_ {
        self.recent
            .iter()
            .enumerate()
            .filter(|(_, q)| !q.is_empty())
            .map(|(i, q)| (i, q.iter().map(|(_, p)| *p).collect()))
    }

    /// The whole path of each tracked UAV.
    pub fn full(&self) -> &[Vec<P>] {
        &self.full
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_rolls_and_the_full_path_keeps_everything() {
        let mut t: Trails = Trails::new(2, 10.0);
        for k in 0..30 {
            let x = k as f32;
            t.push(k as f64, [(0, [x, 0.0]), (1, [0.0, x])]);
        }
        let recent: Vec<_> = t.recent().collect();
        assert_eq!(recent[0].1.len(), 11);
        assert_eq!(recent[0].1[0], [19.0, 0.0]);
        assert_eq!(t.full()[1].len(), 30);
        // UAV 1 is lost: its recent trail goes, its full path stays.
        t.push(30.0, [(0, [30.0, 0.0])]);
        let recent: Vec<_> = t.recent().map(|(i, _)| i).collect();
        assert_eq!(recent, [0]);
        assert_eq!(t.full()[1].len(), 30);
    }
}
