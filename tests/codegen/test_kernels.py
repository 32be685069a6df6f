"""The hand-written C kernels (SVD, eigen, solve, real roots) against mpmath at 50 digits."""
from __future__ import annotations

import mpmath
import numpy as np
import pytest

ERR_NONFINITE, ERR_DEGENERATE = -1, -2
rng = np.random.default_rng(5)


def _mp(a):
    return mpmath.matrix(a.tolist())


def _svd_cases():
    for _ in range(120):
        yield rng.normal(size=(3, 3))
    for gap in (1e-3, 1e-6, 1e-9, 1e-12, 0.0):  # singular values merging
        Q1, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        Q2, _ = np.linalg.qr(rng.normal(size=(3, 3)))
        yield Q1 @ np.diag([2.0, 1.0 + gap, 1.0]) @ Q2.T
        yield Q1 @ np.diag([1.0 + gap, 1.0, 0.3]) @ Q2.T
    own = np.random.default_rng(7)  # (the module's rng keeps its draws for the tests below)
    for ratio in (1e-4, 1e-6, 1e-8, 1e-10, 1e-12):  # small singular values (F7: |A - U S V^T| was ~eps / ratio)
        Q1, _ = np.linalg.qr(own.normal(size=(3, 3)))
        Q2, _ = np.linalg.qr(own.normal(size=(3, 3)))
        yield Q1 @ np.diag([1.0, 0.5, ratio]) @ Q2.T
        yield Q1 @ np.diag([1.0, ratio, 0.1 * ratio]) @ Q2.T
    yield np.outer([1.0, 2.0, 3.0], [0.5, -1.0, 2.0])       # rank 1
    yield np.array([[1.0, 2, 3], [4, 5, 6], [7, 8, 9]])      # rank 2
    for scale in (1e-300, 1e-150, 1e-40, 1e40, 1e150, 1e300):  # scaled by a power of two inside (F4)
        yield scale * rng.normal(size=(3, 3))


@pytest.mark.parametrize("A", list(_svd_cases()))
def test_svd3_against_mpmath(lib, A):
    U, s, V, rc = lib.svd3(A)
    assert rc == 0
    with mpmath.workdps(50):
        ref = [float(x) for x in mpmath.svd_r(_mp(A), compute_uv=False)]
    scale = ref[0]
    assert np.all(np.abs(s - ref) <= 1e-14 * scale)
    assert np.all(np.diff(s) <= 0)
    assert np.abs(U @ np.diag(s) @ V.T - A).max() <= 1e-14 * scale
    assert np.abs(U.T @ U - np.eye(3)).max() <= 1e-14 and np.abs(V.T @ V - np.eye(3)).max() <= 1e-14


def test_svd3_at_subnormal_scale(lib):
    """F12: A with entries near 2^-1060 reconstructs to EQ_SVD_RTOL |A| + 2^-1074 (the header's
    floor: a singular value below the normal range is rounded to the subnormal grid)."""
    own = np.random.default_rng(12)
    for _ in range(200):
        A = np.ldexp(own.normal(size=(3, 3)), int(own.integers(-1066, -1000)))
        U, s, V, rc = lib.svd3(A)
        assert rc == 0
        L = np.longdouble
        err = np.abs((U.astype(L) * s.astype(L)) @ V.T.astype(L) - A.astype(L)).max()
        assert err <= L(1e-14) * np.abs(A).max() + np.ldexp(L(1), -1074), (A, err)
        assert np.abs(U.T @ U - np.eye(3)).max() <= 1e-14 and np.abs(V.T @ V - np.eye(3)).max() <= 1e-14


def test_svd3_error_codes(lib):
    assert lib.svd3(np.zeros((3, 3)))[3] == ERR_DEGENERATE
    assert lib.svd3(np.full((3, 3), 1.5e308))[3] == ERR_DEGENERATE  # singular value 4.5e308: beyond double
    A = np.eye(3)
    A[1, 2] = np.nan
    assert lib.svd3(A)[3] == ERR_NONFINITE


def test_sym_eig_against_mpmath(lib):
    for n in (2, 3, 8, 9):
        for _ in range(20):
            B = rng.normal(size=(n, n))
            S = B @ B.T
            w, V, rc = lib.sym_eig(S)
            assert rc == 0
            with mpmath.workdps(50):
                ref = sorted(float(x) for x in mpmath.eigsy(_mp(S), eigvals_only=True))
            assert np.abs(w - ref).max() <= 1e-13 * max(abs(r) for r in ref)
            assert np.abs(S @ V - V * w).max() <= 1e-13 * np.abs(w).max()


