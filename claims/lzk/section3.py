"""Section 3 of the turntable paper: 3D position from unknown angle, eqs. (6)-(19).

Derivations: :mod:`eqaudit.derivations.lzk.section3` (the model of [5]).
"""
from __future__ import annotations

import mpmath
import sympy as sp

from eqaudit import Evidence, PolynomialTarget, PropertyTarget, Reading, Target, compare
from eqaudit.judges.root_formula import F, G, H, audit_root_formula, monic_coefficients
from eqaudit.numeric import NotReal, close, evaluate
from eqaudit.outcome import fmt, location
from eqaudit.derivations.lzk import section3 as d

from .common import claim
from .findings import F_EQ13, F_EQ18, F_RADICAL

SECTION = "3 3D Position from Unknown Angle"
COS, SIN = "cos(theta)", "sin(theta)"
N10, D10 = f"b3*(c1 - c1*{COS} + c2*{SIN})", f"(a1*b3 - a3*b1*{COS} + a3*b2*{SIN})"
N11, D11 = f"b3*(c2 - c1*{SIN} - c2*{COS})", f"(a2*b3 - a3*b1*{SIN} - a3*b2*{COS})"
CX, SX = "(1 - x^2)/(1 + x^2)", "2*x/(1 + x^2)"
L = "(c1*(a2*b3 + a3*b2) - c2*(a1*b3 + a3*b1))"
Z1_NOTE = ("As a formula for z_1 the factor b_3 of (12) is lost; the equation between the two fractions, "
           "which is all that (17)-(18) use, still holds because b_3 cancels.")


# (19) and the definitions after it, verbatim (seed lines 230-241)
EQ19 = [r"x = \sqrt[3]{\sqrt{\frac{b^2}{4} + \frac{a^3}{27} - \frac{b}{2}}} - \sqrt[3]{\sqrt{\frac{b^2}{4} + \frac{a^3}{27} + \frac{b}{2}}} - \frac{f}{3}",
        r"a = g - \frac{f^2}{3}", r"\quad b = \frac{2f^3}{27} - \frac{fg}{3} + h",
        r"f = \frac{-2a_3(b_1c_1 - b_2c_2)}{c_1(a_2b_3 + a_3b_2) - c_2(a_1b_3 + a_3b_1)} + \frac{c_2(a_2b_3 + a_3b_2)}{c_1(a_2b_3 + a_3b_2) - c_2(a_1b_3 + a_3b_1)} + \frac{c_1(a_1b_3 + a_3b_1)}{c_1(a_2b_3 + a_3b_2) - c_2(a_1b_3 + a_3b_1)}",
        r"g = \frac{-2a_3(b_1c_2 - b_2c_1)}{c_1(a_2b_3 + a_3b_2) - c_2(a_1b_3 + a_3b_1)} + \frac{c_1(a_2b_3 - a_3b_2)}{c_1(a_2b_3 + a_3b_2) - c_2(a_1b_3 + a_3b_1)} + \frac{-c_2(a_1b_3 - a_3b_1)}{c_1(a_2b_3 + a_3b_2) - c_2(a_1b_3 + a_3b_1)}",
        r"h = \frac{c_2(a_2b_3 - a_3b_2) + c_1(a_1b_3 - a_3b_1)}{c_1(a_2b_3 + a_3b_2) - c_2(a_1b_3 + a_3b_1)}"]
ROOT_PRINTED = "x = cbrt(sqrt(b^2/4 + a^3/27 - b/2)) - cbrt(sqrt(b^2/4 + a^3/27 + b/2)) - f/3"
ROOT_CARDANO = "x = cbrt(sqrt(b^2/4 + a^3/27) - b/2) - cbrt(sqrt(b^2/4 + a^3/27) + b/2) - f/3"
NO_REPAIR_19 = ("f, g, h are (18)'s coefficients over its leading one, so (18)'s repair (lzk.eq18) is theirs; with it "
                "(19), its roots closed before ∓b/2, agrees (tests/claims/test_lzk_findings.py)")
