"""Rotations with rational parametrisations, so that model substitutions stay rational."""
from __future__ import annotations

import sympy as sp


def quaternion_rotation(q0, q1, q2, q3) -> sp.Matrix:
    """The rotation of the (not necessarily unit) quaternion q0 + q1 i + q2 j + q3 k.

    Rational in q; orthogonal with determinant +1 for every q != 0.
    """
    n = q0**2 + q1**2 + q2**2 + q3**2
    return sp.Matrix([
        [q0**2 + q1**2 - q2**2 - q3**2, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)],
        [2 * (q1 * q2 + q0 * q3), q0**2 - q1**2 + q2**2 - q3**2, 2 * (q2 * q3 - q0 * q1)],
        [2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), q0**2 - q1**2 - q2**2 + q3**2],
    ]) / n


def rodrigues(axis: sp.Matrix, theta: sp.Expr) -> sp.Matrix:
    """Right-handed rotation by ``theta`` about the unit vector ``axis`` (Rodrigues' formula)."""
    n = sp.Matrix(axis)
    K = sp.Matrix([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return sp.eye(3) + sp.sin(theta) * K + (1 - sp.cos(theta)) * K * K


def half_angle(t: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """(cos θ, sin θ) for t = tan(θ/2): the rational parametrisation of the circle."""
    return (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)
