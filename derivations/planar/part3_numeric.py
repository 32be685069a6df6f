"""Part III on random instances at 50 digits: Lemma II, the construction of III.2, three views.

Motions are drawn as in :mod:`.part2_numeric`; the two-view solutions are the derived
Theorem II solutions of :mod:`.part2` evaluated at the mpmath SVD.
"""
from __future__ import annotations

import random
from dataclasses import dataclass
from functools import lru_cache

import mpmath as mp

from . import part2_numeric as nu

DPS = nu.DPS
TOL = nu.TOL


def _unit(v):
    return v / mp.norm(v)


def _cross(a, b):
    return mp.matrix([a[1]*b[2] - a[2]*b[1], a[2]*b[0] - a[0]*b[2], a[0]*b[1] - a[1]*b[0]])


def _image(H, X, Y):
    p = H * mp.matrix([X, Y, 1])
    return p[0] / p[2], p[1] / p[2]


# --- Lemma II ---------------------------------------------------------------------------

@lru_cache(maxsize=None)
def lemma2(n: int = 20) -> dict:
    """Motions with 1 + n.R^T Δ = 0 (A singular): the t2 plane passes through the origin and
    the t2 images of non-collinear t1 points are collinear; generic motions: neither."""
    rng = random.Random("th3/lemma2")
    out = {"singular": 0, "through_origin": 0, "collinear": 0, "generic_regular": 0, "generic_noncollinear": 0}
    with mp.workdps(DPS):
        for _ in range(n):
            m = nu.random_motion(rng, "II")
            pts = [(mp.mpf(rng.uniform(-1, 1)), mp.mpf(rng.uniform(-1, 1))) for _ in range(3)]
            for singular in (True, False):
                t = m.t
                if singular:  # move Δ along R n until 1 + n.R^T Δ = 0
                    Rn = m.R * m.n
                    t = t - (1 + (m.n.T * m.R.T * t)[0]) / (Rn.T * Rn)[0] * Rn
                H = m.R + t * m.n.T
                imgs = [mp.matrix([*_image(H, X, Y), 1]) if abs((H * mp.matrix([X, Y, 1]))[2]) > TOL else None
                        for X, Y in pts]
                det = abs(mp.det(H))
                # the t2 plane: (R n) . x' = 1 + n . R^T Δ
                offset = abs(1 + (m.n.T * m.R.T * t)[0])
                col = None if any(v is None for v in imgs) else abs(mp.det(mp.matrix([[v[0], v[1], v[2]] for v in imgs])))
                if singular:
                    out["singular"] += det < TOL
                    out["through_origin"] += offset < TOL
                    out["collinear"] += col is not None and col < TOL
                else:
                    out["generic_regular"] += det > TOL
                    out["generic_noncollinear"] += col is not None and col > TOL
    out["n"] = n
    return out


# --- III.2: cross ratios and the construction of E' --------------------------------------

def _meet(p1, p2, q1, q2):
    """Intersection of lines p1p2 and q1q2 (homogeneous cross products)."""
    l1 = _cross(mp.matrix([p1[0], p1[1], 1]), mp.matrix([p2[0], p2[1], 1]))
    l2 = _cross(mp.matrix([q1[0], q1[1], 1]), mp.matrix([q2[0], q2[1], 1]))
    x = _cross(l1, l2)
    return x[0] / x[2], x[1] / x[2]


