"""Part III, Section IV: three views, (32)-(41), the uniqueness result and the steps of its proof, (44)-(87).

Derivations: :mod:`eqaudit.derivations.th3.scenes` (one plane, motions 2 -> 1 and
2 -> 3, every A_ij and k_ij from the model), :mod:`eqaudit.derivations.th3.numeric` (random
three views, including the two families in which the third view does not decide),
:mod:`eqaudit.derivations.th2.frames` ((66)-(69) on Part II's Theorem II scene).
"""
from __future__ import annotations

import sympy as sp

from eqaudit import Evidence, PropertyTarget, Target
from eqaudit.models.rigid import quaternion_rotation
from eqaudit.derivations.th2 import theorems as p2
from eqaudit.derivations.th2 import frames as fr
from eqaudit.derivations.th3 import systems as d
from eqaudit.derivations.th3 import numeric as nu
from eqaudit.derivations.th3 import scenes as sc

from ..th2.common import claimer, mat

claim = claimer("th3", "IV Uniqueness of the motion parameters given four point correspondences in three image frames")
CHECK = sp.Eq(d.a_[0], d.a_[0], evaluate=False)
SPECIAL = 10  # instances of each special three-view family
SCALE = ("A_ij is normalised to (A_ij)_33 = 1 by (4); a product or inverse of such matrices is not, so the identity "
         "holds only up to the varying factor (3,3) of the right side; no single edit supplies it")


def _views(no_repair=""):
    return lambda: Target(derived=CHECK, scene=sc.views_scene(), prove_on_model=False, no_repair=no_repair)


def _pt(v):
    return {"1": "Matrix([x', y', z'])", "2": "Matrix([x, y, z])", "3": "Matrix([x'', y'', z''])"}[v]


def _families():
    return {"independent": nu.three_views(20), "rotated": _special("rotated"), "swapped": _special("swapped")}


def _special(family):
    """A special three-view family (see part3_numeric._second_motion): 10 instances suffice to show it."""
    return nu.three_views(SPECIAL, family)


def _three_views() -> Evidence:
    t = _families()
    ind, rot, swp = t["independent"], t["rotated"], t["swapped"]
    ok = all(x.common_normals == (1,) for x in t.values())
    return Evidence(ok, False, "one common plane orientation at t2 for independent motions; two in two special families",
                    f"Independent motions t2 -> t1, t2 -> t3 of {ind.instances} random planes (points in front in all views, "
                    f"k > 0): Theorem II gives two solutions for each pair in {ind.two_each}/{ind.instances}, the two pairs "
                    f"of normals have {'/'.join(map(str, ind.common_normals))} direction(s) in common, the true one in "
                    f"{ind.truth_is_common}/{ind.instances}: there the third view selects the solution. But the statement "
                    f"fails in two families of distinct views: (a) views 1 and 3 from the same centre (t2 -> t3 is t2 -> t1 "
                    f"followed by a rotation R_c about the origin, A13 ∝ R_c): {'/'.join(map(str, rot.common_normals))} "
                    f"common normal(s) in {rot.instances}/{rot.instances}, and the second one has the four points in front "
                    f"at t1, t2 and t3 in {rot.alternative_valid}/{rot.instances}; (b) A23 with V23 = V21 with columns 1 "
                    f"and 3 interchanged and δ' = 1/δ (A13 not ∝ a rotation): {'/'.join(map(str, swp.common_normals))} "
                    f"common normal(s), the second valid in {swp.alternative_valid}/{swp.instances}. (In both the same "
                    f"H = A/λ2 serves both solutions, so the second plane has the points in front at all three times "
                    f"as soon as it has them at t2.) Four correspondences in three views then leave two solutions.",
                    {"point": {"family": "views 1 and 3 share the centre", **(rot.example or {})}})


def _step_iii() -> Evidence:
    rot = _special("rotated")
    ok = not (rot.equal_13 and 2 in rot.common_normals)
    return Evidence(ok, False, r"\Lambda_{13} \propto I \text{ and two three-view solutions}",
                    f"Every solution (R', Δ', n') of A21 gives the solution (R_c R', R_c Δ', n') of A23 = R_c A21 k21/k23 "
                    f"with the same plane: R_c R' is a rotation and R_c R' + R_c Δ' n'^T = R_c H21 = H23. On {rot.instances} "
                    f"random such views: Λ13 has three equal singular values in {rot.equal_13}/{rot.instances} (the proof's "
                    f"step (iii) holds), V21 = V23 diag(±1) in {rot.same_frame}/{rot.instances} (step (i)), and yet the two "
                    f"pairs of normals have {'/'.join(map(str, rot.common_normals))} directions in common, the second plane "
                    f"valid (points in front at all three times) in {rot.alternative_valid}/{rot.instances}. A unique motion "
                    f"t1 -> t3 (a pure rotation, Theorem III) says nothing about the plane, so it does not contradict two "
                    f"solutions for t2 -> t1 and t2 -> t3: the proof's conclusion is not a contradiction.",
                    {"point": {"family": "views 1 and 3 share the centre", **(rot.example or {})}})


