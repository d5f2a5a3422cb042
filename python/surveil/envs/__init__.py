"""The environments: ``surveil/Schedule-v0`` (Gymnasium: one agent chooses
the swarm's next goal) and ``swarm_v0`` (PettingZoo: one agent per UAV
chooses its own goal point, :mod:`surveil.envs.swarm_v0`), on scheme
``external`` of the core."""

from __future__ import annotations

from typing import Any

SCHEDULE_ID = "surveil/Schedule-v0"
SWARM_ID = "surveil/Swarm-v0"



def _swarm_is_pettingzoo(**kwargs: Any):
    import gymnasium

    raise gymnasium.error.Error(
        f"{SWARM_ID} is a PettingZoo environment, not a Gymnasium one: make it with "
        "`from surveil.envs import swarm_v0; swarm_v0.parallel_env(...)` (or swarm_v0.env() "
        f"for AEC, or surveil.envs.make({SWARM_ID!r}))"
    )


def register_envs() -> None:
    """Registers ``surveil/Schedule-v0`` with Gymnasium (done on ``import
    surveil``), and ``surveil/Swarm-v0`` as a pointer to where it is."""
    import gymnasium

    if SCHEDULE_ID not in gymnasium.registry:
        from .schedule import ScheduleEnv

        # The default scenario's bound, ceil(duration / min_leg_s); make()
        # sets that of the scenario it is given.
        gymnasium.register(
            id=SCHEDULE_ID,
            entry_point="surveil.envs.schedule:ScheduleEnv",
            max_episode_steps=ScheduleEnv().max_episode_steps,
        )
    if SWARM_ID not in gymnasium.registry:
        gymnasium.register(id=SWARM_ID, entry_point=_swarm_is_pettingzoo)


def make(env_id: str, **kwargs: Any):
    """Either environment by its id: ``surveil/Schedule-v0`` through
    ``gymnasium.make`` (its step limit that of the scenario given),
    ``surveil/Swarm-v0`` as a PettingZoo ``ParallelEnv``."""
    if env_id == SWARM_ID:
        from .swarm import SwarmEnv

        return SwarmEnv(**kwargs)
    if env_id == SCHEDULE_ID:
        import gymnasium

        from .schedule import ScheduleEnv

        register_envs()
        kw = {k: v for k, v in kwargs.items() if k != "max_episode_steps"}
        limit = kwargs.get("max_episode_steps")
        if limit is None:
            limit = ScheduleEnv(**{k: v for k, v in kw.items() if k != "render_mode"}).max_episode_steps
        return gymnasium.make(env_id, max_episode_steps=limit, **kw)
    raise ValueError(f"no surveil environment {env_id!r}: {SCHEDULE_ID} or {SWARM_ID}")
