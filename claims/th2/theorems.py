"""Part II, Theorems I-III with the equations and statements their proofs make, (17)-(70).

Derivations: :mod:`eqaudit.derivations.th2.theorems` (the solutions, derived from the
circular-section condition), :mod:`eqaudit.derivations.th2.facts` (those solutions in each
claim's symbols), :mod:`eqaudit.derivations.th2.frames` (scenes with the SVD in closed form),
:mod:`eqaudit.derivations.th2.numeric` (random motions, mpmath SVD at 50 digits).
"""
from __future__ import annotations

import mpmath as mp
import sympy as sp

from eqaudit import Convention, Evidence, PropertyTarget, Reading, Target, algebra
from eqaudit.models.rigid import quaternion_rotation
from eqaudit.derivations.th2 import theorems as d
from eqaudit.derivations.th2 import frames as fr
from eqaudit.derivations.th2 import facts as fa
from eqaudit.derivations.th2 import numeric as nu
from eqaudit.numeric import evaluate

from .common import ABC, ABC_ROW, A_MAT, A_MAT_T, DELTA, DELTAP, claimer, col, det, mat, mat_t, row
from .findings import (EQ54_SIGN, EQ59_W, EQ63_LAMBDA, FRAME_TRANSPOSED, FRAMES_MIXED, K_POSITIVE, LONGEST_AXIS,
                       PRIMES, SAME_FACE, U_INDEX)

claim = claimer("th2", "III Computing actual motion parameters from pure parameters")
FRAME = f"{mat_t('U')}*{mat('R')}*{mat('V')}"
DD = "dd = delta/abs(delta)*sqrt((lambda1^2 - lambda2^2)/(lambda2^2 - lambda3^2))"
AL = "al = (lambda1 + s*lambda3*dd^2)/(lambda2*(1 + dd^2))"
BE = "be = -dd/abs(dd)*sqrt(1 - al^2)"
MISREAD = ("the seed renders the primes of x_n'^2 as a 1 in the exponent (a transcription slip): the reading "
           "restores them")
PM = ("The printed ± signs are read as the solution the scene's motion belongs to: δ takes the sign of "
      "the true δ, and β = -sgn(δ)(1-α²)^{1/2} as the theorem's parenthesis states.")
IN_FRONT = ("the object in front of the camera: the points used have z > 0 and z' > 0", "F = 1 (as the paper sets it)")


def _on(case, derived, prove=True, before_29=False, **kw):
    """A target on Theorem ``case``'s scene: the published statement is checked on the model,
    and ``derived()`` (facts of :mod:`eqaudit.derivations.th2.facts`) is the correct statement shown with it; a step
    ``before_29`` (the proof's k > 0) must also hold at general motions with k < 0."""
    return lambda: Target(derived=derived(), scene=fr.scene(case, before_29), prove_on_model=prove, **kw)


BUILT_I = ("Theorem I's scene is drawn in the SVD frame with R' = diag(1, 1, s), Δ' = (0, 0, r - s) and D = diag(1, 1, r), "
           "so k λ1 = 1")
BUILT_II = ("Theorem II's scene is drawn in the SVD frame with R' of (49)'s form, Δ'_y = 0 and D_22 = 1, so k λ2 = 1")
K_NEGATIVE = ("the formula holds where k > 0; where k < 0 (every point used in front of the camera, the plane's point "
              "on the optical axis behind it at t1 or t2: th2.k_positive) the same formula holds for -A, whose SVD is "
              "(-U) Λ V^T. No edit of one symbol repairs that: the sign of A must be fixed first, by the depth of a "
              "point used ((k A m)_3 > 0 at m = (X, Y, 1))")


AFTER_29 = ("A step after (29), which asserts k > 0: judged under k > 0, as the proof has it by then. Where k < 0 "
            "(th2.k_positive) k = -1/λ instead and R' changes with it (Theorem I: diag(-1, -1, s)); Theorem {} then "
            "holds for -A.")
STEP_AFTER_29 = ("Also ({}), where the proof derives the same formula after (29) has asserted k > 0: as that step "
                 "it is judged under k > 0, and confirmed.")
SIGN_OF_K = {**{d.U[i]: sp.sign(d.k) * d.U[i] for i in range(9)}, d.s: sp.sign(d.k) * d.s}


def _signed_k(e: sp.Eq) -> sp.Eq:
    """A statement derived for k > 0, for either sign of k: of sgn(k) A, whose SVD is (sgn(k) U) Λ V^T
    with det = sgn(k) s (and k = 1/λ_i read |k| = 1/λ_i)."""
    e = e.xreplace(SIGN_OF_K)
    return sp.Eq(sp.Abs(d.k), e.rhs) if e.lhs == d.k else e


def _statement(case, derived, prove=True, no_repair=""):
    """A theorem's statement on the motions it speaks of, k of either sign (frames.statement_scene),
    the derived statement shown for either sign (:func:`_signed_k`)."""
    def target():
        made = derived()
        signed = [_signed_k(e) for e in made] if isinstance(made, list) else _signed_k(made)
        return Target(derived=signed, scene=fr.statement_scene(case), prove_on_model=prove, no_repair=no_repair)
    return target


def _world(case, key, sol):
    return _statement(case, lambda: fa.eq(_lhs(key), sol()[key]), no_repair="" if key == "normal" else K_NEGATIVE)


def _lhs(key):
    return {"R": d.Rs, "delta": d.T, "normal": d.N}[key]


def _t1():
    return d.theorem1_solution()


def _t1f(*keys):
    return lambda: fa.theorem1(*keys)


def _t2f(*keys):
    return lambda: fa.theorem2(*keys)


def _svd(*keys):
    return lambda: fa.svd_identities(*keys)

# --- property checks -------------------------------------------------------------------

def _count(case, expect_consistent, expect_candidates, what):
    def check() -> Evidence:
        t = nu.tally(case, 30)
        ok = t.consistent_counts == (expect_consistent,) and t.truth_found == t.instances \
            and t.derived_agree == t.instances
        details = (f"{t.instances} random motions ({what}), mpmath SVD at {nu.DPS} digits: of the {t.candidates} "
                   f"candidate sign choices the printed theorem allows, {'/'.join(map(str, t.consistent_counts))} "
                   f"consistent (R a rotation and R + Δ n^T = A/λ); the true motion among them in {t.truth_found}/"
                   f"{t.instances}; the derived solutions of part2 equal the consistent candidates in "
                   f"{t.derived_agree}/{t.instances}; s = sgn det A in {t.s_is_sign_det}/{t.instances}.")
        return Evidence(ok, False, f"{expect_consistent} consistent solution(s) aside from scale", details,
                        None if ok else {"point": (t.failures or [{}])[0]})
    return lambda: PropertyTarget(check=check)


def _exact_reflection_motion():
    """R = diag(1, -1, -1), Δ = (0, 0, 2), plane z = 1: points (x, y, 1) go to (x, -y, 1)."""
    R = sp.diag(1, -1, -1)
    t = sp.Matrix([0, 0, 2])
    n = sp.Matrix([0, 0, 1])
    H = d.homography(R, t, n)
    return R, t, n, H


def _singular_values_sq(H):
    return sorted(set((H.T * H / H[2, 2]**2).eigenvals()))


def _reflection_breaks_the_condition() -> bool:
    """Whether :func:`_exact_reflection_motion` is an admissible motion (k > 0, points of the plane in front at t1
    and t2) with Δ along the t2 normal (Δ ∥ R n, Δ != 0) and three equal singular values: then a translation along
    the normal need not give multiplicity two (Theorem I), and Δ != 0 can give three (Theorem III)."""
    R, t, n, H = _exact_reflection_motion()
    along = any(e != 0 for e in t) and all(e == 0 for e in t.cross(R * n))
    points = [sp.Matrix([x, y, 1]) for x, y in ((0, 0), (sp.Rational(1, 2), -1), (-1, sp.Rational(1, 3)))]
    in_front = all(p_[2] > 0 and (H * p_)[2] > 0 for p_ in points)   # on the plane z = 1: x = (x, y, 1)
    return along and in_front and H[2, 2] > 0 and len(_singular_values_sq(H)) == 1


def _repeated_needs_parallel() -> bool:
    """Necessity of Theorem I's condition, for every motion: H = R + Δ n^T = R M with M = I + u n^T, u = R^T Δ,
    so A^T A ∝ M^T M, whose characteristic polynomial is (μ - 1)(μ² - (2 + 2p + q) μ + (1 + p)²), p = n·u,
    q = |u|²|n|². A repeated root is 1 = a root of the quadratic, where 1 - (2 + 2p + q) + (1 + p)² = -|u × n|², or a
    double root of it, where the discriminant q (4 + 4p + q) vanishes, and 4 + 4p + q = (2 + p)² + |u × n|²: each
    needs u × n = 0 (or u = 0, Theorem III), i.e. Δ ∥ R n. Every step is a polynomial identity, checked by expansion."""
    u, mu = sp.Matrix(sp.symbols("u1:4", real=True)), sp.Symbol("mu")
    n = d.N
    M = sp.eye(3) + u * n.T
    p, q = (n.T * u)[0], (u.T * u)[0] * (n.T * n)[0]
    cross = (u.cross(n).T * u.cross(n))[0]
    quad = mu**2 - (2 + 2 * p + q) * mu + (1 + p)**2
    identities = ((M.T * M).charpoly(mu).as_expr() - (mu - 1) * quad,
                  quad.subs(mu, 1) + cross,
                  (2 + 2 * p + q)**2 - 4 * (1 + p)**2 - q * (4 + 4 * p + q),
                  4 + 4 * p + q - (2 + p)**2 - cross)
    return all(sp.expand(e) == 0 for e in identities)


def _theorem1_condition() -> Evidence:
    necessary = _repeated_needs_parallel()
    # sufficiency: Δ = q R n gives R + Δ n^T = R (I + q n n^T), so A^T A ∝ (I + q n n^T)^2
    q = sp.Symbol("q", real=True)
    Rm, nn = quaternion_rotation(*sp.symbols("q0:4", real=True)), d.N
    M = sp.eye(3) + q * nn * nn.T
    same = all(sp.expand(e) == 0 for e in d.homography(Rm, q * Rm * nn, nn) - Rm * M)
    ev = M.eigenvals()
    R, t, n, Hx = _exact_reflection_motion()
    sv = _singular_values_sq(Hx)
    holds = necessary and same and not _reflection_breaks_the_condition()
    details = (f"Necessity proved for every motion ({necessary}): with u = R^T Δ, A^T A ∝ (I + u n^T)^T (I + u n^T), "
               f"whose eigenvalues are 1 and the roots of μ² - (2 + 2 n·u + |u|²|n|²) μ + (1 + n·u)²; by polynomial "
               f"identities a repeated one needs u × n = 0 (|u × n|² = |u|²|n|² - (n·u)² is what separates them), "
               f"i.e. Δ ∥ R(a, b, c). "
               f"Sufficiency: with Δ = q R n, R + Δ n^T = R (I + q n n^T) ({same}) and I + q n n^T has eigenvalues "
               f"{sorted(map(str, ev))}, so the multiplicity is two only if 1 + q|n|^2 != ±1: it fails for "
               f"q|n|^2 = -2 (n·R^TΔ = -2), where the singular values are all equal. Exact counterexample: "
               f"R = diag(1, -1, -1), Δ = (0, 0, 2), plane z = 1 (every point (x, y, 1) goes to (x, -y, 1), in front "
               f"of the camera at t1 and t2, k = 1): translation along the normal at t2, yet λ^2 = {sv}.")
    return Evidence(holds, necessary, "λ1 = λ2 != λ3  ⇔  Δ = q R(a, b, c) with q != 0 and q|n|^2 != -2",
                    details, {"point": {"R": "diag(1,-1,-1)", "Delta": "(0,0,2)", "plane": "z = 1", "singular values": "1, 1, 1"},
                              "symbols": {"q": "-2", "n.R^T Delta": "-2", "k": "1"}},
                    assumptions=IN_FRONT)


