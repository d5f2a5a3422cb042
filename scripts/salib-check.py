#!/usr/bin/env python3
"""scripts/salib-check.py DIR: recomputes `surveil sensitivity`'s results
with SALib from the same design and outputs (DIR/design.csv,
DIR/outputs.csv) and compares them with DIR/sensitivity.csv. Exits 1 on a
mismatch.

- Morris: mu* and sigma against SALib's morris.analyze (1e-3 relative).
- Sobol: S1 and ST against SALib's sobol.analyze (no second order) on the
  same outputs in Saltelli's layout, to 1e-6; the bootstrap half-widths
  S1_conf and ST_conf are drawn from other random numbers here and there, so
  they must agree within 30 % (the spread of a 1,000-draw bootstrap's
  deviation is about 2 %), where either is above 0.01.

Needs numpy and SALib (a virtual environment; see .ci/run)."""
import csv
import sys

import numpy as np
from SALib.analyze import morris, sobol


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main(out):
    rows = read(f"{out}/design.csv")
    units = [c for c in rows[0] if c.endswith("_unit")]
    names = [c[: -len("_unit")] for c in units]
    x = np.array([[float(r[c]) for c in units] for r in rows])
    outputs = read(f"{out}/outputs.csv")
    ours = {(r["metric"], r["parameter"]): r for r in read(f"{out}/sensitivity.csv")}
    is_sobol = "S1" in next(iter(ours.values()))
    problem = {"num_vars": len(names), "names": names, "bounds": [[0.0, 1.0]] * len(names)}
    bad = checked = 0
    for metric in [c for c in outputs[0] if c != "point"]:
        y = np.array([float(r[metric]) for r in outputs])
        if is_sobol:
            res = sobol.analyze(problem, y, calc_second_order=False, num_resamples=1000, seed=1)
            checks = [("S1", "S1", 1e-6, None), ("ST", "ST", 1e-6, None),
                      ("S1_conf", "S1_conf", None, 0.3), ("ST_conf", "ST_conf", None, 0.3)]
        else:
            # The grid's levels from the design: p with step 1/(p-1).
            step = min(d for d in np.diff(np.unique(np.round(x, 9))) if d > 0)
            p = int(round(1 / step)) + 1
            res = morris.analyze(problem, x, y, num_levels=p, print_to_console=False)
            checks = [("μ*", "mu_star", "rel", None), ("σ", "sigma", "rel", None)]
        for i, name in enumerate(names):
            mine = ours[(metric, name)]
            for key, theirs_key, abs_tol, rel in checks:
                got, theirs = float(mine[key]), float(res[theirs_key][i])
                if rel is not None:
                    if max(got, theirs) <= 0.01:
                        continue
                    ok = abs(got - theirs) <= rel * max(got, theirs)
                elif abs_tol == "rel":
                    ok = abs(got - theirs) <= 1e-3 * max(1.0, abs(theirs))
                else:
                    ok = abs(got - theirs) <= abs_tol
                checked += 1
                if not ok:
                    bad += 1
                    print(f"{metric} / {name}: {key} {got} here, {theirs} in SALib")
    print(f"salib-check ({'sobol' if is_sobol else 'morris'}): {checked - bad} passed, {bad} failed")
    return 1 if bad or checked == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
