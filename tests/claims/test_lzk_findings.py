"""Li, Zang, Klette (seed 000): each finding's mathematics, re-derived independently of the engine's verdicts.

Counterexamples are re-evaluated at 50 digits with the forward models written out here: the
sensor display x_b = s_x x_v/d'_x + c_x; the turntable C = R P + T, P' = T_c + R_θ (P − T_c)
(R from a quaternion); and [5]'s model z_1 a − c = R(θ)(z_2 b − c) about the vertical axis.
The standing assumptions of each section (points in front of the camera, b_3 ≠ 0, …) are
checked at the point.
"""
from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import mpmath as mp
import pytest
import sympy as sp

from eqaudit.claims.lzk import CLAIMS, findings
from eqaudit.models.rigid import quaternion_rotation
from eqaudit.verdict import judge

SEED = Path(__file__).resolve().parents[2] / "claims" / "seeds" / "000_12f33fbe4c2ed754.txt"
BY_ID = {c.id: c for c in CLAIMS}
mp.mp.dps = 50
DIGITS = mp.mpf(10) ** -40


def _mp(text):
    return mp.mpf(text)


def _params(cex):
    """A counterexample's parameters, exact: the scenes draw rationals with denominator 997 (shown to 20 digits)."""
    out = {}
    for k, v in cex["point"].items():
        q = Fraction(v).limit_denominator(1000)
        out[k] = mp.mpf(q.numerator) / q.denominator
    return out


def _section3_point(cex):
    """[5]'s model at a counterexample's parameters: a, b, c, z_1, z_2, x = tan(θ/2)."""
    p = _params(cex)
    t = p["t"]
    cs, sn = (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)
    q2 = mp.matrix([p["q_1"], p["q_2"], p["q_3"]])
    q1 = mp.matrix([[cs, -sn, 0], [sn, cs, 0], [0, 0, 1]]) * q2
    c = mp.matrix([p["c_1"], p["c_2"], p["c_3"]])
    a, b = (q1 + c) / p["s_1"], (q2 + c) / p["s_2"]
    v = {f"a{i + 1}": a[i] for i in range(3)} | {f"b{i + 1}": b[i] for i in range(3)} | {f"c{i + 1}": c[i] for i in range(3)}
    v.update(z1=p["s_1"], z2=p["s_2"], x=t, cos=cs, sin=sn)
    assert v["z1"] > 0 and v["z2"] > 0 and abs(v["b3"]) > 0 and t != 0  # Section 3's standing assumptions
    assert mp.norm(v["z1"] * a - c - q1) < DIGITS and mp.norm(v["z2"] * b - c - q2) < DIGITS  # both rays meet the point
    return v


def test_every_discrepancy_has_a_declared_root_cause(results):
    disc = [c for c in CLAIMS if results[c.id].verdict == "discrepancy"]
    assert all(c.finding is not None or c.inherited_from for c in disc)
    declared = {c.finding.id for c in CLAIMS if c.finding is not None}
    assert len(declared) < len(disc)
    assert all(results[c.id].derived and "s = s" not in results[c.id].derived for c in disc)


# --- lzk.sensor-inversion: x_v = (x_i − c_x) d'_x/s_x, y_v = (y_i − c_y) d_y --------------------------------------

XB, XV, SX, DXP, CX = sp.symbols("x_b x_v s_x d'_x c_x", positive=True)


def test_sensor_inversion_solves_the_display_and_the_printed_one_does_not():
    forward = sp.Eq(XB, SX * XV / DXP + CX)  # the sensor display (lzk.sensor, confirmed)
    inverse = sp.solve(forward, XV)[0]
    printed = (XB * DXP - CX) / SX
    assert sp.simplify(inverse - (XB - CX) * DXP / SX) == 0
    assert sp.factor(printed - inverse) == CX * (DXP - 1) / SX  # zero only for d'_x = 1 or c_x = 0
    assert sp.simplify((XB * DXP - CX * DXP) / SX - inverse) == 0  # the repair: multiply −c_x by d'_x


@pytest.mark.parametrize("claim_id, scale, centre", [
    ("lzk.sensor.xv1", "d'_{x}", "c_{x}"), ("lzk.sensor.yv1", "d_{y}", "c_{y}"),
    ("lzk.sensor.xv2", "d'_{x}", "c_{x}"), ("lzk.sensor.yv2", "d_{y}", "c_{y}")])
