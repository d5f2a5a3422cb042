"""An example policy: at each decision, send the swarm to the side whose
band of the age map is oldest, at the oldest third of it.

It flies the article's two layouts over 5 seeds and prints a table of the
mean age (time average), the 95th percentile of the revisit gaps and the
final coverage, against the article's three schemes (to-and-fro, quarter,
composite), and the same rule built into the core as the scheme
``age-seeking``, its twin.

    python python/examples/age_greedy.py [--seeds 5] [--duration 4800] [--csv out.csv]

The rule (docs/MODEL.md §4b): a side's band is the cells within a quarter of
the ROI's extent across it, cut into three segments along it. A decision
comes when the swarm's centroid arrives within the arrival distance of the
target side, or the leg has lasted τ_tf; the next target is the side (other
than the current one) whose band has the greatest mean age, at the centre
of its oldest segment. The first leg crosses to the far side's midpoint.
"""

from __future__ import annotations

import argparse
import statistics
import sys

import numpy as np

import surveil

LAYOUTS = ("paper-two-obstacles", "paper-five-obstacles")
SCHEMES = ("to-and-fro", "quarter", "composite", "age-seeking")
COLUMNS = (
    ("age_mean_time_avg_s", "mean age (s)"),
    ("revisit_gap_p95_s", "revisit gap p95 (s)"),
    ("coverage_final", "coverage"),
)
BAND_DEPTH = 0.25
SEGMENTS = 3


def ccw_next(side: str) -> str:
    return surveil.SIDES[(surveil.SIDES.index(side) + 1) % 4]


def along(side: str, x, y, w: float, h: float):
    """Fraction along the side, counter-clockwise (as ``set_goal_on_side``)."""
    return {
        "south": x / w,
        "east": y / h,
        "north": (w - x) / w,
        "west": (h - y) / h,
    }[side]


def depth(side: str, x, y, w: float, h: float):
    """Distance from the side, into the ROI."""
    return {"south": y, "east": w - x, "north": h - y, "west": x}[side]


def choose(sim: surveil.Simulation, current: str) -> tuple[str, float]:
    """The oldest band's side (not ``current``) and its oldest third."""
    ages = sim.ages()
    w, h = sim.scenario.roi
    cell = sim.scenario.cell
    ny, nx = ages.shape
    x = (np.arange(nx) + 0.5) * cell
    y = (np.arange(ny) + 0.5) * cell
    X, Y = np.meshgrid(x, y)
    ok = ~np.isnan(ages)
    best = None
    side = ccw_next(current)
    for _ in range(3):
        across = h if side in ("south", "north") else w
        band = ok & (depth(side, X, Y, w, h) < BAND_DEPTH * across)
        if band.any():
            mean = ages[band].mean()
            if best is None or mean > best[0]:
                seg = np.minimum((np.clip(along(side, X, Y, w, h), 0, 1) * SEGMENTS).astype(int), SEGMENTS - 1)
                thirds = [ages[band & (seg == k)] for k in range(SEGMENTS)]
                means = [t.mean() if t.size else -np.inf for t in thirds]
                k = int(np.argmax(means))
                best = (mean, side, (k + 0.5) / SEGMENTS)
        side = ccw_next(side)
    if best is None:
        return ccw_next(current), 0.5
    return best[1], best[2]


def fly_age_greedy(scenario: surveil.Scenario, seed: int) -> dict:
    """One run of the policy under scheme ``external``; its metrics."""
    sim = surveil.Simulation(scenario.replace(scheme="external"), seed=seed)
    tf, _ = sim.scenario.intervals
    side = surveil.SIDES[(surveil.SIDES.index(sim.scenario.entry) + 2) % 4]
    at = 0.5
    while not sim.finished:
        sim.set_goal_on_side(side, at)
        sim.fly_leg(tf)
        side, at = choose(sim, side)
    return sim.metrics()


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seeds", type=int, default=5, help="seeds 1..N (default 5)")
    p.add_argument("--duration", type=float, default=None, help="simulated seconds (default: the layouts' 4800)")
    p.add_argument("--csv", help="also write every run's row as CSV (needs pandas)")
    a = p.parse_args(argv)
    if a.seeds < 1:
        p.error("--seeds must be at least 1")
    seeds = list(range(1, a.seeds + 1))
    grid = {"scenarios": list(LAYOUTS), "schemes": list(SCHEMES), "seeds": seeds}
    if a.duration is not None:
        grid["duration"] = a.duration
    rows = [dict(r, policy=r["scheme"]) for r in surveil.sweep(grid)]
    for layout in LAYOUTS:
        sc = surveil.Scenario(layout, duration=a.duration)
        for s in seeds:
            m = fly_age_greedy(sc, s)
            rows.append(dict(m, policy="age-greedy (Python)", scenario=layout))
    policies = list(SCHEMES[:3]) + ["age-greedy (Python)", "age-seeking"]
    head = ["layout", "policy"] + [h for _, h in COLUMNS] + ["collisions"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for layout in LAYOUTS:
        for pol in policies:
            runs = [r for r in rows if r["scenario"] == layout and r["policy"] == pol]
            cells = []
            for key, _ in COLUMNS:
                v = [r[key] for r in runs]
                m = statistics.fmean(v)
                sd = statistics.stdev(v) if len(v) > 1 else 0.0
                cells.append(f"{m:.3f} ± {sd:.3f}" if key == "coverage_final" else f"{m:.0f} ± {sd:.0f}")
            coll = sum(r["collisions"] for r in runs)
            print(f"| {layout} | {pol} | " + " | ".join(cells) + f" | {coll} |")
    print(f"\n{len(seeds)} seeds per row (mean ± sd); mean age: the time average of the map's mean age.")
    if a.csv:
        import pandas as pd

        pd.DataFrame(rows).drop(columns=["incidents", "phases", "events", "turns_90_per_uav", "turns_180_per_uav"], errors="ignore").to_csv(a.csv, index=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
