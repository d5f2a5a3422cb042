//! The alterable attractive field (MODEL.md §4): which side the goal is on, and when it switches.

use crate::scenario::{ScheduleParams, Scheme};
use crate::world::{Roi, Side};
use glam::DVec2;
use rand::Rng;

/// One leg of a scheme's cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Leg {
    side: Side,
    duration: f64,
}

/// A switch of the goal, for the event log.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Switch {
    /// Time of the switch, s.
    pub t: f64,
    /// Leg number (0 = the first leg).
    pub leg: usize,
    /// The new target side.
    pub side: Side,
    /// The new goal point.
    pub goal: DVec2,
    /// Switched early because the swarm arrived.
    pub on_arrival: bool,
}

/// The shared schedule of the goal: one orientation at a time for the whole swarm.
#[derive(Debug, Clone)]
pub struct Schedule {
    scheme: Scheme,
    cycle: Vec<Leg>,
    random_goals: bool,
    switch_on_arrival: bool,
    arrive_distance: f64,
    roi: Roi,
    leg: usize,
    leg_start: f64,
    goal: DVec2,
    fixed_goal: Option<[f64; 2]>,
}

impl Schedule {
    /// The schedule of `scheme` for a swarm entering from `entry` (side *a*);
    /// draws the first goal from `rng` for the composite scheme.
    pub fn new(
        scheme: Scheme,
        p: &ScheduleParams,
        roi: Roi,
        entry: Side,
        rng: &mut impl Rng,
    ) -> Self {
        let a = entry;
        let b = a.ccw_next();
        let c = b.ccw_next();
        let d = c.ccw_next();
        let leg = |side, duration| Leg { side, duration };
        let cycle = match scheme {
            // The cell-based planner sets per-UAV goals; its schedule never switches.
            Scheme::Fixed | Scheme::CellBased => vec![leg(c, f64::INFINITY)],
            Scheme::ToAndFro => vec![leg(c, p.to_and_fro), leg(a, p.to_and_fro)],
            Scheme::Quarter => vec![
                leg(b, p.quarter),
                leg(c, p.quarter),
                leg(d, p.quarter),
                leg(a, p.quarter),
            ],
            Scheme::Composite => {
                let t = p.composite;
                vec![
                    leg(b, t[0]),
                    leg(c, t[1]),
                    leg(d, t[2]),
                    leg(a, t[3]),
                    leg(c, t[4]),
                    leg(a, t[5]),
                ]
            }
        };
        let mut s = Self {
            scheme,
            random_goals: scheme == Scheme::Composite,
            switch_on_arrival: p.switch_on_arrival
                && !matches!(scheme, Scheme::Fixed | Scheme::CellBased),
            arrive_distance: p.arrive_distance,
            cycle,
            roi,
            leg: 0,
            leg_start: 0.0,
            goal: DVec2::ZERO,
            fixed_goal: if scheme == Scheme::Fixed {
                p.fixed_goal
            } else {
                None
            },
        };
        s.goal = s.draw_goal(rng);
        s
    }

    fn current(&self) -> Leg {
        self.cycle[self.leg % self.cycle.len()]
    }

    fn draw_goal(&self, rng: &mut impl Rng) -> DVec2 {
        let side = self.current().side;
        if let Some([x, y]) = self.fixed_goal {
            return DVec2::new(x, y);
        }
        if self.random_goals {
            self.roi.point_on_side(side, rng.random::<f64>())
        } else {
            self.roi.midpoint(side)
        }
    }

    /// The scheme.
    pub fn scheme(&self) -> Scheme {
        self.scheme
    }
    /// The current target side.
    pub fn side(&self) -> Side {
        self.current().side
    }
    /// The current goal point.
    pub fn goal(&self) -> DVec2 {
        self.goal
    }
    /// Number of the current leg (0 = the first).
    pub fn leg(&self) -> usize {
        self.leg
    }

