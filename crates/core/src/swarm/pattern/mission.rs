//! A planned pattern as a mission that ground stations load (docs/MODEL.md
//! §4d): each UAV's path from its slot, thinned to the waypoints that keep
//! it within a tolerance, then a jump back to the first, forever. Written
//! as QGroundControl's `.plan` JSON and as the `QGC WPL 110` text that
//! Mission Planner and MAVProxy read. Text only: the caller writes files.

use super::{ClosedPath, PatternPlanner};
use crate::world::geo::LocalFrame;
use glam::DVec2;

/// MAV_CMD_NAV_WAYPOINT.
const NAV_WAYPOINT: u32 = 16;
/// MAV_CMD_DO_JUMP.
const DO_JUMP: u32 = 177;
/// MAV_FRAME_GLOBAL_RELATIVE_ALT: heights above home.
const RELATIVE_ALT: u32 = 3;
/// MAV_FRAME_GLOBAL: home's own line.
const GLOBAL: u32 = 0;

/// One UAV's mission: its waypoints in longitude and latitude (degrees)
/// at one height above home, flown again and again.
#[derive(Debug, Clone, PartialEq)]
pub struct Mission {
    /// The UAV's id.
    pub uav: usize,
    /// `(longitude, latitude)` of each waypoint, degrees, from its slot on.
    pub waypoints: Vec<(f64, f64)>,
    /// Height above home, m.
    pub altitude_m: f64,
    /// Cruise speed, m/s.
    pub speed_mps: f64,
}

/// The points of `path` from arc `from` once round (closed: the first
/// again at the end), thinned by Ramer–Douglas–Peucker to within
/// `tolerance` m of the path.
pub fn waypoints(path: &ClosedPath, from: f64, tolerance: f64) -> Vec<DVec2> {
    let len = path.length();
    let pts = path.points();
    if pts.len() < 2 || len <= 0.0 {
        return pts.to_vec();
    }
    // The vertices in order from the slot, the slot's point first and last.
    let start = path.at(from);
    let k0 = (0..pts.len())
        .min_by(|&a, &b| {
            let ahead = |k: usize| (path.arc_at(k) - from).rem_euclid(len);
            ahead(a).total_cmp(&ahead(b))
        })
        .unwrap_or(0);
    let mut ring = vec![start];
    ring.extend((0..pts.len()).map(|i| pts[(k0 + i) % pts.len()]));
    ring.push(start);
    simplify(&ring, tolerance)
}

/// Ramer–Douglas–Peucker: the points of `pts` that keep every dropped one
/// within `tol` of the chord between the kept ones around it.
fn simplify(pts: &[DVec2], tol: f64) -> Vec<DVec2> {
    if pts.len() < 3 {
        return pts.to_vec();
    }
    let mut keep = vec![false; pts.len()];
    keep[0] = true;
    keep[pts.len() - 1] = true;
    let mut stack = vec![(0, pts.len() - 1)];
    while let Some((a, b)) = stack.pop() {
        let (p, q) = (pts[a], pts[b]);
        let d = q - p;
        let far = (a + 1..b)
            .map(|k| {
                let r = pts[k] - p;
                let dist = if d.length_squared() > 0.0 {
                    (d.perp_dot(r)).abs() / d.length()
                } else {
                    r.length()
                };
                (k, dist)
            })
            .max_by(|x, y| x.1.total_cmp(&y.1));
        if let Some((k, dist)) = far
            && dist > tol
        {
            keep[k] = true;
            stack.push((a, k));
            stack.push((k, b));
        }
    }
    pts.iter()
        .zip(keep)
        .filter_map(|(&p, k)| k.then_some(p))
        .collect()
}

/// Every planned UAV's mission, its waypoints within `tolerance` m of its
/// path, at `altitude_m` and `speed_mps`, in the place's longitude and
/// latitude.
pub fn missions(
    planner: &PatternPlanner,
    frame: &LocalFrame,
    tolerance: f64,
    altitude_m: f64,
    speed_mps: f64,
) -> Vec<Mission> {
    planner
        .groups()
        .iter()
        .flat_map(|g| g.ids.iter().copied())
        .filter_map(|id| {
            let path = &planner.paths()[planner.path_of(id)?];
            let pts = waypoints(path, planner.arc_of(id)?, tolerance);
            Some(Mission {
                uav: id,
                waypoints: pts.into_iter().map(|p| frame.to_lon_lat(p)).collect(),
                altitude_m,
                speed_mps,
            })
        })
        .collect()
}

