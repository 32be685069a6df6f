"""Every discrepancy of the seeds has a root cause that its evidence supports (issue: verdicts a reader can trust).

One finding per root cause: each discrepancy names a :class:`eqaudit.Finding` or the earlier wrong claim it
follows from; a ``misprint`` has a repair, an ``error`` a counterexample, a ``transcription`` says what was
reconstructed; the derived field shows a correct statement, never a placeholder; findings are fewer than
the discrepancy claims they explain.
"""
from __future__ import annotations

import dataclasses
import re

import pytest

from eqaudit.claim import PropertyTarget
from eqaudit.findings import collect
from eqaudit.registry import builtin_claims

CLAIMS = builtin_claims()
PLACEHOLDER = re.compile(r"^\s*\$?([^=$]+?)\s*=\s*\1\s*\$?\s*$")


@pytest.fixture(scope="module")
def audited(results):
    return [results[c.id] for c in CLAIMS]


@pytest.fixture(scope="module")
def findings(audited):
    """The findings, collected on copies (collect sets each discrepancy's root finding on the results it gets,
    and the session's results are shared with the per-paper tests)."""
    return collect([dataclasses.replace(r) for r in audited], CLAIMS)


def test_every_discrepancy_names_its_root_cause(audited, claims):
    orphans = [r.id for r in audited if r.verdict == "discrepancy"
               and claims[r.id].finding is None and not claims[r.id].inherited_from]
    assert orphans == []


def test_a_named_finding_belongs_to_a_discrepancy(audited, claims):
    dangling = [r.id for r in audited if claims[r.id].finding is not None and r.verdict != "discrepancy"]
    assert dangling == []


def test_inherited_claims_follow_another_discrepancy(audited, claims):
    verdict = {r.id: r.verdict for r in audited}
    bad = [(c.id, c.inherited_from) for c in CLAIMS if c.inherited_from
           and (verdict.get(c.inherited_from) != "discrepancy" or c.inherited_from == c.id)]
    assert bad == []


def test_each_cause_is_supported_by_its_evidence(findings, results, claims):
    unsupported = []
    for f in findings:
        rs = [results[i] for i in f["claims"]]
        # a misprint has the engine's repair, or its summary says why the search cannot express the edit
        # (an inverse, a symbol inside a matrix product), or it is a statement in prose or numbers (no formula
        # to edit: its details state the correction); the paper's content tests then assert the fix
        if f["cause"] == "misprint" and not any(r.repairs or any(rd["repairs"] for rd in r.readings)
                                                or re.search(r"\bedits?\b", r.summary)
                                                or isinstance(claims[r.id].target(), PropertyTarget) for r in rs):
            unsupported.append((f["id"], "misprint without a repair or a reason"))
        if f["cause"] == "error" and not any(r.counterexample for r in rs):
            unsupported.append((f["id"], "error without a counterexample"))
        if f["cause"] == "transcription" and not all(r.transcription or r.readings for r in rs if r.cause != "inherited"):
            unsupported.append((f["id"], "transcription without a note of what was reconstructed"))
        if f["cause"] == "hidden_assumption" and not f["assumption"]:
            unsupported.append((f["id"], "hidden assumption not named"))
    assert unsupported == []


def test_every_discrepancy_shows_a_correct_form(audited):
    empty = [r.id for r in audited if r.verdict == "discrepancy" and (not r.derived.strip() or PLACEHOLDER.match(r.derived))]
    assert empty == []


def test_findings_are_fewer_than_the_discrepancies_they_explain(audited, findings):
    discrepancies = sum(r.verdict == "discrepancy" for r in audited)
    assert sum(len(f["claims"]) for f in findings) == discrepancies
    assert len(findings) < discrepancies


def test_placeholder_pattern():
    assert PLACEHOLDER.match("s = s") and PLACEHOLDER.match("$a_{1} = a_{1}$")
    assert not PLACEHOLDER.match("s = \\operatorname{sgn} \\det A")


def test_the_readme_findings_table_is_the_engines(findings):
    """README.md's findings table is `python -m eqaudit.findings report/audit.json`, never edited by hand."""
    from pathlib import Path
    from eqaudit.findings import markdown_table
    readme = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    assert markdown_table(findings) in readme
