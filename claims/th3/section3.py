"""Part III, Sections II-III: the projection (0), four correspondences (3)-(9), Lemma I, (15)-(16), Lemma II, (21)-(30), III.2.

Derivations: :mod:`eqaudit.derivations.th3.systems` (the linear systems, R0),
:mod:`eqaudit.derivations.th3.scenes` (motions), :mod:`eqaudit.derivations.th3.numeric`.
"""
from __future__ import annotations

import sympy as sp

from eqaudit import Evidence, PropertyTarget, Target
from eqaudit.models.rigid import quaternion_rotation
from eqaudit.models import planar as model
from eqaudit.derivations.th2 import theorems as p2
from eqaudit.derivations.th3 import systems as d
from eqaudit.derivations.th3 import numeric as nu
from eqaudit.derivations.th3 import scenes as sc

from ..th2.common import A_MAT, claimer, mat, mat_t

claim = claimer("th3", "III.1 Algebraic proof for the uniqueness of the eight pure parameters")
SEC2 = "II The eight pure parameters and the A matrix"
SEC32 = "III.2 Geometrical proof for the uniqueness of the point correspondences"
CHECK = sp.Eq(d.a_[0], d.a_[0], evaluate=False)  # the published equation is checked on the model


def _four(derived=None):
    return lambda: Target(derived=derived() if derived else CHECK, scene=sc.four_scene())


def _camera(derived=None, prove=True, no_repair=""):
    return lambda: Target(derived=derived() if derived else CHECK, scene=sc.camera_scene(), prove_on_model=prove,
                          no_repair=no_repair)


def _lemma(derived=None):
    return lambda: Target(derived=derived() if derived else CHECK, scene=d.lemma_scene())


def _system():
    M, rhs, unknowns = d.four_point_system()
    return sp.Eq(M * sp.Matrix(unknowns), rhs)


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
    det_ok = sp.cancel(H.det() - offset) == 0
    x = model.backproject_on_plane(p2.X, p2.Y, p2.N, 1)
    moved = R * x + p2.T
    plane_ok = sp.cancel(((R * p2.N).T * moved)[0] - offset) == 0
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
                    f"{r['generic_regular']}, images non-collinear in {r['generic_noncollinear']}. (ii) ⇒ (iii) is the "
                    f"plane through the origin meeting the image plane in a line; (iii) ⇒ (ii) as printed argues about "
                    f"the t1 surface ('z = αx + βy'), i.e. it proves the t1 statement; the t2 statement follows the same way.")


def _d_positive() -> Evidence:
    R = sp.Matrix([[sp.Rational(-3, 5), 0, sp.Rational(4, 5)], [0, 1, 0], [sp.Rational(-4, 5), 0, sp.Rational(-3, 5)]])
    n = sp.Matrix([0, 0, 1])
    A, k = d.pure(p2.homography(R, sp.zeros(3, 1), n))
    pts = [(-1, 0), (-sp.Rational(3, 2), sp.Rational(1, 2)), (-2, -sp.Rational(1, 2)), (-sp.Rational(5, 4), -1)]
    ds = [A[2, 0] * X + A[2, 1] * Y + 1 for X, Y in pts]
    depths = [(R * sp.Matrix([X, Y, 1]))[2] for X, Y in pts]
    holds = all(v > 0 for v in ds)
    return Evidence(holds, True, "d_i = z'_i/(k_0 z_i): positive iff k_0 > 0",
                    f"(16) gives d_i = z'_i/(k_0 z_i) (th3.eq16), so d_i > 0 needs k_0 > 0; the text's '[2] shows k_0 < 0 "
                    f"means the points move behind the camera' is false: plane z = 1, R about the y axis (cos = -3/5, "
                    f"sin = 4/5), Δ = 0, points {pts} have depths 1 at t1 and {depths} > 0 at t2, k_0 = {k}, and "
                    f"d_i = {ds} < 0. Lemma I needs only d_i != 0, which does hold (z'_i != 0).",
                    {"point": {"R": "[[-3/5,0,4/5],[0,1,0],[-4/5,0,-3/5]]", "plane": "z = 1", "k0": str(k), "d": str(ds)}})


