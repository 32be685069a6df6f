"""Scenes for Part III: four correspondences, the camera rotation R0, three views.

All from the model of :mod:`eqaudit.derivations.th2.theorems`: a rational rotation (quaternion), a plane
n . x = 1 and a translation; image points are back-projected onto the plane, moved, and
projected again (F = 1, Part III (0)).
"""
from __future__ import annotations

import random
from functools import lru_cache

import sympy as sp

from eqaudit import Scene, algebra, rational, symbols
from eqaudit.models import planar as model
from eqaudit.derivations.th2 import theorems as p2
from eqaudit.derivations.th3 import systems as d
from eqaudit.models.planar import pa, pb, pc

q = symbols("q_1 q_2 q_3")
tv = symbols("t_1 t_2 t_3")
N = model.plane()
k0 = symbols("k_0")[0]
zs = symbols("z_0 z_1 z_2 z_3 z_4")
zps = symbols("z'_0 z'_1 z'_2 z'_3 z'_4")
a9 = symbols("a_9")[0]  # the (3,3) entry of A, 1 by (4)


def _motion(qq, t, n=N):
    R = d.rotation_q(qq)
    return R, sp.Matrix(t), p2.homography(R, sp.Matrix(t), n)


def _point_values(H, i, X, Y, n=N) -> dict:
    p = model.backproject_on_plane(X, Y, n, 1)
    qpt = H * p
    return {d.Xs[i]: X, d.Ys[i]: Y, d.Xps[i]: qpt[0] / qpt[2], d.Yps[i]: qpt[1] / qpt[2],
            zs[i]: p[2], zps[i]: qpt[2]}


def _ok(values) -> bool:
    """The hypotheses' depths (exact values at a drawn point) all clearly positive."""
    return all(v > sp.Rational(1, 20) for v in values)


