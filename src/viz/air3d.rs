//! The 3D view of a scenario that flies at altitude (docs/MODEL.md §9b),
//! under `<root>world3d` (z up, metres): the ground as a mesh, hill-shaded
//! and coloured by the age map at the heatmap's cadence; the buildings and
//! walls extruded; the UAVs at their heights with trails; each camera's
//! footprint on the ground and its cone's edges; the force arrows at the
//! UAVs' heights.

use super::base::VizError;
use super::colors::{self, Rgba};
use super::layout::Paths;
use super::trails::Trails;
use glam::{DVec2, Vec3};
use rerun::RecordingStream;
use surveil_core::air::{Air, WALL_TOP_M};
use surveil_core::scenario::Scenario;
use surveil_core::sim::{Frame, GridSnapshot};

/// Most vertices of the ground mesh along a side.
const MESH_SIDE: usize = 100;
/// Points of a footprint's outline.
const RING: usize = 24;
/// How far above the ground a footprint is drawn, m.
const LIFT: f32 = 1.0;

/// The ground mesh and what the 3D view keeps between frames.
pub(super) struct Air3d {
    nx: usize,
    ny: usize,
    step: f64,
    /// Each vertex's plan position and height.
    vertices: Vec<[f32; 3]>,
    /// Each vertex's hill-shade, 0.35 (away from the light) to 1.
    shade: Vec<f32>,
    trails: Trails<[f32; 3]>,
    /// The footprint drawn without a camera: the 2D disk of Rc.
    rc: f64,
    max_alt: f32,
    air: Air,
}

/// The hill-shade of a surface with normal `n`, lit from the north-west at 45°.
fn hillshade(n: Vec3) -> f32 {
    let light = Vec3::new(-1.0, 1.0, 1.4).normalize();
    0.35 + 0.65 * n.dot(light).max(0.0)
}

impl Air3d {
    /// The view of `air` over `sc`'s ROI, trails `window` s long for `tracked` UAVs.
    pub(super) fn new(sc: &Scenario, air: &Air, tracked: usize, window: f64) -> Self {
        let roi = sc.world().roi;
        let step = (roi.width.max(roi.height) / (MESH_SIDE - 1) as f64)
            .max(sc.world().cell)
            .min(air.terrain.spacing().max(sc.world().cell));
        let nx = (roi.width / step).ceil() as usize + 1;
        let ny = (roi.height / step).ceil() as usize + 1;
        let at = |i: usize, j: usize| {
            DVec2::new(
                (i as f64 * step).min(roi.width),
                (j as f64 * step).min(roi.height),
            )
        };
        let h = |i: usize, j: usize| air.terrain.height_at(at(i, j));
        let mut vertices = Vec::with_capacity(nx * ny);
        let mut shade = Vec::with_capacity(nx * ny);
        for j in 0..ny {
            for i in 0..nx {
                let p = at(i, j);
                vertices.push([p.x as f32, p.y as f32, h(i, j) as f32]);
                let dx = (h((i + 1).min(nx - 1), j) - h(i.saturating_sub(1), j)) / (2.0 * step);
                let dy = (h(i, (j + 1).min(ny - 1)) - h(i, j.saturating_sub(1))) / (2.0 * step);
                shade.push(hillshade(
                    Vec3::new(-dx as f32, -dy as f32, 1.0).normalize(),
                ));
            }
        }
        Self {
            nx,
            ny,
            step,
            vertices,
            shade,
            trails: Trails::new(tracked, window),
            rc: sc.sensing().rc_m,
            max_alt: air.altitude.max_alt as f32,
            air: air.clone(),
        }
    }

    /// The hill-shade of every mesh vertex, in plan over the ROI: for the
    /// 2D view's relief, sampled at `(x, y)`.
    pub(super) fn shade_at(&self, x: f64, y: f64) -> f32 {
        let i = ((x / self.step).round() as usize).min(self.nx - 1);
        let j = ((y / self.step).round() as usize).min(self.ny - 1);
        self.shade[j * self.nx + i]
    }

