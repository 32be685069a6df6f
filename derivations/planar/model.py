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
