"""Part III's correct statements in the claims' own symbols, derived from the model.

Each function returns what the model gives for one printed equation (a SymPy ``Eq`` or a
list of them): the image map of A, the reduced system's determinant and cofactors, the
camera rotation R0 of (21)-(26), and the pure parameters between three views (32)-(41),
where every A_ij is normalised to (A_ij)_33 = 1 by (4).
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from eqaudit import algebra
from eqaudit.derivations.th3 import scenes as sc
from eqaudit.derivations.th3 import systems as d


def _project(v: sp.Matrix) -> sp.Matrix:
    return sp.Matrix([v[0] / v[2], v[1] / v[2]])


def image_map(i: int = 1) -> sp.Eq:
    """(3): (X'_i, Y'_i) is the central projection of A (X_i, Y_i, 1)^T."""
    return sp.Eq(sp.Matrix([d.Xps[i], d.Yps[i]]), _project(d.A0 * sp.Matrix([d.Xs[i], d.Ys[i], 1])))


def origin_image() -> sp.Eq:
    """(9): the image of the origin (X_0 = Y_0 = 0) is the third column of A, projected."""
    return sp.Eq(sp.Matrix([d.Xps[0], d.Yps[0]]), _project(d.A0 * sp.Matrix([0, 0, 1])))


def _denominator(i: int) -> sp.Expr:
    return (d.A0 * sp.Matrix([d.Xs[i], d.Ys[i], 1]))[2]


def depth(i: int = 1) -> sp.Eq:
    """(15), third row, with x_i = z_i (X_i, Y_i, 1): z'_i = k_0 z_i (a_7 X_i + a_8 Y_i + 1)."""
    return sp.Eq(sc.zps[i], sc.k0 * sp.expand(sc.zs[i] * _denominator(i)))


def denominator(i: int = 1) -> sp.Eq:
    """(16): the denominator of (7) at point i is z'_i/(k_0 z_i) (solved from :func:`depth`)."""
    den, z = _denominator(i), depth(i)
    return sp.Eq(den, sp.cancel(z.lhs * den / z.rhs))


@lru_cache(maxsize=None)
def lemma1_det() -> sp.Eq:
    """Lemma I: det D factored, with det G = det A_0 det H (G = A_0 H, (10))."""
    G = sp.Matrix([d.e_, d.f_, d.d_])
    rest = algebra.factor(algebra.det(d.D_matrix()) / algebra.det(G))
    return sp.Eq(d.detD, rest * d.detA0 * d.detH)


@lru_cache(maxsize=None)
def cofactor(i: int) -> sp.Eq:
    """The cofactor of the entry d_i X_i (row i, column 1) of D, factored."""
    c = algebra.det(d.D_matrix().minor_submatrix(i - 1, 0)) * (-1) ** (i - 1)
    return sp.Eq(d.cof[i - 1], algebra.factor(c))


def r0_column(j: int) -> sp.Matrix:
    return sp.Matrix([sc.r0[0, j], sc.r0[1, j], sc.r0[2, j]])


def unit_ray() -> sp.Eq:
    """(21): R03 is the unit ray (X_0, Y_0, 1)/|(X_0, Y_0, 1)| (third column of :func:`camera_rotation`)."""
    R0 = d.camera_rotation(d.Xs[0], d.Ys[0])
    return sp.Eq(r0_column(2), R0[:, 2])


def unit_column() -> list:
    """(22): R03 = s (X_0, Y_0, 1) with the s that makes it a unit vector."""
    X0, Y0 = d.Xs[0], d.Ys[0]
    s = unit_ray().rhs[2]
    return [sp.Eq(r0_column(2), sc.s0 * sp.Matrix([X0, Y0, 1])), sp.Eq(sc.s0, s)]


def rotated_image(coord: int, primed: bool) -> sp.Eq:
    """(23)-(26): the image coordinate of point 1 after rotating the camera by R0^T: R0j^T J / R03^T J."""
    J = sp.Matrix([d.Xps[1], d.Yps[1], 1]) if primed else sp.Matrix([d.Xs[1], d.Ys[1], 1])
    lhs = {(0, False): sc.Xn, (1, False): sc.Yn, (0, True): sc.Xnp, (1, True): sc.Ynp}[coord, primed]
    return sp.Eq(lhs, (r0_column(coord).T * J)[0] / (r0_column(2).T * J)[0])


# --- Section IV --------------------------------------------------------------------------

def A(ij: str) -> sp.Matrix:
    return sc.VIEWS[ij]


def K(ij: str) -> sp.Symbol:
    return sc.KS[ij]


def normalised(M: sp.Matrix) -> sp.Matrix:
    return M / M[2, 2]


def pure_map(ij: str, src: str, dst: str) -> sp.Eq:
    """(32), (38)-(41): the point at t_dst is k_ij A_ij times the point at t_src."""
    return sp.Eq(sc.P[dst], K(ij) * A(ij) * sc.P[src])


def inverse_map() -> sp.Eq:
    """(34): inverting (32)."""
    return sp.Eq(A("21").inv() * sc.P["1"] / K("21"), sc.P["2"])


def inverse_pure() -> list:
    """(35): k12 A12 = (k21 A21)^{-1} with (A12)_33 = 1."""
    Ainv = A("21").inv()
    return [sp.Eq(A("12"), normalised(Ainv)), sp.Eq(K("12"), Ainv[2, 2] / K("21"))]


def composed_pure() -> list:
    """(36)-(37) for i = 1, j = 3, n = 2: k13 A13 = k23 k12 A23 A12 with (A13)_33 = 1."""
    M = A("23") * A("12")
    return [sp.Eq(A("13"), normalised(M)), sp.Eq(K("13"), K("23") * K("12") * M[2, 2])]


def product() -> sp.Eq:
    """(40) with (41): k13 A13 = k23 k12 A23 A12."""
    return sp.Eq(K("13") * A("13"), K("23") * K("12") * A("23") * A("12"))


def product_map() -> sp.Eq:
    """(40): (38) substituted into (39)."""
    return sp.Eq(sc.P["3"], K("23") * K("12") * A("23") * A("12") * sc.P["1"])


def composed_inverse() -> sp.Eq:
    """(82), first line: A13 from (35) and (81), normalised: A23 A21^{-1}/(A23 A21^{-1})_33."""
    return sp.Eq(A("13"), normalised(A("23") * A("21").inv()))
