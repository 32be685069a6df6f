"""Planar motion from A (a homography with K = I): eqaudit's planar_motion (C single call,
C batch, NumPy batch) against cv2.decomposeHomographyMat, poselib.motion_from_homography and
np.linalg.svd alone, on the same random physically valid instances (bench/instances.py).

    python bench/decomposition.py [-n 20000] [--repeat 5]

The C batch is timed in each variant of its vector path that runs on this CPU (codegen/simd.py:
portable C99, AVX2, AVX-512F; EQ_ISA_NONE = every lane by the single-call code) and the run
reports the hardware bound: the bytes a batch moves per matrix (in, out, status) over the copy
bandwidth measured in the same run.

Per solver: ns per matrix, the speed-up against batched np.linalg.svd and against PoseLib's
per-call Python function (ratios > 1: faster than that peer), and the accuracy against the
ground truth: the error of an instance is the smallest over the returned solutions of
max(|R - R*|, |t - t*|, |n - n*|) (entries; t = Δ/d, |n| = 1); solutions returned per
instance, physically valid ones (the plane's point on the optical axis in front of the
camera at t1 and t2), truth found (error < 1e-8).  Writes bench/results/decomposition.json.
"""
from __future__ import annotations

import argparse
import os
import time

import numpy as np

from common import c_ns, distribution, per_item_ns, peers, table, write
from eqaudit.codegen import simd
from eqaudit.codegen.bindings import library, numpy_solvers
from eqaudit.codegen.verify import FOUND
from instances import Motions, motions

TOL = 1e-12  # planar_motion's multiplicity tolerance (the header's suggested default)


ISA_NONE = -1


def isa_name(isa: int) -> str:
    return "single-call code" if isa == ISA_NONE else f"{list(simd.VARIANTS)[isa]} variant"


def ours(m: Motions, lang: str, batch: bool = True, tol: float = TOL, isa: int | None = None):
    """(solutions (N, 2, 15) as R, t, n; counts (N,)) from planar_motion with npts = 0 (the C batch
    in variant ``isa`` if given)."""
    X = np.c_[m.A.reshape(-1, 9), np.full(len(m.A), tol)]
    mod = library() if lang == "C" else numpy_solvers()
    if isa is not None:
        out, st = mod.planar_motion_isa(isa, X, 0)
    elif batch:
        out, st = mod.planar_motion(X, 0)
    else:
        res = [mod.planar_motion(x, 0) for x in X]
        out, st = np.array([o for o, _ in res]), np.array([s for _, s in res])
    return out.reshape(-1, 2, 16)[:, :, :15], np.maximum(st, 0)


def from_list(per_instance) -> tuple[np.ndarray, np.ndarray]:
    """Peers' solution lists [(R, t, n), ...] per instance -> (N, S, 15) and counts."""
    S = max(1, max(len(s) for s in per_instance))
    out = np.full((len(per_instance), S, 15), np.nan)
    for i, sols in enumerate(per_instance):
        for j, (R, t, n) in enumerate(sols):
            out[i, j] = np.r_[np.ravel(R), np.ravel(t), np.ravel(n)]
    return out, np.array([len(s) for s in per_instance])


def opencv(cv2, m: Motions):
    K = np.eye(3)
    return from_list([list(zip(*cv2.decomposeHomographyMat(H, K)[1:])) for H in m.A])


def poselib_(poselib, m: Motions):
    res = []
    for H in m.A:
        poses, normals = poselib.motion_from_homography(H)
        res.append([(p.R, p.t, nv) for p, nv in zip(poses, normals)])
    return from_list(res)