@lru_cache(maxsize=None)
def four_scene() -> Scene:
    """Four correspondences 1..4 and point 0 at the image origin, one rigid motion."""
    R, t, H = _motion(q, tv)
    A, k = d.pure(H)
    vals = {a: A[i // 3, i % 3] for i, a in enumerate(d.a_)}
    vals[k0] = k
    vals[a9] = A[2, 2]
    for i in range(5):
        X, Y = (sp.Integer(0), sp.Integer(0)) if i == 0 else (d.Xs[i], d.Ys[i])
        vals.update(_point_values(H, i, X, Y))
    params = tuple(q) + tuple(tv) + (pa, pb, pc) + tuple(d.Xs[1:]) + tuple(d.Ys[1:])
    keys = [zs[i] for i in range(5)] + [zps[i] for i in range(5)]  # k_0 = z'_0/z_0 > 0 follows
    depths = algebra.Evaluator([vals[k] for k in keys])

    def draw(rng: random.Random) -> dict:
        while True:
            p = {v: rational(rng, -1, 1) for v in q + tv}
            p.update({pa: rational(rng, -0.3, 0.3), pb: rational(rng, -0.3, 0.3), pc: rational(rng, 0.3, 0.8)})
            p.update({v: rational(rng, -0.6, 0.6) for v in d.Xs[1:] + d.Ys[1:]})
            if _ok(depths(p)):
                return p
    return Scene("th3.four", params, vals, draw,
                 hypotheses=("point 0 at the image origin (X_0 = Y_0 = 0, on the optical axis) is an object point",
                             "points 0-4 in front of the camera at t1 and t2 (z_i, z'_i > 0)", "a_9 = (A)_33 = 1 (4)",
                             "F = 1"))


r0 = sp.Matrix(3, 3, symbols(" ".join(f"r_{{{i}{j}}}" for i in (1, 2, 3) for j in (1, 2, 3))))
s0 = symbols("s")[0]
x0o, y0o = symbols("x_0 y_0")
Xn, Yn, Xnp, Ynp = symbols("X_{ni} Y_{ni} X'_{ni} Y'_{ni}")
kn = symbols("k_n")[0]
An = symbols(" ".join(f"an_{i}" for i in range(1, 9)))


@lru_cache(maxsize=None)
def camera_scene() -> Scene:
    """Point 0 anywhere, point i (= 1), and the camera rotation R0 of (21)-(22)."""
    R, t, H = _motion(q, tv)
    A, k = d.pure(H)
    X0, Y0, X1, Y1 = d.Xs[0], d.Ys[0], d.Xs[1], d.Ys[1]
    R0 = d.camera_rotation(X0, Y0)
    vals = {a: A[i // 3, i % 3] for i, a in enumerate(d.a_)}
    vals.update(_point_values(H, 0, X0, Y0))
    vals.update(_point_values(H, 1, X1, Y1))
    vals.update({x0o: X0 * vals[zs[0]], y0o: Y0 * vals[zs[0]]})  # point 0 in object space at t1
    vals.update({r0[i]: R0[i] for i in range(9)})
    vals[s0] = 1 / sp.sqrt(X0**2 + Y0**2 + 1)
    p1 = model.backproject_on_plane(X1, Y1, N, 1)
    pn, qn = R0.T * p1, R0.T * (H * p1)
    vals.update({Xn: pn[0] / pn[2], Yn: pn[1] / pn[2], Xnp: qn[0] / qn[2], Ynp: qn[1] / qn[2]})
    Anm, knv = d.pure(R0.T * H * R0)
    vals.update({a: Anm[i // 3, i % 3] for i, a in enumerate(An)})
    # (27)-(29): the point i in object space and in the R0 frame (x = R0 x_n), k and k_n
    q1 = H * p1
    vals.update({v: p1[m] for m, v in enumerate((p2.x, p2.y, p2.z))})
    vals.update({v: q1[m] for m, v in enumerate((p2.xp, p2.yp, p2.zp))})
    vals.update({p2.xn[m]: pn[m] for m in range(3)})
    vals.update({p2.xnp[m]: qn[m] for m in range(3)})
    vals.update({p2.k: k, kn: knv})
    params = tuple(q) + tuple(tv) + (pa, pb, pc, X0, Y0, X1, Y1)
    keys = [zs[0], zs[1], zps[0], zps[1]]
    depths = algebra.Evaluator([vals[k] for k in keys])

    def draw(rng: random.Random) -> dict:
        while True:
            p = {v: rational(rng, -1, 1) for v in q + tv}
            p.update({pa: rational(rng, -0.3, 0.3), pb: rational(rng, -0.3, 0.3), pc: rational(rng, 0.3, 0.8)})
            p.update({v: rational(rng, -0.6, 0.6) for v in (X0, Y0, X1, Y1)})
            if _ok(depths(p)):
                return p
    return Scene("th3.camera", params, vals, draw,
                 hypotheses=("points 0 and i in front at t1 and t2", "R0 = [unit(e2 × R03), R03 × R01, R03]", "F = 1"))


def view_matrix(name: str) -> sp.Matrix:
    """Symbols A21_{11} ... for A_21 etc. (entry 33 is 1 by (4))."""
    return sp.Matrix(3, 3, symbols(" ".join(f"{name}_{{{i}{j}}}" for i in (1, 2, 3) for j in (1, 2, 3))))


VIEWS = {ij: view_matrix(f"A{ij}") for ij in ("21", "12", "23", "32", "13", "31")}
KS = {ij: symbols(f"k_{{{ij}}}")[0] for ij in VIEWS}
q21, q23 = symbols("q_{21,1} q_{21,2} q_{21,3}"), symbols("q_{23,1} q_{23,2} q_{23,3}")
t21, t23 = symbols("t_{21,1} t_{21,2} t_{21,3}"), symbols("t_{23,1} t_{23,2} t_{23,3}")
P = {"1": sp.Matrix(symbols("x' y' z'")), "2": sp.Matrix(symbols("x y z")), "3": sp.Matrix(symbols("x'' y'' z''"))}


@lru_cache(maxsize=None)
def homographies() -> dict:
    """H_ij for the plane at t2 (x at t2, x' at t1, x'' at t3, as Section IV labels them)."""
    _, _, H21 = _motion(q21, t21)
    _, _, H23 = _motion(q23, t23)
    H12, H32 = d.invert(H21), d.invert(H23)
    return {"21": H21, "23": H23, "12": H12, "32": H32, "13": d.compose(H12, H23), "31": d.compose(H32, H21)}


@lru_cache(maxsize=None)
def views_scene() -> Scene:
    """One plane (at t2) seen in three views; two independent rigid motions 2 -> 1 and 2 -> 3."""
    Hs = homographies()
    vals = {}
    for ij, H in Hs.items():
        A, k = d.pure(H)
        vals.update({VIEWS[ij][m]: A[m] for m in range(9)})
        vals[KS[ij]] = k
    X, Y = d.Xs[1], d.Ys[1]
    x2 = model.backproject_on_plane(X, Y, N, 1)
    for v, pt in (("2", x2), ("1", Hs["21"] * x2), ("3", Hs["23"] * x2)):
        vals.update({P[v][m]: pt[m] for m in range(3)})
    params = tuple(q21) + tuple(t21) + tuple(q23) + tuple(t23) + (pa, pb, pc, X, Y)
    keys = [KS[ij] for ij in ("21", "23")] + [P[v][2] for v in "123"]
    depths, scales = algebra.Evaluator([vals[k] for k in keys]), algebra.Evaluator([vals[KS[ij]] for ij in VIEWS])

    def draw(rng: random.Random) -> dict:
        while True:
            p = {v: rational(rng, -0.7, 0.7) for v in q21 + q23 + t21 + t23}
            p.update({pa: rational(rng, -0.3, 0.3), pb: rational(rng, -0.3, 0.3), pc: rational(rng, 0.3, 0.8),
                      X: rational(rng, -0.5, 0.5), Y: rational(rng, -0.5, 0.5)})
            if _ok(depths(p)) and all(v != 0 for v in scales(p)):
                return p
    return Scene("th3.views", params, vals, draw,
                 hypotheses=("one point in front in all three views", "k_21, k_23 > 0", "F = 1"))


# --- Lemma II's proof (17)-(19), III.2's (31), Section IV's (70)-(78) -----------------------

u_, v_ = symbols("u_1 u_2 u_3"), symbols("w_1 w_2 w_3")
lam21 = symbols(r"\lambda_1 \lambda_2 \lambda_3")  # Λ of (17); λ^(2,1) in Section IV
lam23 = symbols(r"\lambda'_1 \lambda'_2 \lambda'_3")  # λ^(2,3)
Vs = sp.Matrix(3, 3, symbols(" ".join(f"v_{{{i}{j}}}" for i in (1, 2, 3) for j in (1, 2, 3))))
P18 = {"x": sp.Matrix(symbols("x y z")), "x'": sp.Matrix(symbols("x' y' z'")), "x''": sp.Matrix(symbols("x'' y'' z''"))}


@lru_cache(maxsize=None)
def svd_scene() -> Scene:
    """(17)-(19): A_0 = U Λ V^T (U, V rotations, Λ > 0), x' = k_0 A_0 x, x'' = U^T x'."""
    U, V = d.rotation_q(u_), d.rotation_q(v_)
    x = P18["x"]
    xp = k0 * U * sp.diag(*lam21) * V.T * x
    vals = {s: s for s in tuple(u_) + tuple(v_) + lam21 + (k0,) + tuple(x)}
    vals.update({Vs[m]: V[m] for m in range(9)})
    vals.update({P18["x'"][m]: xp[m] for m in range(3)})
    vals.update({P18["x''"][m]: (U.T * xp)[m] for m in range(3)})
    params = tuple(u_) + tuple(v_) + lam21 + (k0,) + tuple(x)

    def draw(rng: random.Random) -> dict:
        p = {s: rational(rng, -1, 1) for s in tuple(u_) + tuple(v_) + tuple(x)}
        p.update({s: rational(rng, 0.1, 2) for s in lam21 + (k0,)})
        return p
    return Scene("th3.svd", params, vals, draw, hypotheses=("U, V rotations", "λ_j > 0", "k_0 > 0"))


line_a, line_b = symbols("a b")
Xl, Yl, xl, yl, zl = symbols("X_i Y_i x_i y_i z_i")


@lru_cache(maxsize=None)
def line_scene() -> Scene:
    """III.2: an image point on the line X = aY + b and its object point (x, y, z) = z (X, Y, 1), z > 0."""
    X = line_a * Yl + line_b
    vals = {line_a: line_a, line_b: line_b, Yl: Yl, zl: zl, Xl: X, xl: X * zl, yl: Yl * zl}

    def draw(rng: random.Random) -> dict:
        return {line_a: rational(rng, -2, 2), line_b: rational(rng, -1, 1), Yl: rational(rng, -1, 1),
                zl: rational(rng, 1, 5)}
    return Scene("th3.line", (line_a, line_b, Yl, zl), vals, draw,
                 hypotheses=("(X_i, Y_i) on the line X = aY + b", "(x_i, y_i, z_i) = z_i (X_i, Y_i, 1), z_i > 0"))


k21, k23 = symbols("k_{21} k_{23}")
alpha, gamma, g_ = symbols(r"\alpha \gamma g")
xn2, yn2 = symbols("x_n y_n")
dd = symbols("d_1 d_2")


def section(lams, k) -> sp.Expr:
    """(66) or (68) on the plane (70) with β = 0: k² (λ1² x_n² + λ2² y_n² + λ3² z_n²), z_n = (1 − α x_n)/γ."""
    zn = (1 - alpha * xn2) / gamma
    return k**2 * (lams[0]**2 * xn2**2 + lams[1]**2 * yn2**2 + lams[2]**2 * zn**2)


delta_e, slopes, sigma_e = symbols(r"\delta")[0], symbols("m m'"), symbols(r"\sigma")[0]


def _circular_values(m, k):
    """Singular values (λ1, λ2, λ3) of k A for which the plane with normal (±δ, 0, 1) cuts circles from (66): kλ2 = 1,
    (λ1² - λ2²)/(λ2² - λ3²) = δ², λ1 > λ2 > λ3 > 0. With u = kλ1, b = kλ3 that is the circle u² + δ²b² = 1 + δ²,
    met rationally by the line through (1, 1) of slope parameter m: u = 1 + t, δ b = δ - m t, t = 2(δm - 1)/(1 + m²)
    (u > 1 and 0 < b < 1 for 1/δ < m < (1 + (1 + δ²)^½)/δ)."""
    t = 2 * (delta_e * m - 1) / (1 + m**2)
    return (1 + t) / k, 1 / k, (delta_e - m * t) / (delta_e * k)


@lru_cache(maxsize=None)
def ellipse_scene() -> Scene:
    """(70)-(72): a point (x_n, y_n) of the plane α x_n + γ z_n = 1, both ellipsoids.

    d_1, d_2 are the values of (66), (68) at the point; λ' stands for λ^(2,3), λ for λ^(2,1).  What the proof has by
    then: the plane is the object surface at t2, its normal (α, 0, γ) one of (46)-(49)'s (±δ, 0, 1), common to both
    motions, so α = σ δ γ (σ = ±1) and δ' = δ (step (i), (60)); the singular values are those of motions, ordered as
    (44)-(45) with k λ2 = 1 (:func:`_circular_values`).
    """
    free = (delta_e,) + slopes + (k21, k23, sigma_e, gamma, xn2, yn2)
    vals = {q: q for q in free}
    for lams, k, m in ((lam21, k21, slopes[0]), (lam23, k23, slopes[1])):
        vals.update(zip(lams, _circular_values(m, k)))
    vals[alpha] = sigma_e * delta_e * gamma
    vals[dd[0]], vals[dd[1]] = section(lam21, k21).xreplace(vals), section(lam23, k23).xreplace(vals)

    def draw(rng: random.Random) -> dict:
        while True:
            p = {delta_e: rational(rng, 0.3, 2.5), sigma_e: sp.Integer(rng.choice([1, -1]))}
            lo, hi = 1 / float(p[delta_e]), (1 + (1 + float(p[delta_e])**2) ** 0.5) / float(p[delta_e])
            p.update({m: rational(rng, lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo)) for m in slopes})
            p.update({k_: rational(rng, 0.3, 2) for k_ in (k21, k23)})
            p.update({gamma: rational(rng, 0.2, 1.5), xn2: rational(rng, -1, 1), yn2: rational(rng, -1, 1)})
            thirds = [float(_circular_values(m, 1)[2].xreplace(p)) for m in slopes]
            if all(0.05 < b < 0.95 for b in thirds):
                return p
    return Scene("th3.ellipses", free, vals, draw,
                 hypotheses=("the plane α x_n + γ z_n = 1 at t2 with normal (±δ, 0, 1): α = ±δγ ((46)-(49))",
                             "both orientations common, δ' = δ ((60))",
                             "λ1 > λ2 > λ3 > 0 for both motions, (44)-(45)", "k λ2 = 1 (Part II), k > 0"))


@lru_cache(maxsize=None)
def scale_scene() -> Scene:
    """(77)-(79): singular values λ^(2,3) > 0 and g > 0 with λ^(2,1) = g λ^(2,3), as (74)-(76) give them."""
    free = lam23 + (g_,)
    vals = {s: s for s in free}
    vals.update({lam21[j]: g_ * lam23[j] for j in range(3)})

    def draw(rng: random.Random) -> dict:
        return {s: rational(rng, 0.1, 2) for s in free}
    return Scene("th3.scale", free, vals, draw, hypotheses=("λ^(2,3)_j > 0, g > 0", "λ^(2,1)_j² = g² λ^(2,3)_j² by (74)-(76)"))


w_, wp_, delta_, deltap_ = symbols(r"w w' \delta \delta'")


nu_, nup_ = symbols("u_n u'_n")


@lru_cache(maxsize=None)
def normals_scene() -> Scene:
    """After (59): a rotation V (the columns V_j, symbols v_ij) and the unit normals w V (±δ, 0, 1)^T, w' V (±δ', 0, 1)^T
    of (46)-(49): δ = (1 - u²)/(2u) makes w = (1 + δ²)^{-1/2} = 2u/(1 + u²) rational (likewise δ', w' from u')."""
    V = d.rotation_q(v_)
    free = tuple(v_) + (nu_, nup_)
    vals = {s: s for s in free}
    vals.update({Vs[m]: V[m] for m in range(9)})
    for u, dl, ww in ((nu_, delta_, w_), (nup_, deltap_, wp_)):
        vals.update({dl: (1 - u**2) / (2 * u), ww: 2 * u / (1 + u**2)})

    def draw(rng: random.Random) -> dict:
        p = {s: rational(rng, -1, 1) for s in v_}
        p.update({s: rational(rng, 0.25, 0.9) for s in (nu_, nup_)})
        return p
    return Scene("th3.normals", free, vals, draw, hypotheses=("V orthonormal (a rotation)",
                                                              "w, w' > 0 the constants that make the normals unit"))


tker = symbols("t_0")[0]


@lru_cache(maxsize=None)
def origin_scene() -> Scene:
    """(20): A_0 = U Λ V^T singular (λ3 = 0, the t2 surface through the origin) and the point J = t V_3 it moves to x' = 0."""
    U, V = d.rotation_q(u_), d.rotation_q(v_)
    lam = (lam21[0], lam21[1], sp.Integer(0))
    x = tker * V[:, 2]
    xp = k0 * U * sp.diag(*lam) * V.T * x
    free = tuple(u_) + tuple(v_) + lam21[:2] + (k0, tker)
    vals = {s: s for s in free}
    vals[lam21[2]] = sp.Integer(0)
    vals.update({Vs[m]: V[m] for m in range(9)})
    vals.update({P18["x"][m]: x[m] for m in range(3)})
    vals.update({P18["x'"][m]: xp[m] for m in range(3)})

    def draw(rng: random.Random) -> dict:
        p = {s: rational(rng, -1, 1) for s in tuple(u_) + tuple(v_)}
        p.update({s: rational(rng, 0.1, 2) for s in lam21[:2] + (k0, tker)})
        return p
    return Scene("th3.origin", free, vals, draw,
                 hypotheses=("U, V rotations", "λ3 = 0 (A_0 singular)", "J = t V_3: the point moved to the origin at t2"))


@lru_cache(maxsize=None)
def reduced_scene() -> Scene:
    """(12): the four-point scene with (e_i, f_i, d_i) = A_0 (X_i, Y_i, 1)^T, the columns of G = A_0 H (10)."""
    S = four_scene()
    vals = dict(S.values)
    G = (d.A0 * d.H_matrix()).xreplace({a: S.values[a] for a in d.a_})
    vals.update({d.e_[i]: G[0, i] for i in range(3)})
    vals.update({d.f_[i]: G[1, i] for i in range(3)})
    vals.update({d.d_[i]: G[2, i] for i in range(3)})
    return Scene("th3.reduced", S.params, vals, S.draw, hypotheses=S.hypotheses)
