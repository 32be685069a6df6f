"""Part II (Tsai, Huang, Zhu, "... II: Singular Value Decomposition"), from the model.

Everything here starts from :mod:`eqaudit.models.planar`: a point ``x`` of the plane ``n . x = 1``
(``n = (a, b, c)``) moves rigidly, ``x' = R x + Δ``.  On the plane ``Δ = Δ (n . x)``, so
``x' = H x`` with ``H = R + Δ n^T`` (Part II (10)); the image map is the homography
``H`` read in image coordinates, and the pure parameters are ``A = H / H_33``,
``k = H_33`` (Part II (6)-(9)).

The solutions of Theorems I-III are derived in the frames of the SVD
``A = U Λ V^T`` (λ1 >= λ2 >= λ3 >= 0, ``s = det U det V``).  Write ``D = kΛ``,
``R' = U^T R V``, ``n' = V^T n / w``, ``Δ' = w U^T Δ``; then (9) reads ``D = R' + Δ' n'^T``.
On every vector ``v ⊥ n'`` it says ``R' v = D v``: the orthogonal ``R'`` and ``D``
agree on the plane ``n'^⊥``, so the quadratic form ``D^2 - I`` vanishes on that plane
(this is the paper's "circular section of the ellipsoid (18)").  A diagonal form vanishes
on a plane only if its middle entry is zero and the plane is one of the two planes on
which the other two entries cancel: ``k = 1/λ2`` (with ``k > 0``), ``n' ∝ (δ, 0, 1)``,
``δ^2 = (λ1^2 - λ2^2)/(λ2^2 - λ3^2)``.  The rest of ``R'`` follows from orthogonality:
``R'(a × b) = s (R'a) × (R'b)``, applied to two vectors ``a, b`` of the plane, gives
``R' n'``, and then ``Δ' = (D n' - R' n') / |n'|^2`` and ``R' = D - Δ' n'^T``.
"""
from __future__ import annotations

import random
from functools import lru_cache

import sympy as sp

from eqaudit import Scene, rational, symbols
from eqaudit.models.rigid import half_angle, rodrigues
from eqaudit.models import planar as model
from eqaudit.models.planar import pa, pb, pc, X, Y

n1, n2, n3, theta, k = symbols(r"n_1 n_2 n_3 \theta k")
dx, dy, dz = symbols(r"\Delta_x \Delta_y \Delta_z")
a_ = symbols("a_1 a_2 a_3 a_4 a_5 a_6 a_7 a_8")
Xp, Yp = symbols("X' Y'")
x, y, z, xp, yp, zp = symbols("x y z x' y' z'")
lam = symbols(r"\lambda_1 \lambda_2 \lambda_3")
s, w, delta, alpha, beta = symbols(r"s w \delta \alpha \beta")
U = sp.Matrix(3, 3, symbols(" ".join(f"U_{{{i}{j}}}" for i in (1, 2, 3) for j in (1, 2, 3))))
V = sp.Matrix(3, 3, symbols(" ".join(f"V_{{{i}{j}}}" for i in (1, 2, 3) for j in (1, 2, 3))))
Rs = sp.Matrix(3, 3, symbols(" ".join(f"R_{{{i}{j}}}" for i in (1, 2, 3) for j in (1, 2, 3))))
delta_n = sp.Matrix(symbols(r"\Delta_x' \Delta_y' \Delta_z'"))   # translation in the SVD frame
xn = sp.Matrix(symbols("x_n y_n z_n"))
xnp = sp.Matrix(symbols("x'_n y'_n z'_n"))
T = sp.Matrix([dx, dy, dz])
N = model.plane()
E2 = sp.Matrix([0, 1, 0])


def rotation() -> sp.Matrix:
    """The rotation (5): Rodrigues' formula about the unit axis (n1, n2, n3) by θ."""
    return rodrigues(sp.Matrix([n1, n2, n3]), theta)


def homography(R: sp.Matrix | None = None, t: sp.Matrix | None = None, n: sp.Matrix | None = None) -> sp.Matrix:
    """H with x' = H x for the plane points: the Jacobian of R x + Δ (n . x) (Part II (10))."""
    R = rotation() if R is None else R
    t = T if t is None else t
    n = N if n is None else n
    p = sp.Matrix([x, y, z])
    return (R * p + t * (n.T * p)[0]).jacobian(p)


def A_matrix(R: sp.Matrix | None = None, t: sp.Matrix | None = None, n: sp.Matrix | None = None) -> sp.Matrix:
    """The matrix A of the pure parameters (Part II (7)): H normalised to A_33 = 1.

    ``k A = R + Δ (a b c)`` (9) with ``k = H_33 = n3^2 + (1 - n3^2) cos θ + c Δz`` (the
    paper's k, the (3,3) entry of (5) plus c Δz).
    """
    H = homography(R, t, n)
    return H / H[2, 2]


def k_value(R=None, t=None, n=None) -> sp.Expr:
    """k of Part II (9): the (3, 3) entry of R + Δ n^T."""
    return homography(R, t, n)[2, 2]


