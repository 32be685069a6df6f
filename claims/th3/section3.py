"""Part III, Sections II-III: the projection (0), four correspondences (3)-(9), Lemma I, (15)-(20), Lemma II,
(21)-(31), the four-point result and III.2's geometric proof.

Derivations: :mod:`eqaudit.derivations.th3.systems` (the linear systems, R0),
:mod:`eqaudit.derivations.th3.scenes` (motions and the small scenes of (18), (20), (31)),
:mod:`eqaudit.derivations.th3.forms` (each claim's correct statement in its own symbols),
:mod:`eqaudit.derivations.th3.numeric`.
"""
from __future__ import annotations

import sympy as sp

from eqaudit import Evidence, PropertyTarget, Reading, Target, algebra
from eqaudit.compare import is_zero
from eqaudit.models.rigid import quaternion_rotation
from eqaudit.models import planar as model
from eqaudit.derivations.th2 import theorems as p2
from eqaudit.derivations.th3 import systems as d
from eqaudit.derivations.th3 import numeric as nu
from eqaudit.derivations.th3 import scenes as sc

from eqaudit.derivations.th3 import forms

from ..th2.common import A_MAT, claimer, mat, mat_t
from . import findings as F

claim = claimer("th3", "III.1 Algebraic proof for the uniqueness of the eight pure parameters")
SEC2 = "II The eight pure parameters and the A matrix"
SEC32 = "III.2 Geometrical proof for the uniqueness of the point correspondences"
VARYING = ("the two sides differ by the factor (R0^T A R0)_33, which varies from motion to motion; no single edit of the "
           "printed matrices can supply it")


def _four(derived, no_repair=""):
    return lambda: Target(derived=derived(), scene=sc.four_scene(), no_repair=no_repair)


CASE = "the seed confuses the case of x and X (a transcription slip): the reading restores it"
LOST = "the printed left side lost the primes of the moved point (a transcription loss): the reading restores them"


def _camera(derived, prove=True, no_repair=""):
    return lambda: Target(derived=derived(), scene=sc.camera_scene(), prove_on_model=prove, no_repair=no_repair)


DEGREE = ("each printed cofactor has degree 3 in the image coordinates and the true one (the determinant of the "
          "printed 5 x 5 minor) degree 5, with terms the printed bracket lacks; no single or double edit bridges that")


def _lemma(derived, no_repair=""):
    return lambda: Target(derived=derived(), scene=d.lemma_scene(), no_repair=no_repair)


def _system():
    M, rhs, unknowns = d.four_point_system()
    return sp.Eq(M * sp.Matrix(unknowns), rhs)


def _moved_point():
    """(15) = Part II (10) on the camera scene's point: x' = k A x."""
    x, xp = sp.Matrix([p2.x, p2.y, p2.z]), sp.Matrix([p2.xp, p2.yp, p2.zp])
    return sp.Eq(xp, p2.k * d.A0 * x)


def _xn(primed: bool) -> sp.Matrix:
    return sp.Matrix(list(p2.xnp) if primed else list(p2.xn))


def _r0() -> sp.Matrix:
    return sc.r0


def _rotated_pure():
    """(27): the new configuration's pure parameters, x'_n = k_n A_n x_n (A_n = H_n/(H_n)_33, k_n = (H_n)_33)."""
    return sp.Eq(_xn(True), sc.kn * sp.Matrix(3, 3, [*sc.An, 1]) * _xn(False))


def _rotated_step():
    """(28) with x = R_0 x_n, x' = R_0 x'_n substituted."""
    return sp.Eq(_r0() * _xn(True), p2.k * d.A0 * _r0() * _xn(False))


def _rotated_model():
    """(29): (28) multiplied by R_0^T (R_0 orthonormal)."""
    return sp.Eq(_xn(True), p2.k * _r0().T * d.A0 * _r0() * _xn(False))


def _lemma1_conclusion() -> Evidence:
    """Lemma I's conclusion: det D is zero iff a d_i, det A_0, or one of the collinearity factors is."""
    rhs = forms.lemma1_det().rhs
    factors = {f for f, _ in sp.factor_list(rhs)[1]}
    X, Y = d.Xs, d.Ys
    expected = {*d.d_, d.detA0, d.detH}
    pairs = [X[1] * Y[2] - X[2] * Y[1], X[2] * Y[3] - X[3] * Y[2], X[3] * Y[1] - X[1] * Y[3]]
    found_pairs = [f for f in factors - expected if any(sp.expand(f - p) == 0 or sp.expand(f + p) == 0 for p in pairs)]
    detH_ok = sp.expand(d.H_matrix().det() - sp.expand(-(pairs[0] + pairs[1] + pairs[2]))) == 0 or \
        sp.expand(d.H_matrix().det() - sp.expand(pairs[0] + pairs[1] + pairs[2])) == 0
    ok = expected <= factors and len(found_pairs) == 3 and len(factors) == 8 and detH_ok
    return Evidence(ok, ok, r"\det D = 0 \iff d_i = 0 \lor \det A_0 = 0 \lor \det H = 0 \lor X_iY_j - X_jY_i = 0",
                    f"Proved symbolically: det D (from the reconstructed D) factors into d_1, d_2, d_3, det A_0, det H and "
                    f"the three X_iY_j - X_jY_i ({len(factors)} factors); det H = ±(sum of the three), zero iff points 1, 2, 3 "
                    f"are collinear, and X_iY_j - X_jY_i = 0 iff point 0 (the origin) and points i, j are. With d_i > 0 "
                    f"(th3.d_positive), D is singular iff A_0 is or three of the four points are collinear.")


def _reduced(lost=""):
    """(12) from the model: each equation (5) of point i multiplied by its denominator d_i, with (9) for a_3, a_6."""
    u = sp.Matrix([d.a_[0], d.a_[1], d.a_[3], d.a_[4], -d.a_[6], -d.a_[7]])
    b = sp.Matrix([d.e_[i] - d.d_[i] * d.a_[2] for i in range(3)] + [d.f_[i] - d.d_[i] * d.a_[5] for i in range(3)])
    return lambda: Target(derived=sp.Eq(d.D_matrix() * u, b), scene=sc.reduced_scene(), lost=lost)


def _printed_D() -> str:
    rows = [f"[X{i}*d{i}, Y{i}*d{i}, 0, 0, X{i}*e{i}, Y{i}*e{i}]" for i in (1, 2, 3)]
    rows += [f"[0, 0, X{i}*d{i}, Y{i}*d{i}, X{i}*f{i}, Y{i}*f{i}]" for i in (1, 2, 3)]
    return "Matrix([" + ", ".join(rows) + "])"


