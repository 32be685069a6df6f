"""Verification of the generated solvers against ground truth from the forward models.

Each solver has a case generator: random admissible scenes of its derivation module are
drawn and mapped through the forward model at 50 digits (mpmath), never through the
solver's formulas; the solver inputs are those values rounded to float64.  The error of
an instance is the smallest error over the solutions returned (relative to max(1, |truth|)).

``python -m eqaudit.codegen.verify [-n 10000]`` prints, per solver, in C and NumPy:
error median / 99th percentile / max, and how often solutions were returned, were valid
(every returned solution passes a model check: a proper rotation with R + t n^T ∝ A, or
eq. (12) reproduced; for one-answer solvers valid = returned) and included the truth
(error below ``FOUND``).
"""
from __future__ import annotations

import argparse
import json
import random
import sys
import time
from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

import mpmath
import numpy as np
import sympy as sp

DPS = 50
FOUND = 1e-8  # an instance "includes the truth" when some solution is this close


@dataclass(frozen=True)
class Cases:
    """Solver inputs (n, n_in), the truth (n, n_out) and the solver's extra size arguments."""

    inputs: np.ndarray
    truth: np.ndarray
    args: tuple = ()
    per_solution: int = 0  # > 0: out holds several solutions of this length each


def scene_values(scene, n: int, seed: str, syms) -> list[dict]:
    """``n`` admissible points of ``scene`` at 50 digits, only the symbols ``syms`` evaluated.

    Same draws as :meth:`eqaudit.Scene.points` (exact rationals from the scene's ``draw``),
    pushed through the scene's forward-model expressions with mpmath.
    """
    syms = tuple(syms)
    f = _mp(tuple(scene.params), tuple(scene.values[s] for s in syms))
    out = []
    with mpmath.workdps(DPS):
        for exact in scene.exact_points(n, seed):
            args = [mpmath.mpf(int(exact[q].p)) / int(exact[q].q) for q in scene.params]
            out.append({**dict(zip(scene.params, args)), **dict(zip(syms, f(*args)))})
    return out


def _mp_array(rows) -> np.ndarray:
    return np.array([[float(v) for v in row] for row in rows], dtype=np.float64)


@lru_cache(maxsize=None)
def _mp(args: tuple, exprs: tuple) -> Callable:
    return sp.lambdify(args, list(exprs), modules="mpmath")


# --------------------------------------------------------------------------- turntable
def lzk_angle_cases(n: int, seed: str = "verify") -> Cases:
    """Section 3: the scene of :mod:`eqaudit.derivations.lzk.section3` (rays, camera, θ)."""
    from eqaudit.derivations.lzk import section3 as d
    syms = (d.a1, d.a2, d.a3, d.b1, d.b2, d.b3, d.c1, d.c2, d.c3)
    pts = d.SCENE.points(n, DPS, seed)
    return Cases(_mp_array([[p[s] for s in syms] for p in pts]), _mp_array([[p[d.theta]] for p in pts]))


def _camera_draw(rng: random.Random, f) -> dict:
    """Tsai's intrinsics; the distortion is scaled to the image size f (so it stays invertible)."""
    from eqaudit.derivations.lzk import sensor as s
    u, f = rng.uniform, float(f)
    return {s.sx: u(0.9, 1.1), s.dxp: u(5e-4, 2e-3), s.dy: u(5e-4, 2e-3), s.cx: u(200, 400),
            s.cy: u(150, 300), s.k1: u(-0.2, 0.2) / f**2, s.k2: u(-0.05, 0.05) / f**4}


