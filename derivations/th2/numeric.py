"""Part II's theorems on random motions, at 50 digits (mpmath SVD).

A random rigid motion of a random plane is drawn (four image points in front of the
camera at t1 and t2), A = (R + Δ n^T)/k is formed, its SVD is computed with
``mpmath.svd_r`` at 50 digits, and every candidate the theorems' printed sign choices
allow is tested: a candidate is *consistent* when its R is a rotation and
R + Δ n^T = A/λ_m (λ_m the singular value the theorem takes for 1/k); the truth is
*found* when a consistent candidate has the true R, the true normal direction and the
true Δ n^T (the scale-free product).  The SymPy solutions of :mod:`eqaudit.derivations.th2.theorems` are
evaluated at the same SVD and must be exactly the consistent candidates.
"""
from __future__ import annotations

import random
from dataclasses import dataclass
from functools import lru_cache

import mpmath as mp
import sympy as sp

from eqaudit.numeric import evaluate
from eqaudit.derivations.th2 import theorems as d

DPS = 50
TOL = mp.mpf(10) ** -35


def _rotation(rng: random.Random) -> mp.matrix:
    q = [mp.mpf(rng.uniform(-1, 1)) for _ in range(4)]
    n = mp.sqrt(sum(v * v for v in q))
    a, b, c, e = (v / n for v in q)
    return mp.matrix([[a*a + b*b - c*c - e*e, 2*(b*c - a*e), 2*(b*e + a*c)],
                      [2*(b*c + a*e), a*a - b*b + c*c - e*e, 2*(c*e - a*b)],
                      [2*(b*e - a*c), 2*(c*e + a*b), a*a - b*b - c*c + e*e]])


@dataclass
class Motion:
    R: mp.matrix
    t: mp.matrix
    n: mp.matrix
    points: list      # image points (X, Y) at t1, all in front at t1 and t2

    @property
    def H(self) -> mp.matrix:
        return self.R + self.t * self.n.T

    @property
    def k(self):
        return self.H[2, 2]

    @property
    def A(self) -> mp.matrix:
        return self.H / self.k

    def point(self, i: int = 0) -> tuple[mp.matrix, mp.matrix]:
        """The object point of image point i at t1 and t2: x = m/(n . m), m = (X, Y, 1), and x' = H x (Part II (10))."""
        X, Y = self.points[i]
        ray = mp.matrix([X, Y, 1])
        x = ray / (self.n.T * ray)[0]
        return x, self.H * x


def _in_front(R, t, n, rng, need=4):
    pts = []
    for _ in range(40):
        X, Y = mp.mpf(rng.uniform(-0.6, 0.6)), mp.mpf(rng.uniform(-0.6, 0.6))
        ray = mp.matrix([X, Y, 1])
        den = (n.T * ray)[0]
        if den <= mp.mpf("0.05"):
            continue
        p = ray / den
        q = R * p + t
        if q[2] > mp.mpf("0.05"):
            pts.append((X, Y))
        if len(pts) == need:
            return pts
    return None


def random_motion(rng: random.Random, case: str = "II", k_positive: bool = True) -> Motion:
    """A motion of ``case``: "II" general, "I" Δ = q R n, "III" Δ = 0, "III-" Δ = -2 R n/|n|^2; "II-" and "I-" with
    det A < 0 (seen from behind at t2): Δ = -c R n/|n|^2 + e with e small and random, and c > 1, e = 0."""
    with mp.workdps(DPS):
        while True:
            R = _rotation(rng)
            n = mp.matrix([rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), rng.uniform(0.2, 0.8)])
            if case == "II":
                t = mp.matrix([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)])
            elif case == "I":
                t = mp.mpf(rng.choice([-1, 1]) * rng.uniform(0.3, 2)) * (R * n)
            elif case == "III":
                t = mp.matrix([0, 0, 0])
            elif case == "III-":
                t = -2 * (R * n) / (n.T * n)[0]
            elif case in ("II-", "I-"):
                e = mp.matrix([rng.uniform(-0.3, 0.3) for _ in range(3)]) if case == "II-" else mp.zeros(3, 1)
                t = -mp.mpf(rng.uniform(1.2, 3)) * (R * n) / (n.T * n)[0] + e
            else:
                raise ValueError(f"unknown case {case!r}")
            m = Motion(R, t, n, [])
            if (m.k > mp.mpf("0.05")) != k_positive or abs(m.k) < mp.mpf("0.05"):
                continue
            pts = _in_front(R, t, n, rng)
            if pts is not None:
                m.points = pts
                return m