def test_sensor_inversion_counterexample_and_repair(results, claim_id, scale, centre):
    r = results[claim_id]
    assert r.finding == findings.F_SENSOR.id and r.cause == "error"
    assert r.repairs == [f"multiply $- {centre}$ by ${scale}$"]
    p = _params(r.counterexample)
    assert p["s_x"] > 0 and p["d'_x"] > 0 and p["d_y"] > 0 and abs(p["x_v"]) <= 1 and abs(p["y_v"]) <= 1
    if "x" in claim_id:
        xb = p["s_x"] * p["x_v"] / p["d'_x"] + p["c_x"]
        printed, true = (xb * p["d'_x"] - p["c_x"]) / p["s_x"], p["x_v"]
    else:
        yb = p["y_v"] / p["d_y"] + p["c_y"]
        printed, true = yb * p["d_y"] - p["c_y"], p["y_v"]
    assert abs(printed - true) > 1  # c_x, c_y are hundreds of pixels


# --- lzk.theorem2.1-hyp4: the condition is the leading coefficient of the quadratic in Z_k ---------------------------

def test_hyp4_reconstruction_is_the_leading_coefficient_of_the_proof():
    a1, a3, a1p, a3p, b1, b3, k, z = sp.symbols("a_1 a_3 a'_1 a'_3 b_1 b_3 k' Z_k")
    # (33) with Z'_k = k' Z_k: horizontal distance to the axis kept
    quad = sp.expand((a1p**2 + a3p**2) * (k * z) ** 2 + 2 * (a1p * b1 + a3p * b3) * k * z
                     - (a1**2 + a3**2) * z**2 - 2 * (a1 * b1 + a3 * b3) * z)
    reconstruction = a1**2 + a3**2 - k**2 * (a1p**2 + a3p**2)
    assert sp.expand(quad.coeff(z, 2) + reconstruction) == 0


def test_hyp4_names_symbols_the_paper_never_defines(results):
    lines = SEED.read_text(encoding="utf-8").splitlines()
    assert [i + 1 for i, line in enumerate(lines) if "a''" in line] == [103]  # only in the condition itself
    r = results["lzk.theorem2.1.hyp4"]
    assert (r.verdict, r.cause, r.finding) == ("discrepancy", "transcription", findings.F_HYP4.id)
    assert [(rd["name"], rd["verdict"]) for rd in r.readings] == [("Appendix A", "confirmed_up_to"),
                                                                  ("a'' as printed", "discrepancy")]


def test_hyp4_with_the_undefined_primes_read_as_squares_is_still_not_the_divisor():
    """The legible a'_1 + a'_3 of the printed condition is not a_1^2 + a_3^2: not a multiple of the leading coefficient."""
    a1, a3, a1p, a3p, k = sp.symbols("a_1 a_3 a'_1 a'_3 k'")
    judged = a1p + a3p - k**2 * (a1p**2 + a3p**2)
    leading = a1**2 + a3**2 - k**2 * (a1p**2 + a3p**2)
    assert sp.cancel(judged / leading).free_symbols  # not a constant multiple


def test_hyp4_counterexample_is_a_point_where_the_printed_condition_fails_and_the_true_one_holds(results):
    """The engine's witness: at its exact parameter point the forward model puts the point in front in both
    views, and the judged a'_1 + a'_3 - k'^2(a'_1^2 + a'_3^2) vanishes (to 1e-12) while the leading coefficient
    a_1^2 + a_3^2 - k'^2(a'_1^2 + a'_3^2) is clearly not 0: the two conditions have different zero sets."""
    from eqaudit.derivations.lzk import section2 as s2
    cx = results["lzk.theorem2.1.hyp4"].counterexample
    p = {q: sp.Rational(cx["point"][q.name]) for q in s2.SCENE.params}
    v = s2._forward(p)
    assert v[s2.Zk] > 1 and v[s2.Zkp] > 1                       # in front of the camera in both views
    a1, a3, a1p, a3p = (v[x] for x in (s2.a1, s2.a3, s2.a1p, s2.a3p))
    kp = v[s2.a2] / v[s2.a2p]
    judged = a1p + a3p - kp**2 * (a1p**2 + a3p**2)
    leading = a1**2 + a3**2 - kp**2 * (a1p**2 + a3p**2)
    assert abs(sp.N(judged, 50)) < 1e-12 and abs(sp.N(leading, 50)) > 1e-3
    assert "changes sign" in cx["published"]


