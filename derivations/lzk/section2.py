"""Section 2 and Appendix A: the turntable model and the depth of Theorem 2.1.

Model: world -> camera ``C = R P + T`` (R a rotation); central projection at focal
length f, so ``C = Z_k E`` with ``E = (x_u/f, y_u/f, 1)``; the turntable rotates the
point by θ about the axis parallel to the world Y axis through ``T_c = (X_c, 0, Z_c)``
(Assumption 1), right-handed: ``P' = T_c + R_θ (P - T_c)``, R_θ from Rodrigues' formula.
The rotation is parametrised by a quaternion and θ by tan(θ/2), so every model
substitution is rational.
"""
from __future__ import annotations

import random
from functools import lru_cache

import sympy as sp

from eqaudit import Scene, rational, symbols
from eqaudit.models.camera import project
from eqaudit.models.rigid import half_angle, quaternion_rotation, rodrigues

r = symbols(" ".join(f"r_{i}" for i in range(1, 10)))
Tx, Ty, Tz, Xc, Zc, f, theta = symbols(r"T_x T_y T_z X_c Z_c f \theta")
e1, e2, e1p, e2p = symbols("e_1 e_2 e'_1 e'_2")
a1, a2, a3, a1p, a2p, a3p = symbols("a_1 a_2 a_3 a'_1 a'_2 a'_3")
b1, b2, b3, b1p, b2p, b3p = symbols("b_1 b_2 b_3 b'_1 b'_2 b'_3")
kp, Zk, Zkp, Xk, Yk, Xkp, Ykp = symbols("k' Z_k Z'_k X_k Y_k X'_k Y'_k")
xu1, yu1, xu2, yu2 = symbols("x_{u_1} y_{u_1} x_{u_2} y_{u_2}")
Xw, Yw, Zw, Xwp, Ywp, Zwp = symbols("X_w Y_w Z_w X'_w Y'_w Z'_w")

R = sp.Matrix(3, 3, r)
T = sp.Matrix([Tx, Ty, Tz])
Tc = sp.Matrix([Xc, 0, Zc])
E, Ep = sp.Matrix([e1, e2, 1]), sp.Matrix([e1p, e2p, 1])
a, ap = sp.Matrix([a1, a2, a3]), sp.Matrix([a1p, a2p, a3p])
b, bp = sp.Matrix([b1, b2, b3]), sp.Matrix([b1p, b2p, b3p])


def turntable_rotation(angle=theta) -> sp.Matrix:
    """R_θ: right-handed rotation by ``angle`` about the world Y axis (Rodrigues)."""
    return rodrigues(sp.Matrix([0, 1, 0]), angle)


def project_x(coordinate, depth, focal=f) -> sp.Expr:
    """One image coordinate of the central projection: f X / Z (the same for Y)."""
    return project(coordinate, coordinate, depth, focal)[0]


def world_point(depth, ray) -> sp.Matrix:
    """P from its camera depth and normalised ray: ``R^T (Z E - T)`` (C = R P + T inverted for a rotation)."""
    return R.T * (depth * ray - T)


def ray_direction(ray) -> sp.Matrix:
    """The world direction per unit depth, ``R^T E``: what a (a') abbreviates."""
    return R.T * ray


def ray_offset() -> sp.Matrix:
    """``-R^T T - T_c``: the camera centre relative to the axis point; what b (= b') abbreviates."""
    return -R.T * T - Tc


def rigidity() -> sp.Matrix:
    """Eq. (20) from the model: ``R^T(Z'_k E' - T) - T_c - R_θ (R^T(Z_k E - T) - T_c)`` (= 0)."""
    return world_point(Zkp, Ep) - Tc - turntable_rotation() * (world_point(Zk, E) - Tc)


def rigidity_abbreviated() -> sp.Matrix:
    """Eq. (20) in the paper's abbreviations: ``a' Z'_k + b' - R_θ (a Z_k + b)`` (= 0)."""
    return ap * Zkp + bp - turntable_rotation() * (a * Zk + b)


@lru_cache(maxsize=None)
def height_equation() -> sp.Eq:
    """The Y row of (20) with b'_2 = b_2: a rotation about a vertical axis keeps heights -- eq. (27)."""
    row = sp.expand(rigidity_abbreviated()[1].subs(b2p, b2))
    assert sp.expand(row - (a2p * Zkp - a2 * Zk)) == 0, row
    return sp.Eq(a2 * Zk, a2p * Zkp)


