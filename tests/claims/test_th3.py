"""Part III (seed 001): every claim's verdict pinned, and the key findings asserted."""
from __future__ import annotations

import sympy as sp

from eqaudit.derivations.th3 import systems as d
from eqaudit.derivations.th3 import numeric as nu
from eqaudit.verdict import judge
from pins import pinned

from claims.th3 import section4 as s4

VERDICTS = {
    "th3.eq0": "confirmed",
    "th3.eq3": "discrepancy",
    "th3.eq5": "confirmed",
    "th3.eq9": "confirmed",
    "th3.eq12": "unverifiable",
    "th3.lemma1": "confirmed",
    "th3.lemma1.cof1": "discrepancy",
    "th3.lemma1.cof2": "discrepancy",
    "th3.lemma1.cof3": "discrepancy",
    "th3.eq15": "discrepancy",
    "th3.eq15.z": "confirmed",
    "th3.eq15.first": "discrepancy",
    "th3.eq16": "discrepancy",
    "th3.d_positive": "confirmed",
    "th3.k0_nonzero": "confirmed",
    "th3.lemma1.conclusion": "confirmed",
    "th3.lemma2.i_ii": "confirmed",
    "th3.lemma2.ii_iii": "confirmed_numerically",
    "th3.eq18": "confirmed",
    "th3.eq20": "confirmed",
    "th3.eq21": "discrepancy",
    "th3.eq22": "discrepancy",
    "th3.eq23": "discrepancy",
    "th3.eq24": "discrepancy",
    "th3.eq25": "discrepancy",
    "th3.eq26": "discrepancy",
    "th3.eq27": "confirmed",
    "th3.eq28": "confirmed",
    "th3.eq29.step": "discrepancy",
    "th3.eq29": "confirmed",
    "th3.eq29.An": "discrepancy",
    "th3.eq30": "discrepancy",
    "th3.eq30.unique": "confirmed",
    "th3.four_points": "confirmed_numerically",
    "th3.eq31": "confirmed",
    "th3.III2.collinear": "confirmed",
    "th3.III2.not_parallel": "discrepancy",
    "th3.III2.G_prime": "discrepancy",
    "th3.III2.E_on_AD": "discrepancy",
    "th3.III2.cross_ratio": "confirmed_numerically",
    "th3.III2.construction": "confirmed_numerically",
    "th3.eq32": "confirmed",
    "th3.eq33": "confirmed",
    "th3.eq34": "discrepancy",
    "th3.eq35": "discrepancy",
    "th3.IV.inverse": "discrepancy",
    "th3.eq35.k": "discrepancy",
    "th3.eq36": "discrepancy",
    "th3.eq37": "discrepancy",
    "th3.eq38": "confirmed",
    "th3.eq39": "confirmed",
    "th3.eq40": "confirmed",
    "th3.eq41": "discrepancy",
    "th3.eq40.product": "confirmed",
    "th3.threeviews": "discrepancy",
    "th3.step_ii": "discrepancy",
    "th3.step_iii": "discrepancy",
    "th3.eq44_45": "discrepancy",
    "th3.eq46_49": "discrepancy",
    "th3.eq50_51": "discrepancy",
    "th3.eq52_56": "confirmed_numerically",
    "th3.eq57_59": "confirmed_numerically",
    "th3.eq64_65": "discrepancy",
    "th3.IV.normals21": "discrepancy",
    "th3.IV.normals23": "confirmed",
    "th3.eq66_69": "discrepancy",
    "th3.IV.centres": "discrepancy",
    "th3.IV.concentric": "discrepancy",
    "th3.eq71": "discrepancy",
    "th3.eq72": "discrepancy",
    "th3.eq73_76": "confirmed",
    "th3.eq77_80": "confirmed",
    "th3.eq73.substituted": "discrepancy",
    "th3.eq78": "discrepancy",
    "th3.eq81": "discrepancy",
    "th3.eq82": "discrepancy",
    "th3.eq82.svd": "discrepancy",
    "th3.eq83": "discrepancy",
    "th3.eq84_87": "discrepancy",
}

