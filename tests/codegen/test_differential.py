"""The C library and the NumPy module agree (issue 12): the same inputs, valid (the verification
cases of :mod:`eqaudit.codegen.verify`), degenerate (constructed) and drawn over the whole
double range, give the same status, and where the status is a solution count the same
solutions, to AGREE relative to max(1, |value|) (both are accurate to ~1e-12 on the valid
cases, README verification table)."""
from __future__ import annotations

from pathlib import Path

import mpmath
import numpy as np
import pytest

from eqaudit.codegen import verify

AGREE = 1e-9
N = 300


def full_range(rng: np.random.Generator, n: int, width: int) -> np.ndarray:
    """n x width doubles with random signs and binary exponents uniform in [-1000, 1000], some 0."""
    x = rng.choice([-1.0, 1.0], (n, width)) * np.ldexp(rng.uniform(0.5, 1.0, (n, width)),
                                                        rng.integers(-1000, 1001, (n, width)))
    x[rng.random((n, width)) < 0.1] = 0.0
    return x


def agree(c, py, per_solution=0):
    """Status equal everywhere; where it is a count k, each of the k solutions of C (per_solution
    values each; 0: one solution, the whole row) equals one of NumPy's (their order may differ:
    the SVDs' sign conventions differ)."""
    (c_out, c_st), (p_out, p_st) = c, py
    assert np.array_equal(c_st, p_st), np.flatnonzero(c_st != p_st)[:10]
    per = per_solution or c_out.shape[1]
    for i in np.flatnonzero(c_st > 0):
        k = int(c_st[i])
        a, b = c_out[i, :k * per].reshape(k, per), p_out[i, :k * per].reshape(k, per)
        diff = np.abs(a[:, None, :] - b[None, :, :]) / np.maximum(1.0, np.abs(a[:, None, :]))
        assert diff.max(axis=2).min(axis=1).max() <= AGREE, (i, a, b)


def rank_one_and_friends(rng: np.random.Generator) -> np.ndarray:
    """planar_motion inputs (npts = 0, tol 1e-12) that must be EQ_ERR_DEGENERATE or decompose alike:
    rank 1 (issue 12's example among them), rank 0, c R (Theorem III) and -c R (degenerate)."""
    rows = [[.5, .5, .5, .25, .25, .25, .25, .25, .25]]
    for _ in range(40):
        rows.append(np.outer(rng.standard_normal(3), rng.standard_normal(3)).ravel())
        R, _ = np.linalg.qr(rng.standard_normal((3, 3)))
        R *= np.sign(np.linalg.det(R))
        rows += [2.5 * R.ravel(), -2.5 * R.ravel()]
    rows.append(np.zeros(9))
    return np.c_[np.array(rows), np.full(len(rows), 1e-12)]


@pytest.mark.parametrize("name", ["planar_motion", "planar_translation", "planar_pure4", "planar_three_views",
                                  "lzk_angle", "lzk_depth", "planar_small_motion"])
def test_valid_inputs_agree(lib, npm, name):
    cases = verify.CASES[name](N, "differential")
    agree(getattr(lib, name)(cases.inputs, *cases.args), getattr(npm, name)(cases.inputs, *cases.args),
          cases.per_solution)


def test_degenerate_planar_motion_agrees(lib, npm):
    x = rank_one_and_friends(np.random.default_rng(12))
    c, py = lib.planar_motion(x, 0), npm.planar_motion(x, 0)
    agree(c, py, 16)
    assert c[1][0] == -2  # EQ_ERR_DEGENERATE for the rank-1 A of issue 12 (was EQ_ERR_NO_SOLUTION in C)
    assert set(c[1][1::3]) == {-2}  # every rank-1 A


@pytest.mark.parametrize("tol", [1.0, 1.5, -1e-300])
def test_tolerance_outside_0_1_is_an_argument_error(lib, npm, tol):
    x = verify.CASES["planar_motion"](4, "differential").inputs.copy()
    x[:, 9] = tol
    for solver in (lib, npm):
        assert set(solver.planar_motion(x, 1)[1]) == {-4}


@pytest.mark.parametrize("name, width, args", [("planar_translation", 9, ()), ("planar_pure4", 16, ()),
                                               ("lzk_angle", 9, ())])
def test_full_range_inputs_agree(lib, npm, name, width, args):
    """Every double: the statuses agree and so do the solutions (where the C solver calls them valid)."""
    x = full_range(np.random.default_rng(sum(map(ord, name))), 3000, width)
    agree(getattr(lib, name)(x, *args), getattr(npm, name)(x, *args))


