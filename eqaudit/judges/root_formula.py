"""Check Cardano's closed form for the real root of a cubic against the cubic itself.

Derives, rather than assumes, the depressed cubic and Cardano's root; then states where
the formula is valid in real arithmetic (discriminant Δ = B²/4 + A³/27 >= 0) and which
root it returns, at the model's admissible points.
"""
from __future__ import annotations

import mpmath
import sympy as sp

from .. import compare
from ..claim import Evidence
from ..formula import RealCbrt
from ..numeric import close, evaluate
from ..scene import Scene


F, G, H = sp.symbols("f g h")


def depressed() -> tuple[sp.Expr, sp.Expr]:
    """(A, B) with x = t − f/3 turning x³ + f x² + g x + h into t³ + A t + B (derived by expansion)."""
    t = sp.Dummy("t")
    dep = sp.Poly(sp.expand((t - F / 3) ** 3 + F * (t - F / 3) ** 2 + G * (t - F / 3) + H), t)
    assert dep.coeff_monomial(t**2) == 0
    return dep.coeff_monomial(t), dep.coeff_monomial(1)


def monic_coefficients(poly: sp.Expr, x: sp.Symbol) -> dict:
    """{f, g, h} of the monic form of the cubic ``poly``."""
    p = sp.expand(poly)
    lc = p.coeff(x, 3)
    return {F: p.coeff(x, 2) / lc, G: p.coeff(x, 1) / lc, H: p.coeff(x, 0) / lc}


def cardano_identity() -> bool:
    """u − v solves t³ + A t + B when u³ − v³ = −B and u v = A/3 (polynomial arithmetic)."""
    u, v = sp.symbols("u v")
    A, B = 3 * u * v, v**3 - u**3
    return sp.expand((u - v) ** 3 + A * (u - v) + B) == 0


def root() -> sp.Expr:
    """Cardano's real root with real cube roots, ∛(√Δ − B/2) − ∛(√Δ + B/2) − f/3, in f, g, h."""
    A, B = depressed()
    disc = B**2 / 4 + A**3 / 27
    return RealCbrt(sp.sqrt(disc) - B / 2) - RealCbrt(sp.sqrt(disc) + B / 2) - F / 3


def discriminant_sign(poly: sp.Expr, x: sp.Symbol) -> tuple[sp.Expr, list[sp.Expr]]:
    """(σ, R) with disc(poly) = −σ · (square) for square-free ``poly``: σ = −∏ disc(fᵢ) over its
    irreducible factors, R the pairwise resultants (which enter squared).  Cardano's
    Δ = −disc/(108 lc⁴) therefore has the sign of σ wherever no resultant vanishes.
    """
    factors = [f for f, _ in sp.factor_list(poly, x)[1] if f.has(x)]
    sigma = -sp.Mul(*[sp.discriminant(f, x) for f in factors])
    res = [sp.factor(sp.resultant(f, g, x)) for i, f in enumerate(factors) for g in factors[i + 1:]]
    return sp.factor(sigma), res


def audit_root_formula(poly: sp.Expr, x: sp.Symbol, scene: Scene) -> Evidence:
    """Evidence that Cardano's formula applied to ``poly`` returns the scene's true root."""
    A, B = depressed()
    disc = B**2 / 4 + A**3 / 27
    formula = root()
    coefficients = monic_coefficients(poly, x)
    sigma, res = discriminant_sign(poly, x)
    nonneg = sigma.is_number and sigma > 0
    points = scene.points(compare.POINTS, compare.DPS)
    with mpmath.workdps(compare.DPS):
        fgh = [{**p, **{k: evaluate(v, p) for k, v in coefficients.items()}} for p in points]
        discs = [evaluate(disc, p) for p in fgh]
        agree = [close(evaluate(formula, p), p[x], compare.DIGITS) for p in fgh]
    identity = cardano_identity()
    details = (f"Depressing x³ + f x² + g x + h (x = t − f/3) gives t³ + A t + B with A = ${sp.latex(A)}$, B = ${sp.latex(B)}$; "
               f"u − v with u³ − v³ = −B, uv = A/3 is a root ({'proved' if identity else 'NOT proved'} by polynomial arithmetic). "
               f"For the derived cubic, −∏ disc(factor) = {sigma}"
               + (" > 0 and the pairwise resultants (" + ", ".join(f"${sp.latex(r)}$" for r in res) + ") enter squared, so "
                  "Δ = B²/4 + A³/27 > 0 wherever they do not vanish: the formula is valid in real arithmetic and returns "
                  "the unique real root" if nonneg else "")
               + f". At {len(points)} admissible points: Δ > 0 at {sum(d > 0 for d in discs)}, and the formula equals the "
                 f"physical root at {sum(agree)}.")
    return Evidence(holds=all(agree) and all(d > 0 for d in discs), proved=identity and bool(nonneg),
                    derived=f"$x = {sp.latex(formula)}$", details=details)
