"""Part III on random instances at 50 digits: Lemma II, the construction of III.2, three views.

Motions are drawn as in :mod:`eqaudit.derivations.th2.numeric`; the two-view solutions are the derived
Theorem II solutions of :mod:`eqaudit.derivations.th2.theorems` evaluated at the mpmath SVD.  Three views come in
three families (:func:`_second_motion`): independent motions t2 -> t1 and t2 -> t3, and two
special families in which both normals are common (the third view does not decide).
"""
from __future__ import annotations

import random
from dataclasses import dataclass
from functools import lru_cache

import mpmath as mp

from eqaudit.derivations.th2 import numeric as nu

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
    identities23: int = 0       # (57)-(59): the same identities for the pair (2, 3)
    printed_normals: int = 0    # (46)-(49): the derived normals are w V (±δ, 0, 1), δ as printed
    unit48: int = 0             # (48) with (46)-(47)'s w is a unit vector (direction cosines)
    alternative_valid: int = 0  # a second common normal whose plane has the points in front at t2
    equal_13: int = 0           # A13 has three equal singular values (step (iii)'s Λ13 ∝ I)
    same_frame: int = 0         # V21 = V23 diag(±1): the columns pairwise parallel (step (i))
    swapped_frame: int = 0      # V1, V3 of V21 parallel to V3, V1 of V23 (columns 1 and 3 interchanged)
    proportional: int = 0       # Λ21 = g Λ23 for some g (step (ii))
    example: dict = None
    example48: dict = None      # the first instance where (48)'s w V23 (δ', 0, 1) is not a unit vector


def _normals(A):
    lam, U, V = nu.svd(A)
    s = int(mp.sign(mp.det(U) * mp.det(V)))
    sols = nu.derived_solutions("II", lam, U, V, s)
    return [_unit(n) for _, _, n, _ in sols], lam, U, V, s


def _parallel(a, b):
    return mp.norm(_cross(a, b)) < TOL


def _col(M, j):
    return mp.matrix([M[0, j], M[1, j], M[2, j]])


def _section4_identities(n1, n2, V, lam) -> bool:
    """(52) (d1+d2)/|d1+d2| = ±V3, (55) (d1×d2)/|d1×d2| = ±V2, and (54) d1×d2 = 2 w² δ V1×V3, for the two normals
    d_i of a motion scaled to w V (±δ, 0, 1) with w = 1 (their V3 component), δ of (46)-(49) from the singular
    values ``lam`` (V a rotation: V1 × V3 = -V2)."""
    V1, V2, V3 = (_col(V, c) for c in range(3))
    d1 = n1 / (V3.T * n1)[0]
    d2 = n2 / (V3.T * n2)[0]
    s = _unit(d1 + d2)
    c = _unit(_cross(d1, d2))
    a = (V1.T * d1)[0]                  # ±δ
    coefficient = mp.norm(_cross(d1, d2) - 2 * a * _cross(V1, V3)) < TOL and abs(abs(a) - _delta(lam)) < TOL
    return _parallel(s, V3) and _parallel(c, V2) and coefficient


def _delta(lam):
    """δ of (46)-(49): ((λ1² - λ2²)/(λ2² - λ3²))^½."""
    return mp.sqrt((lam[0]**2 - lam[1]**2) / (lam[1]**2 - lam[2]**2))


def _printed_normals(normals, lam, V) -> bool:
    """(46)-(49): the two derived normals are parallel to V (δ, 0, 1) and V (-δ, 0, 1)."""
    dl = _delta(lam)
    printed = [_unit(V * mp.matrix([sg * dl, 0, 1])) for sg in (1, -1)]
    return all(any(_parallel(a, b) for b in normals) for a in printed) and not _parallel(*printed)


def _norm48(lamA, lamB, V23):
    """|d'_1| of (48) as printed, w V23 (δ', 0, 1), with w the constant that makes (46)-(47)'s normals unit."""
    w = 1 / mp.norm(mp.matrix([_delta(lamA), 0, 1]))
    return mp.norm(w * V23 * mp.matrix([_delta(lamB), 0, 1]))


