"""Part II (seed 001): every claim's verdict pinned, and the key findings asserted."""
from __future__ import annotations

import random

import sympy as sp

from eqaudit.claims.th2.common import mat, mat_t
from eqaudit.derivations.th2 import theorems as d
from eqaudit.derivations.th2 import frames as fr
from eqaudit.derivations.th2 import numeric as nu
from eqaudit.verdict import judge
from pins import pinned

VERDICTS = {
    "th2.eq1": "confirmed",
    "th2.eq2": "confirmed",
    "th2.eq5": "confirmed",
    "th2.eq6.a1": "confirmed",
    "th2.eq6.a2": "confirmed",
    "th2.eq6.a3": "confirmed",
    "th2.eq6.a4": "confirmed",
    "th2.eq6.a5": "confirmed",
    "th2.eq6.a6": "discrepancy",
    "th2.eq6.a7": "confirmed",
    "th2.eq6.a8": "confirmed",
    "th2.eq9": "confirmed",
    "th2.eq9.k": "confirmed",
    "th2.eq10": "confirmed",
    "th2.eq13": "confirmed",
    "th2.eq14": "confirmed",
    "th2.eq15": "confirmed",
    "th2.eq16": "confirmed",
    "th2.theorem1.R": "discrepancy",
    "th2.theorem1.Delta": "discrepancy",
    "th2.theorem1.abc": "confirmed",
    "th2.theorem1.count": "confirmed_numerically",
    "th2.theorem1.condition": "discrepancy",
    "th2.eq17_18": "discrepancy",
    "th2.sphere_ellipsoid": "confirmed",
    "th2.circle_perpendicular": "discrepancy",
    "th2.lambda_nonzero": "confirmed",
    "th2.eq20": "confirmed",
    "th2.eq21": "confirmed",
    "th2.eq22": "confirmed",
    "th2.eq25": "confirmed",
    "th2.eq26": "confirmed_numerically",
    "th2.nonzero": "confirmed_numerically",
    "th2.eq26.x": "confirmed_numerically",
    "th2.eq27": "confirmed_numerically",
    "th2.eq28": "confirmed_numerically",
    "th2.eq29": "confirmed",
    "th2.k_positive": "discrepancy",
    "th2.eq30.k": "confirmed_numerically",
    "th2.eq30": "confirmed_numerically",
    "th2.eq30.frame": "discrepancy",
    "th2.eq30.s": "confirmed",
    "th2.eq31": "confirmed",
    "th2.eq32": "confirmed",
    "th2.eq33": "confirmed",
    "th2.eq34": "confirmed",
    "th2.eq35": "confirmed_up_to",
    "th2.eq36": "confirmed_up_to",
    "th2.p_rank": "confirmed",
    "th2.eq36.s": "confirmed",
    "th2.eq37": "confirmed",
    "th2.eq37.unique": "confirmed",
    "th2.eq37.AV": "confirmed",
    "th2.eq38": "confirmed",
    "th2.eq39": "confirmed",
    "th2.eq40": "confirmed",
    "th2.eq40.substituted": "confirmed",
    "th2.theorem2.R": "discrepancy",
    "th2.theorem2.Delta": "discrepancy",
    "th2.theorem2.abc": "confirmed",
    "th2.theorem2.delta": "confirmed",
    "th2.theorem2.alpha": "confirmed",
    "th2.theorem2.beta": "confirmed",
    "th2.theorem2.sign": "confirmed",
    "th2.theorem2.count": "confirmed_numerically",
    "th2.theorem2.condition": "confirmed_numerically",
    "th2.two_sections": "confirmed",
    "th2.longest_axis": "confirmed",
    "th2.eq42": "confirmed",
    "th2.eq43": "confirmed",
    "th2.eq46": "confirmed",
    "th2.eq47": "confirmed_numerically",
    "th2.eq48.k": "confirmed_numerically",
    "th2.eq49": "confirmed_numerically",
    "th2.eq50": "confirmed",
    "th2.eq51": "confirmed",
    "th2.eq52": "confirmed",
    "th2.eq52.unique": "discrepancy",
    "th2.eq53": "confirmed",
    "th2.eq54": "discrepancy",
    "th2.eq55": "confirmed",
    "th2.eq56": "confirmed",
    "th2.eq59": "discrepancy",
    "th2.eq60": "discrepancy",
    "th2.eq61": "discrepancy",
    "th2.eq62": "discrepancy",
    "th2.eq63.substituted": "discrepancy",
    "th2.theorem3.R": "discrepancy",
    "th2.theorem3.anywhere": "confirmed",
    "th2.eq69": "confirmed",
    "th2.eq70": "confirmed",
    "th2.theorem3.condition": "discrepancy",
    "th2.eq64": "confirmed",
    "th2.eq65_66": "discrepancy",
    "th2.eq67": "discrepancy",
    "th2.eq68": "discrepancy",
    "th2.eq68.coefficients": "discrepancy",
    "th2.conclusions.unique": "discrepancy",
}

