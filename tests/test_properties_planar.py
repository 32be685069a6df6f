"""Property tests (hypothesis) on the generated NumPy planar solvers: the invariances the
geometry of Tsai & Huang guarantees, and degenerate inputs that must give a status.

- Part II (planar_motion): A is defined up to a non-zero scale (eq. (7)), so c A gives the
  same solutions; scaling the plane's distance and the translation together leaves the image
  motion, hence A and the solution (t = Δ/d), unchanged; rotating the camera at t2 by a known
  Q maps A to Q A and every solution (R, t, n) to (Q R, Q t, n).
- Part III (planar_pure4): the eight pure parameters do not depend on the order of the four
  correspondences; scaling the scene (points and translation) leaves them unchanged.
- Any input: a status in the documented set, never an exception; an answer the status calls
  valid satisfies its own equations (no silent wrong answer); NaN where there is none.
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from eqaudit.codegen.bindings import numpy_solvers

S = numpy_solvers()
FAST = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
TOL = 1e-9
ERRORS = {S.ERR_NONFINITE, S.ERR_DEGENERATE, S.ERR_NO_SOLUTION, S.ERR_ARGUMENT}

unit = st.floats(-1, 1, allow_nan=False)


def rotation(q) -> np.ndarray:
    w, x, y, z = np.asarray(q) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


@st.composite
def motion(draw):
    """(R, t, n): R with R_33 > 0.3, unit n with n_3 >= 0.6, 0.05 <= |t| <= 0.5 (plane n.x = 1)."""
    q = np.array(draw(st.lists(unit, min_size=4, max_size=4)))
    assume(np.linalg.norm(q) > 0.1)
    R = rotation(q)
    n = np.array([draw(st.floats(-0.5, 0.5)), draw(st.floats(-0.5, 0.5)), 1.0])
    n /= np.linalg.norm(n)
    u = np.array(draw(st.lists(unit, min_size=3, max_size=3)))
    assume(np.linalg.norm(u) > 0.1)
    t = u / np.linalg.norm(u) * draw(st.floats(0.05, 0.5))
    assume(R[2, 2] > 0.3 and n[2] >= 0.6 and R[2, 2] + t[2] * n[2] > 0.2)
    # the two candidate singular-value gaps well away from Theorem I / III
    sv = np.linalg.svd(R + np.outer(t, n), compute_uv=False)
    assume(sv[0] - sv[1] > 1e-3 * sv[0] and sv[1] - sv[2] > 1e-3 * sv[0])
    return R, t, n


def solve_motion(A, pts=()):
    x = np.r_[np.ravel(A), TOL, np.ravel(pts)]
    out, status = S.planar_motion(x, len(pts))
    sols = [out[16 * i:16 * i + 15] for i in range(max(int(status), 0))]
    return [(s[:9].reshape(3, 3), s[9:12], s[12:15]) for s in sols], int(status)


def matches(sol, R, t, n, tol=1e-8) -> bool:
    return (np.abs(sol[0] - R).max() < tol and np.abs(sol[1] - t).max() < tol and np.abs(sol[2] - n).max() < tol)


def has(sols, R, t, n, tol=1e-8) -> bool:
    return any(matches(s, R, t, n, tol) for s in sols)


@FAST
@given(motion(), st.floats(1e-3, 1e3), st.booleans())
def test_motion_any_positive_scale_of_A(m, c, negative):
    """c A gives the solutions of A (c < 0 too when a point fixes the sign of A)."""
    R, t, n = m
    A = R + np.outer(t, n)
    pt = [(0.0, 0.0)] if negative else []      # the optical-axis point, in front at t1 and t2
    sols, st_ = solve_motion(A, pt)
    assert st_ >= 1 and has(sols, R, t, n)
    sols_c, st_c = solve_motion((-c if negative else c) * A, pt)
    assert st_c == st_
    for s in sols:
        assert has(sols_c, *s, tol=1e-9)


@FAST
@given(motion(), st.floats(0.1, 10))
def test_motion_scaling_plane_and_translation_together(m, s):
    """Plane n.x = d with translation Δ: the images depend on Δ/d only, so (s d, s Δ) gives the
    same A from the model's image map, and the solver the same t = Δ/d."""
    R, t, n = m
    d, delta = 1.0, t
    P = np.array([[x, y, 1.0] for x in (-0.3, 0.2) for y in (-0.25, 0.35)])
    P = P / (P @ n)[:, None] * d                      # four points of the plane n.x = d
    imgs = []
    for scale in (1.0, s):
        X1 = scale * P
        X2 = X1 @ R.T + scale * delta
        assume((X2[:, 2] > 0.1 * scale).all())        # in front of the camera at t2 too
        imgs.append(np.c_[X1[:, :2] / X1[:, 2:], X2[:, :2] / X2[:, 2:]].ravel())
    a1, st1 = S.planar_pure4(imgs[0])
    a2, st2 = S.planar_pure4(imgs[1])
    assert st1 == st2 == 1
    np.testing.assert_allclose(a2, a1, rtol=1e-9, atol=1e-9)
    A = np.r_[a1, 1.0].reshape(3, 3)
    sols, status = solve_motion(A, [imgs[0][:2]])
    assert status >= 1 and has(sols, R, t / d, n, tol=1e-7)