def test_special_values_planar_small_motion_agrees(lib, npm):
    """Inputs made of 0, ±1, 1/2, small integers and extreme magnitudes (the all-zero row among them):
    the sextic is often not finite from finite input, which both call EQ_ERR_DEGENERATE."""
    rng = np.random.default_rng(16)
    x = rng.choice([0.0, -0.0, 1.0, -1.0, 0.5, 2.0, -3.0, 1e-20, 1e20], (2000, 10))
    x[:, 9] = rng.choice([0.0, 1e-12, 0.5], 2000)
    x[0] = 0.0
    c, py = lib.planar_small_motion(x), npm.planar_small_motion(x)
    agree(c, py, 8)
    assert c[1][0] == -2 and -2 in set(c[1][1:])


def test_full_range_planar_motion_agrees(lib, npm):
    """planar_motion at every scale: valid A times 2^e, e uniform in [-1000, 1000] (both scale A
    exactly by a power of two into [2^-100, 2^100] first), and rank-1 A at every scale; every valid A
    keeps its two solutions (bench/FINDINGS.md F13: beyond that range they overflowed or lost accuracy)."""
    rng = np.random.default_rng(10)
    x = np.r_[verify.CASES["planar_motion"](300, "differential").inputs[:, :10], rank_one_and_friends(rng)]
    x[:, :9] = np.ldexp(x[:, :9], rng.integers(-1000, 1001, len(x))[:, None])
    c = lib.planar_motion(x, 0)
    agree(c, npm.planar_motion(x, 0), 16)
    assert (c[1][:300] == 2).all(), np.flatnonzero(c[1][:300] != 2)


ROOT_ULPS = 4  # eq_real_roots's accuracy (header: 4 eps |x|); NumPy runs the same steps


@pytest.mark.parametrize("degree", range(10))
def test_full_range_real_roots_agree(lib, npm, degree):
    """real_roots (issue 12): coefficients at every double (full_range) and N(0, 1), with leading
    zeros (the degree drops), NaN and inf: NumPy gives C's status everywhere (degree 9 >
    EQ_MAX_DEGREE: EQ_ERR_ARGUMENT), the same number of roots, ascending and finite, each within
    ROOT_ULPS ulps of C's (on this draw they are the same bits)."""
    rng = np.random.default_rng(1200 + degree)
    c = np.r_[full_range(rng, 1500, degree + 1), rng.standard_normal((500, degree + 1))]
    c[::7, -1] = 0.0
    c[::11, -3:] = 0.0
    c[3::29][np.arange(len(c[3::29])), rng.integers(0, degree + 1, len(c[3::29]))] = np.nan
    c[4::31, 0], c[5::37, -1] = np.inf, -np.inf
    (rc, sc), (rp, sp) = lib.real_roots(c), npm.real_roots(c)
    assert np.array_equal(sc, sp), [(c[i].tolist(), sc[i], sp[i]) for i in np.flatnonzero(sc != sp)[:3]]
    if degree > 8:
        assert set(sc) == {-4}
        return
    assert {-2, -1, 0} <= set(sc) and (degree == 0 or (sc == degree).any())   # every outcome drawn
    found = np.arange(degree)[None, :] < sc[:, None]
    a, b = rc[:, :degree][found], rp[found]
    assert np.isfinite(b).all() and np.isnan(rp[~found]).all()
    assert (np.diff(rp, axis=1)[found[:, 1:]] > 0).all()   # ascending, distinct
    assert (np.abs(a - b) <= ROOT_ULPS * np.spacing(np.abs(a))).all(), np.abs(a - b).max()


REGRESSIONS = Path(__file__).resolve().parents[2] / "fuzz" / "regressions"


