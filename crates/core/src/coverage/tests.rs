//! Tests of the coverage grid, against a full-scan reference.

use super::*;
use crate::world::{Obstacle, Roi, Side};

fn world(obstacles: Vec<Obstacle>) -> World {
    World {
        roi: Roi {
            width: 1000.0,
            height: 1000.0,
        },
        entry: Side::West,
        cell: 10.0,
        obstacles,
    }
}

#[test]
fn one_disk_stamps_pi_rc_squared() {
    for rc in [70.0, 100.0] {
        let mut g = CoverageGrid::new(&world(vec![]));
        g.stamp(1, &[DVec2::new(503.0, 497.0)], rc);
        let area = g.sensed_area();
        let exact = std::f64::consts::PI * rc * rc;
        assert!(
            (area - exact).abs() / exact < 0.02,
            "Rc {rc}: {area} vs {exact}"
        );
        assert_eq!(g.coverage(), g.seen_now() as f64 / 10_000.0);
    }
}

#[test]
fn disk_outside_the_roi_counts_only_its_inside_part() {
    let mut g = CoverageGrid::new(&world(vec![]));
    g.stamp(1, &[DVec2::new(0.0, 500.0)], 70.0);
    let half = std::f64::consts::PI * 70.0 * 70.0 / 2.0;
    assert!((g.sensed_area() - half).abs() / half < 0.04);
    g.stamp(2, &[DVec2::new(-500.0, -500.0)], 70.0);
    assert_eq!(g.seen_now(), 0);
}

#[test]
fn blocked_cells_never_count() {
    let sq = Obstacle::new(
        "sq",
        &[
            [400.0, 400.0],
            [600.0, 400.0],
            [600.0, 600.0],
            [400.0, 600.0],
        ],
    )
    .unwrap();
    let mut g = CoverageGrid::new(&world(vec![sq]));
    assert_eq!(g.surveyable(), 10_000 - 400);
    // A disk wholly inside the obstacle sees nothing.
    g.stamp(1, &[DVec2::new(500.0, 500.0)], 70.0);
    assert_eq!(g.seen_now(), 0);
    assert_eq!(g.coverage(), 0.0);
    // Covering everything gives exactly 100 %.
    let all: Vec<DVec2> = (0..10)
        .flat_map(|i| {
            (0..10).map(move |j| DVec2::new(50.0 + 100.0 * i as f64, 50.0 + 100.0 * j as f64))
        })
        .collect();
    g.stamp(2, &all, 75.0);
    assert_eq!(g.coverage(), 1.0);
    assert_eq!(g.seen_now(), 9600);
}

/// The model's definition, cell by cell: a full scan of every disk each step.
struct Reference {
    last_seen: Vec<u32>,
    seen_prev: Vec<bool>,
    gaps: Vec<u32>,
}

impl Reference {
    fn stamp(&mut self, g: &CoverageGrid, step: u32, positions: &[DVec2], rc: f64) -> usize {
        let mut seen = vec![false; self.last_seen.len()];
        for j in 0..g.ny() {
            for i in 0..g.nx() {
                let c = DVec2::new((i as f64 + 0.5) * g.cell(), (j as f64 + 0.5) * g.cell());
                let idx = j * g.nx() + i;
                if !g.is_blocked(i, j) && positions.iter().any(|p| p.distance(c) <= rc) {
                    seen[idx] = true;
                }
            }
        }
        for (idx, &now) in seen.iter().enumerate() {
            if now {
                if !self.seen_prev[idx] && self.last_seen[idx] > 0 {
                    self.gaps.push(step - self.last_seen[idx]);
                }
                self.last_seen[idx] = step;
            }
        }
        self.seen_prev = seen;
        self.seen_prev.iter().filter(|&&s| s).count()
    }
}

