//! The alterable attractive field (docs/MODEL.md §4): the schemes, their
//! intervals, which side the goal is on, and when it switches.

use crate::world::{Region, Side};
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
#[non_exhaustive]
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
    /// best age-minus-distance score (Nigam-style; see `swarm::cell_based`).
    CellBased,
    /// Beyond the article (docs/MODEL.md §4b): at each decision the swarm goes
    /// to the side whose band of the age map is oldest, at the oldest third of
    /// it; a decision when the swarm arrives or the leg has lasted τ_tf.
    AgeSeeking,
    /// Beyond the article (docs/MODEL.md §4d): one closed tour over the
    /// region, passes a footprint apart, the UAVs evenly spaced along it,
    /// each aiming a look-ahead along it.
    Loop,
    /// Beyond the article (docs/MODEL.md §4d): the region cut into strips of
    /// equal area, one per UAV, each swept back and forth.
    Lawnmower,
    /// The goal is set by the caller between steps (the Python package, a
    /// replayed action log); until it is, the opposite side's midpoint.
    External,
}

crate::named::named_serde!(Scheme);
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
#[non_exhaustive]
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
    /// One point for the swarm, a lane further over at every switch: the ROI
    /// cut into `sweep_lanes` lanes across the sides, taken in turn there and
    /// back (the lane centres 1/8, 3/8, 5/8, 7/8, 5/8, … of four), so that
    /// successive crossings lie side by side as in the traditional
    /// to-and-fro search pattern.
    Sweep,
}

crate::named::named_serde!(GoalRule);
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
#[non_exhaustive]
pub enum FirstTarget {
    /// Side b, the entry side's counter-clockwise neighbour (the quarter
    /// scheme's own example).
    Neighbour,
    /// Side c, the side opposite the entry side (the flowchart's "far away").
    Far,
}

crate::named::named_serde!(FirstTarget);
impl crate::named::Named for FirstTarget {
    const WHAT: &str = "first target";
}

/// `[schedule]`: the alterable field's intervals and goal rules
/// (docs/MODEL.md §4), as the scenario file writes them. `Default` is
/// docs/MODEL.md's. Unset intervals scale with the crossing time W / v_c of
/// the region flown: [`intervals`](Self::intervals) resolves them.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ScheduleParams {
    /// τ_tf, s; default `to_and_fro_crossings` · W / v_c.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub to_and_fro_s: Option<f64>,
    /// τ_q, s; default `quarter_crossings` · W / v_c.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quarter_s: Option<f64>,
    /// τ_tf in crossings of the ROI (W / v_c), when `to_and_fro_s` is unset.
    pub to_and_fro_crossings: f64,
    /// τ_q in crossings of the ROI (W / v_c), when `quarter_s` is unset.
    pub quarter_crossings: f64,
    /// The composite scheme's t1..t4 in crossings of the ROI, when
    /// `composite_s` is unset.
    pub composite_quarter_crossings: f64,
    /// The composite scheme's t5, t6 in crossings of the ROI, when
    /// `composite_s` is unset.
    pub composite_to_and_fro_crossings: f64,
    /// Where the to-and-fro goal lies on its side.
    pub to_and_fro_goal: GoalRule,
    /// Where the quarter goal lies on its side.
    pub quarter_goal: GoalRule,
    /// Where the composite goal lies on its side.
    pub composite_goal: GoalRule,
    /// The quarter and composite schemes' first target: `neighbour` (side b)
    /// or `far` (side c).
    pub first_target: FirstTarget,
    /// Lanes of the `sweep` goal rule: a leg's goal one lane over from the last.
    pub sweep_lanes: u32,
    /// How deep a side's band of the age map reaches into the region under
    /// the `age-seeking` scheme, as a fraction of the region's extent across
    /// that side (docs/MODEL.md §4b).
    pub age_band_fraction: f64,
    /// t1..t6 of the composite scheme, s; default its crossings' parts
    /// `[composite_quarter ×4, composite_to_and_fro ×2]` · W / v_c.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub composite_s: Option<Vec<f64>>,
    /// Switch early when the centroid comes within `arrive_distance_m` of the target side.
    pub switch_on_arrival: bool,
    /// Distance to the target side that counts as arrival, m.
    pub arrive_distance_m: f64,
    /// Goal point `[x_m, y_m]` of the `fixed` scheme (default: the opposite side's midpoint).
    #[serde(
        skip_serializing_if = "Option::is_none",
        deserialize_with = "crate::shape::opt_array::<_, 2>"
    )]
    pub fixed_goal: Option<[f64; 2]>,
}