# --- lzk.b3-index: the third row of −Rᵀ T − T_c has r_9 T_z -------------------------------------------------------

def test_b3_third_row_of_rt_t():
    r = sp.symbols("r_1:10")
    R, T = sp.Matrix(3, 3, r), sp.Matrix(sp.symbols("T_x T_y T_z"))
    third = (R.T * T)[2]
    assert sp.expand(third - (r[2] * T[0] + r[5] * T[1] + r[8] * T[2])) == 0
    printed = r[2] * T[0] + r[5] * T[1] + r[7] * T[2]
    assert sp.expand(printed - third - (r[7] - r[8]) * T[2]) == 0


def test_b3_counterexample_with_the_turntable_model(results):
    res = results["lzk.def.b3"]
    assert res.repairs == ["replace $r_{8}$ by $r_{9}$"] and res.finding == findings.F_B3.id
    p = _params(res.counterexample)
    R = quaternion_rotation(*sp.symbols("q_0:4"))
    Rm = mp.matrix([[sp.lambdify(sp.symbols("q_0:4"), R[i, j], "mpmath")(p["q_0"], p["q_1"], p["q_2"], p["q_3"])
                     for j in range(3)] for i in range(3)])
    T, Tc = mp.matrix([p["T_x"], p["T_y"], p["T_z"]]), mp.matrix([p["X_c"], 0, p["Z_c"]])
    t = p["t"]
    Rth = mp.matrix([[(1 - t**2) / (1 + t**2), 0, 2 * t / (1 + t**2)], [0, 1, 0], [-2 * t / (1 + t**2), 0, (1 - t**2) / (1 + t**2)]])
    P = mp.matrix([p["P_x"], p["P_y"], p["P_z"]])
    C, C2 = Rm * P + T, Rm * (Tc + Rth * (P - Tc)) + T
    assert C[2] > 1 and C2[2] > 1  # in front of the camera in both views
    b3 = (-Rm.T * T - Tc)[2]
    printed = -(Rm[0, 2] * T[0] + Rm[1, 2] * T[1] + Rm[2, 1] * T[2] + p["Z_c"])
    assert abs(b3 - _mp(res.counterexample["left"])) < DIGITS         # b3 = ..., its sides on the model
    assert abs(printed - _mp(res.counterexample["right"])) < DIGITS
    assert abs(printed - b3) > mp.mpf("1e-3")


# --- lzk.eq13-b3: (13) and (17) lose the factor b_3 -------------------------------------------------------------

@pytest.mark.parametrize("claim_id", ["lzk.eq13", "lzk.eq17"])
def test_z1_formula_misses_b3(results, claim_id):
    r = results[claim_id]
    assert r.repairs and all(e.endswith("by $b_{3}$") for e in r.repairs)
    assert r.finding == (findings.F_EQ13.id if claim_id == "lzk.eq13" else "") and \
        r.inherited_from == ("" if claim_id == "lzk.eq13" else "lzk.eq13")
    v = _section3_point(r.counterexample)
    num = v["c1"] - v["c1"] * v["cos"] + v["c2"] * v["sin"]
    den = v["a1"] * v["b3"] - v["a3"] * v["b1"] * v["cos"] + v["a3"] * v["b2"] * v["sin"]
    assert abs(v["b3"] * num / den - v["z1"]) < DIGITS  # with b_3, (10): the model's depth
    assert abs(num / den - v["z1"]) > mp.mpf("1e-3")   # as printed


# --- lzk.eq18-x2-sign and (19)'s f ---------------------------------------------------------------------------

def _cubic(v, sign):
    """(18) at the point, with the x² term −2a_3(b_1c_1 + sign·b_2c_2) (sign = −1 as printed)."""
    a1, a2, a3, b1, b2, b3, c1, c2 = (v[k] for k in ("a1", "a2", "a3", "b1", "b2", "b3", "c1", "c2"))
    return [c1 * (a2 * b3 + a3 * b2) - c2 * (a1 * b3 + a3 * b1),
            -2 * a3 * (b1 * c1 + sign * b2 * c2) + c2 * (a2 * b3 + a3 * b2) + c1 * (a1 * b3 + a3 * b1),
            -2 * a3 * (b1 * c2 - b2 * c1) + c1 * (a2 * b3 - a3 * b2) - c2 * (a1 * b3 - a3 * b1),
            c2 * (a2 * b3 - a3 * b2) + c1 * (a1 * b3 - a3 * b1)]


