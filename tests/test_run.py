"""The audit's scheduler (eqaudit/run.py): one work unit per paper, outcomes back in claim order."""
from __future__ import annotations

import pytest

from eqaudit import run
from eqaudit.claim import Claim


def _claims(*ids):
    return [Claim(id=i, source="s", label="(1)", section="I", latex="x = 1", formula="x = 1", target=lambda: None)
            for i in ids]


def test_a_papers_claims_form_one_unit_in_claim_order_the_largest_first():
    claims = _claims("a.1", "b.1", "b.2", "a.2", "c.1", "b.3")
    assert run.work_units(claims, [0, 1, 2, 3, 4, 5], 2) == [[1, 2, 5], [0, 3], [4]]
    assert run.work_units(claims, [0, 2, 3, 4], 2) == [[0, 3], [2], [4]]  # cached claims are not judged


def test_fewer_papers_than_workers_gives_one_unit_per_claim():
    claims = _claims("a.1", "a.2", "b.1")
    assert run.work_units(claims, [0, 1, 2], 3) == [[0], [1], [2]]


def test_outcomes_come_back_in_claim_order_and_a_worker_error_is_raised():
    class Queue(list):
        def get(self):
            return self.pop(0)

    outcomes = Queue([(3, "r3", 0.0, None), (1, "r1", 0.0, None), (2, "r2", 0.0, None)])
    assert [o[0] for o in run._in_order(outcomes, [1, 2, 3])] == [1, 2, 3]
    failing = run._in_order(Queue([(1, "r1", 0.0, None), ValueError("worker")]), [1, 2])
    assert next(failing)[0] == 1
    with pytest.raises(ValueError, match="worker"):
        next(failing)
