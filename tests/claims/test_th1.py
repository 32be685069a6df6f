"""Tsai & Huang Part I: every th1 verdict pinned, and the key findings asserted."""
from __future__ import annotations

import pytest
import sympy as sp

import numpy as np

from eqaudit.claims.th1.section4 import printed_24
from eqaudit.derivations.th1 import elimination as p, example as ex, lie, roots as rt
from pins import pinned

VERDICTS = {
    "th1.eq1": "discrepancy",
    "th1.eq4": "confirmed",
    "th1.eq7": "confirmed",
    "th1.eq9": "confirmed",
    "th1.eq10": "confirmed",
    "th1.eq11": "confirmed",
    "th1.eq12.a1": "confirmed",
    "th1.eq12.a2": "confirmed",
    "th1.eq12.a3": "confirmed",
    "th1.eq12.a6": "confirmed",
    "th1.eq12.a7": "confirmed",
    "th1.eq12.a8": "discrepancy",
    "th1.eq12.lost": "unverifiable",
    "th1.eq12.first_order": "discrepancy",
    "th1.eq13": "confirmed",
    "th1.sec3.not_unique": "confirmed",
    "th1.eq16": "confirmed",
    "th1.eq14": "discrepancy",
    "th1.eq15.d6": "confirmed",
    "th1.eq15.d5": "confirmed",
    "th1.eq15.d4": "discrepancy",
    "th1.eq15.d3": "confirmed",
    "th1.eq15.d2": "confirmed",
    "th1.eq15.d1": "confirmed",
    "th1.eq15.d0": "confirmed",
    "th1.eq17.dy": "confirmed",
    "th1.eq17.cbar.1": "confirmed",
    "th1.eq17.cbar.2": "confirmed",
    "th1.eq17.b": "confirmed",
    "th1.eq17.a": "confirmed",
    "th1.eq17.phi1.1": "discrepancy",
    "th1.eq17.phi1.2": "discrepancy",
    "th1.eq17.phi2.1": "discrepancy",
    "th1.eq17.phi2.2": "discrepancy",
    "th1.eq17.phi3.1": "discrepancy",
    "th1.eq17.phi3.2": "discrepancy",
    "th1.eq18.dx": "discrepancy",
    "th1.eq18.dy": "discrepancy",
    "th1.eq18.a.1": "discrepancy",
    "th1.eq18.a.2": "discrepancy",
    "th1.eq18.b.1": "discrepancy",
    "th1.eq18.b.2": "discrepancy",
    "th1.eq18.c.1": "discrepancy",
    "th1.eq18.c.2": "discrepancy",
    "th1.sec3.two_real_roots": "discrepancy",
    "th1.sec3.root_solutions": "discrepancy",
    "th1.example.pure_parameters": "discrepancy",
    "th1.example.table": "discrepancy",
    "th1.example.solution1": "discrepancy",
    "th1.example.solution2": "discrepancy",
    "th1.sec4.group": "discrepancy",
    "th1.sec4.essential": "confirmed",
    "th1.sec4.identity": "confirmed",
    "th1.eq20": "confirmed",
    "th1.sec4.independent": "confirmed",
    "th1.eq21": "confirmed",
    "th1.eq22": "confirmed",
    "th1.eq24": "discrepancy",
    "th1.eq24.order": "discrepancy",
    "th1.eq25": "discrepancy",
    "th1.sec4.beta": "confirmed",
    "th1.sec5.result1": "confirmed",
    "th1.sec5.result2": "confirmed_numerically",
    "th1.sec5.result3": "confirmed",
}

test_verdict, test_every_claim_is_pinned = pinned("th1", VERDICTS)


def _values(cx):
    """A counterexample's two values: derived and published quantity, or the published equation's sides."""
    return (cx["model"], cx["published"]) if "model" in cx else (cx["left"], cx["right"])


def test_a8_repair_restores_the_missing_1_over_F(results):
    r = results["th1.eq12.a8"]
    assert any("by $F$" in e for e in r.repairs)
    assert r.counterexample and _values(r.counterexample)[0] != _values(r.counterexample)[1]


def test_d4_needs_a10_squared(results):
    assert "multiply $4 a_{10} a_{50}$ by $a_{10}$" in results["th1.eq15.d4"].repairs
    assert "coefficient of $\\Delta{x}''^{4}$: multiply $4 a_{10} a_{50}$ by $a_{10}$" in results["th1.eq14"].repairs
    assert results["th1.eq14"].finding == results["th1.eq15.d4"].finding == "th1.eq15-d4"


