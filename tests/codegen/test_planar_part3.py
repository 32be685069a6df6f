"""Solvers 3 and 7 (Part III: pure parameters from correspondences; three views) against 50-digit scenes."""
from __future__ import annotations

import numpy as np
import pytest

from eqaudit.codegen.verify import errors, planar_points_cases, planar_three_views_cases

ERR_NONFINITE, ERR_DEGENERATE, ERR_NO_SOLUTION, ERR_ARGUMENT = -1, -2, -3, -4


@pytest.fixture(scope="module")
def four():
    return planar_points_cases(400, "tests", 4)


@pytest.fixture(scope="module")
def eight():
    return planar_points_cases(300, "tests", 8)


@pytest.fixture(scope="module")
def three():
    return planar_three_views_cases(300, "tests")


def _well_conditioned(cases):
    """Instances whose 8x8 four-point system has condition number below 1e6."""
    import sympy as sp
    from eqaudit.codegen.solvers.planar_rows import X, Xp, Y, Yp, correspondence_rows
    rows = sp.lambdify((X, Y, Xp, Yp), [list(r[:8]) for r in correspondence_rows()])
    conds = []
    for x in cases.inputs[:, :16].reshape(-1, 4, 4):
        M = np.array([r for p in x for r in rows(*p)], dtype=float)
        conds.append(np.linalg.cond(M))
    return np.array(conds) < 1e6


def test_four_points_truth(solve, four):
    out, st = solve("planar_pure4", four.inputs)
    err = errors(four, out, st)
    good = _well_conditioned(four)
    assert np.all(st == 1) and good.mean() > 0.9
    assert err[good].max() < 1e-10 and np.median(err) < 1e-14


def test_least_squares_truth(solve, eight, four):
    out, st = solve("planar_pure_lsq", eight.inputs, 8)
    err = errors(eight, out, st)
    assert np.all(st == 1) and np.quantile(err, 0.99) < 1e-10 and np.median(err) < 1e-14
    out4, st4 = solve("planar_pure_lsq", four.inputs, 4)      # N = 4: the exact solution again
    assert np.all(st4 == 1) and np.median(errors(four, out4, st4)) < 1e-12   # normal equations: squared cond


def test_three_views_unique_truth(solve, three):
    out, st = solve("planar_three_views", three.inputs, 4)
    err = errors(three, out, st)
    assert np.all(st == 1) and err.max() < 1e-11


def test_three_views_without_points(solve, three):
    """Without points: n_3 > 0 and k > 0 are assumed (the scenes have n_3 > 0; k12, k23 > 0 is
    selected here from the truth: H_33 of the motions t1 -> t2 and t2 -> t3)."""
    t = three.truth
    n = t[:, 24:27]
    H21 = t[:, :9].reshape(-1, 3, 3) + t[:, 9:12, None] * n[:, None, :]
    H23 = t[:, 12:21].reshape(-1, 3, 3) + t[:, 21:24, None] * n[:, None, :]
    k_positive = (np.linalg.inv(H21)[:, 2, 2] > 0) & (H23[:, 2, 2] > 0)
    assert k_positive.mean() > 0.5
    out, st = solve("planar_three_views", three.inputs[k_positive, :19], 0)
    assert np.all(st == 1)
    assert errors(type(three)(three.inputs[k_positive], t[k_positive]), out, st).max() < 1e-11


def test_error_codes(solve, four, three):
    x = four.inputs[:3].copy()
    x[0, 8:12] = 0.5 * (x[0, 0:4] + x[0, 4:8])     # third point on the line of the first two (both views)
    x[1, 5] = np.nan
    out, st = solve("planar_pure4", x)
    assert st[0] == ERR_DEGENERATE and st[1] == ERR_NONFINITE and st[2] == 1
    y = np.tile(four.inputs[:1, :16], (2, 1))
    y[0, 8:12] = y[0, 0:4]                          # a repeated point: rank deficient
    y[1, 0] = np.inf
    out, st = solve("planar_pure_lsq", y, 4)
    assert list(st) == [ERR_DEGENERATE, ERR_NONFINITE]
    z = three.inputs[:3].copy()
    z[0, :9] = 0.0                                  # A12 = 0
    z[1, 18] = -1.0                                 # tol < 0
    z[2, 20] = np.nan
    out, st = solve("planar_three_views", z, 4)
    assert list(st) == [ERR_DEGENERATE, ERR_ARGUMENT, ERR_NONFINITE] and np.isnan(out).all()


def test_argument_checks(lib, npm, four):
    with pytest.raises(ValueError):
        npm.planar_pure_lsq(four.inputs, 3)
    assert lib.dll.eq_planar_pure_lsq(3, four.inputs.ctypes.data, np.empty(8).ctypes.data) == ERR_ARGUMENT
