"""Part III (seed 001): every finding's mathematics, asserted independently of the verdict strings.

Each test re-evaluates the printed statement and its correction with the forward model (x' = (R + Δ n^T) x on
the plane, A = H/H_33, k = H_33) at an exact admissible point (or at 50 digits), with Part III's standing
assumptions checked there, or judges the repaired text.
"""
from __future__ import annotations

import random

import mpmath as mp
import pytest
import sympy as sp

from eqaudit.derivations.th2 import numeric as nu2
from eqaudit.derivations.th3 import forms
from eqaudit.derivations.th3 import numeric as nu
from eqaudit.derivations.th3 import scenes as sc
from eqaudit.derivations.th3 import systems as d
from eqaudit.verdict import judge

from claims.th2.common import mat, mat_t


def _exact(scene, i: int = 0) -> dict:
    """Every claim symbol of ``scene`` at its i-th exact admissible point."""
    p = scene.exact_points(i + 1)[i]
    return {s: sp.sympify(v).xreplace(p) for s, v in scene.values.items()}


def _four_point_assumptions(v: dict) -> None:
    """Part III's set-up at a point of the four-point scene: point 0 on the axis, every point in front, a_9 = 1."""
    assert all(v[z] > 0 for z in sc.zs + sc.zps) and v[sc.a9] == 1
    assert v[d.Xps[0]] == v[d.a_[2]] and v[d.Yps[0]] == v[d.a_[5]]  # X_0 = Y_0 = 0 maps to (a_3, a_6)


def test_eq3_a9_is_a8():
    v = _exact(sc.four_scene())
    _four_point_assumptions(v)
    X, Y = v[d.Xs[1]], v[d.Ys[1]]
    a = [v[s] for s in d.a_]
    num = a[3] * X + a[4] * Y + a[5]
    assert num / (a[6] * X + a[7] * Y + 1) == v[d.Yps[1]]
    assert num / (a[6] * X + v[sc.a9] * Y + 1) != v[d.Yps[1]]


def test_lemma1_cofactors_are_not_the_printed_minor():
    """The 5 x 5 minor printed in Lemma I's proof (seed line 1363), its determinant against the printed cof(d1X1)."""
    e1, e2, e3 = d.e_
    f1, f2, f3 = d.f_
    d1, d2, d3 = d.d_
    X1, X2, X3 = d.Xs[1:4]
    Y1, Y2, Y3 = d.Ys[1:4]
    minor = sp.Matrix([[d2 * Y2, 0, 0, e2 * X2, e2 * Y2], [d3 * Y3, 0, 0, e3 * X3, e3 * Y3],
                       [0, d1 * X1, d1 * Y1, f1 * X1, f1 * Y1], [0, d2 * X2, d2 * Y2, f2 * X2, f2 * Y2],
                       [0, d3 * X3, d3 * Y3, f3 * X3, f3 * Y3]])
    true1 = minor.det()
    printed = [d2 * d3 * (X2 * Y3 - X3 * Y2) * (e2 * (d3 * f1 - d1 * f3) * Y3 - e3 * (d2 * f1 - d1 * f2) * Y2),
               d1 * d3 * (X1 * Y3 - X3 * Y1) * (e1 * (d3 * f2 - d2 * f3) * Y3 - e3 * (d1 * f2 - d2 * f1) * Y1),
               d2 * d1 * (X2 * Y1 - X1 * Y2) * (e2 * (d1 * f3 - d3 * f1) * Y1 - e1 * (d2 * f3 - d3 * f2) * Y2)]
    D = d.D_matrix()
    assert D.minor_submatrix(0, 0) == minor
    true = [true1] + [D.cofactor(i, 0) for i in (1, 2)]
    xy = sp.Poly(true1, *d.Xs[1:4], *d.Ys[1:4]).total_degree()
    assert xy == 5 and all(sp.Poly(p, *d.Xs[1:4], *d.Ys[1:4]).total_degree() == 3 for p in printed)
    pt = dict(zip(d.e_ + d.f_ + d.d_ + d.Xs[1:4] + d.Ys[1:4], [sp.Rational(k, 7) for k in (1, 2, -3, 4, -1, 2, 3, 1, 5, 2, -1, 3, 1, 4, -2)]))
    assert all(sp.expand(t - p).xreplace(pt) != 0 for t, p in zip(true, printed))
    assert all(sp.expand(t - forms.cofactor(i + 1).rhs) == 0 for i, t in enumerate(true))
    # Lemma I itself is right: the first-column expansion with the true cofactors is the printed det(D)
    G = sp.Matrix([d.e_, d.f_, d.d_])
    printed_det = d1 * d2 * d3 * G.det() * (X1 * Y2 - X2 * Y1) * (X2 * Y3 - X3 * Y2) * (X3 * Y1 - X1 * Y3)
    assert sp.expand(sum(D[i, 0] * true[i] for i in range(3)) - printed_det) == 0