#[test]
fn incremental_stamping_matches_a_full_scan() {
    use rand::{Rng, SeedableRng};
    let sq = Obstacle::new(
        "sq",
        &[
            [400.0, 400.0],
            [600.0, 400.0],
            [600.0, 600.0],
            [400.0, 600.0],
        ],
    )
    .unwrap();
    let w = world(vec![sq]);
    let mut g = CoverageGrid::new(&w);
    let n = g.nx() * g.ny();
    let mut r = Reference {
        last_seen: vec![0; n],
        seen_prev: vec![false; n],
        gaps: Vec::new(),
    };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
    // Five disks on random walks, some leaving the ROI, with jumps now and then.
    let mut pos: Vec<DVec2> = (0..5)
        .map(|_| DVec2::new(rng.random_range(0.0..1000.0), rng.random_range(0.0..1000.0)))
        .collect();
    let dt = 0.1;
    for step in 1..=600u32 {
        for p in pos.iter_mut() {
            let jump = if rng.random_bool(0.01) { 300.0 } else { 4.0 };
            *p += DVec2::new(rng.random_range(-jump..jump), rng.random_range(-jump..jump));
            *p = p.clamp(DVec2::splat(-100.0), DVec2::splat(1100.0));
        }
        g.stamp(step, &pos, 55.0);
        let seen = r.stamp(&g, step, &pos, 55.0);
        assert_eq!(g.seen_now(), seen, "step {step}");
        if step % 50 == 0 {
            for idx in 0..n {
                let expected = if r.seen_prev[idx] {
                    0
                } else {
                    step - r.last_seen[idx]
                };
                let (i, j) = (idx % g.nx(), idx / g.nx());
                if g.is_blocked(i, j) {
                    assert_eq!(g.age_steps(idx), None);
                } else {
                    assert_eq!(
                        g.age_steps(idx),
                        Some(expected),
                        "cell {idx} at step {step}"
                    );
                    assert_eq!(g.was_seen(idx), r.last_seen[idx] > 0);
                }
            }
            let mean = (0..n)
                .filter(|&idx| g.age_steps(idx).is_some())
                .map(|idx| f64::from(g.age_steps(idx).unwrap_or(0)) * dt)
                .sum::<f64>()
                / g.surveyable() as f64;
            assert!((g.mean_age(dt) - mean).abs() < 1e-9);
        }
    }
    assert_eq!(g.gap_count(), r.gaps.len() as u64);
    let max = r.gaps.iter().max().copied().unwrap_or(0);
    assert!((g.gap_max(dt) - f64::from(max) * dt).abs() < 1e-12);
    let mut sorted = r.gaps.clone();
    sorted.sort_unstable();
    let rank = (0.95 * sorted.len() as f64).ceil() as usize;
    assert!((g.gap_p95(dt) - f64::from(sorted[rank - 1]) * dt).abs() < 1e-12);
    let seen_cells = r.last_seen.iter().filter(|&&l| l > 0).count();
    assert_eq!(g.coverage(), seen_cells as f64 / g.surveyable() as f64);
}

#[test]
fn age_map_and_revisit_gaps_on_a_two_visit_trace() {
    let mut g = CoverageGrid::new(&world(vec![]));
    let here = [DVec2::new(505.0, 505.0)];
    let away = [DVec2::new(-900.0, -900.0)];
    let dt = 0.5;
    // Visit 1: steps 1–3; away 4–9; visit 2: steps 10–11; away after.
    for step in 1..=14u32 {
        let p: &[DVec2] = if (1..=3).contains(&step) || (10..=11).contains(&step) {
            &here
        } else {
            &away
        };
        g.stamp(step, p, 12.0);
    }
    // The disk of 12 m covers the cell of (505, 505) and its 4 neighbours: 5 cells.
    let cells = 5.0;
    assert_eq!(g.coverage(), cells / 10_000.0);
    // One gap per cell, from step 3 to step 10: 7 steps = 3.5 s.
    assert_eq!(g.gap_count(), 5);
    assert_eq!(g.gap_max(dt), 3.5);
    assert_eq!(g.gap_p95(dt), 3.5);
    // At step 14 those cells are 3 steps old (1.5 s), the others 14 steps (7 s).
    let ages = g.ages(dt);
    assert_eq!(ages[50 * 100 + 50], 1.5);
    assert_eq!(ages[0], 7.0);
    let stats = g.age_stats(dt, 5.0);
    let mean = (cells * 1.5 + (10_000.0 - cells) * 7.0) / 10_000.0;
    assert!((stats.mean - mean).abs() < 1e-12);
    assert_eq!(stats.max, 7.0);
    assert_eq!(g.age_max(dt), 7.0);
    assert_eq!(stats.old_fraction, (10_000.0 - cells) / 10_000.0);
}

