"""What every judge shares below it: numbers as text, and a claim's :class:`~eqaudit.result.Result`."""
from __future__ import annotations

from fractions import Fraction

import mpmath
import sympy as sp

from .claim import Claim
from .formula import alias
from .result import Result

DIGITS_SHOWN = 50  # significant digits of a value in a counterexample


def fmt(v, digits: int = DIGITS_SHOWN) -> str:
    """A number at ``digits`` significant digits, as text."""
    if isinstance(v, sp.Rational):
        return str(v)
    return mpmath.nstr(v, digits, strip_zeros=False) if isinstance(v, mpmath.mpf) else str(v)


def nice(v) -> str:
    """A constant factor as a small fraction when it is one (to 30 digits), else at 15 digits."""
    q = Fraction(mpmath.nstr(v, 40)).limit_denominator(1000)
    if abs(v - mpmath.mpf(q.numerator) / q.denominator) < mpmath.mpf(10) ** -30:
        return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"
    return fmt(v, 15)


def location(scene, points: list[dict], index: int, claim_symbols) -> dict:
    """Where a counterexample is: the model's parameters as the exact rationals drawn (so the point can be
    re-evaluated at any precision), the claim's own symbols (by alias), and the scene's standing assumptions."""
    point, exact = points[index], scene.exact_points(len(points))[index]
    own = sorted((s for s in claim_symbols if s in point and s not in scene.params), key=lambda s: alias(s.name))
    out = {"point": {s.name: str(exact[s]) for s in scene.params},
           "symbols": {alias(s.name): fmt(point[s], 20) for s in own}}
    if scene.hypotheses:
        out["assumptions"] = list(scene.hypotheses)
    return out


def base_result(claim: Claim, verdict: str, published: str = "", derived: str = "", summary: str = "", **kw) -> Result:
    """The :class:`Result` of ``claim`` with the fields every judge fills the same way."""
    return Result(id=claim.id, source=claim.source, equation=claim.label, section=claim.section,
                  verdict=verdict, published=published, printed=claim.latex, derived=derived, summary=summary,
                  hypotheses=list(claim.hypotheses), transcription=claim.transcription,
                  notes=[n for n in [claim.notes, claim.composed and f"Composed by the auditor: {claim.composed}"] if n],
                  seed_lines=list(claim.seed_lines or []), **kw)
