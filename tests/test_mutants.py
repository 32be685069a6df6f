"""A random sample of planted typos: every one the engine does not prove equivalent is a discrepancy,
and the reported repairs give back the original (the figure for all mutants is bench/mutation.py's)."""
from __future__ import annotations

import random

import pytest
import sympy as sp

from eqaudit.claims.lzk import CLAIMS as LZK
from eqaudit.mutants import judge_mutant, kind, mutants
from eqaudit.registry import find
from eqaudit import repair

SAMPLE_CLAIMS = ["lzk.theorem2.1", "lzk.def.a", "lzk.def.b1", "lzk.eq10", "lzk.projection"]


def _sample():
    rng = random.Random(2026)
    out = []
    for cid in SAMPLE_CLAIMS:
        ms = mutants(find(LZK, cid), per_claim=200)
        out += rng.sample(ms, min(4, len(ms)))
    return out


@pytest.mark.parametrize("mutant", _sample(), ids=lambda m: f"{m.claim.id}: {m.planted}")
def test_a_planted_typo_is_caught_and_repaired(mutant):
    row = judge_mutant(mutant)
    if not row["equivalent"]:
        assert row["detected"], row
        assert row["exact_repair"], row


def test_mutant_kinds_are_the_planted_edits_only():
    e = repair.Edit("change the exponent of {} from 2 to -2", (sp.Symbol("x"),), "", None)
    assert kind(e) == "exponent sign"
    assert kind(repair.Edit("drop the term {}", (sp.Symbol("x"),), "", None)) is None
    assert kind(repair.Edit("multiply {} by {}", (sp.Symbol("x"), sp.Integer(2)), "", None)) == "factor 2 or 1/2"


def test_a_doubled_depth_is_not_called_equivalent():
    """Z_k is a depth: a factor 2 planted into Theorem 2.1 must be a discrepancy, never 'up to scale'."""
    claim = find(LZK, "lzk.theorem2.1")
    doubled = [m for m in mutants(claim, per_claim=10_000) if m.planted.startswith("multiply") and m.planted.endswith("by $2$")
               and "Z_{k}" in m.planted]
    assert doubled
    assert all(judge_mutant(m)["detected"] for m in doubled)