def _pixel_of(xu, yu, cam) -> tuple:
    """Forward model at 50 digits: undistorted -> distorted (inverting camera.undistort) -> pixel."""
    from eqaudit.derivations.lzk import sensor as s
    from eqaudit.models import camera
    xv, yv = sp.symbols("xv yv", real=True)
    und = _mp((xv, yv, s.k1, s.k2), tuple(camera.undistort(xv, yv, s.k1, s.k2)))
    pix = _mp((xv, yv, s.sx, s.dxp, s.dy, s.cx, s.cy), tuple(camera.pixel(xv, yv, s.sx, s.dxp, s.dy, s.cx, s.cy)))
    k1, k2 = mpmath.mpf(cam[s.k1]), mpmath.mpf(cam[s.k2])
    # the distorted point is on the same radial line: (xv, yv) = m (xu, yu), m from the radial equation
    r2 = xu * xu + yu * yu

    def radial(m):
        u = und(m * xu, m * yu, k1, k2)
        return (u[0] * xu + u[1] * yu) / r2 - 1

    m = mpmath.findroot(radial, mpmath.mpf(1), solver="newton")
    return tuple(pix(m * xu, m * yu, *(mpmath.mpf(cam[k]) for k in (s.sx, s.dxp, s.dy, s.cx, s.cy))))


def lzk_depth_cases(n: int, seed: str = "verify") -> Cases:
    """Section 2: the scene of :mod:`eqaudit.derivations.lzk.section2` plus a random Tsai camera."""
    from eqaudit.derivations.lzk import section2 as d
    from eqaudit.derivations.lzk import sensor as s
    rng = random.Random(f"lzk_depth/{seed}")
    rows, truth = [], []
    with mpmath.workdps(DPS):
        for p in d.SCENE.points(n, DPS, seed):
            while True:  # redraw the distortion until it is invertible on both image points
                cam = _camera_draw(rng, p[d.f])
                try:
                    px1 = _pixel_of(p[d.xu1], p[d.yu1], cam)
                    px2 = _pixel_of(p[d.xu2], p[d.yu2], cam)
                    break
                except ValueError:
                    continue
            rows.append([*px1, *px2, *(cam[k] for k in (s.sx, s.dxp, s.dy, s.cx, s.cy, s.k1, s.k2)), p[d.f],
                         *(p[ri] for ri in d.r), p[d.Tx], p[d.Ty], p[d.Tz], p[d.Xc], p[d.Zc]])
            truth.append([p[d.Zk], p[d.Zkp], p[d.Xw], p[d.Yw], p[d.Zw], p[d.Xwp], p[d.Ywp], p[d.Zwp], p[d.theta]])
    return Cases(_mp_array(rows), _mp_array(truth))


# --------------------------------------------------------------------------- planar
def _motion_truth(p, d) -> list:
    """(R, t, n, case) in the solver's convention |n| = 1, t = Δ |(a, b, c)| from the model values."""
    nv = [p[d.pa], p[d.pb], p[d.pc]]
    norm = mpmath.sqrt(sum(v * v for v in nv))
    return ([p[r] for r in d.Rs] + [p[x] * norm for x in (d.dx, d.dy, d.dz)] + [v / norm for v in nv])


def planar_motion_cases(n: int, seed: str = "verify", case: str = "II") -> Cases:
    """Part II: motions with the singular-value multiplicity of Theorem ``case`` and one image
    point in front of the camera at t1 and t2 (passed to the solver, npts = 1); A from the model.

    "II" is the general motion scene of :mod:`~eqaudit.derivations.th2.theorems`; "I" and "III"
    are drawn through their SVD frames (:mod:`~eqaudit.derivations.th2.frames`).  For
    Theorem III the truth is R with t = 0 and n = 0 (undetermined), and only det A > 0 (s = +1).
    """
    from eqaudit.derivations.th2 import theorems as d
    from eqaudit.derivations.th2 import frames as part2_frames
    from eqaudit.models.planar import X, Y
    scene = d.MOTION if case == "II" else part2_frames.scene(case)
    rows, truth = [], []
    for p in scene.points(n, DPS, seed):
        if case == "III" and p[d.s] < 0:
            continue
        rows.append([p[a] for a in d.a_] + [1, mpmath.mpf("1e-9"), p[X], p[Y]])
        t = _motion_truth(p, d) if case != "III" else [p[r] for r in d.Rs] + [0] * 6
        truth.append(t + [{"I": 1, "II": 2, "III": 3}[case]])
    return Cases(_mp_array(rows), _mp_array(truth), (1,), per_solution=16)


