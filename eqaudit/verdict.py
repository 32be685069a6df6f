"""A claim's verdict: the judge for its target kind, the verdict under each reading, and its finding.

:func:`judge` is the one entry point (the audit, ``eqaudit check`` and the tests call it).  The
judges sit side by side in :mod:`eqaudit.judges`; a discrepancy's cause and root cause are
settled across all claims by :mod:`eqaudit.findings`.
"""
from __future__ import annotations

from .claim import Claim, PolynomialTarget, PropertyTarget, Reading
from .judges.equation import judge_equation
from .judges.polynomial import judge_polynomial
from .judges.property import judge_property
from .result import Result


def _judge_target(claim: Claim, target, formula: str | None) -> Result:
    if isinstance(target, PropertyTarget):
        return judge_property(claim, target)
    if isinstance(target, PolynomialTarget):
        return judge_polynomial(claim, target, formula)
    return judge_equation(claim, target, formula)


def _reading(claim: Claim, target, reading: Reading) -> dict:
    r = _judge_target(claim, target, reading.formula)
    return {"name": reading.name, "formula": reading.formula, "note": reading.note, "verdict": r.verdict,
            "summary": r.summary, "repairs": r.repairs, "published": r.published}


def judge(claim: Claim, formula: str | None = None) -> Result:
    """Audit ``claim`` as printed (or, with ``formula``, a user's candidate for the same target)."""
    target = claim.target()
    result = _judge_target(claim, target, formula)
    if formula is None:
        if not isinstance(target, PropertyTarget):
            result.readings = [_reading(claim, target, rd) for rd in claim.readings]
        if result.verdict == "discrepancy":
            result.finding = claim.finding.id if claim.finding else ""
            result.inherited_from = claim.inherited_from
    if result.verdict == "discrepancy":
        result.cause = "inherited" if result.inherited_from else (
            claim.finding.cause if claim.finding and formula is None else ("misprint" if result.repairs else "error"))
    return result
