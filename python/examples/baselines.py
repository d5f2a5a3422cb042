"""The baselines of ``surveil/Schedule-v0``: random actions, the article's
schemes (to-and-fro, quarter, composite), age-seeking, the planned patterns
(loop, lawnmower: docs/MODEL.md §4d), and a policy learned
here with numpy alone (the cross-entropy method over the weights of three
features), each flown from the same drawn starts on held-out seeds, on both
of the article's layouts, under the default profile. Writes the section
"Baselines" of docs/LEARNING.md:

    python python/examples/baselines.py --markdown docs/LEARNING.md [--seeds 10]

Each cell is mean ± sd over the held-out seeds of the run's time-averaged
mean age (s), its ratio to the least any strategy could reach on the
distances flown (docs/MODEL.md §9c), final coverage, and 95th-percentile
revisit gap (s). A scheme
flies the scenario the env drew for that seed (its starts and run seed),
under the scheme instead of the agent.
"""

from __future__ import annotations

import argparse
import datetime
import re
import sys
import time
from pathlib import Path

import numpy as np

import surveil
from surveil import SIDES
from surveil.envs.schedule import ScheduleEnv

LAYOUTS = ("paper-two-obstacles", "paper-five-obstacles")
SCHEMES = ("to-and-fro", "quarter", "composite", "age-seeking", "loop", "lawnmower")
METRICS = (
    ("age_mean_time_avg_s", "time-averaged mean age (s)", "{:.0f}"),
    ("age_vs_bound", "mean age / bound", "{:.2f}"),
    ("coverage_final", "coverage", "{:.3f}"),
    ("revisit_gap_p95_s", "p95 revisit gap (s)", "{:.0f}"),
)
HELD_OUT = 1000  # held-out seeds are HELD_OUT + 1, …; training seeds 1, 2, …
HEADING = "## Baselines"


class FeaturePolicy:
    """Picks the action whose leg looks best: for each of the env's targets
    T (a side and a position) and the swarm's centroid C, the blocks within a
    quarter of the ROI of the segment C→T give the mean age and the mean
    never-seen fraction the leg would sweep, and |T - C| its length; the
    score is ``w · (age, unseen, -length)``, the largest wins."""

    def __init__(self, env: ScheduleEnv, w):
        self.w = np.asarray(w, dtype=np.float64)
        k, p = env.grid, env.positions
        self.k, self.n = k, env.n
        c = (np.arange(k) + 0.5) / k
        self.centres = np.stack(np.meshgrid(c, c), axis=-1).reshape(-1, 2)  # (k·k, 2), row 0 at y = 0
        along = (np.arange(p) + 0.5) / p
        points = {"south": lambda a: (a, 0.0), "east": lambda a: (1.0, a),
                  "north": lambda a: (1.0 - a, 1.0), "west": lambda a: (0.0, 1.0 - a)}
        self.targets = np.array([points[s](a) for s in SIDES for a in along])

    def features(self, obs: np.ndarray) -> np.ndarray:
        k, n = self.k, self.n
        ages = obs[7 : 7 + k * k]
        unseen = obs[7 + k * k : 7 + 2 * k * k]
        rows = obs[7 + 2 * k * k :].reshape(n, 6)
        alive = rows[:, 5] > 0
        c = rows[alive, :2].mean(axis=0) if alive.any() else np.array([0.5, 0.5])
        d = self.targets - c  # (A, 2)
        length = np.hypot(d[:, 0], d[:, 1])
        rel = self.centres[None, :, :] - c  # (1, B, 2)
        t = np.clip((rel * d[:, None, :]).sum(-1) / np.maximum(length**2, 1e-9)[:, None], 0.0, 1.0)
        gap = np.hypot(*(rel - t[..., None] * d[:, None, :]).transpose(2, 0, 1))  # (A, B)
        near = gap <= 0.25
        count = np.maximum(near.sum(1), 1)
        return np.stack([(near * ages).sum(1) / count, (near * unseen).sum(1) / count, -length], axis=1)

    def __call__(self, obs: np.ndarray) -> int:
        return int(np.argmax(self.features(obs) @ self.w))


def episode(env: ScheduleEnv, seed: int, policy) -> dict:
    """The metrics of one episode from ``seed`` under ``policy(obs)``
    (random actions from the seed when None)."""
    obs, _ = env.reset(seed=seed)
    env.action_space.seed(seed)
    truncated = False
    while not truncated:
        a = env.action_space.sample() if policy is None else policy(obs)
        obs, _, _, truncated, info = env.step(a)
    return info["metrics"]


def scheme_run(env: ScheduleEnv, seed: int, scheme: str) -> dict:
    """The metrics of ``scheme`` flown from the starts and run seed the env draws for ``seed``."""
    _, info = env.reset(seed=seed)
    sim = surveil.Simulation(env.scenario.replace(scheme=scheme), seed=info["seed"])
    sim.step(sim.total_steps)
    return sim.metrics()


