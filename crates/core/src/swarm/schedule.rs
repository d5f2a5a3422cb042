//! The alterable attractive field (docs/MODEL.md §4): the schemes, their
//! intervals, which side the goal is on, and when it switches.

use crate::world::{Roi, Side};
use glam::DVec2;
use rand::Rng;

/// How the attractive field's orientation is altered (docs/MODEL.md §4); `ALL`
/// is in the order the article presents them.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    strum::Display,
    strum::IntoStaticStr,
    strum::VariantArray,
)]
#[strum(serialize_all = "kebab-case")]
pub enum Scheme {
    /// The conventional field: one goal, the opposite side's midpoint.
    Fixed,
    /// Opposite side, entry side, opposite side, ...
    ToAndFro,
    /// b, c, d, a, b, ... (the four sides counter-clockwise from the entry side's neighbour).
    Quarter,
    /// b, c, d, a, c, a, repeated, with goal points drawn along each side.
    Composite,
    /// The baseline of docs/MODEL.md §6: each UAV flies to the coarse cell with the
    /// best age-minus-distance score (Nigam-style; see [`super::cell_based`]).
    CellBased,
}

impl crate::named::Named for Scheme {
    const WHAT: &str = "scheme";
}

/// Where on the target side a scheme's goal lies (docs/MODEL.md §4).
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    strum::Display,
    strum::IntoStaticStr,
    strum::VariantArray,
)]
#[strum(serialize_all = "kebab-case")]
pub enum GoalRule {
    /// One goal for the swarm: the side's midpoint.
    Midpoint,
    /// A uniform field perpendicular to the side: each UAV's goal is its own
    /// projection onto the side, so each keeps its lane.
    Lanes,
    /// One point per UAV, drawn uniformly along the side at every switch.
    PerUav,
    /// One point for the swarm, drawn uniformly along the side at every switch.
    SharedRandom,
}

impl crate::named::Named for GoalRule {
    const WHAT: &str = "goal rule";
}

/// Which side the first leg of the quarter and composite schemes targets
/// (docs/MODEL.md §4).
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    strum::Display,
    strum::IntoStaticStr,
    strum::VariantArray,
)]
#[strum(serialize_all = "kebab-case")]
pub enum FirstTarget {
    /// Side b, the entry side's counter-clockwise neighbour (the quarter
    /// scheme's own example).
    Neighbour,
    /// Side c, the side opposite the entry side (the flowchart's "far away").
    Far,
}

impl crate::named::Named for FirstTarget {
    const WHAT: &str = "first target";
}

/// τ_tf as a fraction of the crossing time W / v_c (docs/MODEL.md §4).
pub const TO_AND_FRO_CROSSINGS: f64 = 0.925;
/// τ_q as a fraction of the crossing time W / v_c.
pub const QUARTER_CROSSINGS: f64 = 0.65;

/// Intervals of the alterable field (docs/MODEL.md §4), seconds. `Default` is
/// [`for_crossing`](Self::for_crossing) of docs/MODEL.md's 2000 m ROI at 10 m/s.
#[derive(Debug, Clone, PartialEq)]
pub struct ScheduleParams {
    /// τ_tf.
    pub to_and_fro: f64,
    /// τ_q.
    pub quarter: f64,
    /// t1..t6.
    pub composite: [f64; 6],
    /// Switch early when the centroid comes within `arrive_distance` of the target side.
    pub switch_on_arrival: bool,
    /// m.
    pub arrive_distance: f64,
    /// Goal of the fixed scheme (`None`: the opposite side's midpoint).
    pub fixed_goal: Option<[f64; 2]>,
    /// Where the goal lies on the side: to-and-fro, quarter, composite.
    pub goal_rules: [GoalRule; 3],
    /// The quarter and composite schemes' first target.
    pub first_target: FirstTarget,
}

impl Default for ScheduleParams {
    fn default() -> Self {
        Self::for_crossing(2000.0, 10.0)
    }
}

impl ScheduleParams {
    /// docs/MODEL.md's intervals for a ROI `width` m wide flown at `speed` m/s:
    /// τ_tf = 0.925 · W / v_c, τ_q = 0.65 · W / v_c, composite [τ_q ×4, τ_tf ×2].
    pub fn for_crossing(width: f64, speed: f64) -> Self {
        Self::for_crossings(width, speed, TO_AND_FRO_CROSSINGS, QUARTER_CROSSINGS)
    }

    /// The intervals `tf` and `q` crossings long (a crossing: `width / speed`).
    pub fn for_crossings(width: f64, speed: f64, tf: f64, q: f64) -> Self {
        let crossing = width / speed;
        let (tf, q) = (tf * crossing, q * crossing);
        Self {
            to_and_fro: tf,
            quarter: q,
            composite: [q, q, q, q, tf, tf],
            switch_on_arrival: false,
            arrive_distance: 100.0,
            fixed_goal: None,
            goal_rules: [
                GoalRule::Midpoint,
                GoalRule::Midpoint,
                GoalRule::SharedRandom,
            ],
            first_target: FirstTarget::Neighbour,
        }
    }

    /// The goal rule of `scheme` (the midpoint for the schemes without one).
    pub fn goal_rule(&self, scheme: Scheme) -> GoalRule {
        match scheme {
            Scheme::ToAndFro => self.goal_rules[0],
            Scheme::Quarter => self.goal_rules[1],
            Scheme::Composite => self.goal_rules[2],
            Scheme::Fixed | Scheme::CellBased => GoalRule::Midpoint,
        }
    }

