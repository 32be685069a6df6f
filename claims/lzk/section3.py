"""Section 3 of the turntable paper: 3D position from unknown angle, eqs. (6)-(19).

Derivations: :mod:`eqaudit.derivations.lzk.section3` (the model of [5]).
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from eqaudit import Claim, Evidence, PolynomialTarget, PropertyTarget, Target
from eqaudit.derivations.lzk import section3 as d

SOURCE = "000_12f33fbe4c2ed754.txt"
SECTION = "3 3D Position from Unknown Angle"


def _model(i):
    return lambda: Target(derived=d.model_equations()[i], scene=d.SCENE)


def _z1(i):
    return lambda: Target(derived=sp.Eq(d.z1, d.z1_from(i)), scene=d.SCENE)


def _ratio():
    return Target(derived=sp.Eq(d.z1_from(0), d.z1_from(1)), scene=d.SCENE)


def _claim(key, label, latex, formula, target, **kw):
    return Claim(id=f"lzk.{key}", source=SOURCE, label=label, section=SECTION, latex=latex,
                 formula=formula, target=target, **kw)


CLAIMS = [
    _claim("eq6", "(6)", r"z_1a_1-c_1 = (z_2b_1-c_1)\cos\theta-(z_2b_2-c_2)\sin\theta",
           "z1*a1 - c1 = (z2*b1 - c1)*cos(theta) - (z2*b2 - c2)*sin(theta)", _model(0)),
]
