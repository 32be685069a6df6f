"""Tsai & Huang Part I: the mathematics behind every finding, asserted independently of the verdicts.

Each test re-derives its finding from the forward model (:mod:`eqaudit.models.planar`,
:mod:`eqaudit.models.rigid`) at exact rational points or at 50 digits, with Part I's standing
assumptions (plane in front of the camera, 1 + cΔz > 0, Δz != 0) checked at the point.
"""
from __future__ import annotations

import random

import mpmath
import numpy as np
import pytest
import sympy as sp

from eqaudit import rational
from eqaudit.claims.th1 import CLAIMS
from eqaudit.claims.th1.section3 import CLAIMS_18, D_PLAIN, F12, PHI_17
from eqaudit.claims.th1.section4 import printed_24
from eqaudit.derivations.th1 import elimination as p, example as ex, lie
from eqaudit.formula import Namespace, parse
from eqaudit.models import planar as model
from eqaudit.models.planar import F, pa, pb, pc

a1, a2, a3, a4, a5, a6, a7, a8 = p.A
NS = Namespace(tuple(p.A) + (F, p.dxpp, p.dypp, p.app, p.bpp, p.cbar, *p.phi, pa, pb, pc, p.dz,
                             p.h2, p.h3, p.h6, p.a10, p.a50))


def rhs(formula: str) -> sp.Expr:
    return parse(formula, NS)[0].rhs


def rigid_instance(seed: int, translation_only: bool = False) -> dict:
    """An exact rational rigid motion (first order, (12)) satisfying Part I's set-up, and its pure parameters."""
    rng = random.Random(seed)
    while True:
        pt = {f: (0 if translation_only else rational(rng, -0.2, 0.2)) for f in p.phi}
        pt.update({p.dx: rational(rng, -1, 1), p.dy: rational(rng, -1, 1), p.dz: rational(rng, 0.2, 1),
                   pa: rational(rng, -0.5, 0.5), pb: rational(rng, -0.5, 0.5), pc: rational(rng, 0.4, 1.5),
                   F: rational(rng, 0.5, 2)})
        if 1 + pt[pc] * pt[p.dz] > 0 and pt[F] != 1 and pt[p.dx] and pt[p.dy]:   # (12)'s set-up, F != 1
            break
    pt.update({ai: e.xreplace(pt) for ai, e in zip(p.A, p.pure_parameters_rigid())})
    pt.update({p.dxpp: pt[p.dx] / pt[p.dz], p.dypp: pt[p.dy] / pt[p.dz], p.app: pt[pa] * pt[p.dz],
               p.bpp: pt[pb] * pt[p.dz], p.cbar: pt[pc] * pt[p.dz]})
    pt.update({k: v.xreplace(pt) for k, v in p.H_DEFINITIONS.items()})
    return pt


def test_every_discrepancy_has_a_finding_and_findings_are_fewer(results):
    disc = [c for c in CLAIMS if results[c.id].verdict == "discrepancy"]
    assert all(c.finding is not None or c.inherited_from for c in disc)
    assert len({c.finding.id for c in disc if c.finding}) < len(disc)
    assert not [c.id for c in CLAIMS if c.finding is not None and results[c.id].verdict != "discrepancy"]


def test_eq1_as_printed_fails_and_the_object_coordinates_reading_is_the_projection():
    x, y, z = sp.Rational(1, 3), sp.Rational(-1, 2), sp.Rational(5, 2)
    focal = sp.Rational(3, 2)
    X, Y = model.project(sp.Matrix([x, y, z]), focal)
    assert (X, Y) == (focal * x / z, focal * y / z)
    assert X != focal * X / z and Y != focal * Y / z           # (1) read literally would need z = F


def test_a8_printed_carries_an_extra_F():
    printed = rhs(F12[8])
    model_a8 = p.pure_parameters_rigid()[7]
    assert sp.cancel(printed / model_a8 - F) == 0               # printed = F × (11)/(12)'s a8
    repaired = (p.phi[0] + pb * p.dz) / ((1 + pc * p.dz) * F)   # numerator F deleted
    assert sp.cancel(repaired - model_a8) == 0