def _part1_cases(scene, n, seed, unknowns, extra=()) -> Cases:
    from eqaudit.derivations.th1 import elimination as d
    pts = scene_values(scene, n, seed, (*d.A, d.F, *unknowns))
    rows = [[p[a] for a in d.A] + [p[d.F], *extra] for p in pts]
    return Cases(_mp_array(rows), _mp_array([[p[u] for u in unknowns] for p in pts]))


def planar_small_motion_cases(n: int, seed: str = "verify") -> Cases:
    """Part I: the rigid first-order scene of :mod:`~eqaudit.derivations.th1.scenes`."""
    from eqaudit.derivations.th1 import elimination as d
    from eqaudit.derivations.th1 import scenes as part1_scenes
    c = _part1_cases(part1_scenes.rigid(), n, seed, (d.dxpp, d.dypp, d.app, d.bpp, d.cbar, *d.phi), (1e-8,))
    return Cases(c.inputs, c.truth, per_solution=8)


def planar_translation_cases(n: int, seed: str = "verify") -> Cases:
    """Part I: the pure-translation scene of :mod:`~eqaudit.derivations.th1.scenes`."""
    from eqaudit.derivations.th1 import elimination as d
    from eqaudit.derivations.th1 import scenes as part1_scenes
    return _part1_cases(part1_scenes.translation(), n, seed, (d.dxpp, d.dypp, d.app, d.bpp, d.cbar))


def planar_points_cases(n: int, seed: str = "verify", npts: int = 4) -> Cases:
    """Part III: ``npts`` points of the plane seen at t1 and t2 (in front both times) for each
    motion of the Part II motion scene; image points from the model's image map at 50 digits,
    the truth is the scene's a1..a8 (read off the model, :func:`model.pure_parameters`)."""
    from eqaudit.derivations.th2 import theorems as d
    from eqaudit.models.planar import X, Y
    S = d.MOTION
    f = _mp(tuple(S.params), (S.values[d.z], S.values[d.zp], S.values[d.Xp], S.values[d.Yp], *(S.values[a] for a in d.a_)))
    rng = random.Random(f"points/{seed}")
    rows, truth = [], []
    iX, iY = S.params.index(X), S.params.index(Y)
    with mpmath.workdps(DPS):
        for exact in S.exact_points(n, seed):
            args = [mpmath.mpf(int(exact[q].p)) / int(exact[q].q) for q in S.params]
            row, tries = [], 0
            while len(row) < 4 * npts and tries < 1000:
                tries += 1
                args[iX], args[iY] = mpmath.mpf(rng.uniform(-0.6, 0.6)), mpmath.mpf(rng.uniform(-0.6, 0.6))
                zz, zzp, xp, yp, *a = f(*args)
                if zz > 0 and zzp > 0:
                    row += [args[iX], args[iY], xp, yp]
            if len(row) == 4 * npts:
                rows.append(row)
                truth.append(a)
    return Cases(_mp_array(rows), _mp_array(truth), () if npts == 4 else (npts,))


@lru_cache(maxsize=None)
def _motion_model():
    """(A of a quaternion, t and n; R of a quaternion) as mpmath functions: A = H / H_33 with
    H = R + t n^T from :func:`model.homography` (Part II (9), (10))."""
    from eqaudit.models.rigid import quaternion_rotation
    from eqaudit.models import planar as model
    q, t, n = sp.symbols("q0:4", real=True), sp.symbols("t0:3", real=True), sp.symbols("n0:3", real=True)
    r = sp.symbols("r0:9", real=True)
    H = _mp((*r, *t, *n), tuple(model.homography(sp.Matrix(3, 3, r), sp.Matrix(t), sp.Matrix(n))))
    R = _mp(tuple(q), tuple(quaternion_rotation(*q)))

    def A_of(*args):
        h = H(*R(*args[:4]), *args[4:])
        return [v / h[8] for v in h]
    return A_of, R


