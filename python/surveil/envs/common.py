"""What both environments share: the scenario under scheme ``external``,
the rewards, and the frames drawn for ``render_mode="rgb_array"``."""

from __future__ import annotations

from typing import Any, Callable, Union

import numpy as np

from .. import Scenario, Simulation, _core

#: The metrics ``surveil summarize`` tabulates, under its names.
SUMMARIZE_KEYS = (
    "coverage_final",
    "time_to_90_s",
    "sensed_area_mean_m2",
    "age_mean_time_avg_s",
    "min_separation_m",
    "min_clearance_m",
    "collisions",
    "incursions",
)

ScenarioLike = Union[Scenario, str, dict, None]

#: The metrics' keys that measure the machine, not the run (left out of the
#: environments' ``info``, which must be the same for the same seed): the core's list.
TIMING_KEYS = tuple(_core.TIMING_KEYS)

#: Positions in the observations, as fractions of the ROI, are clipped to
#: this range (a UAV turning outside the ROI stays within it).
POSITION_RANGE = (-1.0, 2.0)
#: Speeds in the observations, as fractions of the cruise speed, likewise.
SPEED_RANGE = (0.0, 10.0)


def check_options(grid, render_mode) -> None:
    """The options both environments take: the age map's blocks a side, the render mode."""
    if not (isinstance(grid, int) and 1 <= grid <= 64):
        raise ValueError(f"grid = {grid!r}: from 1 to 64 blocks a side")
    if render_mode not in (None, "rgb_array"):
        raise ValueError(f"render_mode {render_mode!r}: None or 'rgb_array'")


def episode_info(sim: Simulation) -> dict:
    """The episode's metrics for ``info``: ``metrics`` (every key of
    ``--metrics`` but the timing ones) and ``episode`` (those of
    ``surveil summarize``)."""
    m = {k: v for k, v in sim.metrics().items() if k not in TIMING_KEYS}
    return {"metrics": m, "episode": {k: m.get(k) for k in SUMMARIZE_KEYS}}


#: The bounds of a UAV's row ``x / W, y / H, cos θ, sin θ, v / v_c, flies``.
ROW_LOW = np.array([POSITION_RANGE[0]] * 2 + [-1.0, -1.0, SPEED_RANGE[0], 0.0])
ROW_HIGH = np.array([POSITION_RANGE[1]] * 2 + [1.0, 1.0, SPEED_RANGE[1], 1.0])


def flying_rows(sim: Simulation, speed: float, roi) -> np.ndarray:
    """Each flying UAV's row ``x / W, y / H, cos θ, sin θ, v / v_c, flies``,
    in the order of ``sim.uav_ids``, clipped to :data:`ROW_LOW`..:data:`ROW_HIGH`.
    ``flies`` is 1, but 0 for a UAV that is away with ``[energy]``
    (outbound, returning or holding over its base: not on station)."""
    s = sim.state()
    columns = sim.state_columns
    w, h = roi
    rows = np.empty((len(s), 6))
    rows[:, 0] = s[:, 2] / w
    rows[:, 1] = s[:, 3] / h
    rows[:, 2] = np.cos(s[:, 1])
    rows[:, 3] = np.sin(s[:, 1])
    rows[:, 4] = s[:, 0] / speed
    rows[:, 5] = 1.0
    if "state" in columns:
        rows[:, 5] = (s[:, columns.index("state")] == 0.0).astype(float)
    return np.clip(rows, ROW_LOW, ROW_HIGH, out=rows)


def uav_rows(sim: Simulation, n: int, speed: float, roi) -> np.ndarray:
    """:func:`flying_rows` by id for ids below ``n``, zeros for the UAVs lost."""
    rows = np.zeros((n, 6))
    ids = np.asarray(sim.uav_ids, dtype=np.int64)
    keep = ids < n
    rows[ids[keep]] = flying_rows(sim, speed, roi)[keep]
    return rows


def wrap(theta):
    """Angles into [-π, π)."""
    return (np.asarray(theta) + np.pi) % (2 * np.pi) - np.pi


def external(scenario: ScenarioLike) -> Scenario:
    """``scenario`` (a Scenario, a built-in name, a path, a dict; default
    ``paper-two-obstacles``) flown under scheme ``external``."""
    if scenario is None:
        scenario = "paper-two-obstacles"
    if not isinstance(scenario, Scenario):
        scenario = Scenario(scenario)
    return scenario.replace(scheme="external")


