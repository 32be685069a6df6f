"""Scenes for Part II's theorems: motions drawn in the frames of their own SVD.

A motion of the planar patch is drawn through its SVD frame, so that the SVD of A is
known in closed form and stays rational: rotations ``U`` (det +1) and ``V`` (det s) from
rational quaternions, a frame rotation ``R'`` (det s), a frame normal ``n'`` and a frame
translation ``Δ'_w`` with ``D = R' + Δ'_w n'^T`` diagonal.  The world motion is then
``R = U R' V^T``, ``(a, b, c) = w V n'``, ``Δ = U Δ'_w / w``; the model gives
``H = R + Δ (a b c) = U D V^T`` (Part II (9)), ``k = H_33``, ``A = H / k``, and the
singular values of A are ``D_ii / k`` (draws keep k > 0 and the order λ1 >= λ2 >= λ3).
Every motion with the stated multiplicity arises this way, so these are honest scenes of
the theorems' hypotheses; nothing here uses the formulas being audited.
"""
from __future__ import annotations

import random
from dataclasses import dataclass
from functools import lru_cache

import mpmath as mp
import sympy as sp

from eqaudit import Scene, rational, symbols
from eqaudit.models.rigid import half_angle, quaternion_rotation
from eqaudit.models import planar as model
from eqaudit.models.planar import pa, pb, pc, X, Y
from eqaudit.derivations.th2 import numeric as nu
from eqaudit.derivations.th2.theorems import (Rs, T, U, V, Xp, Yp, a_, alpha, beta, delta, delta_n, k, lam, s, w, x, xn, xnp, xp,
                    y, yp, z, zp)

uq = symbols("u_1 u_2 u_3")
vq = symbols("v_1 v_2 v_3")
tR, rr = symbols("t_R r")
mq = symbols("m_1 m_2 m_3")


def _rot(q) -> sp.Matrix:
    return quaternion_rotation(1, *q)


def frame_motion(case: str):
    """(R', n', Δ'_w, D, extra values, shape params) for ``case`` in {"I", "I0", "II", "III", "III0"}."""
    if case == "II":
        ca, sa = half_angle(tR)
        Rp = sp.Matrix([[ca, 0, sa], [0, 1, 0], [-s * sa, 0, s * ca]])
        nprime = sp.Matrix([delta, 0, 1])
        dw = sp.Matrix([-sa, 0, s * sa / delta])
        return Rp, nprime, dw, (tR, delta), {alpha: ca, beta: sa, delta: delta}
    if case == "I":
        Rp = sp.diag(1, 1, s)
        return Rp, sp.Matrix([0, 0, 1]), sp.Matrix([0, 0, rr - s]), (rr,), {}
    if case == "I0":  # Theorem I with λ3 = 0 (A singular: the t2 plane through the origin), Part II (37)
        return sp.diag(1, 1, s), sp.Matrix([0, 0, 1]), sp.Matrix([0, 0, -s]), (), {}
    if case == "III":
        m = sp.Matrix(mq)
        mm = (m.T * m)[0]
        Rp = sp.eye(3) - (1 - s) * m * m.T / mm
        return Rp, m, (1 - s) * m / mm, tuple(mq), {}
    if case == "III0":  # the sufficiency part of Theorem III: Δ = 0, a rotation about the origin (s = +1)
        return sp.eye(3), sp.Matrix(mq), sp.zeros(3, 1), tuple(mq), {}
    raise ValueError(f"unknown case {case!r}; use 'I', 'I0', 'II', 'III' or 'III0'")