def planar_motion_sweep(scales, n: int = 200, seed: int = 0, tol: float = 1e-12, toward: str = "zero") -> list[dict]:
    """Accuracy of planar_motion toward a degeneracy of Part II.

    ``toward="zero"``: |t|/d = ε -> 0, all singular values merge toward 1 (Theorem III);
    ``toward="normal"``: |t|/d = 0.3 and the angle between t and the normal at t2 (R n) is
    ε -> 0, so two singular values merge (Theorem I: translation along the normal).
    For each ε: n random rotations (R_33 > 0.3, so k > 0), unit normals with n_3 > 0.5 and
    the plane at distance 1; A from the model at 50 digits;
    the truth has t n^T = ε u n^T.  Reports, in C and NumPy, the median / max error of R and
    of t n^T (the product is what A determines when the normal is undetermined) and the
    distribution of solution counts.
    """
    from .bindings import library, numpy_solvers
    A_of, R_of = _motion_model()
    rng = random.Random(seed)
    out = []
    for eps in scales:
        rows, Rs, TN = [], [], []
        with mpmath.workdps(DPS):
            while len(rows) < n:
                q = [mpmath.mpf(rng.uniform(-1, 1)) for _ in range(4)]
                if R_of(*q)[8] < 0.3:   # k = H_33 > 0: the optical-axis point stays in front
                    continue
                nv = [mpmath.mpf(rng.uniform(-0.5, 0.5)), mpmath.mpf(rng.uniform(-0.5, 0.5)), mpmath.mpf(1)]
                u = [mpmath.mpf(rng.gauss(0, 1)) for _ in range(3)]
                nn, un = mpmath.sqrt(sum(v * v for v in nv)), mpmath.sqrt(sum(v * v for v in u))
                nv, tv = [v / nn for v in nv], [mpmath.mpf(eps) * v / un for v in u]
                if toward == "normal":   # t = 0.3 (m + ε w) / |m + ε w|, m = R n the normal at t2, w ⊥ m
                    r = R_of(*q)
                    m = [sum(r[3 * i + j] * nv[j] for j in range(3)) for i in range(3)]
                    dot = sum(a * b for a, b in zip(tv, m))
                    w = [a - dot * b for a, b in zip(tv, m)]
                    wn = mpmath.sqrt(sum(v * v for v in w))
                    tv = [b + mpmath.mpf(eps) * a / wn for a, b in zip(w, m)]
                    tn = mpmath.sqrt(sum(v * v for v in tv))
                    tv = [mpmath.mpf("0.3") * v / tn for v in tv]
                rows.append([float(v) for v in A_of(*q, *tv, *nv)] + [tol])
                Rs.append([float(v) for v in R_of(*q)])
                TN.append([float(a * b) for a in tv for b in nv])
        x, Rs, TN = np.array(rows), np.array(Rs), np.array(TN)
        res = {"eps": eps}
        for lang, mod in (("C", library()), ("NumPy", numpy_solvers())):
            o, st = mod.planar_motion(x, 0)
            sols = o.reshape(n, 2, 16)
            eR = np.abs(sols[:, :, :9] - Rs[:, None, :]).max(axis=-1)
            tn = np.einsum("nsi,nsj->nsij", sols[:, :, 9:12], sols[:, :, 12:15]).reshape(n, 2, 9)
            eT = np.abs(tn - TN[:, None, :]).max(axis=-1) / np.abs(TN).max(axis=-1)[:, None]
            best = np.nanargmin(np.where(np.isnan(eR), np.inf, eR), axis=1)
            eR, eT = eR[np.arange(n), best], eT[np.arange(n), best]
            res[lang] = {"R_median": float(np.median(eR)), "R_max": float(np.max(eR)),
                         "tn_rel_median": float(np.median(eT)), "tn_rel_max": float(np.max(eT)),
                         "counts": {int(k): int(v) for k, v in zip(*np.unique(st, return_counts=True))}}
        out.append(res)
    return out


