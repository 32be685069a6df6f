"""The planar-patch model shared by Parts I-III, from first principles.

Object space (x, y, z) with the camera at the origin looking along +z; image plane at
distance F: an object point (x, y, z) projects to (X, Y) = (F x/z, F y/z) (Part I eq. (1)).
The patch lies on the plane a x + b y + c z = 1 at time t1.  Between t1 and t2 every point
moves by  x' = M x + Δ  with M = S + R in general (Part I eqs. (2)-(7)), M = R a rotation
in the rigid case.
"""
from __future__ import annotations

import sympy as sp

F = sp.Symbol("F", positive=True)
X, Y = sp.symbols("X Y", real=True)          # image coordinates at t1
pa, pb, pc = sp.symbols("a b c", real=True)  # plane a x + b y + c z = 1 at t1


def plane() -> sp.Matrix:
    """The plane's coefficient vector (a, b, c): points satisfy (a, b, c) . x = 1."""
    return sp.Matrix([pa, pb, pc])


def project(point: sp.Matrix, focal=F) -> tuple[sp.Expr, sp.Expr]:
    """Central projection with focal length ``focal`` (Part I eq. (1))."""
    return focal * point[0] / point[2], focal * point[1] / point[2]


def backproject_on_plane(Xi=X, Yi=Y, n: sp.Matrix | None = None, focal=F) -> sp.Matrix:
    """The object point on the plane ``n . x = 1`` that projects to image point (Xi, Yi)."""
    n = plane() if n is None else n
    ray = sp.Matrix([Xi / focal, Yi / focal, 1])
    z = 1 / (n.T * ray)[0]
    return ray * z


def moved_image_point(M: sp.Matrix, delta: sp.Matrix, Xi=X, Yi=Y, n: sp.Matrix | None = None, focal=F):
    """Image point at t2 of the plane point seen at (Xi, Yi) at t1, after x' = M x + Δ."""
    p = backproject_on_plane(Xi, Yi, n, focal)
    return project(M * p + delta, focal)


def homography(M: sp.Matrix, delta: sp.Matrix, n: sp.Matrix | None = None) -> sp.Matrix:
    """``M + Δ nᵀ``: on the plane ``n . x = 1`` the motion ``x' = M x + Δ`` is linear, ``x' = (M + Δ nᵀ) x``."""
    n = plane() if n is None else n
    return sp.Matrix(M) + sp.Matrix(delta) * n.T


def rotation_generator(phi) -> sp.Matrix:
    """The skew matrix R of the rotation vector φ = θ n (Part I eqs. (4), (5)): ``R x = φ × x``."""
    p1, p2, p3 = phi
    return sp.Matrix([[0, -p3, p2], [p3, 0, -p1], [-p2, p1, 0]])


def small_rotation(phi) -> sp.Matrix:
    """``I + R``: the rotation to first order in θ, as Part I uses it for the rigid case."""
    return sp.eye(3) + rotation_generator(phi)


def pure_parameters(M: sp.Matrix, delta: sp.Matrix, n: sp.Matrix | None = None, focal=F) -> list[sp.Expr]:
    """The eight coefficients of ``X' = (a1 X + a2 Y + a3)/(a7 X + a8 Y + 1)``, ``Y' = (a4 X + a5 Y + a6)/(...)``.

    Read off the model: the moved image point of :func:`moved_image_point` is reduced to
    a ratio of polynomials in (X, Y), both of degree one, the denominator's constant term
    is normalised to 1, and the coefficients are collected (Part I eqs. (10), (11)).
    """
    out = []
    for coord in moved_image_point(M, delta, X, Y, n, focal):
        num, den = sp.fraction(sp.cancel(sp.together(coord)))
        pn, pd = sp.Poly(num, X, Y), sp.Poly(den, X, Y)
        if pn.total_degree() > 1 or pd.total_degree() > 1:
            raise ValueError("the moved image point is not a linear-fractional function of (X, Y)")
        k = pd.coeff_monomial(1)
        out.append(([pn.coeff_monomial(X) / k, pn.coeff_monomial(Y) / k, pn.coeff_monomial(1) / k],
                    [pd.coeff_monomial(X) / k, pd.coeff_monomial(Y) / k]))
    (a123, a78), (a456, _) = out
    return [sp.cancel(e) for e in a123 + a456 + a78]