def pure_parameters(R=None, t=None, n=None) -> dict:
    """a_1 ... a_8 (Part II (6)) as derived from the model: the entries of A in row order."""
    A = A_matrix(R, t, n)
    return {a_[i]: A[i // 3, i % 3] for i in range(8)}


def image_map(Xi=X, Yi=Y, R=None, t=None, n=None):
    """(X', Y') of the image point (Xi, Yi) after the motion, F = 1 (Part II (1) must be this)."""
    R = rotation() if R is None else R
    t = T if t is None else t
    return model.moved_image_point(R, t, Xi, Yi, N if n is None else n, 1)


# --- the SVD-frame solution (Theorems I-III) -------------------------------------------

def _cross(a: sp.Matrix, b: sp.Matrix) -> sp.Matrix:
    return a.cross(b)


def frame_solution(D: sp.Matrix, sign, nprime: sp.Matrix, j: int = 1):
    """(R', Δ') with D = R' + Δ' n'^T, R' orthogonal of determinant ``sign``.

    ``a = n' × e_j`` and ``b = n' × a`` span the plane n'^⊥ (e_j not parallel to n'), and
    ``a × b = |a|^2 n'``; orthogonality gives ``R' n' = sign (D a) × (D b) / |a|^2``, hence
    ``Δ' = (D n' - R' n') / |n'|^2`` and ``R' = D - Δ' n'^T``.  Valid when D^2 - I vanishes
    on n'^⊥ (otherwise no orthogonal R' exists).
    """
    e = sp.eye(3)[:, j]
    a = _cross(nprime, e)
    b = _cross(nprime, a)
    Rn = sign * _cross(D * a, D * b) / (a.T * a)[0]
    dprime = (D * nprime - Rn) / (nprime.T * nprime)[0]
    Rp = D - dprime * nprime.T
    return sp.simplify(Rp), sp.simplify(dprime)


def circular_section_k(l1=lam[0], l2=lam[1], l3=lam[2]):
    """The k > 0 for which det(k^2 Λ^2 - I) = 0: one of 1/λ1, 1/λ2, 1/λ3 (the form must be singular)."""
    kk = sp.Symbol("k", positive=True)
    return sorted(set(sp.solve(sp.prod([kk**2 * li**2 - 1 for li in (l1, l2, l3)]), kk)), key=sp.default_sort_key)


def circular_section_delta(l1=lam[0], l2=lam[1], l3=lam[2]):
    """δ^2 of the two planes n' = (δ, 0, 1) on which μ1^2 x^2 + μ3^2 z^2 - x^2 - z^2 = 0 (μ = λ/λ2).

    The plane n'^⊥ contains e2 and (1, 0, ζ) with (μ1^2 - 1) + (μ3^2 - 1) ζ^2 = 0; its
    normal (−ζ, 0, 1) gives δ = −ζ.
    """
    zeta = sp.Symbol("zeta", real=True)
    mu1, mu3 = l1 / l2, l3 / l2
    roots = sp.solve((mu1**2 - 1) + (mu3**2 - 1) * zeta**2, zeta)
    return sp.factor(roots[0] ** 2)


@lru_cache(maxsize=None)
def _frame_II():
    """R', Δ' for n' = (δ, 0, 1), D = diag(λ1, λ2, λ3)/λ2 and det R' = s (δ kept a symbol)."""
    D = sp.diag(lam[0] / lam[1], 1, lam[2] / lam[1])
    return frame_solution(D, s, sp.Matrix([delta, 0, 1]))


def theorem2_frame(l1=lam[0], l2=lam[1], l3=lam[2], sign=s, d=delta):
    """(R', Δ', n') of Theorem II in the SVD frame, δ a symbol with δ^2 given by (41)'s text."""
    Rp, dp = _frame_II()
    sub = {lam[0]: l1, lam[1]: l2, lam[2]: l3, s: sign, delta: d}
    return Rp.xreplace(sub), dp.xreplace(sub), sp.Matrix([d, 0, 1])


def _to_world(Rp, dp, nprime, Um=U, Vm=V, scale=w):
    return {"R": Um * Rp * Vm.T, "delta": Um * dp / scale, "normal": scale * Vm * nprime}


def theorem2_solutions(l1=lam[0], l2=lam[1], l3=lam[2], Um=U, Vm=V, sign=s, scale=w):
    """The two solutions of Theorem II (λ1 > λ2 > λ3), derived (see the module docstring).

    Returns a list of two dicts (δ > 0 and δ < 0) with ``R`` (the rotation, (57)),
    ``delta`` (the translation Δ = w^{-1} U Δ', (56)) and ``normal`` ((a, b, c) = w V n',
    (41)), with δ = ±((λ1^2-λ2^2)/(λ2^2-λ3^2))^{1/2} and k = 1/λ2.  Scale convention: w is
    the free scale of (a, b, c); Δ scales as 1/w (choose w > 0 for points in front of the
    camera at t1).  ``sign`` is s = det U det V.
    """
    d2 = circular_section_delta(l1, l2, l3)
    out = []
    for d in (sp.sqrt(d2), -sp.sqrt(d2)):
        Rp, dp, np_ = theorem2_frame(l1, l2, l3, sign, d)
        out.append(_to_world(Rp, dp, np_, Um, Vm, scale))
    return out


def theorem1_solution(l1=lam[0], l3=lam[2], Um=U, Vm=V, sign=s, scale=w):
    """The unique solution of Theorem I (λ1 = λ2 != λ3): n' = (0, 0, 1), k = 1/λ1.

    With D = diag(1, 1, λ3/λ1) the form D^2 - I vanishes only on the plane z_n = 0, so
    (a, b, c) = w V_3 (19); the frame solution gives Δ' = (0, 0, λ3/λ1 - s) (31), hence
    Δ = w^{-1}(λ3/λ1 - s) U_3 (32) and R = U diag(1, 1, s) V^T = λ1^{-1} A - (λ3/λ1 - s) U_3 V_3^T
    (33).  Scale convention as in :func:`theorem2_solutions`.
    """
    D = sp.diag(1, 1, l3 / l1)
    Rp, dp = frame_solution(D, sign, sp.Matrix([0, 0, 1]))
    return _to_world(Rp, dp, sp.Matrix([0, 0, 1]), Um, Vm, scale)


def theorem3_solution(Um=U, Vm=V, sign=s, m: sp.Matrix | None = None, scale=w):
    """Theorem III (λ1 = λ2 = λ3): D = I, so D^2 - I vanishes on every plane n'^⊥ = m^⊥.

    The frame solution gives R' = I - (1 - s) m m^T/|m|^2 and Δ' = (1 - s) m/|m|^2: for
    s = +1 (det A > 0) Δ = 0 and R = U V^T = λ1^{-1} A for every plane (the theorem); for
    s = -1 (det A < 0) R' is a reflection composed with ..., i.e. a family of motions with
    Δ = 2 U m/(w |m|^2) != 0, which the paper's statement misses.  ``m`` is the plane
    normal in the V frame (default: a symbol vector).
    """
    m = sp.Matrix(symbols("m_1 m_2 m_3")) if m is None else m
    j = 1 if (m[0] != 0 or m[2] != 0) else 0
    Rp, dp = frame_solution(sp.eye(3), sign, m, j)
    return _to_world(Rp, dp, m, Um, Vm, scale)


# --- the motion scene of (1)-(10) ---------------------------------------------------------

u1, u2, t_, pX, pY = symbols("u_1 u_2 t p_X p_Y")


def unit_axis(p, q) -> sp.Matrix:
    """A rational unit vector (inverse stereographic projection of (p, q))."""
    d = 1 + p**2 + q**2
    return sp.Matrix([2 * p / d, 2 * q / d, (1 - p**2 - q**2) / d])


def _motion_draw(rng: random.Random) -> dict:
    while True:
        p = {u1: rational(rng, -1, 1), u2: rational(rng, -1, 1), t_: rational(rng, -1, 1),
             pa: rational(rng, -0.3, 0.3), pb: rational(rng, -0.3, 0.3), pc: rational(rng, 0.2, 0.6),
             dx: rational(rng, -1, 1), dy: rational(rng, -1, 1), dz: rational(rng, -0.5, 1),
             X: rational(rng, -0.5, 0.5), Y: rational(rng, -0.5, 0.5)}
        vals = {s_: e.xreplace(p) for s_, e in _MOTION_CHECK.items()}
        if vals[z] > 0 and vals[zp] > sp.Rational(1, 10) and abs(vals[k]) > sp.Rational(1, 10):
            return p


def _motion_values() -> dict:
    ax = unit_axis(u1, u2)
    cs, sn = half_angle(t_)
    R = rodrigues(ax, theta).xreplace({sp.cos(theta): cs, sp.sin(theta): sn})
    p = model.backproject_on_plane(X, Y, N, 1)
    q = R * p + T
    vals = {n1: ax[0], n2: ax[1], n3: ax[2], theta: 2 * sp.atan(t_), pa: pa, pb: pb, pc: pc,
            dx: dx, dy: dy, dz: dz, X: X, Y: Y, x: p[0], y: p[1], z: p[2], xp: q[0], yp: q[1], zp: q[2],
            Xp: q[0] / q[2], Yp: q[1] / q[2], k: k_value(R)}
    vals.update(pure_parameters(R))
    vals.update({Rs[i]: R[i] for i in range(9)})
    return vals


_MOTION = _motion_values()
_MOTION_CHECK = {z: _MOTION[z], zp: _MOTION[zp], k: _MOTION[k]}
MOTION = Scene("th2.motion", (u1, u2, t_, pa, pb, pc, dx, dy, dz, X, Y), _MOTION, _motion_draw,
               hypotheses=("(n1, n2, n3) a unit axis, θ = 2 atan t with |t| <= 1",
                           "the plane a x + b y + c z = 1 and the point (X, Y) in front of the camera at t1 and t2 (z, z' > 0)",
                           "k != 0", "F = 1 (as the paper sets it)"))