test_verdict, test_every_claim_is_pinned = pinned("th2", VERDICTS)


def test_a6_sign_of_n1_sin_theta_is_the_repair(results):
    r = results["th2.eq6.a6"]
    assert len(r.repairs) == 1 and "flip the sign" in r.repairs[0] and "n_{1}" in r.repairs[0]


def test_eq54_repaired_by_flipping_alpha(results):
    assert any("alpha" in e for e in results["th2.eq54"].repairs)


def test_eq63_needs_lambda1_on_the_left_and_w_squared(claims):
    """(63) substituted holds (as a condition, up to its scale) with λ1 on the left and (58)'s w²h in the fractions,
    and with neither fix alone; with λ1 on the left and wh it is what (61), (62) as printed give."""
    frac = {p: f"{p}*delta/(1 + {p}*(1 + delta^2))" for p in ("w*h", "w^2*h")}
    cl = claims["th2.eq63.substituted"]
    verdicts = {(left, p): judge(cl, f"{frac[p]}*{left}/lambda2 = {frac[p]}*(-s*lambda3)/lambda2").verdict
                for left in ("lambda1", "lambda3") for p in frac}
    assert verdicts == {("lambda1", "w^2*h"): "confirmed_up_to", ("lambda1", "w*h"): "discrepancy",
                        ("lambda3", "w^2*h"): "discrepancy", ("lambda3", "w*h"): "discrepancy"}
    w, h, dl, s_, l1, l2, l3 = d.w, fr.h, d.delta, d.s, *d.lam
    printed61 = w * h * dl / (1 + w * h * (1 + dl**2)) * l1 / l2       # (61), (62) as printed
    printed62 = w * h / (1 + w * h * (1 + dl**2)) * l3 / l2
    left = w * h * dl / (1 + w * h * (1 + dl**2)) * (l1 + s_ * l3) / l2   # λ1 on the left, minus the right side
    assert sp.simplify(-printed61 - s_ * dl * printed62 + left) == 0


def test_theorem2_two_of_eight_sign_choices_and_truth_found():
    t = nu.tally("II", 30)
    assert t.candidates == 8 and t.consistent_counts == (2,)
    assert t.truth_found == t.derived_agree == t.instances


def test_theorem1_unique_and_theorem3_pure_rotation():
    for case, n in (("I", 1), ("III", 1)):
        t = nu.tally(case, 30)
        assert t.consistent_counts == (n,) and t.truth_found == t.instances


def test_theorem3_fails_for_the_reflection_family():
    t = nu.tally("III-", 20)
    assert t.consistent_counts == (0,) and t.truth_found == 0 and t.derived_agree == t.instances


def test_negative_k_motions_are_missed():
    t = nu.tally("II", 10, k_positive=False)
    assert t.truth_found == 0


def test_eq35_eq36_hold_with_eigenvectors_as_rows(results):
    for cid in ("th2.eq35", "th2.eq36"):
        assert results[cid].up_to.startswith("convention: Q's rows are the eigenvectors") and results[cid].proof


def test_eq65_66_holds_in_the_V_frame_and_fails_for_pure_rotations(claims):
    f = (f"Matrix([xn', yn', zn']) = {mat_t('V')}*{mat('R')}*{mat('V')}*Matrix([xn, yn, zn])"
         f" + {mat_t('V')}*Matrix([Deltax, Deltay, Deltaz])")
    assert judge(claims["th2.eq65_66"], f).verdict == "confirmed"
    # with (23)'s R' = U^T R V the frames mix even when Δ = 0 (a pure rotation, det A > 0)
    sc, v = fr.scene("III0"), fr.frame_values("III0")
    p = sc.draw(random.Random(3))
    at = {k: e.xreplace(p) for k, e in v.items()}
    U, V, R = (M.xreplace(at) for M in (d.U, d.V, d.Rs))
    printed = U.T * R * V * d.xn.xreplace(at)
    assert [sp.nsimplify(e) for e in d.T.xreplace(at)] == [0, 0, 0]
    assert any(sp.simplify(a - b) != 0 for a, b in zip(printed, d.xnp.xreplace(at)))