/// τ_tf as a fraction of the crossing time W / v_c (docs/MODEL.md §4).
pub const TO_AND_FRO_CROSSINGS: f64 = 0.925;
/// τ_q as a fraction of the crossing time W / v_c.
pub const QUARTER_CROSSINGS: f64 = 0.65;

impl Default for ScheduleParams {
    /// The first reconstruction's: composite's parts equal to τ_q and τ_tf.
    fn default() -> Self {
        Self {
            to_and_fro_s: None,
            quarter_s: None,
            // The fitted values (docs/MODEL.md §9a); the first
            // reconstruction's (TO_AND_FRO_CROSSINGS, QUARTER_CROSSINGS, the
            // midpoint and shared-random goals) are crates/core/scenarios/params/reconstruction.toml.
            to_and_fro_crossings: 4.58,
            quarter_crossings: 1.72,
            composite_quarter_crossings: 1.4,
            composite_to_and_fro_crossings: 4.43,
            to_and_fro_goal: GoalRule::PerUav,
            quarter_goal: GoalRule::PerUav,
            composite_goal: GoalRule::PerUav,
            first_target: FirstTarget::Neighbour,
            sweep_lanes: 4,
            age_band_fraction: 0.25,
            composite_s: None,
            switch_on_arrival: false,
            arrive_distance_m: 100.0,
            fixed_goal: None,
        }
    }
}

/// The intervals flown (docs/MODEL.md §4), s: the set ones, the others their
/// crossings of a region `width` m wide at `speed` m/s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Intervals {
    /// τ_tf.
    pub to_and_fro: f64,
    /// τ_q.
    pub quarter: f64,
    /// t1..t6.
    pub composite: [f64; 6],
}

impl ScheduleParams {
    /// The intervals over a region `width` m wide flown at `speed` m/s: each
    /// set one as set, the others their crossings · `width / speed`
    /// (`composite_s` counts when it holds the six values).
    pub fn intervals(&self, width: f64, speed: f64) -> Intervals {
        let crossing = width / speed;
        let cq = self.composite_quarter_crossings * crossing;
        let ctf = self.composite_to_and_fro_crossings * crossing;
        Intervals {
            to_and_fro: self
                .to_and_fro_s
                .unwrap_or(self.to_and_fro_crossings * crossing),
            quarter: self.quarter_s.unwrap_or(self.quarter_crossings * crossing),
            composite: match self.composite_s.as_deref() {
                Some(&[t1, t2, t3, t4, t5, t6]) => [t1, t2, t3, t4, t5, t6],
                _ => [cq, cq, cq, cq, ctf, ctf],
            },
        }
    }

    /// The goal rule of `scheme` (the midpoint for the schemes without one).
    pub fn goal_rule(&self, scheme: Scheme) -> GoalRule {
        match scheme {
            Scheme::ToAndFro => self.to_and_fro_goal,
            Scheme::Quarter => self.quarter_goal,
            Scheme::Composite => self.composite_goal,
            Scheme::Fixed
            | Scheme::CellBased
            | Scheme::AgeSeeking
            | Scheme::Loop
            | Scheme::Lawnmower
            | Scheme::External => GoalRule::Midpoint,
        }
    }
}

