"""``surveil/Schedule-v0``: a Gymnasium environment whose agent chooses,
at each decision, where the swarm's attractive field points next: a side of
the ROI and a position along it. A step flies one leg, until the swarm
arrives at that side or ``leg_s`` runs out, and at least ``min_leg_s``; the
fields, the dynamics and the metrics are the core's, as for every scheme.

Spaces (N: the scenario's UAVs; k: ``grid``; P: ``positions``), fixed at
construction (an option that would change them raises):

- action, ``action_type="discrete"`` (the default): ``Discrete(4·P)``,
  action ``a`` the side ``a // P`` in the order of :data:`surveil.SIDES`
  (south, east, north, west) at position ``(a % P + 0.5) / P`` along it,
  counter-clockwise (P = 3: 1/6, the midpoint, 5/6).
  ``action_type="dict"``: ``Dict(side=Discrete(4), position=Box(0, 1, (1,)))``.
- observation, ``obs_type="flat"`` (the default): one ``Box`` of
  ``7 + 2·k·k + 6·N`` float32s, in this order: the time remaining as a
  fraction of the duration; the current target side, one-hot (4); the
  current goal, x / W and y / H; the age map in k × k blocks (row 0 at
  y = 0) over the fixed :data:`~surveil.envs.common.AGE_SCALE_S` (3,600 s,
  clipped to 1); each block's fraction of cells never seen (1: its age is
  the time since the start, not since a visit); per UAV x / W, y / H (each
  clipped to -1..2), cos θ, sin θ, v / v_cruise (0..10) and 1 if it flies
  (zeros once lost). ``obs_type="dict"`` holds the same under the keys
  ``time_left``, ``side``, ``goal``, ``ages``, ``unseen``, ``swarm``
  ((N, 5)) and ``alive``.
- reward (``reward="age"``, the default): minus the integral of the map's
  mean age over the step, divided by ``reward_scale`` (default
  :data:`~surveil.envs.common.REWARD_AGE_S` × ``min_leg_s``: -1 for the
  shortest leg at a mean age of 1,000 s). The undiscounted return is then exactly
  ``-age_mean_time_avg_s × duration / reward_scale``. Other rewards:
  ``"age_change"`` (minus the change in mean age), ``"area"``,
  ``"coverage"``, or a callable ``f(sim, before, after)``.
- ``terminated`` is always false (surveillance has no goal state);
  ``truncated`` when the scenario's duration is reached, after at most
  ``max_episode_steps = ceil(duration / min_leg_s)`` steps. Each step's
  ``info`` holds ``seconds`` (the simulated time it lasted), ``time``,
  ``steps``, ``arrived``, ``side`` and ``position``; the last step's also the
  episode's metrics: ``info["episode"]`` under the names of
  ``surveil summarize``, ``info["metrics"]`` all of ``--metrics`` but the
  wall-clock ones. Stepping after the end raises.
- Starts (``random_starts=True``, the default): each reset draws the entry
  side, the UAVs' positions along it and their headings from the seed
  (:func:`~surveil.envs.common.draw_starts`); the same seed gives the same
  episode. ``random_starts=False`` flies the scenario's own starts.
"""

from __future__ import annotations

import math
from enum import Enum
from typing import Any, Optional

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .. import SIDES, Simulation
from .common import (
    AGE_SCALE_S,
    POSITION_RANGE,
    REWARD_AGE_S,
    ROW_HIGH,
    ROW_LOW,
    ScenarioLike,
    check_options,
    check_seconds,
    episode_info,
    external,
    frame,
    new_episode,
    reward_fn,
    snapshot,
    uav_rows,
)


class ActionType(str, Enum):
    """The action types, after gym-pybullet-drones' ``ActionType`` (each
    equal to its string: ``action_type="discrete"`` works as well)."""

    DISCRETE = "discrete"
    DICT = "dict"


class ObservationType(str, Enum):
    """The observation types, after gym-pybullet-drones' ``ObservationType``."""

    FLAT = "flat"
    DICT = "dict"


ACTION_TYPES = tuple(t.value for t in ActionType)
OBS_TYPES = tuple(t.value for t in ObservationType)
#: The default shortest leg, in crossings of the ROI's longer side at
#: cruise speed: ``min_leg_s = 0.5 · max(W, H) / v_c`` (67.6 s for the
#: default scenario's 2,000 m at 14.8 m/s).
MIN_LEG_CROSSINGS = 0.5


def episode_steps(scenario, min_leg_s: float) -> int:
    """The most steps an episode of ``scenario`` can take when each lasts
    at least ``min_leg_s`` (but the last): ``ceil(duration / min_leg_s)``."""
    return math.ceil(scenario.duration / min_leg_s - 1e-9)


