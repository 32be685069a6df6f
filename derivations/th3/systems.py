"""Part III (Tsai, Huang, "... III: Finite Point Correspondences and the Three-View Problem"), from the model.

Section III.1: the eight pure parameters from four correspondences (0)-(6), the
reduced system of Lemma I (one point at the image origin, (9)-(13)), Lemma II, the
positivity (15)-(16), and the camera rotation R0 of (21)-(30).  Section IV: the pure
parameters between three views, (32)-(41).  Everything is derived from :mod:`eqaudit.derivations.th2.theorems`'s
model (x' = (R + Δ n^T) x on the plane, A = H/H_33, k = H_33).
"""
from __future__ import annotations

import random
from functools import lru_cache

import sympy as sp

from eqaudit import Scene, algebra, rational, symbols
from eqaudit.models.rigid import quaternion_rotation
from eqaudit.derivations.th2 import theorems as p2

a_ = p2.a_
Xs = symbols("X_0 X_1 X_2 X_3 X_4")
Ys = symbols("Y_0 Y_1 Y_2 Y_3 Y_4")
Xps = symbols("X'_0 X'_1 X'_2 X'_3 X'_4")
Yps = symbols("Y'_0 Y'_1 Y'_2 Y'_3 Y'_4")


def four_point_system(points=(1, 2, 3, 4)):
    """(M, rhs, unknowns): the linear system (5)-(6) for a_1..a_8 from four correspondences.

    Each correspondence (X_i, Y_i) -> (X'_i, Y'_i) of the image map (3) gives, with the
    denominator cleared, two equations linear in the a's:
    ``a1 X + a2 Y + a3 - a7 X X' - a8 Y X' = X'`` and the same with Y'.
    """
    eqs = []
    for i in points:
        X, Y, Xp, Yp = Xs[i], Ys[i], Xps[i], Yps[i]
        den = a_[6] * X + a_[7] * Y + 1
        eqs += [sp.expand((a_[0] * X + a_[1] * Y + a_[2]) - Xp * den),
                sp.expand((a_[3] * X + a_[4] * Y + a_[5]) - Yp * den)]
    M, rhs = sp.linear_eq_to_matrix(eqs, list(a_))
    return M, rhs, list(a_)


# --- Lemma I: the reduced system with point 0 at the image origin ----------------------

e_ = symbols("e_1 e_2 e_3")
f_ = symbols("f_1 f_2 f_3")
d_ = symbols("d_1 d_2 d_3")
A0 = sp.Matrix([[a_[0], a_[1], a_[2]], [a_[3], a_[4], a_[5]], [a_[6], a_[7], 1]])


def H_matrix() -> sp.Matrix:
    """(11), reconstructed: H = [J_1 J_2 J_3] with J_i = (X_i, Y_i, 1)^T, so that G = A_0 H (10)
    has columns (e_i, f_i, d_i) = A_0 J_i -- the numerators and denominator of (7) at point i."""
    return sp.Matrix([[Xs[1], Xs[2], Xs[3]], [Ys[1], Ys[2], Ys[3]], [1, 1, 1]])


def G_values() -> dict:
    """e_i, f_i, d_i as the model gives them: the columns of A_0 H."""
    G = A0 * H_matrix()
    return {**{e_[i]: G[0, i] for i in range(3)}, **{f_[i]: G[1, i] for i in range(3)},
            **{d_[i]: G[2, i] for i in range(3)}}


@lru_cache(maxsize=None)
def D_matrix() -> sp.Matrix:
    """(13), reconstructed from (12) and the printed cofactor: the system for (a1, a2, a4, a5, -a7, -a8).

    With X_0 = Y_0 = 0, (9) fixes a3 = X'_0, a6 = Y'_0.  The equation of point i for X'_i,
    multiplied by d_i and with X'_i = e_i/d_i, is
    ``d_i X_i a1 + d_i Y_i a2 + e_i X_i (-a7) + e_i Y_i (-a8) = e_i - d_i a3``; the same with
    f for Y'_i.  Rows: the X' equations of points 1, 2, 3, then the Y' equations; the
    unknowns' order and the sign of a7, a8 are those of the printed cofactor of the (1, 1) entry.
    """
    rows = []
    for f in (e_, f_):
        for i in range(3):
            X, Y = Xs[i + 1], Ys[i + 1]
            left = [d_[i] * X, d_[i] * Y] if f is e_ else [0, 0]
            right = [0, 0] if f is e_ else [d_[i] * X, d_[i] * Y]
            rows.append(left + right + [f[i] * X, f[i] * Y])
    return sp.Matrix(rows)