impl Intervals {
    /// The shortest interval of `scheme` (∞ for the schemes that never switch).
    pub fn shortest(&self, scheme: Scheme) -> f64 {
        match scheme {
            Scheme::Fixed
            | Scheme::CellBased
            | Scheme::Loop
            | Scheme::Lawnmower
            | Scheme::External => f64::INFINITY,
            Scheme::ToAndFro | Scheme::AgeSeeking => self.to_and_fro,
            Scheme::Quarter => self.quarter,
            Scheme::Composite => self.composite.iter().copied().fold(f64::INFINITY, f64::min),
        }
    }
}

/// The `sweep` rule's lateral place, as a fraction across the sides, of leg
/// `leg` with `lanes` lanes: the lanes' centres in turn, there and back.
pub fn sweep_fraction(leg: usize, lanes: u32) -> f64 {
    let n = lanes.max(1) as usize;
    if n == 1 {
        return 0.5;
    }
    let period = 2 * n - 2;
    let k = leg % period;
    let lane = if k < n { k } else { period - k };
    (lane as f64 + 0.5) / n as f64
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
    /// Where the sides are: the ROI, or a group's region.
    region: Region,
    leg: usize,
    leg_start: f64,
    goal: DVec2,
    fixed_goal: Option<[f64; 2]>,
    /// Lanes of the `sweep` goal rule.
    sweep_lanes: u32,
    age_band: f64,
    /// The leg chosen from outside the cycle ([`retarget`](Self::retarget)).
    chosen: Option<Leg>,
}

impl Schedule {
    /// The schedule of `scheme` for a swarm entering `region` (the ROI, or a
    /// group's) from `entry` (side *a*); draws the first goal from `rng` for
    /// the composite scheme.
    pub fn new(
        scheme: Scheme,
        p: &ScheduleParams,
        t: &Intervals,
        region: Region,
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
            // The planners set per-UAV goals; their schedule never switches.
            Scheme::Fixed
            | Scheme::CellBased
            | Scheme::Loop
            | Scheme::Lawnmower
            | Scheme::External => vec![leg(c, f64::INFINITY)],
            // Nothing is known at the start: the first leg crosses the ROI.
            Scheme::AgeSeeking => vec![leg(c, t.to_and_fro)],
            Scheme::ToAndFro => vec![leg(c, t.to_and_fro), leg(a, t.to_and_fro)],
            Scheme::Quarter => q.iter().map(|&s| leg(s, t.quarter)).collect(),
            Scheme::Composite => {
                // A quarter period, then a to-and-fro period from where it ended.
                let t = t.composite;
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
            switch_on_arrival: scheme == Scheme::AgeSeeking
                || p.switch_on_arrival
                    && !matches!(
                        scheme,
                        Scheme::Fixed
                            | Scheme::CellBased
                            | Scheme::Loop
                            | Scheme::Lawnmower
                            | Scheme::External
                    ),
            arrive_distance: p.arrive_distance_m,
            cycle,
            region,
            leg: 0,
            leg_start: 0.0,
            goal: DVec2::ZERO,
            fixed_goal: if scheme == Scheme::Fixed {
                p.fixed_goal
            } else {
                None
            },
            sweep_lanes: p.sweep_lanes.max(1),
            age_band: p.age_band_fraction,
            chosen: None,
        };
        s.goal = s.draw_goal(rng);
        s
    }

    fn current(&self) -> Leg {
        self.chosen
            .unwrap_or_else(|| self.cycle[self.leg % self.cycle.len()])
    }

    fn draw_goal(&self, rng: &mut impl Rng) -> DVec2 {
        let side = self.current().side;
        if let Some([x, y]) = self.fixed_goal {
            return DVec2::new(x, y);
        }
        let roi = self.region.roi;
        let local = match self.rule {
            GoalRule::SharedRandom => roi.point_on_side(side, rng.random::<f64>()),
            GoalRule::Sweep => {
                // The same lateral place on every side: x / W on the south and
                // north sides, y / H on the west and east.
                let f = sweep_fraction(self.leg, self.sweep_lanes);
                roi.project_to_side(side, DVec2::new(f * roi.width, f * roi.height))
            }
            _ => roi.midpoint(side),
        };
        self.region.global(local)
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
            .map(|_| {
                let local = self.region.roi.point_on_side(side, rng.random::<f64>());
                self.region.global(local)
            })
            .collect()
    }
    /// The `age-seeking` band's depth, as a fraction of the region across a side.
    pub fn age_band(&self) -> f64 {
        self.age_band
    }

