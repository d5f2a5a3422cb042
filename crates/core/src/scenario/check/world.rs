//! The `[roi]` section and the `[[obstacles]]`.

use super::rules::Check;
use crate::scenario::file::ScenarioFile;
use crate::scenario::{MAX_CELLS, MAX_OBSTACLES, MAX_VERTICES, ScenarioError};
use crate::world::{Obstacle, Roi, Side};

/// The checked `[roi]`.
pub(super) struct RoiPart {
    pub(super) roi: Roi,
    pub(super) entry: Side,
    pub(super) cell: f64,
}

pub(super) fn roi(check: &Check, file: &ScenarioFile) -> Result<RoiPart, ScenarioError> {
    let r = &file.roi;
    let width = check.positive("roi.width_m", r.width_m)?;
    let height = check.positive("roi.height_m", r.height_m)?;
    let entry = r.entry_side;
    let cell = check.positive("roi.cell_m", r.cell_m)?;
    let cells = (width / cell).ceil() * (height / cell).ceil();
    if cells > MAX_CELLS as f64 {
        return Err(check.err(
            "roi.cell_m",
            format!(
                "the coverage grid would have {cells:.0} cells, more than the limit of {MAX_CELLS} \
                 (4 bytes each): use larger cells or a smaller ROI"
            ),
        ));
    }
    Ok(RoiPart {
        roi: Roi { width, height },
        entry,
        cell,
    })
}

pub(super) fn obstacles(
    check: &Check,
    file: &ScenarioFile,
) -> Result<Vec<Obstacle>, ScenarioError> {
    if file.obstacles.len() > MAX_OBSTACLES {
        return Err(check.err(
            "obstacles",
            format!(
                "{} obstacles, more than the limit of {MAX_OBSTACLES}",
                file.obstacles.len()
            ),
        ));
    }
    let mut out = Vec::with_capacity(file.obstacles.len());
    for (i, o) in file.obstacles.iter().enumerate() {
        let name = if o.name.is_empty() {
            format!("obstacle-{i}")
        } else {
            o.name.clone()
        };
        let key = format!("obstacles[{i}].vertices");
        if o.vertices.len() > MAX_VERTICES {
            return Err(check.err(
                &key,
                format!(
                    "`{name}` has {} vertices, more than the limit of {MAX_VERTICES}",
                    o.vertices.len()
                ),
            ));
        }
        let obstacle = Obstacle::new(name.clone(), &o.vertices)
            .map_err(|e| check.err(&key, format!("`{name}`: {e}")))?;
        out.push(obstacle);
    }
    Ok(out)
}