def _k_positive() -> Evidence:
    """The proof of (29): z' = k z at x = y = 0 -- needs the optical axis point on the patch."""
    R = sp.Matrix([[sp.Rational(-3, 5), 0, sp.Rational(4, 5)], [0, 1, 0], [sp.Rational(-4, 5), 0, sp.Rational(-3, 5)]])
    n = sp.Matrix([0, 0, 1])
    t = sp.zeros(3, 1)
    pts = [(-1, 0), (-sp.Rational(3, 2), sp.Rational(1, 2)), (-2, -sp.Rational(1, 2)), (-sp.Rational(5, 4), -1)]
    depths = []
    for X_, Y_ in pts:
        p = sp.Matrix([X_, Y_, 1])
        depths.append((p[2], (R * p + t)[2]))
    kk = d.k_value(R, t, n)
    in_front = all(z1 > 0 and z2 > 0 for z1, z2 in depths)
    tl = nu.tally("II", 10, k_positive=False)
    details = (f"Counterexample: plane z = 1, R = rotation about the y axis with cos = -3/5, sin = 4/5, Δ = 0; the four "
               f"image points {pts} are in front of the camera at t1 and t2 (depths {depths}), but k = {kk} < 0. The "
               f"proof's step 'x = y = 0 gives z' = k z' assumes the point of the plane on the optical axis is in front at "
               f"both times. On {tl.instances} random motions with k < 0 (four points in front at both times) the "
               f"printed Theorem II returns {'/'.join(map(str, tl.consistent_counts))} consistent solution(s) and the "
               f"true motion is among them in {tl.truth_found}/{tl.instances}.")
    return Evidence(not (in_front and kk < 0), False,
                    "k = z'/z of the patch's point on the optical axis: k > 0 iff that point is on one side of the camera "
                    "at t1 and t2",
                    details, {"point": {"R": "[[-3/5,0,4/5],[0,1,0],[-4/5,0,-3/5]]", "Delta": "0", "plane": "z = 1", "k": str(kk)},
                               "symbols": {"k": str(kk)}},
                    assumptions=IN_FRONT)


def _beta_sign() -> Evidence:
    Rp, _, _ = d.theorem2_frame()
    l1, l2, l3 = d.lam
    prod = sp.factor(Rp[0, 2] * d.delta)
    expected = -d.delta**2 * (l1 - d.s * l3) / (l2 * (1 + d.delta**2))
    proved = algebra.is_zero(prod - expected)
    t = nu.tally("II", 30)
    return Evidence(proved and t.consistent_counts == (2,), proved, sp.latex(prod),
                    f"Derived: β δ = {prod}; with λ1 > λ3 >= 0 and s = ±1, λ1 - s λ3 > 0, so β δ < 0 whenever δ != 0. "
                    f"On {t.instances} random motions exactly the two sign choices with sgn β = -sgn δ are consistent.")


def _theorem2_condition() -> Evidence:
    import random
    rng = random.Random("th2/condition")
    gaps, along = [], []
    with mp.workdps(nu.DPS):
        for _ in range(20):
            m = nu.random_motion(rng, "II")
            lam, _, _ = nu.svd(m.A)
            gaps.append(min(lam[0] - lam[1], lam[1] - lam[2]) / lam[0])
            m1 = nu.random_motion(rng, "I")
            l1, _, _ = nu.svd(m1.A)
            along.append(min(l1[0] - l1[1], l1[1] - l1[2]) / l1[0])
    ok = min(gaps) > mp.mpf(10)**-30 and max(along) < mp.mpf(10)**-40
    return Evidence(ok, False, "distinct singular values ⇔ Δ not along R(a, b, c)",
                    f"20 random motions with Δ not along the normal at t2: smallest relative gap {mp.nstr(min(gaps), 5)}; "
                    f"20 with Δ = q R n: largest relative gap {mp.nstr(max(along), 5)} (a repeated value). The necessity "
                    f"proof (58)-(63) is checked in th2.eq61-eq63.")


def _theorem3_condition() -> Evidence:
    R, t, n, H = _exact_reflection_motion()
    sv = _singular_values_sq(H)
    tl = nu.tally("III-", 20)
    # sufficiency: Δ = 0 gives R + 0 n^T = R, orthogonal: A^T A = I/k^2
    Rm = quaternion_rotation(*sp.symbols("q0:4", real=True))
    H0 = d.homography(Rm, sp.zeros(3, 1))
    suff = all(algebra.is_zero(e) for e in H0.T * H0 - sp.eye(3))
    return Evidence(suff and not _reflection_breaks_the_condition(), suff,
                    "λ1 = λ2 = λ3 ⇔ Δ = 0, or Δ = -2 R n/|n|^2 (det A < 0)",
                    f"Sufficiency proved (Δ = 0: (R + 0)^T (R + 0) = I, {suff}). Necessity fails: R = diag(1,-1,-1), "
                    f"Δ = (0, 0, 2), plane z = 1 moves every point (x, y, 1) to (x, -y, 1) (in front at t1 and t2, k = 1) "
                    f"with λ^2 = {sv} and Δ != 0; there the t2 plane is (Rn)·x' = 1 + n·R^TΔ = -1, so the camera sees the patch "
                    f"from behind (det A < 0). The proof's step from (68) equates coefficients 'for all x'_n', but (68) "
                    f"only holds on the plane, where k λ1 = 1 leaves 2 Δ'·x'_n = |Δ'|^2, a plane, not a contradiction. "
                    f"On {tl.instances} random motions Δ = -2 R n/|n|^2 (det A < 0) the printed R = A/λ1 is never a "
                    f"rotation ({tl.truth_found} found); the derived family R = U(I - 2 m m^T)V^T contains the truth in "
                    f"{tl.derived_agree}/{tl.instances}.",
                    {"point": {"R": "diag(1,-1,-1)", "Delta": "(0,0,2)", "plane": "z = 1", "singular values": "1, 1, 1"},
                     "symbols": {"Deltax": "0", "Deltay": "0", "Deltaz": "2", "det A": "-1"}},
                    assumptions=IN_FRONT)


# (35)-(36) write A A^T = Q^T diag Q: Q's rows are the eigenvectors, the transpose of the column convention of U in (8)
Q_ROWS = Convention("Q's rows are the eigenvectors (Q = U^T, the transpose of (8)'s column convention)",
                    lambda e: e.xreplace({d.U[i, j]: d.U[j, i] for i in range(3) for j in range(3)}))
DET_A = ("(a1*(a5 - a6*a8) - a2*(a4 - a6*a7) + a3*(a4*a8 - a5*a7))")


def _eigen(case, derived):
    """(35)-(36) under the convention ``Q_ROWS``; the symbolic step compares with the SVD identity ``derived``."""
    return lambda: Target(derived=derived(), scene=fr.scene(case), conventions=(Q_ROWS,), prove_on_model=False)


def _svd_orbit():
    """The SVDs of A = λ (U1 V1^T + U2 V2^T) (λ1 = λ2 = λ, λ3 = 0), from one of them.

    V'_1, V'_2 is any orthonormal basis of V_3^⊥, so V'_{12} = V_{12} Q with Q in O(2);
    U'_i = A V'_i / λ forces U'_{12} = U_{12} Q; A V_3 = 0 and A^T U_3 = 0 leave the signs
    of U'_3 and V'_3 free and independent.  Yields (name, G_U, G_V) with U' = U G_U,
    V' = V G_V, for Q a rotation or a reflection (angle 2 atan t) and the four signs.
    """
    t = sp.Symbol("t", real=True)
    c, sn = (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)
    for name, Q in (("rotation", sp.Matrix([[c, -sn], [sn, c]])), ("reflection", sp.Matrix([[c, sn], [sn, -c]]))):
        for eu in (1, -1):
            for ev in (1, -1):
                yield f"{name}, U3 sign {eu:+d}, V3 sign {ev:+d}", sp.diag(Q, eu), sp.diag(Q, ev)


def _eq37_unique() -> Evidence:
    """(37): det(U) U_3 det(V) V_3^T is the same for every SVD of A when λ1 = λ2, λ3 = 0.

    Every SVD is U' = U G_U, V' = V G_V (:func:`_svd_orbit`), so it suffices to prove, in the
    frame of one SVD, G_U Λ G_V^T = Λ (the same A) and det(G_U) G_U e_3 (det(G_V) G_V e_3)^T = e_3 e_3^T.
    """
    lm = sp.Symbol("lambda", positive=True)
    Lam = sp.diag(lm, lm, 0)
    e3 = sp.Matrix([0, 0, 1])
    svd_ok, same = [], []
    for _, GU, GV in _svd_orbit():
        svd_ok.append(all(algebra.is_zero(e) for e in GU * Lam * GV.T - Lam))
        same.append(all(algebra.is_zero(e) for e in GU.det() * GU * e3 * (GV.det() * GV * e3).T - e3 * e3.T))
    ok = all(svd_ok) and all(same)
    return Evidence(ok, ok, r"\det(U') U'_3 \det(V') V_3'^T = \det(U) U_3 \det(V) V_3^T \text{ for every SVD } A = U' \Lambda V'^T",
                    f"Proved symbolically for λ1 = λ2 = λ, λ3 = 0, in the frame of one SVD A = U Λ V^T: every SVD of A is "
                    f"U' = U diag(Q, ±1), V' = V diag(Q, ±1) with Q in O(2) (a rotation or a reflection by 2 atan t; the "
                    f"reflection includes the interchange of V1 and V2, with U1 and U2 following as U_i = A V_i/λ1); these are "
                    f"SVDs of the same A in {sum(svd_ok)}/{len(svd_ok)} cases, and det(U')U'_3 det(V')V'_3^T is unchanged in "
                    f"{sum(same)}/{len(same)} (a sign flip of U_3 flips det U, an interchange of V1, V2 flips det U and det V "
                    f"together). So R = λ1^{{-1}}A + s U_3 V_3^T of (37) does not depend on the SVD chosen, as the text argues.")


