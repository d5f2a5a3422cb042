//! Bank-to-turn dynamics (docs/MODEL.md §2), their parameters, the time-step rule,
//! and the joint RK4 step over the whole swarm.

use super::UavState;
use crate::coverage::Task;
use crate::world::wrap_angle;
use glam::DVec2;

/// Fixed-wing bank-to-turn dynamics (docs/MODEL.md §2), SI units. `Default` is
/// docs/MODEL.md's: v_c = 10 m/s in [0.6, 1.4] · v_c, γ_max = 30°, k_v = 4 s⁻¹, g = 9.81 m/s².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicsParams {
    /// Cruise speed v_c, m/s.
    pub cruise_speed: f64,
    /// Lower speed bound v_min, m/s (default 0.6 · v_c).
    pub min_speed: f64,
    /// Upper speed bound v_max, m/s (default 1.4 · v_c).
    pub max_speed: f64,
    /// tan γ_max.
    pub tan_bank_max: f64,
    /// Speed-hold gain k_v, 1/s.
    pub speed_gain: f64,
    /// g, m/s².
    pub gravity: f64,
    /// The steady wind over the ground, m/s (docs/MODEL.md §9e; zero in
    /// still air): the ground velocity is the air velocity plus it.
    pub wind: DVec2,
}

/// The cruise speed flown by default, m/s: the fitted value (docs/MODEL.md
/// §9a; the first reconstruction's 10 m/s is crates/core/scenarios/params/reconstruction.toml).
pub const CRUISE_SPEED: f64 = 14.8;
/// docs/MODEL.md's speed bounds as fractions of the cruise speed.
pub const SPEED_FRACTIONS: [f64; 2] = [0.6, 1.4];
/// docs/MODEL.md's largest bank angle γ_max, degrees.
pub const BANK_MAX_DEG: f64 = 30.0;
/// docs/MODEL.md's time step, s: used wherever the step rule allows it.
pub const DEFAULT_STEP: f64 = 0.1;

impl Default for DynamicsParams {
    fn default() -> Self {
        Self::new(CRUISE_SPEED, SPEED_FRACTIONS, BANK_MAX_DEG, 4.0, 9.81)
    }
}

impl DynamicsParams {
    /// The dynamics of cruise speed `v_c` with speed bounds `fractions · v_c`,
    /// a bank limit of `bank_max_deg` degrees, speed-hold gain `k_v` and gravity `g`.
    pub fn new(v_c: f64, fractions: [f64; 2], bank_max_deg: f64, k_v: f64, g: f64) -> Self {
        Self {
            cruise_speed: v_c,
            min_speed: fractions[0] * v_c,
            max_speed: fractions[1] * v_c,
            tan_bank_max: bank_max_deg.to_radians().tan(),
            speed_gain: k_v,
            gravity: g,
            wind: DVec2::ZERO,
        }
    }

    /// The largest turn rate at speed `v`: g tan γ_max / v.
    pub fn max_turn_rate(&self, v: f64) -> f64 {
        self.gravity * self.tan_bank_max / v
    }
    /// Minimum turn radius at speed `v`: v² / (g tan γ_max).
    pub fn min_turn_radius(&self, v: f64) -> f64 {
        v * v / (self.gravity * self.tan_bank_max)
    }

    /// The time-step rule: the longest step, s, that resolves the tightest
    /// turn, a tenth of the time to turn one radian at cruise speed,
    /// `0.1 · v_c / (g tan γ_max)` (0.177 s for the defaults).
    pub fn max_step(&self) -> f64 {
        0.1 / self.max_turn_rate(self.cruise_speed)
    }

    /// The step used when a scenario does not set one: docs/MODEL.md's 0.1 s where
    /// the rule allows it, else the longest of 0.05, 0.02, 0.01, 0.005, … s
    /// within [`max_step`](Self::max_step) (0.05 s at 5 m/s).
    ///
    /// ```
    /// use surveil_core::swarm::dynamics::DynamicsParams;
    /// let at = |v| DynamicsParams { cruise_speed: v, ..DynamicsParams::default() }.default_step();
    /// assert_eq!((at(5.0), at(10.0), at(20.0)), (0.05, 0.1, 0.1));
    /// ```
    pub fn default_step(&self) -> f64 {
        let limit = self.max_step();
        let mut step = DEFAULT_STEP;
        let mut k = 0;
        while step > limit && step > f64::MIN_POSITIVE && k < 64 {
            // 0.1 → 0.05 → 0.02 → 0.01 → 0.005 → …
            step *= [0.5, 0.4, 0.5][k % 3];
            k += 1;
        }
        // Rounded to the decimal it stands for (0.05, not 0.05000000000000001).
        let digits = 10f64.powi(2 + k as i32 / 3);
        (step * digits).round() / digits
    }
}