def _iii2(key, what):
    def check() -> Evidence:
        r = nu.construction(20)
        ok = r[key] == r["n"]
        return Evidence(ok, False, what, f"{r['n']} random motions and five random image points A..E: {what} in "
                                          f"{r[key]}/{r['n']} (largest error of the constructed E' {r['worst']}).")
    return lambda: PropertyTarget(check=check)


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
        same.append(all(sp.cancel(e) == 0 for e in G.T * G - sp.eye(3)) and sp.cancel((G.T * M * G)[2, 2] - M[2, 2]) == 0
                    and all(sp.cancel(e) == 0 for e in G * An2 * G.T - An1))
        differs.append(any(sp.cancel(e) != 0 for e in An1 - An2))
    ok = all(same) and all(differs)
    return Evidence(ok, ok, r"A = R_0 A_n R_0^T / (R_0 A_n R_0^T)_{33} \text{ for every admissible } R_0",
                    f"Proved symbolically (M = R0^T A R0 a generic matrix): every R0 with third column the unit ray of (X0, Y0) "
                    f"is R0 G with G = diag(Q, 1), Q a rotation or reflection (angle 2 atan t). Then A_n' = G^T A_n G (the "
                    f"(3,3) entry is G-invariant, so the normalisation agrees) and R0 G A_n' (R0 G)^T = R0 A_n R0^T ∝ A, in "
                    f"{sum(same)}/{len(same)} cases; A_n' != A_n in {sum(differs)}/{len(differs)}. So A does not depend on "
                    f"the choice of R0, as stated (with (30) read up to its (3,3) normalisation, th3.eq30).")


AN = "Matrix([[an1, an2, an3], [an4, an5, an6], [an7, an8, 1]])"
XN, XNP = "Matrix([xn, yn, zn])", "Matrix([xn', yn', zn'])"
J1 = "(X0*X1 + Y0*Y1 + 1)"
J2 = "(X0'*X1' + Y0'*Y1' + 1)"