def _fmt(M) -> str:
    """A matrix or vector on one line, 6 digits."""
    return "[" + ", ".join("[" + ", ".join(mp.nstr(M[i, j], 6) for j in range(M.cols)) + "]" for i in range(M.rows)) + "]"


def _in_front(m: nu.Motion) -> bool:
    """The four points of ``m`` (at t2, on the plane m.n) in front after the motion, and k > 0."""
    rays = [mp.matrix([X, Y, 1]) for X, Y in m.points]
    return m.k > mp.mpf("0.05") and all((m.H * r)[2] / (m.n.T * r)[0] > mp.mpf("0.05") for r in rays)


def _same_side(n, points) -> bool:
    """A plane n . x = 1 (n up to sign) that has all the rays of ``points`` in front: n . ray of one sign."""
    v = [(n.T * mp.matrix([X, Y, 1]))[0] for X, Y in points]
    return all(x > TOL for x in v) or all(x < -TOL for x in v)


def _second_motion(rng, m21: nu.Motion, family: str) -> nu.Motion | None:
    """A motion t2 -> t3 of the plane of ``m21`` (same points), of the given family; None if not in front.

    "independent": a random rigid motion; "rotated": the motion t2 -> t1 followed by a rotation R_c
    about the origin (views 1 and 3 share the centre: A13 ∝ R_c); "shared": the rigid motion of the
    plane whose A23 = U23 Λ23 V23^T has V23 = V21 and δ' = δ with Λ23 drawn (not ∝ Λ21: "rotated" is
    the case Λ23 ∝ Λ21); "swapped": the same with V23 = V21 with columns 1 and 3 interchanged and δ' = 1/δ.
    These are the two ways both plane orientations can be common: the normals V (±δ, 0, 1) of a pair
    fix its bisectors V1, V3 and the angle between them, so V23's first and third columns are V21's
    (then δ' = δ) or V21's interchanged (then δ' = 1/δ).
    """
    if family == "independent":
        m = nu.random_motion(rng, "II")
        m = nu.Motion(m.R, m.t, m21.n, m21.points)
    elif family == "rotated":
        Rc = nu._rotation(rng)
        m = nu.Motion(Rc * m21.R, Rc * m21.t, m21.n, m21.points)
    elif family in ("shared", "swapped"):
        lam, _, V = nu.svd(m21.A)
        d2 = (lam[0]**2 - lam[1]**2) / (lam[1]**2 - lam[2]**2)
        d2 = d2 if family == "shared" else 1 / d2       # δ'² of A23 = U23 diag(l1, 1, l3) (V P)^T
        l3 = mp.mpf(rng.uniform(0.2, 0.8))
        l1 = mp.sqrt(1 + d2 * (1 - l3**2))
        P = mp.eye(3) if family == "shared" else mp.matrix([[0, 0, 1], [0, 1, 0], [1, 0, 0]])
        A23 = nu._rotation(rng) * mp.diag([l1, 1, l3]) * (V * P).T
        lamB, UB, VB = nu.svd(A23)
        sB = int(mp.sign(mp.det(UB) * mp.det(VB)))
        n0 = _unit(m21.n)
        sols = [x for x in nu.derived_solutions("II", lamB, UB, VB, sB) if _parallel(_unit(x[2]), n0)]
        if len(sols) != 1:
            return None
        R, t, n, _ = sols[0]
        c = (n.T * m21.n)[0] / (m21.n.T * m21.n)[0]     # n = c m21.n: rescale Δ so that Δ n^T is kept
        m = nu.Motion(R, c * t, m21.n, m21.points)
    else:
        raise ValueError(f"unknown family {family!r}")
    return m if _in_front(m) else None


