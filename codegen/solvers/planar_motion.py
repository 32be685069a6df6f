"""Solver 5: motion and plane from the pure parameters, Theorems I-III of Part II (Tsai, Huang, Zhu).

The solution formulas are :func:`part2.theorem2_solutions` (λ1 > λ2 > λ3, two solutions),
:func:`part2.theorem1_solution` (λ1 = λ2 != λ3; the mirror case λ1 != λ2 = λ3 is the same
theorem with the SVD columns taken in reverse order, which keeps s = det U det V) and
:func:`part2.theorem3_solution` (λ1 = λ2 = λ3, s = +1: a pure rotation), all generated with
the plane scale w = 1; the template fixes the scale (|n| = 1) and the sign.
"""
from __future__ import annotations

import sympy as sp

from eqaudit.derivations.th2 import theorems as d

from ..printing import step
from ..spec import Solver

P2 = "eqaudit.derivations.th2.theorems"
NAMES = {**{d.U[i, j]: f"U{i + 1}{j + 1}" for i in range(3) for j in range(3)},
         **{d.V[i, j]: f"V{i + 1}{j + 1}" for i in range(3) for j in range(3)},
         d.lam[0]: "l1", d.lam[1]: "l2", d.lam[2]: "l3", d.s: "s"}
SOL = ("R11", "R12", "R13", "R21", "R22", "R23", "R31", "R32", "R33", "t1", "t2", "t3", "n1", "n2", "n3")


def _flat(sol: dict) -> tuple:
    return (*sol["R"], *sol["delta"], *sol["normal"])


def _names(tag: str) -> tuple:
    return tuple(f"{tag}_{n}" for n in SOL)


def blocks():
    rev = sp.Matrix.hstack(*[d.U[:, j] for j in (2, 1, 0)]), sp.Matrix.hstack(*[d.V[:, j] for j in (2, 1, 0)])
    plus, minus = d.theorem2_solutions(scale=1)
    return {
        "sign": [step("s = det U det V (Part II, Theorem I)", ("s",), (d.U.det() * d.V.det(),), NAMES)],
        "theorem2": [step(f"{P2}.theorem2_solutions", _names("a") + _names("b"), _flat(plus) + _flat(minus),
                          NAMES)],
        "theorem1": [step(f"{P2}.theorem1_solution", _names("a"), _flat(d.theorem1_solution(scale=1)), NAMES)],
        "theorem1_mirror": [step(f"{P2}.theorem1_solution (columns reversed: λ1 != λ2 = λ3)", _names("a"),
                                 _flat(d.theorem1_solution(d.lam[2], d.lam[0], rev[0], rev[1], scale=1)),
                                 NAMES)],
        "theorem3": [step(f"{P2}.theorem3_solution (s = +1)", _names("a")[:9],
                          tuple(d.theorem3_solution(sign=1, m=sp.Matrix([0, 0, 1]), scale=1)["R"]), NAMES)],
    }


SOLVER = Solver(
    name="planar_motion",
    title="Planar patch: motion and plane from the pure parameters (Tsai, Huang, Zhu, Part II, Theorems I-III)",
    sources=("eqaudit.derivations.th2.theorems",),
    doc="""\
in  = {A11, A12, ..., A33 (row-major A of eq. (7), any non-zero scale), tol, then npts
      image points X_1, Y_1, ..., X_npts, Y_npts at t1 (F = 1; npts may be 0)}.
out = up to 2 solutions of 16 values: {R (3x3 row-major), t (3), n (3), case}, with the
      scale convention |n| = 1: the plane is n . x = d at t1 and t = Delta / d, so that
      k A = R + t n^T (eq. (9)); case is 1, 2 or 3 (the theorem that applied).
      The sign of (t, n) is fixed by n_3 > 0 when npts = 0 (the plane crosses the optical
      axis in front of the camera; an n_3 zero to rounding leaves it to rounding); when npts > 0 by the points lying in front of the
      camera at t1, and a solution is kept only if every point is in front at t1 and t2.
      The pure parameters fix A only up to sign (k may be negative): with npts > 0 the
      sign is chosen so that the first point has positive depth at t2, (k A m)_3 > 0;
      with npts = 0, k > 0 is assumed.
Multiplicities: lambda_i = lambda_j when (lambda_i - lambda_j) <= tol * lambda_1
(tol = 1e-12 is a good default: both Theorem II solutions are kept down to |t|/d = 1e-8;
Theorem II's formulas lose about eps / gap digits, a larger tol trades that for an error ~ gap).
Near Theorem I's fold (estimated formula error eps l2 / sqrt(gap (l1 - l3)) above 3e-14) a
Theorem II solution is refined by one Newton step on k A = R + t n^T with residuals in twice
the precision, to the exact decomposition of the given A.
Theorem III (all equal, det A > 0) gives R = U V^T, t = 0 and n = 0 (undetermined).
Every solution returned is a rotation, |R^T R - I| <= 1e-12, with |n| = 1 (Theorem III:
t = n = 0) and |R + t n^T - k A| <= (1e-12 + r) |R + t n^T| (Frobenius norms, k by least
squares; r = 0 for Theorem II, r = 2 tol for Theorems I and III, which treat singular
values within tol lambda1 as equal);
when the Newton system of the refinement is singular or its step is not a polish (every
entry moving by at most 1e-6, relative), the unrefined solution is returned.
in and out must not overlap.
Returns the number of solutions (1 or 2); EQ_ERR_NONFINITE; EQ_ERR_ARGUMENT (npts < 0,
tol outside [0, 1)); EQ_ERR_DEGENERATE (A of rank <= 1, lambda2 <= EQ_DEGENERATE_RTOL
lambda1, A = 0 included; or all singular values equal with det A < 0: a family of motions,
no unique answer); EQ_ERR_NO_SOLUTION (no solution puts the points in front of the camera).""",
    n_in="10 + 2 * npts", n_out="32", args=("int npts",), blocks=blocks, own_batch=True)