def test_d4_as_printed_does_not_vanish_at_the_true_motion_and_the_repaired_one_does():
    with mpmath.workdps(50):
        for seed in (1, 2):
            pt = rigid_instance(seed)
            printed = [rhs(f"Deltax'' = {D_PLAIN[k]}").xreplace(pt) for k in range(7)]
            repaired = list(printed)
            repaired[4] = rhs("Deltax'' = -h3^2*(a50 + 5*a10) + a10*(2*h6^2 - h2^2) - 3*h2*h3*h6 + 4*a10^2*a50").xreplace(pt)
            x = pt[p.dxpp]
            assert sum(c * x ** k for k, c in enumerate(repaired)) == 0              # exact rationals
            assert sum(c * x ** k for k, c in enumerate(printed)) != 0
            assert printed[4] - repaired[4] == 4 * pt[p.a10] * pt[p.a50] * (1 - pt[p.a10])


@pytest.mark.parametrize("key, latex, formula, i", [(k, lt, f, i) for k, _, lt, f, i, _, _, _ in PHI_17])
def test_phi_of_17_is_minus_the_rotation_vector_of_4(key, latex, formula, i):
    for seed in (3, 4):
        pt = rigid_instance(seed)
        assert rhs(formula).xreplace(pt) == -pt[p.phi[i]]      # exact: (17) returns −φ
    # and φ of (4), (5) is the rotation vector: I + R(θn) is Rodrigues' rotation to first order
    from eqaudit.models.rigid import rodrigues
    n = sp.Matrix([sp.Rational(2, 7), sp.Rational(3, 7), sp.Rational(6, 7)])
    first = sp.diff(rodrigues(n, p.theta), p.theta).subs(p.theta, 0)
    assert sp.simplify(first - model.rotation_generator(list(n))) == sp.zeros(3)


def _paper_k(first: bool) -> sp.Expr:
    """The 1 + c̄ that (18) is built on (from its a'' and b'' lines)."""
    if first:
        return (a5 * a7 * F - a5 + 1) / ((a5 * a7 - a4 * a8) * F)
    return (a1 * a8 * F - a1 + 1) / ((a1 * a8 - a2 * a7) * F)


def _from_k(k: sp.Expr) -> dict:
    """(12) with φ = 0 solved for the unknowns of (13) given 1 + c̄ = k: a1 k = 1 + a''Δx'', a7 k F = a'', ..."""
    return {"a": a7 * k * F, "b": a8 * k * F, "c": k - 1, "dx": (a1 * k - 1) / (a7 * k * F),
            "dy": (a5 * k - 1) / (a8 * k * F)}


def test_eq18_follows_from_a_wrong_one_plus_cbar():
    printed = {key: rhs(f) for key, _, _, _, f, _, _ in CLAIMS_18}
    wrong1, wrong2 = _from_k(_paper_k(True)), _from_k(_paper_k(False))
    # a'' and b'' (both forms) are exactly the paper's k
    for key, ref in (("a.1", wrong1["a"]), ("b.1", wrong1["b"]), ("a.2", wrong2["a"]), ("b.2", wrong2["b"])):
        assert sp.cancel(printed[key] - ref) == 0
    # c̄: the same k, with a2 (first form) and a3 (second) printed for a8 in the denominator
    assert sp.cancel(printed["c.1"].xreplace({a1 * a2: a1 * a8}) - wrong2["c"]) == 0
    assert sp.cancel(printed["c.2"].subs(a3, a8) - wrong1["c"]) == 0        # a3 occurs only there
    # Δx'': the same k with the sign of the (a1a8 − a2a7)F term flipped; Δy'' also has a3 for a5
    dx_k = rhs("Deltax'' = (a1*(a1*a8*F - a1 + 1) - (a1*a8 - a2*a7)*F)/(a7*F*(a1*a8*F - a1 + 1))")
    dy_k = rhs("Deltay'' = (a5*(a5*a7*F - a5 + 1) - (a5*a7 - a4*a8)*F)/(a8*F*(a5*a7*F - a5 + 1))")
    assert sp.cancel(dx_k - wrong2["dx"]) == 0 and sp.cancel(dy_k - wrong1["dy"]) == 0
    k2, k1 = a1 * a8 * F - a1 + 1, a5 * a7 * F - a5 + 1
    assert sp.cancel(printed["dx"] - dx_k - 2 * (a1 * a8 - a2 * a7) / (a7 * k2)) == 0            # the sign
    assert sp.cancel(printed["dy"].subs(a3, a5) - dy_k - 2 * (a5 * a7 - a4 * a8) / (a8 * k1)) == 0  # a3, sign
    # the model's k, and when the paper's agrees with it
    true = p.pure_translation()
    assert sp.cancel(true[p.cbar] + 1 - a8 / (a1 * a8 - a2 * a7)) == 0
    assert sp.factor(_paper_k(False) - a8 / (a1 * a8 - a2 * a7)) == \
        sp.factor((a1 - 1) * (a8 * F - 1) / ((a1 * a8 - a2 * a7) * F))


