"""Section 3 of the turntable paper: 3D position from unknown angle, eqs. (6)-(19).

Derivations: :mod:`eqaudit.derivations.lzk.section3` (the model of [5]).
"""
from __future__ import annotations

import sympy as sp

from eqaudit import PolynomialTarget, PropertyTarget, Target
from eqaudit.judges.root_formula import audit_root_formula
from eqaudit.derivations.lzk import section3 as d

from .common import claim

SECTION = "3 3D Position from Unknown Angle"
COS, SIN = "cos(theta)", "sin(theta)"
N10, D10 = f"b3*(c1 - c1*{COS} + c2*{SIN})", f"(a1*b3 - a3*b1*{COS} + a3*b2*{SIN})"
N11, D11 = f"b3*(c2 - c1*{SIN} - c2*{COS})", f"(a2*b3 - a3*b1*{SIN} - a3*b2*{COS})"
CX, SX = "(1 - x^2)/(1 + x^2)", "2*x/(1 + x^2)"
L = "(c1*(a2*b3 + a3*b2) - c2*(a1*b3 + a3*b1))"
Z1_NOTE = ("As a formula for z_1 the factor b_3 of (12) is lost; the equation between the two fractions, "
           "which is all that (17)-(18) use, still holds because b_3 cancels.")


def _t(derived, **kw):
    return lambda: Target(derived=derived(), scene=d.SCENE, **kw)


def _z1(i):
    return _t(lambda: sp.Eq(d.z1, d.z1_from(i)))


def _ratio():
    return sp.Eq(d.z1_from(0) / d.b3, d.z1_from(1) / d.b3)


def _half_angle(fn):
    return _t(lambda: sp.Eq(fn(d.theta), sp.expand_trig(fn(2 * sp.atan(d.x)))))


def _eq9():
    eq = d.model_equations()[0]
    return sp.Eq(eq.lhs, eq.rhs.subs(d.z2, d.z2_from_height()))


def _eq17():
    """(13) with the half-angle forms of cos θ and sin θ (derived by SymPy from θ = 2 atan x)."""
    sub = {sp.cos(d.theta): sp.expand_trig(sp.cos(2 * sp.atan(d.x))), sp.sin(d.theta): sp.expand_trig(sp.sin(2 * sp.atan(d.x)))}
    return sp.Eq(_ratio().lhs.subs(sub), _ratio().rhs.subs(sub))


def _polynomial():
    return PolynomialTarget(
        poly=d.angle_polynomial(), var=d.x, scene=d.SCENE,
        spurious={"x**2 + 1": "x = ±i: the half-angle substitution's image of the circular points; no real root"},
        note="The eliminant also had the factor x (θ = 0: no rotation, z_1 = 0 the camera centre); it is divided out, "
             "as the paper does when it reduces (17) to a cubic.")


def _leading():
    return Target(derived=sp.Poly(d.angle_polynomial(), d.x).LC(), scene=d.SCENE, defined_up_to="scale")