ABFGH = ("a = g - f^2/3; b = 2*f^3/27 - f*g/3 + h"
         f"; f = -2*a3*(b1*c1 - b2*c2)/{L} + c2*(a2*b3 + a3*b2)/{L} + c1*(a1*b3 + a3*b1)/{L}"
         f"; g = -2*a3*(b1*c2 - b2*c1)/{L} + c1*(a2*b3 - a3*b2)/{L} + -c2*(a1*b3 - a3*b1)/{L}"
         f"; h = (c2*(a2*b3 - a3*b2) + c1*(a1*b3 - a3*b1))/{L}")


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


def _printed_root(coefficients: dict):
    """(19)'s root as the seed sets it at the monic coefficients ``{f, g, h}`` (None where a root is not real)."""
    try:
        return evaluate(d.cardano_as_printed(), coefficients)
    except NotReal:
        return None


def _root_formula() -> Evidence:
    """(19)'s root formula on the derived cubic: as the seed sets it (∓b/2 inside the square roots), and as Cardano's."""
    cardano = audit_root_formula(d.angle_polynomial(), d.x, d.SCENE)
    coefficients = monic_coefficients(d.angle_polynomial(), d.x)
    points = d.SCENE.points(compare.POINTS, compare.DPS)
    with mpmath.workdps(compare.DPS):
        values = [_printed_root({**p, **{k: evaluate(v, p) for k, v in coefficients.items()}}) for p in points]
        bad = [i for i, v in enumerate(values) if v is None or not close(v, points[i][d.x], compare.DIGITS)]
        cube = _printed_root({F: 0, G: 0, H: -8})
    cex = None
    if bad:
        p = points[bad[0]]
        cex = {**location(d.SCENE, points, bad[0], {d.x}), "model": fmt(p[d.x]),
               "published": "not real" if values[bad[0]] is None else fmt(values[bad[0]])}
    return Evidence(
        holds=not bad, proved=False, derived=cardano.derived, counterexample=cex, assumptions=d.SCENE.hypotheses,
        details=f"As the seed sets it (∓b/2 inside the square roots) the formula misses the physical root at {len(bad)} of "
                f"{len(points)} admissible points (for x³ − 8 it gives {mpmath.nstr(cube, 4)}, not 2). With the roots "
                f"closed before ∓b/2 (Cardano's formula): {cardano.details}")


def _leading():
    return Target(derived=sp.Poly(d.angle_polynomial(), d.x).LC(), scene=d.SCENE, defined_up_to="scale")


SENSE = ("The model: the point z2 b at t2 rotated by θ about the third axis through c gives z1 a at t1. The sense of "
         "θ (counterclockwise) is the one (6)-(7) take from [5], not in the seeds; what is checked is that (6)-(8) are "
         "that rotation's components (one flipped sin θ, or cos and sin exchanged, would not be).")