    /// Logs what does not change: the axes, the ground's shape, the
    /// buildings and walls.
    pub(super) fn log_static(
        &self,
        rec: &RecordingStream,
        p: &Paths,
        sc: &Scenario,
    ) -> Result<(), VizError> {
        let air = &self.air;
        rec.log_static(p.at("world3d"), &rerun::ViewCoordinates::RIGHT_HAND_Z_UP())?;
        let mut triangles = Vec::with_capacity(2 * (self.nx - 1) * (self.ny - 1));
        for j in 0..self.ny - 1 {
            for i in 0..self.nx - 1 {
                let k = (j * self.nx + i) as u32;
                let (e, n) = (k + 1, k + self.nx as u32);
                triangles.push([k, e, n + 1]);
                triangles.push([k, n + 1, n]);
            }
        }
        rec.log_static(
            p.at("world3d/terrain"),
            &rerun::Mesh3D::new(self.vertices.iter().copied()).with_triangle_indices(triangles),
        )?;
        let (mut pos, mut tri, mut col) = (Vec::new(), Vec::new(), Vec::new());
        let solid = sc.world().obstacles.len() - air.walls;
        for (k, o) in sc.world().obstacles.iter().enumerate().take(solid) {
            let Some(prism) = air.prism(k) else { continue };
            let wall = prism.top() >= WALL_TOP_M;
            let top = if wall {
                self.max_alt + 40.0
            } else {
                prism.top() as f32
            };
            let ground = o
                .vertices
                .iter()
                .map(|&v| air.terrain.height_at(v))
                .fold(f64::INFINITY, f64::min) as f32
                - 1.0;
            let colour: Rgba = if wall {
                colors::OBSTACLE
            } else {
                [150, 150, 160, 255]
            };
            extrude(
                &o.vertices,
                ground,
                top,
                colour,
                &mut pos,
                &mut tri,
                &mut col,
            );
            // The roof, from the outline's convex pieces.
            for piece in &o.pieces {
                let base = pos.len() as u32;
                let pts = piece.points();
                pos.extend(pts.iter().map(|v| [v.x as f32, v.y as f32, top]));
                col.extend(std::iter::repeat_n(shaded(colour, 1.0), pts.len()));
                tri.extend((1..pts.len() as u32 - 1).map(|m| [base, base + m, base + m + 1]));
            }
        }
        if !pos.is_empty() {
            rec.log_static(
                p.at("world3d/buildings"),
                &rerun::Mesh3D::new(pos)
                    .with_triangle_indices(tri)
                    .with_vertex_colors(col),
            )?;
        }
        Ok(())
    }

    /// Colours the ground by the age map (`None`: hill-shade alone).
    pub(super) fn log_ground(
        &self,
        rec: &RecordingStream,
        p: &Paths,
        g: Option<&GridSnapshot>,
        age_full: f32,
    ) -> Result<(), VizError> {
        let colours = self.vertices.iter().zip(&self.shade).map(|(v, &s)| {
            let base = match g {
                Some(g) => {
                    let i = ((v[0] as f64 / g.cell) as usize).min(g.nx - 1);
                    let j = ((v[1] as f64 / g.cell) as usize).min(g.ny - 1);
                    let a = g.ages[j * g.nx + i];
                    if a.is_nan() {
                        [120, 120, 120, 255]
                    } else {
                        colors::age(a, age_full)
                    }
                }
                None => [170, 185, 150, 255],
            };
            shaded(base, s)
        });
        rec.log(
            p.at("world3d/terrain"),
            &rerun::Mesh3D::update_fields().with_vertex_colors(colours),
        )?;
        Ok(())
    }

