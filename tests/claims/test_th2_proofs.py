"""Part II's frame claims proved on the model: the field of rational functions of the SVD-frame scenes.

Each proof must be the claim's own: a planted typo (a sign, a factor, a dropped s or |.|) is not proved,
and the signs of Theorem II's square roots rest on the stated hypothesis λ1 - sλ3 > 0.
"""
from __future__ import annotations

import dataclasses

import mpmath
import pytest
import sympy as sp

from eqaudit import algebra, compare
from eqaudit.derivations.th2.theorems import lam, s
from eqaudit.published import published_statement
from eqaudit.verdict import judge

FRAME_PROOFS = ["th2.eq13", "th2.eq14", "th2.eq15", "th2.eq22", "th2.eq25", "th2.eq34", "th2.eq36.s",
                "th2.eq37.AV", "th2.eq39", "th2.eq40", "th2.theorem2.abc", "th2.eq43", "th2.eq46", "th2.eq50",
                "th2.eq51"]
RADICALS = ["th2.eq36.s", "th2.theorem2.abc"]
STATEMENTS = ["th2.theorem2.abc"]   # judged on frames.statement_scene

MUTANTS = [  # (claim, printed text, planted typo)
    ("th2.theorem2.R", "be = -dd/abs(dd)*sqrt(1 - al^2)", "be = dd/abs(dd)*sqrt(1 - al^2)"),
    ("th2.theorem2.R", "dd = delta/abs(delta)*sqrt(", "dd = -delta/abs(delta)*sqrt("),
    ("th2.theorem2.Delta", "be = -dd/abs(dd)*sqrt(1 - al^2)", "be = -sqrt(1 - al^2)"),
    ("th2.theorem2.abc", "dd = delta/abs(delta)*sqrt(", "dd = sqrt("),
    ("th2.eq36.s", "/abs(", "/("),
    ("th2.eq49", "-s*beta, 0, s*alpha", "-beta, 0, s*alpha"),  # holds for s = +1 only
    ("th2.eq14", "k^2*", "k*"),
    ("th2.eq43", "k*Matrix", "2*k*Matrix"),
    ("th2.eq25", "k*lambda3 - w*Deltaz'", "k*lambda3 + w*Deltaz'"),
]


def _statement(claim, formula=None):
    target = claim.target()
    return published_statement(claim, target.namespace, formula), target


@pytest.mark.parametrize("claim_id", FRAME_PROOFS)
def test_frame_claims_are_proved_for_both_signs_of_s(results, claim_id):
    r = results[claim_id]
    assert r.verdict == "confirmed", r.summary
    signs = ("s_f = 1, sigma_k = 1 and s_f = 1, sigma_k = -1 and s_f = -1, sigma_k = 1 and s_f = -1, sigma_k = -1"
             if claim_id in STATEMENTS else "s = 1 and s = -1")   # a statement's scene: k of either sign too
    assert "forward model substituted as rational functions" in r.proof and f"for {signs}" in r.proof
    assert ("hypotheses make positive" in r.proof) == (claim_id in RADICALS)


@pytest.mark.parametrize("claim_id", ["th2.theorem2.R", "th2.theorem2.Delta"])
def test_theorem2_R_and_Delta_are_proved_where_k_is_positive(claims, results, claim_id):
    """Judged on every motion (k of either sign) they are discrepancies (th2.k-positive); on the proof's own
    motions, k > 0, the field proves them for both signs of s, with the signs of the square roots from the
    hypotheses: what the claims' notes say ("the formula holds where k > 0")."""
    from eqaudit.derivations.th2 import frames as fr
    assert results[claim_id].verdict == "discrepancy" and "holds where k > 0" in results[claim_id].summary
    statement, target = _statement(claims[claim_id])
    proof = compare.symbolic(statement, dataclasses.replace(target, scene=fr.scene("II")))
    assert "for s = 1 and s = -1" in proof and "hypotheses make positive" in proof


@pytest.mark.parametrize("claim_id, printed, typo", MUTANTS)
def test_a_planted_typo_is_not_proved(claims, claim_id, printed, typo):
    claim = claims[claim_id]
    assert printed in claim.formula
    statement, target = _statement(claim, claim.formula.replace(printed, typo, 1))
    with mpmath.workdps(compare.DPS):
        assert compare.numeric(statement, target, target.scene.points(compare.POINTS, compare.DPS)).relation != "equal"
    assert compare.symbolic(statement, target) == ""


def test_theorem2_signs_rest_on_the_hypothesis(claims):
    """β = -sgn(δ)(1 - α²)^{1/2} needs sgn β = -sgn δ, which λ1 - sλ3 > 0 gives: (λ1 - sλ3)/λ2 = -β(δ + 1/δ)."""
    from eqaudit.derivations.th2 import frames as fr
    statement, target = _statement(claims["th2.theorem2.R"])
    scene = fr.scene("II")   # the proof's motions, k > 0 (on every motion R is a discrepancy: th2.k-positive)
    target = dataclasses.replace(target, scene=scene)
    assert compare.symbolic(statement, target)
    positive = tuple(p for p in scene.positive if p != lam[0] - s * lam[2])
    weaker = dataclasses.replace(target, scene=dataclasses.replace(scene, positive=positive))
    assert len(positive) == len(scene.positive) - 1 and compare.symbolic(statement, weaker) == ""


