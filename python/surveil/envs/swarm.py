"""``surveil/Swarm-v0``: a PettingZoo ``ParallelEnv`` with one agent per
UAV, each choosing its own goal point: a per-UAV alterable field, while the
collision, obstacle and formation fields still act. Each step flies
``decision_s`` seconds of simulated time. Made as PettingZoo's own envs
are, from :mod:`surveil.envs.swarm_v0` (``parallel_env``, ``env``,
``raw_env``).

Spaces (k: ``grid``), fixed at construction:

- action (per agent): ``Box(0, 1, (2,))``, the goal as fractions of the
  ROI's width and height.
- observation (per agent): ``Box(low, high, (6 + 2·k·k,))``: its x / W,
  y / H (each clipped to -1..2), cos θ, sin θ, v / v_cruise (0..10), the
  time remaining as a fraction of the duration, then the age map in k × k
  blocks (row 0 at y = 0) over the fixed
  :data:`~surveil.envs.common.AGE_SCALE_S` (3,600 s, clipped to 1), then each
  block's fraction of cells never seen.
- reward (shared by the agents): minus the integral of the mean age over
  the step divided by ``reward_scale`` (default
  :data:`~surveil.envs.common.REWARD_AGE_S` × ``decision_s``), so that the
  return is ``-age_mean_time_avg_s × duration / reward_scale``; or another
  of :mod:`surveil.envs.common`'s rewards. Each ``info`` holds ``seconds``,
  the simulated time the step lasted.
- A UAV lost through an incident (the scenario's, or :meth:`SwarmEnv.lose`)
  is ``terminated`` and leaves ``agents``; at the scenario's duration every
  agent is ``truncated``, and its ``info`` holds the episode's metrics.
  Stepping after the end raises.
- Starts (``random_starts=True``, the default) are drawn from the seed, as
  in ``surveil/Schedule-v0``.
"""

from __future__ import annotations

import functools
from typing import Any, Optional

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from .. import Simulation
from .common import (
    AGE_SCALE_S,
    REWARD_AGE_S,
    ROW_HIGH,
    ROW_LOW,
    ScenarioLike,
    check_options,
    check_seconds,
    episode_info,
    external,
    flying_rows,
    frame,
    new_episode,
    reward_fn,
    snapshot,
)


