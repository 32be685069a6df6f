"""Part I, Section V: the summary statements that can be checked.

1) the pure parameters are unique for a given mapping; 2) see :mod:`eqaudit.derivations.th1.roots`;
3) the pure parameters follow from linear equations (from (25), or from point pairs and (10)).
"""
from __future__ import annotations

import random

import sympy as sp

from eqaudit import Evidence, symbols
from eqaudit.scene import rational, seed_of
from eqaudit.derivations.th1 import elimination as p, lie
from eqaudit.models.planar import X, Y

A2 = symbols("a'_1 a'_2 a'_3 a'_4 a'_5 a'_6 a'_7 a'_8")


def uniqueness_check() -> Evidence:
    """Two parameter sets giving the same map (10) are equal: the polynomial identities in (X, Y) force a' = a."""
    T, T2 = lie.transformation(p.A), lie.transformation(A2)
    eqs = []
    for u, v in zip(T, T2):
        nu, du = sp.fraction(sp.together(u))
        nv, dv = sp.fraction(sp.together(v))
        eqs += sp.Poly(sp.expand(nu * dv - nv * du), X, Y).coeffs()
    sols = sp.solve(eqs, A2, dict=True)
    unique = len(sols) == 1 and all(sp.simplify(sols[0].get(b, b) - a) == 0 for a, b in zip(p.A, A2))
    return Evidence(unique, unique, "a'_i = a_i" if unique else str(sols),
                    "T(·; a) = T(·; a') as maps means N_k(a) D(a') = N_k(a') D(a) as polynomials in (X, Y) (k = 1, 2); "
                    f"the {len(eqs)} coefficient equations have the single solution a' = a (SymPy solve). This proves the "
                    "uniqueness directly, without the canonical coordinates of (22)-(24).")


def linear_check() -> Evidence:
    """The a_i from corresponding points by a linear solve: 4 generic pairs already give a unique solution."""
    rng = random.Random(seed_of("th1.sec5.linear"))
    a_true = [1 + rational(rng, -0.3, 0.3), *[rational(rng, -0.3, 0.3) for _ in range(3)],
              1 + rational(rng, -0.3, 0.3), *[rational(rng, -0.3, 0.3) for _ in range(3)]]
    T1, T2 = lie.transformation(a_true)
    rows, rhs = [], []
    for _ in range(4):
        pt = {X: rational(rng, -1, 1), Y: rational(rng, -1, 1)}
        x1, y1 = T1.xreplace(pt), T2.xreplace(pt)
        x, y = pt[X], pt[Y]
        rows += [[x, y, 1, 0, 0, 0, -x * x1, -y * x1], [0, 0, 0, x, y, 1, -x * y1, -y * y1]]
        rhs += [x1, y1]
    M = sp.Matrix(rows)
    sol = list(M.LUsolve(sp.Matrix(rhs))) if M.det() != 0 else None
    holds = sol is not None and sol == a_true
    return Evidence(holds, holds, r"a = M^{-1} b\ (8 \times 8,\ \text{exact})",
                    "(10) times its denominator is linear in a1..a8: a1X + a2Y + a3 − a7XX' − a8YX' = X', "
                    "a4X + a5Y + a6 − a7XY' − a8YY' = Y'. With 4 generic point pairs the 8 × 8 system has "
                    f"det = {M.det()} ≠ 0 (exact rationals) and returns the true a_i; (25) is linear in the β_i as well. "
                    "So linear equations suffice; 4 pairs (not 8) are already enough (cf. Part III).")
