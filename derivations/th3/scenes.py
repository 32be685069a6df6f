"""Scenes for Part III: four correspondences, the camera rotation R0, three views.

All from the model of :mod:`eqaudit.derivations.th2.theorems`: a rational rotation (quaternion), a plane
n . x = 1 and a translation; image points are back-projected onto the plane, moved, and
projected again (F = 1, Part III (0)).
"""
from __future__ import annotations

import random
from functools import lru_cache

import sympy as sp

from eqaudit import Scene, rational, symbols
from eqaudit.models import planar as model
from eqaudit.derivations.th2 import theorems as p2
from eqaudit.derivations.th3 import systems as d
from eqaudit.models.planar import pa, pb, pc

q = symbols("q_1 q_2 q_3")
tv = symbols("t_1 t_2 t_3")
N = model.plane()
k0 = symbols("k_0")[0]
zs = symbols("z_0 z_1 z_2 z_3 z_4")
zps = symbols("z'_0 z'_1 z'_2 z'_3 z'_4")


def _motion(qq, t, n=N):
    R = d.rotation_q(qq)
    return R, sp.Matrix(t), p2.homography(R, sp.Matrix(t), n)


def _point_values(H, i, X, Y, n=N) -> dict:
    p = model.backproject_on_plane(X, Y, n, 1)
    qpt = H * p
    return {d.Xs[i]: X, d.Ys[i]: Y, d.Xps[i]: qpt[0] / qpt[2], d.Yps[i]: qpt[1] / qpt[2],
            zs[i]: p[2], zps[i]: qpt[2]}


def _ok(vals: dict, p: dict, keys) -> bool:
    f = [sp.Rational(vals[k].xreplace(p)) for k in keys]
    return all(v > sp.Rational(1, 20) for v in f)


