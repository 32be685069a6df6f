"""Random admissible scenes of Part I's model (general affine, rigid small-angle, pure translation).

Each scene draws exact rationals for the free parameters (motion, plane, focal length,
an image point) and maps them through the model of :mod:`eqaudit.models.planar` to a value for every
symbol a Part I claim may use.
"""
from __future__ import annotations

import random
from functools import lru_cache

import sympy as sp

from eqaudit import Scene, rational, symbols
from eqaudit.models import planar as model
from eqaudit.derivations.th1 import elimination as p
from eqaudit.models.planar import F, X, Y, pa, pb, pc

z, Xp, Yp = symbols("z X' Y'")
D = symbols("d_0 d_1 d_2 d_3 d_4 d_5 d_6")
PLANE = (pa, pb, pc)
DELTA = (p.dx, p.dy, p.dz)


def _plane_and_camera(rng: random.Random) -> dict:
    """A plane in front of the camera (c > 0 dominant), a focal length and an image point."""
    return {pa: rational(rng, -0.5, 0.5), pb: rational(rng, -0.5, 0.5), pc: rational(rng, 0.4, 1.5),
            F: rational(rng, 0.5, 2), X: rational(rng, -0.5, 0.5), Y: rational(rng, -0.5, 0.5)}


@lru_cache(maxsize=None)
def general() -> Scene:
    M, delta = p.B, sp.Matrix(DELTA)
    x1 = model.backproject_on_plane()
    Xv, Yv = model.moved_image_point(M, delta)
    values = {s: s for s in (*p.B, *DELTA, *PLANE, F, X, Y)}
    values.update({z: x1[2], Xp: Xv, Yp: Yv})
    values.update(dict(zip(p.A, p.pure_parameters_general())))
    depth2 = (M * x1 + delta)[2]

    def draw(rng):
        while True:
            pt = _plane_and_camera(rng)
            pt.update({b: rational(rng, -0.4, 0.4) + (1 if i % 4 == 0 else 0) for i, b in enumerate(p.B)})
            pt.update({d: rational(rng, -1, 1) for d in DELTA})
            if x1[2].xreplace(pt) > 0 and depth2.xreplace(pt) > 0:
                return pt
    return Scene("th1.general", (*p.B, *DELTA, *PLANE, F, X, Y), values, draw,
                 hypotheses=("the point is in front of the camera at t1 and t2 (z > 0, z' > 0)",))


def rigid_values(pure: tuple[sp.Expr, ...], phis) -> dict:
    """Claim-symbol values of a rigid scene whose pure parameters are ``pure`` (in the scene's params)."""
    values = {s: s for s in (*DELTA, *PLANE, F)}
    values.update({f: sp.sympify(v) for f, v in zip(p.phi, phis)})
    values.update(dict(zip(p.A, pure)))
    values.update({p.app: pa * p.dz, p.bpp: pb * p.dz, p.cbar: pc * p.dz, p.dxpp: p.dx / p.dz, p.dypp: p.dy / p.dz})
    by_a = dict(zip(p.A, pure))
    values.update({k: v.xreplace(by_a) for k, v in p.H_DEFINITIONS.items()})
    return values


@lru_cache(maxsize=None)
def rigid() -> Scene:
    """Rigid motion with the rotation to first order (B = I + R), the model of (12)-(17)."""
    values = rigid_values(p.pure_parameters_rigid(), p.phi)
    _, coeffs = p.sextic_h()
    hv = {k: values[k] for k in p.H_DEFINITIONS}
    values.update({d: c.xreplace(hv) for d, c in zip(D, coeffs)})

    def draw(rng):
        while True:
            pt = _plane_and_camera(rng)
            del pt[X], pt[Y]
            pt.update({f: rational(rng, -0.2, 0.2) for f in p.phi})
            pt.update({p.dx: rational(rng, -1, 1), p.dy: rational(rng, -1, 1),
                       p.dz: rational(rng, 0.2, 1) * rng.choice((-1, 1))})
            if 1 + pt[pc] * pt[p.dz] > sp.Rational(1, 5) and abs(pt[p.phi[2]]) > sp.Rational(1, 100):
                return pt
    return Scene("th1.rigid", (*p.phi, *DELTA, *PLANE, F), values, draw,
                 hypotheses=("rotation to first order: B = I + R, |φ_i| <= 0.2",
                             "Δz != 0, 1 + cΔz > 0 (the patch stays in front of the camera)", "c > 0"))


@lru_cache(maxsize=None)
def translation() -> Scene:
    """Pure translation (φ = 0): the special case printed as (18)."""
    zero = {f: 0 for f in p.phi}
    values = rigid_values(tuple(e.xreplace(zero) for e in p.pure_parameters_rigid()), (0, 0, 0))
    for k in p.H_DEFINITIONS:   # (18) is in a1..a8 and F only: no abbreviation of (16) may enter a repair
        del values[k]

    def draw(rng):
        while True:
            pt = _plane_and_camera(rng)
            del pt[X], pt[Y]
            pt.update({p.dx: rational(rng, -1, 1), p.dy: rational(rng, -1, 1),
                       p.dz: rational(rng, 0.2, 1) * rng.choice((-1, 1))})
            if 1 + pt[pc] * pt[p.dz] > sp.Rational(1, 5) and abs(pt[p.dx]) > sp.Rational(1, 20) \
                    and abs(pt[p.dy]) > sp.Rational(1, 20):
                return pt
    return Scene("th1.translation", (*DELTA, *PLANE, F), values, draw,
                 hypotheses=("φ = 0 (no rotation)", "Δx, Δy, Δz != 0, 1 + cΔz > 0", "c > 0"))


x, y, zp, xp, yp = symbols("x y z' x' y'")


@lru_cache(maxsize=None)
def projection() -> Scene:
    """Object points in front of the camera at t1 and t2 and their images by the model's projection (eq. (1))."""
    values = {s: s for s in (x, y, z, xp, yp, zp, F)}
    (values[X], values[Y]), (values[Xp], values[Yp]) = model.project(sp.Matrix([x, y, z])), \
        model.project(sp.Matrix([xp, yp, zp]))

    def draw(rng):
        return {x: rational(rng, -1, 1), y: rational(rng, -1, 1), z: rational(rng, 1, 5),
                xp: rational(rng, -1, 1), yp: rational(rng, -1, 1), zp: rational(rng, 1, 5), F: rational(rng, 0.5, 2)}
    return Scene("th1.projection", (x, y, z, xp, yp, zp, F), values, draw,
                 hypotheses=("the point is in front of the camera at t1 and t2 (z > 0, z' > 0)",))
