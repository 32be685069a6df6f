"""Section 2 of the turntable paper (orthogonal coordinates): sensor and distortion
formulas, eqs. (1)-(5), and Theorem 2.1 with its definitions and hypotheses.

Derivations: :mod:`eqaudit.derivations.lzk.sensor`, :mod:`eqaudit.derivations.lzk.section2`.
"""
from __future__ import annotations

import mpmath
import sympy as sp

from eqaudit import Evidence, PropertyTarget, Reading, Target
from eqaudit.derivations.lzk import section2 as d
from eqaudit.derivations.lzk import sensor as s
from eqaudit.models.camera import pixel, radial_factor
from eqaudit.numeric import evaluate

from .common import claim
from .findings import F_B3, F_HYP4, F_SENSOR

SECTION = "2 Orthogonal Coordinates"
RTH = "Matrix([[cos(theta), 0, sin(theta)], [0, 1, 0], [-sin(theta), 0, cos(theta)]])"
RT = "Matrix([[r1, r4, r7], [r2, r5, r8], [r3, r6, r9]])"
R_ = "Matrix([[r1, r2, r3], [r4, r5, r6], [r7, r8, r9]])"
TC, T = "Matrix([Xc, 0, Zc])", "Matrix([Tx, Ty, Tz])"
E1, E2 = "Matrix([xu1/f, yu1/f, 1])", "Matrix([xu2/f, yu2/f, 1])"
C1, C2 = "Matrix([Xk, Yk, Zk])", "Matrix([Xk', Yk', Zk'])"
P1, P2 = "Matrix([Xw, Yw, Zw])", "Matrix([Xw', Yw', Zw'])"


def _sensor(derived):
    return lambda: Target(derived=derived(), scene=s.SCENE)


def _pixel_eq():
    return sp.Eq(sp.Matrix([s.xb, s.yb]), sp.Matrix(pixel(s.xv, s.yv, s.sx, s.dxp, s.dy, s.cx, s.cy)))


def _model(derived, **kw):
    return lambda: Target(derived=derived(), scene=d.SCENE, **kw)


def _camera_point(depth, xu, yu):
    """C from its depth and undistorted image point: the projection x_u = f X/Z solved for X, Y."""
    X, Y = sp.symbols("X Y")
    sol = sp.solve([sp.Eq(d.project_x(X, depth), xu), sp.Eq(d.project_x(Y, depth), yu)], [X, Y], dict=True)[0]
    return sp.Matrix([sol[X], sol[Y], depth])


def _inverse_extrinsics(C):
    """P from C = R P + T by inverting R as a matrix (its adjugate over its determinant)."""
    return d.R.adjugate() / d.R.det() * (C - d.T)


def _hyp(name):
    return lambda: Target(derived=d.depth_divisors()[name], scene=d.SCENE, defined_up_to="scale")


def _zprime_holds() -> Evidence:
    """Hypothesis 2, Z'_k != 0: a condition the proof divides by, or else one that every configuration the theorem
    speaks of (the point in front of the camera in both views) meets, so that stating it excludes nothing."""
    divisors = d.depth_divisors()
    used = any(v.has(d.Zkp) for v in divisors.values())
    ratio = sp.factor(sp.cancel((d.depth()[1] / d.depth()[0]).subs(d.kp, d.a2 / d.a2p)))
    depths = [pt[d.Zkp] for pt in d.SCENE.points(24, 30)]
    met = all(z > 0 for z in depths)
    return Evidence(
        holds=used or met, proved=False,
        derived="divisors of the proof: " + ", ".join(f"${sp.latex(v)}$" for v in divisors.values()),
        details=f"The proof {'divides' if used else 'never divides'} by Z'_k. Z'_k / Z_k = {ratio} (symbolic): with "
                f"Z_k != 0 and a'_2 != 0 the hypothesis excludes only a_2 = 0 (k' = 0), where the point would be in "
                f"the camera's centre plane at t2. The theorem speaks of points in front of the camera in both views, "
                f"where Z'_k > 0 (the scene draws only such points: Z'_k > 0 at {sum(1 for z in depths if z > 0)}/"
                f"{len(depths)}), so the hypothesis is implied by that setting: redundant, and true.")


