"""Solver 5 (Part II, Theorems I-III) against 50-digit forward-model motions, and its error codes."""
from __future__ import annotations

import random

import mpmath
import numpy as np
import pytest

from eqaudit.codegen.verify import _motion_model, errors, planar_motion_cases

ERR_NONFINITE, ERR_DEGENERATE, ERR_NO_SOLUTION, ERR_ARGUMENT = -1, -2, -3, -4


@pytest.fixture(scope="module", params=["I", "II", "III"])
def cases(request):
    return request.param, planar_motion_cases(400 if request.param == "II" else 150, "tests", request.param)


def test_truth_found_with_the_theorem_that_applies(solve, cases):
    case, c = cases
    out, st = solve("planar_motion", c.inputs, *c.args)
    err = errors(c, out, st)
    assert np.all((st >= 1) & (st <= 2)) if case == "II" else np.all(st == 1)
    assert err.max() < 1e-12, err.max()
    assert np.all(out[:, 15] == {"I": 1, "II": 2, "III": 3}[case])


def test_rotations_are_proper_and_k_A_decomposes(solve, cases):
    case, c = cases
    out, st = solve("planar_motion", c.inputs, *c.args)
    for row, a, n in zip(out, c.inputs, st):
        A = a[:9].reshape(3, 3)
        for sol in row.reshape(2, 16)[:n]:
            R, t, nv = sol[:9].reshape(3, 3), sol[9:12], sol[12:15]
            assert abs(np.linalg.det(R) - 1) < 1e-12 and np.abs(R.T @ R - np.eye(3)).max() < 1e-12
            H = R + np.outer(t, nv)
            k = np.linalg.svd(A, compute_uv=False)[1]      # k = ±1 / λ2 (Part II): H = ±A / λ2
            assert min(np.abs(H - A / k).max(), np.abs(H + A / k).max()) < 1e-11 * np.abs(A).max() / k


def test_without_points_both_theorem_II_solutions_with_n3_positive(solve):
    c = planar_motion_cases(200, "tests")
    out, st = solve("planar_motion", c.inputs[:, :10], 0)
    assert np.all(st == 2)
    sols = out.reshape(-1, 2, 16)
    assert np.all(sols[:, :, 14] > 0) and np.allclose(np.linalg.norm(sols[:, :, 12:15], axis=-1), 1)


def test_cheirality_filter_agrees_with_the_model(solve):
    """With four far points, a solution is kept iff every point is in front at t1 and t2."""
    c = planar_motion_cases(200, "tests")
    far = np.array([50.0, 0, -50, 0, 0, 50, 0, -50])
    x = np.hstack([c.inputs[:, :10], np.tile(far, (len(c.inputs), 1))])
    out, st = solve("planar_motion", x, 4)
    ref, _ = solve("planar_motion", c.inputs[:, :10], 0)
    m = np.c_[far.reshape(4, 2), np.ones(4)]
    for o, s, r in zip(out, st, ref):
        expect = []
        for sol in r.reshape(2, 16):
            R, t, n = sol[:9].reshape(3, 3), sol[9:12], sol[12:15]
            for sign in (1, -1):
                v = m @ (sign * n)
                if np.all(v > 0) and np.all((m @ R.T)[:, 2] + sign * t[2] * v > 0):
                    expect.append(sign * n)
        assert s == (len(expect) if expect else ERR_NO_SOLUTION)
        for k, n in enumerate(expect):
            assert np.allclose(o[16 * k + 12:16 * k + 15], n)


def test_error_codes(solve, lib):
    A = np.eye(3).ravel()
    rows = np.array([np.r_[np.zeros(9), 1e-9],                       # A = 0
                     np.r_[np.diag([1.0, 1, -1]).ravel(), 1e-9],      # equal singular values, det A < 0
                     np.r_[A, -1.0],                                  # tol < 0
                     np.r_[A[:8], np.nan, 1e-9]])
    out, st = solve("planar_motion", rows, 0)
    assert list(st) == [ERR_DEGENERATE, ERR_DEGENERATE, ERR_ARGUMENT, ERR_NONFINITE]
    assert np.isnan(out).all()
    o, rc = solve("planar_motion", np.r_[A, 1e-9], 0)
    assert rc == 1 and np.allclose(o[:9], A) and o[15] == 3
    assert lib.planar_motion.__call__ and lib.dll.eq_planar_motion(-1, o.ctypes.data, o.ctypes.data) == ERR_ARGUMENT