def test_cubic_x2_sign(results):
    r = results["lzk.eq18"]
    assert r.repairs == ["coefficient of $x^{2}$: flip the sign of the term $- b_{2} c_{2}$"]
    assert r.finding == findings.F_EQ18.id
    for cid in ("lzk.eq13", "lzk.eq19.cardano"):  # two counterexample points of Section 3
        v = _section3_point(results[cid].counterexample)
        assert abs(mp.polyval(_cubic(v, +1), v["x"])) < DIGITS   # tan(θ/2) is a root of the repaired cubic
        assert abs(mp.polyval(_cubic(v, -1), v["x"])) > mp.mpf("1e-3")


def test_eq19_inherits_the_sign_and_with_it_repaired_the_cardano_reading_holds(results):
    r = results["lzk.eq19"]
    assert (r.verdict, r.cause, r.inherited_from) == ("discrepancy", "inherited", "lzk.eq18")
    assert [(rd["name"], rd["verdict"]) for rd in r.readings] == [("as the seed sets it", "discrepancy")]
    claim = BY_ID["lzk.eq19"]
    cardano = claim.formula  # the roots closed before ∓b/2, the seed's further slip restored
    assert cardano.count("b1*c1 - b2*c2") == 1  # the x² coefficient inside f
    fixed = judge(claim, cardano.replace("f = -2*a3*(b1*c1 - b2*c2)", "f = -2*a3*(b1*c1 + b2*c2)"))
    assert fixed.verdict in ("confirmed", "confirmed_numerically"), fixed.summary


# --- lzk.eq19-radical: ∓b/2 inside the square roots -------------------------------------------------------------

def _roots(f, g, h):
    """(as the seed sets it, Cardano's) root of x³ + f x² + g x + h, written out here."""
    A, B = g - f**2 / 3, 2 * f**3 / 27 - f * g / 3 + h
    d = B**2 / 4 + A**3 / 27
    cbrt = lambda u: mp.sign(u) * abs(u) ** (mp.mpf(1) / 3)
    return cbrt(mp.sqrt(d - B / 2)) - cbrt(mp.sqrt(d + B / 2)) - f / 3, cbrt(mp.sqrt(d) - B / 2) - cbrt(mp.sqrt(d) + B / 2) - f / 3


def test_radical_as_printed_fails_on_x3_minus_8():
    printed, cardano = _roots(mp.mpf(0), mp.mpf(0), mp.mpf(-8))
    assert mp.nstr(printed, 3) == "0.134" and abs(cardano - 2) < DIGITS


def test_radical_counterexample_on_the_model(results):
    r = results["lzk.eq19.cardano"]
    assert (r.verdict, r.cause, r.finding) == ("discrepancy", "transcription", findings.F_RADICAL.id)
    v = _section3_point(r.counterexample)
    lc, *rest = _cubic(v, +1)
    printed, cardano = _roots(*(c / lc for c in rest))
    assert abs(cardano - v["x"]) < DIGITS and abs(printed - v["x"]) > mp.mpf("1e-3")
    assert abs(_mp(r.counterexample["model"]) - v["x"]) < DIGITS


# --- lzk.eq28-cites-10, lzk.eq29-cites-24: (28), (29) are rows of (20) -----------------------------------------------------------