def _rank_at_least_two() -> Evidence:
    """λ2 > 0 (so λ1 = λ2 != 0): R + Δ n^T = R (I + u n^T), u = R^T Δ, and I + u n^T has the eigenvalue 1 twice."""
    u = sp.Matrix(sp.symbols("u1:4", real=True))
    ev = (sp.eye(3) + u * d.N.T).eigenvals()
    ok = ev.get(sp.Integer(1), 0) >= 2
    return Evidence(ok, ok, r"\operatorname{rank}(R + \Delta n^T) \ge 2 \Rightarrow \lambda_1 \ge \lambda_2 > 0",
                    f"R + Δ(a, b, c) = R (I + u n^T) with u = R^TΔ; the eigenvalues of I + u n^T are {ev} (symbolic), so "
                    f"its rank is at least 2 and at most one singular value of A vanishes: λ1 = λ2 = 0 is impossible, as the "
                    f"text says (the ellipsoid (18) never degenerates into two parallel planes).")


def _nonzero_k_lambda_w() -> Evidence:
    """(26)'s factors: k λ1 w != 0 on every motion of Theorem I's scene."""
    sc = fr.scene("I")
    pts = sc.points(24, nu.DPS)
    low = min(min(abs(p[d.k]), abs(p[d.lam[0]]), abs(p[d.w])) for p in pts)
    Rp, _ = fa.theorem1_frame()
    cols = all(Rp[:, j].norm() != 0 for j in (0, 1))
    ok = low > 0 and cols
    return Evidence(ok, False, r"k \ne 0,\ \lambda_1 \ne 0,\ w \ne 0",
                    f"On {len(pts)} motions of Theorem I's scene the smallest of |k|, λ1, |w| is {mp.nstr(low, 5)}; R' has "
                    f"unit first and second columns (k λ1 = 1 in the frame solution), so k λ1 = 0 would contradict its "
                    f"orthonormality, and w = 0 would make (a, b, c) = w V_3 vanish, contradicting (3).",
                    assumptions=fr.scene("I").hypotheses)


def _p_rank_two() -> Evidence:
    """P = A A^T - λ3^2 I has rank 2 on Theorem I's scene (exact rational points)."""
    sc = fr.scene("I")
    A = sp.Matrix(3, 3, list(d.a_) + [1])
    ranks = []
    for p in sc.exact_points(6):
        at = {s_: sc.values[s_].xreplace(p) for s_ in list(d.a_) + [d.lam[2]]}
        Ap = A.xreplace(at)
        ranks.append((Ap * Ap.T - at[d.lam[2]]**2 * sp.eye(3)).rank())
    ok = set(ranks) == {2}
    return Evidence(ok, ok, r"\operatorname{rank} P = 2",
                    f"P = A A^T - λ3^2 I computed exactly at {len(ranks)} rational motions of Theorem I's scene: ranks "
                    f"{ranks} (λ1^2 - λ3^2 != 0 on the diagonal, as the text says).", assumptions=sc.hypotheses)


def _longest_axis() -> Evidence:
    """The ellipsoid (18) with λ1 > λ2 > λ3: semi-axes sqrt(d)/(k λ_i), the longest along z_n."""
    l1, l2, l3 = sp.symbols("l1:4", positive=True)
    dd_, kk = sp.symbols("d k", positive=True)
    axes = [sp.sqrt(dd_) / (kk * li) for li in (l1, l2, l3)]
    gap = sp.simplify((axes[2] - axes[1]).subs({l2: l3 + sp.Symbol("e", positive=True)}))
    ok = gap.is_positive is True
    return Evidence(ok, ok, r"\text{semi-axes } \sqrt{d}/(k\lambda_i)\text{: the longest along } z_n",
                    f"(18), k^2(λ1^2 x_n^2 + λ2^2 y_n^2 + λ3^2 z_n^2) = d, has semi-axes √d/(kλ_i); with λ2 = λ3 + e, e > 0, "
                    f"the z_n semi-axis minus the y_n one is {gap} > 0.")


def _surface_anywhere() -> Evidence:
    """Theorem III: for every plane normal m (V frame) the frame solution with D = I is a motion."""
    m = sp.Matrix(sp.symbols("m_1 m_2 m_3", real=True))
    ok = []
    for sign in (1, -1):
        sol = d.theorem3_solution(Um=sp.eye(3), Vm=sp.eye(3), sign=sign, m=m, scale=1)
        R = sol["R"]
        ok.append(all(algebra.is_zero(e) for e in R.T * R - sp.eye(3)) and algebra.is_zero(R.det() - sign)
                  and all(algebra.is_zero(e) for e in R + sol["delta"] * sol["normal"].T - sp.eye(3)))
    good = all(ok)
    return Evidence(good, good, r"D = I = R' + \Delta' m^T \text{ has an orthogonal solution } R' \text{ for every } m",
                    f"With λ1 = λ2 = λ3 (D = kΛ = I) the frame solution R' = I - (1 - s) m m^T/|m|^2, Δ' = (1 - s) m/|m|^2 is "
                    f"orthogonal with det R' = s and R' + Δ' m^T = I for every plane normal m, symbolically for s = +1 and "
                    f"s = -1: {ok}. So A fixes no plane: the object surface can be anywhere (for s = +1 with R = λ1^{{-1}}A "
                    f"for every plane; for s = -1 each plane has its own R, th2.theorem3.R).")


def _coefficients_step() -> Evidence:
    """(68) holds on every point of the patch of the exact motion of :func:`_exact_reflection_motion`, yet Δ' != 0."""
    R, t, n, H = _exact_reflection_motion()
    X_, Y_ = sp.symbols("X Y", real=True)
    x = sp.Matrix([X_, Y_, 1])                 # the points of the plane z = 1
    xp = R * x + t
    Um, Vm = sp.diag(1, -1, 1), sp.eye(3)     # an SVD of A = H = diag(1, -1, 1): Λ = I, s = det U det V = -1
    lam1, kk = 1, H[2, 2]
    xn_, xnp_, dp = Vm.T * x, Vm.T * xp, Um.T * t
    r68 = sp.expand((kk**2 * lam1**2 - 1) * (xnp_.T * xnp_)[0] - (2 * (dp.T * xnp_)[0] - (dp.T * dp)[0]) * kk**2 * lam1**2)
    r67 = sp.expand((xn_.T * xn_)[0] - ((xnp_ - dp).T * (xnp_ - dp))[0])
    svd_ok = Um * Vm.T == H / kk
    holds = not (r68 == 0 and r67 == 0 and dp != sp.zeros(3, 1))
    return Evidence(holds, True, r"(68) \text{ on the plane only: } 2\Delta'\cdot x'_n = |\Delta'|^2 \text{ with } \Delta' \ne 0",
                    f"R = diag(1, -1, -1), Δ = (0, 0, 2), plane z = 1 (k = 1, A = diag(1, -1, 1) = U V^T with U = "
                    f"diag(1, -1, 1), V = I, s = -1, SVD {svd_ok}): every point (X, Y, 1) of the patch is in front at t1 "
                    f"and t2 and satisfies (67) (residual {r67}) and (68) with primes (residual {r68}), yet Δ' = U^TΔ = "
                    f"{list(dp)} != 0. (68) holds only for x'_n on the plane z'_n = 1, not 'for all x'_n', so equating "
                    f"coefficients is not allowed; the conclusion Δ' = 0 fails exactly on the det A < 0 motions.",
                    {"point": {"R": "diag(1,-1,-1)", "Delta": "(0,0,2)", "plane": "z = 1", "U": "diag(1,-1,1)", "V": "I"},
                     "symbols": {"k": "1", "lambda1": "1", "Deltax'": "0", "Deltay'": "0", "Deltaz'": "2"}},
                    assumptions=IN_FRONT + ("λ1 = λ2 = λ3 (Theorem III)",))


def _two_circular_sections() -> Evidence:
    """Planes through the centre cutting a circle from x^T Λ^2 x = const (λ1 > λ2 > λ3 > 0): exactly two.

    A plane section is a circle of radius 1/μ iff Λ^2 - μ^2 I vanishes on the plane (a totally isotropic plane of
    that form). A form on R³ with no zero eigenvalue has no such plane (its isotropic subspaces have dimension <= 1),
    so μ is a λ_j; for μ = λ1 or λ3 the form is semidefinite with a one-dimensional kernel, whose isotropic vectors are
    the kernel only (no plane); for μ = λ2 it is diag(+, 0, -), whose isotropic planes contain the kernel e2: the
    planes spanned by e2 and (1, 0, ζ) with ζ^2 = (λ1^2 - λ2^2)/(λ2^2 - λ3^2).
    """
    l1, l2, l3 = d.lam
    p_, q_, r_ = sp.symbols("p q r", positive=True)
    ordered = {l1: r_ + q_ + p_, l2: r_ + q_, l3: r_}   # λ1 > λ2 > λ3 > 0
    zeta = sp.Symbol("zeta", real=True)
    signs = {}
    for name, mu in (("λ1", l1), ("λ2", l2), ("λ3", l3)):
        diag = [sp.factor((lj**2 - mu**2).xreplace(ordered)) for lj in (l1, l2, l3)]
        signs[name] = tuple(0 if e == 0 else (1 if e.is_positive else -1 if e.is_negative else None) for e in diag)
    semidefinite = all(signs[k].count(0) == 1 and len(set(signs[k]) - {0}) == 1 for k in ("λ1", "λ3"))
    indefinite = sorted(signs["λ2"]) == [-1, 0, 1] and signs["λ2"][1] == 0    # diag(+, 0, -), kernel e2
    middle = sp.diag(l1**2 - l2**2, 0, l3**2 - l2**2)
    v = sp.Matrix([1, 0, zeta])
    roots = sp.solve((v.T * middle * v)[0], zeta)
    e3_isotropic = middle[2, 2] == 0
    ok = (semidefinite and indefinite and not e3_isotropic and len(roots) == 2
          and sp.factor(roots[0]**2 - d.circular_section_delta()) == 0)
    return Evidence(ok, ok, r"\text{two planes: } n' \propto (\delta, 0, 1),\ \delta = \pm\left(\frac{\lambda_1^2-\lambda_2^2}{\lambda_2^2-\lambda_3^2}\right)^{1/2}",
                    f"The form Λ^2 - μ^2 I must vanish on the plane. With no zero eigenvalue it has no such plane "
                    f"(a form on R³ with no zero eigenvalue has isotropic subspaces of dimension <= 1), so μ is a λ_j. "
                    f"The signs of its diagonal under λ1 > λ2 > λ3 > 0 (symbolic): μ = λ1 {signs['λ1']}, μ = λ3 "
                    f"{signs['λ3']}, semidefinite with a one-dimensional kernel, so no plane ({semidefinite}); μ = λ2 "
                    f"{signs['λ2']}, whose isotropic planes contain the kernel e2, and the other vector is (1, 0, ζ) "
                    f"(e3 is not isotropic) with ζ in {roots}: two orientations, with ζ^2 = δ^2 of Theorem II.")