@lru_cache(maxsize=None)
def three_views(n: int = 20, family: str = "independent") -> ViewsTally:
    """Random planes seen in three views: how many of the two normals of 2 -> 1 and of 2 -> 3 are common.

    ``family`` is how the motion t2 -> t3 is drawn (see :func:`_second_motion`).
    """
    rng = random.Random("th3/views" if family == "independent" else f"th3/views/{family}")
    commons, truth, two, ident, ident23, printed, alt, eq13, frame, swap, prop, example = [], 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, None
    unit48, example48 = 0, None
    with mp.workdps(DPS):
        for _ in range(n):
            m21 = nu.random_motion(rng, "II")
            m23 = None
            while m23 is None:  # a second motion of the same plane (n at t2)
                m23 = _second_motion(rng, m21, family)
            nA, lamA, _, V21, _ = _normals(m21.A)
            nB, lamB, _, V23, _ = _normals(m23.A)
            two += len(nA) == 2 and len(nB) == 2
            common = [a for a in nA if any(_parallel(a, b) for b in nB)]
            commons.append(len(common))
            truth += any(_parallel(a, _unit(m21.n)) for a in common)
            others = [a for a in common if not _parallel(a, _unit(m21.n))]
            valid = bool(others) and all(_same_side(a, m21.points) for a in others)
            alt += valid
            ident += _section4_identities(nA[0], nA[1], V21, lamA)
            ident23 += _section4_identities(nB[0], nB[1], V23, lamB)
            printed += _printed_normals(nA, lamA, V21) and _printed_normals(nB, lamB, V23)
            n48 = _norm48(lamA, lamB, V23)
            unit48 += abs(n48 - 1) < TOL
            if example48 is None and abs(n48 - 1) >= TOL:
                example48 = {"delta": mp.nstr(_delta(lamA), 15), "delta'": mp.nstr(_delta(lamB), 15),
                             "|w V23 (delta', 0, 1)|": mp.nstr(n48, 15)}
            sv13 = mp.svd_r(m23.A * mp.inverse(m21.A), compute_uv=False)
            eq13 += max(sv13) - min(sv13) < TOL * max(sv13)
            frame += all(_parallel(_col(V21, c), _col(V23, c)) for c in range(3))
            swap += _parallel(_col(V21, 0), _col(V23, 2)) and _parallel(_col(V21, 2), _col(V23, 0))
            g = lamA[0] / lamB[0]
            prop += all(abs(lamA[i] - g * lamB[i]) < TOL * lamA[0] for i in range(3))
            if example is None and valid:
                example = {"R21": _fmt(m21.R), "Delta21": _fmt(m21.t.T), "R23": _fmt(m23.R), "Delta23": _fmt(m23.t.T),
                           "n (t2)": _fmt(m21.n.T), "second normal": _fmt(others[0].T)}
    return ViewsTally(n, tuple(sorted(set(commons))), truth, two, ident, ident23, printed, unit48, alt, eq13, frame, swap,
                      prop, example, example48)


@lru_cache(maxsize=None)
def multiple_first(n: int = 20) -> dict:
    """(44)-(45) with an equality: A21 with repeated singular values, A23 distinct, the same plane.

    "I": Δ21 = q R21 n (λ1 = λ2 != λ3): Theorem I's unique normal V3 of A21 selects one of the two
    normals of A23.  "III": Δ21 = 0 (λ1 = λ2 = λ3): Theorem III's R21 = A21/λ1 holds for every plane,
    so both normals of A23 give a three-view solution.  Returns, per case, how many of the two
    solutions t2 -> t3 are compatible with the motion t2 -> t1, and how often the truth is among them.
    """
    rng = random.Random("th3/multiple")
    out = {}
    with mp.workdps(DPS):
        for case in ("I", "III"):
            counts, truth, valid, example = [], 0, 0, None
            for _ in range(n):
                m21 = nu.random_motion(rng, case)
                m23 = None
                while m23 is None:
                    m23 = _second_motion(rng, m21, "independent")
                nB, _, _, _, _ = _normals(m23.A)
                if case == "I":
                    lam, U, V = nu.double_first(*nu.svd(m21.A))
                    fixed = [_unit(_col(V, 2))]
                    ok = [b for b in nB if any(_parallel(a, b) for a in fixed)]
                else:  # R = A21/λ1 is a rotation with Δ = 0 whatever the plane
                    lam, _, _ = nu.svd(m21.A)
                    R = m21.A / lam[0]
                    ok = nB if nu._is_rotation(R) else []
                counts.append(len(ok))
                truth += any(_parallel(b, _unit(m21.n)) for b in ok)
                others = [b for b in ok if not _parallel(b, _unit(m21.n))]
                second = bool(others) and all(_same_side(b, m21.points) for b in others)
                valid += second
                if example is None and second:
                    example = {"R21": _fmt(m21.R), "Delta21": "0", "R23": _fmt(m23.R), "Delta23": _fmt(m23.t.T),
                               "n (t2)": _fmt(m21.n.T), "second normal": _fmt(others[0].T)}
            out[case] = {"n": n, "counts": tuple(sorted(set(counts))), "truth": truth, "second_valid": valid,
                         "example": example}
    return out


