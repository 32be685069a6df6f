"""Tsai's camera model as used by the turntable paper (its reference [4]).

pixel (x_b, y_b) <- distorted sensor coordinates (x_v, y_v) <- undistorted (x_u, y_u) <- camera
point (X_k, Y_k, Z_k).  Tsai's model is stated in the forward direction for the pixel
mapping (x_b = s_x x_v / d'_x + c_x, y_b = y_v / d_y + c_y) and defines the radial
distortion from the distorted coordinates: x_u = x_v (1 + k_1 r^2 + k_2 r^4), r^2 = x_v^2 + y_v^2.
"""
from __future__ import annotations

import sympy as sp


def pixel(xv, yv, sx, dxp, dy, cx, cy) -> tuple[sp.Expr, sp.Expr]:
    """Pixel coordinates of a distorted sensor point (Tsai's forward mapping)."""
    return sx * xv / dxp + cx, yv / dy + cy


def pixel_to_distorted(xb, yb, sx, dxp, dy, cx, cy) -> tuple[sp.Expr, sp.Expr]:
    """The inverse of :func:`pixel`, solved from it (not assumed)."""
    xv, yv = sp.symbols("x_v y_v", real=True)
    px, py = pixel(xv, yv, sx, dxp, dy, cx, cy)
    sol = sp.solve([sp.Eq(px, xb), sp.Eq(py, yb)], [xv, yv], dict=True)[0]
    return sp.factor(sol[xv]), sp.factor(sol[yv])


def radial_factor(xv, yv, k1, k2) -> sp.Expr:
    """k_1 r^2 + k_2 r^4 with r^2 = x_v^2 + y_v^2 (so that x_u = x_v (1 + factor))."""
    r2 = xv**2 + yv**2
    return k1 * r2 + k2 * r2**2


def undistort(xv, yv, k1, k2) -> tuple[sp.Expr, sp.Expr]:
    """Undistorted image coordinates of a distorted sensor point."""
    g = radial_factor(xv, yv, k1, k2)
    return xv * (1 + g), yv * (1 + g)


def project(Xk, Yk, Zk, f) -> tuple[sp.Expr, sp.Expr]:
    """Central projection onto the image plane at focal length f."""
    return f * Xk / Zk, f * Yk / Zk