test_verdict, test_every_claim_is_pinned = pinned("th3", VERDICTS)


def test_four_point_system_solves_for_the_pure_parameters():
    M, rhs, unknowns = d.four_point_system()
    assert M.shape == (8, 8) and rhs.shape == (8, 1) and unknowns == list(d.a_)
    # a generic homography and four points: the system returns its parameters exactly
    a = [sp.Rational(v, 7) for v in (3, 1, -2, -1, 5, 2, 1, -1)]
    pts = [(0, 0), (1, 0), (0, 1), (sp.Rational(1, 2), sp.Rational(-1, 3))]
    sub = {}
    for i, (X, Y) in enumerate(pts, 1):
        den = a[6] * X + a[7] * Y + 1
        sub.update({d.Xs[i]: X, d.Ys[i]: Y, d.Xps[i]: (a[0] * X + a[1] * Y + a[2]) / den,
                    d.Yps[i]: (a[3] * X + a[4] * Y + a[5]) / den})
    sol = M.xreplace(sub).LUsolve(rhs.xreplace(sub))
    assert list(sol) == a


def test_reconstructed_D_is_the_reduced_system():
    assert all(sp.expand(e) == 0 for e in d.reduced_system_check())


def test_lemma1_determinant_identity_is_polynomial():
    D = d.D_matrix()
    G = sp.Matrix([d.e_, d.f_, d.d_])
    X, Y = d.Xs, d.Ys
    claimed = (d.d_[0] * d.d_[1] * d.d_[2] * G.det() * (X[1] * Y[2] - X[2] * Y[1]) * (X[2] * Y[3] - X[3] * Y[2])
               * (X[3] * Y[1] - X[1] * Y[3]))
    assert sp.expand(D.det(method="berkowitz") - claimed) == 0


def test_eq22_with_the_reciprocal_root(claims):
    r = judge(claims["th3.eq22"], "Matrix([r13, r23, r33]) = Matrix([s*X0, s*Y0, s]); s = (X0^2 + Y0^2 + 1)^(-1/2)")
    assert r.verdict in ("confirmed", "confirmed_numerically")


def test_eq35_k_holds_after_normalisation(claims):
    # k12 = (A21^{-1})_33 / k21, with (A21^{-1})_33 = minor_33(A21) / det(A21)
    det = ("(A2111*(A2122*A2133 - A2123*A2132) - A2112*(A2121*A2133 - A2123*A2131)"
           " + A2113*(A2121*A2132 - A2122*A2131))")
    r = judge(claims["th3.eq35.k"], f"k12 = (A2111*A2122 - A2112*A2121)/({det}*k21)")
    assert r.verdict in ("confirmed", "confirmed_numerically")


def test_three_views_select_one_solution():
    t = nu.three_views(s4.INSTANCES)
    assert t.two_each == t.instances and t.common_normals == (1,) and t.truth_is_common == t.instances


def test_construction_of_E_prime():
    r = nu.construction(20)
    assert r["construction"] == r["cross_ratio"] == r["n"]


def test_eq29_An_needs_the_33_normalisation(claims):
    r = judge(claims["th3.eq29.An"], "Matrix([[an1, an2, an3], [an4, an5, an6], [an7, an8, 1]]) = "
              "Matrix([[r11, r21, r31], [r12, r22, r32], [r13, r23, r33]])*Matrix([[a1, a2, a3], [a4, a5, a6], [a7, a8, 1]])"
              "*Matrix([[r11, r12, r13], [r21, r22, r23], [r31, r32, r33]])/"
              "(r13*(a1*r13 + a2*r23 + a3*r33) + r23*(a4*r13 + a5*r23 + a6*r33) + r33*(a7*r13 + a8*r23 + r33))")
    assert r.verdict in ("confirmed", "confirmed_numerically")


def test_views_from_one_centre_keep_both_solutions():
    # (a): t2 -> t3 is t2 -> t1 followed by a rotation about the origin: A13 ∝ rotation, V21 = V23 diag(±1),
    # and both normals of A21 are normals of A23 (the proof's step (iii) holds, yet there are two solutions)
    t = nu.three_views(s4.SPECIAL, "rotated")
    assert t.common_normals == (2,) and t.truth_is_common == t.instances
    assert t.equal_13 == t.same_frame == t.instances and t.alternative_valid > 0


