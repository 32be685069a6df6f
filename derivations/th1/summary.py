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


def _eq25_is_linear_in_beta() -> bool:
    """Section IV's equations (25), Δf = Σ β_i X_i f at each picked point, are linear in the unknowns β_i: their
    Hessian in β vanishes (f a generic smooth function)."""
    beta = sp.symbols("beta1:9")
    f = sp.Function("f")
    fx, fy = sp.diff(f(X, Y), X), sp.diff(f(X, Y), Y)
    rhs = sum(b * (xi * fx + eta * fy) for b, (xi, eta) in zip(beta, lie.operators()))
    return all(sp.diff(rhs, u, v) == 0 for u in beta for v in beta) and any(sp.diff(rhs, u) != 0 for u in beta)


def linear_check() -> Evidence:
    """Result 3: Section IV's method solves (25), linear in the β_i; and, as the remark adds, the a_i follow from
    corresponding points by a linear solve of (10): 4 generic pairs already give a unique solution."""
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
    linear25 = _eq25_is_linear_in_beta()
    holds = sol is not None and sol == a_true and linear25
    return Evidence(holds, holds, r"a = M^{-1} b\ (8 \times 8,\ \text{exact})",
                    f"Section IV's method: (25) at 8 or more points is a system linear in the β_i (its Hessian in β "
                    f"vanishes, symbolically: {linear25}), solved by least squares; (25) holds to first order in β "
                    f"only (th1.eq25), so that method gives the a_i to that order. The remark: (10) times its "
                    f"denominator is linear in a1..a8: a1X + a2Y + a3 − a7XX' − a8YX' = X', a4X + a5Y + a6 − a7XY' − "
                    f"a8YY' = Y'. With 4 generic point pairs the 8 × 8 system has det = {M.det()} ≠ 0 (exact "
                    f"rationals) and returns the true a_i. So linear equations suffice; 4 pairs (not 8) are already "
                    f"enough (cf. Part III).")
