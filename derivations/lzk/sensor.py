"""Section 2, first displays: pixel -> distorted -> undistorted image coordinates (Tsai's model)."""
from __future__ import annotations

import random

import sympy as sp

from eqaudit import Scene, rational, symbols
from eqaudit.models.camera import pixel, pixel_to_distorted, radial_factor, undistort

xb, yb, xv, yv, xu, yu = symbols("x_b y_b x_v y_v x_u y_u")
sx, dxp, dy, cx, cy, k1, k2 = symbols("s_x d'_x d_y c_x c_y k_1 k_2")
Dx, Dy, rr = symbols("D_x D_y r")
xy, yy = symbols("x_y y_y")  # printed in the sensor display and defined nowhere in the paper


def _draw(rng: random.Random) -> dict:
    return {xv: rational(rng, -1, 1), yv: rational(rng, -1, 1), k1: rational(rng, -0.3, 0.3),
            k2: rational(rng, -0.1, 0.1), sx: rational(rng, 0.9, 1.1), dxp: rational(rng, 0.005, 0.02),
            dy: rational(rng, 0.005, 0.02), cx: rational(rng, 200, 400), cy: rational(rng, 150, 300)}


def _scene() -> Scene:
    params = (xv, yv, k1, k2, sx, dxp, dy, cx, cy)
    values = {s: s for s in params}
    px, py = pixel(xv, yv, sx, dxp, dy, cx, cy)
    ux, uy = undistort(xv, yv, k1, k2)
    g = radial_factor(xv, yv, k1, k2)
    values.update({xb: px, yb: py, xu: ux, yu: uy, Dx: xv * g, Dy: yv * g, rr: sp.sqrt(xv**2 + yv**2)})
    return Scene("lzk.sensor", params, values, _draw,
                 hypotheses=("s_x, d'_x, d_y > 0", "|x_v|, |y_v| <= 1 (sensor units)"))


SCENE = _scene()


def inverse_pixel() -> tuple[sp.Expr, sp.Expr]:
    """(x_v, y_v) from the pixel (x_b, y_b), solved from the forward mapping."""
    return pixel_to_distorted(xb, yb, sx, dxp, dy, cx, cy)


def _draw_undefined(rng: random.Random) -> dict:
    """A point of :data:`SCENE` with x_y, y_y drawn freely (nothing in the paper fixes them)."""
    return {**_draw(rng), xy: rational(rng, -1, 1), yy: rational(rng, -1, 1)}


SCENE_UNDEFINED = Scene("lzk.sensor.undefined", SCENE.params + (xy, yy), {**SCENE.values, xy: xy, yy: yy}, _draw_undefined,
                        hypotheses=SCENE.hypotheses + ("x_y, y_y are never defined: any values",))
