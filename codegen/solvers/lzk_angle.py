"""Solver 2: the turntable rotation angle from one correspondence (Li, Zang, Klette, Section 3).

From the corrected derivation :func:`eqaudit.derivations.lzk.section3.tan_half_angle`:
tan(θ/2) = num / den; θ = 2 atan2(num, den) with the sign of den made positive, so
θ = ±π (den = 0) needs no special case and only num = den = 0 is degenerate.
"""
from __future__ import annotations

import sympy as sp

from eqaudit.derivations.lzk import section3 as d

from ..printing import magnitude, step
from ..spec import Solver

NAMES = {d.a1: "a1", d.a2: "a2", d.a3: "a3", d.b1: "b1", d.b2: "b2", d.b3: "b3",
         d.c1: "c1", d.c2: "c2", d.c3: "c3"}


def blocks():
    num, den = sp.fraction(sp.factor(d.tan_half_angle()))
    return {"angle": [step("eqaudit.derivations.lzk.section3.tan_half_angle", ("num", "den", "scale"),
                           (sp.expand(num), sp.expand(den), magnitude(num) + magnitude(den)), NAMES)]}


SOLVER = Solver(
    name="lzk_angle",
    title="Turntable rotation angle from one correspondence (Li, Zang, Klette, Section 3, model of [5])",
    sources=("eqaudit.derivations.lzk.section3",),
    doc="""\
in  = {a1, a2, a3, b1, b2, b3, c1, c2, c3}: the viewing rays a (view 1) and b (view 2) of
      one surface point and the camera position c, in the notation of [5] (eqs. (6)-(8):
      z1 a - c = R(theta) (z2 b - c), R(theta) a rotation about the vertical third axis).
out = {theta}: the rotation angle in (-pi, pi], from tan(theta/2) in the closed form of the
      corrected derivation (the printed eqs. (13)-(19) are audited in report/audit.md).
Returns 1, EQ_ERR_NONFINITE, or EQ_ERR_DEGENERATE when numerator and denominator of
tan(theta/2) both vanish to EQ_DEGENERATE_RTOL (the angle is undetermined).""",
    inputs=tuple(NAMES.values()), n_in="9", n_out="1", blocks=blocks)