def test_sextic_is_irreducible_degree_six_in_the_h_combinations():
    var, coeffs = p.sextic_h()
    assert len(coeffs) == 7 and coeffs[6] != 0
    assert len(p.eliminant_factors()) == 1 and sp.degree(p.eliminant_factors()[0][0], var) == 6
    assert {s.name for c in coeffs for s in c.free_symbols} <= {"h_2", "h_3", "h_6", "a_{10}", "a_{50}"}
    h2, h3, h6, a10, a50 = p.h2, p.h3, p.h6, p.a10, p.a50
    assert sp.expand(coeffs[4] - (-h3**2 * (a50 + 5 * a10) + a10 * (2 * h6**2 - h2**2) - 3 * h2 * h3 * h6
                                  + 4 * a10**2 * a50)) == 0


def test_phi_in_17_has_the_opposite_sign(results):
    for k in ("phi1.1", "phi1.2", "phi2.1", "phi2.2", "phi3.1", "phi3.2"):
        r = results[f"th1.eq17.{k}"]
        assert r.up_to is None and r.cause == "error" and r.finding == "th1.eq17-phi-sign"
        assert f"flip the sign of $\\varphi_{{{k[3]}}}$" in r.repairs
        left, right = _values(r.counterexample)
        assert float(left) == pytest.approx(-float(right), rel=1e-12)


def test_pure_translation_closed_form():
    pt = p.pure_translation()
    assert sp.cancel(pt[p.dxpp] - p.a2 / (p.F * p.a8)) == 0
    assert sp.cancel(pt[p.dypp] - p.a4 / (p.F * p.a7)) == 0


def test_eq18_is_one_error(results):
    for k in ("dx", "dy", "a.1", "a.2", "b.1", "b.2", "c.1", "c.2"):
        r = results[f"th1.eq18.{k}"]
        assert r.cause == "error" and r.finding == "th1.eq18-k" and not r.repairs
        left, right = _values(r.counterexample)
        assert float(left) != pytest.approx(float(right), rel=1e-6)


def test_root_distribution_always_two_real_roots_true_and_swapped_among_them():
    s = rt.root_statistics()
    assert s.real_roots == {2: s.instances} and s.instances >= 1000
    assert s.true_found == s.instances and s.swap_found == s.instances and s.eigen_found == s.instances
    assert set(s.rejected) <= {"large rotation", "plane crosses the view"}   # c̄ (hence 1 + c̄ > 0) is shared
    assert set(s.valid_solutions) <= {1, 2} and sum(s.valid_solutions.values()) == s.instances
    assert s.valid_solutions.get(2, 0) > 0 and s.valid_solutions.get(1, 0) > 0
    assert rt.swap_identity()
    assert rt.arbitrary_counts() == {2: 1000}    # also for pure parameters that come from no motion


def test_example_forward_pure_parameters_swap_a2_a4_and_a4_misrounded():
    fwd = ex.forward_pure_parameters(-1)          # the sign convention of (17)
    assert round(fwd[1], 3) == 0.058 and round(fwd[3], 3) == 0.026 != ex.PRINTED_A[3]
    eq4 = ex.forward_pure_parameters(+1)          # the sign of (4): a2 and a4 exchange
    assert round(eq4[1], 3) == 0.026 and round(eq4[3], 3) == 0.058


def test_example_both_ways():
    r = ex.reproduce()
    assert np.allclose(sorted(r["forward_roots"]), [np.sqrt(0.5), 0.9], atol=1e-8)
    assert np.allclose(r["printed_roots"], [0.7583, 0.8412], atol=1e-4)
    assert np.allclose(r["corrected_roots"], [0.7109, 0.8952], atol=1e-4)   # a4 = .026: still not .707, .9
    assert r["from_forward"][1].mismatches == []           # in (17)'s convention, the example's own
    bad2 = {m.split(":")[0] for m in r["from_forward"][2].mismatches}
    assert bad2 == {"θ", "n3 = cos"}
    # in the model's (4) the table's a2 = .058, a4 = .026 are a rotation about -z (test above: +z exchanges them)
    assert [m.split(",")[0] for m in r["from_forward_eq4"][1].mismatches] == ["n3 = cos: printed 0"]
    bad2 = {m.split(":")[0] for m in r["from_forward_eq4"][2].mismatches}
    assert bad2 == {"θ", "n1 = cos", "n2 = cos", "n3 = cos"}
    theta2 = dict((n, v) for n, _, v, _, _ in r["from_forward"][2].rows)["θ"]
    assert abs(theta2 - 1.4905) < 1e-3


