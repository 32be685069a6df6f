"""Li, Zang, Klette (turntable paper): every lzk verdict pinned, and the key findings asserted."""
from __future__ import annotations

import mpmath
import pytest
import sympy as sp

from eqaudit.derivations.lzk import section2 as d2
from eqaudit.derivations.lzk import section3 as d3
from eqaudit.numeric import evaluate
from pins import pinned

VERDICTS = {
    'lzk.sensor': 'confirmed',
    'lzk.sensor.xv1': 'discrepancy',
    'lzk.sensor.yv1': 'discrepancy',
    'lzk.sensor.xv2': 'discrepancy',
    'lzk.sensor.yv2': 'discrepancy',
    'lzk.distortion': 'confirmed',
    'lzk.distortion.D': 'confirmed',
    'lzk.undistort': 'confirmed',
    'lzk.projection': 'confirmed',
    'lzk.eq1': 'confirmed',
    'lzk.eq2': 'confirmed',
    'lzk.extrinsics': 'confirmed',
    'lzk.eq3': 'confirmed',
    'lzk.eq4': 'confirmed',
    'lzk.Rtheta': 'confirmed',
    'lzk.rotation': 'confirmed',
    'lzk.eq5': 'confirmed',
    'lzk.angle': 'confirmed_numerically',
    'lzk.theorem2.1': 'confirmed',
    "lzk.theorem2.1.Zk'": 'confirmed',
    'lzk.theorem2.1.hyp1': 'confirmed',
    'lzk.theorem2.1.hyp2': 'confirmed',
    'lzk.theorem2.1.hyp3': 'confirmed',
    'lzk.theorem2.1.hyp4': 'confirmed',
    'lzk.def.e': 'confirmed',
    'lzk.def.a': 'confirmed',
    "lzk.def.a'": 'confirmed',
    'lzk.def.b1': 'confirmed',
    'lzk.def.b2': 'confirmed',
    'lzk.def.b3': 'discrepancy',
    "lzk.def.b'": 'confirmed',
    "lzk.def.k'": 'confirmed',
    'lzk.eq20': 'confirmed',
    'lzk.eq21': 'confirmed',
    'lzk.eq22': 'confirmed',
    'lzk.eq23': 'confirmed',
    'lzk.eq24': 'confirmed',
    'lzk.eq25': 'confirmed',
    'lzk.eq26': 'confirmed',
    'lzk.eq27': 'confirmed',
    'lzk.eq28': 'confirmed',
    'lzk.eq29': 'confirmed',
    'lzk.eq30': 'confirmed',
    'lzk.eq31': 'confirmed',
    'lzk.eq32': 'confirmed',
    'lzk.eq33': 'confirmed',
    'lzk.eq34': 'confirmed',
    'lzk.quadratic': 'confirmed',
    'lzk.hyp3.used': 'confirmed',
    'lzk.zk.form1': 'confirmed',
    'lzk.eq6': 'confirmed',
    'lzk.eq7': 'confirmed',
    'lzk.eq8': 'confirmed',
    'lzk.eq9': 'confirmed',
    'lzk.eq10.form1': 'confirmed',
    'lzk.eq10': 'confirmed',
    'lzk.eq11': 'confirmed',
    'lzk.eq12': 'confirmed',
    'lzk.eq13': 'discrepancy',
    'lzk.eq13.ratio': 'confirmed',
    'lzk.eq14': 'confirmed',
    'lzk.eq15': 'confirmed',
    'lzk.eq16': 'confirmed',
    'lzk.eq17': 'discrepancy',
    'lzk.eq17.ratio': 'confirmed',
    'lzk.eq18': 'discrepancy',
    'lzk.eq18.leading': 'confirmed',
    'lzk.eq19': 'discrepancy',
    'lzk.eq19.cardano': 'confirmed',
    'lzk.theta': 'confirmed',
    'lzk.ref5.eq29': 'unverifiable',
}

test_verdict, test_every_claim_is_pinned = pinned("lzk", VERDICTS)


def test_b3_typo_is_r8_for_r9(results):
    r = results["lzk.def.b3"]
    assert r.repairs == ["replace $r_{8}$ by $r_{9}$"]
    assert r.counterexample["model"] != r.counterexample["published"]


@pytest.mark.parametrize("claim_id, factor", [("lzk.sensor.xv1", "d'_{x}"), ("lzk.sensor.yv1", "d_{y}")])
def test_sensor_inversion_forgets_to_scale_the_centre(results, claim_id, factor):
    assert results[claim_id].repairs == [f"multiply $- c_{{{claim_id[-3]}}}$ by ${factor}$"]


def test_cubic_x2_coefficient_has_a_sign_error(results):
    r = results["lzk.eq18"]
    assert r.repairs == ["coefficient of $x^{2}$: flip the sign of the term $- b_{2} c_{2}$"]
    assert r.counterexample["coefficient"] == "coefficient of $x^{2}$"
    assert any("x^{2} + 1" in n and "no physical solution" in n for n in r.notes)
    assert any(n.startswith("Simplest equivalent form") for n in r.notes)


def test_cubic_factors_into_circle_points_and_a_linear_factor():
    _, factors = sp.factor_list(d3.angle_polynomial(), d3.x)
    degrees = sorted(sp.degree(f, d3.x) for f, _ in factors if f.has(d3.x))
    assert degrees == [1, 2]
    assert any(sp.expand(f - (d3.x**2 + 1)) == 0 for f, _ in factors)


def test_closed_form_angle_matches_the_model():
    with mpmath.workdps(50):
        for p in d3.SCENE.points(24, 50):
            assert abs(evaluate(2 * sp.atan(d3.tan_half_angle()), p) - p[d3.theta]) < mpmath.mpf(10) ** -40


def test_cardano_with_printed_coefficients_is_wrong_and_one_sign_fixes_it(results):
    r = results["lzk.eq19"]
    assert r.repairs == ["flip the sign of the term $- b_{2} c_{2}$ (in the definition of $f$)"]
    assert "not defined at" in r.counterexample["note"]


def test_cardano_is_valid_in_real_arithmetic_for_the_corrected_cubic(results):
    assert "−∏ disc(factor) = 4 > 0" in results["lzk.eq19.cardano"].summary


def test_eq13_loses_the_factor_b3_but_the_ratio_holds(results):
    assert "multiply" in results["lzk.eq13"].repairs[0] and results["lzk.eq13"].repairs[0].endswith("by $b_{3}$")
    assert results["lzk.eq13.ratio"].verdict == "confirmed"


def test_depth_formula_recovers_the_depth_and_the_angle():
    z, zp = d2.depth()
    with mpmath.workdps(50):
        for p in d2.SCENE.points(24, 50):
            assert abs(evaluate(z, p) - p[d2.Zk]) < mpmath.mpf(10) ** -40
            assert abs(evaluate(zp, p) - p[d2.Zkp]) < mpmath.mpf(10) ** -40
            assert abs(evaluate(d2.rotation_angle(), p) - p[d2.theta]) < mpmath.mpf(10) ** -40


def test_hypothesis4_is_reconstructed_and_says_so(results):
    r = results["lzk.theorem2.1.hyp4"]
    assert "reconstructed" in r.transcription.lower() or "Reconstructed" in r.transcription
    assert r.verdict == "confirmed"


def test_reference5_is_unverifiable_and_points_to_a_check(results):
    r = results["lzk.ref5.eq29"]
    assert "eqaudit check lzk.theta" in r.summary
    assert "arctan" in r.derived
