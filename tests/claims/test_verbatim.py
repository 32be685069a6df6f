"""Every claim's printed field is copied from the seed lines it names (issue: verdicts judged as printed).

Formula fragments must appear exactly in those lines, up to whitespace and ``$`` delimiters;
fragments may be joined only by ", ", "; " or ``\\text{…}``, and prose quotations mark
omissions with "…".  A claim composed by the auditor says so in ``composed``.
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from eqaudit.registry import builtin_claims

SEEDS = Path(__file__).resolve().parents[2] / "claims" / "seeds"
JOINS = re.compile(r",\s|;\s|\\text\{[^{}]*\}|…")
CLAIMS = builtin_claims()


def _norm(text: str) -> str:
    return re.sub(r"\s+|\$", "", text)


def fragments(printed: str) -> list[str]:
    """The pieces of a printed field that must each occur in the seed: the formula fragments between
    the joins, and the prose inside each ``\\text{…}`` (a field written as prose is checked too)."""
    prose = [p for inner in re.findall(r"\\text\{([^{}]*)\}", printed) for p in inner.split("…")]
    return [f for f in JOINS.split(printed) + prose if _norm(f)]


def seed_text(source: str, lines: tuple[int, int]) -> str:
    first, last = lines
    text = (SEEDS / source).read_text(encoding="utf-8").splitlines()
    assert 1 <= first <= last <= len(text), f"seed_lines {lines} outside {source} ({len(text)} lines)"
    return "\n".join(text[first - 1:last])


def test_fragments_split_only_at_the_allowed_joins():
    assert fragments(r"x_u = \frac{fX_k}{Z_k} \text{ and } y_u = \frac{fY_k}{Z_k}") == \
        [r"x_u = \frac{fX_k}{Z_k} ", r" y_u = \frac{fY_k}{Z_k}", " and "]
    assert fragments("it can never be zero … so P has rank 2") == ["it can never be zero ", " so P has rank 2"]


@pytest.mark.parametrize("claim", CLAIMS, ids=[c.id for c in CLAIMS])
def test_printed_field_is_verbatim_from_its_seed_lines(claim):
    assert claim.seed_lines, f"{claim.id} names no seed_lines"
    seed = _norm(seed_text(claim.source, claim.seed_lines))
    missing = [f for f in fragments(claim.latex) if _norm(f) not in seed]
    assert not missing, f"{claim.id}: not in seed lines {claim.seed_lines}: {missing}"
