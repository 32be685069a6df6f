"""Judge a statement that is not an equation (a count, a uniqueness claim, an inequality).

The target's check runs on the model and returns :class:`~eqaudit.claim.Evidence`; a failed
property is a ``discrepancy`` with its counterexample, a property whose text is not in the
seeds ``unverifiable`` (what was legible is said in ``missing``).
"""
from __future__ import annotations

from ..claim import Claim, PropertyTarget
from ..outcome import base_result
from ..result import Result


def judge_property(claim: Claim, target: PropertyTarget) -> Result:
    if target.missing or target.check is None:
        how = f" Check a transcription with: eqaudit check {target.check_target} '<formula>'." if target.check_target else ""
        return base_result(claim, "unverifiable", claim.latex, target.note,
                           f"Depends on text not in the seeds: {target.missing}.{how}", latex_parser="not applicable")
    ev = target.check()
    if not ev.holds:
        cex = dict(ev.counterexample or {})
        if ev.assumptions:
            cex.setdefault("assumptions", list(ev.assumptions))
        return base_result(claim, "discrepancy", claim.latex, ev.derived, ev.details,
                           counterexample=cex or None, repairs=list(ev.repairs), latex_parser="not applicable")
    verdict = "confirmed" if ev.proved else "confirmed_numerically"
    return base_result(claim, verdict, claim.latex, ev.derived, ev.details, latex_parser="not applicable")