class SwarmEnv(ParallelEnv):
    """One agent per UAV, each choosing its own goal (see the module's doc)."""

    metadata = {"render_modes": ["rgb_array"], "name": "swarm_v0", "render_fps": 10, "is_parallelizable": True}

    def __init__(
        self,
        scenario: ScenarioLike = None,
        decision_s: float = 1.0,
        reward: Any = "age",
        reward_scale: Optional[float] = None,
        grid: int = 4,
        random_starts: bool = True,
        render_mode: Optional[str] = None,
    ):
        self.scenario = self._template = external(scenario)
        decision_s = check_seconds("decision_s", decision_s)
        # At least one step; the run's end bounds a long decision.
        self.steps_per_decision = max(1, int(round(decision_s / self.scenario.dt)))
        self.decision_s = self.steps_per_decision * self.scenario.dt
        check_options(grid, render_mode)
        if not isinstance(random_starts, bool):
            raise ValueError(f"random_starts = {random_starts!r}: True or False")
        self.random_starts = random_starts
        self.render_mode = render_mode
        self.reward_scale = check_seconds(
            "reward_scale", REWARD_AGE_S * self.decision_s if reward_scale is None else reward_scale
        )
        self.reward_fn = reward_fn(reward, self.reward_scale)
        self.grid = grid
        ids = self.scenario.uav_ids
        self.possible_agents = [f"uav_{i}" for i in range(ids)]
        self._ids = {a: i for i, a in enumerate(self.possible_agents)}
        self.agents: list[str] = []
        self._flying: set = set()
        w, h = self.scenario.roi
        self._roi = np.array([w, h])
        low = np.concatenate([ROW_LOW[:5], [0.0], np.zeros(2 * grid * grid)])
        high = np.concatenate([ROW_HIGH[:5], [1.0], np.ones(2 * grid * grid)])
        self._obs_space = spaces.Box(low.astype(np.float32), high.astype(np.float32), dtype=np.float32)
        self._act_space = spaces.Box(0.0, 1.0, shape=(2,), dtype=np.float32)
        self.sim: Optional[Simulation] = None
        self._rng = np.random.default_rng()
        self._goals: dict = {}

    @functools.lru_cache(maxsize=None)
    def observation_space(self, agent: str) -> spaces.Box:
        return self._obs_space

    @functools.lru_cache(maxsize=None)
    def action_space(self, agent: str) -> spaces.Box:
        return self._act_space

    def _observations(self) -> dict:
        sim = self.sim
        ages, unseen = sim.coarse_blocks(self.grid)
        ages = np.clip(ages.reshape(-1) / AGE_SCALE_S, 0.0, 1.0)
        unseen = unseen.reshape(-1)
        left = max(0.0, 1.0 - sim.time / self.scenario.duration)
        ids = sim.uav_ids
        own = flying_rows(sim, self.scenario.speed, self.scenario.roi)[:, :5]
        rows = np.empty((len(ids), 6 + 2 * ages.size), dtype=np.float32)
        rows[:, :5] = own
        rows[:, 5] = left
        rows[:, 6 : 6 + ages.size] = ages
        rows[:, 6 + ages.size :] = unseen
        names = self.possible_agents
        return {names[u]: rows[k] for k, u in enumerate(ids)}

    def reset(self, seed: Optional[int] = None, options: Optional[dict] = None):
        """A new episode, drawn from ``seed`` (from the env's generator when
        None): the starts (with ``random_starts``) and the run's seed. The
        option ``scenario`` is refused: the agents and spaces are fixed at
        construction (make another env for another scenario)."""
        if options and "scenario" in options:
            raise ValueError(
                "options['scenario']: Swarm-v0's agents and spaces are fixed at construction: "
                "make another env for another scenario"
            )
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        for a in self.possible_agents:
            self.action_space(a).seed(None if seed is None else seed + self._ids[a])
        self.scenario, _, self.sim = new_episode(self._template, self.random_starts, self._rng)
        self._goals = {}
        self.agents = [self.possible_agents[u] for u in self.sim.uav_ids]
        self._flying = set(self.agents)
        self._before = snapshot(self.sim)
        obs = self._observations()
        return obs, {a: {} for a in self.agents}

    def step(self, actions: dict):
        if self.sim is None:
            raise RuntimeError("call reset() before step()")
        sim = self.sim
        if sim.finished:
            raise RuntimeError("the episode has ended (truncated): call reset() before step()")
        for agent in actions:
            if agent not in self._flying:
                raise ValueError(f"{agent!r} is not an agent of this step: {self.agents}")
        # An agent lost since the last step (lose()) is still an agent of
        # this one, to be told it terminated; its action goes nowhere.
        up = set(sim.uav_ids)
        names = [a for a in actions if self._ids[a] in up]
        if names:
            try:
                arr = np.asarray([actions[a] for a in names], dtype=np.float64)
            except (TypeError, ValueError):
                arr = None
            if arr is None or arr.shape != (len(names), 2) or not (
                np.all(arr >= 0.0) and np.all(arr <= 1.0)
            ):
                bad = next(
                    (a for a in names if not self._act_space.contains(np.asarray(actions[a], np.float32))),
                    names[0],
                )
                raise ValueError(
                    f"{bad}'s action {actions[bad]!r} is not in its action space {self._act_space}: "
                    "the goal as two fractions of the ROI's width and height, each in [0, 1]"
                )
            xy = arr * self._roi
            ids = self._ids
            goals = [(ids[a], x, y) for a, (x, y) in zip(names, xy.tolist())]
            sim.set_uav_goals(goals)
            self._goals.update({i: (x, y) for i, x, y in goals})
        before = self._before
        sim.step(self.steps_per_decision)
        after = snapshot(sim)
        self._before = after
        r = float(self.reward_fn(sim, before, after))
        now = [self.possible_agents[u] for u in sim.uav_ids]
        flying = set(now)
        done = sim.finished
        obs = self._observations()
        blank = np.zeros(self._obs_space.shape, dtype=np.float32)
        seen = self.agents + [a for a in now if a not in self._flying]
        rewards = dict.fromkeys(seen, r)
        terms = {a: a not in flying for a in seen}
        truncs = {a: done and a in flying for a in seen}
        infos = {a: {"seconds": after["time"] - before["time"]} for a in seen}
        for a in seen:
            if a not in obs:
                obs[a] = blank
        if done:
            info = episode_info(sim)
            for a in seen:
                infos[a] = {**infos[a], **info}
        self.agents = [] if done else now
        self._flying = set(self.agents)
        return obs, rewards, terms, truncs, infos

    def lose(self, agent: str) -> None:
        """The agent's UAV leaves the swarm now (an incident; it is
        ``terminated`` at the next step)."""
        self.sim.lose(self._ids[agent])

    def render(self):
        """The frame of :func:`~surveil.envs.common.frame`, each flying UAV's
        own goal drawn (the swarm's where it has chosen none yet)."""
        if self.render_mode == "rgb_array" and self.sim is not None:
            goals = [self._goals.get(u, self.sim.goal) for u in self.sim.uav_ids]
            return frame(self.sim, goals=goals)
        return None

    def save_actions(self, path) -> None:
        """Writes the episode's action log, for ``surveil replay``."""
        self.sim.save_actions(path)

    def close(self) -> None:
        pass