CLAIMS = [
    claim("eq6", "(6)", SECTION, r"z_1a_1-c_1 = (z_2b_1-c_1)\cos\theta-(z_2b_2-c_2)\sin\theta",
          f"z1*a1 - c1 = (z2*b1 - c1)*{COS} - (z2*b2 - c2)*{SIN}", _t(lambda: d.model_equations()[0])),
    claim("eq7", "(7)", SECTION, r"z_1a_2-c_2 = (z_2b_1-c_1)\sin\theta+(z_2b_2-c_2)\cos\theta",
          f"z1*a2 - c2 = (z2*b1 - c1)*{SIN} + (z2*b2 - c2)*{COS}", _t(lambda: d.model_equations()[1])),
    claim("eq8", "(8)", SECTION, r"z_1 a_3 - c_3 = z_2 b_3 - c_3", "z1*a3 - c3 = z2*b3 - c3", _t(lambda: d.model_equations()[2])),
    claim("eq9", "(9)", SECTION,
          r"z_1a_1 - c_1 = z_1 (\frac{a_3}{b_3} b_1 \cos \theta - \frac{a_3}{b_3} b_2 \sin \theta) - c_1 \cos \theta + c_2 \sin \theta",
          f"z1*a1 - c1 = z1*(a3/b3*b1*{COS} - a3/b3*b2*{SIN}) - c1*{COS} + c2*{SIN}", _t(_eq9),
          notes="The middle member of (9), (z_1 a_3/b_3 b_1 - c_1) cos θ - (z_1 a_3/b_3 b_2 - c_2) sin θ, is the same "
                "expression before expansion."),
    claim("eq10.form1", "(10)", SECTION,
          r"z_{1} = \frac{c_{1} - c_{1} \cos \theta + c_{2} \sin \theta}{a_{1} - \frac{a_{3}}{b_{3}} b_{1} \cos \theta + \frac{a_{3}}{b_{3}} b_{2} \sin \theta}",
          f"z1 = (c1 - c1*{COS} + c2*{SIN})/(a1 - a3/b3*b1*{COS} + a3/b3*b2*{SIN})", _z1(0)),
    claim("eq10", "(10)", SECTION,
          r"z_1 = \frac{b_{3} (c_{1} - c_{1} \cos \theta + c_{2} \sin \theta)}{a_{1} b_{3} - a_{3} b_{1} \cos \theta + a_{3} b_{2} \sin \theta}",
          f"z1 = {N10}/{D10}", _z1(0)),
    claim("eq11", "(11)", SECTION, r"z_1 = \frac{b_3(c_2 - c_1\sin\theta - c_2\cos\theta)}{a_2b_3 - a_3b_1\sin\theta - a_3b_2\cos\theta}",
          f"z1 = {N11}/{D11}", _z1(1)),
    claim("eq12", "(12)", SECTION,
          r"\frac{b_{3} (c_{1} - c_{1} \cos \theta + c_{2} \sin \theta)}{a_{1} b_{3} - a_{3} b_{1} \cos \theta + a_{3} b_{2} \sin \theta} = \frac{b_{3}(c_{2} - c_{1}\sin\theta - c_{2}\cos\theta)}{a_{2}b_{3} - a_{3}b_{1}\sin\theta - a_{3}b_{2}\cos\theta}",
          f"{N10}/{D10} = {N11}/{D11}", _t(lambda: sp.Eq(d.z1_from(0), d.z1_from(1))),
          transcription="(12) prints z_1 = (10) = (11); the claim is the equation between the two right-hand sides."),
    claim("eq13", "(13)", SECTION,
          r"z_{1} = \frac{c_{1} - c_{1} \cos \theta + c_{2} \sin \theta}{a_{1}b_{3} - a_{3}b_{1} \cos \theta + a_{3}b_{2} \sin \theta}",
          f"z1 = (c1 - c1*{COS} + c2*{SIN})/{D10}", _z1(0), notes=Z1_NOTE),
    claim("eq13.ratio", "(13)", SECTION,
          r"\frac{c_{1} - c_{1} \cos \theta + c_{2} \sin \theta}{a_{1}b_{3} - a_{3}b_{1} \cos \theta + a_{3}b_{2} \sin \theta} = \frac{c_{2} - c_{1} \sin \theta - c_{2} \cos \theta}{a_{2}b_{3} - a_{3}b_{1} \sin \theta - a_{3}b_{2} \cos \theta}",
          f"(c1 - c1*{COS} + c2*{SIN})/{D10} = (c2 - c1*{SIN} - c2*{COS})/{D11}", _t(_ratio), notes=Z1_NOTE),
    claim("eq14", "(14)", SECTION, r"\sin \theta = \frac{2 \tan \frac{\theta}{2}}{1 + \tan^2 \frac{\theta}{2}} = \frac{2x}{1 + x^2}",
          "sin(theta) = 2*x/(1 + x^2)", _half_angle(sp.sin), try_latex_parser=False),
    claim("eq15", "(15)", SECTION, r"\cos\theta = \frac{1-x^2}{1+x^2}", "cos(theta) = (1 - x^2)/(1 + x^2)", _half_angle(sp.cos)),
    claim("eq16", "(16)", SECTION, r"x = \tan\frac{\theta}{2}", "x = tan(theta/2)",
          _t(lambda: sp.Eq(d.x, sp.tan(d.theta / 2), evaluate=False)), notes="The definition of x; the model draws x and sets θ = 2 atan x."),
    claim("eq17", "(17)", SECTION,
          r"z_{1} = \frac{c_{1} - c_{1} \frac{1 - x^{2}}{1 + x^{2}} + c_{2} \frac{2x}{1 + x^{2}}}{a_{1}b_{3} - a_{3}b_{1} \frac{1 - x^{2}}{1 + x^{2}} + a_{3}b_{2} \frac{2x}{1 + x^{2}}}",
          f"z1 = (c1 - c1*{CX} + c2*{SX})/(a1*b3 - a3*b1*{CX} + a3*b2*{SX})", _z1(0), notes=Z1_NOTE),
    claim("eq17.ratio", "(17)", SECTION,
          r"\frac{c_{1} - c_{1} \frac{1 - x^{2}}{1 + x^{2}} + c_{2} \frac{2x}{1 + x^{2}}}{a_{1}b_{3} - a_{3}b_{1} \frac{1 - x^{2}}{1 + x^{2}} + a_{3}b_{2} \frac{2x}{1 + x^{2}}} = \frac{c_{2} - c_{1} \frac{2x}{1 + x^{2}} - c_{2} \frac{1 - x^{2}}{1 + x^{2}}}{a_{2}b_{3} - a_{3}b_{1} \frac{2x}{1 + x^{2}} - a_{3}b_{2} \frac{1 - x^{2}}{1 + x^{2}}}",
          f"(c1 - c1*{CX} + c2*{SX})/(a1*b3 - a3*b1*{CX} + a3*b2*{SX}) = (c2 - c1*{SX} - c2*{CX})/(a2*b3 - a3*b1*{SX} - a3*b2*{CX})",
          _t(_eq17), notes=Z1_NOTE),
    claim("eq18", "(18)", SECTION,
          r"[c_{1}(a_{2}b_{3} + a_{3}b_{2}) - c_{2}(a_{1}b_{3} + a_{3}b_{1})]x^{3} +[-2a_{3}(b_{1}c_{1} - b_{2}c_{2}) + c_{2}(a_{2}b_{3} + a_{3}b_{2}) +c_{1}(a_{1}b_{3} + a_{3}b_{1})]x^{2} +[-2a_{3}(b_{1}c_{2} - b_{2}c_{1}) + c_{1}(a_{2}b_{3} - a_{3}b_{2}) -c_{2}(a_{1}b_{3} - a_{3}b_{1})]x +[c_{2}(a_{2}b_{3} - a_{3}b_{2}) + c_{1}(a_{1}b_{3} - a_{3}b_{1})] = 0",
          f"{L}*x^3 + (-2*a3*(b1*c1 - b2*c2) + c2*(a2*b3 + a3*b2) + c1*(a1*b3 + a3*b1))*x^2"
          " + (-2*a3*(b1*c2 - b2*c1) + c1*(a2*b3 - a3*b2) - c2*(a1*b3 - a3*b1))*x"
          " + (c2*(a2*b3 - a3*b2) + c1*(a1*b3 - a3*b1)) = 0", _polynomial),
    claim("eq18.leading", "(18), hypothesis", SECTION, r"c_1(a_2b_3 + a_3b_2) - c_2(a_1b_3 + a_3b_1) \neq 0", L, _leading,
          notes="Compared with the leading coefficient of the derived cubic; where it vanishes x = tan(θ/2) is infinite (θ = π) "
                "or the configuration is degenerate.", try_latex_parser=False),
    claim("eq19", "(19)", SECTION,
          r"x = \sqrt[3]{\sqrt{\frac{b^2}{4} + \frac{a^3}{27}} - \frac{b}{2}} - \sqrt[3]{\sqrt{\frac{b^2}{4} + \frac{a^3}{27}} + \frac{b}{2}} - \frac{f}{3}",
          "x = cbrt(sqrt(b^2/4 + a^3/27) - b/2) - cbrt(sqrt(b^2/4 + a^3/27) + b/2) - f/3"
          "; a = g - f^2/3; b = 2*f^3/27 - f*g/3 + h"
          f"; f = -2*a3*(b1*c1 - b2*c2)/{L} + c2*(a2*b3 + a3*b2)/{L} + c1*(a1*b3 + a3*b1)/{L}"
          f"; g = -2*a3*(b1*c2 - b2*c1)/{L} + c1*(a2*b3 - a3*b2)/{L} + -c2*(a1*b3 - a3*b1)/{L}"
          f"; h = (c2*(a2*b3 - a3*b2) + c1*(a1*b3 - a3*b1))/{L}",
          _t(lambda: sp.Eq(d.x, d.tan_half_angle())), hypotheses=("c_1(a_2b_3 + a_3b_2) - c_2(a_1b_3 + a_3b_1) != 0",),
          transcription="The definitions of a, b, f, g, h printed after (19) are part of the claim."),
    claim("eq19.cardano", "(19), root formula", SECTION,
          r"\text{(18) has a real root } x = \sqrt[3]{\sqrt{\frac{b^2}{4} + \frac{a^3}{27}} - \frac{b}{2}} - \sqrt[3]{\sqrt{\frac{b^2}{4} + \frac{a^3}{27}} + \frac{b}{2}} - \frac{f}{3}",
          None, lambda: PropertyTarget(check=lambda: audit_root_formula(d.angle_polynomial(), d.x, d.SCENE))),
    claim("theta", "θ = 2 arctan x", SECTION, r"\theta = 2 \arctan x.", "theta = 2*atan(x)",
          _t(lambda: sp.Eq(d.theta, 2 * sp.atan(d.tan_half_angle()))),
          notes="θ ∈ (−π, π); θ = ±π is x = ∞, where the leading coefficient of the cubic vanishes."),
    claim("ref5.eq29", "[5], eq. (29)", SECTION,
          r"\text{[5] discusses in section ``World Position for Unknown Rotation'' a straightforward solution. However, equation (29) of calculating rotation } \theta \text{ is incorrect.}",
          None, lambda: PropertyTarget(
              missing="eq. (29) of [5] (Klette, Mehren, Rodehorst, Real-Time Imaging 1 (1995) 127-138) is not in the seeds",
              check_target="lzk.theta",
              note=r"$\theta = 2\arctan\left(" + sp.latex(d.tan_half_angle()) + r"\right)$")),
]