def test_rounding_cloud_spreads_far_beyond_the_printed_precision():
    cloud = ex.rounding_cloud()
    assert not np.isnan(cloud).any()
    assert np.ptp(cloud[:, 1]) > 0.1 and np.ptp(cloud[:, 0]) > 0.1


def test_structure_constants_are_those_of_the_projective_algebra():
    sc = lie.structure_constants()
    assert sc[(1, 2)] == {2: -1} and sc[(3, 7)] == {1: -2, 5: -1} and sc[(6, 8)] == {1: -1, 5: -2}
    assert sum(1 for v in sc.values() if not v) == 11 and lie.independence_rank() == 8


def test_24_needs_flipped_lambda7_lambda8_and_another_order():
    signs, orders = lie.order_search(printed_24())
    assert signs == (1, 1, 1, 1, 1, 1, -1, -1)
    assert len(orders) == 12 and (8, 7, 5, 4, 2, 1, 3, 6) in orders
    assert lie.ORDER_22 not in orders and lie.ORDER_22[::-1] not in orders


def test_flows_solve_their_ode(monkeypatch):
    assert lie.flow_ode_holds()
    # a flow that is not its operator's (X1's flow with the time doubled) fails the ODE, and (22) <=> (23) with it
    wrong = [H.xreplace({lie.t: 2 * lie.t}) if k == 0 else H for k, H in enumerate(lie.flows())]
    monkeypatch.setattr(lie, "flows", lambda: wrong)
    assert not lie.flow_ode_holds() and not lie.equivalence_check().holds


@pytest.mark.parametrize("claim_id, corrected", [
    ("th1.eq12.a8", "a8 = (varphi1 + b*Deltaz)/((1 + c*Deltaz)*F)"),
    ("th1.eq15.d4", "d4 = -h3^2*(a50 + 5*a10) + a10*(2*h6^2 - h2^2) - 3*h2*h3*h6 + 4*a10^2*a50"),
    ("th1.eq17.phi1.1", "varphi1 = (barc + 1)*a8*F - b''"),
    ("th1.eq17.phi3.2", "varphi3 = Deltax''*b'' - a2*(barc + 1)"),
    ("th1.eq18.dx", "Deltax'' = a2/(F*a8)"),
    ("th1.eq18.a.2", "a'' = F*a7*a8/(a1*a8 - a2*a7)"),
    ("th1.eq18.c.1", "barc = (a2*a7 - a1*a8 + a8)/(a1*a8 - a2*a7)"),
])
def test_corrected_formulas_are_confirmed(claims, claim_id, corrected):
    from eqaudit.verdict import judge
    assert judge(claims[claim_id], corrected).verdict == "confirmed"


def test_counterexamples_carry_differing_values(results):
    for cid in ("th1.eq12.a8", "th1.eq15.d4", "th1.eq18.dx", "th1.eq24"):
        left, right = _values(results[cid].counterexample)
        assert float(left) != pytest.approx(float(right), rel=1e-6)
    cx = results["th1.example.pure_parameters"].counterexample
    assert (cx["model"], cx["published"]) == ("a4 = 0.02573", "a4 = 0.027")


def test_first_order_error_grows_as_theta_squared():
    from eqaudit.derivations.th1 import checks as chk
    errs = dict(chk.first_order_errors((1, 10)))
    assert errs[1] < 5e-4 < errs[10]                  # below the example's rounding at 1°, above it at 10°
    assert 50 < errs[10] / errs[1] < 150              # ≈ (10/1)² = 100


