"""Planted typos for measuring the engine (the mutation score): every single edit of the kinds a
typesetter makes, planted into a confirmed claim and judged like the printed text.

A mutant is *equivalent* when the engine proves it agrees with the derivation (``confirmed`` or
``confirmed_up_to`` where the target allows it); *detected* when it is a ``discrepancy``; its
*exact repair* is found when one of the reported repairs gives back the original statement.
"""
from __future__ import annotations

import random
from dataclasses import dataclass

import sympy as sp

from . import compare, repair
from .claim import Claim, Target
from .judges.equation import judge_statement, repair_pool
from .published import published_statement
from .statement import Statement

KINDS = {  # the repair search's edit templates, by the kind of typo they plant
    "replace {} by {}": "symbol (index or prime)",
    "swap {} and {} everywhere": "two symbols swapped",
    "flip the sign of the term {}": "sign of a term",
    "flip the sign of {}": "overall sign",
    "transpose {}": "matrix transposed",
}


def kind(edit: repair.Edit) -> str | None:
    """The typo kind an edit plants, or None for edits that are not planted (drops, added terms, ...)."""
    if edit.template in KINDS:
        return KINDS[edit.template]
    if edit.template.startswith("change the exponent of"):
        old, new = edit.template.rsplit(" from ", 1)[1].split(" to ")
        return "exponent sign" if sp.Rational(old) == -sp.Rational(new) else "exponent ± 1"
    if edit.template in ("multiply {} by {}", "divide {} by {}") and edit.objects[1] == 2:
        return "factor 2 or 1/2"
    return None


@dataclass
class Mutant:
    claim: Claim
    target: Target
    kind: str
    planted: str           # the edit's description
    statement: Statement
    original: Statement


def mutants(claim: Claim, per_claim: int, seed: int = 0) -> list[Mutant]:
    """Up to ``per_claim`` mutants of ``claim``'s published statement, drawn reproducibly."""
    target = claim.target()
    original = published_statement(claim, target.namespace)
    pool = repair_pool(original, target)
    planted = [(e, k) for e in repair.candidates(original, pool) if (k := kind(e)) is not None]
    rng = random.Random(f"{seed}/{claim.id}")
    chosen = planted if len(planted) <= per_claim else rng.sample(planted, per_claim)
    return [Mutant(claim, target, k, e.description, e.statement, original) for e, k in chosen]


def _same(a: Statement, b: Statement) -> bool:
    if tuple(a.equations()) == tuple(b.equations()):
        return True
    try:
        return all(compare.is_zero((l1 - r1) - (l2 - r2)) for (l1, r1), (l2, r2) in zip(a.expanded(), b.expanded()))
    except (ValueError, TypeError):
        return False


def judge_mutant(m: Mutant) -> dict:
    """The engine's verdict on one mutant and whether a reported repair restores the original."""
    result, edits = judge_statement(m.claim, m.target, m.statement)
    equivalent = result.verdict in ("confirmed", "confirmed_up_to")
    return {"claim": m.claim.id, "kind": m.kind, "planted": m.planted, "verdict": result.verdict,
            "equivalent": equivalent, "detected": result.verdict == "discrepancy",
            "exact_repair": result.verdict == "discrepancy" and any(_same(e.statement, m.original) for e in edits)}