def test_appendix_steps_follow_from_24_and_26_not_from_the_cited_equations(results):
    a1, a3, b1, b3, a1p, a3p, b1p, b3p, z, zp, th = sp.symbols("a_1 a_3 b_1 b_3 a'_1 a'_3 b'_1 b'_3 Z_k Z'_k theta")
    row1 = sp.cos(th) * (a1 * z + b1) + sp.sin(th) * (a3 * z + b3)
    row3 = -sp.sin(th) * (a1 * z + b1) + sp.cos(th) * (a3 * z + b3)
    eq24, eq26 = row1 - (a1p * zp + b1p), row3 - (a3p * zp + b3p)   # the X and Z rows of (20)
    eq28, eq29 = (a1p * zp + b1p) - row1, (a3p * zp + b3p) - row3
    assert sp.expand(eq28 + eq24) == 0 and sp.expand(eq29 + eq26) == 0
    assert not eq29.free_symbols <= eq24.free_symbols  # (24) says nothing about a'_3, b'_3
    z1, c1 = sp.symbols("z_1 c_1")  # (10) is about z_1 and c of Section 3, which (28) does not contain
    assert not ({z1, c1} & eq28.free_symbols)
    assert results["lzk.eq28.from"].repairs == ["cite (20) for (10)"]
    assert results["lzk.eq29.from"].repairs == ["cite (20) for (24)", "cite (26) for (24)"]
    c, sn = sp.Rational(3, 5), sp.Rational(4, 5)
    for cid, step, cited, finding in (("lzk.eq28.from", eq28, None, findings.F_CITES_10),
                                      ("lzk.eq29.from", eq29, eq24, findings.F_CITES_24)):
        r = results[cid]
        assert (r.verdict, r.finding) == ("discrepancy", finding.id)
        pt = {s_: sp.Rational(v) for s_ in step.free_symbols | (cited.free_symbols if cited is not None else set())
              for name, v in r.counterexample["point"].items() if s_.name == name}
        at = {sp.cos(th): c, sp.sin(th): sn}
        assert step.subs(at).subs(pt) != 0                                 # the step fails at the point ...
        if cited is not None:
            assert cited.subs(at).subs(pt) == 0                            # ... where the cited (24) holds


# --- lzk.sensor, lzk.eq21-row3: symbols the paper never defines -----------------------------------------------------

def _only_on_line(names, line):
    lines = SEED.read_text(encoding="utf-8").splitlines()
    for name in names:
        assert [i + 1 for i, text in enumerate(lines) if name in text] == [line]


def test_undefined_sensor_symbols_are_reconstructed_and_judged_as_printed_too(results):
    """x_y, y_y occur nowhere else in the paper: garbled, so read as x_v, y_v; taken as free symbols they fail."""
    _only_on_line(("x_y", "y_y"), 23)
    r = results["lzk.sensor"]
    assert (r.verdict, r.finding) == ("confirmed", "")
    assert [(rd["name"], rd["verdict"]) for rd in r.readings] == [("x_y, y_y as printed", "discrepancy")]


def test_eq21_third_row_is_a_garble_with_a_confirmed_reading(results):
    """Z'_1 occurs nowhere else; the row's legible a'_1, b'_1 are wrong too, so the printed row stays a discrepancy."""
    _only_on_line(("Z_1'",), 283)
    r = results["lzk.eq21"]
    assert (r.verdict, r.cause, r.finding) == ("discrepancy", "transcription", findings.F_EQ21.id)
    assert [(rd["name"], rd["verdict"]) for rd in r.readings] == [("third row", "confirmed"),
                                                                  ("Z'_1 as printed", "discrepancy")]


def test_eq21_third_row_is_the_z_row_of_r_transpose():
    r = sp.symbols("r_1:10")
    e1, e2, z, tx, ty, tz, zc = sp.symbols("e'_1 e'_2 Z'_k T_x T_y T_z Z_c")
    R = sp.Matrix(3, 3, r)
    lhs = R.T * (z * sp.Matrix([e1, e2, 1]) - sp.Matrix([tx, ty, tz])) - sp.Matrix([0, 0, zc])
    a3p, b3p = r[2] * e1 + r[5] * e2 + r[8], -(r[2] * tx + r[5] * ty + r[8] * tz + zc)  # a'_3, b'_3 as defined
    assert sp.expand(lhs[2] - (a3p * z + b3p)) == 0


def test_eq31_sides_are_those_of_30():
    """lzk.eq31-sides: the expansion printed as (31) is (30)'s left side with b' = b, and (32)'s is (30)'s right side."""
    a1p, a3p, b1, b3, z, zp, a1, a3, th = sp.symbols("a'_1 a'_3 b_1 b_3 Z_k Z'_k a_1 a_3 theta")
    left30 = (a1p * zp + b1)**2 + (a3p * zp + b3)**2
    right30 = (sp.cos(th) * (a1 * z + b1) + sp.sin(th) * (a3 * z + b3))**2 \
        + (-sp.sin(th) * (a1 * z + b1) + sp.cos(th) * (a3 * z + b3))**2
    printed31 = (a1p**2 + a3p**2) * zp**2 + 2 * (a1p * b1 + a3p * b3) * zp + (b1**2 + b3**2)
    printed32 = (a1**2 + a3**2) * z**2 + 2 * (a1 * b1 + a3 * b3) * z + (b1**2 + b3**2)
    assert sp.expand(left30 - printed31) == 0 and sp.simplify(right30 - printed32) == 0