def _step_ii_pair(rng: random.Random) -> tuple:
    """Two motions of one plane where the hypotheses (60) V21 = V23 S and (80) Λ21 = g Λ23 of Section IV's step (ii)
    hold: views 1 and 3 from one centre (:func:`_second_motion`'s "rotated"), the points in front at t1, t2, t3,
    k21, k23 > 0; the SVDs computed, S and g read off them: (U23, U21, S, g, A23, A21)."""
    m21 = nu.random_motion(rng, "II")
    m23 = None
    while m23 is None:
        m23 = _second_motion(rng, m21, "rotated")
    lam21, U21, V21 = nu.svd(m21.A)
    lam23, U23, V23 = nu.svd(m23.A)
    S = mp.diag([mp.sign((_col(V23, j).T * _col(V21, j))[0]) for j in range(3)])
    return U23, U21, S, lam21[0] / lam23[0], m23.A, m21.A


@lru_cache(maxsize=None)
def eq83(n: int = 20) -> int:
    """(82)-(87): if V21 = V23 S and Λ21 = g Λ23, then A23 A21^{-1} = g^{-1} U23 S U21^T has equal singular values."""
    rng = random.Random("th3/eq83")
    good = 0
    with mp.workdps(DPS):
        for _ in range(n):
            U23, U21, S, g, A23, A21 = _step_ii_pair(rng)
            M = A23 * mp.inverse(A21)
            sv = mp.svd_r(M, compute_uv=False)
            good += all(abs(v - 1 / g) < TOL for v in sv) and mp.norm(M - U23 * S * U21.T / g) < TOL
    return good


def lambda13(n: int = 20) -> tuple[int, dict]:
    """(87) for pure-parameter matrices, normalised to (A)_33 = 1 by (4): A23 and A21 with V21 = V23 S and
    Λ21 = g Λ23 (g their ratio after the normalisation), A13 = A23 A21^{-1} / (A23 A21^{-1})_33.  Returns the
    instances where Λ13 = g^{-1} I, and the first where it is not (g, 1/g, Λ13, the (3,3) factor)."""
    rng = random.Random("th3/eq87")
    good, example = 0, {}
    with mp.workdps(DPS):
        for _ in range(n):
            *_, A23, A21 = _step_ii_pair(rng)
            A23, A21 = A23 / A23[2, 2], A21 / A21[2, 2]             # (4): pure parameters
            sv23, sv21 = mp.svd_r(A23, compute_uv=False), mp.svd_r(A21, compute_uv=False)
            g = sv21[0] / sv23[0]                                     # Λ21 = g Λ23 still, with this g
            assert all(abs(a - g * b) < TOL for a, b in zip(sv21, sv23))
            M = A23 * mp.inverse(A21)
            sv13 = mp.svd_r(M / M[2, 2], compute_uv=False)
            ok = all(abs(v - 1 / g) < TOL for v in sv13)
            good += ok
            if not ok and not example:
                example = {"g": mp.nstr(g, 8), "1/g": mp.nstr(1 / g, 8), "Λ13": mp.nstr(sv13[0], 8) + " (all three)",
                           "(A23 A21^-1)_33": mp.nstr(M[2, 2], 8)}
    return good, example