    /// The shortest interval of `scheme` (∞ for the schemes that never switch).
    pub fn shortest(&self, scheme: Scheme) -> f64 {
        match scheme {
            Scheme::Fixed | Scheme::CellBased => f64::INFINITY,
            Scheme::ToAndFro => self.to_and_fro,
            Scheme::Quarter => self.quarter,
            Scheme::Composite => self.composite.iter().copied().fold(f64::INFINITY, f64::min),
        }
    }
}

/// One leg of a scheme's cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Leg {
    side: Side,
    duration: f64,
}

/// A switch of the goal to another side, for the event log.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GoalSwitch {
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
    rule: GoalRule,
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
        // The quarter legs from the first target on, counter-clockwise.
        let q = match p.first_target {
            FirstTarget::Neighbour => [b, c, d, a],
            FirstTarget::Far => [c, d, a, b],
        };
        let cycle = match scheme {
            // The cell-based planner sets per-UAV goals; its schedule never switches.
            Scheme::Fixed | Scheme::CellBased => vec![leg(c, f64::INFINITY)],
            Scheme::ToAndFro => vec![leg(c, p.to_and_fro), leg(a, p.to_and_fro)],
            Scheme::Quarter => q.iter().map(|&s| leg(s, p.quarter)).collect(),
            Scheme::Composite => {
                // A quarter period, then a to-and-fro period from where it ended.
                let t = p.composite;
                let last = q[3];
                vec![
                    leg(q[0], t[0]),
                    leg(q[1], t[1]),
                    leg(q[2], t[2]),
                    leg(last, t[3]),
                    leg(last.opposite(), t[4]),
                    leg(last, t[5]),
                ]
            }
        };
        let mut s = Self {
            scheme,
            rule: p.goal_rule(scheme),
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
        if self.rule == GoalRule::SharedRandom {
            self.roi.point_on_side(side, rng.random::<f64>())
        } else {
            self.roi.midpoint(side)
        }
    }

    /// The scheme.
    pub fn scheme(&self) -> Scheme {
        self.scheme
    }
    /// Where the goal lies on the side.
    pub fn rule(&self) -> GoalRule {
        self.rule
    }
    /// Under the `per-uav` rule, one goal point for each of `n` UAVs, drawn
    /// uniformly along the current side in UAV order; empty under the others
    /// (the swarm shares [`goal`](Self::goal)).
    pub fn own_goals(&self, n: usize, rng: &mut impl Rng) -> Vec<DVec2> {
        if self.rule != GoalRule::PerUav {
            return Vec::new();
        }
        let side = self.side();
        (0..n)
            .map(|_| self.roi.point_on_side(side, rng.random::<f64>()))
            .collect()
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

    /// Advances the schedule to time `t` given the swarm's centroid: switches
    /// the goal when the leg's interval has elapsed (or the swarm arrived) and
    /// returns the switch.
    ///
    /// At most one switch per call, by construction: called once per step, a
    /// leg shorter than the step would fall behind the clock (never loop), and
    /// scenario validation rejects intervals shorter than the step.
    pub fn update(&mut self, t: f64, centroid: DVec2, rng: &mut impl Rng) -> Option<GoalSwitch> {
        const EPS: f64 = 1e-9;
        let leg = self.current();
        let due = self.leg_start + leg.duration;
        let on_arrival = t + EPS < due;
        if !on_arrival {
            self.leg_start = due;
        } else if self.switch_on_arrival
            && self.roi.distance_to_side(leg.side, centroid) <= self.arrive_distance
        {
            self.leg_start = t;
        } else {
            return None;
        }
        self.leg += 1;
        self.goal = self.draw_goal(rng);
        Some(GoalSwitch {
            t: self.leg_start,
            leg: self.leg,
            side: self.side(),
            goal: self.goal,
            on_arrival,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn params() -> ScheduleParams {
        ScheduleParams::default()
    }

    #[test]
    fn default_intervals_are_model_section_4() {
        let p = params();
        assert!((p.to_and_fro - 185.0).abs() < 1e-9 && (p.quarter - 130.0).abs() < 1e-9);
        assert_eq!(p.composite[..4], [p.quarter; 4]);
        assert_eq!(p.composite[4..], [p.to_and_fro; 2]);
        assert_eq!((p.switch_on_arrival, p.arrive_distance), (false, 100.0));
    }

    #[test]
    fn a_leg_shorter_than_the_step_switches_once_per_update_and_never_loops() {
        // Far below the step: 1 ms legs updated every 0.1 s. The schedule falls
        // behind the clock rather than switching a hundred times in one call.
        let mut p = params();
        p.quarter = 1e-3;
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut s = Schedule::new(Scheme::Quarter, &p, ROI, Side::West, &mut rng);
        let switches = (1..=1000)
            .filter(|k| s.update(*k as f64 * 0.1, DVec2::ZERO, &mut rng).is_some())
            .count();
        assert_eq!(switches, 1000);
        assert_eq!(s.leg(), 1000);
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
        for k in 1..=50_000 {
            let t = k as f64 * 0.1;
            if let Some(sw) = s.update(t, DVec2::new(1000.0, 1000.0), &mut rng) {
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
        assert!(
            s.update(10.0, DVec2::new(1000.0, 1000.0), &mut rng)
                .is_none()
        );
        let sw = s
            .update(10.1, DVec2::new(1950.0, 1000.0), &mut rng)
            .unwrap();
        assert!(sw.on_arrival && sw.side == Side::West && sw.t == 10.1);
    }
}