def test_eq15_and_eq29_lost_primes():
    v = _exact(sc.camera_scene())
    x = sp.Matrix([v[s] for s in (sc.p2.x, sc.p2.y, sc.p2.z)])
    xp = sp.Matrix([v[s] for s in (sc.p2.xp, sc.p2.yp, sc.p2.zp)])
    A = d.A0.xreplace(v)
    R0 = sc.r0.xreplace(v)
    assert x[2] > 0 and xp[2] > 0
    assert sp.simplify(xp - v[sc.p2.k] * A * x) == sp.zeros(3, 1) and sp.simplify(x - v[sc.p2.k] * A * x) != sp.zeros(3, 1)
    xn, xnp = R0.T * x, R0.T * xp
    assert sp.simplify(R0 * xnp - v[sc.p2.k] * A * R0 * xn) == sp.zeros(3, 1)
    assert sp.simplify(xn - v[sc.p2.k] * A * R0 * xn) != sp.zeros(3, 1)


def test_eq15_first_line_needs_object_coordinates(claims):
    v = _exact(sc.four_scene())
    _four_point_assumptions(v)
    a7, a8, k0, z, zp, X, Y = (v[s] for s in (d.a_[6], d.a_[7], sc.k0, sc.zs[1], sc.zps[1], d.Xs[1], d.Ys[1]))
    assert zp == k0 * (a7 * z * X + a8 * z * Y + z) and zp != k0 * (a7 * X + a8 * Y + z)
    assert judge(claims["th3.eq15.first"], "z1' = k0*(a7*z1*X1 + a8*z1*Y1 + z1)").verdict == "confirmed"


def test_eq21_with_object_coordinates_is_not_a_unit_ray():
    v = _exact(sc.camera_scene())
    X0, Y0, z0 = v[d.Xs[0]], v[d.Ys[0]], v[sc.zs[0]]
    col = sp.Matrix([v[sc.r0[i, 2]] for i in range(3)])
    assert z0 > 0 and z0 != 1 and (v[sc.x0o], v[sc.y0o]) == (X0 * z0, Y0 * z0)
    assert sp.simplify(col - sp.Matrix([X0, Y0, 1]) / sp.sqrt(X0**2 + Y0**2 + 1)) == sp.zeros(3, 1)
    assert sp.simplify(col - sp.Matrix([X0 * z0, Y0 * z0, 1]) / sp.sqrt((X0 * z0)**2 + (Y0 * z0)**2 + 1)) != sp.zeros(3, 1)


def test_eq16_as_printed_is_z_k0_and_the_restored_prime_over_z_k0_holds(results):
    v = _exact(sc.four_scene())
    _four_point_assumptions(v)
    z, zp, k0 = v[sc.zs[1]], v[sc.zps[1]], v[sc.k0]
    den = v[d.a_[6]] * v[d.Xs[1]] + v[d.a_[7]] * v[d.Ys[1]] + 1
    assert den == zp / (k0 * z) and k0 != 1
    assert den != z**2 / z * k0 and den != zp / z * k0  # as printed (z_i k_0), and z'_i/z_i times k_0
    r = results["th3.eq16"]
    assert (r.verdict, r.cause, r.finding) == ("discrepancy", "transcription", "th3.primes")
    assert [(rd["name"], rd["verdict"]) for rd in r.readings] == [("z'_i over z_i k_0", "confirmed"),
                                                                  ("k_0 as a factor", "discrepancy")]