def _axis_meets_the_floor() -> Evidence:
    """Assumption 1 ⇒ the axis passes through a point (X_c, 0, Z_c): a line parallel to Y meets the plane Y = 0 once."""
    u, v, w, s_ = sp.symbols("u v w s", real=True)
    line = sp.Matrix([u, v, w]) + s_ * sp.Matrix([0, 1, 0])  # any line parallel to the world Y axis
    meets = sp.solve(sp.Eq(line[1], 0), s_)
    point = line.subs(s_, meets[0]) if len(meets) == 1 else None
    holds = point is not None and point[1] == 0 and point[0] == u and point[2] == w
    return Evidence(holds=holds, proved=True, derived=r"$(u, v, w) + s\,(0, 1, 0)$ meets $Y = 0$ at $s = -v$: $T_c = (u, 0, w)$",
                    details="Every line parallel to the Y axis, (u, v, w) + s (0, 1, 0), meets the plane Y = 0 exactly once "
                            "(s = -v), at (u, 0, w): so X_c = u, Z_c = w exist for every axis that satisfies Assumption 1.")


def _angle_from_one_correspondence() -> Evidence:
    """θ from one correspondence: Theorem 2.1's depths, (3)-(4) for P and P', then the angle between them."""
    z, zp = d.depth()
    P, P2 = d.world_point(z, d.E), d.world_point(zp, d.Ep)
    theta = d.rotation_angle().xreplace(dict(zip((d.Xw, d.Yw, d.Zw, d.Xwp, d.Ywp, d.Zwp), [*P, *P2])))
    points = d.SCENE.points(24, 50)
    with mpmath.workdps(50):
        errors = [abs(evaluate(theta, p) - p[d.theta]) for p in points]
    worst = max(errors)
    return Evidence(holds=worst < mpmath.mpf(10) ** -35, proved=False,
                    derived=r"$\theta = \operatorname{atan2}(u_z v_x - u_x v_z,\ u_x v_x + u_z v_z)$, u, v the horizontal offsets of P, P' from the axis",
                    details=f"θ recovered from e, e', R, T, X_c, Z_c alone (Theorem 2.1, then (3), (4) and the angle between "
                            f"the offsets of P and P' from the axis) at {len(points)} admissible points: largest error "
                            f"{mpmath.nstr(worst, 3)} at 50 digits. The paper states the claim but prints no formula for θ.")


MODEL_DEFINITION = ("A definition of the camera model (Tsai's, whose calibration software [4] the paper uses; not in the "
                    "seeds): checked against eqaudit.models.camera, the engine's statement of that model, on which every "
                    "later claim is judged. The confirmation says the display states that model (a flipped sign, a "
                    "swapped factor or a wrong power would not), not that the model is derived.")
MOTION_DEFINITION = ("A definition: the turntable's motion is the rotation R_θ about the axis through T_c, and the camera's "
                     "pose the rigid map C = R P + T; checked against the model's rigid motions, on which every later "
                     "claim is judged, not derived.")


CLAIMS = [
    claim("sensor", "Section 2, display 1", SECTION,
          r"\left[\begin{array}{c} x_b \\ y_b \end{array}\right] = \left[\begin{array}{c} \frac{s_x x_y}{d_x'} \\ \frac{y_y}{d_y} \end{array}\right] + \left[\begin{array}{c} c_x \\ c_y \end{array}\right].",
          "Matrix([xb, yb]) = Matrix([sx*xv/dx', yv/dy]) + Matrix([cx, cy])",
          lambda: Target(derived=_pixel_eq(), scene=s.SCENE_UNDEFINED),
          transcription="x_y and y_y are defined nowhere in the paper (garbled): read as the distorted coordinates "
                        "x_v, y_v that the sentence before announces. The reading 'x_y, y_y as printed' judges them "
                        "as free symbols (the scene draws them freely).",
          readings=(Reading("x_y, y_y as printed", "Matrix([xb, yb]) = Matrix([sx*xy/dx', yy/dy]) + Matrix([cx, cy])",
                            "the undefined x_y, y_y taken as symbols of their own"),),
          notes=MODEL_DEFINITION, try_latex_parser=False, seed_lines=(21, 23)),
]

