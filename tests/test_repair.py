"""The repair search finds typos planted in formulas of our own, and only real repairs."""
from __future__ import annotations

import pytest
import sympy as sp

from eqaudit import repair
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


ZK = "(-(a1*b1 + a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^2) - k'^2*(a1'^2 + a3'^2))"


@pytest.mark.parametrize("formula, factor, repair", [
    (f"Zk = 3*{ZK}", "3/2", "multiply"),
    (f"Zk = -2*{ZK}", None, "flip the sign of"),
    (f"Zk = {ZK}", "1/2", "multiply"),
])
def test_a_depth_off_by_a_factor_or_a_sign_is_a_discrepancy(formula, factor, repair):
    """Z_k is a depth, not a homogeneous quantity: 3/2 of it, or its negative, is simply wrong."""
    r = judge(find(CLAIMS, "lzk.theorem2.1"), formula=formula)
    assert r.verdict == "discrepancy" and r.up_to is None
    assert ("the opposite sign" if factor is None else f"{factor} times the derived value") in r.summary
    assert any(e.startswith(repair) for e in r.repairs), r.repairs
    fixed = judge(find(CLAIMS, "lzk.theorem2.1"), formula=f"Zk = 2*{ZK}")
    assert fixed.verdict == "confirmed"


def test_strict_check_fails_on_a_scale_error():
    assert main(["check", "lzk.theorem2.1", f"Zk = 3*{ZK}", "--strict"]) == 1


def test_a_condition_is_defined_up_to_scale():
    """hyp1 is a condition X != 0: 3 X != 0 is the same condition (declared ``defined_up_to="scale"``)."""
    claim = find(CLAIMS, "lzk.theorem2.1.hyp1")
    target = claim.target()
    assert target.defined_up_to == "scale"
    printed = judge(claim)
    lhs = claim.formula.split("!=")[0] if "!=" in claim.formula else claim.formula.split("=")[0]
    r = judge(claim, formula=f"3*({lhs}) = 0")
    assert r.verdict in ("confirmed", "confirmed_up_to") and printed.verdict in ("confirmed", "confirmed_up_to")


def test_two_typos_in_two_entries_are_repaired_by_a_pair_of_edits():
    r = judge(find(CLAIMS, "lzk.def.a"),
              formula="Matrix([a1, a2, a3]) = Matrix([r1*e1 + r4*e2 + r8, r2*e1 + r5*e2 + r8, r3*e1 + r6*e1 + r9])")
    assert r.verdict == "discrepancy" and "None of" in r.summary and "Pairs:" in r.summary
    assert "replace $r_{8}$ by $r_{7}$ in entry 1, and replace $e_{1}$ by $e_{2}$ in entry 3 in $e_{1} r_{6}$" in r.repairs, \
        r.repairs   # entry 3 has two e_1: the one of the term e_1 r_6 (r_6 belongs with e_2)


def test_when_no_pair_repairs_it_the_summary_says_what_was_searched():
    r = judge(find(CLAIMS, "lzk.theorem2.1"),
              formula="Zk = 2*(-(a1*b1 - a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^3) - k'^2*(a1'^2 + a3'^2))")
    assert r.verdict == "discrepancy" and r.repairs == []
    assert "None of" in r.summary and ("No pair among" in r.summary or "Pairs:" in r.summary)


@pytest.mark.parametrize("claim_id, formula, repair", [
    # an index transposition: a1 and a3 exchanged everywhere (both occur in the formula)
    ("lzk.theorem2.1", "Zk = 2*(-(a3*b1 + a1*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^2) - k'^2*(a1'^2 + a3'^2))",
     "swap $a_{1}$ and $a_{3}$ everywhere"),
    # an exponent's sign
    ("lzk.theorem2.1", "Zk = 2*(-(a1*b1 + a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^(-2)) - k'^2*(a1'^2 + a3'^2))",
     "change the exponent of $a_{3}$ from -2 to 2"),
])
def test_new_edit_kinds_are_found(claim_id, formula, repair):
    r = judge(find(CLAIMS, claim_id), formula=formula)
    assert r.verdict == "discrepancy"
    assert any(e.startswith(repair) for e in r.repairs), r.repairs


def test_every_reported_repair_really_repairs(capsys):
    r = judge(find(CLAIMS, "lzk.def.b3"))
    assert r.repairs == ["replace $r_{8}$ by $r_{9}$"]
    assert main(["check", "lzk.def.b3", "b3 = -(r3*Tx + r6*Ty + r9*Tz + Zc)"]) == 0
    assert "confirmed" in capsys.readouterr().out


PYTHAGORAS = str(__import__("pathlib").Path(__file__).resolve().parents[1] / "examples" / "pythagoras.py")


@pytest.mark.parametrize("formula, expected", [("c^2 = 2*(a^2 + b^2)", "multiply"), ("c^2 = -(a^2 + b^2)", "flip the sign")])
def test_a_scaled_or_negated_hypotenuse_is_a_discrepancy(formula, expected, capsys):
    """c² is a length squared, not a quantity defined up to scale: `--strict` fails with the repair."""
    assert main(["check", "demo.pythagoras", formula, "--module", PYTHAGORAS, "--strict"]) == 1
    out = capsys.readouterr().out
    assert "discrepancy" in out and f"repair: {expected}" in out


def test_a_rotation_off_by_an_overall_sign_is_a_discrepancy():
    r = judge(find(CLAIMS, "lzk.Rtheta"),
              formula="Matrix([[-cos(theta), 0, -sin(theta)], [0, -1, 0], [sin(theta), 0, -cos(theta)]])")
    assert r.verdict == "discrepancy" and r.up_to is None
    assert any("flip the sign" in e for e in r.repairs), r.repairs


def test_an_edit_that_makes_an_identity_is_no_repair():
    """k13 = k23 k12 (A23 A12)_33 (Part III) cannot be repaired by one or two edits: the printed (37)'s
    pair 'drop k23, replace k12 by k13' gives k13 = k13, which holds on every model and says nothing."""
    from eqaudit.repair import tautology
    from eqaudit.statement import Statement
    k12, k13, k21 = sp.symbols("k12 k13 k21")
    assert tautology(Statement(sp.Eq(k13, k13))) and tautology(Statement(sp.Eq(k12 * k21 / k21, k12, evaluate=False)))
    assert tautology(Statement(sp.Eq(k12 * k13 / (k13 * k21), k12 / k21, evaluate=False)))
    assert not tautology(Statement(sp.Eq(k13, k12 * k21)))
    for cid in ("th3.eq35.k", "th3.eq37"):
        r = judge(find(CLAIMS, cid))
        assert r.verdict == "discrepancy" and r.repairs == [], (cid, r.repairs)


def test_the_same_slip_made_twice_is_paired_first():
    """A lost prime on both coordinates of a point (X'_0 for X_0 and Y'_0 for Y_0) is one slip made twice: the
    two replacements are parallel, and a replacement in the same family or of another change is not."""
    X0, X0p, Y0, Y0p, Y1, Y1p = sp.symbols("X0 X0' Y0 Y0' Y1 Y1'")
    edit = lambda old, new: repair.Edit("replace {} by {}", (old, new), "")  # noqa: E731
    assert repair.parallel(edit(Y0p, Y0), edit(X0p, X0))
    assert not repair.parallel(edit(Y0p, Y0), edit(Y1p, Y1))      # the same family
    assert not repair.parallel(edit(Y0p, Y0), edit(X0, X0p))      # the opposite change
    assert not repair.parallel(edit(Y0p, Y0), repair.Edit("multiply {} by {}", (X0p, X0), ""))
