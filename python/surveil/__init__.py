"""surveil from Python: a UAV swarm's persistent surveillance under an
alterable artificial potential field, on the same core as the ``surveil``
command line (no viewer is compiled in).

>>> import surveil
>>> sim = surveil.Simulation(surveil.Scenario("paper-two-obstacles", duration=60))
>>> sim.step(600)
600
>>> sim.state().shape
(6, 4)

``Scenario`` reads a built-in name, a TOML file or a dict, with the CLI's
overrides and messages; ``Simulation`` steps it with the GIL released;
``sweep`` flies a grid on threads; ``read_runs`` reads a sweep's JSON lines.
With the ``gym`` extra, ``gymnasium.make("surveil/Schedule-v0")`` (registered
on import); with the ``pettingzoo`` extra, ``surveil.envs.swarm_v0``.
"""

from __future__ import annotations

import importlib.util
import json
import os
from typing import Any, Iterable, Union

from ._core import (
    ActionLogError,
    Scenario,
    ScenarioError,
    Simulation,
    SteerError,
    __version__,
    builtin_names,
    replay_json,
    sweep_json,
)

__all__ = [
    "ActionLogError",
    "Scenario",
    "ScenarioError",
    "Simulation",
    "SteerError",
    "SIDES",
    "builtin_names",
    "read_runs",
    "replay",
    "sweep",
    "__version__",
]

#: The ROI's sides, in the order of the environments' ``side`` action.
SIDES = ("south", "east", "north", "west")


def _frame(rows: list, as_frame: bool):
    if not as_frame:
        return rows
    try:
        import pandas as pd
    except ImportError as e:  # pragma: no cover - depends on the extra
        raise ImportError("as_frame=True needs pandas: pip install './python[pandas]'") from e
    return pd.DataFrame(rows)


def sweep(grid: Union[dict, str, os.PathLike], threads: int = 0, as_frame: bool = False):
    """Flies every run of a sweep grid on ``threads`` threads (0: one per
    core) and returns one dict of metrics per run, in grid order (the keys of
    ``surveil sweep``'s JSON lines), or a pandas DataFrame with ``as_frame``.

    ``grid`` is a dict of the sweep file's keys (``scenarios``, ``schemes``,
    ``uavs``, ``speeds``, ``rc``, ``seeds``, ``duration``, ``params``) or the
    path of a sweep file (TOML)."""
    if not isinstance(grid, dict):
        import tomllib  # Python 3.11+; a dict works on any version

        with open(grid, "rb") as f:
            grid = tomllib.load(f)
    lines = sweep_json(json.dumps(grid), threads)
    return _frame([json.loads(line) for line in lines], as_frame)


def read_runs(path: Union[str, os.PathLike], as_frame: bool = False):
    """Reads a sweep's (or ``compare --metrics``') JSON lines: a list of
    dicts, or a pandas DataFrame with ``as_frame``."""
    with open(path, encoding="utf-8") as f:
        rows = [json.loads(line) for line in f if line.strip()]
    return _frame(rows, as_frame)


def replay(log: Union[str, os.PathLike]) -> dict:
    """Flies an action log (a path, or its text) again and returns its
    metrics, as ``surveil replay LOG --no-viz`` would."""
    text = str(log)
    if "\n" not in text and os.path.exists(text):
        with open(text, encoding="utf-8") as f:
            text = f.read()
    return replay_json(text)


if importlib.util.find_spec("gymnasium") is not None:
    from .envs import register_envs as _register

    _register()