def _param(p, a, b):
    """Affine coordinate of p on the line a -> b."""
    d = (b[0] - a[0], b[1] - a[1])
    return ((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / (d[0]**2 + d[1]**2)


def cross_ratio(ts):
    a, b, c, e = ts
    return ((c - a) * (e - b)) / ((c - b) * (e - a))


def _transfer(p, line, line2):
    """The point of line2 with the same cross ratio w.r.t. the three given points (1-D projectivity)."""
    (a, g, c), (a2, g2, c2) = line, line2
    t = [_param(v, a, c) for v in (a, g, c, p)]
    cr = cross_ratio(t)
    s = [_param(v, a2, c2) for v in (a2, g2, c2)]
    # solve cross_ratio(s + [x]) = cr for x (linear fractional in x)
    A, B, C = s
    # ((C - A)(x - B)) / ((C - B)(x - A)) = cr  ->  x ((C - A) - cr (C - B)) = B (C - A) - cr A (C - B)
    x = (B * (C - A) - cr * A * (C - B)) / ((C - A) - cr * (C - B))
    return (a2[0] + x * (c2[0] - a2[0]), a2[1] + x * (c2[1] - a2[1]))


@lru_cache(maxsize=None)
def construction(n: int = 20) -> dict:
    """E' from A, B, C, D and their images only (the construction of Figures 2-3) vs the true E'."""
    rng = random.Random("th3/III2")
    ok = cr_ok = 0
    worst = mp.mpf(0)
    with mp.workdps(DPS):
        for _ in range(n):
            m = nu.random_motion(rng, "II")
            H = m.H
            P = [(mp.mpf(rng.uniform(-0.6, 0.6)), mp.mpf(rng.uniform(-0.6, 0.6))) for _ in range(5)]
            A, B, C, Dp, E = P
            A2, B2, C2, D2, E2 = (_image(H, *p) for p in P)
            G, G2 = _meet(A, Dp, B, C), _meet(A2, D2, B2, C2)
            # a fourth point on BC and its image: cross ratio at t1 and t2
            Q = (B[0] + mp.mpf("0.37") * (C[0] - B[0]), B[1] + mp.mpf("0.37") * (C[1] - B[1]))
            Q2 = _image(H, *Q)
            c1 = cross_ratio([_param(v, B, C) for v in (B, G, C, Q)])
            c2 = cross_ratio([_param(v, B2, C2) for v in (B2, G2, C2, Q2)])
            cr_ok += abs(c1 - c2) < TOL * max(1, abs(c1))
            # two lines through E meet BC in Hh, J and AD in I, K
            lines = []
            for ang in (mp.mpf("0.3"), mp.mpf("1.9")):
                F = (E[0] + mp.cos(ang), E[1] + mp.sin(ang))
                Hh, I = _meet(E, F, B, C), _meet(E, F, A, Dp)
                lines.append((_transfer(Hh, (B, G, C), (B2, G2, C2)), _transfer(I, (A, G, Dp), (A2, G2, D2))))
            (H1, I1), (J1, K1) = lines
            Eb = _meet(I1, H1, K1, J1)
            err = max(abs(Eb[0] - E2[0]), abs(Eb[1] - E2[1]))
            worst = max(worst, err)
            ok += err < TOL
    return {"n": n, "construction": ok, "cross_ratio": cr_ok, "worst": mp.nstr(worst, 5)}


# --- Section IV: three views ----------------------------------------------------------

@dataclass
class ViewsTally:
    instances: int
    common_normals: tuple
    truth_is_common: int
    two_each: int
    identities: int


def _normals(A):
    lam, U, V = nu.svd(A)
    s = int(mp.sign(mp.det(U) * mp.det(V)))
    sols = nu.derived_solutions("II", lam, U, V, s)
    return [_unit(n) for _, _, n, _ in sols], lam, U, V, s


def _parallel(a, b):
    return mp.norm(_cross(a, b)) < TOL


def _section4_identities(n1, n2, V) -> bool:
    """(52) (d1+d2)/|d1+d2| = ±V3, (55) (d1×d2)/|d1×d2| = ±V2, (54) d1×d2 ∥ V1×V3, for d_i = V (±δ, 0, 1)."""
    d1, d2 = n1, n2
    V1, V2, V3 = ([V[r, c] for r in range(3)] for c in range(3))
    V1, V2, V3 = mp.matrix(V1), mp.matrix(V2), mp.matrix(V3)
    # scale each normal so that its V3 component is 1 (w = 1 in (46), (47))
    d1 = d1 / (V3.T * d1)[0]
    d2 = d2 / (V3.T * d2)[0]
    s = _unit(d1 + d2)
    c = _unit(_cross(d1, d2))
    return _parallel(s, V3) and _parallel(c, V2) and _parallel(_cross(d1, d2), _cross(V1, V3))


@lru_cache(maxsize=None)
def three_views(n: int = 20) -> ViewsTally:
    """Random planes seen in three views: the two solutions 2 -> 1 and 2 -> 3 share one normal."""
    rng = random.Random("th3/views")
    commons, truth, two, ident = [], 0, 0, 0
    with mp.workdps(DPS):
        for _ in range(n):
            m21 = nu.random_motion(rng, "II")
            while True:  # a second motion of the same plane (n at t2)
                m23 = nu.random_motion(rng, "II")
                m23 = nu.Motion(m23.R, m23.t, m21.n, m21.points)
                if m23.k > mp.mpf("0.05") and all((m23.R * (mp.matrix([X, Y, 1]) / (m21.n.T * mp.matrix([X, Y, 1]))[0]) + m23.t)[2] > 0
                                                 for X, Y in m21.points):
                    break
            nA, _, _, V21, _ = _normals(m21.A)
            nB, _, _, _, _ = _normals(m23.A)
            two += len(nA) == 2 and len(nB) == 2
            common = [a for a in nA if any(_parallel(a, b) for b in nB)]
            commons.append(len(common))
            truth += len(common) == 1 and _parallel(common[0], _unit(m21.n))
            ident += _section4_identities(nA[0], nA[1], V21)
    return ViewsTally(n, tuple(sorted(set(commons))), truth, two, ident)


@lru_cache(maxsize=None)
def eq83(n: int = 20) -> int:
    """(82)-(87): if V21 = V23 S and Λ21 = g Λ23, then A23 A21^{-1} = g^{-1} U23 S U21^T has equal singular values."""
    rng = random.Random("th3/eq83")
    good = 0
    with mp.workdps(DPS):
        for _ in range(n):
            U23, U21, V23 = (nu._rotation(rng) for _ in range(3))
            S = mp.diag([rng.choice([-1, 1]) for _ in range(3)])
            g = mp.mpf(rng.uniform(0.5, 2))
            L23 = mp.diag(sorted([mp.mpf(rng.uniform(0.2, 2)) for _ in range(3)], reverse=True))
            A23 = U23 * L23 * V23.T
            A21 = U21 * (g * L23) * (V23 * S).T
            M = A23 * mp.inverse(A21)
            sv = mp.svd_r(M, compute_uv=False)
            good += all(abs(v - 1 / g) < TOL for v in sv) and mp.norm(M - U23 * S * U21.T / g) < TOL
    return good
