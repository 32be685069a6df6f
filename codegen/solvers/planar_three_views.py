"""Solver 7: the unique motion from three views (Tsai & Huang, Part III, Section IV).

Part III's argument, as an algorithm: the motions t2 -> t1 (A21 = A12^-1, eq. (36)) and
t2 -> t3 (A23) see the same plane at t2; each has at most two solutions (Part II), and
the theorem says exactly one pair agrees on the plane's normal.  The reverse motion's
matrix is :func:`eqaudit.derivations.th3.systems.invert`; each decomposition is
:func:`.planar_motion`'s.
"""
from __future__ import annotations

import sympy as sp

from eqaudit.derivations.th3 import systems as part3

from ..printing import nonzero_denominators, step
from ..spec import Solver

A12 = sp.Matrix(3, 3, sp.symbols("A1:10", real=True))


def blocks():
    inv = part3.invert(A12)
    names = {s: str(s) for s in A12}
    return {"inverse": [step("eqaudit.derivations.th3.systems.invert (A21 = A12^-1, Part III eq. (36))",
                             ("ok",) + tuple(f"B{i + 1}" for i in range(9)),
                             (nonzero_denominators(list(inv)), *inv), names)]}


SOLVER = Solver(
    name="planar_three_views",
    title="Planar patch: the unique motion from three views (Tsai & Huang, Part III, Section IV)",
    sources=("eqaudit.derivations.th2.theorems", "eqaudit.derivations.th3.systems"),
    doc="""\
in  = {A12 (9, row-major, the pure parameters t1 -> t2), A23 (9, t2 -> t3), tol, then npts
      image points X_1, Y_1, ..., in view 2 (npts may be 0)}.
out = {R21 (9), t21 (3), R23 (9), t23 (3), n (3)}: the motions from t2 to t1 and from t2 to
      t3 and the unit normal of the plane at t2, with the plane n . x = d at t2 and
      t21 = Delta_21 / d, t23 = Delta_23 / d (the convention of eq_planar_motion, same d).
      The motion t1 -> t2 is R21^T, -R21^T t21.
The solutions of eq_planar_motion for A21 = A12^-1 and for A23 are paired by their plane
normals at t2; the pair that agrees (|n_a - n_b| <= EQ_THREE_VIEW_NTOL) is the answer.
Returns 1; EQ_ERR_NONFINITE; EQ_ERR_ARGUMENT (npts < 0, tol outside [0, 1)); EQ_ERR_DEGENERATE (A12
singular, a decomposition degenerate, or no unique agreeing pair, e.g. the motions share
both candidate normals or one of them is a pure rotation); EQ_ERR_NO_SOLUTION (no pair
agrees).""",
    n_in="19 + 2 * npts", n_out="27", args=("int npts",), blocks=blocks, own_batch=True)