def planar_three_views_cases(n: int, seed: str = "verify", npts: int = 4) -> Cases:
    """Part III, Section IV: a plane at distance 1 at t2 (unit normal, n_3 >= 0.6) seen in three
    views related by random rigid motions t2 -> t1 and t2 -> t3 (|t| <= 0.5), with ``npts``
    points in front of the camera in all views.  A21 and A23 from the model
    (:func:`part2.A_matrix`), A12 = A21^-1 at 50 digits; all normalised to A_33 = 1."""
    A_of, R_of = _motion_model()
    rng = random.Random(f"three/{seed}")
    rows, truth = [], []
    with mpmath.workdps(DPS):
        while len(rows) < n:
            q21, q23 = ([mpmath.mpf(rng.uniform(-1, 1)) for _ in range(4)] for _ in range(2))
            if R_of(*q21)[8] < 0.3 or R_of(*q23)[8] < 0.3:
                continue
            nv = [mpmath.mpf(rng.uniform(-0.5, 0.5)), mpmath.mpf(rng.uniform(-0.5, 0.5)), mpmath.mpf(1)]
            nn = mpmath.sqrt(sum(v * v for v in nv))
            nv = [v / nn for v in nv]
            t21, t23 = ([mpmath.mpf(rng.uniform(-0.5, 0.5)) for _ in range(3)] for _ in range(2))
            a21, a23 = A_of(*q21, *t21, *nv), A_of(*q23, *t23, *nv)
            M21 = mpmath.matrix([a21[0:3], a21[3:6], a21[6:9]])
            A12 = M21 ** -1
            A12 = A12 / A12[2, 2]
            pts = []
            r21, r23 = R_of(*q21), R_of(*q23)
            for _ in range(200):
                X, Y = mpmath.mpf(rng.uniform(-0.5, 0.5)), mpmath.mpf(rng.uniform(-0.5, 0.5))
                z2 = 1 / (nv[0] * X + nv[1] * Y + nv[2])
                z1 = z2 * (r21[6] * X + r21[7] * Y + r21[8]) + t21[2]   # depth of R21 x2 + t21 (n . x2 = 1)
                z3 = z2 * (r23[6] * X + r23[7] * Y + r23[8]) + t23[2]
                if z2 > 0 and z1 > 0.05 and z3 > 0.05:
                    pts += [X, Y]
                if len(pts) == 2 * npts:
                    break
            if len(pts) < 2 * npts:
                continue
            rows.append([A12[i, j] for i in range(3) for j in range(3)] + list(a23) + [mpmath.mpf("1e-9")] + pts)
            truth.append(list(R_of(*q21)) + t21 + list(R_of(*q23)) + t23 + nv)
    return Cases(_mp_array(rows), _mp_array(truth), (npts,))