#: The fixed scale of the ages in the flat observations, s: an age of an
#: hour or more reads 1 (the paper's runs' mean age is 600–1,000 s).
AGE_SCALE_S = 3600.0

#: The age in the default reward's scale, s: a step's reward is minus the
#: integral of the mean age over the step, divided by this times the env's
#: nominal step (``min_leg_s`` or ``decision_s``), so a step of nominal
#: length under a mean age of 1,000 s is worth -1.
REWARD_AGE_S = 1000.0


class Snapshot(dict):
    """What a reward sees of the run at one moment: ``time``, ``steps``,
    ``mean_age`` (s), ``coverage`` (0..1), ``sensed_area_sum`` (m² summed
    over the steps flown), ``age_integral`` (s², the integral of the mean
    age over the time flown)."""


def snapshot(sim: Simulation) -> Snapshot:
    time, steps, mean_age, coverage, area, integral = sim.tallies()
    return Snapshot(
        time=time,
        steps=steps,
        mean_age=mean_age,
        coverage=coverage,
        sensed_area_sum=area,
        age_integral=integral,
    )


def reward_age(sim: Simulation, before: Snapshot, after: Snapshot, scale: float = 1.0) -> float:
    """Minus the integral of the mean age over the step, over ``scale``
    (the default; the episode's return is then minus
    ``age_mean_time_avg_s`` × the duration / ``scale``)."""
    return -(after["age_integral"] - before["age_integral"]) / scale


def reward_age_change(sim: Simulation, before: Snapshot, after: Snapshot) -> float:
    """Minus the change in the map's mean age over the step, s (the
    episode's return is minus the final mean age: not the headline metric)."""
    return -(after["mean_age"] - before["mean_age"])


def reward_area(sim: Simulation, before: Snapshot, after: Snapshot) -> float:
    """The sensed area over the interval, mean per step, as a fraction of the ROI."""
    steps = after["steps"] - before["steps"]
    if steps <= 0:
        return 0.0
    w, h = sim.scenario.roi
    return (after["sensed_area_sum"] - before["sensed_area_sum"]) / steps / (w * h)


def reward_coverage(sim: Simulation, before: Snapshot, after: Snapshot) -> float:
    """The change in coverage (the fraction of the map ever seen)."""
    return after["coverage"] - before["coverage"]


REWARDS: dict[str, Callable[..., float]] = {
    "age": reward_age,
    "age_change": reward_age_change,
    "area": reward_area,
    "coverage": reward_coverage,
}


def reward_fn(reward: Any, scale: float) -> Callable[[Simulation, Snapshot, Snapshot], float]:
    """A reward by name (``age``, the default, divided by ``scale``;
    ``age_change``, ``area``, ``coverage``) or a callable
    ``f(sim, before, after) -> float``."""
    if callable(reward):
        return reward
    if reward == "age":
        return lambda sim, before, after: reward_age(sim, before, after, scale)
    try:
        return REWARDS[reward]
    except (KeyError, TypeError):
        raise ValueError(f"reward {reward!r}: one of {', '.join(REWARDS)}, or a callable") from None


def check_seconds(name: str, value: Any, allow_zero: bool = False) -> float:
    """``value`` as seconds: a finite number, more than 0 (or 0 when allowed)."""
    ok = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)
    v = float(value) if ok else float("nan")
    if not (np.isfinite(v) and (v > 0 or (allow_zero and v == 0))):
        what = "0 or more" if allow_zero else "a positive number of"
        raise ValueError(f"{name} = {value!r}: {what} seconds")
    return v


#: How far inside the entry side the drawn starts lie, m.
START_INSET_M = 10.0
#: The drawn headings' spread about the inward normal, degrees each way.
START_HEADING_SPREAD_DEG = 45.0
#: Draws tried before random starts give up (each checked by the core).
START_TRIES = 100


def new_episode(template: Scenario, random_starts: bool, rng: np.random.Generator):
    """An episode's scenario (its starts drawn from ``rng`` when
    ``random_starts``), its run seed (drawn next) and its simulation."""
    scenario = draw_starts(template, rng) if random_starts else template
    run_seed = int(rng.integers(0, 2**63 - 1))
    return scenario, run_seed, Simulation(scenario, seed=run_seed)


