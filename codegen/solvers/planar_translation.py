"""Solver 6: pure translation in closed form (Tsai & Huang, Part I, the case of eq. (18)).

From :func:`eqaudit.derivations.th1.elimination.pure_translation` (φ = 0; derived by a lex
Groebner basis of the eight equations (12)); degenerate where one of its denominators vanishes.
"""
from __future__ import annotations

from eqaudit.derivations.th1 import elimination as d

from ..printing import nonzero_denominators, step
from ..spec import Solver

NAMES = {**{a: f"a{i + 1}" for i, a in enumerate(d.A)}, d.F: "F"}
OUT = {d.dxpp: "dxpp", d.dypp: "dypp", d.app: "app", d.bpp: "bpp", d.cbar: "cbar"}


def blocks():
    sol = d.pure_translation()
    exprs = [sol[k] for k in OUT]
    return {"translation": [step("eqaudit.derivations.th1.elimination.pure_translation", ("ok", *OUT.values()),
                                 (nonzero_denominators(exprs), *exprs), NAMES)]}


SOLVER = Solver(
    name="planar_translation",
    title="Planar patch, pure translation in closed form (Tsai & Huang, Part I, eq. (18) corrected)",
    sources=("eqaudit.derivations.th1.elimination",),
    doc="""\
in  = {a1, ..., a8, F}: the eight pure parameters (Part I eq. (9)) and the focal length.
out = {dxpp, dypp, app, bpp, cbar}: the unknowns of eq. (13) for phi = 0: the translation
      Delta = Delta_z (dx'', dy'', 1) and the plane (a'', b'', c_bar) = Delta_z (a, b, c).
Returns 1; EQ_ERR_NONFINITE; EQ_ERR_DEGENERATE when a denominator of the closed form
vanishes to EQ_DEGENERATE_RTOL (e.g. a7 = 0 or a8 = 0: the translation has no component
that the formula can read off).""",
    inputs=tuple(NAMES.values()), n_in="9", n_out="5", blocks=blocks)
