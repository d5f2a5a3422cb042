//! [`ObstacleIndex`]: the obstacles' boxes bucketed on a uniform grid (for
//! the box queries every UAV makes every step) and in a bounding-volume
//! hierarchy (parry's [`Bvh`], for the nearest obstacle), so that a UAV's
//! queries touch only the obstacles near it and thousands of obstacles cost
//! little more than a few.

use super::obstacle::Obstacle;
use glam::DVec2;
use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry2d_f64::query::PointProjection;

/// Up to this many obstacles a scan of their boxes is as quick as the tree.
const SCAN_MAX: usize = 8;

/// The obstacles' axis-aligned boxes, in buckets and a tree when there are many.
#[derive(Clone)]
pub struct ObstacleIndex {
    boxes: Vec<Aabb>,
    bvh: Option<Bvh>,
    buckets: Option<Buckets>,
}

/// A uniform grid over the boxes' bounds, about one bucket per obstacle;
/// each bucket lists, ascending, the obstacles whose box meets it.
#[derive(Clone)]
struct Buckets {
    lo: DVec2,
    inv: f64,
    nx: usize,
    ny: usize,
    /// Bucket `b`'s obstacles are `items[starts[b]..starts[b + 1]]`.
    starts: Vec<usize>,
    items: Vec<usize>,
    /// Each box's lowest bucket, column and row.
    first: Vec<(usize, usize)>,
}

impl Buckets {
    fn new(boxes: &[Aabb]) -> Self {
        let (lo, hi) = boxes.iter().fold(
            (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
            |(lo, hi), b| (lo.min(b.mins), hi.max(b.maxs)),
        );
        let size = hi - lo;
        // About one bucket per obstacle, never more than 4 per obstacle.
        let side = (size.x * size.y / boxes.len() as f64)
            .sqrt()
            .max(size.max_element() / (2 * boxes.len()) as f64)
            .max(1e-9);
        let count = |len: f64| ((len / side).ceil() as usize).clamp(1, 2 * boxes.len());
        let mut b = Self {
            lo,
            inv: 1.0 / side,
            nx: count(size.x),
            ny: count(size.y),
            starts: Vec::new(),
            items: Vec::new(),
            first: Vec::with_capacity(boxes.len()),
        };
        let mut lists = vec![Vec::new(); b.nx * b.ny];
        for (k, a) in boxes.iter().enumerate() {
            let (c0, c1) = (b.cell(a.mins), b.cell(a.maxs));
            b.first.push(c0);
            for j in c0.1..=c1.1 {
                for i in c0.0..=c1.0 {
                    lists[j * b.nx + i].push(k);
                }
            }
        }
        b.starts.push(0);
        for list in lists {
            b.items.extend(list);
            b.starts.push(b.items.len());
        }
        b
    }

    /// The bucket of `p`, clamped to the grid (infinite coordinates too).
    #[inline]
    fn cell(&self, p: DVec2) -> (usize, usize) {
        let at = (p - self.lo) * self.inv;
        (
            at.x.clamp(0.0, (self.nx - 1) as f64) as usize,
            at.y.clamp(0.0, (self.ny - 1) as f64) as usize,
        )
    }

    /// Every box meeting `query`, once each: a box is taken in the first
    /// bucket of the query's range that it meets.
    fn query(&self, boxes: &[Aabb], query: &Aabb, out: &mut Vec<usize>) {
        let (c0, c1) = (self.cell(query.mins), self.cell(query.maxs));
        if c0 == c1 {
            // One bucket (the usual query): each box is listed in it once.
            let b = c0.1 * self.nx + c0.0;
            let listed = &self.items[self.starts[b]..self.starts[b + 1]];
            out.extend(listed.iter().filter(|&&k| meets(&boxes[k], query)));
            return;
        }
        for j in c0.1..=c1.1 {
            for i in c0.0..=c1.0 {
                let b = j * self.nx + i;
                for &k in &self.items[self.starts[b]..self.starts[b + 1]] {
                    let (fi, fj) = self.first[k];
                    if (fi.max(c0.0), fj.max(c0.1)) == (i, j) && meets(&boxes[k], query) {
                        out.push(k);
                    }
                }
            }
        }
    }
}

/// Whether two boxes meet (touching counts).
#[inline]
fn meets(a: &Aabb, b: &Aabb) -> bool {
    a.mins.cmple(b.maxs).all() && b.mins.cmple(a.maxs).all()
}

impl std::fmt::Debug for ObstacleIndex {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ObstacleIndex")
            .field("obstacles", &self.boxes.len())
            .field("tree", &self.bvh.is_some())
            .finish()
    }
}