@lru_cache(maxsize=None)
def four_scene() -> Scene:
    """Four correspondences 1..4 and point 0 at the image origin, one rigid motion."""
    R, t, H = _motion(q, tv)
    A, k = d.pure(H)
    vals = {a: A[i // 3, i % 3] for i, a in enumerate(d.a_)}
    vals[k0] = k
    for i in range(5):
        X, Y = (sp.Integer(0), sp.Integer(0)) if i == 0 else (d.Xs[i], d.Ys[i])
        vals.update(_point_values(H, i, X, Y))
    params = tuple(q) + tuple(tv) + (pa, pb, pc) + tuple(d.Xs[1:]) + tuple(d.Ys[1:])
    keys = [k0] + [zs[i] for i in range(5)] + [zps[i] for i in range(5)]

    def draw(rng: random.Random) -> dict:
        while True:
            p = {v: rational(rng, -1, 1) for v in q + tv}
            p.update({pa: rational(rng, -0.3, 0.3), pb: rational(rng, -0.3, 0.3), pc: rational(rng, 0.3, 0.8)})
            p.update({v: rational(rng, -0.6, 0.6) for v in d.Xs[1:] + d.Ys[1:]})
            if _ok(vals, p, keys):
                return p
    return Scene("th3.four", params, vals, draw,
                 hypotheses=("four points and the image origin's point in front at t1 and t2", "k > 0", "F = 1"))


r0 = sp.Matrix(3, 3, symbols(" ".join(f"r_{{{i}{j}}}" for i in (1, 2, 3) for j in (1, 2, 3))))
s0 = symbols("s")[0]
Xn, Yn, Xnp, Ynp = symbols("X_{ni} Y_{ni} X'_{ni} Y'_{ni}")
kn = symbols("k_n")[0]
An = symbols(" ".join(f"an_{i}" for i in range(1, 9)))


@lru_cache(maxsize=None)
def camera_scene() -> Scene:
    """Point 0 anywhere, point i (= 1), and the camera rotation R0 of (21)-(22)."""
    R, t, H = _motion(q, tv)
    A, k = d.pure(H)
    X0, Y0, X1, Y1 = d.Xs[0], d.Ys[0], d.Xs[1], d.Ys[1]
    R0 = d.camera_rotation(X0, Y0)
    vals = {a: A[i // 3, i % 3] for i, a in enumerate(d.a_)}
    vals.update(_point_values(H, 0, X0, Y0))
    vals.update(_point_values(H, 1, X1, Y1))
    vals.update({r0[i]: R0[i] for i in range(9)})
    vals[s0] = 1 / sp.sqrt(X0**2 + Y0**2 + 1)
    p1 = model.backproject_on_plane(X1, Y1, N, 1)
    pn, qn = R0.T * p1, R0.T * (H * p1)
    vals.update({Xn: pn[0] / pn[2], Yn: pn[1] / pn[2], Xnp: qn[0] / qn[2], Ynp: qn[1] / qn[2]})
    Anm, knv = d.pure(R0.T * H * R0)
    vals.update({a: Anm[i // 3, i % 3] for i, a in enumerate(An)})
    # (27)-(29): the point i in object space and in the R0 frame (x = R0 x_n), k and k_n
    q1 = H * p1
    vals.update({v: p1[m] for m, v in enumerate((p2.x, p2.y, p2.z))})
    vals.update({v: q1[m] for m, v in enumerate((p2.xp, p2.yp, p2.zp))})
    vals.update({p2.xn[m]: pn[m] for m in range(3)})
    vals.update({p2.xnp[m]: qn[m] for m in range(3)})
    vals.update({p2.k: k, kn: knv})
    params = tuple(q) + tuple(tv) + (pa, pb, pc, X0, Y0, X1, Y1)
    keys = [zs[0], zs[1], zps[0], zps[1]]

    def draw(rng: random.Random) -> dict:
        while True:
            p = {v: rational(rng, -1, 1) for v in q + tv}
            p.update({pa: rational(rng, -0.3, 0.3), pb: rational(rng, -0.3, 0.3), pc: rational(rng, 0.3, 0.8)})
            p.update({v: rational(rng, -0.6, 0.6) for v in (X0, Y0, X1, Y1)})
            if _ok(vals, p, keys):
                return p
    return Scene("th3.camera", params, vals, draw,
                 hypotheses=("points 0 and i in front at t1 and t2", "R0 = [unit(e2 × R03), R03 × R01, R03]", "F = 1"))


def view_matrix(name: str) -> sp.Matrix:
    """Symbols A21_{11} ... for A_21 etc. (entry 33 is 1 by (4))."""
    return sp.Matrix(3, 3, symbols(" ".join(f"{name}_{{{i}{j}}}" for i in (1, 2, 3) for j in (1, 2, 3))))


VIEWS = {ij: view_matrix(f"A{ij}") for ij in ("21", "12", "23", "32", "13", "31")}
KS = {ij: symbols(f"k_{{{ij}}}")[0] for ij in VIEWS}
q21, q23 = symbols("q_{21,1} q_{21,2} q_{21,3}"), symbols("q_{23,1} q_{23,2} q_{23,3}")
t21, t23 = symbols("t_{21,1} t_{21,2} t_{21,3}"), symbols("t_{23,1} t_{23,2} t_{23,3}")
P = {"1": sp.Matrix(symbols("x' y' z'")), "2": sp.Matrix(symbols("x y z")), "3": sp.Matrix(symbols("x'' y'' z''"))}


@lru_cache(maxsize=None)
def homographies() -> dict:
    """H_ij for the plane at t2 (x at t2, x' at t1, x'' at t3, as Section IV labels them)."""
    _, _, H21 = _motion(q21, t21)
    _, _, H23 = _motion(q23, t23)
    H12, H32 = d.invert(H21), d.invert(H23)
    return {"21": H21, "23": H23, "12": H12, "32": H32, "13": d.compose(H12, H23), "31": d.compose(H32, H21)}


@lru_cache(maxsize=None)
def views_scene() -> Scene:
    """One plane (at t2) seen in three views; two independent rigid motions 2 -> 1 and 2 -> 3."""
    Hs = homographies()
    vals = {}
    for ij, H in Hs.items():
        A, k = d.pure(H)
        vals.update({VIEWS[ij][m]: A[m] for m in range(9)})
        vals[KS[ij]] = k
    X, Y = d.Xs[1], d.Ys[1]
    x2 = model.backproject_on_plane(X, Y, N, 1)
    for v, pt in (("2", x2), ("1", Hs["21"] * x2), ("3", Hs["23"] * x2)):
        vals.update({P[v][m]: pt[m] for m in range(3)})
    params = tuple(q21) + tuple(t21) + tuple(q23) + tuple(t23) + (pa, pb, pc, X, Y)
    keys = [KS[ij] for ij in ("21", "23")] + [P[v][2] for v in "123"]

    def draw(rng: random.Random) -> dict:
        while True:
            p = {v: rational(rng, -0.7, 0.7) for v in q21 + q23 + t21 + t23}
            p.update({pa: rational(rng, -0.3, 0.3), pb: rational(rng, -0.3, 0.3), pc: rational(rng, 0.3, 0.8),
                      X: rational(rng, -0.5, 0.5), Y: rational(rng, -0.5, 0.5)})
            if _ok(vals, p, keys) and all(sp.Rational(vals[KS[ij]].xreplace(p)) != 0 for ij in VIEWS):
                return p
    return Scene("th3.views", params, vals, draw,
                 hypotheses=("one point in front in all three views", "k_21, k_23 > 0", "F = 1"))