def draw_starts(scenario: Scenario, rng: np.random.Generator) -> Scenario:
    """``scenario`` with its UAVs starting where ``rng`` says: an entry side
    drawn uniformly, the UAVs along it at positions drawn apart by at least
    the line's spacing (uniform over the side, sorted), :data:`START_INSET_M` inside it,
    each heading inward within ±:data:`START_HEADING_SPREAD_DEG`; the UAVs
    at least as far apart as in the scenario's own line. A draw the core
    refuses (a start too near an obstacle) is drawn again."""
    from .. import SIDES

    n = scenario.uavs
    w, h = scenario.roi
    line = np.asarray(scenario.starts)[:, :2]
    # As far apart as the scenario's own line at least (its spacing_m).
    gap = float(np.min(np.hypot(*np.diff(line, axis=0).T))) if n > 1 else 0.0
    last: Exception = ValueError("no draw")
    for _ in range(START_TRIES):
        side = SIDES[int(rng.integers(4))]
        length = w if side in ("south", "north") else h
        room = length - 2 * START_INSET_M - gap * (n - 1)
        if room <= 0:
            raise ValueError(
                f"{n} UAVs do not fit along a {length:.0f} m side {gap:.1f} m apart"
            )
        # n sorted uniform draws in the room left, spread by the gaps: apart by ≥ gap.
        along = START_INSET_M + np.sort(rng.uniform(0.0, room, n)) + gap * np.arange(n)
        inward = {"south": 90.0, "east": 180.0, "north": 270.0, "west": 0.0}[side]
        heading = inward + rng.uniform(-START_HEADING_SPREAD_DEG, START_HEADING_SPREAD_DEG, n)
        if side == "south":
            xy = [(a, START_INSET_M) for a in along]
        elif side == "north":
            xy = [(a, h - START_INSET_M) for a in along]
        elif side == "west":
            xy = [(START_INSET_M, a) for a in along]
        else:
            xy = [(w - START_INSET_M, a) for a in along]
        starts = [(float(x), float(y), float(t)) for (x, y), t in zip(xy, heading)]
        try:
            return scenario.with_starts(starts, entry=side)
        except ValueError as e:
            last = e
    raise ValueError(f"no start of {START_TRIES} draws was clear of the obstacles: {last}")


def frame(sim: Simulation, px: int = 400, goals=None) -> np.ndarray:
    """An RGB frame (``px`` × ``px``·H/W, uint8), north up: the age map from
    fresh (yellow) to old (dark blue), blocked cells grey, each UAV a white
    square; the swarm's goal red, or, given ``goals`` (one ``(x, y)`` per UAV),
    each UAV's own goal red. Drawn with numpy alone, no display."""
    ages = sim.ages()
    duration = sim.scenario.duration
    w, h = sim.scenario.roi
    ny, nx = ages.shape if ages.size else (1, 1)
    a = np.nan_to_num(ages / max(duration, 1e-9), nan=-1.0) if ages.size else np.zeros((1, 1))
    fresh = np.array([250, 230, 60], dtype=np.float64)
    old = np.array([30, 20, 90], dtype=np.float64)
    t = np.clip(a, 0.0, 1.0)[..., None] ** 0.5
    img = fresh * (1 - t) + old * t
    img[a < 0] = (110, 110, 110)
    scale = max(1, px // nx)
    img = np.repeat(np.repeat(img, scale, axis=0), scale, axis=1)
    H, W = img.shape[:2]

    def dot(x: float, y: float, colour, r: int) -> None:
        i = int(np.clip(x / w * W, 0, W - 1))
        j = int(np.clip(y / h * H, 0, H - 1))
        img[max(j - r, 0) : j + r + 1, max(i - r, 0) : i + r + 1] = colour

    for v, theta, x, y in sim.state()[:, :4]:
        dot(x, y, (255, 255, 255), 3)
    for gx, gy in [sim.goal] if goals is None else goals:
        dot(gx, gy, (230, 40, 40), 4)
    return np.ascontiguousarray(img[::-1].astype(np.uint8))
