"""The environments: ``surveil/Schedule-v0`` (Gymnasium: one agent chooses
the swarm's next goal) and ``surveil/Swarm-v0`` (PettingZoo: one agent per
UAV chooses its own goal point), on scheme ``external`` of the core."""

from __future__ import annotations

from typing import Any

SCHEDULE_ID = "surveil/Schedule-v0"
SWARM_ID = "surveil/Swarm-v0"


def register_envs() -> None:
    """Registers ``surveil/Schedule-v0`` with Gymnasium (done on ``import surveil``)."""
    import gymnasium

    if SCHEDULE_ID not in gymnasium.registry:
        gymnasium.register(id=SCHEDULE_ID, entry_point="surveil.envs.schedule:ScheduleEnv")


def make(env_id: str, **kwargs: Any):
    """Either environment by its id: ``surveil/Schedule-v0`` through
    ``gymnasium.make``, ``surveil/Swarm-v0`` as a PettingZoo ``ParallelEnv``."""
    if env_id == SWARM_ID:
        from .swarm import SwarmEnv

        return SwarmEnv(**kwargs)
    if env_id == SCHEDULE_ID:
        import gymnasium

        register_envs()
        return gymnasium.make(env_id, **kwargs)
    raise ValueError(f"no surveil environment {env_id!r}: {SCHEDULE_ID} or {SWARM_ID}")
