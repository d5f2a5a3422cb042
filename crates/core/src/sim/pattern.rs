//! The planned patterns flown (docs/MODEL.md §4d): the plan laid from the
//! scenario, each UAV's goal and goal magnitude set before each step, and
//! the plan told of losses and joins.

use super::Simulation;
use super::frame::PlanView;
use crate::scenario::Scenario;
use crate::swarm::UavState;
use crate::swarm::groups::Group;
use crate::swarm::pattern::{GroupPlan, PatternPlanner, PlanParams, is_planned};

/// The footprint's radius the passes are laid for: Rc, or in 3D the
/// camera's footprint at the cruise height (capped as it is).
pub(super) fn footprint(sc: &Scenario) -> f64 {
    match sc
        .air
        .as_ref()
        .and_then(|a| a.camera.map(|c| (a.altitude.cruise_agl, c)))
    {
        Some((agl, c)) => (agl * c.half_angle.tan()).min(c.rc_max),
        None => sc.sensing.rc_m,
    }
}

/// How a plan is laid and pulled under `sc` (docs/MODEL.md §4d): the
/// pull, the goal's magnitude over k_a, twice what lets the goal field
/// alone command the full bank (`2 g tan γ_max / k_a`, at least 1), so
/// that it holds the plan against the obstacle field at the margin; passes a
/// footprint's width apart less the overlap; turns of R_min at the speed
/// the pull holds (`v_c + pull · k_a / k_v`), a tenth to spare; a margin
/// from obstacles of half the footprint; the look-ahead half the turn
/// radius.
pub(super) fn plan_params(sc: &Scenario) -> (PlanParams, f64, f64) {
    let p = &sc.pattern;
    let d = &sc.dynamics;
    let ka = sc.fields.goal_gain;
    let pull = p
        .pull
        .unwrap_or((2.0 * d.gravity * d.tan_bank_max / ka).max(1.0));
    let v = (d.cruise_speed + pull * ka / d.speed_gain).min(d.max_speed);
    let radius = p.turn_radius_m.unwrap_or(1.1 * d.min_turn_radius(v));
    let footprint = footprint(sc);
    let plan = PlanParams {
        spacing: 2.0 * footprint * (1.0 - p.overlap),
        turn_radius: radius,
        margin: p.margin_m.unwrap_or(0.5 * footprint),
        step: 2.0,
    };
    (plan, p.lookahead_m.unwrap_or(0.5 * radius), pull)
}

/// The planner of `sc`'s planned groups (none without one).
pub(super) fn planner(sc: &Scenario, groups: &[Group]) -> Option<PatternPlanner> {
    let plans: Vec<GroupPlan> = groups
        .iter()
        .filter(|g| is_planned(g.scheme))
        .map(|g| GroupPlan::new(g.scheme, g.region, g.uavs.clone().collect()))
        .collect();
    if plans.is_empty() {
        return None;
    }
    let (plan, lookahead, pull) = plan_params(sc);
    let around = planned_around(sc);
    Some(PatternPlanner::new(plans, &around, sc.world.cell, plan, lookahead).pulled(pull))
}

/// The obstacles a plan goes around: all of them in 2D; in 3D those the
/// UAVs cannot fly over (walls, volumes, buildings whose roof is within
/// the floor of the ceiling), not the roofs they climb over.
fn planned_around(sc: &Scenario) -> Vec<crate::world::Obstacle> {
    let Some(air) = &sc.air else {
        return sc.world.obstacles.clone();
    };
    let a = &air.altitude;
    sc.world
        .obstacles
        .iter()
        .enumerate()
        .filter(|(k, _)| {
            air.volumes
                .get(*k)
                .is_none_or(|v| !(v.is_building() && v.top + a.min_agl <= a.max_alt))
        })
        .map(|(_, o)| o.clone())
        .collect()
}

/// The plan as drawn: each path flown now (a lawnmower's with its UAV, a
/// loop's once) and the lawnmower's strips.
fn view(p: &PatternPlanner) -> PlanView {
    let mut paths: Vec<(Option<usize>, Vec<glam::DVec2>)> = Vec::new();
    let mut shared = Vec::new();
    for g in p.groups() {
        for &id in &g.ids {
            let Some(k) = p.path_of(id) else { continue };
            let mut pts = p.paths()[k].points().to_vec();
            // Closed: back to the first point.
            if let Some(&first) = pts.first() {
                pts.push(first);
            }
            match g.scheme {
                crate::swarm::schedule::Scheme::Lawnmower => paths.push((Some(id), pts)),
                _ if !shared.contains(&k) => {
                    shared.push(k);
                    paths.push((None, pts));
                }
                _ => {}
            }
        }
    }
    let strips = p
        .strips()
        .iter()
        .map(|(id, r)| {
            let (o, s) = (r.origin, r.roi);
            (*id, [o.x, o.y, o.x + s.width, o.y + s.height])
        })
        .collect();
    PlanView {
        version: p.version(),
        paths,
        strips,
    }
}