def test_eq18_fails_at_an_exact_translation_and_the_derived_forms_hold():
    for seed in (5, 6):
        pt = rigid_instance(seed, translation_only=True)
        assert pt[a1] != 1 and pt[a8] * pt[F] != 1                     # away from where the paper's k is right
        truth = {p.dxpp: pt[p.dxpp], p.dypp: pt[p.dypp], p.app: pt[p.app], p.bpp: pt[p.bpp], p.cbar: pt[p.cbar]}
        for key, _, sym, _, formula, _, _ in CLAIMS_18:
            assert rhs(formula).xreplace(pt) != truth[sym], key
        assert pt[a2] / (pt[F] * pt[a8]) == truth[p.dxpp] and pt[a4] / (pt[F] * pt[a7]) == truth[p.dypp]
        assert pt[F] * pt[a7] * pt[a8] / (pt[a1] * pt[a8] - pt[a2] * pt[a7]) == truth[p.app]


def test_eq18_no_single_edit_nor_pair_repairs_it(claims):
    """The repair search the audit skips for (18) (Target.no_repair): run here, it finds nothing."""
    from eqaudit import compare
    from eqaudit.claim import Target
    from eqaudit.judges.equation import find_repairs
    from eqaudit.published import published_statement
    for key in ("dx", "a.2", "c.1"):
        claim = claims[f"th1.eq18.{key}"]
        t = claim.target()
        target = Target(derived=t.derived, scene=t.scene)
        statement = published_statement(claim, target.namespace)
        points = target.scene.points(compare.POINTS, compare.DPS)
        edits, tried, pairs = find_repairs(statement, target, points)
        assert edits == [] and tried > 300 and "No pair" in pairs, (key, pairs)


def test_example_a4_is_misrounded():
    fwd = ex.forward_pure_parameters(-1)                      # φ of (17), as the example
    assert abs(fwd[3] - 0.02573) < 5e-6 and round(fwd[3], 3) == 0.026 != ex.PRINTED_A[3]
    others = [i for i in range(8) if i != 3]
    assert all(round(fwd[i], 3) == ex.PRINTED_A[i] for i in others)


def test_example_table_is_too_coarse_for_its_solutions():
    printed = ex.solutions(ex.PRINTED_A)
    assert np.allclose(sorted(s["dx"] for s in printed), [0.7583, 0.8412], atol=1e-4)
    assert np.allclose(sorted(s["dx"] for s in ex.solutions(ex.forward_pure_parameters(-1))), [np.sqrt(0.5), 0.9])
    cloud = ex.rounding_cloud()
    assert np.ptp(cloud[:, 1]) > 0.1                         # rounding alone moves a root by more than 0.1


def test_example_solution2_theta_is_1_49_degrees():
    """Solution 2 is Solution 1 swapped (φ2 = φ + n × t, th1.sec3.not_unique): its angle and axis directly."""
    m = ex.solution1_motion(-1)
    t = m["delta"] / m["delta"][2]
    n = m["plane"] * m["delta"][2]
    phi2 = m["phi"] + np.cross(n, t)
    theta = np.linalg.norm(phi2)
    angles = np.degrees(np.arccos(-phi2 / theta))           # reported with the sign of (17)
    assert abs(np.degrees(theta) - 1.4905) < 1e-4 and round(np.degrees(theta), 2) != 1.59
    assert np.allclose(angles, [58.377, 121.623, 47.861], atol=1e-3)


def test_group_fails_closure_and_inverse_globally_but_holds_near_e():
    a, b = (1, 0, 0, 0, 1, 0, 1, 0), (1, 0, -1, 0, 1, 0, 0, 0)
    assert (lie.matrix(a) * lie.matrix(b))[2, 2] == 0          # no normalisation to the "+1" of (10)
    assert lie.matrix((0,) * 8).det() == 0                     # a = 0: the constant map, no inverse
    rng = random.Random(7)
    for _ in range(5):                                         # near e the product stays in G
        u = [e + rational(rng, -0.05, 0.05) for e in lie.IDENTITY]
        v = [e + rational(rng, -0.05, 0.05) for e in lie.IDENTITY]
        assert (lie.matrix(u) * lie.matrix(v))[2, 2] != 0 and lie.matrix(u).det() != 0


