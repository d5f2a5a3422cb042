//! A fleet with endurance (docs/MODEL.md §9d) as the viewer draws it: the
//! bases with what is on the ground at each, every flying UAV's share of its
//! store and its phase in its label, and the plots of the UAVs on station
//! and of each UAV's energy. The paths home and back are the trails.

use super::base::{VizError, to_point};
use super::layout::Paths;
use rerun::RecordingStream;
use surveil_core::scenario::Scenario;
use surveil_core::sim::Frame;

/// What a scenario with `[energy]` adds to [`super::layout::ENTITIES`]: the
/// bases (Points2D, labelled with what is on the ground), the UAVs on
/// station and the number wanted (Scalars), and each UAV's share of its
/// store left, under `metrics/fleet/energy/UAV K` (Scalars).
pub const ENTITIES_FLEET: &[(&str, &str)] = &[
    ("world/bases", "Points2D"),
    ("metrics/fleet/on_station", "Scalars"),
    ("metrics/fleet/on_station_target", "Scalars"),
    ("metrics/fleet/energy", "Scalars"),
];

/// The bases' colour.
pub const BASE: [u8; 4] = [120, 200, 255, 255];

/// A fleet as drawn: its bases (name, position), and what was drawn last.
#[derive(Debug, Clone, Default)]
pub struct FleetDraw {
    bases: Vec<(String, [f32; 2])>,
    /// What was on the ground at each base when last drawn.
    grounded: Option<Vec<(usize, usize)>>,
    /// The UAVs whose energy series is named.
    named: std::collections::BTreeSet<usize>,
}

impl FleetDraw {
    /// The fleet of `sc`, or none without `[energy]`.
    pub fn new(sc: &Scenario) -> Option<Self> {
        let e = sc.endurance()?;
        let bases = e
            .bases
            .iter()
            .enumerate()
            .map(|(k, b)| {
                let name = if b.name.is_empty() {
                    format!("base-{k}")
                } else {
                    b.name.clone()
                };
                (name, to_point(b.at()))
            })
            .collect();
        Some(Self {
            bases,
            ..Self::default()
        })
    }

    /// The series' names and colours, once.
    pub fn log_static(&self, rec: &RecordingStream, p: &Paths) -> Result<(), VizError> {
        rec.log_static(
            p.at("metrics/fleet/on_station"),
            &rerun::SeriesLines::new().with_names(["UAVs on station"]),
        )?;
        rec.log_static(
            p.at("metrics/fleet/on_station_target"),
            &rerun::SeriesLines::new()
                .with_names(["wanted"])
                .with_colors([super::colors::BOUND])
                .with_widths([1.0]),
        )?;
        Ok(())
    }

    /// The bases (again when what is on the ground changes), the counts on
    /// station and each flying UAV's energy.
    pub fn log(&mut self, rec: &RecordingStream, p: &Paths, f: &Frame) -> Result<(), VizError> {
        let Some(fleet) = &f.fleet else {
            return Ok(());
        };
        if self.grounded.as_ref() != Some(&fleet.grounded) {
            self.grounded = Some(fleet.grounded.clone());
            let labels = self
                .bases
                .iter()
                .zip(&fleet.grounded)
                .map(|((name, _), g)| format!("{name}: {} turning around, {} ready", g.0, g.1));
            rec.log(
                p.at("world/bases"),
                &rerun::Points2D::new(self.bases.iter().map(|b| b.1))
                    .with_colors([BASE])
                    .with_radii([rerun::Radius::new_ui_points(8.0)])
                    .with_labels(labels)
                    .with_draw_order(45.0),
            )?;
        }
        let (on, wanted) = fleet.on_station;
        rec.log(
            p.at("metrics/fleet/on_station"),
            &rerun::Scalars::single(on as f64),
        )?;
        rec.log(
            p.at("metrics/fleet/on_station_target"),
            &rerun::Scalars::single(wanted as f64),
        )?;
        for (&id, &e) in f.ids.iter().zip(&fleet.energy) {
            let path = p.at(&format!("metrics/fleet/energy/UAV {id}"));
            if self.named.insert(id) {
                rec.log_static(
                    path.clone(),
                    &rerun::SeriesLines::new()
                        .with_names([format!("UAV {id}")])
                        .with_colors([super::colors::uav(id)]),
                )?;
            }
            rec.log(path, &rerun::Scalars::single(e))?;
        }
        Ok(())
    }
}

/// Each flying UAV's label: its id, and with a fleet, its store left and phase.
pub fn uav_labels(f: &Frame) -> Vec<String> {
    match &f.fleet {
        Some(fleet) => f
            .ids
            .iter()
            .zip(&fleet.energy)
            .zip(&fleet.phase)
            .map(|((id, e), phase)| format!("UAV {id} · {:.0} % · {phase}", e * 100.0))
            .collect(),
        None => f.ids.iter().map(|id| format!("UAV {id}")).collect(),
    }
}