def test_eq66_69_sphere_is_the_primed_point_not_twelfth_powers(results):
    """(66) = (67) at a point of a random Part II motion: k²Σλ_i² x_n,i² = |x'_n|², not Σ x_n,i^12."""
    with mp.workdps(50):
        m = nu2.random_motion(random.Random(66), "II")
        lam, _, V = nu2.svd(m.A)
        x, xp = m.point()
        assert x[2] > 0 and xp[2] > 0
        xn, xnp = V.T * x, V.T * xp
        ellipsoid = m.k**2 * sum(lam[i]**2 * xn[i]**2 for i in range(3))
        assert mp.almosteq(ellipsoid, sum(c**2 for c in xnp), mp.mpf(10)**-40)
        assert abs(ellipsoid - sum(c**12 for c in xn)) > mp.mpf(10)**-3
    r = results["th3.eq66_69"]
    assert (r.verdict, r.cause, r.finding) == ("discrepancy", "transcription", "th3.primes")
    assert [(rd["name"], rd["verdict"]) for rd in r.readings] == [("primes restored", "confirmed")]


def test_eq82_svd_brackets_hold_with_lambda_not_with_a(results):
    """A = U Λ V^T and A^{-1} = V Λ^{-1} U^T, but U A V^T != A: (82) as printed equates A23 A21^{-1} with a
    different matrix."""
    with mp.workdps(50):
        for seed in range(3):
            A = nu2.random_motion(random.Random(seed), "II").A
            lam, U, V = nu2.svd(A)
            L = mp.diag(lam)
            assert mp.mnorm(U * L * V.T - A, 1) < mp.mpf(10)**-40
            assert mp.mnorm(mp.inverse(A) - V * mp.inverse(L) * U.T, 1) < mp.mpf(10)**-40
            assert mp.mnorm(U * A * V.T - A, 1) > mp.mpf(10)**-3
    r = results["th3.eq82.svd"]
    assert (r.verdict, r.cause, r.finding) == ("discrepancy", "transcription", "th3.eq82-lambda")
    assert r.counterexample and "A23 A21^-1" in r.counterexample["point"]


def test_d_positive_holds_under_the_set_up():
    """k_0 = z'_0/z_0 for point 0 on the axis; the old counterexample moves point 0 behind the camera."""
    S = sc.four_scene()
    for i in range(5):
        v = _exact(S, i)
        _four_point_assumptions(v)
        assert v[sc.k0] == v[sc.zps[0]] / v[sc.zs[0]] > 0
        assert all(v[d.a_[6]] * v[d.Xs[j]] + v[d.a_[7]] * v[d.Ys[j]] + 1 > 0 for j in (1, 2, 3))
    R = sp.Matrix([[sp.Rational(-3, 5), 0, sp.Rational(4, 5)], [0, 1, 0], [sp.Rational(-4, 5), 0, sp.Rational(-3, 5)]])
    assert (R * sp.Matrix([0, 0, 1]))[2] == sp.Rational(-3, 5)  # plane z = 1, Δ = 0: point 0 has z'_0 < 0, k_0 = -3/5


def test_eq22_unit_column_needs_the_reciprocal_root():
    X0, Y0 = sp.Rational(1, 3), sp.Rational(-2, 5)
    w = X0**2 + Y0**2 + 1
    for e, norm in ((sp.Rational(1, 2), w**2), (sp.Rational(-1, 2), 1)):
        col = w**e * sp.Matrix([X0, Y0, 1])
        assert sp.simplify((col.T * col)[0] - norm) == 0


def test_eq23_24_with_the_printed_s_are_off_by_its_square(results):
    """(23)-(24) divide by s [X_0 Y_0 1] J = R03^T J only with s = w^{-1/2}, w = X_0^2 + Y_0^2 + 1; with (22)'s printed
    s = w^{1/2} the image coordinate is w times too small: inherited from th3.eq22."""
    v = _exact(sc.camera_scene())
    J = sp.Matrix([v[d.Xs[1]], v[d.Ys[1]], 1])
    R0 = sc.r0.xreplace(v)
    w = v[d.Xs[0]]**2 + v[d.Ys[0]]**2 + 1
    row = (sp.Matrix([[v[d.Xs[0]], v[d.Ys[0]], 1]]) * J)[0]
    assert w != 1 and sp.simplify((R0[:, 2].T * J)[0] - row / sp.sqrt(w)) == 0
    X_true = (R0[:, 0].T * J)[0] / (R0[:, 2].T * J)[0]
    assert sp.simplify((R0[:, 0].T * J)[0] / (sp.sqrt(w) * row) - X_true / w) == 0
    for cid in ("th3.eq23", "th3.eq24"):
        r = results[cid]
        assert (r.verdict, r.cause, r.inherited_from) == ("discrepancy", "inherited", "th3.eq22")
        assert r.repairs and "-1/2" in r.repairs[0]


