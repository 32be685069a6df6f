"""Part II (seed 001): each finding's mathematics, re-derived independently of the engine's verdicts.

Counterexamples are re-evaluated with the forward model (x' = R x + Δ on the plane n·x = 1,
image X = x/z) at 50 digits, with the paper's standing assumptions (the points in front of the
camera at t1 and t2, F = 1) checked at the point; repairs are checked against the model's value.
"""
from __future__ import annotations

import random

import mpmath as mp
import sympy as sp

from eqaudit.claims.th2 import CLAIMS, findings
from eqaudit.derivations.th2 import facts as fa
from eqaudit.derivations.th2 import frames as fr
from eqaudit.derivations.th2 import numeric as nu
from eqaudit.derivations.th2 import theorems as d
from eqaudit.models import planar as model
from eqaudit.numeric import evaluate
from eqaudit.verdict import judge

mp.mp.dps = 50
PATCH = [(-0.4, 0.3), (0.1, -0.2), (0.35, 0.45), (-0.25, -0.5)]  # image points (X, Y) at t1


def _mp(M):
    return mp.matrix([[mp.mpf(sp.Rational(e).p) / sp.Rational(e).q for e in row] for row in M.tolist()])


def _in_front(R, t, n):
    """Depths (z, z') of the patch points: the forward model, x = ray/(n·ray), x' = R x + Δ."""
    out = []
    for X, Y in PATCH:
        ray = mp.matrix([mp.mpf(X), mp.mpf(Y), 1])
        x = ray / (n.T * ray)[0]
        out.append((x[2], (R * x + t)[2]))
    return out


def _singular_values(R, t, n):
    H = R + t * n.T
    _, S, _ = mp.svd_r(H / H[2, 2])
    return sorted(S, reverse=True), H


def test_every_discrepancy_has_a_declared_root_cause(results):
    disc = [c for c in CLAIMS if results[c.id].verdict == "discrepancy"]
    assert all(c.finding is not None or c.inherited_from for c in disc)
    declared = {c.finding.id for c in CLAIMS if c.finding is not None}
    assert len(declared) < len(disc)
    for c in disc:  # a correct statement is shown, never a placeholder
        assert results[c.id].derived and "s = s" not in results[c.id].derived


def test_a6_the_model_has_minus_n1_sin_theta():
    r23 = sp.expand(d.rotation()[1, 2])
    assert r23.coeff(sp.sin(d.theta)) == -d.n1


def test_same_face_exact_counterexample_of_theorem1_condition():
    """R = diag(1, -1, -1), Δ = (0, 0, 2), plane z = 1: Δ along the t2 normal (n·R^TΔ = -2), all λ equal."""
    R, t, n = _mp(sp.diag(1, -1, -1)), mp.matrix([0, 0, 2]), mp.matrix([0, 0, 1])
    assert all(z > 0 and zp > 0 for z, zp in _in_front(R, t, n))          # standing assumption
    Rn = R * n
    q = (t.T * Rn)[0] / (Rn.T * Rn)[0]
    assert mp.norm(t - q * Rn) == 0 and q * (n.T * n)[0] == -2            # translation along the t2 normal
    lam, H = _singular_values(R, t, n)
    assert H[2, 2] == 1 and max(lam) - min(lam) < mp.mpf(10) ** -45        # k = 1 > 0, multiplicity three
    # the camera sees the patch from behind at t2: the t2 plane is (Rn)·x' = det H = -1
    assert mp.det(H) == -1 and (Rn.T * (R * mp.matrix([0.3, -0.2, 1]) + t))[0] == -1


