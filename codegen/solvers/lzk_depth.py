"""Solver 1: turntable reconstruction from one correspondence (Li, Zang, Klette, Section 2).

Every step is taken from the derivation modules, in the order of Section 2:
pixel -> distorted sensor coordinates (:func:`sensor.inverse_pixel`), -> undistorted
(:func:`camera.undistort`), -> normalised ray E = (x_u/f, y_u/f, 1) (solved from
:func:`camera.project`), -> a, a', b (:func:`section2.ray_direction`, :func:`section2.ray_offset`),
-> k' from the height equation (27), -> Z_k, Z'_k of the corrected Theorem 2.1
(:func:`section2.depth`), -> P, P' (:func:`section2.world_point`), -> θ
(:func:`section2.rotation_angle`).
"""
from __future__ import annotations

import sympy as sp

from eqaudit.derivations.lzk import section2 as d
from eqaudit.derivations.lzk import sensor
from eqaudit.models import camera

from ..printing import magnitude, step
from ..spec import Solver

S2 = "eqaudit.derivations.lzk.section2"
CAMERA = {sensor.sx: "sx", sensor.dxp: "dxp", sensor.dy: "dy", sensor.cx: "cx", sensor.cy: "cy",
          sensor.k1: "k1", sensor.k2: "k2", d.f: "f"}
POSE = {**{ri: f"r{i + 1}" for i, ri in enumerate(d.r)}, d.Tx: "Tx", d.Ty: "Ty", d.Tz: "Tz",
        d.Xc: "Xc", d.Zc: "Zc"}
INPUTS = ("xb1", "yb1", "xb2", "yb2", *CAMERA.values(), *POSE.values())
VIEW_NAMES = {d.e1: "e1", d.e2: "e2", d.e1p: "e1p", d.e2p: "e2p", d.a1: "a1", d.a2: "a2", d.a3: "a3",
              d.a1p: "a1p", d.a2p: "a2p", d.a3p: "a3p", d.b1: "b1", d.b2: "b2", d.b3: "b3",
              d.b1p: "b1", d.b2p: "b2", d.b3p: "b3", d.kp: "kp"}


def _view(i: int) -> list:
    """Pixel (x_b{i}, y_b{i}) -> the normalised ray components of view i."""
    xv, yv = sensor.inverse_pixel()
    pix = {sensor.xb: f"xb{i}", sensor.yb: f"yb{i}", **CAMERA}
    v = sp.symbols("xv yv", real=True)
    xu, yu = camera.undistort(v[0], v[1], sensor.k1, sensor.k2)
    und = {v[0]: f"xv{i}", v[1]: f"yv{i}", **CAMERA}
    xu_s, yu_s, e1, e2 = sp.symbols("xu yu e1 e2", real=True)
    px, py = camera.project(e1, e2, 1, d.f)
    ray = sp.solve([px - xu_s, py - yu_s], [e1, e2], dict=True)[0]
    e = ("e1", "e2") if i == 1 else ("e1p", "e2p")
    return [step("eqaudit.derivations.lzk.sensor.inverse_pixel", (f"xv{i}", f"yv{i}"), (xv, yv), pix),
            step("eqaudit.models.camera.undistort", (f"xu{i}", f"yu{i}"), (xu, yu), und),
            step("eqaudit.models.camera.project (solved for E)", e, (ray[e1], ray[e2]),
                 {xu_s: f"xu{i}", yu_s: f"yu{i}", d.f: "f"})]


def blocks():
    names = {**POSE, **VIEW_NAMES}
    a, ap, b = d.ray_direction(d.E), d.ray_direction(d.Ep), d.ray_offset()
    kp = sp.solve(d.height_equation().subs(d.Zkp, d.kp * d.Zk), d.kp)[0]
    div = d.depth_divisors()
    zk, zkp = d.depth()
    P = d.world_point(d.Zk, d.E)
    Pp = d.world_point(d.Zkp, d.Ep)
    world = {**names, d.Zk: "Zk", d.Zkp: "Zkp"}
    xw = {d.Xw: "X", d.Yw: "Y", d.Zw: "Z", d.Xwp: "Xp", d.Ywp: "Yp", d.Zwp: "Zp", d.Xc: "Xc", d.Zc: "Zc"}
    th = d.rotation_angle()
    return {
        "rays": _view(1) + _view(2) + [
            step(f"{S2}.ray_direction", ("a1", "a2", "a3", "a1p", "a2p", "a3p"), (*a, *ap), names),
            step(f"{S2}.ray_offset (b_2 cancels in (27))", ("b1", "b3"), (b[0], b[2]), names),
            step(f"{S2}.depth_divisors (a'_2)", ("a2p_scale",), (magnitude(d.ap[1].subs(d.a2p, ap[1])),),
                 names)],
        "depth": [
            step(f"{S2}.height_equation (solved for k')", ("kp",), (kp,), names),
            step(f"{S2}.depth_divisors (leading)", ("lead", "lead_scale"),
                 (div["leading"], magnitude(div["leading"])), names),
            step(f"{S2}.depth", ("Zk", "Zkp"), (zk, zkp), names)],
        "world": [
            step(f"{S2}.world_point", ("X", "Y", "Z", "Xp", "Yp", "Zp"), (*P, *Pp), world),
            step(f"{S2}.rotation_angle", ("sin_part", "cos_part", "arm_scale"),
                 (*th.args, magnitude(th.args[0]) + magnitude(th.args[1])), xw)],
    }


SOLVER = Solver(
    name="lzk_depth",
    title="Turntable reconstruction from one correspondence (Li, Zang, Klette, Section 2, Theorem 2.1)",
    sources=("eqaudit.derivations.lzk.section2", "eqaudit.derivations.lzk.sensor",
             "eqaudit.models.camera"),
    doc="""\
in  = {xb1, yb1, xb2, yb2,  sx, dxp, dy, cx, cy, k1, k2, f,  r1..r9, Tx, Ty, Tz,  Xc, Zc}
      (26 values): the pixel coordinates of one surface point in images 1 and 2; Tsai's
      camera (scale factor s_x, d'_x, d_y, image centre (c_x, c_y), radial distortion
      k1, k2, focal length f); the extrinsics C = R P + T (R row-major); the turntable
      axis through (Xc, 0, Zc) parallel to the world Y axis (Assumption 1).
out = {Zk, Zkp, X, Y, Z, Xp, Yp, Zp, theta} (9 values): the depths Z_k, Z'_k of the
      corrected Theorem 2.1 (eqs. (27), (33); Appendix A), the world points P (eq. (3))
      and P' (eq. (4)), and the rotation angle theta with P' = T_c + R_theta (P - T_c).
Returns 1; EQ_ERR_NONFINITE; EQ_ERR_DEGENERATE when a'_2 = 0 (the second ray is parallel
to the turntable plane), the leading coefficient of the depth quadratic vanishes, or
the point lies on the axis (theta undetermined), each to EQ_DEGENERATE_RTOL;
EQ_ERR_NO_SOLUTION when Z_k <= 0 or Z'_k <= 0 (the point is behind the camera).""",
    inputs=INPUTS, n_in="26", n_out="9", blocks=blocks)
