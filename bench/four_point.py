"""Four-point pure parameters (Tsai & Huang, Part III): eqaudit's planar_pure4 (C batch, C
single call, NumPy batch) against cv2.getPerspectiveTransform (float32 input only) and a
float64 8x8 np.linalg.solve batch, on the same quads.

    python bench/four_point.py [-n 5000]

Quads: four points in [-0.6, 0.6]^2 at t1 and their images under A of a random valid motion
(bench/instances.py), all in front of the camera at t2.  The truth is the exact solution of
the eight equations of Part III eq. (5) for these float64 points, solved at 50 digits with
mpmath, so the error measures the solver alone: max_i |a_i - a_i*| / max(1, |a_i*|).  The
nearly collinear quads move point 3 to the midpoint of points 1 and 2 plus ε (ε = 1e-4 ..
1e-10) perpendicular to their line, its image mapped by the same A.
Writes bench/results/four_point.json.
"""
from __future__ import annotations

import argparse

import mpmath
import numpy as np

from common import distribution, per_item_ns, peers, table, write
from eqaudit.codegen.bindings import library, numpy_solvers
from instances import motions

COLLINEAR = [1e-4, 1e-6, 1e-8, 1e-10]


def quads(count: int, seed: int = 4, eps: float | None = None) -> np.ndarray:
    """(count, 16) rows X, Y, X', Y' of four points (point 3 nearly collinear if ``eps``)."""
    rng = np.random.default_rng(seed)
    m = motions(count, seed=seed)
    rows = []
    for A in m.A:
        while True:
            P = rng.uniform(-0.6, 0.6, (4, 2))
            if eps is not None:
                d = P[1] - P[0]
                P[2] = 0.5 * (P[0] + P[1]) + eps * np.array([-d[1], d[0]]) / np.linalg.norm(d)
            h = np.c_[P, np.ones(4)] @ A.T
            if (h[:, 2] > 0.2).all():
                break
        rows.append(np.c_[P, h[:, :2] / h[:, 2:]].ravel())
    return np.array(rows)


def system(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The 8x8 systems M a = b of Part III eq. (5) for rows of X, Y, X', Y' (batched)."""
    p = x.reshape(*x.shape[:-1], 4, 4)
    X, Y, Xp, Yp = (p[..., i] for i in range(4))
    o, z = np.ones_like(X), np.zeros_like(X)
    r1 = np.stack([X, Y, o, z, z, z, -X * Xp, -Y * Xp], axis=-1)
    r2 = np.stack([z, z, z, X, Y, o, -X * Yp, -Y * Yp], axis=-1)
    M = np.stack([r1, r2], axis=-2).reshape(*x.shape[:-1], 8, 8)
    b = np.stack([Xp, Yp], axis=-1).reshape(*x.shape[:-1], 8)
    return M, b


def exact(x: np.ndarray) -> np.ndarray:
    """The exact a for each row (the float64 inputs taken as exact), at 50 digits."""
    M, b = system(x)
    out = []
    with mpmath.workdps(50):
        for Mi, bi in zip(M, b):
            out.append([float(v) for v in mpmath.lu_solve(mpmath.matrix(Mi.tolist()), mpmath.matrix(bi.tolist()))])
    return np.array(out)


def error(a: np.ndarray, truth: np.ndarray) -> np.ndarray:
    e = np.abs(a - truth) / np.maximum(1.0, np.abs(truth))
    return np.where(np.isfinite(e).all(axis=-1), e.max(axis=-1), np.inf)


def solvers(p: dict):
    """name -> function of the (N, 16) rows returning the (N, 8) pure parameters."""
    lib, npm = library(), numpy_solvers()

    def np_solve(x):
        M, b = system(x)
        return np.linalg.solve(M, b[..., None])[..., 0]

    out = {"eqaudit C batch": lambda x: lib.planar_pure4(x)[0],
           "eqaudit C single call": lambda x: np.array([lib.planar_pure4(r)[0] for r in x]),
           "eqaudit NumPy batch": lambda x: npm.planar_pure4(x)[0],
           "np.linalg.solve 8x8 batch (float64)": np_solve}
    if "cv2" in p:
        cv2 = p["cv2"]

        def opencv(x):
            q = x.reshape(-1, 4, 4).astype(np.float32)
            res = []
            for r in q:
                H = cv2.getPerspectiveTransform(np.ascontiguousarray(r[:, :2]), np.ascontiguousarray(r[:, 2:]))
                res.append(H.ravel()[:8] / H[2, 2])
            return np.array(res)
        out["cv2.getPerspectiveTransform (float32)"] = opencv
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=5000)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    x = quads(a.n)
    truth = exact(x)
    near = {e: quads(max(a.n // 10, 100), seed=5, eps=e) for e in COLLINEAR}
    near_truth = {e: exact(q) for e, q in near.items()}
    rows = []
    fns = solvers(peers())
    for name, f in fns.items():
        r = {"solver": name, "ns": per_item_ns(lambda: f(x), a.n, a.repeat), **distribution(error(f(x), truth))}
        for e, q in near.items():
            r[f"collinear {e:.0e} max"] = distribution(error(f(q), near_truth[e]))["max"]
        rows.append(r)
    ref = next((r["ns"] for r in rows if r["solver"].startswith("cv2")), None)
    for r in rows:
        r["x_opencv"] = ref / r["ns"] if ref else None
    print(table(rows, [("solver", "solver", ""), ("x_opencv", "× OpenCV", ".2f"), ("ns", "ns/quad", ".0f"),
                       ("median", "err median", ".1e"), ("p99", "err p99", ".1e"), ("max", "err max", ".1e")]
                + [(f"collinear {e:.0e} max", f"ε={e:.0e} max", ".1e") for e in COLLINEAR],
                title=f"four-point pure parameters, {a.n} quads (× OpenCV > 1: faster than OpenCV)"))
    print("written to", write("four_point", {"n": a.n, "rows": rows}))


if __name__ == "__main__":
    main()