def collinear_sweep(scales, n: int = 200, seed: str = "sweep") -> list[dict]:
    """planar_pure4 as the third point approaches the line through the first two (in view 1;
    the plane's points stay coplanar, so the images stay consistent): point 3 is moved to
    (1 - s) p1 + s p2 + ε e with e ⊥ (p2 - p1), its t2 image from the model."""
    from eqaudit.derivations.th2 import theorems as d
    from eqaudit.models.planar import X, Y
    from .bindings import library, numpy_solvers
    S = d.MOTION
    f = _mp(tuple(S.params), (S.values[d.Xp], S.values[d.Yp]))
    base = planar_points_cases(n, seed, 4)
    iX, iY = S.params.index(X), S.params.index(Y)
    exact = S.exact_points(n, seed)
    out = []
    for eps in scales:
        rows = []
        with mpmath.workdps(DPS):
            for x, ex in zip(base.inputs, exact):
                p1, p2 = x[0:2], x[4:6]
                e = np.array([-(p2 - p1)[1], (p2 - p1)[0]]) / np.linalg.norm(p2 - p1)
                X3, Y3 = 0.5 * (p1 + p2) + eps * e
                args = [mpmath.mpf(int(ex[q].p)) / int(ex[q].q) for q in S.params]
                args[iX], args[iY] = mpmath.mpf(X3), mpmath.mpf(Y3)
                xp, yp = f(*args)
                rows.append(np.r_[x[:8], X3, Y3, float(xp), float(yp), x[12:]])
        cases = Cases(np.array(rows), base.truth)
        res = {"eps": eps}
        for lang, mod in (("C", library()), ("NumPy", numpy_solvers())):
            o, st = mod.planar_pure4(cases.inputs)
            res[lang] = summary(errors(cases, o, st), st)
        out.append(res)
    return out


def a2p_sweep(scales, n: int = 200, seed: str = "sweep") -> list[dict]:
    """lzk_depth as a'_2 -> 0 (the point at the height of the camera centre: the second ray
    is parallel to the turntable plane, eq. (27) divides by a'_2).  The section-2 scene with
    P_y replaced by c_y + ε, c = -R^T T the camera centre in world coordinates."""
    from eqaudit.derivations.lzk import section2 as d
    from eqaudit.derivations.lzk import sensor as sn
    from .bindings import library, numpy_solvers
    S = d.SCENE
    syms = (d.xu1, d.yu1, d.xu2, d.yu2, d.f, *d.r, d.Tx, d.Ty, d.Tz, d.Xc, d.Zc,
            d.Zk, d.Zkp, d.Xw, d.Yw, d.Zw, d.Xwp, d.Ywp, d.Zwp, d.theta)
    fn = _mp(tuple(S.params), tuple(S.values[s_] for s_ in syms))
    iPy = S.params.index(d.Py)
    out = []
    for eps in scales:
        rng = random.Random(f"a2p/{seed}")
        rows, truth = [], []
        with mpmath.workdps(DPS):
            for ex in S.exact_points(n, seed):
                args = [mpmath.mpf(int(ex[q].p)) / int(ex[q].q) for q in S.params]
                v = dict(zip(syms, fn(*args)))
                R = [v[ri] for ri in d.r]
                cy = -(R[1] * v[d.Tx] + R[4] * v[d.Ty] + R[7] * v[d.Tz])
                args[iPy] = cy + mpmath.mpf(eps)
                v = dict(zip(syms, fn(*args)))
                cam = _camera_draw(rng, v[d.f])
                try:
                    px = _pixel_of(v[d.xu1], v[d.yu1], cam) + _pixel_of(v[d.xu2], v[d.yu2], cam)
                except ValueError:  # the moved point falls where this distortion is not invertible
                    continue
                rows.append([*px, *(cam[k] for k in (sn.sx, sn.dxp, sn.dy, sn.cx, sn.cy, sn.k1, sn.k2)), v[d.f],
                             *(v[ri] for ri in d.r), v[d.Tx], v[d.Ty], v[d.Tz], v[d.Xc], v[d.Zc]])
                truth.append([v[d.Zk], v[d.Zkp], v[d.Xw], v[d.Yw], v[d.Zw], v[d.Xwp], v[d.Ywp], v[d.Zwp], v[d.theta]])
        cases = Cases(_mp_array(rows), _mp_array(truth))
        res = {"eps": eps}
        for lang, mod in (("C", library()), ("NumPy", numpy_solvers())):
            o, st = mod.lzk_depth(cases.inputs)
            res[lang] = summary(errors(cases, o, st), st)
        out.append(res)
    return out