@pytest.mark.parametrize("cid, fixed", [
    ("th3.eq25", "Xni' = (r11*X1' + r21*Y1' + r31)/(s*(X0*X1' + Y0*Y1' + 1))"),
    ("th3.eq26", "Yni' = (r12*X1' + r22*Y1' + r32)/(s*(X0*X1' + Y0*Y1' + 1))"),
])
def test_eq25_26_with_unprimed_X0(claims, results, cid, fixed):
    """Unprimed X_0, Y_0 repair (25)-(26) (the model's R_0 at t_2 is the t_1 camera's), and the pair search finds
    that pair of edits: the same lost prime in two families."""
    assert judge(claims[cid], fixed).verdict in ("confirmed", "confirmed_numerically")
    assert results[cid].repairs == ["replace $Y'_{0}$ by $Y_{0}$, and replace $X'_{0}$ by $X_{0}$"]
    v = _exact(sc.camera_scene())
    J = sp.Matrix([v[d.Xps[1]], v[d.Yps[1]], 1])
    R0 = sc.r0.xreplace(v)
    row = sp.Matrix([[v[d.Xps[0]], v[d.Yps[0]], 1]])
    assert sp.simplify((R0[:, 2].T * J)[0] - v[sc.s0] * (sp.Matrix([[v[d.Xs[0]], v[d.Ys[0]], 1]]) * J)[0]) == 0
    assert sp.simplify((R0[:, 2].T * J)[0] - v[sc.s0] * (row * J)[0]) != 0


def _views_point():
    v = _exact(sc.views_scene())
    assert v[sc.KS["21"]] > 0 and v[sc.KS["23"]] > 0 and all(v[sc.P[t][2]] > 0 for t in "123")
    A = {ij: sc.VIEWS[ij].xreplace(v) for ij in sc.VIEWS}
    k = {ij: v[sc.KS[ij]] for ij in sc.KS}
    return v, A, k


def test_normalisation_inverse_and_product():
    """(35)-(37): k A products agree exactly, the normalised matrices only up to the (3,3) factor."""
    _, A, k = _views_point()
    inv = A["21"].inv()
    assert k["12"] * A["12"] == (k["21"] * A["21"]).inv()
    assert A["12"] == inv / inv[2, 2] and inv[2, 2] != 1 and A["12"] != inv
    assert k["12"] == inv[2, 2] / k["21"] != 1 / k["21"]
    inv31 = A["31"].inv()
    assert A["13"] == inv31 / inv31[2, 2] and inv31[2, 2] != 1                # Section IV's A_ij = A_ji^{-1}, i, j = 1, 3
    M = A["23"] * A["12"]
    assert k["13"] * A["13"] == k["23"] * k["12"] * M
    assert A["13"] == M / M[2, 2] and M[2, 2] != 1 and k["13"] != k["23"] * k["12"]


def test_normalisation_of_eq29_eq30(claims):
    v = _exact(sc.camera_scene())
    R0, A = sc.r0.xreplace(v), d.A0.xreplace(v)
    An = sp.Matrix(3, 3, [*[v[s] for s in sc.An], 1])
    M = R0.T * A * R0
    assert sp.simplify(An - M / M[2, 2]) == sp.zeros(3, 3) and sp.simplify(M[2, 2] - 1) != 0
    assert sp.simplify(A - R0 * An * R0.T / (R0 * An * R0.T)[2, 2]) == sp.zeros(3, 3)
    fixed = (f"Matrix([[a1, a2, a3], [a4, a5, a6], [a7, a8, 1]]) = {mat('r')}*Matrix([[an1, an2, an3], [an4, an5, an6], "
             f"[an7, an8, 1]])*Matrix([[r11, r21, r31], [r12, r22, r32], [r13, r23, r33]])/(r31*(an1*r31 + an2*r32 + "
             f"an3*r33) + r32*(an4*r31 + an5*r32 + an6*r33) + r33*(an7*r31 + an8*r32 + r33))")
    assert judge(claims["th3.eq30"], fixed).verdict in ("confirmed", "confirmed_numerically")