#[test]
fn stamping_in_parts_gives_the_grid_one_part_gives() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let sq = Obstacle::new(
        "sq",
        &[
            [400.0, 400.0],
            [600.0, 400.0],
            [600.0, 600.0],
            [400.0, 600.0],
        ],
    )
    .unwrap();
    let w = world(vec![sq]);
    let (mut one, mut parts) = (CoverageGrid::new(&w), CoverageGrid::new(&w));
    let mut pos: Vec<DVec2> = (0..300)
        .map(|_| {
            DVec2::new(
                rng.random_range(-50.0..1050.0),
                rng.random_range(-50.0..1050.0),
            )
        })
        .collect();
    // The jobs run backwards: their order must not matter.
    let backwards = |jobs: &mut [Task<'_>]| jobs.iter_mut().rev().for_each(|job| job());
    for step in 1..=400u32 {
        for p in &mut pos {
            *p += DVec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
        }
        // A UAV lost now and then: its disk leaves.
        if step % 97 == 0 {
            pos.pop();
        }
        one.stamp(step, &pos, 70.0);
        parts.stamp_with(step, &pos, 70.0, 1 + step as usize % 5, &backwards);
        assert_eq!(one.seen_now(), parts.seen_now(), "step {step}");
        assert_eq!(one.coverage(), parts.coverage());
        assert_eq!(one.mean_age(0.1), parts.mean_age(0.1));
        assert_eq!(one.gap_count(), parts.gap_count());
        // The oldest cell, three ways: from the counts by step (one part and
        // several), a pass over the cells, each cell's age.
        assert_eq!(one.age_max(0.1), one.age_max_by_scan(0.1), "step {step}");
        assert_eq!(parts.age_max(0.1), one.age_max_by_scan(0.1), "step {step}");
        if step % 50 == 0 {
            let oldest = one
                .ages(0.1)
                .into_iter()
                .filter(|a| !a.is_nan())
                .fold(0.0, f32::max);
            assert_eq!(one.age_max(0.1) as f32, oldest, "step {step}");
            assert!(oldest > 0.0);
        }
    }
    // Bits, since blocked cells are NaN.
    let bits = |g: &CoverageGrid| g.ages(0.1).iter().map(|a| a.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&one), bits(&parts));
    assert_eq!(one.gap_p95(0.1), parts.gap_p95(0.1));
    assert!(
        one.gap_count() > 1000,
        "revisits happened: {}",
        one.gap_count()
    );
}

#[test]
fn block_ages_are_the_means_of_the_cells_ages_block_by_block() {
    let sq = Obstacle::new(
        "sq",
        &[[410.0, 0.0], [590.0, 0.0], [590.0, 330.0], [410.0, 330.0]],
    )
    .unwrap();
    let mut g = CoverageGrid::new(&world(vec![sq]));
    g.stamp(10, &[DVec2::new(300.0, 300.0)], 150.0);
    g.stamp(25, &[DVec2::new(700.0, 800.0)], 200.0);
    let dt = 0.5;
    for k in [1, 3, 4, 7] {
        let blocks = g.block_ages(k, dt);
        let (mut sum, mut n) = (vec![0.0; k * k], vec![0u32; k * k]);
        for j in 0..g.ny() {
            for i in 0..g.nx() {
                if let Some(a) = g.age_steps(j * g.nx() + i) {
                    let b = (j * k / g.ny()) * k + i * k / g.nx();
                    sum[b] += f64::from(a) * dt;
                    n[b] += 1;
                }
            }
        }
        for b in 0..k * k {
            let want = if n[b] > 0 {
                sum[b] / f64::from(n[b])
            } else {
                0.0
            };
            assert!(
                (blocks[b] - want).abs() < 1e-9,
                "k {k} block {b}: {} vs {want}",
                blocks[b]
            );
        }
    }
}