/// What one RK4 stage of one UAV commanded: for the safety monitor.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StageInfo {
    /// |θ̇| / (g tan γ_max / v_s), with the stage's own clamped speed v_s.
    pub turn_ratio: f64,
    /// The bank command was at ±γ_max.
    pub saturated: bool,
    /// Signed tan γ commanded.
    pub tan_bank: f64,
}

/// The state derivative `ġ` of one UAV under the total field `f` (m/s²).
///
/// Speed is clamped into `[v_min, v_max]` inside the stage (`v_s`) and `v̇` is
/// zeroed when it would push `v` further out; a field pointing behind the UAV
/// (`F_t < 0`) banks fully toward the side of `F_n` (left when `F_n = 0`).
#[inline]
pub fn derivative(s: &UavState, f: DVec2, p: &DynamicsParams) -> (UavState, StageInfo) {
    let vs = s.v.clamp(p.min_speed, p.max_speed);
    let (sin, cos) = s.theta.sin_cos();
    let ft = f.x * cos + f.y * sin;
    let fn_ = -f.x * sin + f.y * cos;
    let mut vdot = ft + p.speed_gain * (p.cruise_speed - s.v);
    if (s.v >= p.max_speed && vdot > 0.0) || (s.v <= p.min_speed && vdot < 0.0) {
        vdot = 0.0;
    }
    let tan_bank = if ft < 0.0 {
        if fn_ < 0.0 {
            -p.tan_bank_max
        } else {
            p.tan_bank_max
        }
    } else {
        (fn_ / p.gravity).clamp(-p.tan_bank_max, p.tan_bank_max)
    };
    let theta_dot = p.gravity * tan_bank / vs;
    let info = StageInfo {
        turn_ratio: tan_bank.abs() / p.tan_bank_max,
        saturated: tan_bank.abs() >= p.tan_bank_max,
        tan_bank,
    };
    (
        UavState {
            v: vdot,
            theta: theta_dot,
            // Air-relative flight: the ground velocity is the air velocity
            // plus the wind (0 in still air: the same sums, bit for bit).
            x: vs * cos + p.wind.x,
            y: vs * sin + p.wind.y,
        },
        info,
    )
}

/// Scratch buffers of the joint RK4 step, kept between steps so a step allocates nothing.
#[derive(Debug, Default, Clone)]
pub struct Rk4Scratch {
    k: [Vec<UavState>; 4],
    stage: Vec<UavState>,
    positions: Vec<DVec2>,
    fields: Vec<DVec2>,
    infos: Vec<StageInfo>,
}

/// How the per-UAV work of a step is cut: into `parts` chunks of UAVs,
/// handed as jobs to `run`, which may run them at once (on the simulation's
/// executor). The chunks write disjoint UAVs, so the result is the same
/// bits for any `parts`.
#[derive(Clone, Copy)]
pub(crate) struct Split<'a> {
    /// How many chunks (1: the whole swarm in one).
    pub(crate) parts: usize,
    /// Runs the chunks' jobs, each once, in any order, possibly at once.
    pub(crate) run: &'a dyn Fn(&mut [Task<'_>]),
}

/// Runs every job on the calling thread, in order.
fn run_here(jobs: &mut [Task<'_>]) {
    jobs.iter_mut().for_each(|job| job());
}

impl Split<'static> {
    /// The whole swarm in one chunk, on the calling thread.
    pub(crate) fn serial() -> Self {
        Split {
            parts: 1,
            run: &run_here,
        }
    }
}

/// One classical RK4 step of the whole swarm at once: every UAV's k1, then every
/// k2, and so on, so the result does not depend on the order of the UAVs.
///
/// `field(stage, positions, states, out)` writes the total field of every UAV
/// at the stage's positions (`stage` 0..4); `on_stage(i, info)` sees every stage of every UAV. After
/// the step, speeds are clamped into bounds and headings wrapped.
pub fn rk4_step(
    states: &mut [UavState],
    h: f64,
    p: &DynamicsParams,
    scratch: &mut Rk4Scratch,
    field: impl FnMut(usize, &[DVec2], &[UavState], &mut [DVec2]),
    on_stage: impl FnMut(usize, usize, &StageInfo),
) {
    rk4_step_drifting(states, h, p, &[], scratch, Split::serial(), field, on_stage);
}