    /// Where its sides are.
    pub fn region(&self) -> Region {
        self.region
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
    /// returns the switch. The schemes whose next leg is chosen elsewhere
    /// (`age-seeking`, `external`) never switch here: see [`due`](Self::due)
    /// and [`retarget`](Self::retarget).
    ///
    /// At most one switch per call, by construction: called once per step, a
    /// leg shorter than the step would fall behind the clock (never loop), and
    /// scenario validation rejects intervals shorter than the step.
    pub fn update(&mut self, t: f64, centroid: DVec2, rng: &mut impl Rng) -> Option<GoalSwitch> {
        if matches!(self.scheme, Scheme::AgeSeeking | Scheme::External) {
            return None;
        }
        let on_arrival = self.due(t, centroid)?;
        self.leg_start = self.next_start(t, on_arrival);
        self.leg += 1;
        self.goal = self.draw_goal(rng);
        Some(self.switch(on_arrival))
    }

    /// Whether the current leg ends at `t`: `Some(false)` when its interval
    /// has elapsed, `Some(true)` when the swarm arrived first (where the
    /// scheme switches on arrival), `None` while it goes on.
    pub fn due(&self, t: f64, centroid: DVec2) -> Option<bool> {
        const EPS: f64 = 1e-9;
        let leg = self.current();
        let early = t + EPS < self.leg_start + leg.duration;
        if !early {
            return Some(false);
        }
        (self.switch_on_arrival && self.arrived(centroid)).then_some(true)
    }

    /// Whether a swarm centred at `centroid` has arrived at the target side:
    /// within `arrive_distance` of its line (docs/MODEL.md §4).
    pub fn arrived(&self, centroid: DVec2) -> bool {
        self.distance_to_side(centroid) <= self.arrive_distance
    }

    /// Distance from `p` (ROI coordinates) to the target side's line, positive
    /// inside the region.
    pub fn distance_to_side(&self, p: DVec2) -> f64 {
        self.region
            .roi
            .distance_to_side(self.side(), self.region.local(p))
    }

    /// Whether the goal lies on the target side (the schemes' goals do; a
    /// caller's may be any point).
    pub fn goal_on_side(&self) -> bool {
        self.distance_to_side(self.goal).abs() < 1e-6
    }

    /// When the next leg starts: now if the swarm arrived (or the leg had no
    /// end); else where the leg's interval ran out, on the clock's grid.
    fn next_start(&self, t: f64, on_arrival: bool) -> f64 {
        let end = self.leg_start + self.current().duration;
        if on_arrival || !end.is_finite() {
            t
        } else {
            end
        }
    }

    fn switch(&self, on_arrival: bool) -> GoalSwitch {
        GoalSwitch {
            t: self.leg_start,
            leg: self.leg,
            side: self.side(),
            goal: self.goal,
            on_arrival,
        }
    }

    /// A new leg chosen outside the cycle: toward `goal` on `side`, from `t`,
    /// as long as the scheme's interval (τ_tf for `age-seeking`, no end for
    /// `external`); returns the switch for the event log.
    pub fn retarget(&mut self, t: f64, side: Side, goal: DVec2, on_arrival: bool) -> GoalSwitch {
        self.leg_start = self.next_start(t, on_arrival);
        let duration = self.cycle[0].duration;
        self.chosen = Some(Leg { side, duration });
        self.leg += 1;
        self.goal = goal;
        self.switch(on_arrival)
    }
}

#[cfg(test)]
mod tests;
