"""Solvers 4 and 6 (Part I: small rotation via the sextic, pure translation) against 50-digit scenes."""
from __future__ import annotations

import numpy as np
import pytest

from eqaudit.codegen.verify import errors, planar_small_motion_cases, planar_translation_cases

ERR_NONFINITE, ERR_DEGENERATE, ERR_NO_SOLUTION, ERR_ARGUMENT = -1, -2, -3, -4


@pytest.fixture(scope="module")
def small():
    return planar_small_motion_cases(400, "tests")


@pytest.fixture(scope="module")
def translation():
    return planar_translation_cases(1000, "tests")


def test_small_motion_truth_among_the_solutions(solve, small):
    out, st = solve("planar_small_motion", small.inputs)
    err = errors(small, out, st)
    assert np.all(st >= 1) and err.max() < 1e-9 and np.median(err) < 1e-13


def test_small_motion_solutions_satisfy_the_model(solve, small, npm):
    """Every returned solution, not only the true one, reproduces a1..a8 through (12)."""
    from eqaudit.derivations.th1 import elimination as d
    import sympy as sp
    f = sp.lambdify((*d.A, d.F, d.dxpp, d.dypp, d.app, d.bpp, d.cbar, *d.phi), d.pure_parameters_scaled())
    out, st = solve("planar_small_motion", small.inputs[:100])
    for x, o, n in zip(small.inputs, out, st):
        for sol in o.reshape(6, 8)[:n]:
            assert np.allclose(f(*x[:9], *sol), x[:8], rtol=1e-8, atol=1e-8)
            assert 1 + sol[4] > 0


def test_c_and_numpy_agree_on_the_solution_count(lib, npm, small):
    assert np.array_equal(lib.planar_small_motion(small.inputs)[1], npm.planar_small_motion(small.inputs)[1])


def test_translation_truth(solve, translation):
    out, st = solve("planar_translation", translation.inputs)
    err = errors(translation, out, st)
    assert np.all(st == 1) and err.max() < 1e-13


def test_error_codes(solve, small, translation):
    x = small.inputs[:3].copy()
    x[0, 9] = -1.0                    # tol < 0
    x[1, 3] = np.nan
    x[2, :8] = [1, 0, 0, 0, 1, 0, 0, 0]  # identity motion: the sextic vanishes identically
    out, st = solve("planar_small_motion", x)
    assert list(st) == [ERR_ARGUMENT, ERR_NONFINITE, ERR_DEGENERATE] and np.isnan(out).all()
    y = translation.inputs[:3].copy()
    y[0, 6] = 0.0                     # a7 = 0: Δy'' = a4 / (F a7) is undefined
    y[1, 8] = np.inf
    out, st = solve("planar_translation", y)
    assert list(st) == [ERR_DEGENERATE, ERR_NONFINITE, 1] and np.isnan(out[:2]).all()