def sweeps(n: int = 200) -> dict:
    """Every degeneracy sweep of the issue, with the distance to the degeneracy as the key."""
    scales = [1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10]
    return {"planar_motion |t|/d -> 0": planar_motion_sweep(scales, n),
            "planar_motion angle(t, n) -> 0": planar_motion_sweep(scales, n, toward="normal"),
            "planar_pure4 third point -> line": collinear_sweep(scales, n),
            "lzk_depth a'_2 -> 0": a2p_sweep(scales, n)}


CASES: dict[str, Callable[[int, str], Cases]] = {
    "planar_three_views": planar_three_views_cases,
    "planar_pure4": planar_points_cases,
    "planar_pure_lsq": lambda n, seed="verify": planar_points_cases(n, seed, 8),
    "planar_small_motion": planar_small_motion_cases,
    "planar_translation": planar_translation_cases,
    "planar_motion": planar_motion_cases,
    "planar_motion (Theorem I)": lambda n, seed="verify": planar_motion_cases(n, seed, "I"),
    "planar_motion (Theorem III)": lambda n, seed="verify": planar_motion_cases(n, seed, "III"),
    "lzk_depth": lzk_depth_cases,
    "lzk_angle": lzk_angle_cases,
}


# --------------------------------------------------------------------------- errors
def errors(cases: Cases, out: np.ndarray, status: np.ndarray) -> np.ndarray:
    """Per instance: the smallest relative error over the returned solutions (inf if none)."""
    t = cases.truth
    if cases.per_solution:
        k = cases.per_solution
        sols = out.reshape(len(out), -1, k)
        err = np.max(np.abs(sols - t[:, None, :]) / np.maximum(1.0, np.abs(t[:, None, :])), axis=-1)
        nsol = np.clip(status, 0, sols.shape[1])
        err = np.where(np.arange(sols.shape[1])[None, :] < nsol[:, None], err, np.inf)
        err = np.min(err, axis=1)
    else:
        err = np.max(np.abs(out - t) / np.maximum(1.0, np.abs(t)), axis=-1)
        err = np.where(status > 0, err, np.inf)
    return np.where(np.isnan(err), np.inf, err)


def _proportional(M: np.ndarray, A: np.ndarray, tol: float = 1e-8) -> bool:
    """M = c A for some real c (compared after normalising both to unit Frobenius norm)."""
    m, a = M / np.linalg.norm(M), A / np.linalg.norm(A)
    return min(np.abs(m - a).max(), np.abs(m + a).max()) < tol


def _motion_valid(R, t, n, A) -> bool:
    """A proper rotation, and R + t n^T proportional to A (Part II (9))."""
    return (abs(np.linalg.det(R) - 1) < 1e-9 and np.abs(R.T @ R - np.eye(3)).max() < 1e-9
            and _proportional(R + np.outer(t, n), A))


def _valid_planar_motion(x, sols):
    A = x[:9].reshape(3, 3)
    return all(_motion_valid(s[:9].reshape(3, 3), s[9:12], s[12:15], A) for s in sols.reshape(-1, 16))


def _valid_three_views(x, o):
    A21, A23 = np.linalg.inv(x[:9].reshape(3, 3)), x[9:18].reshape(3, 3)
    return (_motion_valid(o[:9].reshape(3, 3), o[9:12], o[24:27], A21)
            and _motion_valid(o[12:21].reshape(3, 3), o[21:24], o[24:27], A23))


@lru_cache(maxsize=None)
def _eq12():
    from eqaudit.derivations.th1 import elimination as d
    return sp.lambdify((*d.A, d.F, d.dxpp, d.dypp, d.app, d.bpp, d.cbar, *d.phi), d.pure_parameters_scaled())


