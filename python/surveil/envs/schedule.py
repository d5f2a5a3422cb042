"""``surveil/Schedule-v0``: a Gymnasium environment whose agent chooses,
at each decision, where the swarm's attractive field points next: a side of
the ROI and a position along it. A step flies one leg, until the swarm
arrives at that side or the leg time runs out; the fields, the dynamics and
the metrics are the core's, as for every scheme.

Spaces (N: the scenario's UAVs; k: ``grid``):

- action: ``Dict(side=Discrete(4), position=Box(0, 1, (1,)))``; sides in
  the order of :data:`surveil.SIDES` (south, east, north, west), position
  the fraction along the side counter-clockwise (0.5: its midpoint).
- observation: ``Dict(ages=Box(0, 1, (k, k)), swarm=Box(-inf, inf, (N, 4)),
  alive=MultiBinary(N))``: the age map in k × k blocks (row 0 at y = 0) as
  fractions of the run's duration; each UAV's v / v_cruise (0..10), θ (rad,
  -π..π), x / W, y / H (each clipped to -1..2), zeros once lost; which UAVs
  fly.
- reward: minus the change in mean age over the leg, s (``reward="age"``),
  or ``"area"`` (the mean sensed fraction of the ROI over the leg),
  ``"coverage"`` (its change), or a callable ``f(sim, before, after)``.
- ``terminated`` is always false (surveillance has no goal state);
  ``truncated`` when the scenario's duration is reached. The last step's
  ``info`` holds the episode's metrics: ``info["episode"]`` under the names
  of ``surveil summarize``, ``info["metrics"]`` all of ``--metrics`` but the
  wall-clock ones.
"""

from __future__ import annotations

from typing import Any, Optional

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .. import SIDES, Simulation
from .common import (
    POSITION_RANGE,
    SPEED_RANGE,
    ScenarioLike,
    check_options,
    episode_info,
    external,
    frame,
    reward_fn,
    snapshot,
    wrap,
)


class ScheduleEnv(gym.Env):
    """The swarm's next goal, chosen by the agent (see the module's doc)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(
        self,
        scenario: ScenarioLike = None,
        leg_s: Optional[float] = None,
        reward: Any = "age",
        grid: int = 8,
        render_mode: Optional[str] = None,
    ):
        self.scenario = external(scenario)
        tf, _ = self.scenario.intervals
        if leg_s is not None and not isinstance(leg_s, (int, float)):
            raise ValueError(f"leg_s = {leg_s!r}: a positive number of seconds")
        self.leg_s = float(tf if leg_s is None else leg_s)
        if not (np.isfinite(self.leg_s) and self.leg_s > 0):
            raise ValueError(f"leg_s = {leg_s!r}: a positive number of seconds")
        check_options(grid, render_mode)
        self.render_mode = render_mode
        self.reward_fn = reward_fn(reward)
        self.grid = grid
        self.n = self.scenario.uavs
        self.action_space = spaces.Dict(
            {
                "side": spaces.Discrete(4),
                "position": spaces.Box(0.0, 1.0, shape=(1,), dtype=np.float32),
            }
        )
        n = self.n
        low = np.tile(np.array([SPEED_RANGE[0], -np.pi, POSITION_RANGE[0], POSITION_RANGE[0]]), (n, 1))
        high = np.tile(np.array([SPEED_RANGE[1], np.pi, POSITION_RANGE[1], POSITION_RANGE[1]]), (n, 1))
        self._low, self._high = low[0], high[0]
        self.observation_space = spaces.Dict(
            {
                "ages": spaces.Box(0.0, 1.0, shape=(grid, grid), dtype=np.float32),
                "swarm": spaces.Box(low.astype(np.float32), high.astype(np.float32), dtype=np.float32),
                "alive": spaces.MultiBinary(self.n),
            }
        )
        self.sim: Optional[Simulation] = None

    def _obs(self) -> dict:
        sim = self.sim
        ages = sim.coarse_ages(self.grid) / self.scenario.duration
        swarm = np.zeros((self.n, 4), dtype=np.float32)
        alive = np.zeros(self.n, dtype=np.int8)
        w, h = self.scenario.roi
        scale = np.array([1.0 / self.scenario.speed, 1.0, 1.0 / w, 1.0 / h])
        for row, uav in zip(sim.state(), sim.uav_ids):
            if uav < self.n:
                r = row * scale
                r[1] = wrap(row[1])
                swarm[uav] = np.clip(r, self._low, self._high)
                alive[uav] = 1
        return {
            "ages": np.clip(ages, 0.0, 1.0).astype(np.float32),
            "swarm": swarm,
            "alive": alive,
        }

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        """A new episode: the scenario flown with ``seed`` (drawn from the
        env's generator when None); ``options={"scenario": ...}`` flies
        another scenario from now on."""
        super().reset(seed=seed)
        if options and "scenario" in options:
            self.__init__(
                options["scenario"], self.leg_s, self.reward_fn, self.grid, self.render_mode
            )
            super().reset(seed=seed)
        run_seed = seed if seed is not None else int(self.np_random.integers(0, 2**63 - 1))
        self.sim = Simulation(self.scenario, seed=run_seed)
        return self._obs(), {"time": 0.0, "seed": run_seed}

    def step(self, action):
        if self.sim is None:
            raise RuntimeError("call reset() before step()")
        if isinstance(action, dict) and np.ndim(action.get("position", None)) == 0:
            if isinstance(action.get("position"), (int, float, np.floating)):
                action = {**action, "position": np.array([action["position"]], np.float32)}
        if not self.action_space.contains(action):
            raise ValueError(
                f"action {action!r} is not in the action space {self.action_space}: "
                "a dict {'side': 0..3, 'position': array([p]), 0 <= p <= 1}"
            )
        side = SIDES[int(action["side"])]
        position = float(np.asarray(action["position"]).reshape(-1)[0])
        sim = self.sim
        before = snapshot(sim)
        sim.set_goal_on_side(side, position)
        steps, arrived = sim.fly_leg(self.leg_s)
        after = snapshot(sim)
        reward = float(self.reward_fn(sim, before, after))
        truncated = sim.finished
        info = {"time": sim.time, "steps": steps, "arrived": arrived, "side": side}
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