def test_eq34_with_the_inverse_and_eq41_with_z_prime(claims):
    v, A, k = _views_point()
    x1, x2, x3 = (sc.P[t].xreplace(v) for t in "123")
    assert A["21"].inv() * x1 / k["21"] == x2 and A["21"] * x1 / k["21"] != x2
    assert k["13"] * A["13"] * x1 == x3
    assert k["13"] * A["13"] * sp.Matrix([x1[0], x1[1], x3[2]]) != x3
    assert judge(claims["th3.eq34"], f"1/k21*{mat('A21')}^(-1)*Matrix([x', y', z']) = Matrix([x, y, z])").verdict == "confirmed"
    assert judge(claims["th3.eq41"], f"Matrix([x'', y'', z'']) = k13*{mat('A13')}*Matrix([x', y', z'])").verdict == "confirmed"


def test_views_from_one_centre_two_valid_solutions():
    """th3.threeviews, family (a), by the forward model at 50 digits: each Theorem II solution (R', Δ', n') of H21 is
    a rigid motion reproducing H21, and (R_c R', R_c Δ', n') reproduces H23 = R_c H21; the points are in front on both planes."""
    rng = random.Random("test/th3/one-centre")
    with mp.workdps(50):
        m21 = nu2.random_motion(rng, "II")
        Rc = nu2._rotation(rng)
        H21 = m21.H
        H23 = Rc * H21
        lam, U, V = nu2.svd(m21.A)
        s = int(mp.sign(mp.det(U) * mp.det(V)))
        sols = nu2.derived_solutions("II", lam, U, V, s)
        assert len(sols) == 2
        in_front = 0
        for R, t, n, _ in sols:
            scale = H21[2, 2] / (R + t * n.T)[2, 2]
            assert mp.norm(R.T * R - mp.eye(3)) < 1e-40 and abs(mp.det(R) - 1) < 1e-40
            assert mp.norm(scale * (R + t * n.T) - H21) < 1e-40
            assert mp.norm(scale * (Rc * R + Rc * t * n.T) - H23) < 1e-40
            rays = [mp.matrix([X, Y, 1]) for X, Y in m21.points]
            depth2 = [1 / (n.T * r)[0] for r in rays]       # on the plane n . x = 1 at t2
            depth1 = [(d_ * (R + t * n.T) * r)[2] for d_, r in zip(depth2, rays)]
            depth3 = [(d_ * Rc * (R + t * n.T) * r)[2] for d_, r in zip(depth2, rays)]
            in_front += all(x > 0 for x in depth2 + depth1) and (all(x > 0 for x in depth3) or all(x < 0 for x in depth3))
        assert mp.norm(sols[0][2] / mp.norm(sols[0][2]) - sols[1][2] / mp.norm(sols[1][2])) > 1e-3
        assert in_front >= 1


def test_eq71_72_with_k_restored(claims):
    lhs71 = "(lambda1^2 + (lambda3/gamma*alpha)^2)*xn^2 - 2*alpha/gamma^2*lambda3^2*xn + lambda2^2*yn^2 + (lambda3/gamma)^2"
    lhs72 = "(lambda1'^2 + (lambda3'/gamma*alpha)^2)*xn^2 - 2*alpha*(lambda3'/gamma)^2*xn + lambda2'^2*yn^2 + (lambda3'/gamma)^2"
    assert judge(claims["th3.eq71"], f"{lhs71} = d1/k21^2").verdict == "confirmed"
    assert judge(claims["th3.eq72"], f"{lhs72} = d2/k23^2").verdict == "confirmed"
    v = _exact(sc.ellipse_scene())
    assert v[sc.k21] != 1 and v[sc.dd[0]] == sc.section(sc.lam21, sc.k21).xreplace(v)


def test_eq78_sign(claims):
    assert judge(claims["th3.eq78"], "lambda2 = g*lambda2'").verdict == "confirmed"
    v = _exact(sc.scale_scene())
    assert v[sc.lam21[1]] > 0 and v[sc.g_] * v[sc.lam23[1]] > 0  # -λ2 = g λ2' is impossible for positive values


def test_eq83_last_factor():
    assert nu.eq83(20) == 20 and nu.eq83_printed(20)[0] == 0