def _s_unique() -> Evidence:
    """'when U_1 changes its sign, V_i will also, where i = 1, 2, 3': at an exact point of Theorem II's scene, the SVDs
    with U_1 flipped; and s = det U det V = sgn det A at 24 points (so s does not depend on the SVD chosen)."""
    sc = fr.scene("II")
    p = sc.exact_points(1)[0]
    U, V = (sp.Matrix(3, 3, lambda i, j: sp.sympify(sc.values[M[i, j]]).xreplace(p)) for M in (d.U, d.V))
    L = sp.diag(*(sp.sympify(sc.values[x]).xreplace(p) for x in d.lam))
    A = U * L * V.T
    F1 = sp.diag(-1, 1, 1)
    printed = A == (U * F1) * L * (-V).T               # U_1 flipped, every V_i flipped
    each = A == (U * F1) * L * (V * F1).T               # U_1 flipped, V_1 flipped: A V_1 = λ1 U_1 with λ1 != 0
    dets = [(evaluate(fa.A_SYM.det(), q), q[d.s]) for q in sc.points(24, nu.DPS)]
    s_ok = all(mp.sign(da) == sg for da, sg in dets)
    return Evidence(printed and s_ok, False, r"U_i \to -U_i \iff V_i \to -V_i \; (i = 1, 2, 3); \; s = \operatorname{sgn}\det A",
                    f"At an exact motion of Theorem II's scene, flipping U_1 and every V_i gives A again: {printed}; "
                    f"flipping U_1 and V_1 only does: {each} (A V_i = λ_i U_i with λ_i != 0 ties each V_i to its own "
                    f"U_i). Read as 'when U_i changes its sign, V_i will also' (the seed's 1 for i), the sentence holds, "
                    f"and so does its conclusion: s = sgn det A at {sum(mp.sign(da) == sg for da, sg in dets)}/"
                    f"{len(dets)} motions of the scene (both signs of s drawn; det A = s λ1 λ2 λ3, λ3 > 0).",
                    {"point": {str(x): str(sp.sympify(sc.values[x]).xreplace(p)) for x in d.lam},
                     "published": "U_1 -> -U_1 with V -> -V: U diag(-1, 1, 1) Λ (-V)^T != A",
                     "model": "U_1 -> -U_1 with V_1 -> -V_1 only: U diag(-1, 1, 1) Λ (V diag(-1, 1, 1))^T = A"},
                    assumptions=sc.hypotheses, repairs=("U_i for U_1",))


def _circle_perpendicular() -> Evidence:
    """λ1 = λ2 != λ3: the only plane on which Λ^2 - μ^2 I vanishes is z_n = 0 (μ = λ1), whose axis is the longest
    only if λ3 < λ1; the forward model R = I, Δ = (0, 0, 1), plane z = 1 gives λ3 > λ1."""
    l1, l3 = d.lam[0], d.lam[2]
    at_l1 = sp.diag(0, 0, l3**2 - l1**2)          # μ = λ1: vanishes exactly on the plane z_n = 0
    at_l3 = sp.diag(l1**2 - l3**2, l1**2 - l3**2, 0)  # μ = λ3: rank 2, so definite on no plane
    v = sp.Matrix(sp.symbols("v1:4", real=True))
    kernel_l1 = sp.solve((v.T * at_l1 * v)[0], v[2])
    only_zn = kernel_l1 == [0] and at_l3.rank() == 2
    # A motion of Theorem I (Δ = q R n, q = 1) with every point of the plane in front at t1 and t2
    R, delta, n = sp.eye(3), sp.Matrix([0, 0, 1]), sp.Matrix([0, 0, 1])
    H = R + delta * n.T
    k = H[2, 2]
    A = H / k
    lam = sorted(set(sp.sqrt(e) for e in (A.T * A).eigenvals()))
    dd = sp.Symbol("d", positive=True)
    semi = [sp.sqrt(dd) / (k * sv) for sv in (A[0, 0], A[1, 1], A[2, 2])]   # V = I: the axes of (18) are x, y, z
    longest = semi[2] == max(semi, key=lambda e: e.subs(dd, 1))
    front = k > 0 and all((H * sp.Matrix([X, Y, 1]))[2] > 0 for X, Y in ((0, 0), (1, 0), (0, 1), (-1, -1)))
    ok = only_zn and longest
    return Evidence(ok, only_zn, r"\text{the circular sections are the planes } z_n = \text{const (the axis of distinct length)}",
                    f"With λ1 = λ2 != λ3 the section of (18) by a plane is a circle of radius √d/(kμ) iff Λ^2 - μ^2 I vanishes "
                    f"on it; for μ = λ1 that form is diag(0, 0, λ3^2 - λ1^2), zero exactly where z_n = 0 ({kernel_l1}); for "
                    f"μ = λ3 it is diag(λ1^2 - λ3^2, λ1^2 - λ3^2, 0), of rank 2, zero on no plane. So the plane is "
                    f"perpendicular to z_n, whose semi-axis √d/(kλ3) is the longest only when λ3 < λ1. Theorem I does not "
                    f"order them ('e.g., λ1 = λ2 != λ3'): R = I, Δ = (0, 0, 1) = 1·R n, plane z = 1 (points in front at t1 "
                    f"and t2: {front}) gives k = {k}, A = diag(1/2, 1/2, 1), singular values {lam}, and (18) is "
                    f"x_n^2 + y_n^2 + 4 z_n^2 = d: semi-axes {semi}, so the plane is perpendicular to the shortest axis.",
                    {"point": {"R": "I", "Delta": "(0, 0, 1)", "plane": "z = 1", "k": str(k), "A": "diag(1/2, 1/2, 1)"},
                     "published": "perpendicular to the longest axis", "model": "perpendicular to z_n, the shortest axis "
                     "(semi-axis √d/2 against √d)"},
                    assumptions=("λ1 = λ2 != λ3 (Theorem I)", "the points in front of the camera at t1 and t2", "F = 1"))


def _conclusion_unique() -> Evidence:
    """Two different motions with the same A = diag(1, -1, 1) (three equal singular values, det A < 0).

    In the frame of the SVD A = U I V^T (U = diag(1, -1, 1), V = I, s = -1) every plane normal m gives
    R' = I - 2 m m^T/|m|^2, Δ' = 2 m/|m|^2 with R' + Δ' m^T = I; m = (0, 0, 1) and m = (1, 0, 1) give two rotations.
    """
    Um, A = sp.diag(1, -1, 1), sp.diag(1, -1, 1)
    sols = []
    for m in (sp.Matrix([0, 0, 1]), sp.Matrix([1, 0, 1])):
        sol = d.theorem3_solution(Um=Um, Vm=sp.eye(3), sign=-1, m=m, scale=1)
        R, t, n = sol["R"], sol["delta"], sol["normal"]
        H = R + t * n.T
        ok = R.T * R == sp.eye(3) and R.det() == 1 and H == A and H[2, 2] > 0
        depths = [((n.T * sp.Matrix([X, 0, 1]))[0], X) for X in (sp.Rational(-1, 2), 0, sp.Rational(1, 2))]
        front = all(den > 0 and (H * sp.Matrix([X, 0, 1]) / den)[2] > 0 for den, X in depths)
        sols.append((R, n, ok and front))
    different = sols[0][0] != sols[1][0]
    holds = not (all(s_[2] for s_ in sols) and different)
    return Evidence(holds, True, r"\lambda_1 = \lambda_2 = \lambda_3,\ \det A < 0 \text{: a family of motions, one for every plane}",
                    f"A = diag(1, -1, 1): the plane z = 1 with R = {sols[0][0].tolist()} and the plane x + z = 1 with R = "
                    f"{sols[1][0].tolist()} are both rotations with R + Δ n^T = A (k = 1, the points (X, 0, 1)/(n·(X, 0, 1)) in "
                    f"front at t1 and t2: {[s_[2] for s_ in sols]}). Three equal singular values do not make the motion unique "
                    f"when det A < 0.",
                    {"point": {"A": "diag(1,-1,1)", "plane 1": "z = 1", "plane 2": "x + z = 1"},
                     "symbols": {"lambda1": "1", "lambda2": "1", "lambda3": "1", "s": "-1"}},
                    assumptions=IN_FRONT)


def _equal_axes() -> Evidence:
    """(17) has three unit coefficients (a sphere); (18) with λ1 = λ2 has two equal semi-axes √d/(kλ1)."""
    v = fr.scene("I").values
    equal = algebra.is_zero(v[d.lam[0]] - v[d.lam[1]])
    lhs = fa.norms().lhs
    sphere = all(sp.diff(lhs, q, 2) == 2 for q in d.xnp)
    ok = equal and sphere
    return Evidence(ok, ok, r"|x'_n|^2 = d \text{ (sphere)},\ k^2(\lambda_1^2(x_n^2 + y_n^2) + \lambda_3^2 z_n^2) = d",
                    f"(17)'s quadratic form is the identity (a sphere of radius √d, d = |x'_n|^2 > 0: {sphere}); on Theorem "
                    f"I's scene λ1 - λ2 cancels to 0 in the model's parameters ({equal}), so (18)'s semi-axes along x_n and "
                    f"y_n, √d/(kλ1) and √d/(kλ2), are equal.", assumptions=fr.scene("I").hypotheses)


def _prop(check):
    return lambda: PropertyTarget(check=check)


def _necessity(derived):
    return lambda: Target(derived=derived(), scene=fr.necessity_scene())


def _necessity_solved():
    v = fr.necessity_values()
    return [sp.Eq(d.delta_n[i], v[d.delta_n[i]]) for i in (0, 2)]


def _readoff():
    def target():
        v = fr.readoff_values()
        return Target(derived=[fa.eq(d.beta, v[d.beta]), fa.eq(d.lam[2], v[d.lam[2]])], scene=fr.readoff_scene())
    return target


def _eq63_residual():
    v = fr.necessity_values()
    return sp.factor(-v[d.delta_n[0]] - d.s * d.delta * v[d.delta_n[2]])


def _t1_normal():
    return d.theorem1_solution()["normal"]


def _eq20():
    return [fa.eq(d.Rs + d.T * _t1_normal().T, d.k * d.U * fa.LAM * d.V.T)]


def _eq21():
    return [fa.eq(d.U.T * d.Rs * d.V + d.U.T * d.T * _t1_normal().T * d.V, d.k * fa.LAM)]


def _eq28():
    Rp, _ = fa.theorem1_frame()
    return [fa.eq(d.k * d.lam[2] - d.w * d.delta_n[2], Rp[2, 2])]


def _eq36():
    """(36)'s P with Theorem I's λ2 = λ1."""
    return [e.xreplace({d.lam[1]: d.lam[0]}) for e in fa.svd_identities("P")]


def _eq38():
    return [fa.eq(d.T, fa.theorem1_q() * d.Rs * d.N)]


def _eq39():
    return fa.theorem1("Delta") + _eq38()


def _eq42():
    return [fa.eq(d.k * fa.A_SYM, d.Rs + d.T * fa.theorem2("abc")[0].rhs.T)]


def _pure_rotation():
    """(9) with Δ = 0: k A = R."""
    return [fa.eq(d.k * fa.A_SYM, d.Rs)]