@lru_cache(maxsize=None)
def distance_equation() -> sp.Eq:
    """Eq. (33): θ eliminated from the X and Z rows of (20) with cos²θ + sin²θ = 1.

    The two rows are linear in (cos θ, sin θ); solving them and substituting into the
    circle equation leaves the statement that the horizontal distance to the axis is kept.
    """
    cs, sn = sp.symbols("c s", real=True)
    rows = rigidity_abbreviated().subs({sp.cos(theta): cs, sp.sin(theta): sn, b1p: b1, b3p: b3})
    sol = sp.solve([rows[0], rows[2]], [cs, sn], dict=True)[0]
    num = sp.numer(sp.cancel(sp.together(sol[cs] ** 2 + sol[sn] ** 2 - 1)))
    lhs = sp.expand((a1p * Zkp + b1) ** 2 + (a3p * Zkp + b3) ** 2 - b1 ** 2 - b3 ** 2)
    rhs = sp.expand((a1 * Zk + b1) ** 2 + (a3 * Zk + b3) ** 2 - b1 ** 2 - b3 ** 2)
    assert sp.expand(num - (lhs - rhs)) == 0 or sp.expand(num + (lhs - rhs)) == 0, "elimination mismatch"
    return sp.Eq(lhs, rhs)


@lru_cache(maxsize=None)
def depth_quadratic() -> sp.Expr:
    """(33) with Z'_k = k' Z_k from (27): a quadratic in Z_k with the root Z_k = 0."""
    eq = distance_equation()
    return sp.collect(sp.expand((eq.lhs - eq.rhs).subs(Zkp, kp * Zk)), Zk)


@lru_cache(maxsize=None)
def depth() -> tuple[sp.Expr, sp.Expr]:
    """(Z_k, Z'_k) of Theorem 2.1, derived: the non-zero root of :func:`depth_quadratic`."""
    _, factors = sp.factor_list(depth_quadratic(), Zk)
    linear = [g for g, _ in factors if sp.degree(g, Zk) == 1 and g != Zk]
    assert len(linear) == 1, factors
    z = sp.solve(linear[0], Zk)[0]
    return z, kp * z


def depth_divisors() -> dict[str, sp.Expr]:
    """What the derivation divides by: each is a hypothesis the theorem needs."""
    quad = sp.Poly(depth_quadratic(), Zk)
    return {"Z_k": Zk, "a'_2": sp.denom(sp.solve(height_equation(), Zkp)[0]), "leading": quad.coeff_monomial(Zk**2)}


def rotation_angle() -> sp.Expr:
    """θ from P and P' (Section 2's claim that θ need not be known): the angle that maps
    the horizontal offset of P from the axis onto that of P'."""
    u, v = sp.Matrix([Xw, Yw, Zw]) - Tc, sp.Matrix([Xwp, Ywp, Zwp]) - Tc
    # R_θ maps (x, z) -> (c x + s z, -s x + c z): x v_x + z v_z = c |u|², z v_x - x v_z = s |u|²
    return sp.atan2(u[2] * v[0] - u[0] * v[2], u[0] * v[0] + u[2] * v[2])


# ---------------------------------------------------------------- the scene
q0, q1, q2, q3, t, Px, Py, Pz = symbols("q_0 q_1 q_2 q_3 t P_x P_y P_z")