def accuracy(m: Motions, sols: np.ndarray, counts: np.ndarray) -> dict:
    """Error distribution, solutions returned / valid per instance, fraction with the truth."""
    truth = np.c_[m.R.reshape(-1, 9), m.t, m.n]
    err = np.abs(sols - truth[:, None, :]).max(axis=-1)
    live = np.arange(sols.shape[1])[None, :] < counts[:, None]
    err = np.where(live & np.isfinite(err), err, np.inf).min(axis=1)
    R, t, n = sols[..., :9].reshape(*sols.shape[:2], 3, 3), sols[..., 9:12], sols[..., 12:15]
    with np.errstate(invalid="ignore", divide="ignore"):
        x0 = np.zeros_like(n)
        x0[..., 2] = 1.0 / n[..., 2]
        z2 = np.einsum("nsij,nsj->nsi", R, x0)[..., 2] + t[..., 2]
        valid = live & (n[..., 2] > 0) & (z2 > 0)
    return {**distribution(err), "solutions": float(counts.mean()), "valid": float(valid.sum(axis=1).mean()),
            "found": float((err < FOUND).mean())}


def floor(m: Motions, dps: int = 30) -> tuple[np.ndarray, np.ndarray]:
    """The exact decomposition of the float64 A (its SVD at ``dps`` digits and Theorem II's formulas
    of :mod:`eqaudit.derivations.th2.theorems`, normalised like planar_motion): solutions
    (N, 2, 15) and counts.  Its error against the ground truth is the floor set by rounding A to
    float64, below which no double-precision solver can go (near the Theorem I fold, where the
    two solutions merge, it grows like eps / sqrt(gap))."""
    import mpmath
    import sympy as sp
    from eqaudit.derivations.th2 import theorems as d
    args = (*d.lam, d.s, *d.U, *d.V)
    fns = [sp.lambdify(args, [*sol["R"], *sol["delta"], *sol["normal"]], "mpmath", cse=True)
           for sol in d.theorem2_solutions(scale=1)]
    out = np.full((len(m.A), 2, 15), np.nan)
    with mpmath.workdps(dps):
        for i, A in enumerate(m.A):
            U, S, Vt = mpmath.svd_r(mpmath.matrix(A.tolist()))
            sgn = mpmath.sign(mpmath.det(U) * mpmath.det(Vt))
            vals = (*[S[j] for j in range(3)], sgn, *[U[r, c] for r in range(3) for c in range(3)],
                    *[Vt[c, r] for r in range(3) for c in range(3)])
            for j, f in enumerate(fns):
                o = f(*vals)
                nv = o[12:15]
                nn = mpmath.sqrt(sum(v * v for v in nv)) * (1 if nv[2] >= 0 else -1)
                out[i, j] = [float(v) for v in o[:9]] + [float(v * nn) for v in o[9:12]] + [float(v / nn) for v in nv]
    return out, np.full(len(m.A), 2)


