"""Solvers 1 and 2 (turntable paper) against 50-digit forward-model scenes, and their error codes."""
from __future__ import annotations

import numpy as np
import pytest

from eqaudit.codegen.verify import errors, lzk_angle_cases, lzk_depth_cases

ERR_NONFINITE, ERR_DEGENERATE, ERR_NO_SOLUTION = -1, -2, -3


@pytest.fixture(scope="module")
def angle_cases():
    return lzk_angle_cases(2000, "tests")


@pytest.fixture(scope="module")
def depth_cases():
    return lzk_depth_cases(600, "tests")


def test_angle_finds_the_truth(solve, angle_cases):
    out, st = solve("lzk_angle", angle_cases.inputs)
    err = errors(angle_cases, out, st)
    assert np.all(st == 1)
    assert err.max() < 1e-12 and np.median(err) < 1e-15


def test_depth_finds_the_truth(solve, depth_cases):
    out, st = solve("lzk_depth", depth_cases.inputs)
    err = errors(depth_cases, out, st)
    assert np.all(st == 1)
    assert err.max() < 1e-10 and np.median(err) < 1e-13


def test_single_call_matches_batch(lib, angle_cases, depth_cases):
    for name, cases in (("lzk_angle", angle_cases), ("lzk_depth", depth_cases)):
        fn = getattr(lib, name)
        out, st = fn(cases.inputs[:5])
        for i in range(5):
            o, rc = fn(cases.inputs[i])
            assert rc == st[i] and np.array_equal(o, out[i])


def test_angle_error_codes(solve, angle_cases):
    x = angle_cases.inputs[:3].copy()
    x[0, 6:8] = 0.0          # camera on the turntable axis: tan(θ/2) = 0/0
    x[1, 4] = np.nan
    x[2, 0] = np.inf
    out, st = solve("lzk_angle", x)
    assert list(st) == [ERR_DEGENERATE, ERR_NONFINITE, ERR_NONFINITE] and np.isnan(out).all()


def _simple_instance(Z):
    """R = I, T = 0, no distortion: the point (0.4, 0.3, Z) turned by 0.3 about the axis through (0, 0, Z - 1)."""
    f, sx, dxp, dy, cx, cy = 1.0, 1.0, 1e-3, 1e-3, 320.0, 240.0
    P = np.array([0.4, 0.3, Z])
    Tc = np.array([0.0, 0.0, Z - 1.0])
    c, s = np.cos(0.3), np.sin(0.3)
    P2 = Tc + np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]) @ (P - Tc)
    pix = [v for Q in (P, P2) for v in (sx * f * Q[0] / Q[2] / dxp + cx, f * Q[1] / Q[2] / dy + cy)]
    return np.array(pix + [sx, dxp, dy, cx, cy, 0.0, 0.0, f] + list(np.eye(3).ravel()) + [0, 0, 0, 0.0, Z - 1.0])


def test_depth_error_codes(solve):
    good = _simple_instance(5.0)
    behind = _simple_instance(-5.0)
    flat = good.copy()
    flat[3] = flat[8]         # y_b2 = c_y: the second ray is horizontal, a'_2 = 0
    nan = good.copy()
    nan[12] = np.nan
    out, st = solve("lzk_depth", np.array([good, behind, flat, nan]))
    assert list(st) == [1, ERR_NO_SOLUTION, ERR_DEGENERATE, ERR_NONFINITE]
    assert abs(out[0, 8] - 0.3) < 1e-12 and abs(out[0, 0] - 5.0) < 1e-12 and np.isnan(out[1:]).all()


def test_numpy_rejects_malformed_arguments(npm):
    with pytest.raises(ValueError):
        npm.lzk_angle(np.zeros((4, 8)))
    with pytest.raises(TypeError):
        npm.lzk_angle(np.array(["a"] * 9))
    assert npm.lzk_angle(np.zeros((2, 3, 9)))[1].shape == (2, 3)   # leading batch dimensions