def test_III2_parallel_images_of_crossing_lines():
    """G = AD ∩ BC on the camera's focal plane at t2: A'D' ∥ B'C' (forward model, exact), with the set-up checked."""
    R = sp.Matrix([[sp.Rational(4, 5), 0, sp.Rational(3, 5)], [0, 1, 0], [sp.Rational(-3, 5), 0, sp.Rational(4, 5)]])
    assert R.T * R == sp.eye(3) and R.det() == 1
    t, n = sp.Matrix([0, 0, 1]), sp.Matrix([0, 0, 1])              # plane z = 1 at t1, not through the centre
    pts = [sp.Matrix([sp.Rational(*x), sp.Rational(*y), 1]) for x, y in
           (((-1, 2), (7, 12)), ((-1, 2), (-7, 12)), ((1, 2), (-5, 12)), ((1, 2), (5, 12)))]   # A, B, C, D on z = 1
    A, B, C, D = pts
    moved = [R * p + t for p in pts]                                # rigid motion of the object points
    assert all(p[2] > 0 for p in pts + moved)                       # in front at t1 and t2
    assert all(sp.Matrix.hstack(*q).det() != 0 for q in ((A, B, C), (A, B, D), (A, C, D), (B, C, D)))
    cross = lambda u, v: u[0] * v[1] - u[1] * v[0]
    assert cross(D - A, C - B) != 0                                 # AD and BC cross at t1 ...
    img = [sp.Matrix([m[0] / m[2], m[1] / m[2]]) for m in moved]
    A2, B2, C2, D2 = img
    assert cross(D2 - A2, C2 - B2) == 0                             # ... but their images are parallel at t2
    G = sp.Matrix([3, 0, 1])
    assert cross(G - A, D - A) == 0 and cross(G - B, C - B) == 0 and (R * G + t)[2] == 0


def test_normals_in_the_V21_frame_keep_w(claims):
    V = d.rotation_q([sp.Rational(1, 3), sp.Rational(-2, 7), sp.Rational(1, 2)])
    w, wp, delta = sp.Rational(3, 2), sp.Rational(5, 4), sp.Rational(2, 3)
    u = sp.Matrix([delta, 0, 1])
    assert V.T * V == sp.eye(3) and V.T * (w * V * u) == w * u != wp * u
    fixed = (f"{mat_t('v')}*w*{mat('v')}*Matrix([delta, 0, 1]) = w*Matrix([delta, 0, 1])")
    assert judge(claims["th3.IV.normals21"], fixed).verdict == "confirmed"


def test_circle_centre_does_not_move_with_d1():
    """(66) on the plane (70), λ = (2, 1, 1/2), α = 2, γ = 1 (α/γ = δ = 2, a circular section): q(x_n, y_n) = d_1
    is a circle of the plane (its quadratic part is a multiple of the plane's metric (1 + α²/γ²) dx² + dy²), centred
    at x_n = 1/10, y_n = 0 whatever d_1 (d_1 is only the constant term), not on the z_n axis."""
    x, y, dv = sp.symbols("x y d")
    q = sp.expand(4 * x**2 + y**2 + sp.Rational(1, 4) * (1 - 2 * x)**2 - dv)
    assert q.coeff(x, 2) == (1 + 2**2) * q.coeff(y, 2) and q.coeff(x, 1).coeff(y, 1) == 0
    centre = sp.solve([sp.diff(q, x), sp.diff(q, y)], [x, y], dict=True)
    assert centre == [{x: sp.Rational(1, 10), y: 0}]


def _pair(seed: str, family: str):
    rng = random.Random(seed)
    m21 = nu2.random_motion(rng, "II")
    m23 = None
    while m23 is None:
        m23 = nu._second_motion(rng, m21, family)
    return m21, m23


@pytest.mark.parametrize("family", ["swapped", "shared"])
def test_circles_of_the_two_families_are_not_concentric(family):
    """Families (b) and (a) with Λ23 not ∝ Λ21: the centre c of each circle family is a centre of symmetry of |H x|²
    on the plane (50 digits), and the two centres differ, so no circle of (66) is concentric with one of (68)."""
    with mp.workdps(50):
        m21, m23 = _pair("test/th3/concentric", family)
        n = m21.n
        u1 = nu._unit(nu._cross(n, mp.matrix([1, 0, 0])))
        u2 = nu._unit(nu._cross(n, u1))
        centres = []
        for H in (m21.H, m23.H):
            c = nu.section_centre(H, n)
            assert abs((n.T * c)[0] - 1) < 1e-40
            for a, b in ((1, 0), (0, 1), (mp.mpf("0.3"), mp.mpf("-1.7"))):
                u = a * u1 + b * u2
                assert abs(mp.norm(H * (c + u))**2 - mp.norm(H * (c - u))**2) < 1e-35
            centres.append(c)
        assert mp.norm(centres[0] - centres[1]) > 1e-3


