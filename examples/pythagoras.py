"""A user's own claims: ``eqaudit audit examples/pythagoras.py``.

Two statements about a right triangle with legs a, b and hypotenuse c, one of them
with a planted typo, audited against the model (a point on a circle of radius c).
"""
import random

import sympy as sp

from eqaudit import Claim, Scene, Target, rational, symbols

a, b, c, t = symbols("a b c t")


def _draw(rng: random.Random) -> dict:
    return {c: rational(rng, 1, 5), t: rational(rng, 0.1, 2)}


# the model: the legs of a right triangle with hypotenuse c, parametrised rationally by t
SCENE = Scene("pythagoras", (c, t), {c: c, t: t, a: c * (1 - t**2) / (1 + t**2), b: c * 2 * t / (1 + t**2)}, _draw,
              hypotheses=("c > 0",))


def _target():
    """The hypotenuse is the distance between the far ends of the legs (the published claims are checked on the scene)."""
    return Target(derived=sp.Eq(c, sp.sqrt(a**2 + b**2)), scene=SCENE)


CLAIMS = [
    Claim(id="demo.pythagoras", source="any textbook", label="(1)", section="Right triangles",
          latex=r"c^2 = a^2 + b^2", formula="c^2 = a^2 + b^2", target=_target),
    Claim(id="demo.typo", source="a careless copy", label="(2)", section="Right triangles",
          latex=r"c^2 = a^2 + b^3", formula="c^2 = a^2 + b^3", target=_target),
]
