"""The two tests every per-paper pin file needs, written once.

``test_verdict, test_every_claim_is_pinned = pinned("th2", VERDICTS)`` in a test module
gives one test per pinned claim (id ``test_verdict[th2.eq1]``), each comparing the
verdict the engine computes with the pinned one, and one test that the pins cover
exactly the paper's registered claims (none missing, none stale).
"""
from __future__ import annotations

import pytest


def pinned(paper: str, verdicts: dict[str, str]):
    """(test_verdict, test_every_claim_is_pinned) for the claims ``paper.*`` pinned in ``verdicts``."""
    prefix = f"{paper}."
    stray = sorted(c for c in verdicts if not c.startswith(prefix))
    if stray:
        raise ValueError(f"pins of paper {paper!r} name claims of another paper: {stray}")

    @pytest.mark.parametrize("claim_id", list(verdicts))
    def test_verdict(results, claim_id):
        assert results[claim_id].verdict == verdicts[claim_id], results[claim_id].summary

    def test_every_claim_is_pinned(claims):
        registered = {c for c in claims if c.startswith(prefix)}
        assert {"unpinned": sorted(registered - set(verdicts)), "stale": sorted(set(verdicts) - registered)} == \
            {"unpinned": [], "stale": []}

    return test_verdict, test_every_claim_is_pinned
