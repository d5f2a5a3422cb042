//! Flying a plan (docs/MODEL.md §4d): the `[pattern]` section, where each
//! UAV starts, its goal a look-ahead along its path (pure pursuit), the
//! loop's spacing held by the goal's magnitude, and what a loss or a join
//! changes.

use super::{ClosedPath, PlanParams, equal_strips, loop_path, sweep_path};
use crate::rules::{Invalid, in_closed, positive};
use crate::swarm::schedule::Scheme;
use crate::world::{Obstacle, Region};
use glam::DVec2;

/// `[pattern]`: how the planned patterns are laid and flown
/// (docs/MODEL.md §4d). `Default` is docs/MODEL.md's.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PatternParams {
    /// The share of a footprint's width that neighbouring passes overlap:
    /// passes `2 r (1 − overlap)` apart.
    pub overlap: f64,
    /// How far along its path ahead of itself a UAV aims, m (`None`: half the
    /// turn radius).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lookahead_m: Option<f64>,
    /// The turns' radius, m (`None`: the tightest turn the goal field can
    /// command at the speed it holds, and never under R_min, with a tenth
    /// to spare).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub turn_radius_m: Option<f64>,
    /// How far a pass keeps from an obstacle, m (`None`: half the
    /// footprint's radius).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub margin_m: Option<f64>,
    /// The goal's magnitude on the plan over k_a (`None`: twice what lets
    /// the goal field alone command the full bank, `2 g tan γ_max / k_a`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pull: Option<f64>,
}

impl Default for PatternParams {
    fn default() -> Self {
        Self {
            overlap: 0.0,
            lookahead_m: None,
            turn_radius_m: None,
            margin_m: None,
            pull: None,
        }
    }
}

impl PatternParams {
    /// Checks the section.
    pub fn validate(&self) -> Result<Self, Invalid> {
        in_closed("overlap", self.overlap, 0.0, 0.9)?;
        for (key, v) in [
            ("lookahead_m", self.lookahead_m),
            ("turn_radius_m", self.turn_radius_m),
            ("margin_m", self.margin_m),
            ("pull", self.pull),
        ] {
            if let Some(v) = v {
                positive(key, v)?;
            }
        }
        Ok(*self)
    }
}

/// Whether `scheme` flies a plan.
pub fn is_planned(scheme: Scheme) -> bool {
    matches!(scheme, Scheme::Loop | Scheme::Lawnmower)
}

/// What the planner needs of the scenario for one group: its scheme, its
/// region and its UAVs' ids.
#[derive(Debug, Clone)]
pub struct GroupPlan {
    /// `loop` or `lawnmower`.
    pub scheme: Scheme,
    /// The rectangle it keeps under watch.
    pub region: Region,
    /// The ids of its UAVs flying now, in order.
    pub ids: Vec<usize>,
    /// The paths it flies, indices into the planner's.
    paths: Vec<usize>,
}

/// Where one UAV is along its path.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Follow {
    /// Its path, and its group.
    path: usize,
    group: usize,
    /// The arc length of its nearest point of the path, m.
    arc: f64,
    /// Its goal's magnitude as a multiple of k_a.
    gain: f64,
}

/// The plans of a scenario's planned groups, and each UAV on its path.
#[derive(Debug, Clone)]
pub struct PatternPlanner {
    plan: PlanParams,
    lookahead: f64,
    /// The goal's magnitude over k_a on the plan (before the loop's spacing).
    pull: f64,
    obstacles: Vec<Obstacle>,
    cell: f64,
    paths: Vec<ClosedPath>,
    groups: Vec<GroupPlan>,
    /// By UAV id (`None`: not in a planned group, or lost).
    follow: Vec<Option<Follow>>,
    /// Each lawnmower UAV's strip now, by id.
    strips: Vec<(usize, Region)>,
    /// How many times a plan was laid (at the start, and after each change).
    version: u64,
    /// A loop's UAVs by place, for [`space`](Self::space) (scratch, kept
    /// between steps so that a step allocates nothing).
    order: Vec<(f64, usize)>,
}

/// How much the loop's spacing error (a fraction of its slot) moves a
/// UAV's goal magnitude: a UAV a tenth of its slot behind flies with twice
/// the pull.
const SLOT_GAIN: f64 = 10.0;