def svd(A: mp.matrix):
    """(λ1 >= λ2 >= λ3, U, V) with A = U diag(λ) V^T, at the current precision."""
    Um, S, Vt = mp.svd_r(A)
    order = sorted(range(3), key=lambda i: -S[i])
    lam = [S[i] for i in order]
    U = mp.matrix(3, 3)
    V = mp.matrix(3, 3)
    for c, i in enumerate(order):
        for r in range(3):
            U[r, c], V[r, c] = Um[r, i], Vt[i, r]
    return lam, U, V


def double_first(lam, U, V):
    """Theorem I's labelling: the repeated singular value as λ1 = λ2, the other as λ3.

    A cyclic permutation of the columns of U and V (s = det U det V is unchanged).
    """
    if abs(lam[0] - lam[1]) <= abs(lam[1] - lam[2]):
        return lam, U, V
    order = (1, 2, 0)
    P = mp.matrix(3, 3)
    for c, i in enumerate(order):
        P[i, c] = 1
    return [lam[i] for i in order], U * P, V * P


def _is_rotation(R) -> bool:
    return mp.norm(R.T * R - mp.eye(3)) < TOL and mp.det(R) > 0


def consistent(R, t, n, A, lam_k) -> bool:
    """R a rotation and R + Δ n^T = A / λ (the theorem's k = 1/λ)."""
    return _is_rotation(R) and mp.norm(R + t * n.T - A / lam_k) < TOL


def matches(R, t, n, m: Motion) -> bool:
    """The candidate is the true motion, up to the scale of (n, Δ) (any plane when Δ = 0)."""
    if mp.norm(m.t) < TOL:
        return mp.norm(R - m.R) < TOL and mp.norm(t) < TOL
    cross = mp.matrix([n[1]*m.n[2] - n[2]*m.n[1], n[2]*m.n[0] - n[0]*m.n[2], n[0]*m.n[1] - n[1]*m.n[0]])
    return (mp.norm(R - m.R) < TOL and mp.norm(cross) < TOL * mp.norm(n)
            and mp.norm(t * n.T - m.t * m.n.T) < TOL)


def _col(M, j):
    return mp.matrix([M[0, j], M[1, j], M[2, j]])


def printed_candidates(case: str, lam, U, V, s):
    """Every candidate the printed theorem allows, over its sign choices (w = 1).

    Theorem II: s' = ±1, δ = ±(...)^{1/2}, β = ±(1 - α^2)^{1/2} (8 choices); Theorem I:
    s' = ±1 (2 choices); Theorem III: R = A/λ1 with Δ = 0 (1 choice).  Returns
    (label, R, Δ, n, λ used for 1/k).
    """
    l1, l2, l3 = lam
    out = []
    if case == "II":
        d2 = (l1**2 - l2**2) / (l2**2 - l3**2)
        for sp_ in (1, -1):
            for sd in (1, -1):
                dl = sd * mp.sqrt(d2)
                al = (l1 + sp_ * l3 * dl**2) / (l2 * (1 + dl**2))
                if 1 - al**2 < 0:
                    continue
                for sb in (1, -1):
                    be = sb * mp.sqrt(1 - al**2)
                    Rp = mp.matrix([[al, 0, be], [0, 1, 0], [-sp_ * be, 0, sp_ * al]])
                    R = U * Rp * V.T
                    t = -be * _col(U, 0) + (l3 / l2 - sp_ * al) * _col(U, 2)
                    n = dl * _col(V, 0) + _col(V, 2)
                    out.append((f"s={sp_:+d}, sgn δ={sd:+d}, sgn β={sb:+d}", R, t, n, l2))
    elif case == "I":
        for sp_ in (1, -1):
            U3, V3 = _col(U, 2), _col(V, 2)
            R = U * mp.diag([l1, l2, l3]) * V.T / l1 - (l3 / l1 - sp_) * U3 * V3.T
            out.append((f"s={sp_:+d}", R, (l3 / l1 - sp_) * U3, V3, l1))
    else:
        R = U * mp.diag([l1, l2, l3]) * V.T / l1
        out.append(("R = A/λ1, Δ = 0", R, mp.matrix([0, 0, 0]), _col(V, 2), l1))
    return out