@pytest.mark.parametrize("scale", [1e-300, 1e-200, 1e200, 1e300])
def test_sym_eig_extreme_magnitudes(lib, scale):
    B = rng.normal(size=(4, 4))
    S = B @ B.T
    w, V, rc = lib.sym_eig(scale * S)
    assert rc == 0 and np.isfinite(w).all() and np.isfinite(V).all()
    assert np.abs(w / scale - np.linalg.eigvalsh(S)).max() <= 1e-13 * np.abs(w / scale).max()


def test_solve_against_mpmath(lib):
    for n in (1, 3, 8, 9):
        for _ in range(30):
            A, b = rng.normal(size=(n, n)), rng.normal(size=n)
            x, rc = lib.solve(A, b)
            assert rc == 0
            with mpmath.workdps(50):
                ref = np.array([float(v) for v in mpmath.lu_solve(_mp(A), mpmath.matrix(b.tolist()))])
            cond = np.linalg.cond(A)
            assert np.abs(x - ref).max() <= 1e-15 * cond * max(1.0, np.abs(ref).max())


def test_solve_error_codes(lib):
    A = np.ones((3, 3))
    assert lib.solve(A, np.ones(3))[1] == ERR_DEGENERATE
    assert lib.solve(np.eye(3), np.array([1.0, np.inf, 0.0]))[1] == ERR_NONFINITE
    assert lib.solve(np.eye(10), np.ones(10))[1] == -4
    # F4 (bench/FINDINGS.md): x = 1.3e338 is beyond double range: an error code, not -inf
    assert lib.solve(np.array([[3.66e-106]]), np.array([-4.74e232]))[1] == ERR_DEGENERATE


@pytest.mark.parametrize("scale", [1e-300, 1e-120, 1e120, 1e300])
def test_solve_extreme_magnitudes(lib, scale):
    A, b = rng.normal(size=(4, 4)), rng.normal(size=4)
    x, rc = lib.solve(scale * A, scale * b)
    assert rc == 0 and np.abs(x - np.linalg.solve(A, b)).max() <= 1e-13 * np.linalg.cond(A) * np.abs(x).max()


def _real_roots_mp(coef):
    """The real roots of the float64 polynomial itself, at 50 digits (real: an imaginary part below
    1e-25 of the modulus, which holds at every magnitude)."""
    with mpmath.workdps(50):
        r = mpmath.polyroots([mpmath.mpf(c) for c in coef[::-1]], maxsteps=400, extraprec=400)
        return sorted(float(z.real) for z in r if abs(mpmath.im(z)) <= mpmath.mpf(10) ** -25 * abs(z))


def _poly(roots, pairs=()):
    c = np.poly1d(roots, r=True)
    for re, im in pairs:
        c = c * np.poly1d([1.0, -2 * re, re * re + im * im])
    return c.coeffs[::-1].astype(float)