@pytest.mark.parametrize("npts", [0, 1])
def test_batch_matches_single_calls(lib, npts):
    """The batch in the single-call code (EQ_ISA_NONE) interleaves the SVDs of EQ_LANES instances:
    the same answers as one call each, for a count that is not a multiple of the lanes and with
    error rows among good ones (the vector variants: tests/codegen/test_batch_simd.py)."""
    rows = planar_motion_cases(23, "tests").inputs[:, :10 + 2 * npts].astype(float)
    rows[4, 2] = np.nan
    rows[9, 9] = -1.0
    rows[10, :9] = 0.0
    out, st = lib.planar_motion_isa(-1, rows, npts)
    for row, o, s in zip(rows, out, st):
        o1, s1 = lib.planar_motion(row, npts)
        assert s1 == s and np.array_equal(o1[: 16 * max(s1, 0)], o[: 16 * max(s, 0)])
    assert list(st[[4, 9, 10]]) == [ERR_NONFINITE, ERR_ARGUMENT, ERR_DEGENERATE]
    assert (st[st > 0] >= 1).sum() == 20
    assert np.all(lib.planar_motion(rows[:, :8], -1)[1] == ERR_ARGUMENT)


def _near_fold(count: int, seed: int = 3):
    """Motions near Theorem I's fold (t = 0.02 (R n + u), |u| <= 0.3 sqrt(3): where the two solutions
    of Theorem II merge): A at 50 digits from the model, the truth (R, t, n) with |n| = 1."""
    A_of, R_of = _motion_model()
    rng, rows, truth = random.Random(seed), [], []
    with mpmath.workdps(50):
        while len(rows) < count:
            q = [mpmath.mpf(rng.uniform(-1, 1)) for _ in range(4)]
            R = R_of(*q)
            n = [mpmath.mpf(rng.uniform(-0.4, 0.4)), mpmath.mpf(rng.uniform(-0.4, 0.4)), mpmath.mpf(1)]
            n = [v / mpmath.sqrt(sum(x * x for x in n)) for v in n]
            Rn = [sum(R[3 * i + j] * n[j] for j in range(3)) for i in range(3)]
            t = [mpmath.mpf("0.02") * (Rn[i] + mpmath.mpf(rng.uniform(-0.3, 0.3))) for i in range(3)]
            if R[8] + t[2] * n[2] < 0.3:
                continue
            rows.append([float(v) for v in A_of(*q, *t, *n)] + [1e-12])
            truth.append([float(v) for v in [*R, *t, *n]])
    return np.array(rows), np.array(truth)


def test_near_the_fold_the_solution_is_refined_to_the_exact_decomposition(lib, npm, monkeypatch):
    """Theorem II's formulas lose ~eps / sqrt(gap) near the fold; the refinement step (a Newton step
    with residuals in twice the precision: eq_planar_refine, and _planar_refine in NumPy) brings
    R, t, n to 1e-13, where the same formulas unrefined are off by more.  In the C batch each vector
    variant refines the block's own solutions (two whole blocks of EQ_SIMD_W = 32 lanes)."""
    rows, truth = _near_fold(64)
    sv = np.linalg.svd(rows[:, :9].reshape(-1, 3, 3), compute_uv=False)
    assert np.median(np.minimum(sv[:, 0] - sv[:, 1], sv[:, 1] - sv[:, 2]) / (sv[:, 0] - sv[:, 2])) < 0.03

    def worst(solve):
        out, st = solve(rows, 0)
        assert np.all(st == 2)
        return np.abs(out.reshape(-1, 2, 16)[:, :, :15] - truth[:, None, :]).max(axis=-1).min(axis=1).max()

    refined = {"C": worst(lib.planar_motion), "NumPy": worst(npm.planar_motion)}
    for isa in range(lib.eq_batch_isa() + 1):
        refined[f"C variant {isa}"] = worst(lambda x, npts: lib.planar_motion_isa(isa, x, npts))
    monkeypatch.setattr(npm, "REFINE_ERROR", np.inf)
    assert max(refined.values()) < 1e-13 < worst(npm.planar_motion), refined


def test_numpy_blocks_give_the_bits_of_one_block(npm, monkeypatch):
    """The NumPy batch runs BLOCK rows at a time and refines all blocks' rows near the fold at once:
    blocks of 5 rows (the last one shorter) give the bits of one block, error rows and refined
    solutions included."""
    rows = np.concatenate([_near_fold(16)[0], planar_motion_cases(21, "tests").inputs[:, :10].astype(float)])
    rows[[3, 20], 2] = np.nan
    rows[7, 9] = -1.0
    rows[30, :9] = 0.0
    one_block = npm.planar_motion(rows, 0)
    monkeypatch.setattr(npm, "BLOCK", 5)
    blocks = npm.planar_motion(rows, 0)
    assert np.array_equal(one_block[1], blocks[1]) and np.array_equal(one_block[0], blocks[0], equal_nan=True)
    assert list(blocks[1][[3, 20, 7, 30]]) == [ERR_NONFINITE, ERR_NONFINITE, ERR_ARGUMENT, ERR_DEGENERATE]
    assert np.isnan(blocks[0][[3, 20, 7, 30]]).all()
    monkeypatch.setattr(npm, "REFINE_ERROR", np.inf)
    unrefined = npm.planar_motion(rows, 0)[0]
    refined = ((unrefined != blocks[0]) & ~np.isnan(unrefined)).any(axis=1)
    assert refined[:16].sum() >= 8, refined
