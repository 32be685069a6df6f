"""Li, Zang, Klette (turntable paper): every lzk verdict pinned, and the key findings asserted."""
from __future__ import annotations

import mpmath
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
    'lzk.axis': 'confirmed',
    'lzk.Rtheta': 'confirmed',
    'lzk.rotation': 'confirmed',
    'lzk.eq5': 'confirmed',
    'lzk.angle': 'confirmed_numerically',
    'lzk.theorem2.1': 'confirmed',
    "lzk.theorem2.1.Zk'": 'confirmed',
    'lzk.theorem2.1.hyp1': 'confirmed',
    'lzk.theorem2.1.hyp2': 'confirmed_numerically',
    'lzk.theorem2.1.hyp3': 'confirmed',
    'lzk.theorem2.1.hyp4': 'discrepancy',
    'lzk.def.e': 'confirmed',
    'lzk.def.a': 'confirmed',
    "lzk.def.a'": 'confirmed',
    'lzk.def.b1': 'confirmed',
    'lzk.def.b2': 'confirmed',
    'lzk.def.b3': 'discrepancy',
    "lzk.def.b'": 'confirmed',
    "lzk.def.k'": 'confirmed',
    'lzk.eq20': 'confirmed',
    'lzk.eq21': 'discrepancy',
    'lzk.eq22': 'confirmed',
    'lzk.eq23': 'confirmed',
    'lzk.eq24': 'confirmed',
    'lzk.eq25': 'confirmed',
    'lzk.eq26': 'confirmed',
    'lzk.eq27': 'confirmed',
    'lzk.eq28': 'confirmed',
    'lzk.eq28.from': 'discrepancy',
    'lzk.eq29': 'confirmed',
    'lzk.eq29.from': 'discrepancy',
    'lzk.eq30': 'confirmed',
    'lzk.eq31.sides': 'discrepancy',
    'lzk.eq31': 'confirmed',
    'lzk.eq32': 'confirmed',
    'lzk.eq33': 'confirmed',
    'lzk.eq34': 'confirmed',
    'lzk.quadratic': 'confirmed',
    'lzk.hyp3.used': 'confirmed_up_to',
    'lzk.zk.form1': 'confirmed',
    'lzk.zk.form2': 'confirmed',
    'lzk.eq6': 'confirmed',
    'lzk.eq7': 'confirmed',
    'lzk.eq8': 'confirmed',
    'lzk.eq9': 'confirmed',
    'lzk.eq9.middle': 'confirmed',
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
    'lzk.eq19.cardano': 'discrepancy',
    'lzk.theta': 'confirmed',
    'lzk.ref5.eq29': 'unverifiable',
}

test_verdict, test_every_claim_is_pinned = pinned("lzk", VERDICTS)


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


def test_cardano_is_valid_in_real_arithmetic_for_the_corrected_cubic(results):
    summary = results["lzk.eq19.cardano"].summary
    assert "−∏ disc(factor) = 4 > 0" in summary and "the formula equals the physical root at 24" in summary


def test_eq13_ratio_holds_although_z1_loses_b3(results):
    assert results["lzk.eq13.ratio"].verdict == "confirmed" and results["lzk.eq17.ratio"].verdict == "confirmed"


def test_depth_formula_recovers_the_depth_and_the_angle():
    z, zp = d2.depth()
    with mpmath.workdps(50):
        for p in d2.SCENE.points(24, 50):
            assert abs(evaluate(z, p) - p[d2.Zk]) < mpmath.mpf(10) ** -40
            assert abs(evaluate(zp, p) - p[d2.Zkp]) < mpmath.mpf(10) ** -40
            assert abs(evaluate(d2.rotation_angle(), p) - p[d2.theta]) < mpmath.mpf(10) ** -40


def test_reference5_is_unverifiable_and_points_to_a_check(results):
    r = results["lzk.ref5.eq29"]
    assert "eqaudit check lzk.theta" in r.summary
    assert "arctan" in r.derived