def test_real_roots_against_mpmath(lib):
    for trial in range(300):
        k = rng.integers(0, 7)
        pairs = [(rng.normal(), rng.uniform(0.2, 2)) for _ in range((6 - k) // 2)]
        roots = np.sort(rng.uniform(-5, 5, size=k))
        coef = _poly(roots, pairs) * rng.uniform(0.1, 10)
        got, rc = lib.real_roots(coef)
        ref = _real_roots_mp(coef)
        assert rc == len(ref), (coef, got, ref)
        assert np.all(np.abs(got - ref) <= 16 * np.finfo(float).eps * _root_condition(coef, np.array(ref)))


def test_real_roots_near_double_pairs_to_a_few_ulps(lib):
    """Two roots 1e-6 apart: both found (compensated Horner decides the sign between them), and
    every root of the float64 polynomial within 4 ulps, far below its evaluation condition.  The
    rounding of the coefficients to float64 can turn the pair into a complex one; then the float64
    polynomial has two real roots fewer, and so must the answer (most draws keep the pair)."""
    own, pairs = np.random.default_rng(148), 0
    for trial in range(40):
        r0 = own.uniform(-3, 3)
        others = own.uniform(-3, 3, size=2)
        coef = _poly(np.r_[r0, r0 + 1e-6, others], [(own.normal(), own.uniform(0.2, 2))]) * own.uniform(0.1, 10)
        got, rc = lib.real_roots(coef)
        ref = np.array(_real_roots_mp(coef))
        assert rc == len(ref) in (2, 4), (coef, got, ref)
        assert np.all(np.abs(got[:rc] - ref) <= 4 * np.spacing(np.abs(ref))), (got - ref)
        pairs += rc == 4
    assert pairs >= 30


def _root_condition(coef, x):
    """Absolute condition number of the simple roots x: sum |c_i x^i| / |p'(x)|."""
    powers = x[:, None] ** np.arange(len(coef))
    dp = (powers[:, :-1] * (np.arange(1, len(coef)) * coef[1:])).sum(axis=1)
    return (np.abs(coef) * np.abs(powers)).sum(axis=1) / np.abs(dp)


def test_real_roots_double_root_and_degree_drop(lib):
    got, rc = lib.real_roots(_poly([1.0, 1.0, -2.0, 3.0]))   # (x-1)^2 (x+2) (x-3): distinct roots
    assert rc == 3 and np.allclose(got, [-2.0, 1.0, 3.0], atol=1e-7)
    got, rc = lib.real_roots(np.array([-2.0, 1.0, 0.0, 0.0]))  # leading zeros: x - 2
    assert rc == 1 and got[0] == 2.0
    assert lib.real_roots(np.array([1.0, 0.0, 1.0]))[1] == 0    # x^2 + 1
    assert lib.real_roots(np.zeros(4))[1] == ERR_DEGENERATE
    assert lib.real_roots(np.array([1.0, np.nan, 1.0]))[1] == ERR_NONFINITE


@pytest.mark.parametrize("c1, c2", [(1.1439804132375081e-311, 4.1806084859872282e-178),
                                     (1.7827473305682119e-307, 1.8595626855765613e-265)])
def test_finding_f12_tiny_linear_term(lib, c1, c2):
    """F12: x (c2 x + c1) with a subnormal or tiny c1: Horner's running bound underflowed to 0 at
    the critical point -c1 / (2 c2), which was then taken for a double root (rc 1, half the root)."""
    got, rc = lib.real_roots(np.array([0.0, c1, c2]))
    exact = float(-mpmath.mpf(c1) / mpmath.mpf(c2))
    assert rc == 2 and got[1] == 0.0
    assert abs(got[0] - exact) <= 4 * np.spacing(abs(exact)), (got, exact)


def test_numpy_real_roots_matches(npm):
    coefs = np.array([_poly(np.sort(rng.uniform(-3, 3, size=2)), [(0.3, 1.0), (-1, 0.5)]) for _ in range(200)])
    x, cnt = npm.real_roots(coefs)
    for c, xi, ni in zip(coefs, x, cnt):
        ref = _real_roots_mp(c)
        assert ni == len(ref)
        assert np.all(np.abs(xi[:ni] - ref) <= 16 * np.finfo(float).eps * _root_condition(c, np.array(ref)))


def _separated_full_range(gen, degree):
    """A polynomial of the given degree whose roots (real ones of random sign, complex pairs at
    least 0.3 rad off the real axis) have moduli a factor 4 or more apart within [2^-100, 2^101],
    built at 60 digits, rounded to float64 and scaled by a power of two that puts its coefficients
    anywhere between 2^-1000 and 2^1000 (so they span up to ~2^800); (coef, the real roots)."""
    nreal = degree % 2 + 2 * int(gen.integers(0, degree // 2 + 1))
    npairs = (degree - nreal) // 2
    mods = np.ldexp(gen.uniform(1.0, 1.5, nreal + npairs), 2 * gen.choice(np.arange(-50, 51), nreal + npairs,
                                                                             replace=False))
    real = mods[:nreal] * gen.choice([-1.0, 1.0], nreal)
    pairs = mods[nreal:] * np.exp(1j * gen.uniform(0.3, np.pi - 0.3, npairs))
    with mpmath.workdps(60):
        c = [mpmath.mpf(1)]   # c[i] multiplies x^i; times (x - z) for every root z
        for z in [mpmath.mpf(v) for v in real] + [mpmath.mpc(v) for v in np.r_[pairs, np.conj(pairs)]]:
            c = [a - z * b for a, b in zip([0] + c, c + [0])]
        coef = np.array([float(mpmath.re(v)) for v in c])
    e = np.frexp(coef[coef != 0.0])[1]
    return np.ldexp(coef, int(gen.integers(-1000 - e.min(), 1001 - e.max()))), np.sort(real)


def test_numpy_real_roots_full_range_against_mpmath(npm):
    """Issue 12: NumPy's real_roots keeps eq_real_roots's contract at full range.  Degrees 1..8,
    coefficients spread over the double range, roots well separated: exactly the real roots of the
    float64 polynomial (mpmath.polyroots at 50 digits), which are the constructed ones, each to
    4 ulps (the companion eigenvalues it used before got 29 of 80 such counts wrong)."""
    gen = np.random.default_rng(12)
    polys = [_separated_full_range(gen, 1 + t % 8) for t in range(48)]
    x, cnt = npm.real_roots(np.array([np.r_[c, np.zeros(9 - len(c))] for c, _ in polys]))  # leading zeros
    for (c, real), xi, ni in zip(polys, x, cnt):
        ref = np.array(_real_roots_mp(c))
        assert ni == len(ref) == len(real), (c.tolist(), xi, ref, real)
        assert np.all(np.abs(ref - real) <= 1e-10 * np.abs(real))   # the rounding of c moves them little
        assert np.all(np.abs(xi[:ni] - ref) <= 4 * np.spacing(np.abs(ref))), (c.tolist(), xi[:ni] - ref)
        assert np.isnan(xi[ni:]).all()


def test_numpy_real_roots_degree_drop_matches_c(lib, npm):
    coefs = np.array([[-2.0, 1, 0, 0], [2, -3, 1, 0], [1, 0, 1, 0], [0, 0, 0, 0]])
    x, cnt = npm.real_roots(coefs)
    for c, xi, ni in zip(coefs, x, cnt):
        r, rc = lib.real_roots(c)
        assert ni == rc and np.allclose(xi[:max(ni, 0)], r)


def test_numpy_real_roots_shapes_and_arguments(npm):
    """Any batch shape (..., degree + 1) -> roots (..., degree) and status (...); an empty last
    axis or degree > 8 is EQ_ERR_ARGUMENT per polynomial, as in C; a scalar or complex input is a
    ValueError."""
    c = np.broadcast_to(_poly([-1.0, 0.5, 2.0, 3.0], [(0.0, 1.0)]), (2, 3, 7))
    x, cnt = npm.real_roots(c)
    assert x.shape == (2, 3, 6) and cnt.shape == (2, 3) and (cnt == 4).all()
    assert np.allclose(x[..., :4], [-1.0, 0.5, 2.0, 3.0], rtol=1e-14) and np.isnan(x[..., 4:]).all()
    for bad in (np.ones((3, 10)), np.ones((3, 0))):
        assert list(npm.real_roots(bad)[1]) == [-4] * 3
    for bad in (2.0, np.ones(3) + 1j):
        with pytest.raises(ValueError, match="expected real coefficients"):
            npm.real_roots(bad)


def test_real_roots_batch_matches_single_calls(lib):
    coefs = np.array([_poly([1.0, 2.0, 3.0]), _poly([-1.0, 0.5, 0.5 + 1e-7]), [1.0, 0.0, 1.0, 0.0],
                      [0.0, 0.0, 0.0, 0.0], [1.0, np.nan, 0.0, 1.0], [-2.0, 1.0, 0.0, 0.0]])
    roots, st = lib.real_roots(coefs)
    assert roots.shape == (6, 3) and list(st) == [3, 3, 0, ERR_DEGENERATE, ERR_NONFINITE, 1]
    for c, r, s in zip(coefs, roots, st):
        r1, s1 = lib.real_roots(c)
        assert s1 == s and np.array_equal(r1, r[:max(s, 0)]) and np.isnan(r[max(s, 0):]).all()


def test_finding_f6_rank_one_svd_and_tiny_rotations(lib):
    """F6 (bench/FINDINGS.md, found by fuzz/run.sh): a rank-1 A made Gram-Schmidt divide by zero
    (U2 = NaN with rc = 0), and a rotation with tiny d and gamma underflowed in sym_eig."""
    A = np.array([[7.875, -8.25, -10.125], [0, 0, 0], [0, 0, 0]])
    U, s, V, rc = lib.svd3(A)
    assert rc == 0 and np.isfinite(U).all() and np.abs(U.T @ U - np.eye(3)).max() <= 1e-15
    assert np.abs(U @ np.diag(s) @ V.T - A).max() <= 1e-14 * s[0] and s[1] <= 1e-15 * s[0]
    S = np.zeros((9, 9))
    S[0, :4] = S[:4, 0] = [-4.1389288626043991e-16, -2.5888042179702768e+17, 6.3919960698840521e-15,
                           6.3224417382464071e-15]
    w, V, rc = lib.sym_eig(S)
    assert rc == 0 and np.isfinite(w).all() and np.isfinite(V).all()
    assert np.abs(S @ V - V * w).max() <= 1e-13 * np.abs(w).max()