def _printed_M() -> str:
    rows = []
    for i in range(1, 5):
        rows.append(f"[X{i}, Y{i}, 1, 0, 0, 0, -X{i}*X{i}', -Y{i}*X{i}']")
        rows.append(f"[0, 0, 0, X{i}, Y{i}, 1, -X{i}*Y{i}', -Y{i}*Y{i}']")
    return "Matrix([" + ", ".join(rows) + "])"


def _lemma2_i_ii() -> Evidence:
    """det(R + Δ n^T) = 1 + n . R^T Δ, and the t2 plane is (R n) . x' = 1 + n . R^T Δ."""
    R = quaternion_rotation(1, *sp.symbols("q1:4", real=True))
    H = p2.homography(R, p2.T, p2.N)
    offset = 1 + (p2.N.T * R.T * p2.T)[0]
    det_ok = is_zero(algebra.det(H) - offset)
    x = model.backproject_on_plane(p2.X, p2.Y, p2.N, 1)
    moved = R * x + p2.T
    plane_ok = is_zero(((R * p2.N).T * moved)[0] - offset)
    return Evidence(det_ok and plane_ok, det_ok and plane_ok, r"\det(kA) = 1 + n^T R^T \Delta",
                    "Proved symbolically (the rotation of the quaternion (1, q1, q2, q3)): det(R + Δ n^T) = 1 + n·R^TΔ, and every moved plane "
                    "point satisfies (R n)·x' = 1 + n·R^TΔ; so A is singular iff the t2 plane passes through the origin.")


def _lemma2_ii_iii() -> Evidence:
    r = nu.lemma2(20)
    ok = r["singular"] == r["through_origin"] == r["collinear"] == r["n"] and \
        r["generic_regular"] == r["generic_noncollinear"] == r["n"]
    return Evidence(ok, False, "t2 plane through the origin ⇔ t2 images collinear",
                    f"{r['n']} random motions made singular (Δ moved along R n until 1 + n·R^TΔ = 0): det A = 0 in "
                    f"{r['singular']}, plane through the origin in {r['through_origin']}, three non-collinear t1 points "
                    f"imaged collinear at t2 in {r['collinear']}; the same motions unmodified: A regular in "
                    f"{r['generic_regular']}, images non-collinear in {r['generic_noncollinear']}. (iii) ⇒ (ii) is printed with the "
                    f"t2 coordinates (Y' = αX' + β, αx' − y' + βz' = 0); (ii) ⇒ (iii) is printed with the unprimed t1 ones "
                    f"('z = αx + βy = αXz + βYz'), the primes lost as elsewhere in the seed: read with them it is the t2 "
                    f"plane through the origin meeting the image plane in a line.")


def _d_positive() -> Evidence:
    """(16) d_i > 0 under Part III's set-up: point 0 on the optical axis is an object point, all in front.

    On the model (four_scene): d_i k_0 z_i = z'_i (symbolically), d_0 = 1 (X_0 = Y_0 = 0), so
    k_0 = z'_0/z_0 and d_i = z'_i z_0/(z'_0 z_i) > 0; checked at the scene's admissible points too.
    """
    S = sc.four_scene()
    zs, zps = sc.zs, sc.zps
    dens = [(d.A0 * sp.Matrix([X, Y, 1]))[2] for X, Y in zip(d.Xs, d.Ys)]
    ident = all(is_zero(S.substitute(dens[i] * sc.k0 * zs[i] - zps[i])) for i in range(4))
    k0_ok = is_zero(S.substitute(sc.k0 - zps[0] / zs[0]))
    pts = S.exact_points(20)
    pos = sum(S.values[sc.k0].xreplace(p) > 0 and all(S.substitute(dens[i]).xreplace(p) > 0 for i in (1, 2, 3))
              for p in pts)
    ok = ident and k0_ok and pos == len(pts)
    return Evidence(ok, ident and k0_ok, r"d_i = \frac{z'_i}{k_0 z_i} = \frac{z'_i z_0}{z'_0 z_i} > 0",
                    f"Proved on the model: d_i k_0 z_i = z'_i for i = 0..3 ({'holds' if ident else 'fails'}); with point 0 "
                    f"at the image origin d_0 = 1, so k_0 = z'_0/z_0 ({'holds' if k0_ok else 'fails'}) > 0 and "
                    f"d_i = z'_i z_0/(z'_0 z_i) > 0 as every depth is positive (points in front). d_i > 0 and k_0 > 0 at "
                    f"{pos}/{len(pts)} admissible points. The text's '[2] shows k_0 < 0 ... back of the camera' is right "
                    f"here because k_0 is the depth ratio of point 0: a motion with k_0 < 0 and points 1-3 in front "
                    f"(e.g. R about the y axis with cos = -3/5, plane z = 1) moves point 0 behind the camera.",
                    assumptions=S.hypotheses)


def _k0_nonzero() -> Evidence:
    """'k_0 obviously cannot be zero, otherwise (15) would imply that all the object points move to the origin'."""
    S = sc.four_scene()
    x = sp.Matrix(sp.symbols("x y z", real=True))
    to_origin = (sp.Integer(0) * d.A0 * x) == sp.zeros(3, 1)
    ratio = is_zero(S.substitute(sc.k0 - sc.zps[0] / sc.zs[0]))
    ok = to_origin and ratio
    return Evidence(ok, ok, r"k_0 = 0 \Rightarrow x' = k_0 A_0 x = 0; \quad k_0 = z'_0/z_0 \ne 0",
                    "Proved: with k_0 = 0, (15) x'_i = k_0 A_0 x_i sends every point to the origin; on the model k_0 = z'_0/z_0 "
                    "(point 0 on the optical axis), non-zero as point 0 is in front at t2.", assumptions=S.hypotheses)


def _iii2(key, what):
    def check() -> Evidence:
        r = nu.construction(20)
        ok = r[key] == r["n"]
        return Evidence(ok, False, what, f"{r['n']} random motions and five random image points A..E: {what} in "
                                          f"{r[key]}/{r['n']} (largest error of the constructed E' {r['worst']}).")
    return lambda: PropertyTarget(check=check)


