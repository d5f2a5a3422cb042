"""The Python environments' speed: writes the section "The Python
environments" of docs/PERFORMANCE.md (``surveil bench --markdown`` keeps it).

    python python/benches/envs.py [--markdown docs/PERFORMANCE.md] [--seconds 5] [--bin target/release/surveil]

- ``surveil/Swarm-v0``, 6 UAVs on paper-two-obstacles, a decision every
  simulated second (10 RK4 steps of 0.1 s): environment steps per second of
  wall time on one core, the policy's own time left out (its actions are
  made before the clock starts).
- ``surveil/Schedule-v0``: a whole 4800 s episode (reset to truncation, a
  leg per decision), against the same flight by the binary: the episode's
  action log replayed by ``surveil replay LOG --no-viz -q`` (the whole
  process, as ``surveil run --no-viz`` is timed). Best of 5 each.
"""

from __future__ import annotations

import argparse
import datetime
import os
import platform
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import surveil
from surveil.envs.schedule import ScheduleEnv
from surveil.envs.swarm import SwarmEnv

HEADING = "## The Python environments"
ROOT = Path(__file__).resolve().parents[2]


def machine() -> str:
    cpu = platform.processor() or "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def swarm_rate(seconds: float) -> tuple[float, int]:
    env = SwarmEnv(scenario=surveil.Scenario("paper-two-obstacles"), decision_s=1.0)
    env.reset(seed=1)
    rng = np.random.default_rng(1)
    actions = [
        {a: rng.random(2).astype(np.float32) for a in env.possible_agents} for _ in range(64)
    ]
    steps, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds:
        if not env.agents:
            env.reset(seed=steps)
        env.step(actions[steps % 64])
        steps += 1
    return steps / (time.perf_counter() - t0), steps


def schedule_episode(log: Path) -> float:
    env = ScheduleEnv(scenario=surveil.Scenario("paper-two-obstacles"))
    t0 = time.perf_counter()
    env.reset(seed=1)
    k, truncated = 0, False
    while not truncated:
        # Each side's midpoint in turn (Discrete: side · positions + the middle one).
        _, _, _, truncated, _ = env.step((k % 4) * env.positions + env.positions // 2)
        k += 1
    dt = time.perf_counter() - t0
    env.save_actions(log)
    return dt


def best(f, n=5) -> float:
    return min(f() for _ in range(n))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--markdown", help="replace (or add) the section in this file")
    p.add_argument("--seconds", type=float, default=5.0, help="wall seconds of Swarm-v0 steps (default 5)")
    p.add_argument("--bin", default=str(ROOT / "target" / "release" / "surveil"))
    a = p.parse_args(argv)
    rate, steps = swarm_rate(a.seconds)
    with tempfile.TemporaryDirectory() as d:
        log = Path(d) / "episode.jsonl"
        episode = best(lambda: schedule_episode(log))

        def replay() -> float:
            t0 = time.perf_counter()
            subprocess.run([a.bin, "replay", str(log), "--no-viz", "-q"], check=True, capture_output=True)
            return time.perf_counter() - t0

        binary = best(replay)
    ratio = episode / binary
    today = datetime.datetime.now(datetime.timezone.utc).date().isoformat()
    section = (
        f"{HEADING}\n\n"
        "`python python/benches/envs.py --markdown docs/PERFORMANCE.md` (in a virtual environment with "
        "`./python[all]` installed): `surveil/Swarm-v0` with 6 UAVs on paper-two-obstacles and a "
        "decision every simulated second (10 RK4 steps), stepped for "
        f"{a.seconds:g} s of wall time on one core, the policy's time left out; "
        "`surveil/Schedule-v0`'s 4800 s episode (reset to truncation) against the same flight "
        "by `surveil replay LOG --no-viz -q` (its action log; the whole process), best of 5.\n\n"
        f"Measured {today} on {machine()}.\n\n"
        "| measure | figure | target | met |\n|---|---:|---:|---|\n"
        f"| Swarm-v0 env steps per second ({steps} steps) | {rate:,.0f} | ≥ 5,000 | "
        f"{'yes' if rate >= 5000 else '**no**'} |\n"
        f"| Schedule-v0, 4800 s episode / `surveil replay --no-viz` | {episode:.3f} s / {binary:.3f} s "
        f"= {ratio:.2f}× | ≤ 1.2× | {'yes' if ratio <= 1.2 else '**no**'} |\n"
    )
    print(section)
    if a.markdown:
        path = Path(a.markdown)
        text = path.read_text() if path.exists() else ""
        pattern = re.compile(re.escape(HEADING) + r"\n.*?(?=\n## |\Z)", re.S)
        if pattern.search(text):
            text = pattern.sub(section.rstrip("\n"), text)
        else:
            text = text.rstrip("\n") + "\n\n" + section
        path.write_text(text if text.endswith("\n") else text + "\n")
        print(f"wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
