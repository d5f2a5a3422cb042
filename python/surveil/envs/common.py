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


class Snapshot(dict):
    """What a reward sees of the run at one moment: ``time``, ``steps``,
    ``mean_age`` (s), ``coverage`` (0..1), ``sensed_area_sum`` (m² summed
    over the steps flown)."""


def snapshot(sim: Simulation) -> Snapshot:
    time, steps, mean_age, coverage, area = sim.tallies()
    return Snapshot(
        time=time, steps=steps, mean_age=mean_age, coverage=coverage, sensed_area_sum=area
    )


def reward_age(sim: Simulation, before: Snapshot, after: Snapshot) -> float:
    """Minus the change in the map's mean age, s (the default)."""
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


REWARDS: dict[str, Callable[[Simulation, Snapshot, Snapshot], float]] = {
    "age": reward_age,
    "area": reward_area,
    "coverage": reward_coverage,
}


def reward_fn(reward: Any) -> Callable[[Simulation, Snapshot, Snapshot], float]:
    """A reward by name (``age``, ``area``, ``coverage``) or a callable
    ``f(sim, before, after) -> float``."""
    if callable(reward):
        return reward
    try:
        return REWARDS[reward]
    except KeyError:
        raise ValueError(f"reward {reward!r}: one of {', '.join(REWARDS)}, or a callable") from None


def frame(sim: Simulation, px: int = 400) -> np.ndarray:
    """An RGB frame (``px`` × ``px``·H/W, uint8), north up: the age map from
    fresh (yellow) to old (dark blue), blocked cells grey, each UAV a white
    square, the swarm's goal red. Drawn with numpy alone, no display."""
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

    for v, theta, x, y in sim.state():
        dot(x, y, (255, 255, 255), 3)
    gx, gy = sim.goal
    dot(gx, gy, (230, 40, 40), 4)
    return np.ascontiguousarray(img[::-1].astype(np.uint8))