for _i in (1, 2):
    CLAIMS += [
        claim(f"sensor.xv{_i}", "Section 2, display 2", SECTION,
              rf"x_{{v_{_i}}} = \frac{{x_{_i} d_x' - c_x}}{{s_x}}", "xv = (xb*dx' - cx)/sx",
              _sensor(lambda: sp.Eq(s.xv, s.inverse_pixel()[0])), seed_lines=(24 + 3 * _i, 24 + 3 * _i), finding=F_SENSOR,
              transcription=f"x_{_i} is the pixel coordinate x_b of image {_i}; the image index is dropped (one camera model).", try_latex_parser=False),
        claim(f"sensor.yv{_i}", "Section 2, display 2", SECTION, rf"y_{{v_{_i}}} = y_{_i} d_y - c_y", "yv = yb*dy - cy",
              _sensor(lambda: sp.Eq(s.yv, s.inverse_pixel()[1])), seed_lines=(25 + 3 * _i, 25 + 3 * _i), finding=F_SENSOR,
              transcription=f"y_{_i} is the pixel coordinate y_b of image {_i}; the image index is dropped (one camera model).", try_latex_parser=False),
    ]

CLAIMS += [
    claim("distortion", "Section 2, display 3", SECTION,
          r"\left[\begin{array}{c} x_v \\ y_v \end{array}\right] = \left[\begin{array}{c} x_u \\ y_u \end{array}\right] - \left[\begin{array}{c} D_x \\ D_y \end{array}\right]",
          "Matrix([xv, yv]) = Matrix([xu, yu]) - Matrix([Dx, Dy])",
          _sensor(lambda: sp.Eq(sp.Matrix([s.xv, s.yv]), sp.Matrix([s.xu, s.yu]) - sp.Matrix([s.xv, s.yv]) * radial_factor(s.xv, s.yv, s.k1, s.k2))),
          notes=MODEL_DEFINITION, try_latex_parser=False, seed_lines=(35, 35)),
    claim("distortion.D", "Section 2, display 4", SECTION,
          r"D_x = x_v(k_1r^2 + k_2r^4) \text{ and } D_y = y_v(k_1r^2 + k_2r^4), r = \sqrt{x_v^2 + y_v^2}",
          "Matrix([Dx, Dy]) = Matrix([xv*(k1*r^2 + k2*r^4), yv*(k1*r^2 + k2*r^4)]); r = sqrt(xv^2 + yv^2)",
          _sensor(lambda: sp.Eq(sp.Matrix([s.Dx, s.Dy]), sp.Matrix([s.xv, s.yv]) * radial_factor(s.xv, s.yv, s.k1, s.k2))),
          notes=MODEL_DEFINITION, try_latex_parser=False, seed_lines=(39, 43)),
    claim("undistort", "Section 2, display 5", SECTION,
          r"x_{u_1} = x_{v_1} + D_{x_1} \text{ and } y_{u_1} = y_{v_1} + D_{y_1}",
          "Matrix([xu, yu]) = Matrix([xv + Dx, yv + Dy])",
          _sensor(lambda: sp.Eq(sp.Matrix([s.xu, s.yu]), sp.Matrix([s.xv, s.yv]) * (1 + radial_factor(s.xv, s.yv, s.k1, s.k2)))),
          transcription="The image index is dropped (the same formula holds for both images).", notes=MODEL_DEFINITION,
          try_latex_parser=False, seed_lines=(51, 52)),
    claim("projection", "Section 2, display 6", SECTION, r"x_u = \frac{fX_k}{Z_k} \text{ and } y_u = \frac{fY_k}{Z_k}",
          "Matrix([xu1, yu1]) = Matrix([f*Xk/Zk, f*Yk/Zk])",
          _model(lambda: sp.Eq(sp.Matrix([d.xu1, d.yu1]), sp.Matrix([d.project_x(d.Xk, d.Zk), d.project_x(d.Yk, d.Zk)]))),
          notes=MODEL_DEFINITION, try_latex_parser=False, seed_lines=(59, 60)),
    claim("eq1", "(1)", SECTION,
          r"C = Z_k \begin{bmatrix} \frac{x_{u_1}}{f} \\ \frac{y_{u_1}}{f} \\ 1 \end{bmatrix} = Z_k \cdot E",
          f"{C1} = Zk*{E1}", _model(lambda: sp.Eq(sp.Matrix([d.Xk, d.Yk, d.Zk]), _camera_point(d.Zk, d.xu1, d.yu1))),
          transcription="The last member Z_k · E only names the vector (E = (x_{u_1}/f, y_{u_1}/f, 1)).",
          try_latex_parser=False, seed_lines=(64, 64)),
    claim("eq2", "(2)", SECTION,
          r"C' = Z'_k \begin{bmatrix} \frac{x_{u_2}}{f} \\ \frac{y_{u_2}}{f} \\ 1 \end{bmatrix} = Z'_k \cdot E'.",
          f"{C2} = Zk'*{E2}", _model(lambda: sp.Eq(sp.Matrix([d.Xkp, d.Ykp, d.Zkp]), _camera_point(d.Zkp, d.xu2, d.yu2))),
          transcription="The last member Z'_k · E' only names the vector (E' = (x_{u_2}/f, y_{u_2}/f, 1)).",
          try_latex_parser=False, seed_lines=(67, 67)),
    claim("extrinsics", "Section 2, display 9", SECTION, r"C = R \cdot P + T \text{ and } C' = R \cdot P' + T.",
          f"Matrix([{C1}, {C2}]) = Matrix([{R_}*{P1} + {T}, {R_}*{P2} + {T}])",
          _model(lambda: sp.Eq(sp.Matrix([d.Xk, d.Yk, d.Zk, d.Xkp, d.Ykp, d.Zkp]),
                               sp.Matrix([d.R * sp.Matrix([d.Xw, d.Yw, d.Zw]) + d.T, d.R * sp.Matrix([d.Xwp, d.Ywp, d.Zwp]) + d.T]))),
          notes=MOTION_DEFINITION, try_latex_parser=False, seed_lines=(75, 76)),
    claim("eq3", "(3)", SECTION, r"P = R^{-1}(Z_k \cdot E - T) = R^T(Z_k \cdot E - T)",
          f"{P1} = {RT}*(Zk*{E1} - {T})",
          _model(lambda: sp.Eq(sp.Matrix([d.Xw, d.Yw, d.Zw]), _inverse_extrinsics(d.Zk * sp.Matrix([d.xu1 / d.f, d.yu1 / d.f, 1])))),
          transcription="The chain's last member; its middle member R^{-1}(Z_k E - T) is what the derivation computes "
                        "(R inverted as a general matrix, its adjugate over its determinant), so the proof of the last "
                        "member covers R^{-1} = R^T for the rotation R.", try_latex_parser=False, seed_lines=(80, 80)),
    claim("eq4", "(4)", SECTION, r"P' = R^{-1}(Z'_k \cdot E' - T) = R^T(Z'_k \cdot E' - T).",
          f"{P2} = {RT}*(Zk'*{E2} - {T})",
          _model(lambda: sp.Eq(sp.Matrix([d.Xwp, d.Ywp, d.Zwp]), _inverse_extrinsics(d.Zkp * sp.Matrix([d.xu2 / d.f, d.yu2 / d.f, 1])))),
          transcription="The chain's last member; the middle R^{-1}(Z'_k E' - T) is the derivation's, as for (3).",
          try_latex_parser=False, seed_lines=(83, 83)),
    claim("axis", "Section 2, the axis through T_c", SECTION,
          "If the dynamic stereo system satisfies assumption 1, the rotation axis is across the point T_c = (X_c, 0, Z_c)",
          None, lambda: PropertyTarget(check=_axis_meets_the_floor), seed_lines=(87, 87)),
    claim("Rtheta", "Section 2, R_θ", SECTION,
          r"R_{\theta} = \left[ \begin{array}{ccc} \cos \theta & 0 & \sin \theta \\ 0 & 1 & 0 \\ -\sin \theta & 0 & \cos \theta \end{array} \right].",
          RTH, _model(d.turntable_rotation),
          hypotheses=("Assumption 1: the rotation axis is parallel to the Y axis of the world coordinate system",),
          notes="Derived as the right-handed rotation by θ about the Y axis from Rodrigues' formula.", try_latex_parser=False, seed_lines=(91, 91)),
    claim("rotation", "Section 2, P' = T_c + R_θ (P − T_c)", SECTION, r"P' = T_c + R_{\theta} \cdot (P - T_c).",
          f"{P2} = {TC} + {RTH}*({P1} - {TC})",
          _model(lambda: sp.Eq(sp.Matrix([d.Xwp, d.Ywp, d.Zwp]), d.Tc + d.turntable_rotation() * (sp.Matrix([d.Xw, d.Yw, d.Zw]) - d.Tc))),
          hypotheses=("Assumption 1", "the axis passes through T_c = (X_c, 0, Z_c)"), notes=MOTION_DEFINITION,
          try_latex_parser=False, seed_lines=(95, 95)),
    claim("eq5", "(5)", SECTION, r"R^T \cdot (Z_k' \cdot E' - T) = T_c + R_\theta \cdot (R^T \cdot (Z_k \cdot E - T) - T_c).(5)",
          f"{RT}*(Zk'*{E2} - {T}) = {TC} + {RTH}*({RT}*(Zk*{E1} - {T}) - {TC})",
          _model(lambda: sp.Eq(d.world_point(d.Zkp, d.Ep), d.Tc + d.turntable_rotation() * (d.world_point(d.Zk, d.E) - d.Tc))),
          try_latex_parser=False, seed_lines=(99, 99)),
    claim("angle", "Section 2, θ from one correspondence", SECTION,
          r"it is known that in general the rotation angle \theta can be determined from one pair of corresponding "
          r"projections of the same surface point [5]. … We will prove that the rotation angle is unnecessary to be known.",
          None, lambda: PropertyTarget(check=_angle_from_one_correspondence), seed_lines=(101, 101)),
    claim("theorem2.1", "Theorem 2.1", SECTION,
          r"Z_k = \frac{2[-(a_1b_1 + a_3b_3) + k'(a'_1b_1 + a'_3b_3)]}{(a_1^2 + a_3^2) - k'^2(a'_1^2 + a'_3^2)}",
          "Zk = 2*(-(a1*b1 + a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^2) - k'^2*(a1'^2 + a3'^2))",
          _model(lambda: sp.Eq(d.Zk, d.depth()[0])),
          hypotheses=("Z_k != 0", "Z'_k != 0", "a'_2 != 0", "a'_1 + a'_3 - k'^2(a''_1 + a''_3) != 0 (as printed)"), seed_lines=(105, 105), try_latex_parser=False),
    claim("theorem2.1.Zk'", "Theorem 2.1", SECTION, r"Z'_k = k' Z_k", "Zk' = k'*Zk",
          _model(lambda: sp.Eq(d.Zkp, sp.solve(d.height_equation(), d.Zkp)[0]), definitions={d.kp: d.a2 / d.a2p}), seed_lines=(109, 109)),
    claim("theorem2.1.hyp1", "Theorem 2.1, hypothesis 1", SECTION, r"Z_k \neq 0", "Zk", _hyp("Z_k"),
          notes="Compared with the factor the proof divides the quadratic in Z_k by (its other root, Z_k = 0, is the camera centre).",
          try_latex_parser=False, seed_lines=(103, 103)),
    claim("theorem2.1.hyp2", "Theorem 2.1, hypothesis 2", SECTION, r"Z'_k \neq 0", None,
          lambda: PropertyTarget(check=_zprime_holds), seed_lines=(103, 103)),
    claim("theorem2.1.hyp3", "Theorem 2.1, hypothesis 3", SECTION, r"a'_2 \neq 0", "a2'", _hyp("a'_2"),
          notes="Compared with the denominator of k' = a_2/a'_2 from (27).", try_latex_parser=False, seed_lines=(103, 103)),
    claim("theorem2.1.hyp4", "Theorem 2.1, hypothesis 4", SECTION, r"a'_1 + a'_3 - k'^2(a''_1 + a''_3) \neq 0",
          "a1' + a3' - k'^2*(a1'^2 + a3'^2)",
          lambda: Target(derived=d.depth_divisors()["leading"], scene=d.SCENE_UNDEFINED, defined_up_to="scale"),
          transcription="a''_1, a''_3 are defined nowhere in the paper (garbled): read as a'_1^2, a'_3^2, the second "
                        "prime standing for an exponent 2. The legible a'_1 + a'_3 is judged as printed, which is not the "
                        "divisor of the proof. The reading 'Appendix A' reads every prime that stands for an exponent 2 "
                        "as one, as the proof states the condition (lzk.hyp3.used): a_1^2 + a_3^2 - k'^2(a_1'^2 + "
                        "a_3'^2) != 0; the reading 'a'' as printed' takes a''_1, a''_3 as symbols of their own.",
          readings=(Reading("Appendix A", "a1^2 + a3^2 - k'^2*(a1'^2 + a3'^2)",
                            "every prime of the printed condition that stands for an exponent 2 read as one, as the "
                            "proof in Appendix A states the condition"),
                    Reading("a'' as printed", "a1' + a3' - k'^2*(a1'' + a3'')",
                            "the undefined a''_1, a''_3 taken as symbols of their own (the scene draws them freely)")),
          finding=F_HYP4, try_latex_parser=False, seed_lines=(103, 103)),
    claim("def.e", "Theorem 2.1, e", SECTION,
          r"e_1 = \frac{x_{u_1}}{f}, e_2 = \frac{y_{u_1}}{f}, e_1' = \frac{x_{u_2}}{f}, e_2' = \frac{y_{u_2}}{f}",
          "Matrix([e1, e2, e1', e2']) = Matrix([xu1/f, yu1/f, xu2/f, yu2/f])",
          _model(lambda: sp.Eq(sp.Matrix([d.e1, d.e2, d.e1p, d.e2p]), sp.Matrix([d.Xk / d.Zk, d.Yk / d.Zk, d.Xkp / d.Zkp, d.Ykp / d.Zkp]))),
          notes="The model's E is C / Z_k (from (1)).", try_latex_parser=False, seed_lines=(114, 118)),
    claim("def.a", "Theorem 2.1, a", SECTION,
          r"a_1 = r_1e_1 + r_4e_2 + r_7, a_2 = r_2e_1 + r_5e_2 + r_8, a_3 = r_3e_1 + r_6e_2 + r_9",
          "Matrix([a1, a2, a3]) = Matrix([r1*e1 + r4*e2 + r7, r2*e1 + r5*e2 + r8, r3*e1 + r6*e2 + r9])",
          _model(lambda: sp.Eq(d.a, d.ray_direction(d.E))), notes="a is R^T E, the world direction of the first ray per unit depth.",
          try_latex_parser=False, seed_lines=(120, 123)),
    claim("def.a'", "Theorem 2.1, a'", SECTION,
          r"a'_1 = r_1e'_1 + r_4e'_2 + r_7, a_2' = r_2 e_1' + r_5 e_2' + r_8, a_3' = r_3 e_1' + r_6 e_2' + r_9",
          "Matrix([a1', a2', a3']) = Matrix([r1*e1' + r4*e2' + r7, r2*e1' + r5*e2' + r8, r3*e1' + r6*e2' + r9])",
          _model(lambda: sp.Eq(d.ap, d.ray_direction(d.Ep))), try_latex_parser=False, seed_lines=(124, 126)),
]

