//! A 3D run's part of the simulation (docs/MODEL.md §9b): every UAV's
//! height, the vertical field's targets at the step's start, the climb after
//! the horizontal RK4 step, the 3D safety record, and the cameras' coverage.
//! A 2D scenario has none of it, and its runs are the 2D model's, bit for bit.

use super::Simulation;
use crate::air::{Air, FootprintScratch, View};
use crate::metrics::AirMonitor;
use crate::swarm::UavState;

/// What a 3D run keeps beside the 2D model, slot by slot.
#[derive(Debug, Clone)]
pub(super) struct AirState {
    /// Each UAV's height, m above the datum.
    pub(super) alts: Vec<f64>,
    /// Each UAV's (target, floor) at the step's start.
    pub(super) targets: Vec<(f64, f64)>,
    /// The 3D safety record.
    pub(super) monitor: AirMonitor,
    /// Each camera's footprint radius at the last stamp, m.
    pub(super) footprints: Vec<f64>,
    /// Which obstacles the 2D clearance record watches: the standing ones
    /// without a height (the 3D record watches the others).
    pub(super) walls: Vec<bool>,
    spare: Vec<Vec<crate::air::Run>>,
    scratch: FootprintScratch,
}

impl AirState {
    /// The state of UAVs starting at `starts`, each at its start height.
    pub(super) fn new(air: &Air, starts: &[UavState]) -> Self {
        let n = starts.len();
        Self {
            alts: starts.iter().map(|s| air.start_height(s.pos())).collect(),
            targets: vec![(0.0, 0.0); n],
            monitor: AirMonitor::new(n),
            footprints: vec![0.0; n],
            walls: Vec::new(),
            spare: Vec::new(),
            scratch: FootprintScratch::default(),
        }
    }

    /// Forgets slot `slot` (a UAV lost).
    pub(super) fn remove_slot(&mut self, slot: usize) {
        self.alts.remove(slot);
        self.targets.remove(slot);
        self.footprints.remove(slot);
        self.monitor.remove_slot(slot);
    }

    /// A UAV joins as the last slot, at its start height.
    pub(super) fn add_slot(&mut self, air: &Air, start: &UavState) {
        self.alts.push(air.start_height(start.pos()));
        self.targets.push((0.0, 0.0));
        self.footprints.push(0.0);
        self.monitor.add_slot();
    }
}

impl Simulation {
    /// Each flying UAV's height, m above the datum, slot by slot (empty in 2D).
    pub fn alts(&self) -> &[f64] {
        self.air.as_ref().map_or(&[], |a| &a.alts)
    }

    /// Each camera's footprint radius at the last step, m (empty in 2D or
    /// with no `[camera]`).
    pub fn footprints(&self) -> &[f64] {
        match (&self.air, self.sc.air.as_ref().and_then(|a| a.camera)) {
            (Some(a), Some(_)) => &a.footprints,
            _ => &[],
        }
    }

    /// The vertical field's targets of every UAV from the states now.
    pub(super) fn air_targets(&mut self) {
        let (Some(air), Some(st)) = (&self.sc.air, &mut self.air) else {
            return;
        };
        st.targets.clear();
        st.targets
            .extend(self.model.states.iter().map(|s| air.targets(s.pos())));
        // The 2D clearance record watches the standing obstacles of any height.
        st.walls.clear();
        st.walls.extend(
            air.volumes
                .iter()
                .zip(&self.model.active)
                .map(|(v, &on)| on && !v.top.is_finite()),
        );
    }

    /// The climb of the step just flown, from the heights at its start.
    pub(super) fn climb(&mut self) {
        let (Some(air), Some(st)) = (&self.sc.air, &mut self.air) else {
            return;
        };
        let h = self.sc.dt;
        for (z, &(target, floor)) in st.alts.iter_mut().zip(&st.targets) {
            *z = air.climb(*z, target, floor, h);
        }
    }

    /// The 3D safety record after a step: ground contacts and entries into
    /// obstacles with a height, into the step's events.
    pub(super) fn observe_air(&mut self) {
        let (Some(air), Some(st)) = (&self.sc.air, &mut self.air) else {
            return;
        };
        st.monitor.observe(
            air,
            &self.sc.world.obstacles,
            &self.index,
            &self.model.active,
            &self.work.positions,
            &st.alts,
            &mut self.log.found,
        );
    }

    /// The swarm's least 3D clearance from the obstacles with a height now
    /// (∞ in 2D, or with none within reach).
    pub(super) fn volume_clearance_now(&self) -> f64 {
        let (Some(air), Some(st)) = (&self.sc.air, &self.air) else {
            return f64::INFINITY;
        };
        let mut near = Vec::new();
        self.model
            .states
            .iter()
            .zip(&st.alts)
            .map(|(s, &z)| {
                crate::metrics::heights::volume_clearance(
                    air,
                    &self.sc.world.obstacles,
                    &self.index,
                    &self.model.active,
                    s.pos(),
                    z,
                    &mut near,
                    |_, _, _| {},
                )
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Stamps what every camera sees into the grid (3D with a `[camera]`);
    /// false when the 2D disks are to be stamped instead.
    pub(super) fn stamp_cameras(&mut self) -> bool {
        let (Some(air), Some(st)) = (&self.sc.air, &mut self.air) else {
            return false;
        };
        if air.camera.is_none() {
            return false;
        }
        let Some(grid) = &mut self.stats.coverage else {
            return true;
        };
        let view = View {
            air,
            index: &self.index,
            cell: grid.cell(),
            nx: grid.nx(),
            ny: grid.ny(),
        };
        let mut sets = std::mem::take(&mut st.spare);
        let n = self.work.positions.len();
        sets.resize_with(n, Vec::new);
        sets.truncate(n);
        for (k, set) in sets.iter_mut().enumerate() {
            set.clear();
            let look = view.look(self.work.positions[k], st.alts[k], &mut st.scratch, set);
            st.footprints[k] = look.radius;
            st.monitor.observe_look(look.cells, look.hidden);
        }
        let step = u32::try_from(self.model.step).unwrap_or(u32::MAX - 1);
        st.spare = grid.stamp_runs(step, sets);
        true
    }
}