#[test]
fn the_oldest_cell_is_followed_by_its_step_without_a_scan() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let w = world(vec![]);
    let (mut one, mut parts) = (CoverageGrid::new(&w), CoverageGrid::new(&w));
    let serial = |jobs: &mut [Task<'_>]| jobs.iter_mut().for_each(|job| job());
    let (mut younger, mut all_inside) = (0, 0);
    for step in 1..=400u32 {
        // Disks that jump anywhere: every cell is seen within a few steps,
        // then the oldest keeps changing. A while every cell lies in one
        // huge disk, then in none.
        let (pos, rc): (Vec<DVec2>, f64) = match step {
            200..=209 => (vec![DVec2::splat(500.0)], 2000.0),
            210..=219 => (Vec::new(), 70.0),
            _ => (
                (0..60)
                    .map(|_| {
                        DVec2::new(rng.random_range(0.0..1000.0), rng.random_range(0.0..1000.0))
                    })
                    .collect(),
                70.0,
            ),
        };
        one.stamp(step, &pos, rc);
        parts.stamp_with(step, &pos, rc, 3, &serial);
        let want = one.age_max_by_scan(0.1);
        assert_eq!(one.age_max(0.1), want, "step {step}");
        assert_eq!(parts.age_max(0.1), want, "step {step}");
        younger += usize::from(want > 0.0 && want < f64::from(step) * 0.1 - 1e-9);
        all_inside += usize::from(one.seen_now() == one.surveyable());
    }
    assert!(younger > 300, "{younger}");
    assert_eq!(all_inside, 10);
}

#[test]
fn the_never_seen_share_is_the_fraction_of_each_blocks_cells_never_seen() {
    let mut g = CoverageGrid::new(&world(vec![]));
    let k = 4;
    assert!(
        g.block_stats(k, 1.0).1.iter().all(|&u| u == 1.0),
        "nothing seen at the start"
    );
    // One disk in the south-west block alone: it is partly seen, the rest wholly unseen.
    g.stamp(10, &[DVec2::new(100.0, 100.0)], 60.0);
    let unseen = g.block_stats(k, 1.0).1;
    assert!(unseen[0] > 0.0 && unseen[0] < 1.0, "block 0: {}", unseen[0]);
    assert!(unseen[1..].iter().all(|&u| u == 1.0), "{unseen:?}");
    // Later, the disk gone: the seen cells stay seen (an age, not 'never').
    g.stamp(20, &[DVec2::new(900.0, 900.0)], 60.0);
    assert_eq!(g.block_stats(k, 1.0).1[0], unseen[0]);
}

#[test]
fn block_stats_are_block_ages_and_the_never_seen_fractions_in_one_pass() {
    let mut g = CoverageGrid::new(&world(vec![]));
    g.stamp(10, &[DVec2::new(100.0, 100.0)], 60.0);
    g.stamp(30, &[DVec2::new(600.0, 300.0)], 90.0);
    for k in [1, 3, 4, 7] {
        let (ages, unseen) = g.block_stats(k, 0.5);
        assert_eq!(ages, g.block_ages(k, 0.5));
        let want: Vec<f64> = {
            let (mut u, mut n) = (vec![0.0; k * k], vec![0.0; k * k]);
            for j in 0..g.ny() {
                for i in 0..g.nx() {
                    let b = (j * k / g.ny()) * k + i * k / g.nx();
                    n[b] += 1.0;
                    u[b] += f64::from(u8::from(!g.was_seen(j * g.nx() + i)));
                }
            }
            u.iter().zip(&n).map(|(u, n)| u / n).collect()
        };
        assert_eq!(unseen, want, "k {k}");
    }
}