def _step_ii() -> Evidence:
    rot, swp = _special("rotated"), _special("swapped")
    ok = rot.proportional == rot.instances and swp.proportional == swp.instances
    return Evidence(ok, False, r"\Lambda_{21} = g \Lambda_{23} \text{ whenever both orientations are common}",
                    f"Both orientations common in both families of th3.threeviews. (a) views 1 and 3 from one centre: "
                    f"Λ21 ∝ Λ23 in {rot.proportional}/{rot.instances}. (b) V23 = V21 with columns 1 and 3 interchanged, "
                    f"δ' = 1/δ: Λ21 ∝ Λ23 in {swp.proportional}/{swp.instances} (there δ' != δ, so the singular value "
                    f"ratios differ). Step (ii) rests on step (i) (V21 = V23 diag(±1)), which fails in (b) (th3.eq50_51).",
                    {"point": {"family": "V23 = V21 P13, δ' = 1/δ", **(swp.example or {})}})


def _multiple_first() -> Evidence:
    r = nu.multiple_first(20)
    one, three = r["I"], r["III"]
    ok = one["counts"] == (1,) and three["counts"] == (1,)
    return Evidence(ok, False, "unique if λ1 = λ2 != λ3 (Theorem I); two solutions if λ1 = λ2 = λ3 (Theorem III)",
                    f"A21 with a repeated singular value, A23 distinct, one plane: Theorem I (Δ21 = q R21 n, {one['n']} random "
                    f"instances) fixes the normal V3 of A21, which matches {'/'.join(map(str, one['counts']))} of the two "
                    f"normals of A23 (the true one in {one['truth']}/{one['n']}): unique, as stated. Theorem III (Δ21 = 0, "
                    f"{three['n']} instances): R21 = A21/λ1 with Δ21 = 0 is a solution for every plane, so "
                    f"{'/'.join(map(str, three['counts']))} of the two solutions t2 -> t3 remain (the second with the points "
                    f"in front at all three times in {three['second_valid']}/{three['n']}); 'the orientation of the object "
                    f"surface at t2 [is] unique according to Theorem I' holds for two equal singular values only.",
                    {"point": {"case": "Δ21 = 0 (λ1 = λ2 = λ3)", **(three["example"] or {})}})


def _printed_normals() -> Evidence:
    t = nu.three_views(20)
    ok = t.printed_normals == t.instances
    return Evidence(ok, False, r"\vec d_{1,2} = w V_{21} (\pm\delta, 0, 1)^T, \quad \vec d'_{1,2} = w' V_{23} (\pm\delta', 0, 1)^T",
                    f"In {t.printed_normals}/{t.instances} random three-view instances the two derived Theorem II normals of "
                    f"A21 are parallel to V21 (±δ, 0, 1) and those of A23 to V23 (±δ', 0, 1), with δ, δ' as printed.")


def _eq50_51() -> Evidence:
    swp, rot = _special("swapped"), _special("rotated")
    ok = swp.same_frame == swp.instances and rot.same_frame == rot.instances and not swp.swapped_frame
    return Evidence(ok, False, "the two normal directions common ⇒ V21 = V23 diag(±1) only if δ' = δ",
                    f"Both orientations common, family (a) of th3.threeviews (views 1 and 3 share the centre): V21 = V23 "
                    f"diag(±1) in {rot.same_frame}/{rot.instances}. Family (b) (V23 = V21 with columns 1 and 3 interchanged, "
                    f"δ' = 1/δ): {'/'.join(map(str, swp.common_normals))} orientations common in all {swp.instances}, but V21 = V23 diag(±1) in {swp.same_frame}/"
                    f"{swp.instances}: there V23 (δ', 0, 1) = V21 (1, 0, 1/δ) ∥ d1 while V23 (-δ', 0, 1) ∥ -d2, so with one "
                    f"w' for both normals (48)-(49) give d1' ∥ d1 and d2' ∥ -d2: neither (50) nor (51) holds for any common "
                    f"scale, and V1^(2,1) ∥ V3^(2,3) and V3^(2,1) ∥ V1^(2,3) (computed from the SVDs) in {swp.swapped_frame}/"
                    f"{swp.instances}, not V3^(2,1) = ±V3^(2,3) as (52) with (57) would give. Equal orientations fix the normals "
                    f"only up to independent scales (w is 'some normalizing constant'), so step (i) misses this case.",
                    {"point": {"family": "V23 = V21 P13, δ' = 1/δ", **(swp.example or {})}})