def test_printed_14_has_other_root_counts_and_its_roots_are_not_solutions(results):
    """(14) with (15)'s printed d4 has 0, 4 or 6 real roots on some random motions, and a real root of it,
    back-substituted by (17), does not reproduce the a_i; the claims about Eq. (14) inherit th1.eq15.d4."""
    from eqaudit.claims.th1.example import printed_coefficients
    counts, first = rt.printed_root_counts(printed_coefficients(), n=200)
    assert set(counts) - {2} and first is not None and len(first["real_roots"]) != 2
    m = first["motion"]
    a = rt.pure_parameters({k: np.array(v) if k != "F" else v for k, v in m.items()})
    x = rt.roots_with(printed_coefficients())(a, m["F"])[0]
    assert np.max(np.abs(rt.reproduced(x, a, m["F"]) - a)) > 1e-4
    for cid in ("th1.sec3.two_real_roots", "th1.sec3.root_solutions"):
        assert (results[cid].verdict, results[cid].inherited_from) == ("discrepancy", "th1.eq15.d4")


def test_example_was_computed_with_the_corrected_d4():
    from eqaudit.claims.th1.example import printed_coefficients
    printed = ex.real_roots_with(printed_coefficients())
    assert np.allclose(printed, [0.4090, 2.2544], atol=1e-4)
    _, derived = p.sextic_h()
    assert np.allclose(ex.real_roots_with(derived), [np.sqrt(0.5), 0.9], atol=1e-8)


def test_g_is_not_closed_under_composition():
    a, b = (1, 0, 0, 0, 1, 0, 1, 0), (1, 0, -1, 0, 1, 0, 0, 0)
    assert (lie.matrix(a) * lie.matrix(b))[2, 2] == 0   # T_a∘T_b has no representation with the "+1" of (10)
    ev = lie.group_check()
    assert not ev.holds and ev.proved and "(X - 1)/X" in ev.details


def test_exact_rotation_does_not_explain_the_printed_a4():
    exact = ex.forward_pure_parameters_exact(-1)
    assert np.max(np.abs(exact - ex.forward_pure_parameters(-1))) < 5e-4
    assert round(exact[3], 3) == 0.026


def test_first_order_sextic_is_biased_on_exactly_rotated_data():
    from eqaudit.derivations.th1 import checks as chk
    bias = dict(chk.first_order_bias((1, 5)))
    assert 1e-4 < bias[1] < 1e-2 < bias[5]


def test_api_exact_on_rational_instances():
    """sextic() vanishes exactly at the true and the swapped Δx''; back_substitution() returns the true motion."""
    import random
    from eqaudit import rational
    from eqaudit.models.planar import F, pa, pb, pc
    rng = random.Random(3)
    var, d = p.sextic()
    back = p.back_substitution()
    for _ in range(3):
        truth = {f: rational(rng, -0.2, 0.2) for f in p.phi}
        truth.update({p.dx: rational(rng, -1, 1), p.dy: rational(rng, -1, 1), p.dz: rational(rng, 0.2, 1),
                      pa: rational(rng, -0.5, 0.5), pb: rational(rng, -0.5, 0.5), pc: rational(rng, 0.4, 1.5),
                      F: rational(rng, 0.5, 2)})
        a = {ai: e.xreplace(truth) for ai, e in zip(p.A, p.pure_parameters_rigid())}
        a[F] = truth[F]
        coeffs = [c.xreplace(a) for c in d]
        x_true = truth[p.dx] / truth[p.dz]
        x_swap = truth[pa] / truth[pc]
        assert sum(c * x_true ** k for k, c in enumerate(coeffs)) == 0
        assert sum(c * x_swap ** k for k, c in enumerate(coeffs)) == 0
        at = {**a, var: x_true}
        assert back[p.dypp].xreplace(at) == truth[p.dy] / truth[p.dz]
        assert back[p.cbar].xreplace(at) == truth[pc] * truth[p.dz]
        assert [back[f].xreplace(at) for f in p.phi] == [truth[f] for f in p.phi]


def test_eq1_is_a_seed_garble_whose_reading_is_confirmed(results):
    r = results["th1.eq1"]
    assert r.cause == "transcription" and r.finding == "th1.eq1-case"
    assert [(rd["name"], rd["verdict"]) for rd in r.readings] == [("object coordinates", "confirmed")]


def test_example_solution1_from_its_unrounded_parameters(results):
    r = results["th1.example.solution1"]
    assert (r.verdict, r.inherited_from) == ("discrepancy", "th1.eq17.phi3.1") and "0.707107, 0.900000" in r.summary
    assert r.derived.count("MISMATCH") == 1 and "n3 = cos 180.00 (printed 0, MISMATCH)" in r.derived
    t = results["th1.example.table"]
    assert t.finding == "th1.example-precision" and "0.7583, 0.8412" in t.summary