class ScheduleEnv(gym.Env):
    """The swarm's next goal, chosen by the agent (see the module's doc)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(
        self,
        scenario: ScenarioLike = None,
        leg_s: Optional[float] = None,
        min_leg_s: Optional[float] = None,
        reward: Any = "age",
        reward_scale: Optional[float] = None,
        action_type: str = "discrete",
        positions: int = 3,
        obs_type: str = "flat",
        grid: int = 8,
        random_starts: bool = True,
        render_mode: Optional[str] = None,
    ):
        self.scenario = external(scenario)
        if action_type not in ACTION_TYPES:
            raise ValueError(f"action_type = {action_type!r}: one of {', '.join(ACTION_TYPES)}")
        if obs_type not in OBS_TYPES:
            raise ValueError(f"obs_type = {obs_type!r}: one of {', '.join(OBS_TYPES)}")
        if not (isinstance(positions, int) and 1 <= positions <= 64):
            raise ValueError(f"positions = {positions!r}: from 1 to 64 positions a side")
        if not isinstance(random_starts, bool):
            raise ValueError(f"random_starts = {random_starts!r}: True or False")
        check_options(grid, render_mode)
        tf, _ = self.scenario.intervals
        w, h = self.scenario.roi
        crossing = max(w, h) / self.scenario.speed
        self.leg_s = check_seconds("leg_s", tf if leg_s is None else leg_s)
        self.min_leg_s = check_seconds(
            "min_leg_s", MIN_LEG_CROSSINGS * crossing if min_leg_s is None else min_leg_s
        )
        if self.min_leg_s > self.leg_s:
            raise ValueError(
                f"min_leg_s = {self.min_leg_s:g} s is longer than leg_s = {self.leg_s:g} s"
            )
        self.reward_scale = check_seconds(
            "reward_scale", REWARD_AGE_S * self.min_leg_s if reward_scale is None else reward_scale
        )
        self._reward = reward
        self.reward_fn = reward_fn(reward, self.reward_scale)
        self.render_mode = render_mode
        self.action_type, self.obs_type = ActionType(action_type).value, ObservationType(obs_type).value
        self.positions, self.grid, self.random_starts = positions, grid, random_starts
        self.n = self.scenario.uavs
        #: No episode lasts more steps (each lasts min_leg_s but the last).
        self.max_episode_steps = episode_steps(self.scenario, self.min_leg_s)
        self.action_space = self._action_space()
        self.observation_space = self._observation_space()
        self.sim: Optional[Simulation] = None
        self._template = self.scenario

    def _action_space(self) -> spaces.Space:
        if self.action_type == "discrete":
            return spaces.Discrete(4 * self.positions)
        return spaces.Dict(
            {
                "side": spaces.Discrete(4),
                "position": spaces.Box(0.0, 1.0, shape=(1,), dtype=np.float32),
            }
        )

    def _parts(self) -> dict:
        """The observation's parts and their bounds (the flat form joins
        ``swarm`` and ``alive`` into one row of six per UAV)."""
        k, n = self.grid, self.n
        return {
            "time_left": (np.zeros(1), np.ones(1)),
            "side": (np.zeros(4), np.ones(4)),
            "goal": (np.full(2, POSITION_RANGE[0]), np.full(2, POSITION_RANGE[1])),
            "ages": (np.zeros((k, k)), np.ones((k, k))),
            "unseen": (np.zeros((k, k)), np.ones((k, k))),
            "swarm": (np.tile(ROW_LOW[:5], (n, 1)), np.tile(ROW_HIGH[:5], (n, 1))),
            "alive": (np.zeros(n), np.ones(n)),
        }

    def _observation_space(self) -> spaces.Space:
        parts = self._parts()
        if self.obs_type == "flat":
            low = self._flat({key: lo for key, (lo, _) in parts.items()})
            high = self._flat({key: hi for key, (_, hi) in parts.items()})
            return spaces.Box(low.astype(np.float32), high.astype(np.float32), dtype=np.float32)
        return spaces.Dict(
            {
                key: spaces.Box(lo.astype(np.float32), hi.astype(np.float32), dtype=np.float32)
                for key, (lo, hi) in parts.items()
            }
        )

    @staticmethod
    def _flat(parts: dict) -> np.ndarray:
        """The parts in the flat order, each UAV's row followed by its alive flag."""
        uavs = np.column_stack([parts["swarm"], parts["alive"]])
        head = [parts[key].reshape(-1) for key in ("time_left", "side", "goal", "ages", "unseen")]
        return np.concatenate(head + [uavs.reshape(-1)]).astype(np.float32)

    def _obs(self):
        sim, sc, k = self.sim, self.scenario, self.grid
        w, h = sc.roi
        side = np.zeros(4)
        side[SIDES.index(sim.side)] = 1.0
        gx, gy = sim.goal
        rows = uav_rows(sim, self.n, sc.speed, sc.roi)
        ages, unseen = sim.coarse_blocks(k)
        parts = {
            "time_left": np.array([max(0.0, 1.0 - sim.time / sc.duration)]),
            "side": side,
            "goal": np.clip([gx / w, gy / h], *POSITION_RANGE),
            "ages": np.clip(ages / AGE_SCALE_S, 0.0, 1.0),
            "unseen": unseen,
            "swarm": rows[:, :5],
            "alive": rows[:, 5],
        }
        if self.obs_type == "flat":
            return self._flat(parts)
        return {key: p.astype(np.float32) for key, p in parts.items()}

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        """A new episode, drawn from ``seed`` (from the env's generator when
        None): the starts (with ``random_starts``) and the run's seed.
        ``options={"scenario": ...}`` flies another scenario from now on, if
        it keeps the spaces (the same number of UAVs); otherwise it raises
        and the env keeps its scenario."""
        super().reset(seed=seed)
        if options and "scenario" in options:
            other = external(options["scenario"])
            if other.uavs != self.n:
                raise ValueError(
                    f"options['scenario'] has {other.uavs} UAVs where this env's spaces hold "
                    f"{self.n}: spaces are fixed at construction (make another env for it)"
                )
            self.scenario = self._template = other
            self.max_episode_steps = episode_steps(other, self.min_leg_s)
        self.scenario, run_seed, self.sim = new_episode(
            self._template, self.random_starts, self.np_random
        )
        return self._obs(), {"time": 0.0, "seed": run_seed, "starts": self.scenario.starts}

    def _decode(self, action) -> tuple[str, float]:
        """The action's side and position along it, or ValueError naming the space."""
        if self.action_type == "discrete":
            ok = isinstance(action, (int, np.integer)) or (
                isinstance(action, np.ndarray) and action.shape == () and action.dtype.kind in "iu"
            )
            if not ok or not self.action_space.contains(int(action)):
                raise ValueError(
                    f"action {action!r} is not in the action space {self.action_space}: "
                    f"side a // {self.positions} (south, east, north, west), "
                    f"position (a % {self.positions} + 0.5) / {self.positions}"
                )
            a = int(action)
            return SIDES[a // self.positions], (a % self.positions + 0.5) / self.positions
        if isinstance(action, dict) and isinstance(
            action.get("position"), (int, float, np.floating)
        ):
            action = {**action, "position": np.array([action["position"]], np.float32)}
        if not self.action_space.contains(action):
            raise ValueError(
                f"action {action!r} is not in the action space {self.action_space}: "
                "a dict {'side': 0..3, 'position': array([p]), 0 <= p <= 1}"
            )
        return SIDES[int(action["side"])], float(np.asarray(action["position"]).reshape(-1)[0])

    def step(self, action):
        if self.sim is None:
            raise RuntimeError("call reset() before step()")
        sim = self.sim
        if sim.finished:
            raise RuntimeError("the episode has ended (truncated): call reset() before step()")
        side, position = self._decode(action)
        before = snapshot(sim)
        sim.set_goal_on_side(side, position)
        steps, arrived = sim.fly_leg(self.leg_s)
        # No decision lasts less than min_leg_s: an arrival early flies on
        # about the goal until then.
        short = self.min_leg_s - (sim.time - before["time"])
        if short > 1e-9 and not sim.finished:
            steps += sim.step(math.ceil(short / self.scenario.dt - 1e-9))
        after = snapshot(sim)
        reward = float(self.reward_fn(sim, before, after))
        truncated = sim.finished
        info = {
            "seconds": after["time"] - before["time"],
            "time": sim.time,
            "steps": steps,
            "arrived": arrived,
            "side": side,
            "position": position,
        }
        if truncated:
            info.update(episode_info(sim))
        return self._obs(), reward, False, truncated, info

    def render(self):
        if self.render_mode == "rgb_array" and self.sim is not None:
            return frame(self.sim)
        return None

    def save_actions(self, path) -> None:
        """Writes the episode's action log, for ``surveil replay``."""
        if self.sim is None:
            raise RuntimeError("no episode yet: call reset() first")
        self.sim.save_actions(path)