/// The cells a camera at `p` sees on `g`: the disk of radius `r`, less the
/// cells `hole` says, as runs by row then column.
fn camera_runs(
    g: &CoverageGrid,
    p: DVec2,
    r: f64,
    hole: impl Fn(usize, usize) -> bool,
) -> Vec<crate::air::Run> {
    let mut runs = Vec::new();
    for j in 0..g.ny() {
        let mut open: Option<(u32, u32)> = None;
        for i in 0..g.nx() {
            let c = DVec2::new((i as f64 + 0.5) * g.cell(), (j as f64 + 0.5) * g.cell());
            let seen = c.distance(p) <= r && !hole(i, j);
            open = match (open, seen) {
                (Some((a, _)), true) => Some((a, i as u32)),
                (None, true) => Some((i as u32, i as u32)),
                (Some((a, b)), false) => {
                    runs.push((j as u32, a, b));
                    None
                }
                (None, false) => None,
            };
        }
        if let Some((a, b)) = open {
            runs.push((j as u32, a, b));
        }
    }
    runs
}

#[test]
fn the_cameras_runs_stamp_what_a_full_scan_finds() {
    use rand::{Rng, SeedableRng};
    let sq = Obstacle::new(
        "sq",
        &[
            [400.0, 400.0],
            [600.0, 400.0],
            [600.0, 600.0],
            [400.0, 600.0],
        ],
    )
    .unwrap();
    let w = world(vec![sq]);
    let mut g = CoverageGrid::new(&w);
    let n = g.nx() * g.ny();
    let mut last_seen = vec![0u32; n];
    let mut prev = vec![false; n];
    let mut gaps = 0u64;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(12);
    let mut pos: Vec<DVec2> = (0..6)
        .map(|_| DVec2::new(rng.random_range(0.0..1000.0), rng.random_range(0.0..1000.0)))
        .collect();
    let mut spare = Vec::new();
    for step in 1..=400u32 {
        for p in pos.iter_mut() {
            *p += DVec2::new(rng.random_range(-6.0..6.0), rng.random_range(-6.0..6.0));
        }
        // A camera lost now and then: the others move up a slot.
        if step % 150 == 0 {
            pos.remove(1);
        }
        // Holes that move: stripes hidden from each camera in turn.
        let phase = step as usize % 7;
        let mut sets = std::mem::take(&mut spare);
        sets.clear();
        let mut seen = vec![false; n];
        for (k, &p) in pos.iter().enumerate() {
            let r = 40.0 + 5.0 * ((step as usize + k) % 5) as f64;
            let hole = |i: usize, j: usize| (i * 3 + j + k + phase).is_multiple_of(7);
            let runs = camera_runs(&g, p, r, hole);
            for &(j, i0, i1) in &runs {
                for i in i0..=i1 {
                    let idx = j as usize * g.nx() + i as usize;
                    if !g.is_blocked(i as usize, j as usize) {
                        seen[idx] = true;
                    }
                }
            }
            sets.push(runs);
        }
        spare = g.stamp_runs(step, sets);
        for idx in 0..n {
            if seen[idx] {
                if !prev[idx] && last_seen[idx] > 0 {
                    gaps += 1;
                }
                last_seen[idx] = step;
            }
        }
        prev = seen;
        assert_eq!(
            g.seen_now(),
            prev.iter().filter(|&&s| s).count(),
            "step {step}"
        );
        if step % 40 == 0 {
            for idx in 0..n {
                let (i, j) = (idx % g.nx(), idx / g.nx());
                if g.is_blocked(i, j) {
                    continue;
                }
                let want = if prev[idx] { 0 } else { step - last_seen[idx] };
                assert_eq!(g.age_steps(idx), Some(want), "cell {idx} at step {step}");
            }
        }
    }
    assert_eq!(g.gap_count(), gaps);
    assert!(gaps > 1000, "{gaps}");
}