def test_theorem1_necessity_a_repeated_singular_value_needs_translation_along_the_normal():
    """The proof of necessity is by polynomial identities for every motion; numerically, a motion with Δ ∥ R n has a
    repeated singular value and one with a component of R^T Δ across n has three distinct ones."""
    from eqaudit.claims.th2.theorems import _repeated_needs_parallel
    assert _repeated_needs_parallel()
    rng = random.Random("test/th2/necessity")
    with mp.workdps(50):
        R, n = nu._rotation(rng), mp.matrix([0.2, -0.1, 0.7])
        across = mp.matrix([0.3, 0.5, 0.1])   # not ∥ n
        for t, repeated in ((mp.mpf("0.8") * R * n, True), (R * across, False)):
            lam = sorted(mp.svd_r(R + t * n.T, compute_uv=False))
            gaps = (lam[1] - lam[0], lam[2] - lam[1])
            assert (min(gaps) < mp.mpf(10) ** -40) == repeated and max(gaps) > mp.mpf(10) ** -3


def test_same_face_theorem3_R_fails_exactly_for_det_A_negative(claims):
    """On Theorem III's scene R = λ1^{-1}A holds where s = +1 and fails where s = -1, where the derived R holds."""
    sc = fr.scene("III")
    derived = fa.theorem3_R()
    A = fa.A_SYM
    seen = set()
    for p in sc.points(16, 50):
        printed_ok = max(abs(evaluate(e, p)) for e in d.Rs - A / d.lam[0]) < mp.mpf(10) ** -40
        assert max(abs(evaluate(e, p)) for e in derived.lhs - derived.rhs) < mp.mpf(10) ** -40
        assert printed_ok == (p[d.s] == 1)
        seen.add(int(p[d.s]))
    assert seen == {1, -1}
    assert judge(claims["th2.theorem3.R"]).cause == "inherited"


def test_same_face_coefficients_step_has_nonzero_translation():
    """The exact motion: (67) and primed (68) hold at every point of the patch, yet Δ' = U^T Δ = (0, 0, 2)."""
    X, Y = sp.symbols("X Y")
    x = sp.Matrix([X, Y, 1])
    xp = sp.diag(1, -1, -1) * x + sp.Matrix([0, 0, 2])
    U = sp.diag(1, -1, 1)                    # A = diag(1, -1, 1) = U I V^T with V = I: s = -1
    dp = U.T * sp.Matrix([0, 0, 2])
    r67 = (x.T * x)[0] - ((xp - dp).T * (xp - dp))[0]
    r68 = -(2 * (dp.T * xp)[0] - (dp.T * dp)[0])  # k λ1 = 1
    assert sp.expand(r67) == 0 and sp.expand(r68) == 0 and dp != sp.zeros(3, 1)


def test_k_positive_counterexample_with_four_points_in_front():
    c, s_ = mp.mpf(-3) / 5, mp.mpf(4) / 5
    R = mp.matrix([[c, 0, s_], [0, 1, 0], [-s_, 0, c]])
    n, t = mp.matrix([0, 0, 1]), mp.matrix([0, 0, 0])
    pts = [(-1, 0), (-1.5, 0.5), (-2, -0.5), (-1.25, -1)]
    for X, Y in pts:
        x = mp.matrix([X, Y, 1])
        assert x[2] > 0 and (R * x + t)[2] > 0
    assert (R + t * n.T)[2, 2] == c < 0              # k < 0
    assert (R * mp.matrix([0, 0, 1]))[2] < 0         # the patch's point on the optical axis is behind at t2
    assert findings.K_POSITIVE.cause == "hidden_assumption"