def test_shared_frames_keep_both_solutions_and_break_step_ii():
    # (a) beyond one centre: V23 = V21, δ' = δ with Λ23 drawn: two common normals, the true one and a second plane
    # with the points in front; step (i) holds (V21 = V23 diag(±1)) and yet Λ21 is not ∝ Λ23 (step (ii) fails)
    t = nu.three_views(s4.SPECIAL, "shared")
    assert t.common_normals == (2,) and t.truth_is_common == t.same_frame == t.instances
    assert t.proportional == t.equal_13 == 0 and t.alternative_valid > 0


def test_swapped_frames_keep_both_solutions_and_break_step_i():
    # (b): V23 = V21 with columns 1 and 3 interchanged, δ' = 1/δ: two common normals, V21 != V23 diag(±1)
    t = nu.three_views(s4.SPECIAL, "swapped")
    assert t.common_normals == (2,) and t.same_frame == 0 and t.swapped_frame == t.instances
    assert t.equal_13 == t.proportional == 0 and t.alternative_valid > 0


def test_pure_rotation_first_leaves_two_solutions():
    r = nu.multiple_first(s4.INSTANCES)
    assert r["I"]["counts"] == (1,) and r["I"]["truth"] == r["I"]["n"]
    assert r["III"]["counts"] == (2,) and r["III"]["second_valid"] > 0


def test_printed_normals_and_eq57_59_on_independent_views():
    t = nu.three_views(s4.INSTANCES)
    assert t.printed_normals == t.identities23 == t.instances


def test_findings_one_per_root_cause(claims, results):
    """Every discrepancy of Part III has a declared finding (or inherits one), and findings are fewer than claims."""
    from eqaudit.findings import collect
    ids = [c for c in VERDICTS]
    res = [results[c] for c in ids]
    found = collect(res, [claims[c] for c in ids])
    bad = [r.id for r in res if r.verdict == "discrepancy" and not (claims[r.id].finding or claims[r.id].inherited_from)]
    assert bad == []
    assert len(found) < sum(r.verdict == "discrepancy" for r in res)
    normalised = next(f for f in found if f["id"] == "th3.a33-normalisation")
    assert set(normalised["claims"]) == {"th3.IV.inverse", "th3.eq29.An", "th3.eq30", "th3.eq35", "th3.eq35.k", "th3.eq36", "th3.eq37",
                                         "th3.eq81", "th3.eq82", "th3.eq84_87"}
    three_views = next(f for f in found if f["id"] == "th3.three-views")   # the false result and the proof steps that
    assert set(three_views["claims"]) == {"th3.threeviews", "th3.eq50_51", "th3.step_iii"}   # fail on it
    centres = next(f for f in found if f["id"] == "th3.circle-centres")    # step (ii) fails with its concentric circles
    assert {"th3.IV.concentric", "th3.step_ii"} <= set(centres["claims"])


def test_derived_is_never_a_placeholder(results):
    """The derived field shows a statement, not ``x = x``."""
    for cid in VERDICTS:
        parts = [p.strip() for p in results[cid].derived.split("=")]
        assert results[cid].derived and not (len(parts) == 2 and parts[0] == parts[1]), cid


def test_lost_systems_are_unverifiable_and_check_a_transcription(claims, results):
    """(12)'s D and B are lost in the seed: not judged (its formula is a reconstruction from the derivation), but a
    reader's transcription of the printed text is judged against the derivation."""
    assert results["th3.eq12"].verdict == "unverifiable" and "eqaudit check th3.eq12" in results["th3.eq12"].summary
    good = claims["th3.eq12"].formula
    assert judge(claims["th3.eq12"], good).verdict == "confirmed"
    bad = good.replace("Y1*e1]", "-Y1*e1]", 1)
    assert bad != good and judge(claims["th3.eq12"], bad).verdict == "discrepancy"