def train(envs: list, seeds: list, iterations: int, population: int, rng) -> tuple:
    """The cross-entropy method over the policy's three weights, each
    candidate judged by its mean time-averaged mean age on ``seeds`` of every
    layout; returns the best weights and the log of each iteration."""
    mean, sd = np.zeros(3), np.ones(3)
    best, best_score, log = mean, np.inf, []
    for it in range(iterations):
        cands = mean + sd * rng.standard_normal((population, 3))
        scores = np.array([
            np.mean([episode(env, s, FeaturePolicy(env, w))["age_mean_time_avg_s"] for env in envs for s in seeds])
            for w in cands
        ])
        elite = cands[np.argsort(scores)[: max(2, population // 4)]]
        mean, sd = elite.mean(0), elite.std(0) + 0.05
        if scores.min() < best_score:
            best, best_score = cands[np.argmin(scores)], float(scores.min())
        log.append(best_score)
        print(f"  iteration {it + 1}/{iterations}: best {best_score:.1f} s", file=sys.stderr)
    return best, log


def cell(values: list, fmt: str) -> str:
    v = np.asarray(values, dtype=np.float64)
    return f"{fmt.format(v.mean())} ± {fmt.format(v.std(ddof=1) if len(v) > 1 else 0.0)}"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--markdown", type=Path, help="write the section into this file (docs/LEARNING.md)")
    ap.add_argument("--seeds", type=int, default=10, help="held-out seeds per layout (default 10)")
    ap.add_argument("--train-seeds", type=int, default=2, help="training seeds per layout (default 2)")
    ap.add_argument("--iterations", type=int, default=6, help="cross-entropy iterations (default 6)")
    ap.add_argument("--population", type=int, default=12, help="candidates per iteration (default 12)")
    args = ap.parse_args()
    for name in ("seeds", "train_seeds", "iterations", "population"):
        if getattr(args, name) < (2 if name in ("seeds", "population") else 1):
            ap.error(f"--{name.replace('_', '-')} {getattr(args, name)}: too few")
    t0 = time.time()
    envs = {layout: ScheduleEnv(scenario=layout) for layout in LAYOUTS}
    print("training the feature policy (cross-entropy method) ...", file=sys.stderr)
    w, log = train(list(envs.values()), list(range(1, args.train_seeds + 1)), args.iterations,
                   args.population, np.random.default_rng(0))
    held = [HELD_OUT + s for s in range(1, args.seeds + 1)]
    rows = {}
    for layout, env in envs.items():
        print(f"evaluating on {layout} ...", file=sys.stderr)
        runs = {"random": [episode(env, s, None) for s in held]}
        for scheme in SCHEMES:
            runs[scheme] = [scheme_run(env, s, scheme) for s in held]
        runs["learned (features, CEM)"] = [episode(env, s, FeaturePolicy(env, w)) for s in held]
        rows[layout] = runs
    elapsed = time.time() - t0
    env = envs[LAYOUTS[0]]
    lines = [
        HEADING,
        "",
        f"Written by `python python/examples/baselines.py --markdown docs/LEARNING.md` on "
        f"{datetime.date.today().isoformat()} ({elapsed:.0f} s). Held-out seeds "
        f"{held[0]}–{held[-1]} ({len(held)} per layout; the learner trained on seeds 1–{args.train_seeds}), "
        f"the default profile, starts drawn from each seed, `min_leg_s` = {env.min_leg_s:.1f} s, "
        f"{env.positions} positions a side. Mean ± sd over the seeds.",
        "",
        f"The learned policy: three weights (age, never-seen, leg length) = "
        f"{', '.join(f'{x:.2f}' for x in w)}, by the cross-entropy method "
        f"({args.iterations} iterations of {args.population}; best training score by iteration: "
        f"{', '.join(f'{x:.0f}' for x in log)} s).",
        "",
    ]
    for layout, runs in rows.items():
        lines += [f"### {layout}", "", "| policy | " + " | ".join(m[1] for m in METRICS) + " |",
                  "|---|" + "---:|" * len(METRICS)]
        for policy, ms in runs.items():
            lines.append(f"| {policy} | " + " | ".join(cell([m[k] for m in ms], f) for k, _, f in METRICS) + " |")
        lines.append("")
    section = "\n".join(lines)
    print(section)
    if args.markdown:
        write_section(args.markdown, HEADING, section)


def write_section(path: Path, heading: str, section: str) -> None:
    """Replaces ``heading``'s section of ``path`` (to the next ``## ``), or appends it."""
    text = path.read_text() if path.exists() else ""
    pattern = re.compile(rf"^{re.escape(heading)}\n.*?(?=^## |\Z)", re.S | re.M)
    if pattern.search(text):
        text = pattern.sub(lambda _: section.rstrip() + "\n\n", text, count=1)
    else:
        text = text.rstrip() + "\n\n" + section.rstrip() + "\n"
    path.write_text(text.rstrip() + "\n")


if __name__ == "__main__":
    main()