def test_24_contradicts_20_in_the_sign_of_lambda7_lambda8():
    printed = printed_24()
    zero = {l: 0 for l in lie.LAM}
    assert sp.diff(printed[6], lie.LAM[6]).xreplace(zero) == -1   # (24): a7 = −λ7 + ...
    assert sp.diff(printed[7], lie.LAM[7]).xreplace(zero) == -1
    xi7, eta7 = lie.operators()[6]                                 # (19): X7 = ∂T/∂a7 at e, so exp(λ7 X7) ~ a7 = +λ7
    T1, T2 = lie.transformation()
    at_e = dict(zip(p.A, lie.IDENTITY))
    assert sp.simplify(sp.diff(T1, a7).xreplace(at_e) - xi7) == 0 and sp.simplify(sp.diff(T2, a7).xreplace(at_e) - eta7) == 0


def test_i_plus_r_is_a_rotation_only_to_first_order():
    from eqaudit.models.rigid import rodrigues
    Q = sp.eye(3) + model.rotation_generator(p.phi)
    assert sp.expand(Q.det() - 1 - sum(f ** 2 for f in p.phi)) == 0            # det = 1 + θ²
    # at 10° about (2, 3, 6)/7, 50 digits: I + R is not orthogonal and differs from the rotation by O(θ²)
    with mpmath.workdps(50):
        th = mpmath.radians(10)
        n = [mpmath.mpf(2) / 7, mpmath.mpf(3) / 7, mpmath.mpf(6) / 7]
        Qn = mpmath.matrix(Q.xreplace({f: sp.Float(str(th * k), 50) for f, k in zip(p.phi, n)}).tolist())
        gram = Qn.T * Qn - mpmath.eye(3)
        assert abs(gram[0, 0] - (th * n[1]) ** 2 - (th * n[2]) ** 2) < mpmath.mpf(10) ** -40
        exact = mpmath.matrix(rodrigues(sp.Matrix([sp.Rational(2, 7), sp.Rational(3, 7), sp.Rational(6, 7)]),
                                        sp.Float(str(th), 50)).evalf(50).tolist())
        err = max(abs(x) for x in (exact - Qn))
        assert mpmath.mpf("0.3") * th ** 2 < err < th ** 2


def test_eq25_holds_to_first_order_only():
    """f(T(e + β)) − f = Σ β_i X_i f + O(|β|²): the remainder of a quadratic f, exactly."""
    beta = [sp.Rational(k, 40) for k in (1, -2, 3, 1, -1, 2, 1, -3)]
    a = [e + b for e, b in zip(lie.IDENTITY, beta)]
    T1, T2 = lie.transformation(a)
    f = model.X ** 2 + model.X * model.Y
    pt = {model.X: sp.Rational(1, 3), model.Y: sp.Rational(-1, 4)}
    exact = (f.xreplace({model.X: T1, model.Y: T2}) - f).xreplace(pt)
    linear = sum(b * (xi * sp.diff(f, model.X) + eta * sp.diff(f, model.Y))
                 for b, (xi, eta) in zip(beta, lie.operators())).xreplace(pt)
    assert exact != linear
    half = [b / 2 for b in beta]                                # halving β quarters the remainder (to leading order)
    T1h, T2h = lie.transformation([e + b for e, b in zip(lie.IDENTITY, half)])
    exact_h = (f.xreplace({model.X: T1h, model.Y: T2h}) - f).xreplace(pt)
    ratio = (exact - linear) / (exact_h - linear / 2)
    assert 3 < ratio < 5


def test_example_follows_the_sign_of_17():
    """Solution 1 pushed through (12) with φ as (4) defines it exchanges the printed a2 and a4."""
    eq4 = ex.forward_pure_parameters(+1)
    assert (round(eq4[1], 3), round(eq4[3], 3)) == (0.026, 0.058)
    assert (ex.PRINTED_A[1], ex.PRINTED_A[3]) == (0.058, 0.027)
