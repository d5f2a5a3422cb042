//! UAV trails for the viewer: a rolling window re-logged each frame (bounded
//! cost) and the full path, kept at the same resolution, logged once at the end.

use std::collections::VecDeque;

/// Trail points of every UAV.
#[derive(Debug, Clone)]
pub struct Trails {
    window: f64,
    recent: Vec<VecDeque<(f64, [f32; 2])>>,
    full: Vec<Vec<[f32; 2]>>,
}

impl Trails {
    /// Trails of `n` UAVs keeping the last `window` seconds.
    pub fn new(n: usize, window: f64) -> Self {
        Self {
            window,
            recent: vec![VecDeque::new(); n],
            full: vec![Vec::new(); n],
        }
    }

    /// Adds each UAV's position at time `t`.
    pub fn push(&mut self, t: f64, positions: impl IntoIterator<Item = [f32; 2]>) {
        for (i, p) in positions.into_iter().enumerate() {
            let (Some(recent), Some(full)) = (self.recent.get_mut(i), self.full.get_mut(i)) else {
                continue;
            };
            recent.push_back((t, p));
            while recent.front().is_some_and(|(t0, _)| t - t0 > self.window) {
                recent.pop_front();
            }
            full.push(p);
        }
    }

    /// The rolling window of each UAV, oldest first.
    pub fn recent(&self) -> impl Iterator<Item = Vec<[f32; 2]>> + '_ {
        self.recent
            .iter()
            .map(|q| q.iter().map(|(_, p)| *p).collect())
    }

    /// The whole path of each UAV.
    pub fn full(&self) -> &[Vec<[f32; 2]>] {
        &self.full
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_window_rolls_and_the_full_path_keeps_everything() {
        let mut t = Trails::new(2, 10.0);
        for k in 0..30 {
            let x = k as f32;
            t.push(k as f64, [[x, 0.0], [0.0, x]]);
        }
        let recent: Vec<_> = t.recent().collect();
        assert_eq!(recent[0].len(), 11);
        assert_eq!(recent[0][0], [19.0, 0.0]);
        assert_eq!(t.full()[1].len(), 30);
    }
}