def test_k_positive_theorem1_misses_the_motion_and_holds_for_minus_A(results):
    """Δ = 0.1 R n, plane z = 1, the rotation of the k > 0 counterexample: four points in front at t1 and t2,
    k = -0.66 < 0. Theorem I's R = λ1^{-1}A - (λ3/λ1 - s) U3 V3^T from the SVD of A is a rotation, but not R;
    the same formula on -A gives R, and (a, b, c) = w V3 is the normal either way (V is the same)."""
    c, s_ = mp.mpf(-3) / 5, mp.mpf(4) / 5
    R = mp.matrix([[c, 0, s_], [0, 1, 0], [-s_, 0, c]])
    n = mp.matrix([0, 0, 1])
    t = R * n * mp.mpf("0.1")
    H = R + t * n.T
    for X, Y in [(-1, 0), (-1.5, 0.5), (-2, -0.5), (-1.25, -1)]:
        x = mp.matrix([X, Y, 1])
        assert x[2] > 0 and (H * x)[2] > 0
    k = H[2, 2]
    assert k < 0

    def theorem1(A):
        Um, S, Vt = mp.svd_r(A)
        i3 = max(range(3), key=lambda j: min(abs(S[j] - S[m]) for m in range(3) if m != j))   # the single value
        order = [j for j in range(3) if j != i3] + [i3]
        U3, V3 = Um[:, order[2]], Vt.T[:, order[2]]
        sg = mp.sign(mp.det(Um) * mp.det(Vt))
        return A / S[order[0]] - (S[order[2]] / S[order[0]] - sg) * U3 * V3.T, V3

    Rp, V3 = theorem1(H / k)
    assert mp.norm(Rp * Rp.T - mp.eye(3)) < mp.mpf(10) ** -40 and abs(mp.det(Rp) - 1) < mp.mpf(10) ** -40
    assert mp.norm(Rp - R) > 1
    Rm, V3m = theorem1(-H / k)
    assert mp.norm(Rm - R) < mp.mpf(10) ** -40
    assert min(mp.norm(V3 - n), mp.norm(V3 + n)) < mp.mpf(10) ** -40
    for cid in ("th2.theorem1.R", "th2.theorem1.Delta", "th2.theorem2.R", "th2.theorem2.Delta"):
        assert results[cid].verdict == "discrepancy" and float(results[cid].counterexample["point"]["sigma_k"]) == -1


def test_k_positive_counterexamples_are_motions_seen_from_the_front_with_s_det_U_det_V(claims, results):
    """At each reported point (exact parameters): k < 0, the point in front at t1 and t2, det H > 0 (so no
    th2.same-face), and the claim's U, λ, s the SVD of A = H/k (U^T A V = diag(λ), λ1 >= λ2 >= λ3 > 0 up to
    Theorem I's order, s = det U det V); the sign-aware derived statement holds there, the printed one not."""
    for cid, case in (("th2.theorem1.R", "I"), ("th2.theorem2.R", "II")):
        sc = fr.statement_scene(case)
        p = {q: sp.Rational(results[cid].counterexample["point"][q.name]) for q in sc.params}
        v = {key: sp.sympify(e).xreplace(p) for key, e in sc.values.items()}   # exact rationals
        Um, Vm = sp.Matrix(3, 3, [v[u] for u in d.U]), sp.Matrix(3, 3, [v[x] for x in d.V])
        R, t = sp.Matrix(3, 3, [v[r] for r in d.Rs]), sp.Matrix([v[x] for x in d.T])
        n = sp.Matrix([v[model.pa], v[model.pb], v[model.pc]])
        H = R + t * n.T
        assert v[d.k] == H[2, 2] < 0 and H.det() > 0 and v[d.z] > 0 and v[d.zp] > 0
        lam = [v[x] for x in d.lam]
        assert sp.simplify(Um.T * (H / v[d.k]) * Vm - sp.diag(*lam)) == sp.zeros(3, 3) and min(lam) > 0
        assert Um.T * Um == sp.eye(3) and Vm.T * Vm == sp.eye(3) and v[d.s] == Um.det() * Vm.det()
        target = claims[cid].target()
        derived = target.derived if isinstance(target.derived, list) else [target.derived]
        residual = (derived[0].lhs - derived[0].rhs).xreplace(v)
        assert max(abs(sp.N(e, 50)) for e in residual) < 1e-40
        printed = (R - (H / v[d.k]) / lam[0] + (lam[2] / lam[0] - v[d.s]) * Um[:, 2] * Vm[:, 2].T) if case == "I" else None
        assert printed is None or max(abs(e) for e in printed) > sp.Rational(1, 10)   # Theorem I's R misses R


