"""The repair search finds typos planted in formulas of our own, and only real repairs."""
from __future__ import annotations

import pytest

from eqaudit.cli import main
from eqaudit.registry import builtin_claims, find
from eqaudit.verdict import judge

CLAIMS = builtin_claims()

# (claim whose derivation is the reference, planted formula, a repair the search must report)
PLANTED = [
    ("lzk.theorem2.1", "Zk = 2*(-(a1*b1 + a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^2) - k'^2*(a1'^2 + a2'^2))",
     "replace $a'_{2}$ by $a'_{3}$"),
    ("lzk.theorem2.1", "Zk = 2*(-(a1*b1 - a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^2) - k'^2*(a1'^2 + a3'^2))",
     "flip the sign of the term $2 a_{3} b_{3}$"),  # SymPy distributes the 2 when it reads the formula
    ("lzk.theorem2.1", "Zk = 2*(-(a1*b1 + a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^3) - k'^2*(a1'^2 + a3'^2))",
     "change the exponent of $a_{3}$ from 3 to 2"),
    ("lzk.theorem2.1", "Zk = 2*(-(a1*b1 + a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^2) - k'*(a1'^2 + a3'^2))",
     "multiply $- k' \\left(a'_{1}^{2} + a'_{3}^{2}\\right)$ by $k'$"),
    ("lzk.def.b1", "b1 = -(r1*Tx + r4*Ty + r7 + Xc)", "multiply $- r_{7}$ by $T_{z}$"),
    ("lzk.eq10", "z1 = b3*(c1 - c1*cos(theta) + c2*sin(theta) + c3)/(a1*b3 - a3*b1*cos(theta) + a3*b2*sin(theta))",
     "drop the term $c_{3}$"),
    ("lzk.def.a", "Matrix([a1, a2, a3]) = Matrix([r1*e1 + r4*e2 + r7, r2*e1 + r5*e2 + r8, r3*e1 + r6*e1 + r9])",
     "replace $e_{1}$ by $e_{2}$"),
]


@pytest.mark.parametrize("claim_id, formula, repair", PLANTED)
def test_planted_typo_is_found(claim_id, formula, repair):
    r = judge(find(CLAIMS, claim_id), formula=formula)
    assert r.verdict == "discrepancy"
    assert any(e.startswith(repair) for e in r.repairs), r.repairs


def test_a_missing_constant_factor_is_a_scale_not_a_discrepancy():
    r = judge(find(CLAIMS, "lzk.theorem2.1"),
              formula="Zk = (-(a1*b1 + a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^2) - k'^2*(a1'^2 + a3'^2))")
    assert r.verdict == "confirmed_up_to" and r.up_to == "scale (published = 1/2 × derived)"


def test_two_typos_are_not_repaired_by_one_edit():
    r = judge(find(CLAIMS, "lzk.theorem2.1"),
              formula="Zk = 2*(-(a1*b1 - a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^3) - k'^2*(a1'^2 + a3'^2))")
    assert r.verdict == "discrepancy" and r.repairs == []
    assert "None of" in r.summary


def test_every_reported_repair_really_repairs(capsys):
    r = judge(find(CLAIMS, "lzk.def.b3"))
    assert r.repairs == ["replace $r_{8}$ by $r_{9}$"]
    assert main(["check", "lzk.def.b3", "b3 = -(r3*Tx + r6*Ty + r9*Tz + Zc)"]) == 0
    assert "confirmed" in capsys.readouterr().out