CLAIMS = [
    claim("eq0", "(0)", r"X = \frac{x}{z} \qquad Y = \frac{y}{z} \qquad X' = \frac{x'}{z'} \qquad Y' = \frac{y'}{z'}",
          "Matrix([X, Y, X', Y']) = Matrix([x/z, y/z, x'/z', y'/z'])", _projection(), section=SEC2,
          notes="The focal length normalised to one; checked on Part II's motion scene (the same model)."),
    claim("eq3", "(3)", r"X' = \frac{a_1 X + a_2 Y + a_3}{a_7 X + a_8 Y + 1} \qquad Y' = \frac{a_4 X + a_5 Y + a_6}{a_7 X + a_9 Y + 1}",
          "Matrix([X1', Y1']) = Matrix([(a1*X1 + a2*Y1 + a3)/(a7*X1 + a8*Y1 + 1), (a4*X1 + a5*Y1 + a6)/(a7*X1 + a8*Y1 + 1)])",
          _four(), section=SEC2, transcription="The printed a_9 in the second denominator is a misprint for a_8 (there is no a_9; (5)-(7) use a_8).",
          notes="(4), kA = R + Δ(a b c), is th2.eq9."),
    claim("eq5", "(5)-(6)", r"M \begin{bmatrix} a_1 \\ \vdots \\ a_8 \end{bmatrix} = \begin{bmatrix} X_1' \\ Y_1' \\ \vdots \\ Y_4' \end{bmatrix}, \quad M = \begin{bmatrix} X_1 & Y_1 & 1 & 0 & 0 & 0 & -X_1X_1' & -Y_1X_1' \\ \dots \end{bmatrix}",
          f"{_printed_M()}*Matrix([a1, a2, a3, a4, a5, a6, a7, a8]) = Matrix([X1', Y1', X2', Y2', X3', Y3', X4', Y4'])",
          _four(_system), transcription="(6) printed as a table; row 2i-1 for X'_i, row 2i for Y'_i."),
    claim("eq9", "(9)", r"X_0' = a_3 = a_3^{(0)}, \quad Y_0' = a_6 = a_6^{(0)}", "Matrix([X0', Y0']) = Matrix([a3, a6])", _four()),
    claim("lemma1", "Lemma I", r"\det(D) = d_1 d_2 d_3 \det(Ao) \det(H) (X_1 Y_2 - X_2 Y_1) (X_2 Y_3 - X_3 Y_2) (X_3 Y_1 - X_1 Y_3)",
          "detD = d1*d2*d3*detA0*detH*(X1*Y2 - X2*Y1)*(X2*Y3 - X3*Y2)*(X3*Y1 - X1*Y3)", _lemma(),
          transcription="(11) and (13) are lost in the seed. Reconstructed: H = [J1 J2 J3], J_i = (X_i, Y_i, 1)^T (so that "
                        "d_i = a7 X_i + a8 Y_i + 1 'from (10)'), and D from (12) multiplied by d_i, with the column order and "
                        "signs of the printed cofactor of the (1,1) entry (unknowns a1, a2, a4, a5, -a7, -a8)."),
    claim("lemma1.cof1", "Lemma I, cof(d1X1)", r"\cot(d_1X_1) = d_2d_3(X_2Y_3 - X_3Y_2)[e_2(d_3f_1 - d_1f_3)Y_3 - e_3(d_2f_1 - d_1f_2)Y_2]",
          "cof1 = d2*d3*(X2*Y3 - X3*Y2)*(e2*(d3*f1 - d1*f3)*Y3 - e3*(d2*f1 - d1*f2)*Y2)", _lemma(),
          transcription="'cot' is OCR for cof (the cofactor)."),
    claim("lemma1.cof2", "Lemma I, cof(d2X2)", r"\cot(d_2X_2) = d_1d_3(X_1Y_3 - X_3Y_1)[e_1(d_3f_2 - d_2f_3)Y_3 - e_3(d_1f_2 - d_2f_1)Y_1]",
          "cof2 = d1*d3*(X1*Y3 - X3*Y1)*(e1*(d3*f2 - d2*f3)*Y3 - e3*(d1*f2 - d2*f1)*Y1)", _lemma()),
    claim("lemma1.cof3", "Lemma I, cof(d3X3)", r"\cot(d_3X_3) = d_2d_1(X_2Y_1 - X_1Y_2)[e_2(d_1f_3 - d_3f_1)Y_1 - e_1(d_2f_3 - d_3f_2)Y_2]",
          "cof3 = d2*d1*(X2*Y1 - X1*Y2)*(e2*(d1*f3 - d3*f1)*Y1 - e1*(d2*f3 - d3*f2)*Y2)", _lemma()),
    claim("eq15.z", "(15) third row", r"z_{i}' = k_{o}(a_{7}^{(o)}z_{i}X_{i} + a_{8}^{(o)}z_{i}Y_{i} + z_{i})",
          "z1' = k0*(a7*z1*X1 + a8*z1*Y1 + z1)", _four(), try_latex_parser=True,
          transcription="Checked for i = 1. (15) itself is printed with x_i on both sides (x'_i = k_0 A_0 x_i meant), and the line "
                        "before this one prints z'_i = k_0(a_7 X_i + a_8 Y_i + z_i) with the image coordinates where x_i, y_i "
                        "are meant; this line, after x_i = z_i X_i, y_i = z_i Y_i ('substituting (0)'), is the legible one."),
    claim("eq16", "(16)", r"a_7^{(0)}X_i + a_8^{(0)}Y_i + 1 = \frac{z_i'}{z_i}k_0", "a7*X1 + a8*Y1 + 1 = z1'/z1*k0", _four(),
          transcription="The seed prints z_i^2 for z_i' (OCR); the fraction is read as (z'_i/z_i) k_0 as typeset.",
          try_latex_parser=True),
    claim("d_positive", "(16) d_i > 0", r"d_i > 0 \text{ for } i = 1, 2, 3", None, lambda: PropertyTarget(check=_d_positive)),
    claim("lemma2.i_ii", "Lemma II (i)⇔(ii)", "A is singular iff the object surface passes through the origin at t_2", None,
          lambda: PropertyTarget(check=_lemma2_i_ii)),
    claim("lemma2.ii_iii", "Lemma II (ii)⇔(iii)", "the object surface passes through the origin at t_2 iff all the image points after motion are colinear",
          None, lambda: PropertyTarget(check=_lemma2_ii_iii)),
    claim("eq21", "(21) R_o3", r"R_{o3} = \frac{1}{\sqrt{x_0^2 + y_0^2 + 1}} \begin{bmatrix} x_0 \\ y_0 \\ 1 \end{bmatrix}",
          "Matrix([r13, r23, r33]) = Matrix([X0, Y0, 1])/sqrt(X0^2 + Y0^2 + 1)", _camera(),
          transcription="x_0, y_0 in the printed fraction are the image coordinates X_0, Y_0 (as the line before it shows)."),
    claim("eq22", "(22)", r"R_o = \begin{bmatrix} R_{o1} & R_{o2} & \begin{matrix} sX_o \\ sY_o \\ s \end{matrix} \end{bmatrix}, \quad s = (X_0^2 + Y_0^2 + 1)^{\frac{1}{2}}",
          "Matrix([r13, r23, r33]) = Matrix([s*X0, s*Y0, s]); s = (X0^2 + Y0^2 + 1)^(1/2)", _camera(),
          notes="The unit column needs s = (X0² + Y0² + 1)^(-1/2)."),
    claim("eq23", "(23)", r"X_{ni} = \frac{R_{01}^{T} J'}{s[X_{0}Y_{0}1] J'}", f"Xni = (r11*X1 + r21*Y1 + r31)/(s*{J1})", _camera(),
          transcription="i = 1; J' = (X_i, Y_i, 1)^T; s is R03's normalising factor (see th3.eq22)."),
    claim("eq24", "(24)", r"Y_{ni} = \frac{R_{o2}^{T} J'}{s[X_{o}Y_{o}1] J'}", f"Yni = (r12*X1 + r22*Y1 + r32)/(s*{J1})", _camera()),
    claim("eq25", "(25)", r"X_{ni}' = \frac{R_{ol}^{T} J''}{s[X_{o}'Y_{o}'l] J''}", f"Xni' = (r11*X1' + r21*Y1' + r31)/(s*{J2})", _camera(),
          transcription="J'' is printed (X_i, Y_i, 1) but must be (X'_i, Y'_i, 1) (primes lost); 'l' is 1.",
          notes="The camera rotation is the same R0 at t2, so the denominator must be R03^T J'' = s[X0 Y0 1]J'' (unprimed X0, Y0)."),
    claim("eq26", "(26)", r"Y_{ni}' = \frac{R_{o2}^T J''}{s[X_o'Y_o'1] J''}", f"Yni' = (r12*X1' + r22*Y1' + r32)/(s*{J2})", _camera()),
    claim("eq27", "(27)", r"\begin{bmatrix} x_n' \\ y_n' \\ z_n' \end{bmatrix} = k_n A_n \begin{bmatrix} x_n \\ y_n \\ z_n \end{bmatrix}",
          f"{XNP} = kn*{AN}*{XN}", _camera(prove=False),
          notes="x_n = R0^T x, x'_n = R0^T x'; A_n, k_n are the pure parameters of the new configuration: A_n = H_n/(H_n)_33, "
                "k_n = (H_n)_33 for H_n = R0^T H R0."),
    claim("eq28", "(28)", r"\begin{bmatrix} x' \\ y' \\ z' \end{bmatrix} = k A \begin{bmatrix} x \\ y \\ z \end{bmatrix}",
          f"Matrix([x', y', z']) = k*{A_MAT}*Matrix([x, y, z])", _camera(), notes="Part II (10) (th2.eq10), restated.",
          try_latex_parser=True),
    claim("eq29.step", "(28) in the R0 frame", r"\begin{bmatrix} x_{n} \\ y_{n} \\ z_{n} \end{bmatrix} = k A R_{0} \begin{bmatrix} x_{n} \\ y_{n} \\ z_{n} \end{bmatrix}",
          f"{mat('r')}*{XNP} = k*{A_MAT}*{mat('r')}*{XN}", _camera(prove=False),
          transcription="Garbled: the seed prints x_n (unprimed, without R0) on the left. Reconstructed from the two substitutions "
                        "before it, x = R0 x_n and x' = R0 x'_n, into (28): R0 x'_n = k A R0 x_n."),
    claim("eq29", "(29)", r"\begin{bmatrix} x_n' \\ y_n' \\ z_n' \end{bmatrix} = k R_0^T A R_0 \begin{bmatrix} x_n \\ y_n \\ z_n \end{bmatrix}",
          f"{XNP} = k*{mat_t('r')}*{A_MAT}*{mat('r')}*{XN}", _camera(prove=False)),
    claim("eq29.An", "(27), (29) compared", r"A_n = R_0^T A R_0",
          f"{AN} = {mat_t('r')}*{A_MAT}*{mat('r')}",
          _camera(_an_normalised, prove=False, no_repair="the two sides differ by the factor (R0^T A R0)_33, which varies from motion to motion; no single edit of the printed matrices can supply it"),
          notes="Comparing (27) with (29) gives k_n A_n = k R0^T A R0 (both true); A_n has 1 in the (3,3) place and R0^T A R0 "
                "does not, so A_n = R0^T A R0/(R0^T A R0)_33 and k_n = k (R0^T A R0)_33. (30) inherits this (th3.eq30)."),
    claim("eq30", "(30)", r"A = R_0 A_n R_0^T", f"Matrix([[a1, a2, a3], [a4, a5, a6], [a7, a8, 1]]) = {mat('r')}*Matrix([[an1, an2, an3], [an4, an5, an6], [an7, an8, 1]])*{mat_t('r')}",
          _camera(_a_normalised, prove=False, no_repair="the two sides differ by the factor (R0^T A R0)_33, which varies from motion to motion; no single edit of the printed matrices can supply it"), notes="From (27), (29): k_n A_n = k R0^T A R0; both A and A_n have 1 in the (3,3) place, so "
                                      "A_n = R0^T A R0/(R0^T A R0)_33 and k_n = k (R0^T A R0)_33, not k_n = k. Uniqueness is unaffected."),
    claim("eq30.unique", "(30) uniqueness", "Although R_o in (22) is not unique, A is still unique since for any arbitrary choice of R_o in (22) (Note that different R_o would result in a different A_n), (30) is the necessary condition for all possible A's.",
          None, lambda: PropertyTarget(check=_an_unique)),
    claim("III2.cross_ratio", "III.2 cross ratio", "the cross ratios for the two sets of four points, one at t_1 and the other at t_2, are the same",
          None, _iii2("cross_ratio", "cross ratio of four collinear image points equal at t1 and t2"), section=SEC32),
    claim("III2.construction", "III.2 E'", "the corresponding point E' of E in frame 2 ... which lies on the intersection of I'H' and J'K', is fixed",
          None, _iii2("construction", "E' from the correspondences of A, B, C, D only equals the true E'"), section=SEC32),
]