def derived_solutions(case: str, lam, U, V, s, normal=None):
    """The SymPy solutions of :mod:`eqaudit.derivations.th2.theorems` evaluated at this SVD (w = 1).

    Theorem III's family is evaluated at the plane normal ``normal`` (world frame).
    """
    pt = {d.lam[i]: lam[i] for i in range(3)}
    pt.update({d.U[i, j]: U[i, j] for i in range(3) for j in range(3)})
    pt.update({d.V[i, j]: V[i, j] for i in range(3) for j in range(3)})
    pt.update({d.s: mp.mpf(s), d.w: mp.mpf(1)})
    if case == "III":
        mv = V.T * normal
        pt.update({mi: mv[i] for i, mi in enumerate(_M)})
    sols = _symbolic(case)
    lk = lam[1] if case == "II" else lam[0]
    memo = {}  # the solutions share most of their subexpressions
    return [tuple(mp.matrix([[evaluate(e, pt, memo=memo) for e in sol[key].tolist()[r]] for r in range(sol[key].rows)])
                  for key in ("R", "delta", "normal")) + (lk,) for sol in sols]


_M = sp.symbols("m_1 m_2 m_3", real=True)


@lru_cache(maxsize=None)
def _symbolic(case: str):
    if case == "II":
        return d.theorem2_solutions()
    if case == "I":
        return [d.theorem1_solution()]
    return [d.theorem3_solution(m=sp.Matrix(_M))]


@dataclass
class Tally:
    instances: int = 0
    candidates: int = 0
    consistent_counts: tuple = ()
    truth_found: int = 0
    derived_agree: int = 0
    s_is_sign_det: int = 0
    failures: list = None


@lru_cache(maxsize=None)
def tally(case: str, n: int = 40, seed: int = 1, k_positive: bool = True) -> Tally:
    """Run the printed theorem and the derived solutions on ``n`` random motions of ``case``; for Theorems I and II
    with k > 0 every second motion has det A < 0 (``case + "-"``, seen from behind at t2), so that s = -1 is run."""
    rng = random.Random(f"th2/{case}/{seed}")
    counts, found, agree, sdet, fails, ncand = [], 0, 0, 0, [], 0
    theorem = "III" if case.startswith("III") else case
    both = k_positive and case in ("I", "II")
    with mp.workdps(DPS):
        for i in range(n):
            m = random_motion(rng, case + "-" * (both and i % 2), k_positive)
            A = m.A
            lam, U, V = svd(A)
            if theorem == "I":
                lam, U, V = double_first(lam, U, V)
            s = int(mp.sign(mp.det(U) * mp.det(V)))
            sdet += int(s == mp.sign(mp.det(A)))
            cands = printed_candidates(theorem, lam, U, V, s)
            ncand = len(cands)
            good = [c for c in cands if consistent(c[1], c[2], c[3], A, c[4])]
            counts.append(len(good))
            hit = any(matches(c[1], c[2], c[3], m) for c in good)
            found += hit
            der = derived_solutions(theorem, lam, U, V, s, m.n)
            if theorem == "III":  # the derived family, at the true plane, must be the truth
                agree += int(all(matches(e[0], e[1], e[2], m) for e in der))
            else:
                agree += int(all(any(mp.norm(g[1] - e[0]) < TOL and mp.norm(g[2] * g[3].T - e[1] * e[2].T) < TOL
                                     for e in der) for g in good) and len(der) == len(good))
            if not hit and len(fails) < 1:
                fails.append({"R": mp.nstr(m.R, 8), "delta": mp.nstr(m.t.T, 8), "n": mp.nstr(m.n.T, 8),
                              "singular values": mp.nstr(mp.matrix(lam).T, 12), "k": mp.nstr(m.k, 8),
                              "consistent candidates": len(good)})
    return Tally(n, ncand, tuple(sorted(set(counts))), found, agree, sdet, fails)