/// The RK4 stages' weights: stage `s` starts from `states + h W[s] k[s − 1]`.
const W: [f64; 4] = [0.0, 0.5, 0.5, 1.0];

/// [`rk4_step`] with each UAV carried by its own `drift[i]` (m/s, held over
/// the step) beside the wind: a gust (docs/MODEL.md §9e). An empty `drift`
/// carries none. Each stage's derivatives (and the next stage's states, or
/// the step's sum) are computed in `split`'s chunks; `on_stage` sees them in
/// order afterwards.
#[allow(clippy::too_many_arguments)]
pub(crate) fn rk4_step_drifting(
    states: &mut [UavState],
    h: f64,
    p: &DynamicsParams,
    drift: &[DVec2],
    scratch: &mut Rk4Scratch,
    split: Split<'_>,
    mut field: impl FnMut(usize, &[DVec2], &[UavState], &mut [DVec2]),
    mut on_stage: impl FnMut(usize, usize, &StageInfo),
) {
    let n = states.len();
    for k in &mut scratch.k {
        k.resize(n, UavState::default());
    }
    scratch.stage.clear();
    scratch.stage.extend_from_slice(states);
    scratch.positions.clear();
    scratch.positions.extend(states.iter().map(UavState::pos));
    scratch.fields.resize(n, DVec2::ZERO);
    scratch.infos.resize(n, StageInfo::default());
    let parts = split.parts.clamp(1, n.max(1));
    let len = n.div_ceil(parts).max(1);
    for stage in 0..W.len() {
        field(
            stage,
            &scratch.positions,
            &scratch.stage,
            &mut scratch.fields,
        );
        let Rk4Scratch {
            k,
            stage: at,
            positions,
            fields,
            infos,
        } = scratch;
        let (done, rest) = k.split_at_mut(stage);
        let (k_now, done, fields) = (&mut rest[0], &*done, &*fields);
        // UAVs `first..` of a chunk: this stage's derivative, then the next
        // stage's state (or, after the last, the step's sum).
        let chunk = |first: usize,
                     states: &mut [UavState],
                     at: &mut [UavState],
                     positions: &mut [DVec2],
                     k_now: &mut [UavState],
                     infos: &mut [StageInfo]| {
            for o in 0..k_now.len() {
                let i = first + o;
                let (mut d, info) = derivative(&at[o], fields[i], p);
                if let Some(g) = drift.get(i) {
                    (d.x, d.y) = (d.x + g.x, d.y + g.y);
                }
                k_now[o] = d;
                infos[o] = info;
                if let Some(&w) = W.get(stage + 1) {
                    at[o] = states[o].add_scaled(&d, h * w);
                    positions[o] = at[o].pos();
                } else {
                    let (k1, k2, k3) = (&done[0][i], &done[1][i], &done[2][i]);
                    let s = &mut states[o];
                    let sum =
                        |a: f64, b: f64, c: f64, d: f64| (a + 2.0 * b + 2.0 * c + d) * (h / 6.0);
                    s.v += sum(k1.v, k2.v, k3.v, d.v);
                    s.theta += sum(k1.theta, k2.theta, k3.theta, d.theta);
                    s.x += sum(k1.x, k2.x, k3.x, d.x);
                    s.y += sum(k1.y, k2.y, k3.y, d.y);
                    s.v = s.v.clamp(p.min_speed, p.max_speed);
                    s.theta = wrap_angle(s.theta);
                }
            }
        };
        if parts == 1 {
            chunk(0, states, at, positions, k_now, infos);
        } else {
            let chunk = &chunk;
            let mut jobs: Vec<_> = states
                .chunks_mut(len)
                .zip(at.chunks_mut(len))
                .zip(positions.chunks_mut(len))
                .zip(k_now.chunks_mut(len))
                .zip(infos.chunks_mut(len))
                .enumerate()
                .map(|(c, ((((s, a), q), d), f))| move || chunk(c * len, s, a, q, d, f))
                .collect();
            let mut tasks: Vec<Task<'_>> = jobs.iter_mut().map(|j| j as Task<'_>).collect();
            (split.run)(&mut tasks);
        }
        for (i, info) in infos.iter().enumerate() {
            on_stage(stage, i, info);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The first reconstruction's cruise, 10 m/s (the figures below are its).
    fn params() -> DynamicsParams {
        DynamicsParams::new(10.0, SPEED_FRACTIONS, BANK_MAX_DEG, 4.0, 9.81)
    }

    #[test]
    fn defaults_are_model_section_2() {
        // The cruise flown by default is the fitted one (docs/MODEL.md §9a),
        // in §2's bounds.
        let d = DynamicsParams::default();
        assert_eq!(
            d,
            DynamicsParams::new(14.8, SPEED_FRACTIONS, BANK_MAX_DEG, 4.0, 9.81)
        );
        let p = params();
        assert_eq!(
            (p.cruise_speed, p.min_speed, p.max_speed),
            (10.0, 6.0, 14.0)
        );
        assert_eq!((p.speed_gain, p.gravity), (4.0, 9.81));
        assert!((p.tan_bank_max - 30f64.to_radians().tan()).abs() < 1e-15);
        // 0.1 · 10 / (9.81 tan 30°)
        assert!((p.max_step() - 0.176_58).abs() < 1e-4, "{}", p.max_step());
    }

    #[test]
    fn the_default_step_is_the_longest_of_the_series_within_the_rule() {
        for v in [1.0, 2.0, 3.0, 5.0, 7.0, 10.0, 20.0, 80.0] {
            let p = DynamicsParams::new(v, SPEED_FRACTIONS, 30.0, 4.0, 9.81);
            let h = p.default_step();
            assert!(h <= p.max_step() && h <= DEFAULT_STEP, "v = {v}: {h}");
            // The next longer value of the series would break the rule (or is above 0.1).
            let series = [0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001];
            let k = series.iter().position(|&x| x == h).unwrap();
            assert!(k == 0 || series[k - 1] > p.max_step(), "v = {v}: {h}");
        }
    }

    /// Flies one UAV under a field fixed in the body frame (`ft` along, `fn_` across).
    fn fly_body_field(ft: f64, fn_: f64, steps: usize, h: f64) -> Vec<UavState> {
        let p = params();
        let mut s = vec![UavState {
            v: 10.0,
            theta: 0.0,
            x: 0.0,
            y: 0.0,
        }];
        let mut scratch = Rk4Scratch::default();
        let mut trace = vec![s[0]];
        for _ in 0..steps {
            rk4_step(
                &mut s,
                h,
                &p,
                &mut scratch,
                |_, _, st, out| {
                    let (sin, cos) = st[0].theta.sin_cos();
                    out[0] = DVec2::new(cos, sin) * ft + DVec2::new(-sin, cos) * fn_;
                },
                |_, _, _| {},
            );
            trace.push(s[0]);
        }
        trace
    }

    fn circle_radius(trace: &[UavState]) -> f64 {
        // Least-squares-free estimate: the centre is the mean of one full period's points.
        let c = trace.iter().map(|s| s.pos()).sum::<DVec2>() / trace.len() as f64;
        trace.iter().map(|s| s.pos().distance(c)).sum::<f64>() / trace.len() as f64
    }

    #[test]
    fn constant_across_track_field_flies_the_predicted_circle() {
        let p = params();
        for fn_ in [2.0, 4.0, 20.0] {
            // Along-track field 0: the speed holds at v_c = 10.
            let expected = (p.min_turn_radius(10.0)).max(100.0 / fn_);
            let period = 2.0 * PI * expected / 10.0;
            let h = 0.01;
            let trace = fly_body_field(0.0, fn_, (period / h).round() as usize, h);
            let r = circle_radius(&trace);
            assert!(
                (r - expected).abs() / expected < 0.005,
                "F_n = {fn_}: radius {r}, expected {expected}"
            );
        }
    }

    #[test]
    fn field_behind_banks_fully_toward_it() {
        let p = params();
        let s = UavState {
            v: 10.0,
            theta: 0.0,
            x: 0.0,
            y: 0.0,
        };
        // Exactly behind: left.
        let (d, info) = derivative(&s, DVec2::new(-1.0, 0.0), &p);
        assert!(info.saturated && d.theta > 0.0);
        assert!((d.theta - p.max_turn_rate(10.0)).abs() < 1e-12);
        // Behind and to the right: full right bank, though F_n is tiny.
        let (d, _) = derivative(&s, DVec2::new(-1.0, -0.01), &p);
        assert!((d.theta + p.max_turn_rate(10.0)).abs() < 1e-12);
        // Ahead and slightly right: proportional bank.
        let (d, info) = derivative(&s, DVec2::new(1.0, -0.981), &p);
        assert!(!info.saturated && (d.theta + 0.981 * 9.81 / 9.81 / 10.0).abs() < 1e-12);
    }

    #[test]
    fn speed_stays_in_bounds_inside_every_stage() {
        let p = params();
        let s = UavState {
            v: 6.0,
            theta: 0.0,
            x: 0.0,
            y: 0.0,
        };
        // Strong braking at v_min: v̇ is held at 0.
        let (d, _) = derivative(&s, DVec2::new(-50.0, 0.0), &p);
        assert_eq!(d.v, 0.0);
        // A stage below v_min uses v_min in θ̇ and the position rates.
        let low = UavState { v: 3.0, ..s };
        let (d, info) = derivative(&low, DVec2::new(0.0, 50.0), &p);
        assert!((d.x - 6.0).abs() < 1e-12);
        assert!(info.turn_ratio <= 1.0 && (d.theta - p.max_turn_rate(6.0)).abs() < 1e-12);
    }

    #[test]
    fn rk4_error_falls_sixteen_fold_when_h_halves() {
        // A smooth problem: a constant, unsaturated across-track field (a circle of
        // known radius at constant speed); compare the end position with the exact arc.
        let fn_ = 2.0; // R = v²/F_n = 50 m > R_min
        let t_end = 20.0;
        let exact = |t: f64| {
            let w = fn_ / 10.0;
            DVec2::new(10.0 * (w * t).sin() / w, 10.0 * (1.0 - (w * t).cos()) / w)
        };
        let err = |h: f64| {
            let trace = fly_body_field(0.0, fn_, (t_end / h).round() as usize, h);
            trace.last().unwrap().pos().distance(exact(t_end))
        };
        let (e1, e2) = (err(0.4), err(0.2));
        let ratio = e1 / e2;
        assert!(
            (12.0..20.0).contains(&ratio),
            "error ratio {ratio} ({e1} / {e2})"
        );
    }

    #[test]
    fn a_split_step_gives_the_whole_steps_bits() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
        let p = params();
        let start: Vec<UavState> = (0..37)
            .map(|_| UavState {
                v: rng.random_range(6.0..14.0),
                theta: rng.random_range(-PI..PI),
                x: rng.random_range(0.0..500.0),
                y: rng.random_range(0.0..500.0),
            })
            .collect();
        let drift: Vec<DVec2> = (0..37).map(|i| DVec2::new(0.1 * i as f64, -0.2)).collect();
        // A field of the stage's positions and states: toward the centroid, across the heading.
        let field = |_: usize, pos: &[DVec2], st: &[UavState], out: &mut [DVec2]| {
            let c = pos.iter().sum::<DVec2>() / pos.len() as f64;
            for ((o, q), s) in out.iter_mut().zip(pos).zip(st) {
                *o = (c - *q) * 0.05 + DVec2::from_angle(s.theta).perp() * 2.0;
            }
        };
        let fly = |split: Split<'_>| {
            let (mut states, mut scratch, mut seen) =
                (start.clone(), Rk4Scratch::default(), vec![]);
            for _ in 0..50 {
                rk4_step_drifting(
                    &mut states,
                    0.1,
                    &p,
                    &drift,
                    &mut scratch,
                    split,
                    field,
                    |stage, i, info| seen.push((stage, i, info.tan_bank.to_bits())),
                );
            }
            (states, seen)
        };
        let reversed = |jobs: &mut [Task<'_>]| jobs.iter_mut().rev().for_each(|job| job());
        let whole = fly(Split::serial());
        for parts in [2, 5, 37, 100] {
            assert_eq!(
                whole,
                fly(Split {
                    parts,
                    run: &reversed
                }),
                "{parts} parts"
            );
        }
        assert!(
            whole
                .0
                .iter()
                .zip(&start)
                .all(|(a, b)| a.pos().distance(b.pos()) > 10.0)
        );
    }
}