impl ObstacleIndex {
    /// Indexes `obstacles` by their boxes.
    pub fn new(obstacles: &[Obstacle]) -> Self {
        let boxes: Vec<Aabb> = obstacles
            .iter()
            .map(|o| {
                let (lo, hi) = o.vertices.iter().fold(
                    (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY)),
                    |(lo, hi), &v| (lo.min(v), hi.max(v)),
                );
                Aabb::new(lo, hi)
            })
            .collect();
        let many = boxes.len() > SCAN_MAX;
        let bvh = many.then(|| Bvh::from_leaves(BvhBuildStrategy::Binned, &boxes));
        let buckets = many.then(|| Buckets::new(&boxes));
        Self {
            boxes,
            bvh,
            buckets,
        }
    }

    /// Writes into `out`, ascending, every obstacle whose box comes within the
    /// square of half side `r` about `p` (so every obstacle within `r` of `p`,
    /// and a few more).
    pub fn near(&self, p: DVec2, r: f64, out: &mut Vec<usize>) {
        out.clear();
        let query = Aabb::new(p - DVec2::splat(r), p + DVec2::splat(r));
        match &self.buckets {
            Some(buckets) => {
                buckets.query(&self.boxes, &query, out);
                if out.len() > 1 {
                    out.sort_unstable();
                }
            }
            None => out.extend(
                self.boxes
                    .iter()
                    .enumerate()
                    .filter(|(_, b)| meets(b, &query))
                    .map(|(k, _)| k),
            ),
        }
    }

    /// Signed clearance of `p` from the nearest obstacle that is there
    /// (`active[k]`, all when `active` is empty): the smallest
    /// [`Obstacle::signed_distance`] (∞ with none), found through the tree.
    pub fn clearance(&self, obstacles: &[Obstacle], active: &[bool], p: DVec2) -> f64 {
        let on = |k: usize| active.get(k).copied().unwrap_or(true);
        let mut inside = f64::INFINITY;
        let mut cand = Vec::new();
        self.near(p, 0.0, &mut cand);
        for &k in &cand {
            if on(k) && obstacles[k].contains(p) {
                inside = inside.min(obstacles[k].signed_distance(p));
            }
        }
        if inside <= 0.0 {
            return inside;
        }
        match &self.bvh {
            Some(bvh) => bvh
                .project_point(p, f64::INFINITY, |k, _| {
                    on(k as usize).then(|| {
                        PointProjection::new(false, obstacles[k as usize].nearest_boundary_point(p))
                    })
                })
                .map_or(f64::INFINITY, |(_, (d, _))| d),
            None => obstacles
                .iter()
                .enumerate()
                .filter(|(k, _)| on(*k))
                .map(|(_, o)| o.signed_distance(p))
                .fold(f64::INFINITY, f64::min),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn obstacles(rng: &mut ChaCha8Rng, m: usize) -> Vec<Obstacle> {
        (0..m)
            .map(|k| {
                let c = DVec2::new(rng.random_range(0.0..5000.0), rng.random_range(0.0..5000.0));
                let r = rng.random_range(20.0..200.0);
                let sides = rng.random_range(3..8);
                let v: Vec<[f64; 2]> = (0..sides)
                    .map(|i| {
                        let a = std::f64::consts::TAU * i as f64 / sides as f64;
                        [c.x + r * a.cos(), c.y + r * a.sin()]
                    })
                    .collect();
                Obstacle::new(format!("o{k}"), &v).unwrap()
            })
            .collect()
    }

    #[test]
    fn tree_queries_equal_a_scan_of_every_obstacle() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        for m in [0, 3, 9, 200, 2000] {
            let obs = obstacles(&mut rng, m);
            let index = ObstacleIndex::new(&obs);
            let mut got = Vec::new();
            for _ in 0..300 {
                let p = DVec2::new(
                    rng.random_range(-500.0..5500.0),
                    rng.random_range(-500.0..5500.0),
                );
                let r = if rng.random_bool(0.05) {
                    f64::INFINITY
                } else {
                    rng.random_range(0.0..400.0)
                };
                index.near(p, r, &mut got);
                // Exactly the boxes a scan of them all finds, once each.
                let q = Aabb::new(p - DVec2::splat(r), p + DVec2::splat(r));
                let scan: Vec<usize> = (0..m).filter(|&k| meets(&index.boxes[k], &q)).collect();
                assert_eq!(got, scan, "m {m} at {p} r {r}");
                for (k, o) in obs.iter().enumerate() {
                    // Everything within r is a candidate.
                    if o.signed_distance(p) <= r {
                        assert!(got.contains(&k), "m {m}: obstacle {k} missing at {p} r {r}");
                    }
                }
                assert!(got.windows(2).all(|w| w[0] < w[1]));
                let exact = obs
                    .iter()
                    .map(|o| o.signed_distance(p))
                    .fold(f64::INFINITY, f64::min);
                let c = index.clearance(&obs, &[], p);
                assert!(
                    (c - exact).abs() <= 1e-9 || c == exact,
                    "m {m}: {c} vs {exact}"
                );
            }
        }
    }
}