impl PatternPlanner {
    /// The plans of `groups` over `obstacles` (cells of side `cell` weigh
    /// the lawnmower's strips), each UAV on its slot: the loop's UAVs
    /// evenly spaced along it, each lawnmower UAV at its strip's start.
    pub fn new(
        groups: Vec<GroupPlan>,
        obstacles: &[Obstacle],
        cell: f64,
        plan: PlanParams,
        lookahead: f64,
    ) -> Self {
        let n = groups
            .iter()
            .flat_map(|g| g.ids.iter())
            .map(|&id| id + 1)
            .max()
            .unwrap_or(0);
        let mut p = Self {
            plan,
            lookahead,
            pull: 1.0,
            obstacles: obstacles.to_vec(),
            cell,
            paths: Vec::new(),
            groups,
            follow: vec![None; n],
            strips: Vec::new(),
            version: 0,
            order: Vec::new(),
        };
        for g in 0..p.groups.len() {
            p.replan(g, |_, _| None);
        }
        p
    }

    /// Lays group `g`'s paths for its UAVs now and puts each on its own:
    /// at `place(id, path)`'s arc where it gives one, else its slot.
    fn replan(&mut self, g: usize, place: impl Fn(usize, &ClosedPath) -> Option<f64>) {
        let group = &self.groups[g];
        let n = group.ids.len();
        self.version += 1;
        let strips = match group.scheme {
            Scheme::Lawnmower => equal_strips(&group.region, &self.obstacles, self.cell, n.max(1)),
            _ => Vec::new(),
        };
        let paths: Vec<ClosedPath> = match group.scheme {
            Scheme::Lawnmower => strips
                .iter()
                .map(|strip| sweep_path(strip, &self.obstacles, &self.plan))
                .collect(),
            _ => vec![loop_path(&group.region, &self.obstacles, &self.plan)],
        };
        let ids_now = &group.ids;
        self.strips.retain(|(id, _)| !ids_now.contains(id));
        self.strips.extend(ids_now.iter().copied().zip(strips));
        let first = self.paths.len();
        let ids = group.ids.clone();
        let scheme = group.scheme;
        for (k, &id) in ids.iter().enumerate() {
            let (path, slot) = match scheme {
                Scheme::Lawnmower => (first + k, 0.0),
                _ => (first, paths[0].length() * k as f64 / n as f64),
            };
            let arc = place(id, &paths[path - first]).unwrap_or(slot);
            self.put(id, path, g, arc);
        }
        self.groups[g].paths = (first..first + paths.len()).collect();
        self.paths.extend(paths);
    }

    /// The planner with the goal's magnitude `pull` times k_a on the plan.
    pub fn pulled(self, pull: f64) -> Self {
        Self { pull, ..self }
    }

    /// Where UAV `id` starts: its slot's point and the path's heading there
    /// (`None` for a UAV not in a planned group).
    pub fn start(&self, id: usize) -> Option<(DVec2, f64)> {
        let f = self.follow.get(id).copied().flatten()?;
        let path = &self.paths[f.path];
        let (a, b) = (path.at(f.arc), path.at(f.arc + 1.0));
        let d = b - a;
        Some((a, d.y.atan2(d.x)))
    }

    /// Moves UAV `id`'s place along its path forward to the point nearest
    /// `p` within `ahead` m, a look-ahead and twice its distance from the
    /// path past where it was: a UAV pushed off its path (an obstacle, a
    /// neighbour) keeps its place moving with it, and its goal stays ahead
    /// of it. A place never moves back.
    pub fn track(&mut self, id: usize, p: DVec2, ahead: f64) {
        let Some(Some(f)) = self.follow.get_mut(id) else {
            return;
        };
        let path = &self.paths[f.path];
        let len = path.length();
        let off = path.at(f.arc).distance(p);
        let reach = ahead + self.lookahead + 2.0 * off;
        let found = path.nearest_arc(p, f.arc + 0.5 * reach, 0.5 * reach);
        let forward = (found - f.arc).rem_euclid(len);
        if forward <= reach {
            f.arc += forward;
        }
    }

    /// Sets each loop UAV's goal magnitude from its spacing: its gap to the
    /// UAV ahead against its gap to the one behind, so that the loop's UAVs
    /// spread evenly again after a loss or a join.
    pub fn space(&mut self) {
        let mut on = std::mem::take(&mut self.order);
        for g in &self.groups {
            if g.scheme != Scheme::Loop || g.ids.len() < 2 {
                continue;
            }
            let len = self.paths[g.paths[0]].length();
            on.clear();
            on.extend(
                g.ids
                    .iter()
                    .filter_map(|&id| self.follow[id].map(|f| (f.arc.rem_euclid(len), id))),
            );
            on.sort_by(|a, b| a.0.total_cmp(&b.0));
            let n = on.len();
            let slot = len / n as f64;
            for k in 0..n {
                let (arc, id) = on[k];
                let ahead = (on[(k + 1) % n].0 - arc).rem_euclid(len);
                let behind = (arc - on[(k + n - 1) % n].0).rem_euclid(len);
                let error = 0.5 * (ahead - behind) / slot;
                if let Some(f) = &mut self.follow[id] {
                    f.gain = (1.0 + SLOT_GAIN * error).clamp(0.25, 3.0);
                }
            }
        }
        self.order = on;
    }

