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