    /// Advances the schedule to time `t` given the swarm's centroid; returns the
    /// switches made (at most one per scheduled interval that has elapsed).
    pub fn update(&mut self, t: f64, centroid: DVec2, rng: &mut impl Rng, out: &mut Vec<Switch>) {
        const EPS: f64 = 1e-9;
        loop {
            let leg = self.current();
            let due = self.leg_start + leg.duration;
            let arrived = self.switch_on_arrival
                && self.roi.distance_to_side(leg.side, centroid) <= self.arrive_distance;
            if t + EPS >= due {
                self.leg_start = due;
            } else if arrived {
                self.leg_start = t;
            } else {
                return;
            }
            self.leg += 1;
            self.goal = self.draw_goal(rng);
            out.push(Switch {
                t: self.leg_start,
                leg: self.leg,
                side: self.side(),
                goal: self.goal,
                on_arrival: t + EPS < due,
            });
            if arrived && t + EPS < due {
                return;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn params() -> ScheduleParams {
        ScheduleParams {
            to_and_fro: 185.0,
            quarter: 130.0,
            composite: [130.0, 130.0, 130.0, 130.0, 185.0, 185.0],
            switch_on_arrival: false,
            arrive_distance: 100.0,
            fixed_goal: None,
        }
    }
    const ROI: Roi = Roi {
        width: 2000.0,
        height: 2000.0,
    };

    fn run(scheme: Scheme, seed: u64) -> (Vec<Side>, Vec<f64>, Vec<DVec2>) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut s = Schedule::new(scheme, &params(), ROI, Side::West, &mut rng);
        let mut sides = vec![s.side()];
        let mut times = vec![0.0];
        let mut goals = vec![s.goal()];
        let mut out = Vec::new();
        for k in 1..=50_000 {
            let t = k as f64 * 0.1;
            out.clear();
            s.update(t, DVec2::new(1000.0, 1000.0), &mut rng, &mut out);
            for sw in &out {
                sides.push(sw.side);
                times.push(sw.t);
                goals.push(sw.goal);
            }
        }
        (sides, times, goals)
    }

    #[test]
    fn each_scheme_visits_its_sides_on_time_over_5000_s() {
        use Side::*;
        let (sides, times, goals) = run(Scheme::Fixed, 1);
        assert_eq!((sides, times), (vec![East], vec![0.0]));
        assert_eq!(goals[0], DVec2::new(2000.0, 1000.0));

        let (sides, times, goals) = run(Scheme::ToAndFro, 1);
        assert_eq!(sides.len(), 1 + (5000.0f64 / 185.0).floor() as usize);
        for (i, side) in sides.iter().enumerate() {
            assert_eq!(*side, if i % 2 == 0 { East } else { West });
            assert!((times[i] - 185.0 * i as f64).abs() < 1e-9);
        }
        assert_eq!(goals[1], DVec2::new(0.0, 1000.0));

        let (sides, times, _) = run(Scheme::Quarter, 1);
        assert_eq!(&sides[..6], &[South, East, North, West, South, East]);
        assert_eq!(sides.len(), 1 + (5000.0f64 / 130.0).floor() as usize);
        assert!(
            times
                .iter()
                .enumerate()
                .all(|(i, t)| (t - 130.0 * i as f64).abs() < 1e-9)
        );

        let (sides, times, _) = run(Scheme::Composite, 1);
        assert_eq!(
            &sides[..9],
            &[South, East, North, West, East, West, South, East, North]
        );
        let cycle = [130.0, 130.0, 130.0, 130.0, 185.0, 185.0];
        let mut t = 0.0;
        for (i, ti) in times.iter().enumerate() {
            assert!((ti - t).abs() < 1e-9, "switch {i} at {ti}, expected {t}");
            t += cycle[i % 6];
        }
        assert!(t > 5000.0 && t - cycle[(times.len() - 1) % 6] <= 5000.0);
    }

    #[test]
    fn composite_goals_are_seeded_and_lie_on_the_target_side() {
        let (sides, _, a) = run(Scheme::Composite, 7);
        let (_, _, b) = run(Scheme::Composite, 7);
        let (_, _, c) = run(Scheme::Composite, 8);
        assert_eq!(a, b);
        assert_ne!(a, c);
        for (side, g) in sides.iter().zip(&a) {
            assert!(ROI.distance_to_side(*side, *g).abs() < 1e-9);
        }
        // Not all at the midpoint.
        assert!(
            a.iter()
                .zip(&sides)
                .any(|(g, s)| g.distance(ROI.midpoint(*s)) > 50.0)
        );
    }

    #[test]
    fn arrival_switches_early() {
        let mut p = params();
        p.switch_on_arrival = true;
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut s = Schedule::new(Scheme::ToAndFro, &p, ROI, Side::West, &mut rng);
        let mut out = Vec::new();
        s.update(10.0, DVec2::new(1000.0, 1000.0), &mut rng, &mut out);
        assert!(out.is_empty());
        s.update(10.1, DVec2::new(1950.0, 1000.0), &mut rng, &mut out);
        assert_eq!(out.len(), 1);
        assert!(out[0].on_arrival && out[0].side == Side::West && out[0].t == 10.1);
    }
}