def _fuzz_polynomial(data: bytes, max_exp: int) -> np.ndarray:
    """The coefficients fuzz/harness.c decodes for real_roots from a reproducer: the degree is
    data[1] % 11 - 1, then raw doubles (missing ones 0; byte 0 odd: int8 / 8 instead), and with
    max_exp > 0 a binary exponent beyond +-max_exp folded to e % max_exp (C's remainder)."""
    degree = data[1] % 11 - 1
    if data[0] & 1:
        c = [float(np.int8(b)) / 8.0 for b in data[2:2 + degree + 1]]
    else:
        c = [float(v) for v in np.frombuffer(data[2:2 + 8 * ((len(data) - 2) // 8)], dtype="<f8")[:degree + 1]]
    c = np.array(c + [0.0] * (degree + 1 - len(c)))
    m, e = np.frexp(c)
    fold = np.isfinite(c) & (c != 0.0) & (np.abs(e) > max_exp) & (max_exp > 0)
    return np.where(fold, np.ldexp(m, np.fmod(e, max_exp or 1)), c)


@pytest.mark.parametrize("name", sorted(p.name for p in REGRESSIONS.glob("real_roots-*")))
def test_real_roots_fuzz_reproducers_agree(lib, npm, name):
    """The real_roots reproducers of bench/FINDINGS.md (F2, F8, F12; `*-fullrange` decoded with
    every double, the others within 2^+-64): NumPy gives C's status and C's roots to ROOT_ULPS."""
    c = _fuzz_polynomial((REGRESSIONS / name).read_bytes(), 0 if name.endswith("-fullrange") else 64)
    (rc, sc), (rp, sp) = lib.real_roots(c[None, :]), npm.real_roots(c[None, :])
    assert sc[0] == sp[0] > 0, (c.tolist(), sc, sp)
    k = int(sc[0])
    assert np.all(np.abs(rp[0, :k] - rc[0, :k]) <= ROOT_ULPS * np.spacing(np.abs(rc[0, :k]))), (rc, rp)


def test_finding_f17_numpy_real_roots_full_range(lib, npm):
    """bench/FINDINGS.md F17: the companion-matrix real_roots returned one of the two roots of this
    full-range quadratic (8.36e34 and 5.10e172) and raised ValueError on the cubic whose degree
    drops to a quadratic without real roots; now both give C's status and the exact roots to 4 ulps."""
    c = np.array([[-4.710101649904539e+211, 5.631851170607358e+176, -11041.979342944654, 0.0],
                  [1e300, 1.0, 1e-300, 0.0]])
    (rc, sc), (rp, sp) = lib.real_roots(c), npm.real_roots(c)
    assert list(sc) == list(sp) == [2, 0]
    with mpmath.workdps(400):   # the roots are 1e138 apart: the formula cancels 138 digits
        a0, a1, a2 = (mpmath.mpf(v) for v in c[0, :3])
        h = mpmath.sqrt(a1 * a1 - 4 * a2 * a0)
        exact = sorted(float(r) for r in ((-a1 + h) / (2 * a2), (-a1 - h) / (2 * a2)))
    assert np.all(np.abs(rp[0, :2] - exact) <= ROOT_ULPS * np.spacing(np.abs(exact))), (rp[0], exact)


def _sign_fixed_by_n3(out, status, n3_floor):
    """out with (t, n) of each solution whose |n_3| <= n3_floor replaced by the sign making the
    first of n_2, n_1 that exceeds it positive (without points the convention n_3 >= 0 decides
    (t, n) versus (-t, -n), and an n_3 zero to rounding decides it by rounding)."""
    out = out.copy()
    for i in np.flatnonzero(status > 0):
        for j in range(int(status[i])):
            o = out[i, 16 * j:16 * j + 16]
            if abs(o[14]) <= n3_floor:
                lead = o[13] if abs(o[13]) > n3_floor else o[12]
                o[9:15] *= -1.0 if lead < 0.0 else 1.0
    return out


def test_entrywise_full_range_planar_motion_agrees(lib, npm):
    """F10: entries with exponents in [-1000, 1000] (10 % exact zeros): the statuses agree on every
    input (11 of 3000 differed before F13's scaling), and so do the solutions, up to the sign of
    (t, n) where n_3 is zero to rounding (the exact zeros of A make n_3 = 0), to AGREE except near
    equal singular values (13 of 253 here), where both solutions still decompose A."""
    x = np.c_[full_range(np.random.default_rng(10), 3000, 9), np.full(3000, 1e-12)]
    (c_out, c_st), (p_out, p_st) = lib.planar_motion(x, 0), npm.planar_motion(x, 0)
    assert np.array_equal(c_st, p_st), np.flatnonzero(c_st != p_st)
    assert (c_st > 0).sum() > 200  # the draw reaches the solutions, not only the degenerate codes
    c_out, p_out = _sign_fixed_by_n3(c_out, c_st, 1e-12), _sign_fixed_by_n3(p_out, p_st, 1e-12)
    close = 0
    for i in np.flatnonzero(c_st > 0):
        k = int(c_st[i])
        a, b = c_out[i, :16 * k].reshape(k, 16), p_out[i, :16 * k].reshape(k, 16)
        diff = (np.abs(a[:, None, :] - b[None, :, :]) / np.maximum(1.0, np.abs(a[:, None, :]))).max(axis=2)
        if diff.min(axis=1).max() <= AGREE:
            close += 1
        else:  # Theorem II near equal singular values (error ~ sqrt(eps / gap)): both must still decompose A
            A = x[i, :9].reshape(3, 3) / np.abs(x[i, :9]).max()
            for o in np.r_[a, b]:
                R, H = o[:9].reshape(3, 3), o[:9].reshape(3, 3) + np.outer(o[9:12], o[12:15])
                assert np.abs(R.T @ R - np.eye(3)).max() <= 1e-9, (i, o)
                kk = (H * A).sum() / (A * A).sum()
                assert np.abs(H - kk * A).max() <= 1e-6 * np.abs(H).max(), (i, o)
    assert close >= 0.9 * (c_st > 0).sum(), close  # 240 of 253 here


def test_finding_f14_translation_underflow_is_degenerate(lib, npm):
    """F14: F / D = 3.3e-251 / 7.3e99 underflows inside the closed form, so a'' came out 0 with
    status 1; both now check that every product and quotient stays normal, else EQ_ERR_DEGENERATE."""
    x = np.array([[7082670919338.3848, 2.7829949494973888e-25, -1.0791115928154289e+273, 9.7992437888667363e-301,
                   -1.3783832888720603e+104, -6.3258545155751353e+187, 3.5094077882634719e+61,
                   1.0244062620555568e+87, 3.3221115759934065e-251]])
    for solver in (lib, npm):
        assert solver.planar_translation(x)[1][0] == -2
    y = x.copy()
    y[0, [3, 8]] = 1.0  # a4 = F = 1: every product and quotient is normal, and the answer is kept
    assert lib.planar_translation(y)[1][0] == npm.planar_translation(y)[1][0] == 1


@pytest.mark.parametrize("n", [1, 3, 7, 8])
def test_solve_is_eq_solve_bit_for_bit(lib, npm, n):
    """NumPy's batch solve runs eq_solve's elimination operation for operation: the same status
    (singular, non-finite, out of range) and the same bits of x, over the whole double range."""
    rng = np.random.default_rng(n)
    A, b = full_range(rng, N, n * n).reshape(N, n, n), full_range(rng, N, n)
    well = rng.normal(size=(N // 3, n, n)) * 2.0 ** rng.integers(-1000, 1000, size=(N // 3, 1, 1))
    A[:N // 3] = well                                                              # well conditioned too
    A[::11, 0] = A[::11, -1]                                                       # singular
    A[5, 0, 0], b[6, 0] = np.nan, np.inf
    x, ok = npm.solve(A, b)
    for i in range(N):
        xc, rc = lib.solve(A[i], b[i])
        assert (rc == 0) == ok[i], i
        if rc == 0:
            assert np.array_equal(xc, x[i]), i
    assert 0 < ok.sum() < N


F16 = [7.927996167936931e-222, -425371.2121501303, 4.7611648305336412e+47, 2.9972650108270881e+182,
       -1.0897723349040366e+256, -1.6410234660658174e-74, 1.295129612955585e-68, -1.0579065778451909e-88,
       3.4805982642612874e+264, -2.6015868108667551e+64, -8.4765550512935935e+302, 3.5222699671004568e+200,
       -3.4870379311555487e-113, -1.0440775019739593e+132, 3.1432862796922515e+57, 1.035118876067137e+291,
       1.1747006524832603e+186, -6.8735439631999998e+266, -1.3259732085284693e-257, 9.9579570700071493e-307,
       -7.2072194654519477e-236, -3.05430430346306e+241, -1.2232462281317745e+194, 5.8784352846580481e+105,
       3.1581436603735636e+265, -3.3191456435503306e+55, -1.9339647946763e+118, -1.031615098122711e+26,
       -1.2150950273243374e-177, -3.9797057137296169e+150, 6.7758080832736097e-274, -2.7045654621349124e+306,
       9.620921334230975e-245, 9.2696386317227328e-244, 2.425547203798695e-10, 0, 0, 0, 0, 0]


def test_finding_f16_pure_parameters_beyond_double_range_are_degenerate(lib, npm):
    """bench/FINDINGS.md F16: ten correspondences spanning 1e-307..1e306 gave status 1 with inf/NaN
    pure parameters in C (the de-normalisation overflowed); now EQ_ERR_DEGENERATE in C and NumPy."""
    x = np.array(F16)
    assert lib.planar_pure_lsq(x, 10)[1] == npm.planar_pure_lsq(x, 10)[1] == -2