@FAST
@given(motion(), st.lists(unit, min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 0.1),
       st.floats(0.01, 0.4))
def test_motion_composed_with_a_known_rotation(m, qv, angle):
    """Rotating the camera at t2 by Q: A -> Q A, (R, t, n) -> (Q R, Q t, n)."""
    R, t, n = m
    axis = np.array(qv[1:]) if np.linalg.norm(qv[1:]) > 0.1 else np.array([0.0, 0.0, 1.0])
    axis = axis / np.linalg.norm(axis)
    Q = rotation(np.r_[np.cos(angle / 2), np.sin(angle / 2) * axis])
    A = R + np.outer(t, n)
    assume((Q @ A)[2, 2] > 0.2)
    sols, status = solve_motion(A)
    sols_q, status_q = solve_motion(Q @ A)
    assert status >= 1 and status_q == status and has(sols, R, t, n)
    for Rs, ts, ns in sols:
        assert has(sols_q, Q @ Rs, Q @ ts, ns, tol=1e-8)


@st.composite
def quad(draw):
    """Four correspondences of a valid motion: the corners of a square of side 0.8 each moved
    by up to 0.15 (so no three are collinear), seen at t1 and t2."""
    R, t, n = draw(motion())
    A = R + np.outer(t, n)
    corners = np.array([[-0.4, -0.4], [0.4, -0.4], [0.4, 0.4], [-0.4, 0.4]])
    P = corners + np.array([[draw(st.floats(-0.15, 0.15)) for _ in range(2)] for _ in range(4)])
    for i in range(4):
        a, b, c = (P[j] for j in range(4) if j != i)
        area = abs((b - a)[0] * (c - a)[1] - (b - a)[1] * (c - a)[0])
        assume(area > 0.05)
    h = np.c_[P, np.ones(4)] @ A.T
    assume((h[:, 2] > 0.2).all())
    return np.c_[P, h[:, :2] / h[:, 2:]], (A / A[2, 2]).ravel()[:8]


@FAST
@given(quad(), st.permutations(range(4)))
def test_pure4_order_of_the_points(q, perm):
    rows, a_true = q
    a, status = S.planar_pure4(rows.ravel())
    ap, status_p = S.planar_pure4(rows[list(perm)].ravel())
    assert status == status_p == 1
    np.testing.assert_allclose(ap, a, rtol=1e-10, atol=1e-10)
    np.testing.assert_allclose(a, a_true, rtol=1e-8, atol=1e-8)


# --------------------------------------------------------------------------- degenerate inputs
# magnitudes stay within 1e+-20: beyond, overflow gives infinite "solutions" (bench/FINDINGS.md F4)
special = st.sampled_from([0.0, -0.0, 1.0, -1.0, 0.5, np.nan, np.inf, -np.inf, 1e-20, 1e20])
value = st.one_of(special, st.floats(-4, 4, allow_nan=False).map(lambda v: v if abs(v) > 1e-20 else 0.0),
                  st.integers(-3, 3).map(float))

# solver -> (n_in for its size argument, size argument or None, values per solution, max solutions)
SHAPES = {"lzk_depth": (26, None, 9, 1), "lzk_angle": (9, None, 1, 1), "planar_pure4": (16, None, 8, 1),
          "planar_pure_lsq": (24, 6, 8, 1), "planar_motion": (12, 1, 16, 2), "planar_three_views": (23, 2, 27, 1),
          "planar_small_motion": (10, None, 8, 6), "planar_translation": (9, None, 5, 1)}