def test_shared_frames_leave_a_second_plane_that_fits_both_motions():
    """V23 = V21, δ' = δ, Λ23 not ∝ Λ21: besides the true normal, a second one common to both motions is a plane
    both fit: H = A/λ2 maps its orthogonal complement isometrically (so R = H on it, extended by the cross product,
    is a rotation and H - R = t m^T), and every point is on one side of it; the singular values are not proportional."""
    with mp.workdps(50):
        m21, m23 = _pair("test/th3/shared", "shared")
        normals = [nu._normals(m.A)[0] for m in (m21, m23)]
        second = [a for a in normals[0] if any(nu._parallel(a, b) for b in normals[1])
                  and not nu._parallel(a, nu._unit(m21.n))]
        assert len(second) == 1
        m = second[0]
        u1 = nu._unit(nu._cross(m, mp.matrix([1, 0, 0])))
        u2 = nu._cross(m, u1)
        for mo in (m21, m23):
            sv = mp.svd_r(mo.A, compute_uv=False)
            H = mo.A / sorted(sv)[1]
            a, b = H * u1, H * u2
            assert max(abs(mp.norm(a) - 1), abs(mp.norm(b) - 1), abs((a.T * b)[0])) < 1e-40
        sides = [(m.T * mp.matrix([X, Y, 1]))[0] for X, Y in m21.points]
        assert all(x > 0 for x in sides) or all(x < 0 for x in sides)
        l21, l23 = (sorted(mp.svd_r(mo.A, compute_uv=False)) for mo in (m21, m23))
        assert abs(l21[0] / l21[2] - l23[0] / l23[2]) > 1e-3


def test_eq64_needs_V23_transposed():
    V23 = d.rotation_q([sp.Rational(1, 2), sp.Rational(-1, 3), sp.Rational(1, 5)])
    S = sp.diag(1, -1, -1)
    x = sp.Matrix([sp.Rational(1, 2), 1, -2])
    V21 = V23 * S                                   # (60)
    xn = V21.T * x                                  # (61)
    assert V23.T * V23 == sp.eye(3) and S * xn == V23.T * x and S * xn != x


def test_eq87_the_normalised_A13_has_singular_values_1_over_g_times_its_33_factor(results):
    """(87) is about the pure-parameter A13 ((A13)_33 = 1 by (4)): with A21, A23 normalised and V21 = V23 S,
    Λ21 = g Λ23, the three equal singular values of A13 = A23 A21^{-1}/(A23 A21^{-1})_33 are g^{-1}/|(.)_33|,
    not g^{-1} (the unnormalised product's); a discrepancy inherited from (82), under th3.a33-normalisation."""
    with mp.workdps(50):
        th = mp.mpf("0.7")
        U23 = mp.matrix([[mp.cos(th), -mp.sin(th), 0], [mp.sin(th), mp.cos(th), 0], [0, 0, 1]])
        U21 = mp.matrix([[1, 0, 0], [0, mp.cos(2 * th), -mp.sin(2 * th)], [0, mp.sin(2 * th), mp.cos(2 * th)]])
        V23 = mp.matrix([[mp.cos(th), 0, mp.sin(th)], [0, 1, 0], [-mp.sin(th), 0, mp.cos(th)]])
        S, L = mp.diag([1, -1, 1]), mp.diag([2, 1, mp.mpf("0.5")])
        A23, A21 = U23 * L * V23.T, U21 * (3 * L) * (V23 * S).T
        A23, A21 = A23 / A23[2, 2], A21 / A21[2, 2]
        g = mp.svd_r(A21, compute_uv=False)[0] / mp.svd_r(A23, compute_uv=False)[0]
        M = A23 * mp.inverse(A21)
        sv13 = mp.svd_r(M / M[2, 2], compute_uv=False)
        assert max(sv13) - min(sv13) < mp.mpf(10) ** -40                       # three equal: the conclusion holds
        assert abs(sv13[0] - 1 / (g * abs(M[2, 2]))) < mp.mpf(10) ** -40 and abs(sv13[0] - 1 / g) > mp.mpf("0.01")
    r = results["th3.eq84_87"]
    assert (r.verdict, r.inherited_from) == ("discrepancy", "th3.eq82")