def _valid_small_motion(x, sols):
    """Every solution reproduces a1..a8 through eq. (12) and keeps the patch in front (1 + c̄ > 0)."""
    f = _eq12()
    return all(np.allclose(f(*x[:9], *s), x[:8], rtol=1e-7, atol=1e-7) and 1 + s[4] > 0
               for s in sols.reshape(-1, 8))


VALID = {"planar_motion": _valid_planar_motion, "planar_three_views": _valid_three_views,
         "planar_small_motion": _valid_small_motion}
"""Model checks of the returned solutions, independent of the truth (solvers with several answers)."""


def valid(name: str, cases: Cases, out: np.ndarray, status: np.ndarray) -> np.ndarray:
    """Per instance: solutions were returned and each one passes the model check of ``name``."""
    check = VALID.get(name)
    k = cases.per_solution or out.shape[1]
    return np.array([n > 0 and (check is None or check(x, o[:n * k])) for x, o, n in zip(cases.inputs, out, status)])


def summary(err: np.ndarray, status: np.ndarray, ok: np.ndarray | None = None) -> dict:
    returned = status > 0
    fin = err[np.isfinite(err)]
    q = (lambda p: float(np.quantile(fin, p))) if len(fin) else (lambda p: float("nan"))
    out = {"n": int(len(err)), "returned": float(returned.mean())}
    if ok is not None:
        out["valid"] = float(ok.mean())
    return {**out, "found": float((err < FOUND).mean()),
            "median": q(0.5), "p99": q(0.99), "max": float(fin.max()) if len(fin) else float("nan")}


def run(name: str, n: int, seed: str = "verify") -> dict:
    """Error summary of solver ``name`` over ``n`` instances, C (batch) and NumPy."""
    from .bindings import library, numpy_solvers
    cases = CASES[name](n, seed)
    solver = name.split()[0]
    c_out, c_st = getattr(library(), solver)(cases.inputs, *cases.args)
    np_out, np_st = getattr(numpy_solvers(), solver)(cases.inputs, *cases.args)
    return {"C": summary(errors(cases, c_out, c_st), c_st, valid(solver, cases, c_out, c_st)),
            "NumPy": summary(errors(cases, np_out, np_st), np_st, valid(solver, cases, np_out, np_st))}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=10000)
    ap.add_argument("--only", action="append")
    ap.add_argument("--json", help="write the numbers to this file")
    ap.add_argument("--sweeps", type=int, metavar="N", help="run the degeneracy sweeps with N instances per step instead")
    args = ap.parse_args(argv)
    if args.sweeps:
        res = sweeps(args.sweeps)
        for title, rows in res.items():
            print(title)
            for r in rows:
                cells = []
                for lang in ("C", "NumPy"):
                    v = r[lang]
                    if "R_max" in v:
                        cells.append(f"{lang}: R median {v['R_median']:.1e} max {v['R_max']:.1e}, "
                                     f"t n^T rel. max {v['tn_rel_max']:.1e}, counts {v['counts']}")
                    else:
                        cells.append(f"{lang}: median {v['median']:.1e} max {v['max']:.1e} returned {v['returned']:.3f}")
                print(f"  eps={r['eps']:.0e}  " + "  |  ".join(cells))
        if args.json:
            with open(args.json, "w") as fh:
                json.dump(res, fh, indent=2)
        return 0
    res = {}
    for name in CASES:
        if args.only and name not in args.only:
            continue
        t = time.perf_counter()
        res[name] = run(name, args.n)
        for lang, s in res[name].items():
            print(f"{name:<22} {lang:<6} n={s['n']} returned={s['returned']:.4f} valid={s['valid']:.4f} found={s['found']:.4f} "
                  f"median={s['median']:.2e} p99={s['p99']:.2e} max={s['max']:.2e}  ({time.perf_counter() - t:.0f} s)")
        sys.stdout.flush()
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(res, fh, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