def _identities23() -> Evidence:
    t = nu.three_views(20)
    ok = t.identities23 == t.instances
    return Evidence(ok, False, "(d1' + d2') ∥ V3^(2,3), d1' × d2' ∥ V2^(2,3), V1^(2,3) ∥ (d1'+d2') × (d1'×d2')",
                    f"For the two Theorem II normals of A23 in {t.instances} random instances: (57)-(59) hold in "
                    f"{t.identities23}/{t.instances}.")


def _eq64_65() -> Evidence:
    """Under (60), V21 = V23 S: V23^T x = S V21^T x = S x_n (S = diag(s1, s2, s3), s_i = ±1)."""
    V23 = quaternion_rotation(1, *sp.symbols("v1:4", real=True))
    x = sp.Matrix(sp.symbols("x y z", real=True))
    cases = []
    for signs in ((1, 1, 1), (1, -1, 1), (-1, 1, -1), (-1, -1, -1)):
        S = sp.diag(*signs)
        xn = (V23 * S).T * x
        cases.append(all(sp.cancel(e) == 0 for e in V23.T * x - S * xn))
    ok = all(cases)
    return Evidence(ok, ok, r"V_{23}^T \begin{bmatrix} x \\ y \\ z \end{bmatrix} = \begin{bmatrix} s_1 x_n \\ s_2 y_n \\ s_3 z_n \end{bmatrix}",
                    f"Proved symbolically (V23 the rotation of a symbolic quaternion, sign patterns S): with (60) V21 = V23 S "
                    f"and (61) x_n = V21^T x, V23^T x = S x_n in {sum(cases)}/{len(cases)}. The printed right sides "
                    f"[x y z]^T and [x'' y'' z'']^T lost V23^T; the text ('can also be obtained ... by rotating the old "
                    f"coordinate systems using V23') gives it. The hypothesis (60) does hold in family (a) of th3.threeviews.")


def _ellipsoid():
    """(66)-(67): the t2 ellipsoid value of a point equals the t1 sphere value of its image (Part II's scene).

    From the model: x' = H x with H^T H = k^2 V Λ^2 V^T, x_n = V^T x, x'_n = V^T x'."""
    sphere = (p2.xnp.T * p2.xnp)[0]
    ellipsoid = p2.k**2 * sum(p2.lam[i]**2 * p2.xn[i]**2 for i in range(3))
    return lambda: Target(derived=sp.Eq(ellipsoid, sphere), scene=fr.scene("II"))


def _identities() -> Evidence:
    t = nu.three_views(20)
    ok = t.identities == t.instances
    return Evidence(ok, False, "(d1 + d2) ∥ V3, d1 × d2 ∥ V2 and ∥ V1 × V3",
                    f"For the two Theorem II normals d1, d2 = w V21 (±δ, 0, 1) of {t.instances} random instances: "
                    f"(52) (d1+d2)/|d1+d2| = ±V3, (54) d1 × d2 ∥ V1 × V3 and (55) (d1×d2)/|d1×d2| = ±V2 hold in "
                    f"{t.identities}/{t.instances}; (56) follows as V1 = ±V2 × V3.")


def _eq83() -> Evidence:
    good = nu.eq83(20)
    return Evidence(good == 20, False, r"A_{13} = g^{-1} U_{23} S U_{21}^T",
                    f"With V21 = V23 S (S = diag(±1)) and Λ21 = g Λ23, A23 A21^{{-1}} = g^{{-1}} U23 S U21^T and all its "
                    f"singular values equal 1/g, in {good}/20 random instances. The seed prints U23^T as the last factor "
                    f"of (83); U21^T is what (82) gives.")