def test_eq54_repaired_form_holds_on_the_frame_solution():
    al, be = fa.theorem2_alpha_beta()
    d2 = d.circular_section_delta()
    for sign in (1, -1):
        ab = {d.alpha: al, d.beta: be}
        good = fa.eq54_correct().xreplace(ab).xreplace({d.s: sign})
        printed = sp.Eq(d.delta * (d.alpha + d.s * d.lam[2] / d.lam[1]), d.beta).xreplace(ab).xreplace({d.s: sign})
        res = sp.factor(good.lhs - good.rhs)
        assert sp.simplify(res.xreplace({d.delta: sp.sqrt(d2)})) == 0
        assert sp.simplify((printed.lhs - printed.rhs).xreplace({d.delta: sp.sqrt(d2)})) != 0


def test_eq63_condition_is_lambda1_plus_s_lambda3():
    v = fr.necessity_values()
    res = sp.factor(-v[d.delta_n[0]] - d.s * d.delta * v[d.delta_n[2]])
    assert sp.cancel(res / (d.lam[0] + d.s * d.lam[2])).free_symbols.isdisjoint({d.lam[0]})


def test_frames_mixed_eq67_holds_with_V_transpose(claims):
    f = ("xn^2 + yn^2 + zn^2 = (xn' - (V11*Deltax + V21*Deltay + V31*Deltaz))^2 + (yn' - (V12*Deltax + V22*Deltay"
         " + V32*Deltaz))^2 + (zn' - (V13*Deltax + V23*Deltay + V33*Deltaz))^2")
    assert judge(claims["th2.eq67"], f).verdict.startswith("confirmed")
    r = judge(claims["th2.eq67"])
    assert r.verdict == "discrepancy" and r.counterexample["point"]["s"].startswith("-1")


def test_eq68_primes_printed_fails_where_k_lambda1_is_not_one():
    """An exact point where (64) and (67) hold, k λ1 = 2: the primed (68) vanishes, the printed one does not."""
    xn = sp.Matrix([1, 2, 2])                       # |x_n| = 3
    c = 2
    xnp = c * sp.Matrix([2, 1, 2])                  # |x'_n| = 6 = c |x_n|   (64)
    dp = xnp - sp.Matrix([2, 2, 1])                 # |x'_n - Δ'| = 3 = |x_n|  (67)
    assert (xnp.T * xnp)[0] == c**2 * (xn.T * xn)[0] and ((xnp - dp).T * (xnp - dp))[0] == (xn.T * xn)[0]
    bracket = 2 * (dp.T * xnp)[0] - (dp.T * dp)[0]
    assert (c**2 - 1) * (xnp.T * xnp)[0] - bracket * c**2 == 0
    assert (c**2 - 1) * (xn.T * xn)[0] - bracket * c**2 != 0


def test_eq17_18_sphere_is_the_primed_point_not_twelfth_powers(results):
    """(17) = (18) on a Theorem I motion (Δ = q R n): |x'_n|² = k²Σλ_i² x_n,i², which Σ x_n,i^12 is not."""
    m = nu.random_motion(random.Random(17), "I")
    lam, _, V = nu.svd(m.A)
    x, xp = m.point()
    assert x[2] > 0 and xp[2] > 0
    assert any(mp.almosteq(lam[i], lam[i + 1], mp.mpf(10)**-40) for i in (0, 1))  # Theorem I: a repeated value
    xn, xnp = V.T * x, V.T * xp
    ellipsoid = m.k**2 * sum(lam[i]**2 * xn[i]**2 for i in range(3))
    assert mp.almosteq(sum(c**2 for c in xnp), ellipsoid, mp.mpf(10)**-40)
    assert abs(sum(c**12 for c in xn) - ellipsoid) > mp.mpf(10)**-3
    r = results["th2.eq17_18"]
    assert (r.verdict, r.cause, r.finding) == ("discrepancy", "transcription", findings.PRIMES.id)
    assert [(rd["name"], rd["verdict"]) for rd in r.readings] == [("primes restored", "confirmed")]


def test_eq68_reading_with_primes_is_confirmed(results):
    r = results["th2.eq68"]
    assert (r.verdict, r.cause, r.finding) == ("discrepancy", "transcription", findings.PRIMES.id)
    assert [rd["verdict"] for rd in r.readings] == ["confirmed"]