def copy_bound(n: int, repeat: int) -> dict:
    """The memory bound of a batch: bytes per matrix (10 doubles in, 32 out, a 4-byte status) over
    the copy bandwidth (read + write) of a buffer of that size, measured now."""
    per = (10 + 32) * 8 + 4
    src = np.ones(per * n // 8)
    dst = np.empty_like(src)
    best = min(_timed(lambda: np.copyto(dst, src)) for _ in range(repeat))
    bandwidth = 2 * src.nbytes / best
    return {"bytes_per_matrix": per, "copy_GBps": bandwidth / 1e9, "ns": per / bandwidth * 1e9}


def _timed(f) -> float:
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=20000)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    m = motions(a.n, seed=6)
    lib, npm, p = library(), numpy_solvers(), peers()
    X = np.c_[m.A.reshape(-1, 9), np.full(a.n, TOL)]
    rows1 = list(X)
    timers = {
        "eqaudit C batch": lambda: lib.planar_motion(X, 0),
        "eqaudit C single call": lambda: [lib.planar_motion(x, 0) for x in rows1],
        "eqaudit NumPy batch": lambda: npm.planar_motion(X, 0),
        "np.linalg.svd batch (N,3,3)": lambda: np.linalg.svd(m.A),
        "np.linalg.svd per call": lambda: [np.linalg.svd(H) for H in m.A],
    }
    solutions = {"eqaudit C batch": ours(m, "C"), "eqaudit C single call": ours(m, "C", batch=False),
                 "eqaudit NumPy batch": ours(m, "NumPy")}
    best = lib.eq_batch_isa()
    isas = [ISA_NONE, *range(best + 1)]
    for isa in isas:
        k = f"eqaudit C batch, {isa_name(isa)}"
        timers[k] = lambda isa=isa: lib.planar_motion_isa(isa, X, 0)
        solutions[k] = ours(m, "C", isa=isa)
    print(f"the floor: the exact decomposition of each float64 A at 30 digits ({a.n} SVDs in mpmath) ...")
    solutions["floor: exact decomposition of the float64 A"] = floor(m)
    if "cv2" in p:
        K = np.eye(3)
        timers["cv2.decomposeHomographyMat"] = lambda: [p["cv2"].decomposeHomographyMat(H, K) for H in m.A]
        solutions["cv2.decomposeHomographyMat"] = opencv(p["cv2"], m)
    if "poselib" in p:
        timers["poselib.motion_from_homography"] = lambda: [p["poselib"].motion_from_homography(H) for H in m.A]
        solutions["poselib.motion_from_homography"] = poselib_(p["poselib"], m)
    ns = {k: per_item_ns(f, a.n, a.repeat) for k, f in timers.items()}
    in_c = c_ns("motion", X, repeat=a.repeat)
    if in_c is not None:
        ns["eqaudit C batch (timed in C, no Python)"] = in_c
        for isa in isas:
            ns[f"eqaudit C batch, {isa_name(isa)}, timed in C"] = c_ns("motion", X, repeat=a.repeat, isa=isa)
        ns["eq_svd3 alone, one call per matrix (timed in C)"] = c_ns("svd", X, repeat=a.repeat)
    svd, pl = ns["np.linalg.svd batch (N,3,3)"], ns.get("poselib.motion_from_homography")
    rows = []
    for k, t in ns.items():
        r = {"solver": k, "ns": t, "x_svd": svd / t, "x_poselib": pl / t if pl else None}
        if k in solutions:
            r.update(accuracy(m, *solutions[k]))
        rows.append(r)
    k = "floor: exact decomposition of the float64 A"
    rows.append({"solver": k, "ns": None, "x_svd": None, "x_poselib": None, **accuracy(m, *solutions[k])})
    bound = copy_bound(a.n, a.repeat)
    rows.append({"solver": f"hardware bound: {bound['bytes_per_matrix']} B per matrix / copy bandwidth "
                           f"{bound['copy_GBps']:.1f} GB/s", "ns": bound["ns"], "x_svd": svd / bound["ns"],
                 "x_poselib": pl / bound["ns"] if pl else None})
    print(table(rows, [("solver", "solver", ""), ("x_svd", "× svd batch", ".2f"), ("x_poselib", "× PoseLib", ".2f"),
                       ("ns", "ns/matrix", ".0f"), ("median", "err median", ".1e"), ("p99", "err p99", ".1e"),
                       ("max", "err max", ".1e"), ("solutions", "sols", ".2f"), ("valid", "valid", ".2f"),
                       ("found", "found", ".4f")],
                title=f"planar motion from A, {a.n} instances (speed-ups > 1: faster than that peer)"))
    load = os.getloadavg()[0]
    print(f"vector variants run: {', '.join(isa_name(i) for i in isas)} (dispatcher: {isa_name(best)}); "
          f"load average {load:.1f} on {os.cpu_count()} cores")
    print("written to", write("decomposition", {"n": a.n, "tol": TOL, "rows": rows, "hardware_bound": bound,
                                                "variants_run": [isa_name(i) for i in isas],
                                                "dispatched": isa_name(best), "load_average": load}))


if __name__ == "__main__":
    main()