def _eq64():
    return [fa.norms().xreplace({d.lam[1]: d.lam[0], d.lam[2]: d.lam[0]})]


def _eq67():
    """|x''_n| = |x_n| and (66) with the frame of (11)-(12): Δ' = V^T Δ."""
    dv = d.V.T * d.T
    return [fa.eq((d.xn.T * d.xn)[0], ((d.xnp - dv).T * (d.xnp - dv))[0])]


def _step68():
    """(68) from (64) and (67) by eliminating |x_n|^2: |x'_n|^2 - c^2 |x'_n - Δ'|^2 = 0, c = k λ1."""
    c2 = (d.k * d.lam[0])**2
    e64 = (d.xnp.T * d.xnp)[0] - c2 * (d.xn.T * d.xn)[0]
    e67 = (d.xn.T * d.xn)[0] - ((d.xnp - d.delta_n).T * (d.xnp - d.delta_n))[0]
    dot = (d.delta_n.T * d.xnp)[0]
    lhs = (c2 - 1) * (d.xnp.T * d.xnp)[0] - c2 * (2 * dot - (d.delta_n.T * d.delta_n)[0])
    assert sp.expand(lhs + e64 + c2 * e67) == 0  # the elimination of |x_n|^2
    derived = sp.Eq(lhs, 0)
    return Target(derived=derived, scene=fr.step68_scene(), defined_up_to="scale")


FRAC = "w*h*delta/(1 + w*h*(1 + delta^2))"
Q38 = "q = (lambda3/lambda1 - s)/(w^2*s)"
XN, XNP = "Matrix([xn, yn, zn])", "Matrix([xn', yn', zn'])"
LAM = "Matrix([[lambda1, 0, 0], [0, lambda2, 0], [0, 0, lambda3]])"
EQ68_PRIMED = ("(k^2*lambda1^2 - 1)*(xn'^2 + yn'^2 + zn'^2) - (2*Deltax'*xn' + 2*Deltay'*yn' + 2*Deltaz'*zn'"
               " - Deltax'^2 - Deltay'^2 - Deltaz'^2)*k^2*lambda1^2 = 0")


def _frames_mixed():
    """(65)-(66) against the model: x_n = V^T x, x'_n = V^T x' (11)-(12), x' = R x + Δ."""
    return lambda: Target(derived=fa.eq(d.xnp, d.V.T * d.Rs * d.V * d.xn + d.V.T * d.T), scene=fr.scene("III"),
                          prove_on_model=False,
                          no_repair="the printed frame matrices U^T R V and U^T Δ differ from V^T R V and V^T Δ in every "
                                    "entry; no single edit of one symbol repairs them")


