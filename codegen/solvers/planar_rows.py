"""Derivation step (in codegen, pending ``derivations/planar/part3.four_point_system``): the two
equations one correspondence gives for the eight pure parameters (Part III eqs. (3)-(5)).

From :func:`eqaudit.derivations.planar.model.moved_image_point`: for every motion the image
map is linear-fractional in (X, Y) with one denominator for both coordinates; with that
denominator's constant term scaled to 1 its coefficients are the pure parameters
(:func:`model.pure_parameters`), so X' (a7 X + a8 Y + 1) = a1 X + a2 Y + a3 and likewise for Y'.
The form is checked against the model, and the two equations are returned homogeneous in
h = (a1, ..., a8, 1), i.e. as rows r with r . h = 0.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from eqaudit.derivations.planar import model

SOURCE = "eqaudit.codegen.solvers.planar_rows.correspondence_rows (from planar.model.moved_image_point)"
Xp, Yp = sp.symbols("Xp Yp", real=True)
H = sp.symbols("h1:10", real=True)


@lru_cache(maxsize=None)
def correspondence_rows() -> tuple[tuple[sp.Expr, ...], tuple[sp.Expr, ...]]:
    """Two rows of 9 coefficients (in X, Y, X', Y') with row . (h1..h9) = 0 for the true h."""
    M = sp.Matrix(3, 3, sp.symbols("m1:10", real=True))
    delta = sp.Matrix(sp.symbols("d1:4", real=True))
    coords = model.moved_image_point(M, delta, focal=1)
    fractions = [sp.fraction(sp.cancel(sp.together(c))) for c in coords]
    den = sp.Poly(fractions[0][1], model.X, model.Y)
    if den != sp.Poly(fractions[1][1], model.X, model.Y) or den.total_degree() != 1:
        raise AssertionError("the image map is not linear-fractional with a shared denominator")
    a = model.pure_parameters(M, delta, focal=1)
    m = (model.X, model.Y, 1)
    # the linear-fractional form with h in place of the coefficients (h9 = the normalised constant 1)
    num_x = sum(H[i] * m[i] for i in range(3))
    num_y = sum(H[3 + i] * m[i] for i in range(3))
    den_h = H[6] * m[0] + H[7] * m[1] + H[8]
    at_model = {**{H[i]: a[i] for i in range(8)}, H[8]: 1}
    for form, coord in zip((num_x / den_h, num_y / den_h), coords):
        if sp.cancel(form.xreplace(at_model) - coord) != 0:
            raise AssertionError("the pure-parameter form does not reproduce the model")
    rows = []
    for prime, num in ((Xp, num_x), (Yp, num_y)):
        eq = sp.expand(prime * den_h - num)
        rows.append(tuple(eq.coeff(h) for h in H))
    return rows[0], rows[1]
