"""What the model gives for the statements inside Part II's proofs, in the claims' own symbols.

Every value comes from the SVD-frame solutions of :mod:`eqaudit.derivations.th2.theorems`
(``D = kΛ = R' + Δ' n'^T`` solved for the orthogonal ``R'``), never from the printed
formulas: Theorem I's frame (n' = e3, k = 1/λ1), Theorem II's (n' = (δ, 0, 1), k = 1/λ2),
Theorem III's (D = I, any plane), and the SVD identities of (8).  Each function returns a
list of ``Eq`` (the derived statement a claim is shown against).
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from eqaudit.derivations.th2.theorems import (N, Rs, T, U, V, a_, alpha, beta, delta, delta_n, frame_solution, k,
                                              lam, s, theorem1_solution, theorem2_frame, w, xn, xnp)

E3 = sp.Matrix([0, 0, 1])
LAM = sp.diag(*lam)
A_SYM = sp.Matrix([[a_[0], a_[1], a_[2]], [a_[3], a_[4], a_[5]], [a_[6], a_[7], 1]])


def eq(lhs, rhs) -> sp.Eq:
    """``Eq`` without SymPy's evaluation (comparing two symbolic matrices entry by entry is slow)."""
    return sp.Eq(lhs, rhs, evaluate=False)


def _frame_lhs() -> sp.Matrix:
    """R' = U^T R V, (23) and (44), in the claim symbols."""
    return U.T * Rs * V


@lru_cache(maxsize=None)
def theorem1_frame():
    """(R', Δ' = U^T Δ) of Theorem I: D = diag(1, 1, λ3/λ1), n' = e3, Δ = U Δ'_w / w."""
    Rp, dw = frame_solution(sp.diag(1, 1, lam[2] / lam[0]), s, E3)
    return Rp, dw / w


@lru_cache(maxsize=None)
def _theorem1_facts() -> dict:
    Rp, dp = theorem1_frame()
    sol = theorem1_solution()
    return {"Rp": eq(_frame_lhs(), Rp), "dp": eq(delta_n, dp), "k": eq(k, 1 / lam[0]),
            "abc": eq(N, sol["normal"]), "R": eq(Rs, sol["R"]), "Delta": eq(T, sol["delta"]),
            "norms": norms()}


def theorem1(*keys: str) -> list:
    """Theorem I's frame facts named by ``keys``.

    ``Rp`` R' = U^T R V; ``dp`` Δ' = U^T Δ; ``k`` k = 1/λ1 (the circular section and k > 0);
    ``abc`` (a, b, c) = w V_3; ``R``, ``Delta`` the world solution (32), (33); ``norms`` (16).
    """
    facts = _theorem1_facts()
    return [facts[key] for key in keys]


def theorem1_q() -> sp.Expr:
    """q with Δ = q R (a, b, c) on Theorem I's solution, in the frame: U^T Δ = Δ', U^T R (a, b, c) = R' w e3."""
    Rp, dp = theorem1_frame()
    Rn = w * Rp * E3
    return sp.factor(dp[2] / Rn[2])


@lru_cache(maxsize=None)
def theorem2_alpha_beta():
    """α = R'_11 and β = R'_13 of Theorem II's frame solution, in λ_i, s and the true δ."""
    Rp, _, _ = theorem2_frame()
    return sp.factor(Rp[0, 0]), sp.factor(Rp[0, 2])


@lru_cache(maxsize=None)
def _theorem2_facts() -> dict:
    Rp, dp, nprime = theorem2_frame()
    al, be = theorem2_alpha_beta()
    return {"Rp": eq(_frame_lhs(), Rp), "dp": eq(delta_n, dp), "k": eq(k, 1 / lam[1]),
            "alpha": eq(alpha, al), "beta": eq(beta, be), "R": eq(Rs, U * Rp * V.T),
            "Delta": eq(T, U * dp / w), "abc": eq(N, w * V * nprime)}


def theorem2(*keys: str) -> list:
    """Theorem II's frame facts named by ``keys``.

    ``Rp`` R' = U^T R V; ``dp`` Δ' = w U^T Δ (45); ``k`` k = 1/λ2; ``alpha``, ``beta`` R'_11, R'_13;
    ``R``, ``Delta``, ``abc`` the world solution (57), (56), (41) for the true δ.
    """
    facts = _theorem2_facts()
    return [facts[key] for key in keys]


def eq54_correct() -> sp.Eq:
    """β = δ(sλ3/λ2 - α): β = s δ Δz' and s α = λ3/λ2 - Δz' (second forms of (50), (51)), s^2 = 1.

    Checked against the frame solution (``theorem2_alpha_beta``) in the tests.
    """
    return eq(delta * (s * lam[2] / lam[1] - alpha), beta)


@lru_cache(maxsize=None)
def _svd_facts() -> dict:
    return {"AV": eq(A_SYM * V, U * LAM), "AAt": eq(A_SYM * A_SYM.T, U * LAM**2 * U.T),
            "P": eq(A_SYM * A_SYM.T - lam[2]**2 * sp.eye(3), U * (LAM**2 - lam[2]**2 * sp.eye(3)) * U.T),
            "det": eq(A_SYM.det(), U.det() * V.det() * lam[0] * lam[1] * lam[2]),
            "s": eq(s, U.det() * V.det())}


def svd_identities(*keys: str) -> list:
    """What (8), A = U Λ V^T with U, V orthogonal, gives: ``AV`` A V = U Λ; ``AAt`` A A^T = U Λ^2 U^T;
    ``P`` A A^T - λ3^2 I = U diag(λ_i^2 - λ3^2) U^T; ``det`` det A = det U det V λ1 λ2 λ3."""
    facts = _svd_facts()
    return [facts[key] for key in keys]


def theorem3_R() -> sp.Eq:
    """Theorem III's rotation for every sign of det A: R = λ1^{-1} A (I - (1 - s) n n^T / |n|^2).

    From D = I: R' = I - (1 - s) m m^T/|m|^2 with m = V^T n / w (theorems.theorem3_solution) and
    A = λ1 U V^T; so R = λ1^{-1}A for s = +1 and λ1^{-1}A times the reflection in the plane's
    normal for s = -1 (det A < 0).
    """
    nn = (N.T * N)[0]
    return eq(Rs, A_SYM / lam[0] * (sp.eye(3) - (1 - s) * N * N.T / nn))


def norms() -> sp.Eq:
    """(16) from the model: |x'_n|^2 = |V^T x'|^2 = |k A x|^2 = k^2 x_n^T Λ^2 x_n (x = V x_n, A^T A = V Λ^2 V^T)."""
    return eq((xnp.T * xnp)[0], k**2 * (xn.T * LAM**2 * xn)[0])