    /// UAV `id`'s goal: its path's point a look-ahead past its place
    /// (`None` for a UAV not in a planned group).
    pub fn goal(&self, id: usize) -> Option<DVec2> {
        let f = self.follow.get(id).copied().flatten()?;
        Some(self.paths[f.path].at(f.arc + self.lookahead))
    }

    /// UAV `id`'s goal magnitude as a multiple of k_a (the pull, times the
    /// loop's spacing factor).
    pub fn gain(&self, id: usize) -> f64 {
        self.pull
            * self
                .follow
                .get(id)
                .copied()
                .flatten()
                .map_or(1.0, |f| f.gain)
    }

    /// UAV `id` is lost. A loop keeps its path (the others respace through
    /// [`space`](Self::space)); a lawnmower's strips are cut again among the
    /// UAVs left, each taking the strip at its own place in their order and
    /// joining its new path at the point nearest `at(id)`.
    pub fn lose(&mut self, id: usize, at: impl Fn(usize) -> Option<DVec2>) {
        let Some(Some(f)) = self.follow.get(id).copied() else {
            return;
        };
        self.follow[id] = None;
        self.version += 1;
        self.strips.retain(|&(i, _)| i != id);
        let g = f.group;
        self.groups[g].ids.retain(|&i| i != id);
        if self.groups[g].scheme == Scheme::Lawnmower && !self.groups[g].ids.is_empty() {
            self.rejoin(g, &at);
        }
    }

    /// UAV `id` joins group `g` at `p`: on a loop, at the point of the path
    /// nearest `p`; in a lawnmower, the strips cut again for one more.
    pub fn join(&mut self, id: usize, g: usize, p: DVec2, at: impl Fn(usize) -> Option<DVec2>) {
        let Some(group) = self.groups.get_mut(g) else {
            return;
        };
        group.ids.push(id);
        self.version += 1;
        if group.scheme == Scheme::Lawnmower {
            self.rejoin(g, &|i| if i == id { Some(p) } else { at(i) });
        } else {
            let path = group.paths[0];
            let arc = self.paths[path].nearest_arc(p, 0.0, f64::INFINITY);
            self.put(id, path, g, arc);
        }
    }

    /// UAV `id` on `path` of group `g` at `arc`, its goal at the pull.
    fn put(&mut self, id: usize, path: usize, g: usize, arc: f64) {
        if self.follow.len() <= id {
            self.follow.resize(id + 1, None);
        }
        self.follow[id] = Some(Follow {
            path,
            group: g,
            arc,
            gain: 1.0,
        });
    }

    /// Group `g`'s strips laid again for its UAVs now, each joining its new
    /// path nearest where it is.
    fn rejoin(&mut self, g: usize, at: &dyn Fn(usize) -> Option<DVec2>) {
        // The strips are laid south to north: the UAVs take them in the
        // order of where they are now.
        let mut ids = self.groups[g].ids.clone();
        ids.sort_by(|&a, &b| {
            let (ya, yb) = (at(a).map_or(0.0, |p| p.y), at(b).map_or(0.0, |p| p.y));
            ya.total_cmp(&yb)
        });
        self.groups[g].ids = ids;
        self.replan(g, |id, path| {
            at(id).map(|p| path.nearest_arc(p, 0.0, f64::INFINITY))
        });
    }

    /// Every path laid, in order (replaced ones too: a UAV's is
    /// [`path_of`](Self::path_of)).
    pub fn paths(&self) -> &[ClosedPath] {
        &self.paths
    }

    /// UAV `id`'s place along its path now, m.
    pub fn arc_of(&self, id: usize) -> Option<f64> {
        self.follow.get(id).copied().flatten().map(|f| f.arc)
    }

    /// The index of UAV `id`'s path now.
    pub fn path_of(&self, id: usize) -> Option<usize> {
        self.follow.get(id).copied().flatten().map(|f| f.path)
    }

    /// The groups' plans.
    pub fn groups(&self) -> &[GroupPlan] {
        &self.groups
    }

    /// Each lawnmower UAV's strip now: (id, strip).
    pub fn strips(&self) -> &[(usize, Region)] {
        &self.strips
    }

    /// How many times a plan has been laid: it changes when a loss or a
    /// join lays one again.
    pub fn version(&self) -> u64 {
        self.version
    }
}

impl GroupPlan {
    /// A group of `ids` flying `scheme` over `region`.
    pub fn new(scheme: Scheme, region: Region, ids: Vec<usize>) -> Self {
        Self {
            scheme,
            region,
            ids,
            paths: Vec::new(),
        }
    }
}