CLAIMS = [
    claim("eq6", "(6)", SECTION, r"z_1a_1-c_1 = (z_2b_1-c_1)\cos\theta-(z_2b_2-c_2)\sin\theta",
          f"z1*a1 - c1 = (z2*b1 - c1)*{COS} - (z2*b2 - c2)*{SIN}", _t(lambda: d.model_equations()[0]), seed_lines=(146, 146),
          notes=SENSE),
    claim("eq7", "(7)", SECTION, r"z_1a_2-c_2 = (z_2b_1-c_1)\sin\theta+(z_2b_2-c_2)\cos\theta",
          f"z1*a2 - c2 = (z2*b1 - c1)*{SIN} + (z2*b2 - c2)*{COS}", _t(lambda: d.model_equations()[1]), seed_lines=(149, 149),
          notes=SENSE),
    claim("eq8", "(8)", SECTION, r"z_1 a_3 - c_3 = z_2 b_3 - c_3", "z1*a3 - c3 = z2*b3 - c3", _t(lambda: d.model_equations()[2]), seed_lines=(152, 152),
          notes=SENSE + " (8), the height along the axis, is kept by every rotation about it, whatever the sense."),
    claim("eq9", "(9)", SECTION,
          r"z_1a_1 - c_1 = (\frac{z_1 a_3}{b_3} b_1 - c_1) \cos \theta - (\frac{z_1 a_3}{b_3} b_2 - c_2) \sin \theta = z_1 (\frac{a_3}{b_3} b_1 \cos \theta - \frac{a_3}{b_3} b_2 \sin \theta) - c_1 \cos \theta + c_2 \sin \theta",
          f"z1*a1 - c1 = z1*(a3/b3*b1*{COS} - a3/b3*b2*{SIN}) - c1*{COS} + c2*{SIN}", _t(_eq9),
          transcription="The chain's first and last members; the middle member is lzk.eq9.middle.", seed_lines=(156, 159), try_latex_parser=False),
    claim("eq9.middle", "(9)", SECTION,
          r"z_1a_1 - c_1 = (\frac{z_1 a_3}{b_3} b_1 - c_1) \cos \theta - (\frac{z_1 a_3}{b_3} b_2 - c_2) \sin \theta",
          f"z1*a1 - c1 = (z1*a3/b3*b1 - c1)*{COS} - (z1*a3/b3*b2 - c2)*{SIN}", _t(_eq9), seed_lines=(156, 158), try_latex_parser=False),
    claim("eq10.form1", "(10)", SECTION,
          r"z_{1} = \frac{c_{1} - c_{1} \cos \theta + c_{2} \sin \theta}{a_{1} - \frac{a_{3}}{b_{3}} b_{1} \cos \theta + \frac{a_{3}}{b_{3}} b_{2} \sin \theta}",
          f"z1 = (c1 - c1*{COS} + c2*{SIN})/(a1 - a3/b3*b1*{COS} + a3/b3*b2*{SIN})", _z1(0), seed_lines=(165, 165)),
    claim("eq10", "(10)", SECTION,
          r"z_{1} = \frac{c_{1} - c_{1} \cos \theta + c_{2} \sin \theta}{a_{1} - \frac{a_{3}}{b_{3}} b_{1} \cos \theta + \frac{a_{3}}{b_{3}} b_{2} \sin \theta} = \frac{b_{3} (c_{1} - c_{1} \cos \theta + c_{2} \sin \theta)}{a_{1} b_{3} - a_{3} b_{1} \cos \theta + a_{3} b_{2} \sin \theta}",
          f"z1 = {N10}/{D10}", _z1(0), transcription="The chain's last member; its first is lzk.eq10.form1.", seed_lines=(165, 167), try_latex_parser=False),
    claim("eq11", "(11)", SECTION, r"z_1 = \frac{b_3(c_2 - c_1\sin\theta - c_2\cos\theta)}{a_2b_3 - a_3b_1\sin\theta - a_3b_2\cos\theta}",
          f"z1 = {N11}/{D11}", _z1(1), seed_lines=(172, 172), try_latex_parser=False),
    claim("eq12", "(12)", SECTION,
          r"\frac{b_{3} (c_{1} - c_{1} \cos \theta + c_{2} \sin \theta)}{a_{1} b_{3} - a_{3} b_{1} \cos \theta + a_{3} b_{2} \sin \theta} = \frac{b_{3}(c_{2} - c_{1}\sin\theta - c_{2}\cos\theta)}{a_{2}b_{3} - a_{3}b_{1}\sin\theta - a_{3}b_{2}\cos\theta}",
          f"{N10}/{D10} = {N11}/{D11}", _t(lambda: sp.Eq(d.z1_from(0), d.z1_from(1))),
          transcription="(12) prints z_1 = (10) = (11); the claim is the equation between the two right-hand sides.", seed_lines=(177, 179), try_latex_parser=False),
    claim("eq13", "(13)", SECTION,
          r"z_{1} = \frac{c_{1} - c_{1} \cos \theta + c_{2} \sin \theta}{a_{1}b_{3} - a_{3}b_{1} \cos \theta + a_{3}b_{2} \sin \theta}",
          f"z1 = (c1 - c1*{COS} + c2*{SIN})/{D10}", _z1(0), notes=Z1_NOTE, finding=F_EQ13, seed_lines=(184, 184)),
    claim("eq13.ratio", "(13)", SECTION,
          r"\frac{c_{1} - c_{1} \cos \theta + c_{2} \sin \theta}{a_{1}b_{3} - a_{3}b_{1} \cos \theta + a_{3}b_{2} \sin \theta} = \frac{c_{2} - c_{1} \sin \theta - c_{2} \cos \theta}{a_{2}b_{3} - a_{3}b_{1} \sin \theta - a_{3}b_{2} \cos \theta}",
          f"(c1 - c1*{COS} + c2*{SIN})/{D10} = (c2 - c1*{SIN} - c2*{COS})/{D11}", _t(_ratio), notes=Z1_NOTE, seed_lines=(184, 186)),
    claim("eq14", "(14)", SECTION, r"\sin \theta = \frac{2 \tan \frac{\theta}{2}}{1 + \tan^2 \frac{\theta}{2}} = \frac{2x}{1 + x^2}",
          "sin(theta) = 2*x/(1 + x^2)", _half_angle(sp.sin), try_latex_parser=False, seed_lines=(191, 191),
          transcription="The chain's last member; the middle one is the same with x = tan(θ/2) of (16)."),
    claim("eq15", "(15)", SECTION, r"\cos\theta = \frac{1-x^2}{1+x^2}", "cos(theta) = (1 - x^2)/(1 + x^2)", _half_angle(sp.cos), seed_lines=(195, 195)),
    claim("eq16", "(16)", SECTION, r"x = \tan\frac{\theta}{2}", "x = tan(theta/2)",
          _t(lambda: sp.Eq(d.x, sp.tan(d.theta / 2), evaluate=False)), notes="The definition of x; the model draws x and sets θ = 2 atan x.", seed_lines=(199, 199)),
    claim("eq17", "(17)", SECTION,
          r"z_{1} = \frac{c_{1} - c_{1} \frac{1 - x^{2}}{1 + x^{2}} + c_{2} \frac{2x}{1 + x^{2}}}{a_{1}b_{3} - a_{3}b_{1} \frac{1 - x^{2}}{1 + x^{2}} + a_{3}b_{2} \frac{2x}{1 + x^{2}}}",
          f"z1 = (c1 - c1*{CX} + c2*{SX})/(a1*b3 - a3*b1*{CX} + a3*b2*{SX})", _z1(0), notes=Z1_NOTE,
          inherited_from="lzk.eq13", seed_lines=(203, 203)),
    claim("eq17.ratio", "(17)", SECTION,
          r"\frac{c_{1} - c_{1} \frac{1 - x^{2}}{1 + x^{2}} + c_{2} \frac{2x}{1 + x^{2}}}{a_{1}b_{3} - a_{3}b_{1} \frac{1 - x^{2}}{1 + x^{2}} + a_{3}b_{2} \frac{2x}{1 + x^{2}}} = \frac{c_{2} - c_{1} \frac{2x}{1 + x^{2}} - c_{2} \frac{1 - x^{2}}{1 + x^{2}}}{a_{2}b_{3} - a_{3}b_{1} \frac{2x}{1 + x^{2}} - a_{3}b_{2} \frac{1 - x^{2}}{1 + x^{2}}}",
          f"(c1 - c1*{CX} + c2*{SX})/(a1*b3 - a3*b1*{CX} + a3*b2*{SX}) = (c2 - c1*{SX} - c2*{CX})/(a2*b3 - a3*b1*{SX} - a3*b2*{CX})",
          _t(_eq17), notes=Z1_NOTE, seed_lines=(203, 205)),
    claim("eq18", "(18)", SECTION,
          r"[c_{1}(a_{2}b_{3} + a_{3}b_{2}) - c_{2}(a_{1}b_{3} + a_{3}b_{1})]x^{3} +[-2a_{3}(b_{1}c_{1} - b_{2}c_{2}) + c_{2}(a_{2}b_{3} + a_{3}b_{2}) +c_{1}(a_{1}b_{3} + a_{3}b_{1})]x^{2} +[-2a_{3}(b_{1}c_{2} - b_{2}c_{1}) + c_{1}(a_{2}b_{3} - a_{3}b_{2}) -c_{2}(a_{1}b_{3} - a_{3}b_{1})]x +[c_{2}(a_{2}b_{3} - a_{3}b_{2}) + c_{1}(a_{1}b_{3} - a_{3}b_{1})] = 0",
          f"{L}*x^3 + (-2*a3*(b1*c1 - b2*c2) + c2*(a2*b3 + a3*b2) + c1*(a1*b3 + a3*b1))*x^2"
          " + (-2*a3*(b1*c2 - b2*c1) + c1*(a2*b3 - a3*b2) - c2*(a1*b3 - a3*b1))*x"
          " + (c2*(a2*b3 - a3*b2) + c1*(a1*b3 - a3*b1)) = 0", _polynomial, finding=F_EQ18, seed_lines=(211, 221), try_latex_parser=False),
    claim("eq18.leading", "(18), hypothesis", SECTION, r"c_1(a_2b_3 + a_3b_2) - c_2(a_1b_3 + a_3b_1) \neq 0", L, _leading,
          notes="Compared with the leading coefficient of the derived cubic; where it vanishes x = tan(θ/2) is infinite (θ = π) "
                "or the configuration is degenerate.", try_latex_parser=False, seed_lines=(226, 226)),
    claim("eq19", "(19)", SECTION, ", ".join(EQ19), f"{ROOT_CARDANO}; {ABFGH}",
          _t(lambda: sp.Eq(d.x, d.tan_half_angle()), no_repair=NO_REPAIR_19),
          hypotheses=("c_1(a_2b_3 + a_3b_2) - c_2(a_1b_3 + a_3b_1) != 0",), seed_lines=(230, 241),
          transcription="The square roots are closed before ∓b/2, as Cardano's formula has it: the seed closes them "
                        "after ∓b/2 (lzk.eq19.cardano), a further slip restored since the f of (18) already makes (19) "
                        "a discrepancy; the reading 'as the seed sets it' judges the roots as printed. The definitions "
                        "of a, b, f, g, h printed after (19) are part of the claim.",
          readings=(Reading("as the seed sets it", f"{ROOT_PRINTED}; {ABFGH}",
                            "the square roots closed after ∓b/2, as the seed sets them"),),
          inherited_from="lzk.eq18", try_latex_parser=False),
    claim("eq19.cardano", "(19), root formula", SECTION, "Then equation (18) has a real root (see [6], [7], [8]) " + EQ19[0],
          None, lambda: PropertyTarget(check=_root_formula), seed_lines=(228, 230), finding=F_RADICAL,
          transcription="Checked on the cubic derived from the model (so (18)'s sign error does not enter), as the seed "
                        "sets the roots and with them closed before ∓b/2 (Cardano's formula); the details give both."),
    claim("theta", "θ = 2 arctan x", SECTION, r"\theta = 2 \arctan x.", "theta = 2*atan(x)",
          _t(lambda: sp.Eq(d.theta, 2 * sp.atan(d.tan_half_angle()))),
          notes="θ ∈ (−π, π); θ = ±π is x = ∞, where the leading coefficient of the cubic vanishes.", seed_lines=(245, 245)),
    claim("ref5.eq29", "[5], eq. (29)", SECTION,
          r'[5] discusses in section "World Position for Unknown Rotation" a straightforward solution. However, equation '
          r"(29) of calculating rotation \theta is incorrect.",
          None, lambda: PropertyTarget(
              missing="eq. (29) of [5] (Klette, Mehren, Rodehorst, Real-Time Imaging 1 (1995) 127-138) is not in the seeds",
              check_target="lzk.theta",
              note=r"$\theta = 2\arctan\left(" + sp.latex(d.tan_half_angle()) + r"\right)$"), seed_lines=(144, 144)),
]