/// Each planned UAV on its slot, at cruise speed along its path.
pub(super) fn starts(p: &PatternPlanner, states: &mut [UavState], cruise: f64) {
    for (id, s) in states.iter_mut().enumerate() {
        if let Some((at, heading)) = p.start(id) {
            *s = UavState {
                v: cruise,
                theta: heading,
                x: at.x,
                y: at.y,
            };
        }
    }
}

impl Simulation {
    /// Before a step: each planned UAV's place along its path, the loop's
    /// spacing, and each one's goal and goal magnitude.
    pub(super) fn steer_pattern(&mut self) {
        let m = &mut self.model;
        let Some(p) = &mut m.pattern else {
            return;
        };
        let ahead = self.sc.dynamics.max_speed * self.sc.dt;
        for (slot, s) in m.states.iter().enumerate() {
            p.track(m.ids[slot], s.pos(), ahead);
        }
        p.space();
        if m.plan_view
            .as_ref()
            .is_none_or(|v| v.version != p.version())
        {
            m.plan_view = Some(std::sync::Arc::new(view(p)));
        }
        let n = m.states.len();
        if m.goals.len() != n {
            let fallback = m.schedules[0].goal();
            m.goals.resize(n, fallback);
        }
        m.gains.resize(n, None);
        for slot in 0..n {
            let id = m.ids[slot];
            if let Some(goal) = p.goal(id) {
                m.goals[slot] = goal;
                m.gains[slot] = Some(p.gain(id));
            } else {
                m.gains[slot] = None;
            }
        }
    }

    /// The plan told that UAV `uav` is lost (before its slot goes).
    pub(super) fn pattern_lose(&mut self, uav: usize) {
        let m = &mut self.model;
        let Some(p) = &mut m.pattern else {
            return;
        };
        let (ids, states) = (&m.ids, &m.states);
        let at = |id: usize| ids.iter().position(|&i| i == id).map(|k| states[k].pos());
        p.lose(uav, at);
    }

    /// The plan told that UAV `uav` joined group `g` at `start` (after its
    /// slot is added).
    pub(super) fn pattern_join(&mut self, uav: usize, g: usize, start: UavState) {
        let m = &mut self.model;
        let Some(p) = &mut m.pattern else {
            return;
        };
        // The group's index among the planned ones.
        let planned = m.groups[..g]
            .iter()
            .filter(|x| is_planned(x.scheme))
            .count();
        if !is_planned(m.groups[g].scheme) {
            return;
        }
        let (ids, states) = (&m.ids, &m.states);
        let at = |id: usize| ids.iter().position(|&i| i == id).map(|k| states[k].pos());
        p.join(uav, planned, start.pos(), at);
    }

    /// The planned patterns, if the scenario flies one.
    pub fn pattern(&self) -> Option<&PatternPlanner> {
        self.model.pattern.as_ref()
    }
}

/// The plan of `sc`'s planned groups, laid as a simulation lays it (`None`
/// without one): what `surveil bench` times.
pub fn plan(sc: &Scenario) -> Option<PatternPlanner> {
    planner(sc, &sc.flown_groups())
}

/// The speed a planned UAV holds on a straight pass: `v_c + pull · k_a /
/// k_v`, within the speed bounds (docs/MODEL.md §4d).
pub fn planned_speed(sc: &Scenario) -> f64 {
    let d = &sc.dynamics;
    let (_, _, pull) = plan_params(sc);
    (d.cruise_speed + pull * sc.fields.goal_gain / d.speed_gain).min(d.max_speed)
}

/// The time-averaged mean age the plan predicts before it is flown
/// (docs/MODEL.md §4d): every planned UAV on its path from its slot at
/// [`planned_speed`], no field, no turn lag, the footprint of the passes
/// stamped on the grid at every step. `None` for a scenario with no plan.
pub fn predicted_age(sc: &Scenario) -> Option<f64> {
    let p = planner(sc, &sc.flown_groups())?;
    let v = planned_speed(sc);
    let radius = footprint(sc);
    let mut grid = crate::coverage::CoverageGrid::new(&sc.world);
    let starts: Vec<(usize, f64)> = (0..sc.uavs())
        .filter_map(|id| Some((p.path_of(id)?, p.arc_of(id)?)))
        .collect();
    let mut positions = Vec::with_capacity(starts.len());
    let steps = sc.steps();
    let mut sum = 0.0;
    for k in 1..=steps {
        let s = v * sc.dt * k as f64;
        positions.clear();
        positions.extend(
            starts
                .iter()
                .map(|&(path, arc)| p.paths()[path].at(arc + s)),
        );
        grid.stamp(u32::try_from(k).unwrap_or(u32::MAX - 1), &positions, radius);
        sum += grid.mean_age(sc.dt);
    }
    Some(sum / steps.max(1) as f64)
}