for _i, (_latex, _formula) in enumerate([
        (r"b_1 = b_1' = -(r_1T_x + r_4T_y + r_7T_z + X_c)", "b1 = -(r1*Tx + r4*Ty + r7*Tz + Xc)"),
        (r"b_2 = b_2' = -(r_2T_x + r_5T_y + r_8T_z + 0)", "b2 = -(r2*Tx + r5*Ty + r8*Tz + 0)"),
        (r"b_3 = b_3' = -(r_3T_x + r_6T_y + r_8T_z + Z_c)", "b3 = -(r3*Tx + r6*Ty + r8*Tz + Zc)")]):
    CLAIMS.append(claim(f"def.b{_i + 1}", f"Theorem 2.1, b_{_i + 1}", SECTION, _latex, _formula,
                        (lambda i: _model(lambda: sp.Eq(d.b[i], d.ray_offset()[i])))(_i),
                        seed_lines=(128 + 2 * _i, 128 + 2 * _i), finding=F_B3 if _i == 2 else None,
                        notes="b is -R^T T - T_c: the camera centre relative to the axis point."))

CLAIMS += [
    claim("def.b'", "Theorem 2.1, b = b'", SECTION, r"b_1 = b_1', b_2 = b_2', b_3 = b_3'", "Matrix([b1', b2', b3']) = Matrix([b1, b2, b3])",
          _model(lambda: sp.Eq(d.bp, d.ray_offset())), notes="Both views see the point from the same camera, so the offsets agree.",
          try_latex_parser=False, seed_lines=(128, 132)),
    claim("def.k'", "Theorem 2.1, k'", SECTION, r"k' = \frac{a_2}{a_2'} \text{ provided that } a_{2}' \neq 0", "k' = a2/a2'",
          _model(lambda: sp.Eq(d.kp, sp.solve(d.height_equation(), d.Zkp)[0] / d.Zk)),
          notes="The model value of k' is Z'_k / Z_k, the role it plays in Z'_k = k' Z_k.", try_latex_parser=False, seed_lines=(136, 140)),
]