def _collinear_images() -> Evidence:
    """III.2: image points collinear iff their object points on the plane are (the plane not through the origin).

    Symbolically: the object point of (X, Y) on n . x = 1 is (X, Y, 1)/(n . (X, Y, 1)); three such points are
    collinear iff det[(X_i, Y_i, 1)] = 0, since their 3 x 3 determinant is that times 1/prod(n . J_i)
    and collinear points of a plane not through the origin span a plane through the origin only if collinear."""
    P = [model.backproject_on_plane(d.Xs[i], d.Ys[i], sc.N, 1) for i in (1, 2, 3)]
    J = sp.Matrix([[d.Xs[i], d.Ys[i], 1] for i in (1, 2, 3)])
    obj = sp.Matrix.hstack(*P)
    dens = [(sc.N.T * sp.Matrix([d.Xs[i], d.Ys[i], 1]))[0] for i in (1, 2, 3)]
    ok = is_zero(obj.det() - J.det() / (dens[0] * dens[1] * dens[2]))
    # object points on the plane: collinear iff (P2 - P1) x (P3 - P1) = 0; with det(P1 P2 P3) = 0 and n . P_i = 1
    # they lie on a plane through the origin and on n . x = 1, i.e. on a line
    return Evidence(ok, ok, r"\det[P_1 P_2 P_3] = \frac{\det[J_1 J_2 J_3]}{\prod_i n^T J_i}",
                    "Proved symbolically: the object points P_i = J_i/(n·J_i) of image points J_i = (X_i, Y_i, 1) on the "
                    "plane n·x = 1 have det[P1 P2 P3] = det[J1 J2 J3]/∏ n·J_i, so the images are collinear iff the P_i "
                    "lie on a plane through the origin, which meets n·x = 1 (not through the origin) in a line: collinear "
                    "object points, and conversely.")


def _tilted() -> sp.Matrix:
    """H of III.2's examples: plane z = 1, R about the y axis with cos = 4/5, sin = 3/5, Δ = (0, 0, 1)."""
    R = sp.Matrix([[sp.Rational(4, 5), 0, sp.Rational(3, 5)], [0, 1, 0], [sp.Rational(-3, 5), 0, sp.Rational(4, 5)]])
    return p2.homography(R, sp.Matrix([0, 0, 1]), sp.Matrix([0, 0, 1]))


def _not_parallel() -> Evidence:
    """III.2's 'Obviously, A'D' is also not parallel to B'C'': false when G = AD ∩ BC is imaged at infinity at t2.

    Plane z = 1, R about the y axis (sin = 3/5, cos = 4/5), Δ = (0, 0, 1): G = (3, 0) has depth 0 at t2 while
    A, B, C, D (lines through G and (0, ±1/2)) are in front at t1 and t2."""
    H = _tilted()
    G = sp.Matrix([3, 0, 1])
    half = sp.Rational(1, 2)

    def on(y0, X):
        return sp.Matrix([X, y0 * (1 - X / 3), 1])
    A, D, B, C = on(half, -half), on(half, half), on(-half, -half), on(-half, half)
    depths = [(H * p)[2] for p in (A, B, C, D)]
    img = [H * p for p in (A, B, C, D)]
    A2, B2, C2, D2 = (sp.Matrix([v[0] / v[2], v[1] / v[2]]) for v in img)
    dAD, dBC = D2 - A2, C2 - B2
    parallel = dAD[0] * dBC[1] - dAD[1] * dBC[0] == 0
    t1 = (D - A)[:2, 0], (C - B)[:2, 0]
    crossing = t1[0][0] * t1[1][1] - t1[0][1] * t1[1][0] != 0
    noncollinear = all(sp.Matrix.hstack(*trio).det() != 0 for trio in ((A, B, C), (A, B, D), (A, C, D), (B, C, D)))
    holds = not (parallel and crossing and noncollinear and all(z > 0 for z in depths) and H[2, 2] > 0)
    return Evidence(holds, True, r"A'D' \parallel B'C' \iff G = AD \cap BC \text{ is imaged at infinity at } t_2",
                    f"False as stated: plane z = 1, R about the y axis (cos = 4/5, sin = 3/5), Δ = (0, 0, 1); "
                    f"A, D on the line through G = (3, 0) and (0, 1/2), B, C on the line through G and (0, -1/2), X = ∓1/2: "
                    f"no three collinear, AD and BC meet at G, all four in front at t2 (depths {depths}, k = {H[2, 2]}), "
                    f"but G has depth (H G)_3 = {(H * G)[2]} at t2, so A'D' and B'C' are parallel "
                    f"(A' = {list(A2)}, D' = {list(D2)}, B' = {list(B2)}, C' = {list(C2)}). The construction of G' then "
                    f"fails for this pairing.",
                    {"point": {"R": "[[4/5,0,3/5],[0,1,0],[-3/5,0,4/5]]", "Delta": "(0, 0, 1)", "plane": "z = 1",
                               "A, B, C, D": "(-1/2, 7/12), (-1/2, -7/12), (1/2, -5/12), (1/2, 5/12)"}},
                    assumptions=("the plane not through the camera centre", "A, B, C, D in front at t1 and t2, k > 0",
                                 "no three of A, B, C, D collinear", "AD not parallel to BC"))


def _construction_points():
    """A, B, C, D in front at t1 and t2 (plane z = 1, R about the y axis with cos = 4/5, sin = 3/5, Δ = (0, 0, 1)), no
    three collinear, AD not parallel to BC, and G = AD ∩ BC; with their images at t2 (homogeneous)."""
    H = _tilted()
    A, B, C, D = (sp.Matrix([x, y, 1]) for x, y in ((0, 0), (0, 1), (1, 0), (2, 1)))
    G = A.cross(D).cross(B.cross(C))
    pts = {"A": A, "B": B, "C": C, "D": D}
    assert all((H * p)[2] > 0 for p in pts.values()) and H[2, 2] > 0
    assert all(sp.Matrix.hstack(*t).det() != 0 for t in ((A, B, C), (A, B, D), (A, C, D), (B, C, D)))
    return pts, G / G[2], {k: H * p for k, p in pts.items()}


def _same_point(p, q) -> bool:
    return p.cross(q) == sp.zeros(3, 1)


def _g_prime() -> Evidence:
    """III.2: 'the point lying on the intersection of A'D' and B'D', denoted by G', does not coincide with any one among
    A', B', C' and D''. Two lines through D' meet at D'."""
    _, _, img = _construction_points()
    Gp = img["A"].cross(img["D"]).cross(img["B"].cross(img["D"]))
    fixed = img["A"].cross(img["D"]).cross(img["B"].cross(img["C"]))
    coincides = [k + "'" for k, p in img.items() if _same_point(Gp, p)]
    fixed_free = not any(_same_point(fixed, p) for p in img.values())
    return Evidence(not coincides, True, r"A'D' \cap B'D' = D'; \quad A'D' \cap B'C' \notin \{A', B', C', D'\}",
                    f"A'D' and B'D' are two lines through D' (A', B', D' not collinear), so they meet at D': at the point "
                    f"below their intersection coincides with {', '.join(coincides)}. With B'C' (the image of BC, as G = "
                    f"AD ∩ BC) it coincides with none of the four: {fixed_free}. Repair: B'C' for B'D'.",
                    {"point": {"R": "[[4/5,0,3/5],[0,1,0],[-3/5,0,4/5]]", "Delta": "(0, 0, 1)", "plane": "z = 1",
                               "A, B, C, D": "(0, 0), (0, 1), (1, 0), (2, 1)"},
                     "published": "A'D' ∩ B'D' = D'", "model": "G' = A'D' ∩ B'C', none of A', B', C', D'"},
                    assumptions=("A, B, C, D in front at t1 and t2, k > 0", "no three of A, B, C, D collinear",
                                 "AD not parallel to BC"), repairs=("B'C' for B'D'",))


