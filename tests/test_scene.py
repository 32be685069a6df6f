"""Scenes: admissible points of a model, drawn as exact rationals."""
from __future__ import annotations

import random

import pytest
import sympy as sp

from eqaudit import Scene


def test_a_scene_refuses_a_value_for_a_parameter():
    """A parameter is drawn, not computed: a value given for it would be ignored silently (the bug that gave
    Part II's k < 0 scene the frame's s instead of det U det V), so the scene refuses it."""
    a, b = sp.symbols("a b")
    with pytest.raises(ValueError, match="parameters given values: a"):
        Scene("bad", (a,), {a: -a, b: 2 * a}, lambda rng: {a: sp.Integer(1)})
    ok = Scene("ok", (a,), {a: a, b: 2 * a}, lambda rng: {a: sp.Rational(random.Random(0).randint(1, 5))})
    assert ok.points(1, 30)[0][b] == 2 * ok.points(1, 30)[0][a]


def _built_in_claim(unbuilt_y, built_in=""):
    """y = 2 x on a scene that builds y = 2 x in; its unbuilt points give y = unbuilt_y(x)."""
    import mpmath
    from eqaudit import Claim, Target
    x, y, t = sp.symbols("x y t")
    with mpmath.workdps(50):
        xs = [mpmath.mpf(v) for v in ("0.3", "1.7", "2.9")]
        unbuilt = [{t: v, x: v, y: unbuilt_y(v)} for v in xs]
    scene = Scene("toy", (t,), {t: t, x: t, y: 2 * t}, lambda rng: {t: sp.Rational(rng.randint(1, 9), 7)},
                  unbuilt=lambda: unbuilt)
    target = Target(derived=sp.Eq(y, 2 * x), scene=scene, built_in=built_in)
    return Claim(id="toy.eq1", source="test", label="(1)", section="S", latex="y = 2x", formula="y = 2*x",
                 target=lambda: target)


def test_a_statement_must_agree_where_the_scene_does_not_build_it_in():
    """On the scene y = 2x holds by construction; at unbuilt points where y = 3x it is a discrepancy there, and
    where y = 2x holds too it is confirmed (with a proof) or, if the target says the scene builds it in, only
    confirmed numerically."""
    from eqaudit.verdict import judge
    wrong = judge(_built_in_claim(lambda v: 3 * v))
    assert wrong.verdict == "discrepancy" and "drawn without" in wrong.summary and wrong.counterexample["left"]
    assert judge(_built_in_claim(lambda v: 2 * v)).verdict == "confirmed"
    built = judge(_built_in_claim(lambda v: 2 * v, built_in="y = 2x is how y is drawn"))
    assert built.verdict == "confirmed_numerically" and "by its construction" in built.summary
    with pytest.raises(ValueError, match="no unbuilt points"):
        from eqaudit import Target
        Target(derived=sp.Integer(0), scene=Scene("bare", (), {}, lambda rng: {}), built_in="x")


def test_a_repair_must_hold_where_the_scene_does_not_build_it_in():
    """z = 3x printed where the scene draws z = 2x: the repair (3x times 2/3) holds on the scene; at unbuilt points
    where z = 5x it does not, so it is not reported there."""
    import mpmath
    from eqaudit import Claim, Target
    from eqaudit.verdict import judge
    x, z, t = sp.symbols("x z t")

    def claim(unbuilt):
        scene = Scene("toy2", (t,), {t: t, x: t, z: 2 * t}, lambda rng: {t: sp.Rational(rng.randint(1, 9), 7)},
                      unbuilt=unbuilt)
        target = Target(derived=sp.Eq(z, 2 * x), scene=scene)
        return Claim(id="toy.eq2", source="test", label="(2)", section="S", latex="z = 3x", formula="z = 3*x",
                     target=lambda: target)
    with mpmath.workdps(50):
        pts = [{t: v, x: v, z: 5 * v} for v in (mpmath.mpf(1) / 3, mpmath.mpf(7) / 5)]
    assert judge(claim(None)).repairs == [r"multiply $3 x$ by $\frac{2}{3}$"]
    with_unbuilt = judge(claim(lambda: pts))
    assert with_unbuilt.verdict == "discrepancy" and with_unbuilt.repairs == []
