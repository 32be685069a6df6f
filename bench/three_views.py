"""The motion from three views (Tsai & Huang, Part III, Section IV): eqaudit's planar_three_views
(C batch, C one ctypes call per instance, NumPy batch) on the same random scenes (codegen/verify.py's
50-digit three-view scenes, 4 points), against batched np.linalg.svd of the two matrices A21, A23
each instance decomposes (the yardstick of bench/decomposition.py; no peer solves this problem).

    python bench/three_views.py [-n 5000] [--repeat 5]

Per solver: ns per instance, the speed-up against the yardstick and against the C calls one at a
time from Python (their ctypes overhead included; ratios > 1: faster), and the error against the
50-digit truth (relative, entries of R21, t21, R23, t23, n). Writes bench/results/three_views.json.
"""
from __future__ import annotations

import argparse

import numpy as np

from common import distribution, per_item_ns, table, write
from eqaudit.codegen.bindings import library, numpy_solvers
from eqaudit.codegen.verify import errors, planar_three_views_cases

NPTS = 4


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-n", type=int, default=5000)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    print(f"{a.n} random three-view scenes at 50 digits ...")
    cases = planar_three_views_cases(a.n, "bench", NPTS)
    X = np.ascontiguousarray(cases.inputs)
    lib, npm = library(), numpy_solvers()
    A = np.concatenate([np.linalg.inv(X[:, :9].reshape(-1, 3, 3)), X[:, 9:18].reshape(-1, 3, 3)])
    solvers = {
        "eqaudit C batch": lambda: lib.planar_three_views(X, NPTS),
        "eqaudit C, one ctypes call per instance": lambda: [lib.planar_three_views(x, NPTS) for x in X],
        "eqaudit NumPy batch": lambda: npm.planar_three_views(X, NPTS),
    }
    ns = {name: per_item_ns(fn, a.n, a.repeat if "ctypes" not in name else 1) for name, fn in solvers.items()}
    ns_svd = per_item_ns(lambda: np.linalg.svd(A), a.n, a.repeat)
    rows = []
    for name, fn in solvers.items():
        res = fn()
        out, st = (np.array([o for o, _ in res]), np.array([s for _, s in res])) if isinstance(res, list) else res
        rows.append({"solver": name, "ns": ns[name], "x_svd": ns_svd / ns[name],
                     "x_single": ns["eqaudit C, one ctypes call per instance"] / ns[name],
                     **distribution(errors(cases, out, st)), "solved": float((st == 1).mean())})
    rows.append({"solver": "np.linalg.svd batch of A21, A23 (2N, 3, 3)", "ns": ns_svd, "x_svd": 1.0,
                 "x_single": ns["eqaudit C, one ctypes call per instance"] / ns_svd})
    cols = [("solver", "solver", "s"), ("x_svd", "× svd batch", ".2f"), ("x_single", "× one call", ".2f"),
            ("ns", "ns/instance", ".0f"), ("median", "err median", ".1e"), ("p99", "err p99", ".1e"),
            ("max", "err max", ".1e"), ("solved", "solved", ".4f")]
    print(table(rows, cols, f"motion from three views, {a.n} instances, {NPTS} points"))
    print(f"written to {write('three_views', {'n': a.n, 'npts': NPTS, 'rows': rows})}")


if __name__ == "__main__":
    main()