def test_theorem3_random_det_negative_motions_are_seen_from_behind():
    rng = random.Random(5)
    with mp.workdps(50):
        for _ in range(5):
            m = nu.random_motion(rng, "III-")
            assert mp.det(m.A) < 0 and mp.det(m.H) < 0
            for X, Y in m.points:  # the standing assumption, by the forward model
                x = mp.matrix([X, Y, 1]) / (m.n.T * mp.matrix([X, Y, 1]))[0]
                assert x[2] > 0 and (m.R * x + m.t)[2] > 0
            Rn = m.R * m.n  # the t2 plane (Rn)·x' = det H < 0: the origin is on the far side of the patch
            assert mp.almosteq(1 + (Rn.T * m.t)[0], mp.det(m.H), mp.mpf(10) ** -40)


def test_eq2_is_first_order_in_theta(results):
    assert results["th2.eq2"].verdict == "confirmed"
    true = d.pure_parameters()[d.a_[1]]
    printed = (-d.n3 * d.theta + model.pb * d.dx) / (1 + model.pc * d.dz)
    second = sp.diff(printed - true, d.theta, 2).subs(d.theta, 0)
    assert sp.simplify(second) != 0   # (2) is only a first-order statement


def test_frame_transposed_U_R_Vt_is_not_R_prime():
    """On Theorem I's scene U^T R V = diag(1, 1, s) exactly (23), (30); the printed U R V^T is not."""
    sc, v = fr.scene("I"), fr.frame_values("I")
    p = sc.exact_points(1, "content")[0]
    U, V, R = (M.xreplace({k: e.xreplace(p) for k, e in v.items()}) for M in (d.U, d.V, d.Rs))
    s = p[d.s]
    assert sp.simplify(U.T * R * V - sp.diag(1, 1, s)) == sp.zeros(3, 3)
    assert sp.simplify(U * R * V.T - sp.diag(1, 1, s)) != sp.zeros(3, 3)
    assert sp.simplify(U.det() * V.det() - s) == 0      # det R' = det U det V either way


def test_same_face_two_motions_give_the_same_images():
    """A = diag(1, -1, 1): the plane z = 1 moved by R1 and the plane x + z = 1 moved by R2 map every image point alike."""
    motions = []
    for m in (sp.Matrix([0, 0, 1]), sp.Matrix([1, 0, 1])):
        sol = d.theorem3_solution(Um=sp.diag(1, -1, 1), Vm=sp.eye(3), sign=-1, m=m, scale=1)
        motions.append(tuple(_mp(M) for M in (sol["R"], sol["delta"], sol["normal"])))
    assert mp.norm(motions[0][0] - motions[1][0]) > 1                 # two different rotations
    for R, t, n in motions:
        assert mp.norm(R.T * R - mp.eye(3)) == 0 and mp.det(R) == 1
    for X, Y in PATCH[:3]:
        images = []
        for R, t, n in motions:                                       # the forward model, image by image
            ray = mp.matrix([mp.mpf(X), mp.mpf(Y), 1])
            x = ray / (n.T * ray)[0]
            xp = R * x + t
            assert x[2] > 0 and xp[2] > 0                               # in front at t1 and t2
            images.append((xp[0] / xp[2], xp[1] / xp[2]))
        assert mp.almosteq(images[0][0], images[1][0], mp.mpf(10) ** -45)
        assert mp.almosteq(images[0][1], images[1][1], mp.mpf(10) ** -45)