def reduced_system_check() -> sp.Matrix:
    """D u - b for u = (a1, a2, a4, a5, -a7, -a8) and b = (e_i - d_i a3, f_i - d_i a6): zero on the model."""
    u = sp.Matrix([a_[0], a_[1], a_[3], a_[4], -a_[6], -a_[7]])
    b = sp.Matrix([e_[i] - d_[i] * a_[2] for i in range(3)] + [f_[i] - d_[i] * a_[5] for i in range(3)])
    return (D_matrix() * u - b).xreplace(G_values())


def _lemma_draw(rng: random.Random) -> dict:
    while True:
        p = {v: rational(rng, -1, 1) for v in e_ + f_ + d_ + Xs[1:4] + Ys[1:4]}
        if H_matrix().xreplace(p).det() != 0:
            return p


detD, detA0, detH = (sp.Symbol(n, real=True) for n in (r"\det{D}", r"\det{A_0}", r"\det{H}"))
cof = symbols("cof_1 cof_2 cof_3")


@lru_cache(maxsize=None)
def lemma_scene() -> Scene:
    """Free columns (e_i, f_i, d_i) of G and three image points; A_0 = G H^{-1} by (10).

    det(D) and the cofactors of D's first column are computed from the reconstructed D
    (Berkowitz, polynomial in the free symbols).
    """
    D = D_matrix()
    G = sp.Matrix([e_, f_, d_])
    params = tuple(e_ + f_ + d_ + Xs[1:4] + Ys[1:4])
    vals = {v: v for v in params}
    vals[detH] = H_matrix().det()
    vals[detA0] = G.det() / H_matrix().det()
    vals[detD] = D.det(method="berkowitz")
    for i in range(3):
        vals[cof[i]] = D.minor_submatrix(i, 0).det(method="berkowitz") * (-1) ** i
    return Scene("th3.lemma1", params, vals, _lemma_draw,
                 hypotheses=("X_0 = Y_0 = 0 (point 0 at the image origin)", "det H != 0",
                             "(e_i, f_i, d_i) = A_0 (X_i, Y_i, 1) for A_0 = G H^{-1}"))


# --- motions for Lemma II, (15)-(16), (21)-(30) and three views ------------------------

def rotation_q(q) -> sp.Matrix:
    """A rational rotation from the quaternion (1, q1, q2, q3)."""
    return quaternion_rotation(1, *q)


def pure(H: sp.Matrix):
    """(A, k) of a plane homography H: A = H/H_33, k = H_33 (Part III (4))."""
    return H / H[2, 2], H[2, 2]


def compose(*Hs: sp.Matrix) -> sp.Matrix:
    """The homography of successive motions (first argument first): H_13 = H_23 H_12 as maps of the plane."""
    out = sp.eye(3)
    for H in Hs:
        out = H * out
    return out


def invert(H: sp.Matrix) -> sp.Matrix:
    """The homography of the reverse motion: H_ji = H_ij^{-1} (x = H^{-1} x' on the moved plane)."""
    return algebra.inverse(H)


def camera_rotation(X0, Y0) -> sp.Matrix:
    """(21)-(22): an orthonormal R0 whose third column is the unit ray (X0, Y0, 1)/|(X0, Y0, 1)|.

    The other columns complete it: R01 = unit(e2 × R03), R02 = R03 × R01 (right-handed).
    """
    r3 = sp.Matrix([X0, Y0, 1]) / sp.sqrt(X0**2 + Y0**2 + 1)
    r1 = sp.Matrix([0, 1, 0]).cross(r3)
    r1 = r1 / sp.sqrt((r1.T * r1)[0])
    r2 = r3.cross(r1)
    return sp.Matrix.hstack(r1, r2, r3)