@pytest.mark.parametrize("name", sorted(SHAPES))
@settings(max_examples=80, deadline=None)
@given(data=st.data())
def test_any_input_gets_a_status(name, data):
    """Mixed special values (0, ±inf, NaN, extreme magnitudes, small integers): a status in the
    documented set, NaN rows for errors, finite rows for solutions; EQ_ERR_NONFINITE exactly
    when an input is not finite."""
    n_in, arg, per, most = SHAPES[name]
    x = data.draw(arrays(np.float64, (5, n_in), elements=value))
    out, status = getattr(S, name)(x, *(() if arg is None else (arg,)))
    assert status.shape == (5,) and out.shape == (5, per * most)
    for row, o, s in zip(x, out, status):
        assert s in ERRORS or 0 <= s <= most, s
        assert (s == S.ERR_NONFINITE) == (not np.isfinite(row).all()), (row.tolist(), s)
        if s < 0:
            assert np.isnan(o[:per]).all()   # the later solution slots: bench/FINDINGS.md F5
        else:
            assert np.isfinite(o[:per * s]).all(), (row.tolist(), s, o.tolist())


grid = st.integers(-4, 4).map(lambda k: k / 4)


@FAST
@given(arrays(np.float64, (4, 4), elements=grid))
def test_pure4_answer_satisfies_its_equations_or_degenerate(rows):
    """Grid points (exact collinearity and coincidences are common): status 1 only with a
    vector that solves the 8 equations of Part III eq. (5) to rounding; otherwise degenerate."""
    a, status = S.planar_pure4(rows.ravel())
    assert status in (1, S.ERR_DEGENERATE)
    if status == 1:
        X, Y, Xp, Yp = rows.T
        den = a[6] * X + a[7] * Y + 1
        r1 = a[0] * X + a[1] * Y + a[2] - Xp * den
        r2 = a[3] * X + a[4] * Y + a[5] - Yp * den
        scale = 1 + np.abs(a).max() * (1 + np.abs(rows).max()) ** 2
        assert max(np.abs(r1).max(), np.abs(r2).max()) <= 1e-12 * scale


@FAST
@given(arrays(np.float64, (3, 3), elements=st.one_of(grid, st.floats(-2, 2))))
def test_motion_answer_decomposes_A_or_status(A):
    """Any A: each returned (R, t, n) is a rotation, |n| = 1 and R + t n^T = k A for one k
    (no silent wrong answer); A = 0 and other degenerate A give an error status."""
    sols, status = solve_motion(A)
    assert status in ERRORS or status in (1, 2)
    if not np.abs(A).max():
        assert status == S.ERR_DEGENERATE
    for R, t, n in sols:
        assert np.abs(R @ R.T - np.eye(3)).max() < 1e-9 and abs(np.linalg.det(R) - 1) < 1e-9
        H = R + np.outer(t, n)
        k = np.sum(H * A) / np.sum(A * A)
        assert np.abs(H - k * A).max() <= 1e-8 * np.abs(H).max(), (A.tolist(), status)
        if np.abs(t).max() > 0:
            assert abs(np.linalg.norm(n) - 1) < 1e-9


@FAST
@given(st.floats(0.1, 10), st.booleans(), st.lists(unit, min_size=4, max_size=4).filter(lambda q: np.linalg.norm(q) > 0.1))
def test_motion_pure_rotation_is_theorem_three(c, flip, q):
    """A = c R (no translation): Theorem III, one solution R with t = 0; -c R with no point to
    fix the sign is the family case (det A < 0) and must be reported degenerate, not answered."""
    R = rotation(q)
    sols, status = solve_motion((-c if flip else c) * R)
    if flip:
        assert status == S.ERR_DEGENERATE
    else:
        assert status == 1 and np.abs(sols[0][0] - R).max() < 1e-9 and np.abs(sols[0][1]).max() < 1e-9


# --------------------------------------------------------------------------- findings (bench/FINDINGS.md)
@pytest.mark.parametrize("x", [[0, 1, 0, 0, 0, 0, 1, 1, 5e-324],
                               [-1.0, 2.0, -1.0, 1.0, 1e-300, 1.0, -1.0, 1e300, 0.5]])
def test_finding_translation_overflow(x):  # bench/FINDINGS.md F4, fixed for planar_translation
    out, status = S.planar_translation(np.array(x, dtype=float))
    assert status < 0 or np.isfinite(out).all(), (status, out)


def test_finding_motion_error_rows_are_nan():  # bench/FINDINGS.md F5, fixed
    x = np.zeros(12)
    x[11] = -np.inf
    out, status = S.planar_motion(x, 1)
    assert status == S.ERR_NONFINITE
    assert np.isnan(out).all(), out