def _e_on_ad() -> Evidence:
    """III.2: for E on AD, 'the correspondences of the three points A, G, C, which are colinear with E, are fixed'."""
    pts, G, _ = _construction_points()
    A, C, D = pts["A"], pts["C"], pts["D"]
    E = (A + 2 * D) / 3                                          # on AD, not A, G or D
    collinear = {k: sp.Matrix.hstack(A, G, q).det() == 0 and sp.Matrix.hstack(A, E, q).det() == 0
                 for k, q in (("C", C), ("D", D))}
    return Evidence(collinear["C"], True, r"A, G, D \text{ (and E) lie on } AD; \; C \text{ does not}",
                    f"G = AD ∩ BC = {list(G[:2])} lies on AD, and so does E = {list(E[:2])}: A, G, D collinear with E: "
                    f"{collinear['D']}; A, G, C collinear with E: {collinear['C']} (C on AD would make A, C, D "
                    f"collinear, which the set-up excludes). Repair: D for C.",
                    {"point": {"A, B, C, D": "(0, 0), (0, 1), (1, 0), (2, 1)", "G": str(list(G[:2])), "E": str(list(E[:2]))},
                     "published": "A, G, C collinear with E", "model": "A, G, D collinear with E; C is not on AD"},
                    assumptions=("no three of A, B, C, D collinear", "AD not parallel to BC", "E on AD"),
                    repairs=("D for C",))


def _projection():
    """(0) from the model: central projection with F = 1 of the point and of its moved position."""
    x, xp = sp.Matrix([p2.x, p2.y, p2.z]), sp.Matrix([p2.xp, p2.yp, p2.zp])
    return lambda: Target(derived=sp.Eq(sp.Matrix([p2.X, p2.Y, p2.Xp, p2.Yp]),
                                        sp.Matrix([*model.project(x, 1), *model.project(xp, 1)])), scene=p2.MOTION)


def _an_normalised():
    """(27) against (29): k_n A_n = k R0^T A R0 = R0^T H R0, and A_n has (A_n)_33 = 1 (Part III (4))."""
    M = sc.r0.T * d.A0 * sc.r0
    return sp.Eq(sp.Matrix(3, 3, [*sc.An, 1]), M / M[2, 2])


def _a_normalised():
    """(30) as (27), (29) give it: A = R0 A_n R0^T normalised to A_33 = 1."""
    M = sc.r0 * sp.Matrix(3, 3, [*sc.An, 1]) * sc.r0.T
    return sp.Eq(d.A0, M / M[2, 2])


def _an_unique() -> Evidence:
    """(30)'s remark: R0 is fixed up to R0 G (G = diag(Q, 1), Q in O(2)); A_n changes, A does not.

    With M = R0^T A R0 (a generic matrix), A_n = M/M_33 and R0 A_n R0^T = A/M_33; for R0 G,
    A_n' = G^T M G/(G^T M G)_33, so it suffices that (G^T M G)_33 = M_33 and G A_n' G^T = A_n.
    """
    M = sp.Matrix(3, 3, sp.symbols("m1:10", real=True))
    t = sp.Symbol("t", real=True)
    c, sn = (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)
    same, differs = [], []
    for Q in (sp.Matrix([[c, -sn], [sn, c]]), sp.Matrix([[c, sn], [sn, -c]])):
        G = sp.diag(Q, 1)
        An1, _ = d.pure(M)
        An2, _ = d.pure(G.T * M * G)
        same.append(all(algebra.is_zero(e) for e in G.T * G - sp.eye(3)) and algebra.is_zero((G.T * M * G)[2, 2] - M[2, 2])
                    and all(algebra.is_zero(e) for e in G * An2 * G.T - An1))
        differs.append(any(not algebra.is_zero(e) for e in An1 - An2))
    ok = all(same) and all(differs)
    return Evidence(ok, ok, r"A = R_0 A_n R_0^T / (R_0 A_n R_0^T)_{33} \text{ for every admissible } R_0",
                    f"Proved symbolically (M = R0^T A R0 a generic matrix): every R0 with third column the unit ray of (X0, Y0) "
                    f"is R0 G with G = diag(Q, 1), Q a rotation or reflection (angle 2 atan t). Then A_n' = G^T A_n G (the "
                    f"(3,3) entry is G-invariant, so the normalisation agrees) and R0 G A_n' (R0 G)^T = R0 A_n R0^T ∝ A, in "
                    f"{sum(same)}/{len(same)} cases; A_n' != A_n in {sum(differs)}/{len(differs)}. So A does not depend on "
                    f"the choice of R0, as stated (with (30) read up to its (3,3) normalisation, th3.eq30).")


def _four_points() -> Evidence:
    """Part III's first result: four correspondences, no three collinear before and after, fix a_1..a_8.

    At exact rational motions of the four-point scene: det M != 0 for the system (5)-(6) and its
    solution is the model's A; with point 3 moved onto the line of points 1 and 2 (at t1) det M = 0.
    """
    S = sc.four_scene()
    M, rhs, unknowns = d.four_point_system()
    pts = S.exact_points(12)
    regular = unique = singular = 0
    for p in pts:
        val = {s_: S.values[s_].xreplace(p) for s_ in list(d.Xs[1:]) + list(d.Ys[1:]) + list(d.Xps[1:]) + list(d.Yps[1:])}
        Mp = M.xreplace(val)
        if Mp.det() != 0:
            regular += 1
            unique += list(Mp.LUsolve(rhs.xreplace(val))) == [S.values[a].xreplace(p) for a in unknowns]
        moved = dict(p)
        moved[d.Xs[3]] = (p[d.Xs[1]] + p[d.Xs[2]]) / 2
        moved[d.Ys[3]] = (p[d.Ys[1]] + p[d.Ys[2]]) / 2
        val = {s_: S.values[s_].xreplace(moved) for s_ in val}
        singular += M.xreplace(val).det() == 0
    n = len(pts)
    ok = regular == unique == singular == n
    return Evidence(ok, False, "det M != 0 and M a = b gives the model's a_1..a_8 when no three points are collinear",
                    f"Exact rational motions of the four-point scene (no three of the drawn points collinear): the 8 x 8 "
                    f"matrix M of (5)-(6) is nonsingular in {regular}/{n} and its solution is the model's pure parameters "
                    f"in {unique}/{n}; with point 3 moved to the midpoint of points 1, 2 (three collinear) M is singular in "
                    f"{singular}/{n}, as Lemma I says.", assumptions=S.hypotheses)


