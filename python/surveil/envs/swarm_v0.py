"""``swarm_v0``: :class:`~surveil.envs.swarm.SwarmEnv` made the way
PettingZoo's own environments are (after ``pistonball_v6``)::

    from surveil.envs import swarm_v0
    par = swarm_v0.parallel_env(scenario="paper-two-obstacles")  # ParallelEnv
    aec = swarm_v0.env()        # AEC, through parallel_to_aec, order enforced
    raw = swarm_v0.raw_env()    # AEC without the order-enforcing wrapper

Every keyword goes to :class:`~surveil.envs.swarm.SwarmEnv`.
"""

from __future__ import annotations

from typing import Any

from pettingzoo.utils import wrappers
from pettingzoo.utils.conversions import parallel_to_aec_wrapper

from .swarm import SwarmEnv

__all__ = ["env", "parallel_env", "raw_env", "SwarmEnv"]


def parallel_env(**kwargs: Any) -> SwarmEnv:
    """The environment as a PettingZoo ``ParallelEnv`` (its native form)."""
    return SwarmEnv(**kwargs)


def raw_env(**kwargs: Any):
    """The environment as an AEC env (PettingZoo's ``parallel_to_aec``
    conversion), without wrappers."""
    return parallel_to_aec_wrapper(SwarmEnv(**kwargs))


def env(**kwargs: Any):
    """The environment as an AEC env, actions clipped into their Box and the
    call order enforced, as PettingZoo's own ``env()`` are."""
    e = raw_env(**kwargs)
    e = wrappers.ClipOutOfBoundsWrapper(e)
    return wrappers.OrderEnforcingWrapper(e)
