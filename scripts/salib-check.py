#!/usr/bin/env python3
"""scripts/salib-check.py DIR: recomputes `surveil sensitivity`'s screening
with SALib from the same design and outputs (DIR/design.csv, DIR/outputs.csv)
and compares mu* and sigma with DIR/sensitivity.csv. Exits 1 on a mismatch.
Needs numpy and SALib (a virtual environment; see .ci/run)."""
import csv
import sys

import numpy as np
from SALib.analyze import morris


def main(out):
    with open(f"{out}/design.csv") as f:
        rows = list(csv.DictReader(f))
    units = [c for c in rows[0] if c.endswith("_unit")]
    names = [c[: -len("_unit")] for c in units]
    x = np.array([[float(r[c]) for c in units] for r in rows])
    with open(f"{out}/outputs.csv") as f:
        outputs = list(csv.DictReader(f))
    with open(f"{out}/sensitivity.csv") as f:
        ours = {(r["metric"], r["parameter"]): r for r in csv.DictReader(f)}
    problem = {"num_vars": len(names), "names": names, "bounds": [[0.0, 1.0]] * len(names)}
    bad = 0
    for metric in [c for c in outputs[0] if c != "point"]:
        y = np.array([float(r[metric]) for r in outputs])
        # The grid's levels from the design: p with step 1/(p-1).
        step = min(d for d in np.diff(np.unique(np.round(x, 9))) if d > 0)
        p = int(round(1 / step)) + 1
        res = morris.analyze(problem, x, y, num_levels=p, print_to_console=False)
        for i, name in enumerate(names):
            mine = ours[(metric, name)]
            for key, theirs in [("μ*", res["mu_star"][i]), ("σ", res["sigma"][i])]:
                got = float(mine[key])
                tol = 1e-3 * max(1.0, abs(theirs))
                if abs(got - theirs) > tol:
                    bad += 1
                    print(f"{metric} / {name}: {key} {got} here, {theirs} in SALib")
    total = 2 * len(names) * (len(outputs[0]) - 1)
    print(f"salib-check: {total - bad} passed, {bad} failed")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