CLAIMS = [
    claim("eq32", "(32)", r"\begin{bmatrix} x' \\ y' \\ z' \end{bmatrix} = k_{21}A_{21} \begin{bmatrix} x \\ y \\ z \end{bmatrix}",
          f"{_pt('1')} = k21*{mat('A21')}*{_pt('2')}", _views()),
    claim("eq33", "(33)", r"\begin{bmatrix} x \\ y \end{bmatrix} = k_{12}^{A}_{12} \begin{bmatrix} x' \\ y' \\ z' \end{bmatrix}",
          f"{_pt('2')} = k12*{mat('A12')}*{_pt('1')}", _views(),
          transcription="Garbled: z is lost from the left vector and 'k_{12}^{A}_{12}' is k12 A12, as in (38)."),
    claim("eq34", "(34)", r"k_{21}^{-1} A_{21} \begin{bmatrix} x^{t} \\ y^{t} \\ z^{t} \end{bmatrix} = \begin{bmatrix} x \\ y \\ z \end{bmatrix}",
          f"1/k21*{mat('A21')}^(-1)*{_pt('1')} = {_pt('2')}", _views(),
          transcription="Garbled: x^t is x' (the seed's dagger/prime), and the inverse of A21 is lost ('(32) gives', A nonsingular "
                        "by Lemma II): read as k21^{-1} A21^{-1} x' = x."),
    claim("eq35", "(35)", r"A_{12} = A_{21}^{-1}", f"{mat('A12')} = {mat('A21')}^(-1)", _views(SCALE),
          notes="From (32)-(34): k12 A12 = (k21 A21)^{-1}, so A12 = A21^{-1}/(A21^{-1})_33 and k12 = (A21^{-1})_33/k21."),
    claim("eq35.k", "(35) k", r"k_{12} = k_{21}^{-1}", "k12 = 1/k21", _views(), try_latex_parser=True),
    claim("eq36", "(36)", r"A_{ij} = A_{nj} A_{in}", f"{mat('A13')} = {mat('A23')}*{mat('A12')}", _views(SCALE),
          transcription="Checked for i = 1, j = 3, n = 2 (the case the text proves).",
          notes="k13 A13 = k23 k12 A23 A12 (th3.eq40.product) holds; the split into (36) and (37) does not."),
    claim("eq37", "(37)", r"k_{ij} = k_{nj} k_{in}", "k13 = k23*k12", _views(), try_latex_parser=True),
    claim("eq38", "(38)", r"\begin{bmatrix} x \\ y \\ z \end{bmatrix} = k_{12} A_{12} \begin{bmatrix} x' \\ y' \\ z' \end{bmatrix}",
          f"{_pt('2')} = k12*{mat('A12')}*{_pt('1')}", _views(), notes="(33) restated."),
    claim("eq39", "(39)", r"\begin{bmatrix} x'' \\ y'' \end{bmatrix} = k_{23} A_{23} \begin{bmatrix} x \\ y \\ z \end{bmatrix}",
          f"{_pt('3')} = k23*{mat('A23')}*{_pt('2')}", _views(), transcription="z'' is lost from the left vector."),
    claim("eq40", "(40)", r"\begin{bmatrix} x'' \\ y'' \\ z'' \end{bmatrix} = k_{23}k_{12}A_{23}A_{12} \begin{bmatrix} x' \\ y' \\ z' \end{bmatrix}",
          f"{_pt('3')} = k23*k12*{mat('A23')}*{mat('A12')}*{_pt('1')}", _views()),
    claim("eq41", "(41)", r"\begin{bmatrix} x'' \\ y'' \\ z'' \end{bmatrix} = k_{13}A_{13} \begin{bmatrix} x' \\ y' \\ z'' \end{bmatrix}",
          f"{_pt('3')} = k13*{mat('A13')}*{_pt('1')}", _views(),
          transcription="The z'' in the right vector is z' (x' is the t1 point, as in (40))."),
    claim("eq40.product", "(40)-(41)", r"k_{13}A_{13} = k_{23}k_{12}A_{23}A_{12}",
          f"k13*{mat('A13')} = k23*k12*{mat('A23')}*{mat('A12')}", _views(),
          notes="What (40) and (41) do give: equality of the products."),
    claim("threeviews", "Section IV result", "given four image point correspondences in three image frames, the solution for the motion parameters is unique",
          None, lambda: PropertyTarget(check=_three_views)),
    claim("step_ii", "Section IV (ii)", r"\text{(ii) Prove that } \Lambda_{21} = g \Lambda_{23} \text{ for some constant g.}",
          None, lambda: PropertyTarget(check=_step_ii),
          notes="Under the proof's hypothesis (both solutions for the orientation at t2 the same for 2 -> 1 and 2 -> 3)."),
    claim("step_iii", "Section IV (iii)", r"\text{(iii) Prove that } \Lambda_{13} = g^{2} I. \text{ Then the three singular values for the motion from } t_1 \text{ to } t_3 \text{ are identical, which implies from [2] that the solution of the motion parameters for the motion from } t_1 \text{ to } t_3 \text{ is unique, contradicting to the assumption that there are two solutions.}",
          None, lambda: PropertyTarget(check=_step_iii),
          notes="The outline prints Λ13 = g² I; (83)-(87) derive g^{-1} I (th3.eq83_87). The finding does not depend on which."),
    claim("eq44_45", "(44)-(45)", r"\lambda_1^{(2,1)} \ge \lambda_2^{(2,1)} \ge \lambda_3^{(2,1)}, \quad \lambda_1^{(2,3)} \ge \lambda_2^{(2,3)} \ge \lambda_3^{(2,3)}; \text{ if any of the equality signs in (44) holds ... the solution for the motion parameters and the orientation of the object surface at } t_2 \text{ are unique according to Theorem I ... for the motion from } t_2 \text{ to } t_3 \text{ ... must also be unique}",
          None, lambda: PropertyTarget(check=_multiple_first),
          transcription="The ordering (44)-(45) itself is a labelling (columns of U, V permuted); the claim checked is the case "
                        "analysis that follows it. 'the inequality signs in (34) and (35)' in the seed means (44) and (45)."),
    claim("eq46_49", "(46)-(49)", r"\frac{\Delta}{d_2} \stackrel{\Delta}{=} \begin{bmatrix} a_2 \\ b_2 \\ c_2 \end{bmatrix} \stackrel{\Delta}{=} w v_{21} \begin{bmatrix} -\delta \\ 0 \\ 1 \end{bmatrix} \quad (47) \qquad \overrightarrow{d_{i}} \stackrel{\triangle}{=} \begin{bmatrix} a_{1}' \\ b_{1}' \\ c_{1}' \end{bmatrix} \stackrel{\triangle}{=} w v_{23} \begin{bmatrix} \delta' \\ 0 \\ 1 \end{bmatrix} \quad (48) \qquad \frac{1}{d_2!} \stackrel{\Delta}{=} \begin{bmatrix} a_2! \\ b_2! \\ c_2! \end{bmatrix} \stackrel{\Delta}{=} w! v_{23} \begin{bmatrix} -\delta! \\ 0 \\ 1 \end{bmatrix} \quad (49)",
          None, lambda: PropertyTarget(check=_printed_normals),
          transcription="(46) is lost in the seed; reconstructed from (47) and the sum before (52): d1 = w V21 (δ, 0, 1). "
                        "The seed renders the arrows over d as 'Δ/' or '1/' and the primes of (49) as '!'."),
    claim("eq50_51", "(50)-(51)", r"\overline{d_1} = \overline{d_1'}, \quad \overline{d_2} = \overline{d_2'} \quad (50) \qquad \frac{1}{d_1} = \frac{1}{d_2}, \quad \frac{1}{d_2} = \frac{1}{d_1} \quad (51) \qquad \Rightarrow \; v_{21} = v_{23} \begin{bmatrix} \pm 1 \\ & \pm 1 \\ & \pm 1 \end{bmatrix}",
          None, lambda: PropertyTarget(check=_eq50_51),
          transcription="(51) is printed '1/d1 = 1/d2, 1/d2 = 1/d1' (arrows and primes lost); read as d1 = d2', d2 = d1'. "
                        "The conclusion is step (i) as the outline states it and the text after (59) draws it."),
    claim("eq52_56", "(52)-(56)", r"\frac{\vec d_1 + \vec d_2}{\| \vec d_1 + \vec d_2 \|} = \pm V_3^{(2,1)}, \quad \vec d_1 \times \vec d_2 = 2w^2 \delta V_1^{(2,1)} \times V_3^{(2,1)}, \quad \frac{\vec d_1 \times \vec d_2}{\| \vec d_1 \times \vec d_2 \|} = \pm V_2^{(2,1)}",
          None, lambda: PropertyTarget(check=_identities)),
    claim("eq57_59", "(57)-(59)", r"v_3^{(2,3)} = \pm \frac{\overline{d_1'} + \overline{d_2'}}{\|\overline{d_1'} + \overline{d_2'}\|} \quad (57) \qquad v_{2}^{(2,3)} = \pm \frac{\frac{1}{d_{1}!} \times \frac{1}{d_{2}!}}{\| \frac{1}{d_{1}!} \times \frac{1}{d_{2}!} \|} \quad (58) \qquad v_{1}^{(2,3)} = \pm \frac{\overrightarrow{d_{1}'} + \overrightarrow{d_{2}'}}{\|\overrightarrow{d_{1}'} + \overrightarrow{d_{2}'}\|} \times \frac{\overrightarrow{d_{1}'} \times \overrightarrow{d_{2}'}}{\|\overrightarrow{d_{1}'} \times \overrightarrow{d_{2}'}\|} \quad (59)",
          None, lambda: PropertyTarget(check=_identities23),
          transcription="The seed renders the arrows over d as bars or '1/' and the primes of (58) as '!'; read as d'_1, d'_2 of (48)-(49)."),
    claim("eq64_65", "(64)-(65)", r"\begin{bmatrix} s_1 & x_n \\ s_2 & y_n \\ s_3 & z_n \end{bmatrix} = \begin{bmatrix} x \\ y \\ z \end{bmatrix} \quad (64) \qquad \begin{bmatrix} s_1 & x_n \\ s_2 & y_n \\ s_3 & z_n \end{bmatrix} = \begin{bmatrix} x^n \\ y^n \\ z^n \end{bmatrix} \quad (65)",
          None, lambda: PropertyTarget(check=_eq64_65),
          transcription="(60) (V21 = V23 diag(±1), the result of step (i)) and (62)-(63) are lost or garbled in the seed; "
                        "(61) defines x_n = V21^T x. The printed right side lacks V23^T (see the evidence); in (65) x^n, y^n, z^n is "
                        "x'', y'', z'' and the left side is the V21 coordinates of the t3 point."),
    claim("eq66_69", "(66)-(69)", r"d_{1} = k_{21}^{2} \left\{ \left[ \lambda_{1}^{(2,1)} \right]^{2} x_{n}^{2} + \left[ \lambda_{2}^{(2,1)} \right]^{2} y_{n}^{2} + \left[ \lambda_{3}^{(2,1)} \right]^{2} z_{n}^{2} \right\}, \quad d_1 = x_n^{12} + y_n^{12} + z_n^{12}",
          "k^2*(lambda1^2*xn^2 + lambda2^2*yn^2 + lambda3^2*zn^2) = xn'^2 + yn'^2 + zn'^2", _ellipsoid(),
          section="IV Uniqueness of the motion parameters given four point correspondences in three image frames",
          transcription="The two equations (66), (67) share the constant d1 on the circle, so they are checked as one identity "
                        "for every point of the patch: the t2 ellipsoid value equals the t1 sphere value. The seed prints "
                        "x_n^{12} for x_n'^2 (and x_n^{112} for x_n''^2 in (69)). Part III's k21, λ^(2,1) and the t2, t1 "
                        "coordinates in the V21 frame are Part II's k, λ, x_n, x'_n; checked on Part II's Theorem II scene. "
                        "(68)-(69) are the same identity for the pair (2, 3).",
          try_latex_parser=False),
    claim("eq71_80", "(71)-(80)", r"\left\{ [\lambda_1^{(2,1)}]^2 + [\frac{\lambda_3^{(2,1)}}{\gamma}\alpha]^2 \right\} x_n^2 - \frac{2 d}{\gamma^2} [\lambda_3^{(2,1)}]^2 x_n + \dots = d_1",
          None, lambda: PropertyTarget(missing=(
              "a legible (70)-(80): the seed's (71) and (72) differ in the linear term (2d/γ² against 2α), (73)-(76) "
              "mix d_1, d_2 and h inconsistently, and (78) reads -λ2 = g λ2; moreover they describe circles under an "
              "assumption (two common orientations) that th3.threeviews shows never holds"))),
    claim("eq83_87", "(83)-(87)", r"A_{13} = U_{23} \begin{bmatrix} \pm 1 & & \\ & \pm 1 & \\ & & \pm 1 \end{bmatrix} (g^{-1} I) U_{23}^T, \quad \Lambda_{13} = g^{-1} I",
          None, lambda: PropertyTarget(check=_eq83),
          transcription="The last factor U23^T of (83) is read as U21^T (from (82))."),
]