def _forward(p: dict) -> dict:
    """Every claim symbol from the scene parameters (the forward model)."""
    Rm = quaternion_rotation(p[q0], p[q1], p[q2], p[q3])
    Tv = sp.Matrix([p[Tx], p[Ty], p[Tz]])
    Tcv = sp.Matrix([p[Xc], 0, p[Zc]])
    cs, sn = half_angle(p[t])
    Rth = sp.Matrix([[cs, 0, sn], [0, 1, 0], [-sn, 0, cs]])
    P = sp.Matrix([p[Px], p[Py], p[Pz]])
    P2 = Tcv + Rth * (P - Tcv)
    C, C2 = Rm * P + Tv, Rm * P2 + Tv
    Ev, Epv = C / C[2], C2 / C2[2]
    out = {ri: Rm[i] for i, ri in enumerate(r)}
    out.update({Xk: C[0], Yk: C[1], Zk: C[2], Xkp: C2[0], Ykp: C2[1], Zkp: C2[2]})
    out.update({e1: Ev[0], e2: Ev[1], e1p: Epv[0], e2p: Epv[1], kp: C2[2] / C[2]})
    xu = project(C[0], C[1], C[2], p[f]) + project(C2[0], C2[1], C2[2], p[f])
    out.update(dict(zip((xu1, yu1, xu2, yu2), xu)))
    A, Ap, B = Rm.T * Ev, Rm.T * Epv, -Rm.T * Tv - Tcv
    out.update(dict(zip((a1, a2, a3), A)) | dict(zip((a1p, a2p, a3p), Ap)))
    out.update(dict(zip((b1, b2, b3), B)) | dict(zip((b1p, b2p, b3p), B)))
    out.update(dict(zip((Xw, Yw, Zw), P)) | dict(zip((Xwp, Ywp, Zwp), P2)))
    return out


def _draw(rng: random.Random) -> dict:
    """A camera looking at the turntable, a point in front of it in both views."""
    while True:
        p = {q0: rational(rng, 0.5, 1.5), q1: rational(rng, -0.3, 0.3), q2: rational(rng, -0.3, 0.3),
             q3: rational(rng, -0.3, 0.3), Tx: rational(rng, -1, 1), Ty: rational(rng, -1, 1),
             Tz: rational(rng, 3, 6), Xc: rational(rng, -0.5, 0.5), Zc: rational(rng, -0.5, 0.5),
             Px: rational(rng, -1, 1), Py: rational(rng, -1, 1), Pz: rational(rng, -1, 1),
             t: rational(rng, -0.8, 0.8), f: rational(rng, 0.5, 2)}
        if _admissible(p):
            return p


def _admissible(p: dict) -> bool:
    """The scene's hypotheses at a parameter point: in front in both views, |θ| not tiny, a'_2 != 0."""
    v = _forward({q: p[q] for q in (q0, q1, q2, q3, Tx, Ty, Tz, Xc, Zc, Px, Py, Pz, t, f)})
    return bool(v[Zk] > 1 and v[Zkp] > 1 and abs(p[t]) > sp.Rational(1, 20) and abs(v[a2p]) > sp.Rational(1, 50))


def _scene() -> Scene:
    params = (q0, q1, q2, q3, Tx, Ty, Tz, Xc, Zc, Px, Py, Pz, t, f)
    values = _forward({s: s for s in params})
    values.update({Tx: Tx, Ty: Ty, Tz: Tz, Xc: Xc, Zc: Zc, f: f, theta: 2 * sp.atan(t)})
    return Scene("lzk.section2", params, values, _draw,
                 hypotheses=("Assumption 1: the turntable axis is parallel to the world Y axis, through T_c = (X_c, 0, Z_c)",
                             "R is a rotation (quaternion-parametrised)",
                             "the point is in front of the camera in both views (Z_k > 1, Z'_k > 1)",
                             "0 < |θ| <= 2·atan(0.8)", "a'_2 != 0"), admissible=_admissible)


SCENE = _scene()


# printed in the seed and defined nowhere in the paper: a''_1, a''_3 (Theorem 2.1's last condition), Z'_1 ((21))
a1pp, a3pp, Z1p = symbols("a''_1 a''_3 Z'_1")
UNDEFINED = (a1pp, a3pp, Z1p)


def _draw_undefined(rng: random.Random) -> dict:
    """A point of :data:`SCENE` with the undefined symbols drawn freely (nothing in the paper fixes them)."""
    return {**_draw(rng), **{u: rational(rng, -2, 2) for u in UNDEFINED}}


def _scene_undefined() -> Scene:
    return Scene("lzk.section2.undefined", SCENE.params + UNDEFINED, {**SCENE.values, **{u: u for u in UNDEFINED}},
                 _draw_undefined, hypotheses=SCENE.hypotheses + ("a''_1, a''_3, Z'_1 are never defined: any values",),
                 admissible=_admissible)


SCENE_UNDEFINED = _scene_undefined()
