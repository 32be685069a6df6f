"""The two equations one correspondence gives for the eight pure parameters (Part III (5)-(6)),
from :func:`eqaudit.derivations.th3.systems.four_point_system`, made homogeneous in
h = (a1, ..., a8, 1): rows r with r . h = 0 (so that least squares can normalise freely).
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from eqaudit.derivations.th3 import systems as part3

SOURCE = "eqaudit.derivations.th3.systems.four_point_system"
X, Y, Xp, Yp = part3.Xs[1], part3.Ys[1], part3.Xps[1], part3.Yps[1]
NAMES = {X: "X", Y: "Y", Xp: "Xp", Yp: "Yp"}


@lru_cache(maxsize=None)
def correspondence_rows() -> tuple[tuple[sp.Expr, ...], tuple[sp.Expr, ...]]:
    """Two rows of 9 coefficients (in X_1, Y_1, X'_1, Y'_1): ``M a = rhs`` as ``[M | -rhs] . (a, 1) = 0``."""
    M, rhs, _ = part3.four_point_system(points=(1,))
    return tuple(tuple(M[i, :]) + (-rhs[i],) for i in range(2))