@lru_cache(maxsize=None)
def frame_values(case: str) -> dict:
    """Every claim symbol of the theorem's proof as a rational function of the scene's params."""
    Rp, nprime, dw, _, extra = frame_motion(case)
    Um = _rot(uq)
    Vm = _rot(vq) * sp.diag(1, 1, s)
    D = sp.simplify(Rp + dw * nprime.T)
    R = Um * Rp * Vm.T
    n = w * Vm * nprime
    t = Um * dw / w
    H = Um * D * Vm.T
    kk = H[2, 2]
    # the frame translation: (24) Δ' = U^T Δ in Theorems I and III, (45) Δ' = w U^T Δ in Theorem II
    dprime = dw if case == "II" else dw / w
    return _claim_values([D[i, i] / kk for i in range(3)], s, w, Um, Vm, R, t, n, H, (X, Y),
                         model.backproject_on_plane(X, Y, n, 1), dprime, extra)


def _claim_values(lams, sign, scale, Um, Vm, R, t, n, H, image, p, dprime, extra) -> dict:
    """Every claim symbol of Part II's proofs from one motion (R, Δ = t, the plane n, H = R + t n^T), its SVD
    (singular values ``lams`` of A = H/k, U, V with det U det V = ``sign``), w = ``scale``, an image point and its
    object point ``p`` on the plane, the frame translation Δ' and ``extra`` (α, β, δ); entries sympy or mpmath."""
    kk = H[2, 2]
    q = H * p
    pn, qn = Vm.T * p, Vm.T * q
    vals = {lam[i]: lams[i] for i in range(3)}
    vals.update({s: sign, w: scale, k: kk, pa: n[0], pb: n[1], pc: n[2], X: image[0], Y: image[1],
                 x: p[0], y: p[1], z: p[2], xp: q[0], yp: q[1], zp: q[2], Xp: q[0] / q[2], Yp: q[1] / q[2]})
    for sym, M in ((U, Um), (V, Vm), (Rs, R)):
        vals.update({sym[i]: M[i // 3, i % 3] for i in range(9)})
    vals.update({T[i]: t[i] for i in range(3)})
    vals.update({a_[i]: (H / kk)[i // 3, i % 3] for i in range(8)})
    vals.update({delta_n[i]: dprime[i] for i in range(3)})
    vals.update({xn[i]: pn[i] for i in range(3)})
    vals.update({xnp[i]: qn[i] for i in range(3)})
    vals.update(extra)
    return vals


def _admissible(case: str, p: dict) -> bool:
    """The draw's hypotheses, screened in floating point (every margin is >= 5 %)."""
    params, f = _check_function(case)
    try:
        l1, l2, l3, kk, zz, zzp = f(*(float(p[q]) for q in params))
    except ZeroDivisionError:
        return False
    if kk <= 0.05 or zz <= 0.05 or zzp <= 0.05:
        return False
    if case in ("I", "II"):
        return _ordered(case, l1, l2, l3)
    return case != "I0" or l3 == 0


@lru_cache(maxsize=None)
def _check_function(case: str):
    v = frame_values(case)
    params = scene_params(case)
    return params, sp.lambdify(params, [v[sym] for sym in (lam[0], lam[1], lam[2], k, z, zp)], "math")


def scene_params(case: str) -> tuple:
    _, _, _, shape, _ = frame_motion(case)
    return tuple(uq) + tuple(vq) + tuple(shape) + (s, w, X, Y)


def _params(case: str, rng: random.Random, field: float = 0.5) -> dict:
    """One draw of the scene's parameters, the image point in |X|, |Y| <= field (not yet screened)."""
    p = {q: rational(rng, -1, 1) for q in uq + vq}
    p.update({s: rng.choice([sp.Integer(1), sp.Integer(-1)]), w: rational(rng, 0.5, 2),
              X: rational(rng, -field, field), Y: rational(rng, -field, field)})
    if case == "II":
        p[tR] = rational(rng, -0.9, 0.9)
        p[delta] = rng.choice([1, -1]) * rational(rng, 0.3, 2.5)
    elif case == "I":
        p[rr] = rational(rng, 0.2, 3)
    elif case in ("III", "III0"):
        p.update({m: rational(rng, -1, 1) for m in mq})
        p[mq[2]] = rational(rng, 0.5, 1.5)
    if case == "III0":
        p[s] = sp.Integer(1)
    return p


def _draw(case: str):
    def draw(rng: random.Random) -> dict:
        while True:
            p = _params(case, rng)
            if _admissible(case, p):
                return p
    return draw


HYPOTHESES = {
    "I": ("λ1 = λ2 != λ3 > 0 (translation along the normal at t2)",),
    "I0": ("λ1 = λ2 > λ3 = 0 (translation along the normal at t2, the t2 plane through the origin)",),
    "II": ("λ1 > λ2 > λ3 > 0 (each gap at least 5 %)",),
    "III": ("λ1 = λ2 = λ3 (A is a multiple of an orthogonal matrix; both signs of det A drawn)",),
    "III0": ("Δ = 0: a rotation about the origin only (λ1 = λ2 = λ3, det A > 0)",),
}
# what the hypotheses make > 0 (k > 0 in every case; λ1 - sλ3 >= λ1 - λ3 > 0 for s = ±1 in Theorem II)
POSITIVE = {
    "I": (k, lam[0], lam[2]),
    "I0": (k, lam[0]),
    "II": (k, lam[0], lam[1], lam[2], lam[0] - lam[1], lam[1] - lam[2], lam[0] - s * lam[2]),
    "III": (k, lam[0]),
    "III0": (k, lam[0]),
}


@dataclass(frozen=True, eq=False)
class FrameScene(Scene):
    """A scene whose sign parameter s takes only the values listed in ``cases``, and on which the
    quantities ``positive`` (claim symbols' expressions) are > 0 by its hypotheses.

    V = rot(v) diag(1, 1, s) is orthogonal only for s^2 = 1, so a proof on the model's values treats
    each case (s = +1, s = -1) apart; the positive quantities fix the signs of absolute values and
    square roots (:func:`eqaudit.compare.symbolic`).
    """

    cases: tuple = ()
    positive: tuple = ()


UNBUILT = 12  # general motions per theorem on which a frame claim must agree too


@lru_cache(maxsize=None)
def unbuilt_points(case: str, n: int = UNBUILT) -> tuple:
    """Every claim symbol of :func:`frame_values` at ``n`` general motions of Theorem ``case`` ("I" or "II"), at 50
    digits: R, Δ and the plane drawn (half with det A < 0, where s = -1), the frame from the numeric SVD of A = H/k
    (det U = +1, the repeated value first for Theorem I), w and δ read off V^T (a, b, c) = w (δ, 0, 1) (w (0, 0, 1)),
    α, β off R' = U^T R V, and the image point one of the motion's points in front. Nothing of the frame is drawn."""
    rng = random.Random(f"th2/unbuilt/{case}")
    with mp.workdps(nu.DPS):
        return tuple(_unbuilt_values(case, nu.random_motion(rng, case + "-" * (i % 2))) for i in range(n))


@lru_cache(maxsize=None)
def early_points(case: str, n: int = UNBUILT) -> tuple:
    """:func:`unbuilt_points` for the proof's steps before (29), which asserts k > 0: the motions of
    :func:`_either_sign_of_k`, half with k < 0 (either sign of det A)."""
    with mp.workdps(nu.DPS):
        return tuple(_unbuilt_values(case, m) for m in _either_sign_of_k(case, f"th2/early/{case}", n))


def _either_sign_of_k(case: str, seed: str, n: int, front_side: bool = False) -> list:
    """``n`` general motions of Theorem ``case``: even ones with k > 0 (every second of them with det A < 0), odd ones
    with k < 0, the points in front at t1 and t2 (with ``front_side`` also det H > 0: the patch's front seen)."""
    rng, out = random.Random(seed), []
    for i in range(n):
        if i % 2 == 0:
            out.append(nu.random_motion(rng, case + "-" * (i // 2 % 2)))
            continue
        m = nu.random_motion(rng, case, k_positive=False)
        while front_side and mp.det(m.H) <= 0:
            m = nu.random_motion(rng, case, k_positive=False)
        out.append(m)
    return out


def _unbuilt_values(case: str, m: nu.Motion) -> dict:
    """:func:`unbuilt_points`' values for one motion ``m``, at the current precision."""
    lam_, Um, Vm = nu.svd(m.A)
    if case == "I":
        lam_, Um, Vm = nu.double_first(lam_, Um, Vm)
    if mp.det(Um) < 0:   # the frame scene's convention: U a rotation, det V = s (A unchanged)
        for r in range(3):
            Um[r, 2], Vm[r, 2] = -Um[r, 2], -Vm[r, 2]
    nv, Rp, ut = Vm.T * m.n, Um.T * m.R * Vm, Um.T * m.t
    ray = mp.matrix([*m.points[0], 1])
    if case == "II":   # (41) n = w V (δ, 0, 1), (45) Δ' = w U^T Δ
        extra, dprime = {alpha: Rp[0, 0], beta: Rp[0, 2], delta: nv[0] / nv[2]}, nv[2] * ut
    else:              # (19) n = w V_3, (24) Δ' = U^T Δ
        extra, dprime = {}, ut
    pt = _claim_values(lam_, mp.sign(mp.det(Vm)), nv[2], Um, Vm, m.R, m.t, m.n, m.H, m.points[0],
                       ray / (m.n.T * ray)[0], dprime, extra)
    missing = set(frame_values(case)) - set(pt)
    assert not missing, missing
    return pt


@lru_cache(maxsize=None)
def scene(case: str, before_29: bool = False) -> Scene:
    """The scene of Theorem ``case``: motions with that multiplicity of singular values, drawn in their SVD frame;
    for Theorems I and II also general motions (:func:`unbuilt_points`), on which the frame is not built in, with k
    of either sign for the steps ``before_29`` (:func:`early_points`)."""
    params = scene_params(case)
    signs = "s = det U det V = +1" if case == "III0" else "s = det U det V drawn as +1 and -1"
    hyp = HYPOTHESES[case] + ("k > 0 and the point (X, Y) in front of the camera at t1 and t2", signs, "F = 1")
    cases = ({s: sp.Integer(1)},) if case == "III0" else ({s: sp.Integer(1)}, {s: sp.Integer(-1)})
    points = early_points if before_29 else unbuilt_points
    unbuilt = (lambda: list(points(case))) if case in ("I", "II") else None
    name = f"th2.theorem{case}" + (".before29" if before_29 else "")
    return FrameScene(name, params, frame_values(case), _draw(case), hypotheses=hyp, cases=cases,
                      positive=POSITIVE[case], unbuilt=unbuilt)


# --- Theorem II's proof by contradiction, (58)-(63) ------------------------------------

h = symbols("h")[0]


@lru_cache(maxsize=None)
def display58() -> tuple:
    """The hypothetical (58) Δ = h R (a, b, c) in the SVD frame: the two non-trivial rows of U^T (Δ - h R (a, b, c)).

    The solution's world form ((41) (a, b, c) = w V (δ, 0, 1), (56) Δ = w^{-1} U Δ', (57) R = U R' V^T, with R' of (49)
    and Δ' of (55)) for rotations U, V: U^T Δ - h U^T R (a, b, c) = (U^T U) Δ'/w - w h (U^T U) R' (V^T V) (δ, 0, 1), with
    U^T U = V^T V = I checked by cancellation on rational rotations, so the rows are those of w^{-1} Δ' - w h R' (δ, 0, 1):
    rows 1 and 3 (row 2 is 0 = 0).
    """
    Rp = sp.Matrix([[alpha, 0, beta], [0, 1, 0], [-s * beta, 0, s * alpha]])
    dprime = sp.Matrix([-beta, 0, lam[2] / lam[1] - s * alpha])
    Um, Vm = _rot(uq), _rot(vq)
    UtU, VtV = ((M.T * M).applyfunc(sp.cancel) for M in (Um, Vm))
    rows = UtU * dprime / w - h * UtU * Rp * VtV * (w * sp.Matrix([delta, 0, 1]))
    assert rows[1] == 0 and not rows.free_symbols & set(uq + vq)
    return sp.factor(rows[0]), sp.factor(rows[2])


@lru_cache(maxsize=None)
def necessity_values() -> dict:
    """Δx', Δz' solved from (58)'s two rows (:func:`display58`) after substituting (50), (51), as the proof does.

    Row 1 with α = λ1/λ2 - δ Δx', β = -Δx' (first forms of (50), (51)); row 3 with s α = λ3/λ2 - Δz',
    β = s δ Δz' (second forms, s^2 = 1).  The two linear equations are solved for Δx' and Δz'.
    """
    dxp, dzp = delta_n[0], delta_n[2]
    l1, l2, l3 = lam
    row1, row3 = display58()
    e59 = row1.xreplace({alpha: l1 / l2 - delta * dxp, beta: -dxp})
    e60 = sp.expand(row3.xreplace({alpha: s * (l3 / l2 - dzp), beta: s * delta * dzp})).subs(s**2, 1)
    sol = sp.solve([e59, e60], [dxp, dzp], dict=True)[0]
    vals = {v: v for v in (l1, l2, l3, s, w, h, delta)}
    vals.update({dxp: sp.factor(sol[dxp]), dzp: sp.factor(sol[dzp])})
    return vals


def _necessity_draw(rng: random.Random) -> dict:
    while True:
        l3 = rational(rng, 0.1, 1)
        l2 = l3 + rational(rng, 0.1, 1)
        l1 = l2 + rational(rng, 0.1, 1)
        p = {lam[0]: l1, lam[1]: l2, lam[2]: l3, s: rng.choice([sp.Integer(1), sp.Integer(-1)]),
             w: rational(rng, 0.5, 2), h: rational(rng, -2, 2), delta: rational(rng, 0.2, 2)}
        if 1 + p[w]**2 * p[h] * (1 + p[delta]**2) != 0 and p[h] != 0:
            return p


@lru_cache(maxsize=None)
def necessity_scene() -> Scene:
    """The hypothetical of (58): translation along the t2 normal with distinct singular values."""
    vals = necessity_values()
    return Scene("th2.necessity", tuple(k_ for k_ in vals if vals[k_] == k_), vals, _necessity_draw,
                 hypotheses=("(58): Δ = h R (a, b, c) assumed, with λ1 > λ2 > λ3 > 0 and (50), (51) substituted",))


# --- Theorem III's proof, the step from (64) and (67) to (68) ---------------------------

q68 = symbols("p_1 p_2 p_3 r_1 r_2 r_3")


@lru_cache(maxsize=None)
def step68_scene() -> Scene:
    """Points where (64) and (67) both hold but k λ1 != 1: the algebra of the step to (68).

    x_n is free, x'_n = k λ1 Q1 x_n (so |x'_n| = k λ1 |x_n|, (64) with λ1 = λ2 = λ3) and
    Δ' = x'_n - Q2 x_n (so |x'_n - Δ'| = |x_n|, (67)), Q1, Q2 rational rotations.  On
    Theorem III's own scene k λ1 = 1 always, which hides any error in the k λ1 terms.
    """
    Q1, Q2 = _rot(q68[:3]), _rot(q68[3:])
    c = k * lam[0]
    xp_ = c * Q1 * xn
    vals = {p: p for p in tuple(xn) + (k, lam[0]) + q68}
    vals.update({xnp[i]: xp_[i] for i in range(3)})
    dprime = xp_ - Q2 * xn
    vals.update({delta_n[i]: dprime[i] for i in range(3)})

    def draw(rng: random.Random) -> dict:
        while True:
            p = {q: rational(rng, -1, 1) for q in tuple(xn) + q68}
            p.update({k: rational(rng, 0.3, 2), lam[0]: rational(rng, 0.3, 2)})
            if abs(p[k] * p[lam[0]] - 1) > sp.Rational(1, 20) and any(p[q] != 0 for q in xn):
                return p

    return Scene("th2.step68", tuple(vals)[:11], vals, draw,
                 hypotheses=("(64): |x'_n| = k λ1 |x_n|", "(67): |x'_n - Δ'| = |x_n|", "k λ1 != 1 (not forced by the algebra of the step)"))


tab = symbols("t_ab")[0]


@lru_cache(maxsize=None)
def readoff_values() -> dict:
    """h and λ3 solved from (58)'s two rows in the SVD frame (:func:`display58`).

    R' of (49) orthogonal: α = cos, β = sin of the half-angle parameter t_ab; δ, s, w, λ2 free; row 1 fixes h and
    row 3 λ3, so (58) holds.
    """
    ca, sa = half_angle(tab)
    rows = [r.xreplace({alpha: ca, beta: sa}) for r in display58()]
    hv = sp.solve(rows[0], h)[0]
    l3 = sp.solve(rows[1].xreplace({h: hv}), lam[2])[0]
    vals = {v: v for v in (tab, delta, s, w, lam[1])}
    vals.update({alpha: ca, beta: sa, h: sp.factor(hv), lam[2]: sp.factor(l3)})
    return vals


@lru_cache(maxsize=None)
def _readoff_check():
    return sp.lambdify((tab, delta, s, w, lam[1]), [readoff_values()[v] for v in (h, lam[2])], "math")


def _readoff_draw(rng: random.Random) -> dict:
    """(58)'s points with 0 < λ3 < λ2 and h defined (αδ + β away from 0)."""
    f = _readoff_check()
    while True:
        p = {tab: rational(rng, -0.9, 0.9), delta: rational(rng, 0.2, 2), s: rng.choice([sp.Integer(1), sp.Integer(-1)]),
             w: rational(rng, 0.5, 2), lam[1]: rational(rng, 0.5, 2)}
        try:
            hv, l3 = f(*(float(p[q]) for q in (tab, delta, s, w, lam[1])))
        except ZeroDivisionError:
            continue
        if abs(hv) < 20 and 0.05 < l3 < 0.95 * float(p[lam[1]]):
            return p


@lru_cache(maxsize=None)
def readoff_scene() -> Scene:
    """Points where the display before (59) holds (the proof's hypothetical (58) in the SVD frame)."""
    vals = readoff_values()
    return Scene("th2.display58", tuple(k_ for k_ in vals if vals[k_] == k_), vals, _readoff_draw,
                 hypotheses=("(58) Δ = h R (a, b, c) for the solution (41), (55)-(57), R' of (49) orthogonal "
                             "(α² + β² = 1)", "0 < λ3 < λ2"))


# --- the theorems' statements: either sign of k --------------------------------------------

sgn_k, s_frame = symbols("sigma_k s_f")


@lru_cache(maxsize=None)
def statement_values(case: str) -> dict:
    """:func:`frame_values` with A's SVD for either sign of k = H_33 (σ = sgn k, a parameter).

    A = H / k = U_f (D / k) V^T, so for k < 0 the SVD of A is (σ U_f) (σ D / k) V^T: the claim's
    U is σ U_f, λ_i is σ D_ii / k, s = det U det V is σ s_f (s_f, the frame's sign, is the
    parameter the frame scene calls s) and U^T R V, U^T Δ are σ times the frame's (so α, β, Δ'
    too); every other value (R, Δ, the plane, the points) is the same motion's."""
    vals = {key: sp.sympify(v).xreplace({s: s_frame}) for key, v in frame_values(case).items() if key != s}
    flipped = [U[i] for i in range(9)] + list(lam) + list(delta_n) + ([alpha, beta] if case == "II" else [])
    vals.update({key: sgn_k * vals[key] for key in flipped})
    vals.update({s: sgn_k * s_frame, s_frame: s_frame, sgn_k: sgn_k})
    return vals


def statement_params(case: str) -> tuple:
    return tuple(s_frame if q == s else q for q in scene_params(case)) + (sgn_k,)


def _statement_draw(case: str):
    params, f = _check_function(case)
    base = _draw(case)

    def framed(p: dict, sign: int) -> dict:
        p = dict(p)
        p[s_frame] = p.pop(s)
        return {**p, sgn_k: sp.Integer(sign)}

    def draw(rng: random.Random) -> dict:
        if rng.random() < 0.5:   # k > 0: the frame scene's own draws
            return framed(base(rng), 1)
        while True:   # k < 0, the point in front at t1 and t2 (a wider field of view: |X|, |Y| <= 2)
            p = _params(case, rng, field=2)
            try:
                l1, l2, l3, kk, zz, zzp = f(*(float(p[q]) for q in params))
            except ZeroDivisionError:
                continue
            same_face = float(p[s]) * kk**3 * l1 * l2 * l3 > 0   # det H > 0: th2.same-face kept apart
            if kk < -0.05 and zz > 0.05 and zzp > 0.05 and same_face and _ordered(case, -l1, -l2, -l3):
                return framed(p, -1)
    return draw


def _ordered(case: str, l1: float, l2: float, l3: float) -> bool:
    """The singular values' multiplicity of ``case`` with the frame scenes' 5 % margins."""
    if case == "II":
        return l1 > l2 * 1.05 and l2 > l3 * 1.05 and l3 > 0.05
    return abs(l3 - l1) > l1 / 20 and l3 > 0.05


@lru_cache(maxsize=None)
def statement_unbuilt_points(case: str, n: int = UNBUILT) -> tuple:
    """:func:`statement_values`' symbols at ``n`` general motions of Theorem ``case`` (:func:`_either_sign_of_k`), at 50
    digits, the k < 0 ones with the camera on the patch's front side at t1 and t2 (det H > 0, as
    :func:`statement_scene` draws k < 0). The SVD is of A = H/k itself, so σ = sgn k and s_f = σ s."""
    out = []
    with mp.workdps(nu.DPS):
        for m in _either_sign_of_k(case, f"th2/statement-unbuilt/{case}", n, front_side=True):
            pt = _unbuilt_values(case, m)
            sign = mp.sign(m.k)
            pt.update({sgn_k: sign, s_frame: sign * pt[s]})
            out.append(pt)
    return tuple(out)


@lru_cache(maxsize=None)
def statement_scene(case: str) -> Scene:
    """The motions a theorem's statement speaks of (case "I" or "II"): k of either sign.

    A theorem is a claim about every motion the paper's assumptions allow; k > 0 is not one of
    them but what the proof of Theorem I derives, wrongly (th2.k_positive): with the points in
    front of the camera at t1 and t2, the plane's point on the optical axis may be behind it, and
    k < 0.  Half the draws have k < 0, each with the camera on the patch's front side at t1 and t2
    (det H > 0), so that no other root cause (th2.same-face) is mixed in."""
    hyp = HYPOTHESES[case] + ("the point (X, Y) in front of the camera at t1 and t2, k = H_33 of either sign",
                              "s = det U det V drawn as +1 and -1 (det H > 0 where k < 0)", "F = 1")
    cases = tuple({s_frame: sp.Integer(a), sgn_k: sp.Integer(b)} for a in (1, -1) for b in (1, -1))
    positive = tuple(sgn_k * k if q == k else q for q in POSITIVE[case])   # |k|, the λ_i, ...: as the frame scene's
    return FrameScene(f"th2.statement{case}", statement_params(case), statement_values(case), _statement_draw(case),
                      hypotheses=hyp, cases=cases, positive=positive, unbuilt=lambda: list(statement_unbuilt_points(case)))