def test_circle_longest_axis_fails_for_the_distinct_value_largest(results):
    """th2.circle-longest-axis: a random Theorem I motion (Δ = q R n) with the distinct singular value the largest.
    The ellipsoid (18) has semi-axis √d/(kλ_i) along V_i; the plane normal n is along the distinct value's V_i
    (the circular sections' axis), whose semi-axis is then the shortest, not the longest."""
    rng = random.Random("test/th2/longest")
    n = mp.matrix([mp.mpf("0.1"), mp.mpf("-0.2"), mp.mpf("0.5")])
    while True:                                                  # a rotation that keeps the patch in front
        R = nu._rotation(rng)
        t = mp.mpf("0.8") * (R * n)                              # q = 0.8 > 0: the third value exceeds the pair
        if all(z > 0 and zp > 0 for z, zp in _in_front(R, t, n)) and (R + t * n.T)[2, 2] > 0:
            break
    H = R + t * n.T
    k = H[2, 2]
    assert k > 0
    U, S, Vt = mp.svd_r(H / k)
    S = list(S)
    pair = [i for i in range(3) if any(j != i and abs(S[i] - S[j]) < 1e-40 for j in range(3))]
    (odd,) = set(range(3)) - set(pair)
    assert len(pair) == 2 and S[odd] > S[pair[0]] + mp.mpf("0.1")          # λ1 = λ2 < λ3
    axis = mp.matrix([Vt[odd, 0], Vt[odd, 1], Vt[odd, 2]])
    assert mp.norm(axis - n / mp.norm(n)) < 1e-40 or mp.norm(axis + n / mp.norm(n)) < 1e-40   # the plane ⊥ that axis
    semi = [1 / (k * s) for s in S]                              # semi-axes of (18) in units of √d
    assert semi[odd] == min(semi) < max(semi)                    # the shortest axis, not 'the longest one'
    assert results["th2.circle_perpendicular"].finding == findings.LONGEST_AXIS.id


def test_eq59_w_squared_from_the_world_form_of_58():
    """th2.eq59-w at 50 digits: with (41) n = w V (δ, 0, 1), (56) Δ = w^-1 U Δ', (57) R = U R' V^T (R' of (49), Δ' of
    (55)) and rotations U, V, the β that makes (58) Δ = h R n hold is the root of -β = w²h (αδ + β), not of the
    printed -β = wh (αδ + β)."""
    rng = random.Random("test/th2/eq59")
    Um, Vm = nu._rotation(rng), nu._rotation(rng)
    al, de, w, h, l2, s = (mp.mpf(v) for v in ("0.6", "1.3", "1.7", "0.4", "0.9", "-1"))
    beta = -w**2 * h * al * de / (1 + w**2 * h)                     # row 1 of Δ' = w²h R' (δ, 0, 1)
    l3 = l2 * (s * al + w**2 * h * (-s * beta * de + s * al))        # row 3
    Rp = mp.matrix([[al, 0, beta], [0, 1, 0], [-s * beta, 0, s * al]])
    dprime = mp.matrix([-beta, 0, l3 / l2 - s * al])
    n = w * Vm * mp.matrix([de, 0, 1])
    R, Delta = Um * Rp * Vm.T, Um * dprime / w
    assert mp.norm(Delta - h * R * n) < 1e-40                        # (58) holds
    assert abs(-beta - w * h * (al * de + beta)) > 0.05              # the printed (59) does not


def test_eq52_flipping_U1_flips_V1_only():
    """th2.eq52-U1 at 50 digits: for a random A with distinct singular values, U_1 -> -U_1 keeps A = U Λ V^T only
    with V_1 -> -V_1 (A V_1 = λ1 U_1); flipping every V_i, as printed, gives another matrix."""
    rng = random.Random("test/th2/eq52")
    A = mp.matrix([[mp.mpf(rng.uniform(-1, 1)) for _ in range(3)] for _ in range(3)])
    U, S, Vt = mp.svd_r(A)
    assert min(abs(S[i] - S[j]) for i in range(3) for j in range(i)) > 1e-3 and min(S) > 1e-3
    F = mp.diag([-1, 1, 1])
    L = mp.diag(S)
    assert mp.norm(U * F * L * (F * Vt) - A) < 1e-40                  # V_1 flipped with U_1
    assert mp.norm(U * F * L * (-Vt) - A) > 1e-3                      # every V_i flipped: not A
    assert mp.sign(mp.det(U) * mp.det(Vt)) == mp.sign(mp.det(A))        # s = sgn det A