x, y = sp.symbols("x y")


def test_field_signs():
    free = algebra.Field((x, y), {})
    assert not free.is_zero(sp.Abs(x) - x)            # the sign of x is open
    assert free.is_zero(sp.Abs(x) ** 2 - x**2)        # ... but the identity holds for either sign
    assert free.is_zero(sp.sqrt(x**2 * (1 + y**2)**2) - sp.Abs(x) * (1 + y**2))
    assert free.is_zero(1 / sp.sqrt(4 * x**2) - 1 / (2 * sp.Abs(x)))
    assert free.is_zero(sp.Abs(1 + x**2) - 1 - x**2)  # evidently positive
    pos_y = algebra.Field((x, y), {}, positive=(y,))
    assert pos_y.is_zero(sp.Abs(x * y) - sp.Abs(x) * y)  # |x y| and |x| share their sign class once y > 0
    assert not free.is_zero(sp.Abs(x * y) - sp.Abs(x) * y)
    assert not pos_y.is_zero(sp.Abs(x) + x)
    with pytest.raises(algebra.NotRational):
        free.is_zero(sp.sqrt(x) - 1)                  # not a square: outside the field
    assert free.signs == {}                           # every branch undone


def test_field_values_and_contradictory_positives():
    f = algebra.Field((x,), {y: x**2 - 1}, positive=(y + 1,))
    assert f.is_zero(sp.Abs(y + 1) - x**2) and not f.is_zero(y - x)
    with pytest.raises(ValueError):
        algebra.Field((x,), {}, positive=(x, -x))


def test_frame_steps_are_judged_where_the_frame_is_not_built_in(claims, results):
    """(49) and the other steps that state the frame's form hold on the frame scene by construction: they are
    confirmed only numerically, at general motions whose SVD is computed (half with det A < 0, so s = -1 is tested),
    where (49) with -β for -sβ fails."""
    from eqaudit.derivations.th2 import frames as fr
    for cid in ("th2.eq26", "th2.eq26.x", "th2.eq27", "th2.eq28", "th2.eq30", "th2.eq30.k", "th2.eq47", "th2.eq48.k",
                "th2.eq49"):
        assert results[cid].verdict == "confirmed_numerically" and "by its construction" in results[cid].summary
    pts = fr.unbuilt_points("II")
    assert sum(p[s] < 0 for p in pts) >= len(pts) // 3
    statement, target = _statement(claims["th2.eq49"], claims["th2.eq49"].formula.replace("-s*beta", "-beta", 1))
    with mpmath.workdps(compare.DPS):
        assert compare.numeric(statement, target, list(pts)).relation != "equal"


@pytest.mark.parametrize("case, cid", [("I", "th2.theorem1.abc"), ("II", "th2.theorem2.abc")])
def test_statement_scenes_check_general_motions_of_either_sign_of_k(results, case, cid):
    """The theorems' statements are also judged at general motions (R, Δ and the plane drawn, the SVD of A = H/k
    computed), half with k < 0 seen from the patch's front side (det H > 0): the values there are that motion's."""
    from eqaudit.derivations.th2 import frames as fr
    from eqaudit.derivations.th2.theorems import Rs, T, U, V, a_, k
    from eqaudit.models.planar import pa, pb, pc
    pts = fr.statement_unbuilt_points(case)
    assert [p[fr.sgn_k] for p in pts].count(-1) == len(pts) // 2
    with mpmath.workdps(compare.DPS):
        for p in pts:
            mat = lambda vals: mpmath.matrix([vals[3 * i:3 * i + 3] for i in range(3)])  # noqa: E731
            H = mat([p[x] for x in Rs]) + mpmath.matrix([p[x] for x in T]) * mpmath.matrix([[p[pa], p[pb], p[pc]]])
            A = mat([p[x] for x in a_] + [1])
            Um, Vm = mat([p[x] for x in U]), mat([p[x] for x in V])
            assert mpmath.norm(H / H[2, 2] - A) < 1e-40 and mpmath.sign(p[k]) == mpmath.sign(H[2, 2]) == p[fr.sgn_k]
            assert mpmath.norm(Um * mpmath.diag([p[x] for x in lam]) * Vm.T - A) < 1e-40
            assert p[s] == mpmath.sign(mpmath.det(Um) * mpmath.det(Vm)) and p[fr.s_frame] == p[fr.sgn_k] * p[s]
            assert p[k] > 0 or mpmath.det(H) > 0
    assert f"also at {len(pts)} points drawn without" in results[cid].summary


def test_steps_before_29_hold_for_either_sign_of_k(claims, results):
    """The frame steps before (29) (which asserts k > 0) are checked at general motions half of which have k < 0:
    (27) as printed, k λ1 = ±1, holds there, while k λ1 = 1, true only for k > 0, does not."""
    from eqaudit.derivations.th2 import frames as fr
    from eqaudit.derivations.th2.theorems import k
    pts = fr.early_points("I")
    assert sum(p[k] < 0 for p in pts) == len(pts) // 2
    for cid in ("th2.eq26", "th2.eq26.x", "th2.eq27", "th2.eq28"):
        assert results[cid].verdict == "confirmed_numerically", cid
    assert judge(claims["th2.eq27"], "k*lambda1 = 1").verdict == "discrepancy"