    /// Logs one frame's UAVs, trails, footprints and arrows.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn log_frame(
        &mut self,
        rec: &RecordingStream,
        p: &Paths,
        f: &Frame,
        uav_colors: &[Rgba],
        tracked: &[usize],
        large: bool,
        arrows: Option<f32>,
    ) -> Result<(), VizError> {
        let air = &self.air;
        let pos: Vec<[f32; 3]> = f
            .states
            .iter()
            .zip(&f.alts)
            .map(|(s, &z)| [s.x as f32, s.y as f32, z as f32])
            .collect();
        let mut points = rerun::Points3D::new(pos.iter().copied())
            .with_colors(uav_colors.iter().copied())
            .with_radii([rerun::Radius::new_ui_points(if large { 2.0 } else { 5.0 })]);
        if !large {
            points = points.with_labels(f.ids.iter().map(|id| format!("UAV {id}")));
        }
        rec.log(p.at("world3d/uavs"), &points)?;
        self.trails.push(
            f.t,
            f.ids
                .iter()
                .zip(&pos)
                .filter_map(|(id, q)| tracked.binary_search(id).ok().map(|k| (k, *q))),
        );
        let (which, strips): (Vec<usize>, Vec<_>) = self.trails.recent().unzip();
        rec.log(
            p.at("world3d/paths"),
            &rerun::LineStrips3D::new(strips)
                .with_colors(which.iter().map(|&k| colors::uav(tracked[k])))
                .with_radii([rerun::Radius::new_ui_points(1.0)]),
        )?;
        if large {
            return Ok(());
        }
        let (mut rings, mut edges) = (Vec::new(), Vec::new());
        for (k, s) in f.states.iter().enumerate() {
            let r = f.footprints.get(k).copied().unwrap_or(self.rc);
            if r <= 0.0 {
                continue;
            }
            let ring: Vec<[f32; 3]> = (0..=RING)
                .map(|m| {
                    let a = std::f64::consts::TAU * m as f64 / RING as f64;
                    let q = s.pos() + r * DVec2::new(a.cos(), a.sin());
                    [
                        q.x as f32,
                        q.y as f32,
                        air.terrain.height_at(q) as f32 + LIFT,
                    ]
                })
                .collect();
            for m in [0, RING / 4, RING / 2, 3 * RING / 4] {
                edges.push(vec![pos[k], ring[m]]);
            }
            rings.push(ring);
        }
        let faded: Vec<Rgba> = uav_colors.iter().map(|c| [c[0], c[1], c[2], 200]).collect();
        rec.log(
            p.at("world3d/footprints"),
            &rerun::LineStrips3D::new(rings)
                .with_colors(faded.iter().copied())
                .with_radii([rerun::Radius::new_ui_points(1.0)]),
        )?;
        let cone_colors = uav_colors
            .iter()
            .flat_map(|&c| std::iter::repeat_n([c[0], c[1], c[2], 120], 4));
        rec.log(
            p.at("world3d/cones"),
            &rerun::LineStrips3D::new(edges)
                .with_colors(cone_colors)
                .with_radii([rerun::Radius::new_ui_points(0.5)]),
        )?;
        if let Some(scale) = arrows {
            let vectors = super::forces::arrows(&f.forces, scale);
            for ((path, color, _), vs) in super::forces::KINDS.iter().zip(vectors) {
                rec.log(
                    p.at(&path.replacen("world/", "world3d/", 1)),
                    &rerun::Arrows3D::from_vectors(vs.iter().map(|v| [v[0], v[1], 0.0]))
                        .with_origins(pos.iter().copied())
                        .with_colors([*color])
                        .with_radii([rerun::Radius::new_ui_points(1.0)]),
                )?;
            }
        }
        Ok(())
    }

    /// The whole paths, at the end.
    pub(super) fn log_full(
        &self,
        rec: &RecordingStream,
        p: &Paths,
        tracked: &[usize],
    ) -> Result<(), VizError> {
        rec.log(
            p.at("world3d/paths/full"),
            &rerun::LineStrips3D::new(self.trails.full().iter().cloned())
                .with_colors(tracked.iter().map(|&i| {
                    let c = colors::uav(i);
                    [c[0], c[1], c[2], 90]
                }))
                .with_radii([rerun::Radius::new_ui_points(0.75)]),
        )?;
        Ok(())
    }
}

/// `c` darkened by `s` (0 to 1).
fn shaded(c: Rgba, s: f32) -> Rgba {
    let f = |v: u8| (f32::from(v) * s).round().clamp(0.0, 255.0) as u8;
    [f(c[0]), f(c[1]), f(c[2]), 255]
}

/// The side walls of the prism over `outline` from `floor` to `top`, each
/// face shaded by its facing.
fn extrude(
    outline: &[DVec2],
    floor: f32,
    top: f32,
    colour: Rgba,
    pos: &mut Vec<[f32; 3]>,
    tri: &mut Vec<[u32; 3]>,
    col: &mut Vec<Rgba>,
) {
    let n = outline.len();
    for k in 0..n {
        let (a, b) = (outline[k], outline[(k + 1) % n]);
        let base = pos.len() as u32;
        let (ax, ay, bx, by) = (a.x as f32, a.y as f32, b.x as f32, b.y as f32);
        pos.extend([
            [ax, ay, floor],
            [bx, by, floor],
            [bx, by, top],
            [ax, ay, top],
        ]);
        let d = (b - a).normalize_or_zero();
        let normal = Vec3::new(d.y as f32, -d.x as f32, 0.0);
        let s = 0.55 + 0.45 * hillshade(normal).max(hillshade(-normal));
        col.extend(std::iter::repeat_n(shaded(colour, s), 4));
        tri.push([base, base + 1, base + 2]);
        tri.push([base, base + 2, base + 3]);
    }
}
