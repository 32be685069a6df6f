"""Small translations: planar motion from A as |t|/d sweeps 1e-1 .. 1e-8 (Part II, Theorems II
-> III), eqaudit's planar_motion (C batch, NumPy) against cv2.decomposeHomographyMat and
poselib.motion_from_homography on the same instances (bench/instances.py, |t| fixed).

    python bench/small_translation.py [-n 1000] [--tol 1e-9 1e-12]

Per |t|/d and solver: solutions returned (mean), and for the returned solution closest to
the truth the errors of R (max entry), of t/d (relative, max entry / |t|) and of n (max entry;
n is determined only to about eps / |t|); the maximum over the instances.  "both" is the
fraction of instances with two distinct physically valid solutions, one the truth
(R to 1e-12) and the other a decomposition of A (R orthonormal with det 1 to 1e-12,
|R + t n^T - A / σ_2(A)| <= 1e-12): the two solutions of Theorem II.
eqaudit runs with each multiplicity tolerance ``--tol`` (1e-12 is the header's suggested
default, 1e-9 the old one; below |t|/d ~ 1e-6 some relative singular gaps fall under 1e-9 and Theorem I's
single solution is used where Theorem II applies, with an error of the size of the gap).
Writes bench/results/small_translation.json.
"""
from __future__ import annotations

import argparse

import numpy as np

from common import peers, table, write
from decomposition import opencv, ours, poselib_
from instances import Motions, motions

SCALES = [1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8]
TIGHT = 1e-12


def assess(m: Motions, sols: np.ndarray, counts: np.ndarray) -> dict:
    N, S = sols.shape[:2]
    live = np.arange(S)[None, :] < counts[:, None]
    R, t, n = sols[..., :9].reshape(N, S, 3, 3), sols[..., 9:12], sols[..., 12:15]
    with np.errstate(invalid="ignore", divide="ignore"):
        eR = np.abs(R - m.R[:, None]).max(axis=(-1, -2))
        tn = np.linalg.norm(m.t, axis=-1)[:, None]
        et = np.abs(t - m.t[:, None]).max(axis=-1) / tn
        en = np.abs(n - m.n[:, None]).max(axis=-1)
        score = np.where(live & np.isfinite(eR + et + en), eR + np.minimum(et, 1) + np.minimum(en, 1), np.inf)
        best = score.argmin(axis=1)
        pick = lambda e: np.where(np.isfinite(score.min(axis=1)), e[np.arange(N), best], np.inf)
        # the two solutions of Theorem II
        sv = np.linalg.svd(m.A, compute_uv=False)[:, 1]
        Hn = m.A / sv[:, None, None]
        resid = np.abs(R + t[..., :, None] * n[..., None, :] - Hn[:, None]).max(axis=(-1, -2))
        orth = np.abs(np.einsum("nsji,nsjk->nsik", R, R) - np.eye(3)).max(axis=(-1, -2))
        det = np.abs(np.linalg.det(np.where(np.isfinite(R), R, 0)) - 1)
        x0z = np.einsum("nsi,ns->nsi", R[..., :, 2], 1 / n[..., 2])[..., 2] + t[..., 2]
        valid = live & (n[..., 2] > 0) & (x0z > 0)
        decomp = valid & (resid <= TIGHT) & (orth <= TIGHT) & (det <= TIGHT)
        truth = decomp & (eR <= TIGHT)
        other = decomp & (eR > TIGHT) & (np.abs(n - m.n[:, None]).max(axis=-1) > 1e-6)
    both = truth.any(axis=1) & other.any(axis=1)
    return {"solutions": float(counts.mean()), "R_median": float(np.median(pick(eR))), "R_max": float(pick(eR).max()), "t_rel_max": float(pick(et).max()),
            "n_max": float(pick(en).max()), "both": float(both.mean())}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=1000)
    ap.add_argument("--tol", type=float, nargs="+", default=[1e-9, 1e-12])
    a = ap.parse_args()
    p = peers()
    rows = []
    for s in SCALES:
        m = motions(a.n, seed=7, scale=s)
        res = {}
        for tol in a.tol:
            res[f"eqaudit C, tol {tol:.0e}"] = ours(m, "C", tol=tol)
            res[f"eqaudit NumPy, tol {tol:.0e}"] = ours(m, "NumPy", tol=tol)
        if "cv2" in p:
            res["OpenCV"] = opencv(p["cv2"], m)
        if "poselib" in p:
            res["PoseLib"] = poselib_(p["poselib"], m)
        for name, (sols, counts) in res.items():
            rows.append({"t_over_d": s, "solver": name, **assess(m, sols, counts)})
    print(table(rows, [("t_over_d", "|t|/d", ".0e"), ("solver", "solver", ""), ("both", "both (II)", ".3f"),
                       ("R_median", "R err median", ".1e"), ("R_max", "R err max", ".1e"), ("t_rel_max", "t/d rel err max", ".1e"),
                       ("n_max", "n err max", ".1e"), ("solutions", "sols", ".2f")],
                title=f"small translations, {a.n} instances per |t|/d"))
    print("written to", write("small_translation", {"n": a.n, "tol": a.tol, "rows": rows}))


if __name__ == "__main__":
    main()