CLAIMS = [
    # --- Theorem I -------------------------------------------------------------------------
    claim("theorem1.R", "Theorem I, R", r"R = \lambda_1^{-1}A - (\frac{\lambda_3}{\lambda_1} - s) U_3 V_3^T",
          f"{mat('R')} = {A_MAT}/lambda1 - (lambda3/lambda1 - s)*{col('U', 3)}*{row('V', 3)}", _world("I", "R", _t1),
          hypotheses=("λ1 = λ2 != λ3", "s = det(U) det(V)"), inherited_from="th2.k_positive",
          notes=STEP_AFTER_29.format("33"), seed_lines=(612, 618)),
    claim("theorem1.Delta", "Theorem I, Δ", r"\begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} = w^{-1}(\frac{\lambda_3}{\lambda_1} - s) U_3",
          f"{DELTA} = (lambda3/lambda1 - s)/w*{col('U', 3)}", _world("I", "delta", _t1), inherited_from="th2.k_positive",
          notes=STEP_AFTER_29.format("32"),
          seed_lines=(616, 616)),
    claim("theorem1.abc", "Theorem I, (a, b, c)", r"\begin{bmatrix} a \\ b \\ c \end{bmatrix} = w V_3",
          f"{ABC} = w*{col('V', 3)}", _world("I", "normal", _t1), notes="Also (19).", seed_lines=(616, 616)),
    claim("theorem1.count", "Theorem I, uniqueness", "the solution for the motion and geometrical parameters is unique aside from a common scale factor for the translation parameters",
          None, _count("I", 1, 2, "Δ = q R n, the repeated singular value on either side of the third, k > 0, half with det A < 0"), seed_lines=(612, 612)),
    claim("theorem1.condition", "Theorem I, condition", "a necessary and sufficient condition for the multiplicity of the singular values of A to be 2 is that the motion can be realized by rotating the object around the origin and then translating it along the normal direction of the object surface",
          None, _prop(_theorem1_condition), seed_lines=(628, 628), finding=SAME_FACE),
    claim("eq17_18", "(17)-(18)", r"d = x_n^{12} + y_n^{12} + z_n^{12}, d = k^{2}(\lambda_{1}^{2}x_{n}^{2} + \lambda_{2}^{2}y_{n}^{2} + \lambda_{3}^{2}z_{n}^{2})",
          "xn^12 + yn^12 + zn^12 = k^2*(lambda1^2*xn^2 + lambda2^2*yn^2 + lambda3^2*zn^2)",
          _on("I", lambda: [fa.norms()], no_repair=MISREAD), seed_lines=(632, 640), finding=PRIMES,
          readings=(Reading("primes restored",
                            "xn'^2 + yn'^2 + zn'^2 = k^2*(lambda1^2*xn^2 + lambda2^2*yn^2 + lambda3^2*zn^2)",
                            "x_n^{12} read as x_n'^2, as (16) and 'a sphere in the (x_n', y_n', z_n') space' "
                            "have it"),),
          transcription="Judged as printed, with the exponent 12 (the seed renders the prime of x_n'^2 as a 1).",
          composed="(17) and (18) equate the same d: the sphere value at t2 equals the ellipsoid value at t1 for every "
                   "point, the two sides of (16), on Theorem I's scene."),
    claim("sphere_ellipsoid", "(17)-(18) axes", r"Clearly, (17) defines a sphere in the (x_n', y_n', z_n') space, while (18) defines an ellipsoid in the (x_n, y_n, z_n) space. … Since \lambda_1 = \lambda_2, two of the three principal axes of the ellipsoid are equally long.",
          None, _prop(_equal_axes), seed_lines=(642, 642)),
    claim("circle_perpendicular", "Theorem I, circular section", r"But the only possibility for a plane to cut a circle out of an ellipsoid with two of the three principal … axes equally long is that the plane be perpendicular to the major axis (the longest one) of the ellipsoid",
          None, _prop(_circle_perpendicular), seed_lines=(642, 651), finding=LONGEST_AXIS),
    claim("lambda_nonzero", "Theorem I, λ1 != 0", r"Note that \lambda_1 (and \lambda_2) can never be zero since were this to be true, the ellipsoid defined by (18) would have degenerated into two parallel planes",
          None, _prop(_rank_at_least_two), seed_lines=(653, 653)),
    claim("eq20", "(20)", r"R + \begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} \begin{bmatrix} 0 & 0 & w \end{bmatrix} \cdot V^{T} = k U \Lambda V^{T}",
          f"{mat('R')} + {DELTA}*Matrix([[0, 0, w]])*{mat_t('V')} = k*{mat('U')}*{LAM}*{mat_t('V')}", _on("I", _eq20),
          seed_lines=(669, 672)),
    claim("eq21", "(21)", r"\mathbf{U}^{\mathrm{T}}\mathbf{R} \ \mathbf{V} + \mathbf{U}^{\mathrm{T}} \left[ \begin{array}{ccc} \Delta \mathbf{x} \\ \Delta \mathbf{y} \\ \Delta \mathbf{z} \end{array} \right] \left[ \begin{array}{ccc} \mathbf{0} & \mathbf{0} & \mathbf{w} \end{array} \right] \ \mathbf{V}^{\mathrm{T}}\mathbf{V} = \mathbf{k}\Lambda",
          f"{FRAME} + {mat_t('U')}*{DELTA}*Matrix([[0, 0, w]])*{mat_t('V')}*{mat('V')} = k*{LAM}", _on("I", _eq21),
          seed_lines=(674, 676)),
    claim("eq22", "(22)", r"R' + \begin{bmatrix} \Delta_{\mathbf{x}'} \\ \Delta_{\mathbf{y}'} \\ \Delta_{\mathbf{z}'} \end{bmatrix} \begin{bmatrix} 0 & 0 & w \end{bmatrix} = k \begin{bmatrix} \lambda_1 \\ \lambda_2 \\ \lambda_3 \end{bmatrix}",
          f"{FRAME} + {DELTAP}*Matrix([[0, 0, w]]) = k*{LAM}", _on("I", _t1f("Rp", "dp", "k")),
          transcription="The column (λ1, λ2, λ3) on the right is diag(λ1, λ2, λ3) = Λ, as in (21).",
          notes="R' = U^T R V (23), Δ' = U^T Δ (24), the definitions printed with it.", seed_lines=(680, 688)),
    claim("eq25", "(25)", r"R' = \begin{bmatrix} k\lambda_1 & 0 & -w \cdot \Delta x' \\ 0 & k\lambda_1 & -w \cdot \Delta y' \\ 0 & 0 & k\lambda_3 - w \cdot \Delta z' \end{bmatrix}",
          f"{FRAME} = Matrix([[k*lambda1, 0, -w*Deltax'], [0, k*lambda1, -w*Deltay'], [0, 0, k*lambda3 - w*Deltaz']])",
          _on("I", _t1f("Rp", "dp")), notes="R' = U^T R V (23), Δ' = U^T Δ (24).", seed_lines=(690, 693)),
    claim("eq26", "(26)", r"k\lambda_1 w \cdot \Delta y' = 0", "k*lambda1*w*Deltay' = 0",
          _on("I", _t1f("dp"), before_29=True, built_in=BUILT_I),
          try_latex_parser=True, seed_lines=(697, 699)),
    claim("nonzero", "(26) factors", r"\lambda_1 and k cannot be zero since were \lambda_1 or k to be zero, the 1st and 2nd columns of (25) would be zero, which contradicts the fact that R' is orthonormal. Obviously, w cannot vanish either, otherwise, a, b and c would vanish, which contradicts (3).",
          None, _prop(_nonzero_k_lambda_w), seed_lines=(701, 701)),
    claim("eq26.x", "(26) Δx'", r"Similarly, one can show that \Delta x' = 0", "Deltax' = 0",
          _on("I", _t1f("dp"), before_29=True, built_in=BUILT_I), seed_lines=(703, 703)),
    claim("eq27", "(27)", r"k\lambda_1 = +1 \text{ or } -1", "(k*lambda1)^2 = 1",
          _on("I", _t1f("k"), before_29=True, built_in=BUILT_I),
          transcription="'+1 or -1' transcribed as (k λ1)^2 = 1.", seed_lines=(703, 705)),
    claim("eq28", "(28)", r"k\lambda_3 - w\Delta z' = +1 \text{ or } -1", "(k*lambda3 - w*Deltaz')^2 = 1",
          _on("I", _eq28, before_29=True, built_in=BUILT_I),
          transcription="'+1 or -1' transcribed as a square equal to 1.", seed_lines=(707, 707)),
    claim("eq29", "(29)", r"z' = k(a_7x + a_8y + z)", "z' = k*(a7*x + a8*y + z)",
          lambda: Target(derived=sp.Eq(d.zp, (d.homography() * sp.Matrix([d.x, d.y, d.z]))[2]), scene=d.MOTION),
          try_latex_parser=True, seed_lines=(711, 714)),
    claim("k_positive", "(29) k > 0", "We show that k has to be positive: … For x = 0 and y = 0, z' = kz. Since the object must be in front of the camera, z and z' are both positive, which implies that k is positive.",
          None, _prop(_k_positive), seed_lines=(709, 716), finding=K_POSITIVE),
    claim("eq30.k", "(30) k", r"k = \frac{1}{\lambda_1}", "k = 1/lambda1", _on("I", _t1f("k"), built_in=BUILT_I),
          try_latex_parser=True, seed_lines=(718, 720), notes=AFTER_29.format("I")),
    claim("eq30", "(30)", r"R' = \begin{bmatrix} 1 & & & \\ & 1 & & \\ & & s \end{bmatrix}",
          f"{FRAME} = Matrix([[1, 0, 0], [0, 1, 0], [0, 0, s]])", _on("I", _t1f("Rp"), built_in=BUILT_I),
          transcription="The stray '&' in the first and second rows of the printed diagonal matrix are dropped.", seed_lines=(722, 727),
          notes=AFTER_29.format("I")),
    claim("eq30.frame", "(30) R'", r"Since R' = URV^T",
          f"{FRAME} = {mat('U')}*{mat('R')}*{mat_t('V')}",
          _on("I", _t1f("Rp"), prove=False, no_repair=(
              "the repair, R' = U^T R V as (23) defines it, moves both transposes (two edits; checked in the tests); the "
              "determinant argument that follows holds either way")),
          seed_lines=(729, 729), finding=FRAME_TRANSPOSED,
          transcription="R' is (23)'s U^T R V, the left side written out."),
    claim("eq30.s", "(30) s", r"s = det(U)det(V)", f"s = {det('U')}*{det('V')}", _on("I", _svd("s")), seed_lines=(729, 729)),
    claim("eq31", "(31)", r"\Delta z^{\dagger} = w^{-1}(\frac{\lambda_3}{\lambda_1} - s)", "Deltaz' = (lambda3/lambda1 - s)/w",
          _on("I", _t1f("dp")), transcription="The seed's z^{\\dagger} is read as z' (Δz' of (24)).", seed_lines=(729, 731)),
    claim("eq32", "(32)", r"\begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} = U \begin{bmatrix} \Delta x' \\ \Delta y' \\ \Delta z' \end{bmatrix} = U \cdot \begin{bmatrix} 0 \\ 0 \\ w^{-1}(\frac{\lambda_3}{\lambda_1} - s) \end{bmatrix}",
          f"{DELTA} = {mat('U')}*Matrix([0, 0, (lambda3/lambda1 - s)/w])", _on("I", _t1f("Delta", "dp")), seed_lines=(733, 736),
          composed="The chain's first and last members; the middle one is (24) inverted (U orthogonal)."),
    claim("eq33", "(33)", r"R = \lambda_1^{-1}A - \begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} \begin{bmatrix} a & b & c \end{bmatrix}",
          f"{mat('R')} = {A_MAT}/lambda1 - {DELTA}*{ABC_ROW}", _on("I", _t1f("R", "k")), seed_lines=(738, 743),
          notes="The chain's last member is th2.theorem1.R."),
    claim("eq34", "(34)", r"A A^T U_3 = \lambda_3^2 U_3", f"{A_MAT}*{A_MAT_T}*{col('U', 3)} = lambda3^2*{col('U', 3)}",
          _on("I", _svd("AAt")), seed_lines=(747, 749)),
    claim("eq35", "(35)", r"A A^{T} = Q^{T} \begin{bmatrix} \lambda_{1}^{2} \\ \lambda_{2}^{2} \\ \lambda_{3}^{2} \end{bmatrix} Q",
          f"{A_MAT}*{A_MAT_T} = {mat_t('U')}*Matrix([[lambda1^2, 0, 0], [0, lambda2^2, 0], [0, 0, lambda3^2]])*{mat('U')}",
          _eigen("I", _svd("AAt")), transcription="The column of λ_i^2 is the diagonal matrix diag(λ1², λ2², λ3²) (as the next display shows). "
                                               "'Q any orthonormal eigenvector matrix' does not say whether the eigenvectors "
                                               "are Q's rows or its columns: transcribed with (8)'s columns, Q = U; the "
                                               "verdict names the reading under which (35) holds (rows, Q = U^T).", seed_lines=(751, 754)),
    claim("eq36", "(36)", r"P \stackrel{\triangle}{=} AA^{T} - \lambda_{3}^{2}I = Q^{T} \begin{bmatrix} \lambda_{1}^{2} - \lambda_{3}^{2} & & \\ & \lambda_{1}^{2} - \lambda_{3}^{2} & & \\ & & 0 \end{bmatrix} Q",
          f"{A_MAT}*{A_MAT_T} - lambda3^2*Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]]) = {mat_t('U')}*Matrix([[lambda1^2 - lambda3^2, 0, 0], [0, lambda1^2 - lambda3^2, 0], [0, 0, 0]])*{mat('U')}",
          _eigen("I", _eq36), transcription="The stray '&' in the second row of the printed diagonal matrix is dropped; Q = U as in th2.eq35 "
                                        "(the verdict names the rows reading, Q = U^T).",
          seed_lines=(764, 767)),
    claim("p_rank", "(36) rank P", r"P has rank 2 since \lambda_1^2 - \lambda_3^2 on the diagonal of the diagonal matrix in … is nonzero.",
          None, _prop(_p_rank_two), seed_lines=(769, 771)),
    claim("eq36.s", "(36)-(37) s", r"s = \det(U)\det(V) = (\lambda_1\lambda_2\lambda_3)^{-1}\det(A) = \text{sgn}(\det(A))",
          f"Matrix([s, s]) = Matrix([{DET_A}/(lambda1*lambda2*lambda3), {DET_A}/abs({DET_A})])", _on("I", _svd("det", "s")),
          hypotheses=("λ3 != 0",), transcription="The chain of equalities after the first, as two components; det(U)det(V) = s is th2.eq30.s.",
          seed_lines=(777, 777)),
    claim("eq37", "(37)", r"R = \lambda_{1}^{-1}A + s U_{3}V_{3}^{T}, = \lambda_{1}^{-1}A + det(U) \cdot U_{3} \cdot det(V) \cdot V_{3}^{T}",
          f"{mat('R')} = {A_MAT}/lambda1 + {det('U')}*{col('U', 3)}*{det('V')}*{row('V', 3)}",
          lambda: Target(derived=fa.eq(d.Rs, d.theorem1_solution(l3=0)["R"]), scene=fr.scene("I0")),
          hypotheses=("λ1 = λ2, λ3 = 0",), seed_lines=(795, 800),
          composed="The chain's last member; the first, R = λ1^{-1}A + s U3 V3^T, is (33) at λ3 = 0 (th2.theorem1.R).",
          notes="Checked on motions with the t2 plane through the origin (A singular), drawn in their SVD frame."),
    claim("eq37.unique", "(37) uniqueness", r"If U_3 changes its sign, \det(U) will also. … when V_1 and V_2 are interchanged, U_1 and U_2 will also. Therefore, when det(V) changes sign, det(U) will also. Thus for the case when \lambda_3 = 0, the product … as well as R in (33) are unique.",
          None, _prop(_eq37_unique), hypotheses=("λ1 = λ2, λ3 = 0",), seed_lines=(802, 814)),
    claim("eq37.AV", "(37) A V_i", r"It is obvious from (8) that, (\lambda_1^{-1}A) \quad V_1 = U_1, (\lambda_1^{-1}A) \quad V_2 = U_2",
          f"Matrix([{A_MAT}*{col('V', 1)}/lambda1, {A_MAT}*{col('V', 2)}/lambda1]) = Matrix([{col('U', 1)}, {col('U', 2)}])",
          _on("I", _svd("AV")), transcription="The two displays stacked as one column of six entries.", seed_lines=(804, 808)),
    claim("eq38", "(38)", r"\begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} = q R \begin{bmatrix} a \\ b \\ c \end{bmatrix}, \text{if we take } q \text{ as } w^{-2}s^{-1}(\frac{\lambda_3}{\lambda_1}-s)",
          f"{DELTA} = q*{mat('R')}*{ABC}; q = (lambda3/lambda1 - s)/(w^2*s)", _on("I", _eq38), seed_lines=(822, 847),
          composed="(38) with the q the text determines after (40)."),
    claim("eq39", "(39)", r"w^{-1}(\frac{\lambda_3}{\lambda_1} - s) U_3 = q[\lambda_1^{-1}A - (\frac{\lambda_3}{\lambda_1} - s) U_3 V_3^T] w V_3, = q w \lambda_1^{-1}A V_3 - q w (\frac{\lambda_3}{\lambda_1} - s) U_3 V_3^T V_3",
          f"(lambda3/lambda1 - s)/w*{col('U', 3)} = q*w*{A_MAT}*{col('V', 3)}/lambda1 - q*w*(lambda3/lambda1 - s)*{col('U', 3)}*{row('V', 3)}*{col('V', 3)}; {Q38}",
          _on("I", _eq39), seed_lines=(827, 832),
          composed="The first and last members of the chain (the middle one equals the last by distribution); q is the value "
                   "the text determines after (40), (38)'s q = w^{-2}s^{-1}(λ3/λ1 - s)."),
    claim("eq40", "(40)", r"A V_{3} = \lambda_{1} U_{1} V_{1}^{T} V_{3} + \lambda_{2} U_{2} V_{2}^{T} V_{3} + \lambda_{3} U_{3} V_{3}^{T} V_{3}, = 0 + 0 + \lambda_{3} U_{3}",
          f"{A_MAT}*{col('V', 3)} = lambda3*{col('U', 3)}", _on("I", _svd("AV")), seed_lines=(836, 841),
          composed="The chain's first and last members, A V_3 = λ3 U_3 (also line 787)."),
    claim("eq40.substituted", "(39) with (40)", r"w^{-1}(\frac{\lambda_3}{\lambda_1} - s) U_3 = q w (\frac{\lambda_3}{\lambda_1} - \frac{\lambda_3}{\lambda_1} + s) U_3 = q w s U_3",
          f"(lambda3/lambda1 - s)/w*{col('U', 3)} = q*w*s*{col('U', 3)}; {Q38}", _on("I", _eq39),
          transcription="The chain's first and last members, with (38)'s q.", seed_lines=(843, 847)),
    # --- Theorem II ------------------------------------------------------------------------
    claim("theorem2.R", "Theorem II, R", r"R = U \begin{bmatrix} \alpha & 0 & \beta \\ 0 & 1 & 0 \\ -s\beta & 0 & s\alpha \end{bmatrix} V^{T}",
          f"{mat('R')} = {mat('U')}*Matrix([[al, 0, be], [0, 1, 0], [-s*be, 0, s*al]])*{mat_t('V')}; {AL}; {BE}; {DD}",
          _statement("II", _t2f("R", "k"), no_repair=K_NEGATIVE), inherited_from="th2.k_positive",
          hypotheses=("λ1 > λ2 > λ3",), transcription=PM,
          notes="Also (57), the proof's, after (29) has asserted k > 0 (it has no claim of its own).",
          seed_lines=(853, 868)),
    claim("theorem2.Delta", "Theorem II, Δ", r"\begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} = w^{-1} [-\beta U_1 + (\frac{\lambda_3}{\lambda_2} - s_\alpha) U_3]",
          f"{DELTA} = (-be*{col('U', 1)} + (lambda3/lambda2 - s*al)*{col('U', 3)})/w; {AL}; {BE}; {DD}",
          _statement("II", _t2f("Delta", "k"), no_repair=K_NEGATIVE), inherited_from="th2.k_positive",
          transcription="'s_α' is read as s·α (as in (55), (56)). " + PM, notes=STEP_AFTER_29.format("56"),
          seed_lines=(857, 868)),
    claim("theorem2.abc", "Theorem II, (a, b, c)", r"\begin{bmatrix} a \\ b \\ c \end{bmatrix} = w \left[ \delta V_1 + V_3 \right]",
          f"{ABC} = w*(dd*{col('V', 1)} + {col('V', 3)}); {DD}", _statement("II", _t2f("abc", "k")), transcription=PM,
          notes="Also (41).",
          seed_lines=(859, 862)),
    claim("theorem2.delta", "Theorem II, δ", r"\delta = \pm \left(\frac{\lambda_1^2 - \lambda_2^2}{\lambda_2^2 - \lambda_3^2}\right)^{\frac{1}{2}}",
          "delta^2 = (lambda1^2 - lambda2^2)/(lambda2^2 - lambda3^2)",
          lambda: Target(derived=sp.Eq(d.delta**2, d.circular_section_delta()), scene=fr.scene("II")),
          transcription="± transcribed as the square.", seed_lines=(862, 862)),
    claim("theorem2.alpha", "Theorem II, α", r"\alpha = \frac{\lambda_1 + s\lambda_3 \delta^2}{\lambda_2 (1 + \delta^2)}",
          "alpha = (lambda1 + s*lambda3*delta^2)/(lambda2*(1 + delta^2))",
          lambda: Target(derived=sp.Eq(d.alpha, d.theorem2_frame()[0][0, 0]), scene=fr.scene("II")), try_latex_parser=True,
          seed_lines=(864, 864)),
    claim("theorem2.beta", "Theorem II, β", r"\beta = \pm \sqrt{1 - \alpha^2}", "beta^2 = 1 - alpha^2", _on("II", _t2f("alpha", "beta")),
          transcription="± transcribed as the square.", seed_lines=(866, 866)),
    claim("theorem2.sign", "Theorem II, sgn β", r"sgn(\beta) = -sgn(\delta)", None, _prop(_beta_sign), seed_lines=(870, 870)),
    claim("theorem2.count", "Theorem II, two solutions", "there are exactly two solutions for the motion and geometrical parameters aside from a scale factor for the translation and geometrical parameters",
          None, _count("II", 2, 8, "distinct singular values, k > 0, half with det A < 0"), seed_lines=(853, 853)),
    claim("theorem2.condition", "Theorem II, condition", "a necessary and sufficient condition for distinct singular values is that the motion can be decomposed into rotation around an axis through the origin followed by translation along a direction different from the normal direction of the object surface at time t_2",
          None, _prop(_theorem2_condition), seed_lines=(872, 872)),
    claim("two_sections", "Theorem II, two planes", r"It is easy to verify using basic analytical geometry that a plane can be oriented in only two possible directions (see Fig. 5) in order to cut a circle out of an ellipsoid whose three principal axes are of different lengths.",
          None, _prop(_two_circular_sections), seed_lines=(876, 876)),
    claim("longest_axis", "Theorem II, axes", r"Since \lambda_1 > \lambda_2 > \lambda_3, the longest principal axis is aligned with z_n axis",
          None, _prop(_longest_axis), seed_lines=(876, 876)),
    claim("eq42", "(42)", r"k A = k U \Lambda V^{T} = R + w \begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} \begin{bmatrix} \delta & 0 & 1 \end{bmatrix} V^{T}",
          f"k*{A_MAT} = {mat('R')} + w*{DELTA}*Matrix([[delta, 0, 1]])*{mat_t('V')}", _on("II", _eq42, prove=False),
          transcription="First and last members (the middle one is the SVD (8)); δ is the scene's true δ (the solution the motion belongs to).",
          seed_lines=(894, 897)),
    claim("eq43", "(43)", r"R' = k \Lambda - \begin{bmatrix} \Delta x' \\ \Delta y' \\ \Delta z' \end{bmatrix} \begin{bmatrix} \delta & 0 & 1 \end{bmatrix}",
          f"{FRAME} = k*{LAM} - {DELTAP}*Matrix([[delta, 0, 1]])", _on("II", _t2f("Rp", "dp", "k")),
          notes="R' = U^T R V (44) and Δ' = w U^T Δ (45), the definitions printed with it.", seed_lines=(905, 912)),
    claim("eq46", "(46)", r"R' = \begin{bmatrix} k\lambda_1 - \delta \cdot \Delta x' & 0 & -\Delta x' \\ -\delta \cdot \Delta y' & k\lambda_2 & -\Delta y' \\ -\delta \cdot \Delta z' & 0 & k\lambda_3 - \Delta z' \end{bmatrix}",
          f"{FRAME} = Matrix([[k*lambda1 - delta*Deltax', 0, -Deltax'], [-delta*Deltay', k*lambda2, -Deltay'], [-delta*Deltaz', 0, k*lambda3 - Deltaz']])",
          _on("II", _t2f("Rp", "dp", "k")), notes="R' = U^T R V (44), Δ' = w U^T Δ (45).", seed_lines=(914, 917)),
    claim("eq47", "(47)", r"k\lambda_2 \cdot \Delta y' = 0", "k*lambda2*Deltay' = 0",
          _on("II", _t2f("dp"), built_in=BUILT_II), seed_lines=(921, 925)),
    claim("eq48.k", "(48) k", r"k = 1/\lambda_2", "k = 1/lambda2", _on("II", _t2f("k"), built_in=BUILT_II),
          seed_lines=(932, 932), notes=AFTER_29.format("II")),
    claim("eq49", "(49)", r"R' = \begin{bmatrix} \alpha & 0 & \beta \\ 0 & 1 & 0 \\ -s\beta & 0 & s\alpha \end{bmatrix}",
          f"{FRAME} = Matrix([[alpha, 0, beta], [0, 1, 0], [-s*beta, 0, s*alpha]])", _on("II", _t2f("Rp"), built_in=BUILT_II),
          seed_lines=(932, 935), notes=AFTER_29.format("II")),
    claim("eq50", "(50)", r"\alpha = \frac{\lambda_1}{\lambda_2} - \delta \cdot \Delta x' = s(k\lambda_3 - \Delta z')",
          "Matrix([alpha, alpha]) = Matrix([lambda1/lambda2 - delta*Deltax', s*(k*lambda3 - Deltaz')])", _on("II", _t2f("alpha", "beta")),
          transcription="The chain of equalities as two components.", seed_lines=(939, 940)),
    claim("eq51", "(51)", r"\beta = -\Delta x' = s \delta \cdot \Delta z' = \pm \sqrt{1 - \alpha^2}",
          "Matrix([beta, beta, beta^2]) = Matrix([-Deltax', s*delta*Deltaz', 1 - alpha^2])", _on("II", _t2f("alpha", "beta")),
          transcription="The chain of equalities as three components; ± as the square.", seed_lines=(942, 943)),
    claim("eq52", "(52)", r"s = \det(U)\det(V)", f"s = {det('U')}*{det('V')}", _on("II", _svd("s")), seed_lines=(945, 945)),
    claim("eq52.unique", "(52) s unique", r"Therefore, when U_1 changes its sign, V_i will also, where i = 1, 2, 3. Hence the sign of det(U)det(V) remains fixed. Thus, s is unique.",
          None, _prop(_s_unique), seed_lines=(957, 957), finding=U_INDEX,
          transcription="Judged as printed, with U_1; the reading U_i (the seed's 1 for i, as 'V_i ... i = 1, 2, 3' "
                        "asks) is judged in the details."),
    claim("eq53", "(53)", r"\alpha - \frac{\lambda_1}{\lambda_2} = \beta \cdot \delta", "alpha - lambda1/lambda2 = beta*delta",
          _on("II", _t2f("alpha", "beta")), try_latex_parser=True, seed_lines=(959, 961)),
    claim("eq54", "(54)", r"\delta(\alpha + s \frac{\lambda_3}{\lambda_2}) = \beta", "delta*(alpha + s*lambda3/lambda2) = beta",
          _on("II", lambda: [fa.eq54_correct()] + fa.theorem2("alpha", "beta")), try_latex_parser=True, seed_lines=(963, 963),
          finding=EQ54_SIGN,
          notes="With the printed (54), (53) and (54) would give α = (λ1 + sλ3δ²)/(λ2(1 - δ²)), not the printed α; the second form of (50) with the second form of (51) gives δ(sλ3/λ2 - α) = β, which does give it."),
    claim("eq55", "(55)", r"\begin{bmatrix} \Delta x' \\ \Delta y' \\ \Delta z' \end{bmatrix} = \begin{bmatrix} -\beta \\ 0 \\ \frac{\lambda_3}{\lambda_2} - s\alpha \end{bmatrix}",
          f"{DELTAP} = Matrix([-beta, 0, lambda3/lambda2 - s*alpha])", _on("II", _t2f("dp", "alpha", "beta")), seed_lines=(973, 976)),
    claim("eq56", "(56)", r"\begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} = w^{-1} U \begin{bmatrix} \Delta x^{i} \\ \Delta y^{i} \\ \Delta z^{i} \end{bmatrix}",
          f"{DELTA} = {mat('U')}*{DELTAP}/w", _on("II", _t2f("Delta", "dp")), seed_lines=(978, 982),
          transcription="The seed prints the primes as 'i' (Δx^{i} for Δx'); the chain's first member, (45) inverted. Its last "
                        "member is th2.theorem2.Delta."),
    claim("eq59", "(59)", r"-\beta = w h (\alpha \cdot \delta + \beta)", "-beta = w*h*(alpha*delta + beta)", _readoff(),
          seed_lines=(1008, 1013), finding=EQ59_W,
          notes="Judged on (58) Δ = h R (a, b, c) with (41), (56), (57) in the SVD frame (its first row)."),
    claim("eq60", "(60)", r"\frac{\lambda_3}{\lambda_2} - s\alpha = w h (-s\beta \cdot \delta + s\alpha)",
          "lambda3/lambda2 - s*alpha = w*h*(-s*beta*delta + s*alpha)", _readoff(), seed_lines=(1008, 1018), finding=EQ59_W,
          notes="Judged on (58) with (41), (56), (57) in the SVD frame (its third row)."),
    claim("eq61", "(61)", r"\Delta x' = \frac{\text{wh}\delta}{1 + \text{wh}(1 + \delta^2)} \frac{\lambda_1}{\lambda_2}",
          f"Deltax' = {FRAC}*lambda1/lambda2", _necessity(_necessity_solved), seed_lines=(1020, 1023),
          inherited_from="th2.eq59",
          notes="Checked on the proof's hypothetical (58): Δx', Δz' solved from its two rows with (50), (51) substituted. "
                "It follows from (59), (60) as printed: wh for w²h is theirs."),
    claim("eq62", "(62)", r"\Delta z' = \frac{\text{wh}}{1 + \text{wh}(1 + \delta^2)} \frac{\lambda_3}{\lambda_2}",
          "Deltaz' = w*h/(1 + w*h*(1 + delta^2))*lambda3/lambda2", _necessity(_necessity_solved), seed_lines=(1025, 1028),
          inherited_from="th2.eq59", notes="It follows from (59), (60) as printed: wh for w²h is theirs."),
    claim("eq63.substituted", "(63) substituted", r"\frac{\text{wh}\delta}{1 + \text{wh}(1 + \delta^2)} \frac{\lambda_3}{\lambda_2} = \frac{\text{wh}\delta}{1 + \text{wh}(1 + \delta^2)} \frac{-s\lambda_3}{\lambda_2}",
          f"{FRAC}*lambda3/lambda2 = {FRAC}*(-s*lambda3)/lambda2",
          lambda: Target(derived=_eq63_residual(), scene=fr.necessity_scene(), defined_up_to="scale", no_repair=(
              "two slips, so no single edit repairs it: this claim's λ3 for λ1 on the left, and (59)'s wh for w²h in "
              "both fractions (th2.eq59-w), which it takes from (61), (62); a condition holds up to a constant factor "
              "here, and the two fractions differ by a varying one. With λ1 on the left it follows from (61), (62) as "
              "printed, and with w²h as well it holds (tests/claims/test_th2.py)")),
          seed_lines=(1034, 1036), finding=EQ63_LAMBDA,
          notes="Compared, as a condition, with -Δx' - s δ Δz' after substituting (61), (62) in the world form of "
                "(58), as (59)-(62) are judged; the text's conclusion λ1 = -sλ3 needs λ1 on the left."),
    # --- Theorem III -----------------------------------------------------------------------
    claim("theorem3.R", "Theorem III, R", r"R = \lambda_1^{-1}A", f"{mat('R')} = {A_MAT}/lambda1", _on("III", lambda: [fa.theorem3_R()], no_repair=(
              "with k > 0, R = λ1^{-1}A fails only where det A < 0 (s = -1): there R = λ1^{-1}A (I - 2 n n^T/|n|^2) "
              "and the camera sees the patch from behind at t2; a statement that misses a family of motions, not a "
              "misprint")),
          hypotheses=("λ1 = λ2 = λ3",), seed_lines=(1042, 1042), inherited_from="th2.theorem3.condition",
          notes="Judged on motions with k > 0. There it fails only where det A < 0 (s = -1): Δ = -2 R n/|n|^2 != 0 and "
                "R = λ1^{-1}A (I - 2 n n^T/|n|^2), and the camera sees the patch from behind at t2 (the plane is "
                "(Rn)·x' = 1 + n·R^TΔ = -1); for det A > 0 R = λ1^{-1}A holds at every point. Where k < 0 it fails "
                "too, as Theorems I and II do (th2.k_positive: Δ = 0 with k = -3/5 gives λ1^{-1}A = -R)."),
    claim("theorem3.anywhere", "Theorem III, any plane", "The object surface can be anywhere.", None, _prop(_surface_anywhere),
          seed_lines=(1042, 1042)),
    claim("eq69", "(69)", r"A = k^{-1} R", f"{A_MAT} = {mat('R')}/k", _on("III0", _pure_rotation), hypotheses=("Δx = Δy = Δz = 0",),
          try_latex_parser=True, notes="The sufficiency part of Theorem III: checked on pure rotations about the origin.",
          seed_lines=(1105, 1107)),
    claim("eq70", "(70)", r"A = U_A \Lambda_A V_A^T, = U_{A} \begin{bmatrix} k^{-1} & & & \\ & k^{-1} & & \\ & & k^{-1} \end{bmatrix} V_{A}^{T}",
          f"{A_MAT} = {mat('R')}*Matrix([[1/k, 0, 0], [0, 1/k, 0], [0, 0, 1/k]])*Matrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]])",
          _on("III0", _pure_rotation), hypotheses=("Δx = Δy = Δz = 0",), seed_lines=(1109, 1114),
          transcription="U_A = R, V_A = I, Λ_A = k^{-1} I as the text sets them; the stray '&' of the printed diagonal matrix dropped.",
          notes="An SVD since k > 0 (th2.k_positive discusses when k > 0 holds)."),
    claim("theorem3.condition", "Theorem III, condition", r"The necessary and sufficient condition for the multiplicity for the singular values of A to be three … is that the motion consist of rotation around an axis through the origin only, i.e. \Delta x = \Delta y = \Delta z = 0",
          None, _prop(_theorem3_condition), seed_lines=(1042, 1042), finding=SAME_FACE),
    claim("eq64", "(64)", r"x_n^{i^2} + y_n^{i^2} + z_n^{i^2} = k^2 \lambda_1^2 (x_n^2 + y_n^2 + z_n^2)",
          "xn'^2 + yn'^2 + zn'^2 = k^2*lambda1^2*(xn^2 + yn^2 + zn^2)", _on("III", _eq64),
          transcription="Primes printed as 'i' in the seed (x_n^{i^2} for x_n'^2).", seed_lines=(1046, 1049)),
    claim("eq65_66", "(65)-(66)", r'''\begin{bmatrix} x_n^{"} \\ y_n^{"} \\ z_n^{"} \end{bmatrix} = R^{t} \begin{bmatrix} x_n \\ y_n \\ z_n \end{bmatrix}, \begin{bmatrix} x_n' \\ y_n' \\ z_n' \end{bmatrix} = \begin{bmatrix} x_n'' \\ y_n'' \\ z_n'' \end{bmatrix} + \begin{bmatrix} \Delta x' \\ \Delta y' \\ \Delta z' \end{bmatrix}''',
          f"{XNP} = {FRAME}*{XN} + {DELTAP}", _frames_mixed(), seed_lines=(1051, 1063), finding=FRAMES_MIXED,
          transcription="R^t in (65) is R' = U^T R V (23) and Δ' = U^T Δ (24), 'as defined by (23) and (24)'; x''_n eliminated: "
                        "together (65) and (66) say x'_n = R' x_n + Δ'. Read as R^T the frames would be wrong too: the "
                        "claim is a discrepancy either way.",
          notes="x_n = V^T x and x'_n = V^T x' (11), (12) give x'_n = V^T R V x_n + V^T Δ: the printed frames mix U and V, so "
                "(65)-(66) fail whenever U != V, even for Δ = 0. The proof uses only |x''_n| = |x_n| and (67), where the "
                "mix survives when Δ != 0 (th2.eq67)."),
    claim("eq67", "(67)", r"x_{n}^{2} + y_{n}^{2} + z_{n}^{2} = (x_{n}^{i} - \Delta x^{i})^{2} + (y_{n}^{i} - \Delta y^{i})^{2} + (z_{n}^{i} - \Delta z^{i})^{2}",
          "xn^2 + yn^2 + zn^2 = (xn' - Deltax')^2 + (yn' - Deltay')^2 + (zn' - Deltaz')^2", _on("III", _eq67, no_repair=(
              "(67) needs Δ' = V^T Δ, the frame of x'_n (12), where (24) gives U^T Δ; they differ whenever Δ != 0, which "
              "on Theorem III's scene means det A < 0")), seed_lines=(1069, 1072),
          inherited_from="th2.eq65_66",
          transcription="Primes printed as 'i' in the seed; Δ' = U^T Δ as (66) says ('as defined by (23) and (24)').",
          notes="x'_n = V^T x' by (12), so (67) needs Δ' = V^T Δ; with (24)'s U^T Δ it fails whenever Δ != 0, which on "
                "Theorem III's scene means det A < 0 (th2.theorem3.condition)."),
    claim("eq68", "(68)", r"(k^{2}\lambda_{1}^{2}-1)x_{n}^{2} + (k^{2}\lambda_{1}^{2}-1)y_{n}^{2} + (k^{2}\lambda_{1}^{2}-1)z_{n}^{2} - [2\Delta x' \cdot x_{n}' + 2\Delta y' \cdot y_{n}'], + 2\Delta z' \cdot z_{n}' - \Delta x^{2} - \Delta y'^{2} - \Delta z'^{2}] k^{2}\lambda_{1}^{2} = 0",
          "(k^2*lambda1^2 - 1)*(xn^2 + yn^2 + zn^2) - (2*Deltax'*xn' + 2*Deltay'*yn' + 2*Deltaz'*zn' - Deltax'^2 - Deltay'^2 - Deltaz'^2)*k^2*lambda1^2 = 0",
          _step68, seed_lines=(1074, 1080), finding=PRIMES,
          readings=(Reading("primes restored", EQ68_PRIMED,
                            "the first group primed, (k²λ1² - 1)|x'_n|², as (64) and (67) give it and the text's 'true for all x'_n' needs"),),
          transcription="Judged as printed, unprimed first group (the seed's primes are garbled throughout this proof; the "
                        "reading 'primes restored' is judged too). The ']' at the printed line break is layout; 'Δx^2' "
                        "is read as Δx'^2 (the same lost prime, in a claim the unprimed group already makes a "
                        "discrepancy).",
          notes="Checked as the step from (64) and (67): on points where both hold with k λ1 != 1. The proof does not "
                "know k λ1 yet (it derives k λ1 = 1 from (68)); on the motions of Theorem III k λ1 = 1 always, where "
                "both groups vanish and (68) holds in either reading, which would also let 'drop the bracket' pass "
                "as a repair."),
    claim("eq68.coefficients", "(68) coefficients", r"Since (68) is true for all x_n^i, y_n^i and z_n^i, by equating the coefficients of all powers of x_n^{\dagger}, y_n^{\dagger} and z_n^{\dagger} to zero, we have, \Delta x^{\dagger} = \Delta y^{\dagger} = \Delta z^{\dagger} = 0",
          None, _prop(_coefficients_step), seed_lines=(1082, 1086), finding=SAME_FACE),
    claim("conclusions.unique", "IV, uniqueness", "The motion parameters are unique aside from a scale factor for the translation parameters if the singular values of the 3 x 3 matrix consisting of the 8 pure parameters are not all distinct",
          None, _prop(_conclusion_unique), seed_lines=(1120, 1120), section="IV Conclusions", finding=SAME_FACE),
]