def _svd_step():
    """(18) from the model: U^T x' = k_0 Λ V^T x for x' = k_0 U Λ V^T x."""
    x = sc.P18["x"]
    return lambda: Target(derived=sp.Eq(sc.P18["x''"], sc.k0 * sp.diag(*sc.lam21) * sc.Vs.T * x), scene=sc.svd_scene())


def _origin_step():
    """(20) from the model: the point J moved to the origin (x' = 0) has 0 = U^T x' = k_0 Λ V^T J."""
    x = sc.P18["x"]
    return lambda: Target(derived=sp.Eq(sp.zeros(3, 1), sc.k0 * sp.diag(*sc.lam21) * sc.Vs.T * x), scene=sc.origin_scene())


def _line_plane():
    """(31): with X = aY + b and (x, y, z) = z (X, Y, 1): x = a y + b z (substituting y = Y z)."""
    S = sc.line_scene()
    x = sp.expand(S.values[sc.xl]).xreplace({sc.Yl * sc.zl: sc.yl})
    return lambda: Target(derived=sp.Eq(sc.xl, x), scene=S)


AN = "Matrix([[an1, an2, an3], [an4, an5, an6], [an7, an8, 1]])"
XN, XNP = "Matrix([xn, yn, zn])", "Matrix([xn', yn', zn'])"
J1 = "(X0*X1 + Y0*Y1 + 1)"
S_PRINTED = "s = (X0^2 + Y0^2 + 1)^(1/2)"  # (22) as printed (th3.eq22)
J2 = "(X0'*X1' + Y0'*Y1' + 1)"