@lru_cache(maxsize=None)
def svd_chain(n: int = 20) -> tuple[int, int, dict]:
    """(82): A23 A21^{-1} against (U23 M23 V23^T)(V21 M21^{-1} U21^T) on random three views (independent motions),
    with M = Λ (the SVD (42)) and with M = A (as the seed prints the brackets).

    Returns (instances where the Λ chain holds, instances where the printed chain holds, the first printed failure)."""
    rng = random.Random("th3/eq82")
    with_lambda, printed, example = 0, 0, {}
    with mp.workdps(DPS):
        for _ in range(n):
            m21 = nu.random_motion(rng, "II")
            m23 = None
            while m23 is None:
                m23 = _second_motion(rng, m21, "independent")
            A21, A23 = m21.A, m23.A
            lam21, U21, V21 = nu.svd(A21)
            lam23, U23, V23 = nu.svd(A23)
            left = A23 * mp.inverse(A21)
            chain = (U23 * mp.diag(lam23) * V23.T) * (V21 * mp.inverse(mp.diag(lam21)) * U21.T)
            as_printed = (U23 * A23 * V23.T) * (V21 * mp.inverse(A21) * U21.T)
            with_lambda += mp.mnorm(left - chain, 1) < TOL * mp.mnorm(left, 1)
            ok = mp.mnorm(left - as_printed, 1) < TOL * mp.mnorm(left, 1)
            printed += ok
            if not ok and not example:
                example = {"A21": _fmt(A21), "A23": _fmt(A23), "A23 A21^-1": _fmt(left),
                           "(U23 A23 V23^T)(V21 A21^-1 U21^T)": _fmt(as_printed)}
    return with_lambda, printed, example


@lru_cache(maxsize=None)
def eq83_printed(n: int = 20) -> tuple[int, str]:
    """(83) as its last lines print it, A13 = U23 S (g^{-1} I) U23^T: how often it equals A23 A21^{-1} (as eq83 draws)."""
    rng = random.Random("th3/eq83-printed")
    good, worst = 0, mp.mpf(0)
    with mp.workdps(DPS):
        for _ in range(n):
            U23, U21, S, g, A23, A21 = _step_ii_pair(rng)
            err = mp.norm(A23 * mp.inverse(A21) - U23 * S * U23.T / g)
            worst = max(worst, err)
            good += err < TOL
    return good, mp.nstr(worst, 5)


def section_centre(H, n):
    """Centre of the circle {x : |H x|² = d, n . x = 1} (the plane's section of (66)/(68)): Q^{-1} n/(n^T Q^{-1} n),
    Q = H^T H; the same for every d, as d only enters the constant term of the section's quadratic form."""
    Qn = mp.lu_solve(H.T * H, n)
    return Qn / (n.T * Qn)[0]


@lru_cache(maxsize=None)
def concentric(n: int = 6, family: str = "swapped") -> tuple[int, str, dict]:
    """Instances of ``family`` (both orientations common) whose circle families (66) and (68) share their centre."""
    rng = random.Random(f"th3/concentric/{family}")
    same, worst, example = 0, mp.mpf(0), {}
    with mp.workdps(DPS):
        for _ in range(n):
            m21 = nu.random_motion(rng, "II")
            m23 = None
            while m23 is None:
                m23 = _second_motion(rng, m21, family)
            c1, c2 = section_centre(m21.H, m21.n), section_centre(m23.H, m21.n)
            gap = mp.norm(c1 - c2)
            worst = max(worst, gap)
            same += gap < TOL
            if not example and gap > TOL:
                example = {"R21": _fmt(m21.R), "Delta21": _fmt(m21.t.T), "R23": _fmt(m23.R), "Delta23": _fmt(m23.t.T),
                           "n (t2)": _fmt(m21.n.T), "centre (66)": _fmt(c1.T), "centre (68)": _fmt(c2.T)}
    return same, mp.nstr(worst, 5), example