def test_eq48_needs_w_prime():
    """(46)-(49) by the forward model at 50 digits: the plane's unit normal at t2 is ±w V21 (±δ, 0, 1) with
    w = (1 + δ²)^-½ and ±w' V23 (±δ', 0, 1) with w' = (1 + δ'²)^-½; (48)'s w V23 (δ', 0, 1) is not a unit vector."""
    rng = random.Random("test/th3/eq48")
    with mp.workdps(50):
        m21 = nu2.random_motion(rng, "II")
        m23 = None
        while m23 is None:          # a motion t2 -> t3 of the same plane with the points in front and k > 0
            m23 = nu._second_motion(rng, m21, "independent")
        assert m21.k > 0 and m23.k > 0
        unit = m21.n / mp.norm(m21.n)
        consts = []
        for m in (m21, m23):
            lam, _, V = nu2.svd(m.H / m.k)
            assert lam[0] - lam[1] > 1e-3 and lam[1] - lam[2] > 1e-3              # distinct: Theorem II's case
            delta = mp.sqrt((lam[0]**2 - lam[1]**2) / (lam[1]**2 - lam[2]**2))
            w = 1 / mp.sqrt(1 + delta**2)
            cands = [w * V * mp.matrix([sg * delta, 0, 1]) for sg in (1, -1)]
            assert all(abs(mp.norm(c) - 1) < 1e-40 for c in cands)
            assert min(min(mp.norm(c - unit), mp.norm(c + unit)) for c in cands) < 1e-40   # the true normal is one
            consts.append((w, delta, V))
        (w, _, _), (wp, deltap, V23) = consts
        printed48 = w * V23 * mp.matrix([deltap, 0, 1])
        assert abs(mp.norm(printed48) - 1) > 0.01 and abs(mp.norm(printed48) - w / wp) < 1e-40


def test_III2_g_prime_and_e_on_ad_letters():
    """th3.III2-BpDp and th3.III2-AGC with exact points of a random projective map of the plane: lines A'D' and B'D'
    meet at D' (G' as printed), A'D' and B'C' at the image of G = AD ∩ BC; A, G, C are not collinear, A, G, D are."""
    rng = random.Random("test/th3/III2")
    while True:
        H = sp.Matrix(3, 3, lambda i, j: sp.Rational(rng.randint(-9, 9), 7) + (1 if i == j else 0))
        if H.det() != 0:
            break
    A, B, C, D = (sp.Matrix([sp.Rational(rng.randint(-20, 20), 10), sp.Rational(rng.randint(-20, 20), 10), 1])
                  for _ in range(4))
    assert all(sp.Matrix.hstack(*t).det() != 0 for t in ((A, B, C), (A, B, D), (A, C, D), (B, C, D)))
    G = A.cross(D).cross(B.cross(C))
    Ai, Bi, Ci, Di = (H * p for p in (A, B, C, D))
    meet = lambda p, q, r, t: p.cross(q).cross(r.cross(t))
    assert meet(Ai, Di, Bi, Di).cross(Di) == sp.zeros(3, 1)            # the printed G' is D'
    assert meet(Ai, Di, Bi, Ci).cross(H * G) == sp.zeros(3, 1)          # B'C' gives the image of G
    assert sp.Matrix.hstack(A, G, C).det() != 0 and sp.Matrix.hstack(A, G, D).det() == 0


def test_eq73_substituted_needs_77_not_78():
    """th3.eq73-cites-78: the display after (78) is (73) with (77) substituted (h d1/d2 = g²); (78) leaves (73) as is."""
    l1, l2, l3, m1, m2, m3, g, al, ga = sp.symbols("l1 l2 l3 m1 m2 m3 g alpha gamma", positive=True)
    eq73 = l1**2 + (l3 * al / ga)**2 - g**2 * (m1**2 + (m3 * al / ga)**2)
    display = l1**2 + (g * al / ga * m3)**2 - (g * m1)**2 - (g * al / ga * m3)**2
    assert sp.expand(eq73.subs(l3, g * m3) - display) == 0
    assert eq73.subs(l2, -g * m2) == eq73 and sp.expand(eq73 - display) != 0
