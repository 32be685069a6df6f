"""Section 3: the rotation angle from one correspondence, in the model of [5].

Model ([5], Klette, Mehren, Rodehorst 1995, as used by the seed): the turntable axis is
the vertical (third) coordinate axis; the camera centre is at ``-c``; the surface point
lies on the first viewing ray at ``z1 a - c`` and on the second at ``z2 b - c``, and the
rotation by θ about the vertical axis takes the second position onto the first (the
sense of [5]'s left-handed frame).  Everything below is derived from that model.
"""
from __future__ import annotations

import random
from functools import lru_cache

import sympy as sp

from eqaudit import Scene, algebra, rational, symbols
from eqaudit.formula import RealCbrt
from eqaudit.judges.root_formula import F, depressed
from eqaudit.models.rigid import half_angle

a1, a2, a3, b1, b2, b3, c1, c2, c3 = symbols("a_1 a_2 a_3 b_1 b_2 b_3 c_1 c_2 c_3")
z1, z2, theta, x = symbols(r"z_1 z_2 \theta x")
# free parameters of a scene: the point at time 2 (q), the camera (c), the depths, tan(θ/2)
q1, q2, q3, s1, s2, t = symbols("q_1 q_2 q_3 s_1 s_2 t")
a, b, c = sp.Matrix([a1, a2, a3]), sp.Matrix([b1, b2, b3]), sp.Matrix([c1, c2, c3])


def rotation_vertical(angle) -> sp.Matrix:
    """Rotation by ``angle`` about the vertical (third) axis."""
    return sp.Matrix([[sp.cos(angle), -sp.sin(angle), 0], [sp.sin(angle), sp.cos(angle), 0], [0, 0, 1]])


def model_equations() -> list[sp.Eq]:
    """The model, componentwise: ``z1 a - c = R(θ) (z2 b - c)`` -- what (6)-(8) must be."""
    lhs, rhs = z1 * a - c, rotation_vertical(theta) * (z2 * b - c)
    return [sp.Eq(lhs[i], sp.expand(rhs[i])) for i in range(3)]


@lru_cache(maxsize=None)
def z2_from_height() -> sp.Expr:
    """z2 from the third (height) equation: rotation about the vertical axis keeps heights."""
    eq = model_equations()[2]
    return algebra.solve_linear(eq.lhs - eq.rhs, z2)


@lru_cache(maxsize=None)
def z1_from(component: int) -> sp.Expr:
    """z1 from equation ``component`` (0 or 1) after eliminating z2 -- what (10), (11) must be."""
    eq = model_equations()[component]
    res = (eq.lhs - eq.rhs).subs(z2, z2_from_height())
    return sp.factor(algebra.solve_linear(res, z1))


@lru_cache(maxsize=None)
def angle_polynomial() -> sp.Expr:
    """The polynomial in x = tan(θ/2) whose roots are the angles consistent with both equations.

    z1 is eliminated from the two horizontal equations (the resultant a0 b1 - b0 a1 of the two
    linear polynomials a0 z1 + b0, a1 z1 + b1), then cos θ, sin θ are replaced by the half-angle parametrisation
    and the denominators cleared.  The factor x (θ = 0: no rotation, z1 = 0 is the
    camera centre) and the content in the coefficient ring (a constant in x) are
    divided out; nothing else is assumed about the form.
    """
    e0, e1 = model_equations()[:2]
    r0 = sp.expand((e0.lhs - e0.rhs).subs(z2, z2_from_height()) * b3)
    r1 = sp.expand((e1.lhs - e1.rhs).subs(z2, z2_from_height()) * b3)
    (a0, b0), (a1, b1) = (sp.Poly(r, z1).all_coeffs() for r in (r0, r1))
    res = a0 * b1 - b0 * a1
    cs, sn = half_angle(x)
    num = sp.numer(sp.together(res.subs({sp.cos(theta): cs, sp.sin(theta): sn})))
    poly = sp.Poly(sp.expand(num), x)
    quotient, remainder = sp.div(poly, sp.Poly(x, x))
    assert remainder.is_zero, "x = 0 is always a root of the eliminant"
    _, primitive = quotient.primitive()
    return sp.expand(primitive.as_expr())


@lru_cache(maxsize=None)
def tan_half_angle() -> sp.Expr:
    """The simplest closed form: x = tan(θ/2) from the one factor that carries the physical root."""
    _, factors = sp.factor_list(angle_polynomial(), x)
    linear = [f for f, _ in factors if sp.degree(f, x) == 1]
    assert len(linear) == 1, factors
    return sp.factor(sp.solve(linear[0], x)[0])


def cardano_as_printed() -> sp.Expr:
    """(19)'s root read as the seed sets it, ∓B/2 inside the square roots, in the monic coefficients f, g, h."""
    A, B = depressed()
    disc = B**2 / 4 + A**3 / 27
    return RealCbrt(sp.sqrt(disc - B / 2)) - RealCbrt(sp.sqrt(disc + B / 2)) - F / 3


def _draw(rng: random.Random) -> dict:
    while True:
        p = {q1: rational(rng, -2, 2), q2: rational(rng, -2, 2), q3: rational(rng, -1, 1),
             c1: rational(rng, -3, 3), c2: rational(rng, 2, 6), c3: rational(rng, -1, 1),
             s1: rational(rng, 1, 3), s2: rational(rng, 1, 3), t: rational(rng, -1.5, 1.5)}
        b3v = (p[q3] + p[c3]) / p[s2]
        if abs(p[t]) > sp.Rational(1, 50) and abs(b3v) > sp.Rational(1, 20):
            return p


def _scene() -> Scene:
    cs, sn = half_angle(t)
    R = sp.Matrix([[cs, -sn, 0], [sn, cs, 0], [0, 0, 1]])
    Q2 = sp.Matrix([q1, q2, q3])
    Q1 = R * Q2
    values = {c1: c1, c2: c2, c3: c3, z1: s1, z2: s2, x: t, theta: 2 * sp.atan(t)}
    values.update({ai: (Q1[i] + c[i]) / s1 for i, ai in enumerate((a1, a2, a3))})
    values.update({bi: (Q2[i] + c[i]) / s2 for i, bi in enumerate((b1, b2, b3))})
    return Scene("lzk.section3", (q1, q2, q3, c1, c2, c3, s1, s2, t), values, _draw,
                 hypotheses=("[5]'s set-up: the turntable axis is the vertical (third) axis, z1 a - c = R(θ)(z2 b - c)",
                             "z1 > 0 and z2 > 0 (the point is in front of the camera in both views)",
                             "b3 != 0 (the second ray is not horizontal)", "0 < |θ| < 2·atan(1.5)"))


SCENE = _scene()