impl Mission {
    /// The mission as QGroundControl's `.plan` JSON (version 2): a
    /// fixed-wing's waypoints, then a DO_JUMP to the first repeated
    /// forever (−1); home at the first waypoint, on the ground.
    pub fn qgc_plan(&self) -> String {
        let (lon0, lat0) = self.waypoints.first().copied().unwrap_or((0.0, 0.0));
        let mut items: Vec<serde_json::Value> = self
            .waypoints
            .iter()
            .enumerate()
            .map(|(k, &(lon, lat))| {
                serde_json::json!({
                    "type": "SimpleItem",
                    "autoContinue": true,
                    "command": NAV_WAYPOINT,
                    "doJumpId": k + 1,
                    "frame": RELATIVE_ALT,
                    "params": [0, 0, 0, null, lat, lon, self.altitude_m],
                    "Altitude": self.altitude_m,
                    "AltitudeMode": 1,
                    "AMSLAltAboveTerrain": null,
                })
            })
            .collect();
        items.push(serde_json::json!({
            "type": "SimpleItem",
            "autoContinue": true,
            "command": DO_JUMP,
            "doJumpId": self.waypoints.len() + 1,
            "frame": 2,
            "params": [1, -1, 0, 0, 0, 0, 0],
        }));
        serde_json::json!({
            "fileType": "Plan",
            "groundStation": "surveil",
            "version": 1,
            "geoFence": {"circles": [], "polygons": [], "version": 2},
            "rallyPoints": {"points": [], "version": 2},
            "mission": {
                "version": 2,
                "firmwareType": 12,
                "vehicleType": 1,
                "cruiseSpeed": self.speed_mps,
                "hoverSpeed": self.speed_mps,
                "globalPlanAltitudeMode": 1,
                "plannedHomePosition": [lat0, lon0, 0],
                "items": items,
            },
        })
        .to_string()
    }

    /// The mission as `QGC WPL 110` text: line 0 home (the first waypoint,
    /// on the ground), then the waypoints (frame 3, heights above home),
    /// then the jump to waypoint 1, forever.
    pub fn qgc_wpl(&self) -> String {
        let (lon0, lat0) = self.waypoints.first().copied().unwrap_or((0.0, 0.0));
        let mut s = String::from("QGC WPL 110\n");
        let line =
            |s: &mut String, seq: usize, frame: u32, cmd: u32, p: [f64; 4], xyz: [f64; 3]| {
                s.push_str(&format!(
                    "{seq}\t{}\t{frame}\t{cmd}\t{}\t{}\t{}\t{}\t{:.9}\t{:.9}\t{:.3}\t1\n",
                    u8::from(seq == 0),
                    p[0],
                    p[1],
                    p[2],
                    p[3],
                    xyz[0],
                    xyz[1],
                    xyz[2]
                ));
            };
        line(&mut s, 0, GLOBAL, NAV_WAYPOINT, [0.0; 4], [lat0, lon0, 0.0]);
        for (k, &(lon, lat)) in self.waypoints.iter().enumerate() {
            line(
                &mut s,
                k + 1,
                RELATIVE_ALT,
                NAV_WAYPOINT,
                [0.0; 4],
                [lat, lon, self.altitude_m],
            );
        }
        let n = self.waypoints.len() + 1;
        line(
            &mut s,
            n,
            RELATIVE_ALT,
            DO_JUMP,
            [1.0, -1.0, 0.0, 0.0],
            [0.0; 3],
        );
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 100 m square sampled every metre, from (0, 0) counter-clockwise.
    fn square() -> ClosedPath {
        let mut pts = Vec::new();
        for k in 0..400 {
            let s = f64::from(k);
            pts.push(match k / 100 {
                0 => DVec2::new(s, 0.0),
                1 => DVec2::new(100.0, s - 100.0),
                2 => DVec2::new(300.0 - s, 100.0),
                _ => DVec2::new(0.0, 400.0 - s),
            });
        }
        ClosedPath::new(pts)
    }

    #[test]
    fn waypoints_keep_the_corners_from_the_slot_round_and_back() {
        // From the middle of the first side: the slot, three corners ahead,
        // the fourth, and the slot again.
        let w = waypoints(&square(), 50.0, 0.1);
        let want = [
            (50.0, 0.0),
            (100.0, 0.0),
            (100.0, 100.0),
            (0.0, 100.0),
            (0.0, 0.0),
            (50.0, 0.0),
        ];
        assert_eq!(w.len(), want.len(), "{w:?}");
        for (p, (x, y)) in w.iter().zip(want) {
            assert!(p.distance(DVec2::new(x, y)) < 1e-9, "{w:?}");
        }
    }

    #[test]
    fn the_wpl_text_is_home_the_waypoints_and_a_jump_back_forever() {
        let m = Mission {
            uav: 3,
            waypoints: vec![(7.45, 46.95), (7.46, 46.95), (7.45, 46.95)],
            altitude_m: 100.0,
            speed_mps: 17.6,
        };
        let text = m.qgc_wpl();
        let lines: Vec<Vec<&str>> = text
            .lines()
            .skip(1)
            .map(|l| l.split('\t').collect())
            .collect();
        assert_eq!(text.lines().next(), Some("QGC WPL 110"));
        assert_eq!(lines.len(), 5);
        assert!(lines.iter().all(|l| l.len() == 12));
        // Home: current, frame 0, on the ground; the waypoints at 100 m above it.
        assert_eq!(
            (lines[0][1], lines[0][2], lines[0][10]),
            ("1", "0", "0.000")
        );
        assert_eq!(
            (lines[2][2], lines[2][3], lines[2][8], lines[2][9]),
            ("3", "16", "46.950000000", "7.460000000")
        );
        assert_eq!((lines[4][3], lines[4][4], lines[4][5]), ("177", "1", "-1"));
        let plan: serde_json::Value = serde_json::from_str(&m.qgc_plan()).unwrap();
        let items = plan["mission"]["items"].as_array().unwrap();
        assert_eq!(items.len(), 4);
        assert_eq!(items[1]["params"][4], 46.95);
        assert_eq!(items[3]["command"], 177);
    }
}