CLAIMS = [
    claim("eq0", "(0)", r"X = \frac{x}{z} \qquad Y = \frac{y}{z}, X' = \frac{x'}{z'} \qquad Y' = \frac{y'}{z'}",
          "Matrix([X, Y, X', Y']) = Matrix([x/z, y/z, x'/z', y'/z'])", _projection(), section=SEC2, seed_lines=(1236, 1242),
          notes="The focal length normalised to one; checked on Part II's motion scene (the same model)."),
    claim("eq3", "(3)", r"X' = \frac{a_1 X + a_2 Y + a_3}{a_7 X + a_8 Y + 1}, Y' = \frac{a_4 X + a_5 Y + a_6}{a_7 X + a_9 Y + 1}",
          "Matrix([X1', Y1']) = Matrix([(a1*X1 + a2*Y1 + a3)/(a7*X1 + a8*Y1 + 1), (a4*X1 + a5*Y1 + a6)/(a7*X1 + a9*Y1 + 1)])",
          _four(lambda: forms.image_map(1)), section=SEC2, seed_lines=(1258, 1263), finding=F.A9,
          transcription="Checked for point 1 (X_1, Y_1) -> (X'_1, Y'_1). a_9 is read as the ninth entry of A, 1 by (4).",
          notes="(4), kA = R + Δ(a b c), is th2.eq9."),
    claim("eq5", "(5)-(6)", r"From (3), we have … M … (5) … where … M",
          f"{_printed_M()}*Matrix([a1, a2, a3, a4, a5, a6, a7, a8]) = Matrix([X1', Y1', X2', Y2', X3', Y3', X4', Y4'])",
          _four(_system), seed_lines=(1283, 1299),
          transcription="The seed keeps (5)'s two vectors and (6)'s 64 cells as a broken layout (bullets, the matrix as "
                        "tab-separated cells, sub- and superscripts as separate tokens, the case of x/X and two primes of "
                        "rows 6-7 lost in the cells); reconstructed from the cells row by row: row 2i-1 "
                        "[X_i, Y_i, 1, 0, 0, 0, -X_i X'_i, -Y_i X'_i], row 2i [0, 0, 0, X_i, Y_i, 1, -X_i Y'_i, -Y_i Y'_i]."),
    claim("eq9", "(9)", r"X_0' = a_3 = a_3^{(0)}, Y_0' = a_6 = a_6^{(0)}", "Matrix([X0', Y0']) = Matrix([a3, a6])",
          _four(forms.origin_image), seed_lines=(1323, 1328),
          transcription="a_i and a_i^(0) are the same model values (the reference parameters solve (5))."),
    claim("eq12", "(12)", r"Substituting (9), (10) and (11) into (5) gives … \begin{bmatrix} a_1 \\ a_2 \\ a_4 \\ a_5 \\ a_7 \\ a_8 \end{bmatrix} = B",
          f"{_printed_D()}*Matrix([a1, a2, a4, a5, -a7, -a8]) = Matrix([e1 - d1*a3, e2 - d2*a3, e3 - d3*a3, f1 - d1*a6, f2 - d2*a6, f3 - d3*a6])",
          _reduced(lost="(12)'s matrix D and right side B (the seed keeps only '[a_1 ... a_8]^T = B', B 'does not contain "
                        "the unknowns')"), seed_lines=(1338, 1346),
          transcription="(11), (13) and D are lost in the seed (only '[a_1 ... a_8]^T = B' survives, B 'does not contain the "
                        "unknowns'). The formula is a reconstruction, D u = b: the X' and Y' equations (5) of points 1-3 "
                        "multiplied by d_i, X'_i = e_i/d_i, a_3, a_6 from (9), with the column order and signs of the cofactor "
                        "printed in Lemma I's proof; it is not judged, being made from the derivation (Lemma I, which "
                        "is printed, is judged on this D)."),
    claim("lemma1", "Lemma I", r"\det(D) = d_1 d_2 d_3 \det(Ao) \det(H) (X_1 Y_2 - X_2 Y_1) (X_2 Y_3 - X_3 Y_2) (X_3 Y_1 - X_1 Y_3)",
          "detD = d1*d2*d3*detA0*detH*(X1*Y2 - X2*Y1)*(X2*Y3 - X3*Y2)*(X3*Y1 - X1*Y3)", _lemma(forms.lemma1_det),
          seed_lines=(1348, 1359),
          transcription="(11) and (13) are lost in the seed. Reconstructed: H = [J1 J2 J3], J_i = (X_i, Y_i, 1)^T (so that "
                        "d_i = a7 X_i + a8 Y_i + 1 'from (10)'), and D from (12) multiplied by d_i, with the column order and "
                        "signs of the printed cofactor of the (1,1) entry (unknowns a1, a2, a4, a5, -a7, -a8); its (1,1) minor "
                        "is the 5 x 5 matrix printed in the proof."),
    claim("lemma1.cof1", "Lemma I, cof(d1X1)", r"\cos(d_1X_1) = d_2d_3(X_2Y_3 - X_3Y_2)[e_2(d_3f_1 - d_1f_3)Y_3 - e_3(d_2f_1 - d_1f_2)Y_2]",
          "cof1 = d2*d3*(X2*Y3 - X3*Y2)*(e2*(d3*f1 - d1*f3)*Y3 - e3*(d2*f1 - d1*f2)*Y2)", _lemma(lambda: forms.cofactor(1), DEGREE),
          seed_lines=(1361, 1367), finding=F.COFACTORS,
          transcription="'cos' (and 'cot' in the next two) is OCR for cof: the cofactor of the entry d_1 X_1, i.e. the "
                        "determinant of the printed 5 x 5 minor (a further slip restored: the printed right side is not "
                        "that cofactor either way)."),
    claim("lemma1.cof2", "Lemma I, cof(d2X2)", r"\cot(d_2X_2) = d_1d_3(X_1Y_3 - X_3Y_1)[e_1(d_3f_2 - d_2f_3)Y_3 - e_3(d_1f_2 - d_2f_1)Y_1]",
          "cof2 = d1*d3*(X1*Y3 - X3*Y1)*(e1*(d3*f2 - d2*f3)*Y3 - e3*(d1*f2 - d2*f1)*Y1)", _lemma(lambda: forms.cofactor(2), DEGREE),
          seed_lines=(1367, 1369), finding=F.COFACTORS, transcription="'cot' is OCR for cof (the cofactor of d_2 X_2)."),
    claim("lemma1.cof3", "Lemma I, cof(d3X3)", r"\cot(d_3X_3) = d_2d_1(X_2Y_1 - X_1Y_2)[e_2(d_1f_3 - d_3f_1)Y_1 - e_1(d_2f_3 - d_3f_2)Y_2]",
          "cof3 = d2*d1*(X2*Y1 - X1*Y2)*(e2*(d1*f3 - d3*f1)*Y1 - e1*(d2*f3 - d3*f2)*Y2)", _lemma(lambda: forms.cofactor(3), DEGREE),
          seed_lines=(1370, 1371), finding=F.COFACTORS, transcription="'cot' is OCR for cof (the cofactor of d_3 X_3)."),
    claim("eq15", "(15)", r"\begin{bmatrix} x_{i} \\ y_{i} \\ z_{i} \end{bmatrix} = k_{o}A_{o} \begin{bmatrix} x_{i} \\ y_{i} \\ z_{i} \end{bmatrix}",
          "Matrix([x, y, z]) = k*Matrix([[a1, a2, a3], [a4, a5, a6], [a7, a8, 1]])*Matrix([x, y, z])",
          _camera(_moved_point, no_repair=LOST), seed_lines=(1395, 1398), finding=F.PRIMES,
          readings=(Reading("primes restored", f"Matrix([x', y', z']) = k*{A_MAT}*Matrix([x, y, z])",
                            "x'_i = k_0 A_0 x_i, Part II (10), as 'From (15), z'_i = ...' uses it"),),
          transcription="Checked for one point; k_o, A_o are the camera scene's k, A. As printed the left side lost its primes."),
    claim("eq15.z", "(15) third row", r"z_{i}' = k_{o}(a_{7}^{(o)}z_{i}X_{i} + a_{8}^{(o)}z_{i}Y_{i} + z_{i})",
          "z1' = k0*(a7*z1*X1 + a8*z1*Y1 + z1)", _four(forms.depth), try_latex_parser=True, seed_lines=(1404, 1406),
          transcription="Checked for i = 1. The line before this one prints z'_i = k_0(a_7 X_i + a_8 Y_i + z_i) with the image "
                        "coordinates where x_i, y_i are meant (th3.eq15.first); this line is after x_i = z_i X_i, y_i = z_i Y_i."),
    claim("eq15.first", "(15) third row, first line", r"z_{i}' = k_{o}(a_{7}^{(o)}X_{i} + a_{8}^{(o)}Y_{i} + z_{i})",
          "z1' = k0*(a7*X1 + a8*Y1 + z1)", _four(forms.depth, CASE), try_latex_parser=True, seed_lines=(1400, 1402),
          finding=F.XY_CASE, transcription="Checked for i = 1, as printed (image coordinates X_i, Y_i).",
          readings=(Reading("object coordinates", "z1' = k0*(a7*z1*X1 + a8*z1*Y1 + z1)",
                            "X_i, Y_i read as x_i = z_i X_i, y_i = z_i Y_i, which the next line substitutes"),)),
    claim("eq16", "(16)", r"a_7^{(0)}X_i + a_8^{(0)}Y_i + 1 = \frac{z_i^2}{z_i}k_0", "a7*X1 + a8*Y1 + 1 = z1^2/z1*k0",
          _four(forms.denominator), seed_lines=(1408, 1411), try_latex_parser=False, finding=F.PRIMES,
          readings=(Reading("z'_i over z_i k_0", "a7*X1 + a8*Y1 + 1 = z1'/(z1*k0)",
                            "z_i^2 read as z'_i and the k_0 set after the fraction as the rest of its denominator: "
                            "the line after (16) shows the same displacement (it prints z'_i/z_i with 'k_0 > 0' "
                            "beside it), and only this reading follows from the line before"),
                    Reading("k_0 as a factor", "a7*X1 + a8*Y1 + 1 = z1'/z1*k0",
                            "z_i^2 read as z'_i, the k_0 set after the fraction multiplying it")),
          transcription="Judged as printed, z_i^2/z_i times k_0, i.e. z_i k_0 (the seed renders the prime of z'_i as "
                        "an exponent 2); checked for i = 1. The readings restore z'_i and place k_0 either way."),
    claim("d_positive", "(16) d_i > 0", r"Since the object points must be in front of the camera … [2] shows that k_0 < 0 corresponds to the case that the object points move to the back of the camera … d_{i} > 0 … for i = 1, 2, 3",
          None, lambda: PropertyTarget(check=_d_positive), seed_lines=(1413, 1426),
          transcription="'z_1' > 1 and z_1 > 1' (in front of the image plane at F = 1) is taken as z_i, z'_i > 0 for every point."),
    claim("k0_nonzero", "(16) k_0 != 0", r"k_0 obviously cannot be zero, otherwise (15) would imply that all the object points move to the origin",
          None, lambda: PropertyTarget(check=_k0_nonzero), seed_lines=(1413, 1413)),
    claim("lemma1.conclusion", "Lemma I, conclusion", r"We have proved that D in (12) is nonsingular if, and only if, A_0 is nonsingular and no three points among the four are colinear",
          None, lambda: PropertyTarget(check=_lemma1_conclusion), seed_lines=(1428, 1428)),
    claim("lemma2.i_ii", "Lemma II (i)⇔(ii)", r"(i) A is sungular … (ii) The object surface passes through the origin at t_2", None,
          lambda: PropertyTarget(check=_lemma2_i_ii), seed_lines=(1430, 1435)),
    claim("lemma2.ii_iii", "Lemma II (ii)⇔(iii)", r"(ii) The object surface passes through the origin at t_2 … (iii) All the image points after motion (at t_2) are colinear",
          None, lambda: PropertyTarget(check=_lemma2_ii_iii), seed_lines=(1432, 1436)),
    claim("eq18", "(18)", r"\begin{bmatrix} x'' \\ y'' \\ z'' \end{bmatrix} = k_0 \begin{bmatrix} \lambda_1 \\ \lambda_2 \\ \lambda_3 \end{bmatrix} v^T \begin{bmatrix} x \\ y \\ z \end{bmatrix}, = k_{o} \begin{bmatrix} \lambda_{1} & v_{1}^{T} J \\ \lambda_{2} & v_{2}^{T} J \\ \lambda_{3} & v_{3}^{T} J \end{bmatrix}",
          "Matrix([x'', y'', z'']) = k0*Matrix([lambda1*(v11*x + v21*y + v31*z), lambda2*(v12*x + v22*y + v32*z), lambda3*(v13*x + v23*y + v33*z)])",
          _svd_step(), seed_lines=(1452, 1472),
          transcription="diag(λ1, λ2, λ3) is printed as a column and each row λ_j V_j^T J as two cells (layout); J = (x, y, z)^T "
                        "and (x'', y'', z'') = U^T (x', y', z') by (19), whose third rows are lost. V_j is the jth column "
                        "of V: the definition after (19) prints 'the ith column of V, j = 1, 2, 3', with i bound "
                        "nowhere there (garbled), read as j."),
    claim("eq20", "(20)", r"\begin{bmatrix} 0 \\ 0 \\ 0 \end{bmatrix} = k \begin{bmatrix} \lambda_1 & {v_1}^T J \\ \lambda_2 & {v_2}^T J \\ \lambda_3 & {v_3}^T J \end{bmatrix}",
          "Matrix([0, 0, 0]) = k0*Matrix([lambda1*(v11*x + v21*y + v31*z), lambda2*(v12*x + v22*y + v32*z), lambda3*(v13*x + v23*y + v33*z)])",
          _origin_step(), seed_lines=(1474, 1481),
          transcription="Each row λ_j V_j^T J is printed as two cells (layout); J = (x, y, z)^T is the t1 point moved to the "
                        "origin; k is k_0. Checked where the t2 surface passes through the origin (λ3 = 0)."),
    claim("eq21", "(21) R_o3", r"R_{o3} = \frac{1}{\sqrt{x_0^2 + y_0^2 + 1}} \begin{bmatrix} x_0 \\ y_0 \\ 1 \end{bmatrix}",
          "Matrix([r13, r23, r33]) = Matrix([x0, y0, 1])/sqrt(x0^2 + y0^2 + 1)", _camera(forms.unit_ray, no_repair=CASE),
          seed_lines=(1541, 1548), finding=F.XY_CASE,
          readings=(Reading("image coordinates", "Matrix([r13, r23, r33]) = Matrix([X0, Y0, 1])/sqrt(X0^2 + Y0^2 + 1)",
                            "x_0, y_0 read as X_0, Y_0, as in the ray (x_0/z_0, y_0/z_0, 1) = (X_0, Y_0, 1) before it"),),
          transcription="As printed x_0, y_0 are point 0's object coordinates at t1."),
    claim("eq22", "(22)", r"R_{o} = \begin{bmatrix} sX_{o} \\ R_{o1} & R_{o2} & sY_{o} \\ s & s \end{bmatrix}, s = (X_0^2 + Y_0^2 + 1)^{\frac{1}{2}}",
          f"Matrix([r13, r23, r33]) = Matrix([s*X0, s*Y0, s]); {S_PRINTED}", _camera(forms.unit_column),
          seed_lines=(1550, 1556), finding=F.S_EXPONENT,
          transcription="The matrix layout is broken: the third column is (sX_0, sY_0, s), the first two R_o1, R_o2."),
    claim("eq23", "(23)", r"X_{ni} = \frac{x_{ni}}{z_{ni}} = \frac{R_{01}^{T} J}{s[X_{0}Y_{0}^{1}] J}, \frac{R_{01}^{T} J'}{s[X_{0}Y_{0}^{1}] J'}",
          f"Xni = (r11*X1 + r21*Y1 + r31)/(s*{J1}); {S_PRINTED}", _camera(lambda: forms.rotated_image(0, False)),
          seed_lines=(1566, 1575), inherited_from="th3.eq22",
          transcription="i = 1; J' = (X_i, Y_i, 1)^T (printed (x_i/z_i, y_i/z_i, 1)); Y_0^1 is the row [X_0 Y_0 1]; R_01 is "
                        "R_o1; s as (22) prints it, (X_0^2 + Y_0^2 + 1)^{1/2} (th3.eq22: R03's normalising factor needs "
                        "the exponent -1/2)."),
    claim("eq24", "(24)", r"Y_{ni} = \frac{R_{o2}^{T} J'}{s[X_{o}Y_{o}1] J'}",
          f"Yni = (r12*X1 + r22*Y1 + r32)/(s*{J1}); {S_PRINTED}", _camera(lambda: forms.rotated_image(1, False)),
          seed_lines=(1577, 1580), inherited_from="th3.eq22", transcription="s as (22) prints it, as for (23)."),
    claim("eq25", "(25)", r"X_{ni}' = \frac{R_{ol}^{T} J''}{s[X_{o}'Y_{o}'l] J''}", f"Xni' = (r11*X1' + r21*Y1' + r31)/(s*{J2})",
          _camera(lambda: forms.rotated_image(0, True)), seed_lines=(1582, 1592), finding=F.X0_PRIMED,
          transcription="Two further slips are restored, since the primed X'_0, Y'_0 already make (25) a discrepancy: "
                        "J'' is printed (X_i, Y_i, 1) but is (X'_i, Y'_i, 1) (the seed loses primes throughout; (25)-(26) "
                        "transform the t2 image), and s is R03's normalising factor, not (22)'s printed "
                        "(X_0^2 + Y_0^2 + 1)^{1/2} (th3.eq22). 'l' is 1 and R_ol is R_o1."),
    claim("eq26", "(26)", r"Y_{ni}' = \frac{R_{o2}^T J''}{s[X_o'Y_o'1] J''}", f"Yni' = (r12*X1' + r22*Y1' + r32)/(s*{J2})",
          _camera(lambda: forms.rotated_image(1, True)), seed_lines=(1587, 1592), finding=F.X0_PRIMED,
          transcription="J'' = (X'_i, Y'_i, 1)^T and s the normalising factor, two further slips restored, as for (25)."),
    claim("eq27", "(27)", r"\begin{bmatrix} x_n' \\ y_n' \\ z_n' \end{bmatrix} = k_n A_n \begin{bmatrix} x_n \\ y_n \\ z_n \end{bmatrix}",
          f"{XNP} = kn*{AN}*{XN}", _camera(_rotated_pure, prove=False), seed_lines=(1596, 1599),
          notes="x_n = R0^T x, x'_n = R0^T x'; A_n, k_n are the pure parameters of the new configuration: A_n = H_n/(H_n)_33, "
                "k_n = (H_n)_33 for H_n = R0^T H R0."),
    claim("eq28", "(28)", r"\begin{bmatrix} x' \\ y' \\ z' \end{bmatrix} = k A \begin{bmatrix} x \\ y \\ z \end{bmatrix}",
          f"Matrix([x', y', z']) = k*{A_MAT}*Matrix([x, y, z])", _camera(_moved_point), notes="Part II (10) (th2.eq10), restated.",
          try_latex_parser=True, seed_lines=(1601, 1604)),
    claim("eq29.step", "(28) in the R0 frame", r"\begin{bmatrix} x_{n} \\ y_{n} \\ z_{n} \end{bmatrix} = k A R_{0} \begin{bmatrix} x_{n} \\ y_{n} \\ z_{n} \end{bmatrix}",
          f"{XN} = k*{A_MAT}*{mat('r')}*{XN}", _camera(_rotated_step, prove=False, no_repair=LOST), seed_lines=(1614, 1624),
          finding=F.PRIMES,
          readings=(Reading("R_0 and primes restored", f"{mat('r')}*{XNP} = k*{A_MAT}*{mat('r')}*{XN}",
                            "the two substitutions before it, x = R_0 x_n and x' = R_0 x'_n, into (28)"),),
          transcription="As printed the left side is x_n (unprimed, without R_0)."),
    claim("eq29", "(29)", r"\begin{bmatrix} x_n' \\ y_n' \\ z_n' \end{bmatrix} = k R_0^T A R_0 \begin{bmatrix} x_n \\ y_n \\ z_n \end{bmatrix}",
          f"{XNP} = k*{mat_t('r')}*{A_MAT}*{mat('r')}*{XN}", _camera(_rotated_model, prove=False), seed_lines=(1626, 1627)),
    claim("eq29.An", "(27), (29) compared", r"A_n = R_0^T A R_0",
          f"{AN} = {mat_t('r')}*{A_MAT}*{mat('r')}", seed_lines=(1629, 1631), finding=F.NORMALISED,
          target=_camera(_an_normalised, prove=False, no_repair=VARYING),
          notes="Comparing (27) with (29) gives k_n A_n = k R0^T A R0 (both true); A_n has 1 in the (3,3) place and R0^T A R0 "
                "does not, so A_n = R0^T A R0/(R0^T A R0)_33 and k_n = k (R0^T A R0)_33."),
    claim("eq30", "(30)", r"A = R_0 A_n R_0^T", f"{A_MAT} = {mat('r')}*{AN}*{mat_t('r')}",
          _camera(_a_normalised, prove=False, no_repair=VARYING), seed_lines=(1633, 1636), inherited_from="th3.eq29.An",
          notes="(30) is (29.An) solved for A: A = R0 A_n R0^T/(R0 A_n R0^T)_33. Uniqueness is unaffected."),
    claim("eq30.unique", "(30) uniqueness", "Although R_o in (22) is not unique, A is still unique since for any arbitrary choice of R_o in (22) (Note that different R_o would result in a different A_n), (30) is the necessary condition for all possible A's.",
          None, lambda: PropertyTarget(check=_an_unique), seed_lines=(1639, 1639)),
    claim("four_points", "Section III result", "We have proved that given four image point correspondences, no three image points colinear both before and after the motion, the pure parameters are unique.",
          None, lambda: PropertyTarget(check=_four_points), seed_lines=(1641, 1641)),
    claim("eq31", "(31)", r"X_{i} = aY_{i} + b, x_i = ay_i + bz_i \tag{21}", "xi = a*yi + b*zi", _line_plane(), section=SEC32,
          seed_lines=(1656, 1666), transcription="(31) is printed with the tag '(21)' (the text after it cites it as (31)); "
                                                 "X_i = aY_i + b is its hypothesis (the scene)."),
    claim("III2.collinear", "III.2 collinear points", r"It is easy to see that if a set of points in the image space are colinear, the corresponding points on the planar patch in the object space … must also be colinear and vise versa",
          None, lambda: PropertyTarget(check=_collinear_images), section=SEC32, seed_lines=(1656, 1658)),
    claim("III2.not_parallel", "III.2 A'D' ∦ B'C'", r"we can assume without losing generality that the line passing through points A,D, denoted by \overrightarrow{AD}, is not parallel to \overrightarrow{BC}. Obviously, \overrightarrow{A'D'} is also not parallel to \overrightarrow{B'C'} in this case.",
          None, lambda: PropertyTarget(check=_not_parallel), section=SEC32, seed_lines=(1675, 1675), finding=F.NOT_PARALLEL),
    claim("III2.G_prime", "III.2 G'", r"Similarly, the point lying on the intersection of \overrightarrow{A'D'} and \overrightarrow{B'D'}, denoted by G', does not coincide with any one among A', B', C' and D'.",
          None, lambda: PropertyTarget(check=_g_prime), section=SEC32, seed_lines=(1675, 1675), finding=F.BPDP),
    claim("III2.E_on_AD", "III.2 E on AD", r"If E lies on either one of \overrightarrow{AD} and \overrightarrow{BC}, say \overrightarrow{AD}, the corresponding point E' of E is fixed, since the correspondences of the three points A, G, C, which are colinear with E, are fixed.",
          None, lambda: PropertyTarget(check=_e_on_ad), section=SEC32, seed_lines=(1675, 1675), finding=F.AGC),
    claim("III2.cross_ratio", "III.2 cross ratio", "the cross ratios for the two sets of four points, one at t_1 and the other at t_2, are the same",
          None, _iii2("cross_ratio", "cross ratio of four collinear image points equal at t1 and t2"), section=SEC32,
          seed_lines=(1671, 1673)),
    claim("III2.construction", "III.2 E'", r"the corresponding point of E in … frame 2, denoted by E', which lies on the intersection of \overline{I'H'} and \overline{J'K'}, is fixed",
          None, _iii2("construction", "E' from the correspondences of A, B, C, D only equals the true E'"), section=SEC32,
          seed_lines=(1686, 1688)),
]
