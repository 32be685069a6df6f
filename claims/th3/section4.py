"""Part III, Section IV: three views, (32)-(41), the uniqueness result and the steps of its proof, (44)-(87).

Derivations: :mod:`eqaudit.derivations.th3.scenes` (one plane, motions 2 -> 1 and
2 -> 3, every A_ij and k_ij from the model; the ellipses of (70)-(80)), :mod:`eqaudit.derivations.th3.forms`
(the normalised A_ij of (32)-(41), (82)), :mod:`eqaudit.derivations.th3.numeric` (random
three views, including the two families in which the third view does not decide),
:mod:`eqaudit.derivations.th2.frames` ((66)-(69) on Part II's Theorem II scene).
"""
from __future__ import annotations

import sympy as sp

from eqaudit import Evidence, PropertyTarget, Reading, Target
from eqaudit.compare import is_zero
from eqaudit.models.rigid import quaternion_rotation
from eqaudit.derivations.th2 import theorems as p2
from eqaudit.derivations.th2 import frames as fr
from eqaudit.derivations.th3 import forms
from eqaudit.derivations.th3 import numeric as nu
from eqaudit.derivations.th3 import scenes as sc

from ..th2.common import claimer, mat, mat_t
from . import findings as F

claim = claimer("th3", "IV Uniqueness of the motion parameters given four point correspondences in three image frames")
INSTANCES = 12  # random independent three-view instances (each a 50-digit SVD pair)
SPECIAL = 6  # instances of each special three-view family
VIEWS_SETUP = ("three distinct views t1, t2, t3 of one rigid plane not through the camera centre",
               "the four points in front of the camera at t1, t2 and t3 (k_21, k_23 > 0)",
               "no three of the four image points collinear in any view", "F = 1")
SCALE = ("A_ij is normalised to (A_ij)_33 = 1 by (4); a product or inverse of such matrices is not, so the identity "
         "holds only up to the varying factor (3,3) of the right side; no single edit supplies it")


NO_INVERSE = ("the repair replaces A_21 by its inverse, an edit the search does not make; with A_21^{-1} the "
              "statement holds (tests/claims/test_th3.py)")
EVERY_ENTRY = ("the matrix product is evaluated, so the misprinted z'' stands in every entry of the right side and its "
               "repair (z'' -> z' in the vector) is one edit the search cannot express; with z' the statement holds "
               "(tests/claims/test_th3.py)")


def _views(derived, no_repair=""):
    return lambda: Target(derived=derived(), scene=sc.views_scene(), prove_on_model=False, no_repair=no_repair)


def _pt(v):
    return {"1": "Matrix([x', y', z'])", "2": "Matrix([x, y, z])", "3": "Matrix([x'', y'', z''])"}[v]


def _families():
    return {"independent": nu.three_views(INSTANCES), "rotated": _special("rotated"), "shared": _special("shared"),
            "swapped": _special("swapped")}


def _special(family):
    """A special three-view family (see :func:`eqaudit.derivations.th3.numeric._second_motion`)."""
    return nu.three_views(SPECIAL, family)


def _three_views() -> Evidence:
    t = _families()
    ind, rot, shr, swp = t["independent"], t["rotated"], t["shared"], t["swapped"]
    ok = all(x.common_normals == (1,) for x in t.values())
    return Evidence(ok, False, "one common plane orientation at t2 for independent motions; two in two special families",
                    f"Independent motions t2 -> t1, t2 -> t3 of {ind.instances} random planes (points in front in all views, "
                    f"k > 0): Theorem II gives two solutions for each pair in {ind.two_each}/{ind.instances}, the two pairs "
                    f"of normals have {'/'.join(map(str, ind.common_normals))} direction(s) in common, the true one in "
                    f"{ind.truth_is_common}/{ind.instances}: there the third view selects the solution. But the statement "
                    f"fails in the two families of distinct views where both orientations are common (a pair of normals "
                    f"V (±δ, 0, 1) fixes its bisectors V1, V3 and the angle between them): (a) V23 = V21 up to signs with "
                    f"δ' = δ. Views 1 and 3 from the same centre are such (t2 -> t3 is t2 -> t1 followed by a rotation R_c "
                    f"about the origin, A13 ∝ R_c, Λ23 ∝ Λ21): {'/'.join(map(str, rot.common_normals))} common normal(s) in "
                    f"{rot.instances}/{rot.instances}, the second one with the four points in front at t1, t2 and t3 in "
                    f"{rot.alternative_valid}/{rot.instances}; so are the motions A23 = U23 diag(λ1', 1, λ3') V21^T with "
                    f"λ3' drawn and λ1' fixed by δ' = δ (Λ23 not ∝ Λ21): {'/'.join(map(str, shr.common_normals))} common "
                    f"normal(s), the second valid in {shr.alternative_valid}/{shr.instances}. (b) V23 = V21 with columns 1 and "
                    f"3 interchanged and δ' = 1/δ: {'/'.join(map(str, swp.common_normals))} common normal(s), the second "
                    f"valid in {swp.alternative_valid}/{swp.instances}. (In each the same H = A/λ2 serves both solutions, so "
                    f"the second plane has the points in front at all three times as soon as it has them at t2.) Four "
                    f"correspondences in three views then leave two solutions.",
                    {"point": {"family": "views 1 and 3 share the centre", **(rot.example or {})}}, assumptions=VIEWS_SETUP)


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
                    {"point": {"family": "views 1 and 3 share the centre", **(rot.example or {})}}, assumptions=VIEWS_SETUP)


def _step_ii() -> Evidence:
    rot, shr, swp = _special("rotated"), _special("shared"), _special("swapped")
    ok = all(f.proportional == f.instances for f in (rot, shr, swp))
    return Evidence(ok, False, r"\Lambda_{21} = g \Lambda_{23} \text{ whenever both orientations are common}",
                    f"Both orientations common and step (i) holding (V21 = V23 diag(±1), (60)): where V23 = V21 and δ' = δ "
                    f"with Λ23 drawn (family (a) of th3.threeviews, A23 = U23 diag(λ1', 1, λ3') V21^T), V21 = V23 diag(±1) "
                    f"in {shr.same_frame}/{shr.instances} and Λ21 ∝ Λ23 in {shr.proportional}/{shr.instances}. Step (ii) "
                    f"fails where step (i) holds: the concentric circles its proof finds after (69) do not exist there "
                    f"(th3.IV.concentric). (Where views 1 and 3 share the centre, Λ21 ∝ Λ23 in {rot.proportional}/"
                    f"{rot.instances}; in family (b), V23 = V21 P13 and δ' = 1/δ, where step (i) already fails "
                    f"(th3.eq50_51), in {swp.proportional}/{swp.instances}.)",
                    {"point": {"family": "V23 = V21, δ' = δ, Λ23 not ∝ Λ21", **(shr.example or {})}},
                    assumptions=VIEWS_SETUP)


def _multiple_first() -> Evidence:
    r = nu.multiple_first(INSTANCES)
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
                    {"point": {"case": "Δ21 = 0 (λ1 = λ2 = λ3)", **(three["example"] or {})}}, assumptions=VIEWS_SETUP)


def _printed_normals() -> Evidence:
    t = nu.three_views(INSTANCES)
    ok = t.printed_normals == t.instances and t.unit48 == t.instances
    return Evidence(ok, False, r"\vec d_{1,2} = w V_{21} (\pm\delta, 0, 1)^T, \quad \vec d'_{1,2} = w' V_{23} (\pm\delta', 0, 1)^T",
                    f"In {t.printed_normals}/{t.instances} random three-view instances the two derived Theorem II normals of "
                    f"A21 are parallel to V21 (±δ, 0, 1) and those of A23 to V23 (±δ', 0, 1), with δ, δ' as printed. They "
                    f"are direction cosines (unit vectors), so w = (1 + δ²)^-½ in (46)-(47) and w' = (1 + δ'²)^-½ in (49). "
                    f"(48) prints w, not w': w V23 (δ', 0, 1) is a unit vector in {t.unit48}/{t.instances} (only where "
                    f"δ' = δ). Repair: w -> w' in (48).",
                    {"point": {"instance": "the first random three-view instance with δ' != δ", **(t.example48 or {})},
                     "published": (t.example48 or {}).get("|w V23 (delta', 0, 1)|"), "model": "1 (direction cosines)"},
                    assumptions=VIEWS_SETUP)


def _eq50_51() -> Evidence:
    swp, rot, shr = _special("swapped"), _special("rotated"), _special("shared")
    ok = swp.same_frame == swp.instances and rot.same_frame == rot.instances and not swp.swapped_frame
    return Evidence(ok, False, "the two normal directions common ⇒ V21 = V23 diag(±1) only if δ' = δ",
                    f"Both orientations common, family (a) of th3.threeviews (δ' = δ): V21 = V23 diag(±1) in "
                    f"{rot.same_frame}/{rot.instances} where views 1 and 3 share the centre and in {shr.same_frame}/"
                    f"{shr.instances} with Λ23 drawn. Family (b) (V23 = V21 with columns 1 and 3 interchanged, "
                    f"δ' = 1/δ): {'/'.join(map(str, swp.common_normals))} orientations common in all {swp.instances}, but V21 = V23 diag(±1) in {swp.same_frame}/"
                    f"{swp.instances}: there V23 (δ', 0, 1) = V21 (1, 0, 1/δ) ∥ d1 while V23 (-δ', 0, 1) ∥ -d2, so with one "
                    f"w' for both normals (48)-(49) give d1' ∥ d1 and d2' ∥ -d2: neither (50) nor (51) holds for either "
                    f"sign of w', and V1^(2,1) ∥ V3^(2,3) and V3^(2,1) ∥ V1^(2,3) (computed from the SVDs) in {swp.swapped_frame}/"
                    f"{swp.instances}, not V3^(2,1) = ±V3^(2,3) as (52) with (57) would give. Equal orientations fix the normals "
                    f"only up to independent signs (w, w' normalise each pair to unit length, each with its own sign), so step (i) "
                    f"misses this case.",
                    {"point": {"family": "V23 = V21 P13, δ' = 1/δ", **(swp.example or {})}}, assumptions=VIEWS_SETUP)


def _identities23() -> Evidence:
    t = nu.three_views(INSTANCES)
    ok = t.identities23 == t.instances
    return Evidence(ok, False, "(d1' + d2') ∥ V3^(2,3), d1' × d2' ∥ V2^(2,3), V1^(2,3) ∥ (d1'+d2') × (d1'×d2')",
                    f"For the two Theorem II normals of A23 in {t.instances} random instances: (57)-(59) hold in "
                    f"{t.identities23}/{t.instances}.")


def _eq64_65() -> Evidence:
    """Under (60), V21 = V23 S: V23^T x = S V21^T x = S x_n (S = diag(s1, s2, s3), s_i = ±1), not x as printed."""
    V23 = quaternion_rotation(1, *sp.symbols("v1:4", real=True))
    x = sp.Matrix(sp.symbols("x y z", real=True))
    cases, printed = [], []
    for signs in ((1, 1, 1), (1, -1, 1), (-1, 1, -1), (-1, -1, -1)):
        S = sp.diag(*signs)
        xn = (V23 * S).T * x
        cases.append(all(is_zero(e) for e in V23.T * x - S * xn))
        printed.append(all(is_zero(e) for e in x - S * xn))
    # the printed S x_n = x at one rotation: the quaternion (1, 1/2, 0, 0), S = I, x = (0, 1, 0)
    pt = {s_: v for s_, v in zip(sp.symbols("v1:4", real=True), (sp.Rational(1, 2), 0, 0))}
    xn0 = (V23.T * sp.Matrix([0, 1, 0])).xreplace(pt)
    ok = all(cases)
    return Evidence(ok and all(printed), ok, r"V_{23}^T \begin{bmatrix} x \\ y \\ z \end{bmatrix} = \begin{bmatrix} s_1 x_n \\ s_2 y_n \\ s_3 z_n \end{bmatrix}",
                    f"Proved symbolically (V23 the rotation of a symbolic quaternion, sign patterns S): with (60) V21 = V23 S "
                    f"and (61) x_n = V21^T x, V23^T x = S x_n in {sum(cases)}/{len(cases)}; the printed S x_n = x holds in "
                    f"{sum(printed)}/{len(printed)} (e.g. V23 of the quaternion (1, 1/2, 0, 0), S = I, x = (0, 1, 0): "
                    f"S x_n = {list(xn0)}). (64) and (65) lack V23^T on the right, as does the line before (64); the text "
                    f"after them ('by rotating the old coordinate systems using V23') states the corrected form. The "
                    f"hypothesis (60) holds in family (a) of th3.threeviews.",
                    {"point": {"V23": "rotation of the quaternion (1, 1/2, 0, 0)", "S": "I", "x": "(0, 1, 0)",
                               "S x_n": str(list(xn0))}},
                    assumptions=("V23 a rotation, S = diag(±1)", "(60): V21 = V23 S", "(61): x_n = V21^T x"))


def _ellipsoid():
    """(66)-(67): the t2 ellipsoid value of a point equals the t1 sphere value of its image (Part II's scene).

    From the model: x' = H x with H^T H = k^2 V Λ^2 V^T, x_n = V^T x, x'_n = V^T x'."""
    sphere = (p2.xnp.T * p2.xnp)[0]
    ellipsoid = p2.k**2 * sum(p2.lam[i]**2 * p2.xn[i]**2 for i in range(3))
    return lambda: Target(derived=sp.Eq(ellipsoid, sphere), scene=fr.scene("II"),
                          no_repair="the seed renders the primes of x_n'^2 as a 1 in the exponent (a transcription "
                                    "slip): the reading restores them")


def _identities() -> Evidence:
    t = nu.three_views(INSTANCES)
    ok = t.identities == t.instances
    return Evidence(ok, False, "(d1 + d2) ∥ V3, d1 × d2 ∥ V2 and = 2 w² δ V1 × V3",
                    f"For the two Theorem II normals d1, d2 = w V21 (±δ, 0, 1) of {t.instances} random instances: "
                    f"(52) (d1+d2)/|d1+d2| = ±V3, (54) d1 × d2 = 2 w² δ V1 × V3 (scaled to w = 1: the coefficient "
                    f"2δ too) and (55) (d1×d2)/|d1×d2| = ±V2 hold in {t.identities}/{t.instances}; (56) follows as "
                    f"V1 = ±V2 × V3.")


def _ellipse(lams, k, d_):
    """(71)/(72) from the model: (66)/(68) on the plane (70), β = 0, as a quadric in x_n, y_n."""
    name, right = (x.name.replace("{", "").replace("}", "") for x in (k, d_))
    return lambda: Target(derived=sp.Eq(sp.expand(sc.section(lams, k) / k**2), d_ / k**2), scene=sc.ellipse_scene(),
                          no_repair=f"the repair restores the factor {name}² of (66)/(68), {right} -> "
                                    f"{right}/{name}² on the right (a squared factor: two edits of one symbol, "
                                    f"beyond the pairs the search starts from); with it the statement holds "
                                    f"(tests/claims/test_th3_findings.py)")


def _coefficients(lams):
    """Coefficients of x_n², x_n, y_n² and 1 in (71)/(72) as printed (with k dropped): (66)/(68) on (70), divided by k²."""
    poly = sp.Poly(sp.expand(sc.section(lams, 1)), sc.xn2, sc.yn2)
    return [poly.coeff_monomial(m) for m in (sc.xn2**2, sc.xn2, sc.yn2**2, 1)]


def _eq73_76() -> Evidence:
    """(73)-(76): (71)/d_1 and h (72)/d_2 have equal coefficients of x_n², x_n, y_n², 1."""
    h = sp.Symbol("h", positive=True)
    d1, d2 = sc.dd
    c21, c23 = _coefficients(sc.lam21), _coefficients(sc.lam23)
    l1, l2, l3 = sc.lam21
    m1, m2, m3 = sc.lam23
    a, g = sc.alpha, sc.gamma
    printed = [  # (73)-(76) as printed, "−" in (73) read as "="
        (l1**2 + (l3 / g * a)**2, h * d1 / d2 * (m1**2 + (m3 / g * a)**2)),
        (-2 * a / d1 * (l3 / g)**2, h / d2 * (-2 * a * (m3 / g)**2)),
        (l2**2 / d1, h / d2 * m2**2),
        ((l3 / g)**2 / d1, h / d2 * (m3 / g)**2),
    ]
    derived = [(c21[0], h * d1 / d2 * c23[0]), (c21[1] / d1, h / d2 * c23[1]), (c21[2] / d1, h / d2 * c23[2]),
               (c21[3] / d1, h / d2 * c23[3])]
    ok = all(is_zero((pl - pr) - (dl - dr)) for (pl, pr), (dl, dr) in zip(printed, derived))
    return Evidence(ok, ok, r"\frac{c^{(2,1)}_m}{d_1} = \frac{h}{d_2} c^{(2,3)}_m \text{ for } m = x_n^2, x_n, y_n^2, 1",
                    "Proved symbolically: the coefficients of x_n², x_n, y_n² and 1 in (71) and (72) (as printed, from (66), "
                    "(68) on the plane (70) with β = 0), divided by d_1 and d_2 and set proportional with the constant h, are "
                    "(73)-(76) (the '−' after the first bracket of (73) read as '='; (73) is multiplied by d_1). The "
                    "proportionality itself is step (ii)'s hypothesis (two concentric circles), th3.step_ii.")


def _eq77_80() -> Evidence:
    """(77)-(80): g = (d_1 h/d_2)^{1/2} and (73)-(76) give λ_j^(2,1) = g λ_j^(2,3) for non-negative singular values.

    From the coefficient equations as the paper states them (th3.eq73_76 checks them on the ellipses): (76) and (75)
    solved for λ3², λ2², and (73) with (77) for λ1², each with h = g² d_2/d_1; then the positive root."""
    l, al, ga = sc.lam21, sc.alpha, sc.gamma
    m = sp.symbols("lambda'_1:4", positive=True)      # the singular values λ^(2,3), non-zero in Theorem II's case
    d1, d2, h = sp.symbols("d_1 d_2 h", positive=True)
    g = sp.sqrt(d1 * h / d2)
    eq76 = sp.Eq((l[2] / ga)**2 / d1, h / d2 * (m[2] / ga)**2)
    eq75 = sp.Eq(l[1]**2 / d1, h / d2 * m[1]**2)
    eq73 = sp.Eq(l[0]**2 + (l[2] * al / ga)**2, h * d1 / d2 * (m[0]**2 + (m[2] * al / ga)**2))
    pos = sp.Symbol("L", positive=True)
    roots = {j: sp.solve(e.subs(l[j], pos), pos) for e, j in ((eq76, 2), (eq75, 1))}
    roots[0] = sp.solve(eq73.subs(l[2], g * m[2]).subs(l[0], pos), pos)
    ok = all(len(r) == 1 and sp.simplify(r[0] - g * m[j]) == 0 for j, r in roots.items())
    return Evidence(ok, ok, r"\Lambda_{21} = g \Lambda_{23}, \quad g = (d_1 h / d_2)^{1/2}",
                    "Proved symbolically from (73)-(76) as printed, with g = (d_1 h/d_2)^{1/2}: (76) and (75) have the "
                    "single positive root λ3 = g λ3' (77) and λ2 = g λ2' ((78) prints it with a minus sign, th3.eq78), and "
                    "(73) with (77) substituted λ1 = g λ1' (79), so Λ21 = g Λ23 (80) for positive singular values "
                    f"(roots {', '.join(f'λ{j + 1} = {sp.sstr(r)}' for j, r in sorted(roots.items()))}). The algebra is "
                    "right; what it rests on is not always: step (ii)'s hypothesis (both orientations common) holds in "
                    "both special families of th3.threeviews, but (71), (72) are proportional only if two circles of "
                    "(66), (68) are concentric, which holds in family (a) (there Λ21 ∝ Λ23) and fails in family (b) "
                    "(th3.IV.concentric), where Λ21 ∝ Λ23 fails too (th3.step_ii).")


def _eq73_substituted() -> Evidence:
    """'Substituting (78) into (73) gives' λ1² + (gα/γ λ3')² = (g λ1')² + (gα/γ λ3')²: (78) is about λ2, which (73)
    does not contain; (77) λ3 = g λ3' gives the display. Judged as a citation: does the display follow from it?"""
    l, m, g, al, ga = sc.lam21, sc.lam23, sc.g_, sc.alpha, sc.gamma
    eq73 = l[0]**2 + (l[2] * al / ga)**2 - g**2 * (m[0]**2 + (m[2] * al / ga)**2)     # h d1/d2 = g² by g's definition
    display = l[0]**2 + (g * al / ga * m[2])**2 - ((g * m[0])**2 + (g * al / ga * m[2])**2)
    cites = {"(77)": {l[2]: g * m[2]}, "(78)": {l[1]: -g * m[1]}}
    follows = {lab: sp.expand(eq73.xreplace(sub) - display) == 0 for lab, sub in cites.items()}
    # λ1 = 7, λ3 = 4, λ1' = 8, λ3' = 1, g = α = γ = 1 (λ2 in [4, 7], λ2' in [1, 8], each ordered as (44)-(45)): (73)
    # holds, (78) says nothing about these values, and the display fails (λ3 != g λ3')
    pt = {l[0]: 7, l[2]: 4, m[0]: 8, m[2]: 1, g: 1, al: 1, ga: 1}
    left, right = l[0]**2 + (g * al / ga * m[2])**2, (g * m[0])**2 + (g * al / ga * m[2])**2
    assert eq73.xreplace(pt) == 0
    return Evidence(follows["(78)"], True, "the display is (73) with (77) substituted",
                    f"With h d1/d2 = g² (g's definition), (73) with (77) λ3 = g λ3' substituted is the display: "
                    f"{follows['(77)']}; (78) is about λ2, which (73) does not contain, so substituting it leaves (73) as "
                    f"it is; the display is (73) with (78) substituted: {follows['(78)']}. At λ1 = 7, λ3 = 4, λ1' = 8, "
                    f"λ3' = 1, g = α = γ = 1 (73) holds and (78) is silent, but the display's sides are "
                    f"{left.xreplace(pt)} and {right.xreplace(pt)}. (On the proof's premises the display holds, through (77).) "
                    f"Repair: (77) for (78).",
                    {"point": {"lambda1": "7", "lambda3": "4", "lambda1'": "8", "lambda3'": "1", "g": "1", "alpha": "1",
                               "gamma": "1"},
                     "left": str(left.xreplace(pt)), "right": str(right.xreplace(pt)),
                     "note": "(73) holds here and (78) does not involve these values: the display does not follow from them"},
                    repairs=("(77) for (78)",))


def _frame_normal(w, delta):
    """After (59): V^T (w V (δ, 0, 1)^T) = w (δ, 0, 1)^T, from V^T V = I (the model's rotation)."""
    u = sp.Matrix([delta, 0, 1])
    return lambda: Target(derived=sp.Eq(sc.Vs.T * (w * sc.Vs * u), w * u), scene=sc.normals_scene())


def _centres() -> Evidence:
    """After (69): the centre of the circle cut from (66) by the plane does not depend on d_1.

    In the V21 frame (66) is x^T Q x = d_1, Q = k² diag(λ²), and the plane (70) is α x_n + γ z_n = 1 (β = 0).
    With c = Q^{-1} n/(n^T Q^{-1} n) and x = c + s e_y + t (γ, 0, −α), the section's quadratic in (s, t) has no
    linear terms: its centre is c for every d_1, at the distance |c_x| from the z_n axis."""
    l1, l2, l3 = sc.lam21
    a, g, k = sc.alpha, sc.gamma, sc.k21
    Q = k**2 * sp.diag(l1**2, l2**2, l3**2)
    n = sp.Matrix([a, 0, g])
    c = Q.inv() * n / (n.T * Q.inv() * n)[0]
    s_, t_ = sp.symbols("s t")
    x = c + s_ * sp.Matrix([0, 1, 0]) + t_ * sp.Matrix([g, 0, -a])
    q = sp.expand((x.T * Q * x)[0])
    centred = all(is_zero(sp.diff(q, v).subs({s_: 0, t_: 0})) for v in (s_, t_)) and is_zero((n.T * c)[0] - 1)
    pt = {l1: 2, l2: 1, l3: sp.Rational(1, 2), a: 2, g: 1, k: 1}   # α/γ = δ = ((λ1² - λ2²)/(λ2² - λ3²))^½ = 2
    cx = sp.cancel(c[0]).xreplace(pt)
    round_ = q.coeff(s_, 2).xreplace(pt) * (a**2 + g**2).xreplace(pt) == q.coeff(t_, 2).coeff(s_, 0).xreplace(pt)
    holds = not centred
    return Evidence(holds, centred, r"c = \frac{Q^{-1} n}{n^T Q^{-1} n} \text{ for every } d_1, \quad Q = k_{21}^2 \Lambda_{21}^2",
                    f"Proved symbolically: in the V21 frame the plane α x_n + γ z_n = 1 cuts the ellipsoid (66), x^T Q x = d_1 "
                    f"with Q = k21² diag(λ²), in an ellipse centred at c = Q^{{-1}}n/(n^T Q^{{-1}} n) (the section's quadratic "
                    f"in plane coordinates about c has no linear terms, and d_1 enters only its constant term), a circle "
                    f"where α/γ = ±δ ((46)-(49)). So the centre does not move as d_1 grows and does not tend to the z_n axis: "
                    f"its distance from it is |c_x| = (α/λ1²)/(α²/λ1² + γ²/λ3²), e.g. {cx} for λ = (2, 1, 1/2), α = 2, "
                    f"γ = 1 (α/γ = δ = 2: {'a circle' if round_ else 'not a circle'}), k21 = 1, for every d_1. (The centres "
                    f"are on the x_n z_n plane, as stated.)",
                    {"point": {"lambda": "(2, 1, 1/2)", "alpha": "2", "gamma": "1", "k21": "1", "distance": str(cx)}},
                    assumptions=("(66) in the V21 frame: x^T Q x = d_1, Q = k21² diag(λ1², λ2², λ3²), λ_j, k21 > 0",
                                 "the plane (70) with β = 0 (its normal ⊥ y_n, as (46)-(49) give it), α != 0"))


def _concentric() -> Evidence:
    same_c, worst, example = nu.concentric(SPECIAL, "shared")
    same_a, _, _ = nu.concentric(SPECIAL, "rotated")
    same_b, _, _ = nu.concentric(SPECIAL, "swapped")
    holds = same_c == SPECIAL
    return Evidence(holds, False, r"c^{(2,1)} = c^{(2,3)} \iff (H_{21}^T H_{21})^{-1} n \parallel (H_{23}^T H_{23})^{-1} n",
                    f"Each family of circles (66), (68) on the plane has one fixed centre c = Q^{{-1}}n/(n^T Q^{{-1}}n), "
                    f"Q = H^T H (th3.IV.centres), so two concentric circles exist only if the two centres coincide. Under "
                    f"what the proof has asserted by then (both orientations common, and (60) V21 = V23 diag(±1): family "
                    f"(a) of th3.threeviews) they do where views 1 and 3 share the centre ({same_a}/{SPECIAL}), but not "
                    f"where Λ23 is not ∝ Λ21 (V23 = V21, δ' = δ): {same_c}/{SPECIAL}, largest distance between the centres "
                    f"{worst}. (Nor in family (b), V23 = V21 P13, δ' = 1/δ, where (60) fails: {same_b}/{SPECIAL}.)",
                    {"point": {"family": "V23 = V21, δ' = δ, Λ23 not ∝ Λ21", **example}}, assumptions=VIEWS_SETUP)


def _svd_chain() -> Evidence:
    """(82), the two lines after A13 = A23 A21^{-1}: as printed, with A23, A21 inside the SVD brackets.

    With Λ there (the SVD (42)) the chain is (U Λ V^T)^{-1} = V Λ^{-1} U^T, proved for the rotation V of a symbolic
    quaternion (the same for U) and checked on random three views; as printed it says A = U A V^T."""
    V = quaternion_rotation(1, *sp.symbols("q1:4", real=True))
    L = sp.diag(*sc.lam21)
    proved = all(is_zero(e) for e in V.T * V - sp.eye(3)) and all(is_zero(e) for e in V * V.T - sp.eye(3)) \
        and L * L.inv() == sp.eye(3)
    with_lambda, printed, example = nu.svd_chain(INSTANCES)
    holds = printed == INSTANCES
    return Evidence(holds, False, r"A_{13} = (U_{23} \Lambda_{23} V_{23}^T)(V_{21} \Lambda_{21}^{-1} U_{21}^T)",
                    f"As printed, with A23, A21 inside the brackets, the chain says A23 A21^{{-1}} = "
                    f"(U23 A23 V23^T)(V21 A21^{{-1}} U21^T): it holds in {printed}/{INSTANCES} random three views. "
                    f"With Λ23, Λ21 there (the SVD (42), as (83) prints them) it holds in {with_lambda}/{INSTANCES}, "
                    f"and the last step (U Λ V^T)^{{-1}} = V Λ^{{-1}} U^T is {'proved' if proved else 'not proved'} "
                    f"symbolically "
                    f"(V^T V = V V^T = I for the rotation of a symbolic quaternion, Λ Λ^{{-1}} = I).",
                    {"point": example} if example else None,
                    assumptions=("two rigid motions t2 -> t1, t2 -> t3 of one plane, the four points in front in "
                                 "every view", "A_ij normalised to (A_ij)_33 = 1 by (4)"))


def _eq83_printed() -> Evidence:
    good, worst = nu.eq83_printed(20)
    right = nu.eq83(20)
    return Evidence(good == 20, False, r"A_{13} = g^{-1} U_{23} S U_{21}^T",
                    f"(82) with (60), (80) gives A13 = A23 A21^{{-1}} = g^{{-1}} U23 S U21^T (its first line prints U21^T): "
                    f"true in {right}/20 three views where V21 = V23 S and Λ21 = g Λ23 (views 1 and 3 from one "
                    f"centre, points in front, k > 0). The later lines of (83) end in U23^T instead: U23 S g^{{-1}} "
                    f"U23^T = A13 in {good}/20 (largest difference {worst}). Either way its singular values are equal "
                    f"(th3.eq84_87 on their value).",
                    {"point": {"family": "views 1 and 3 from one centre", "largest |A13 - U23 S U23^T/g|": worst}},
                    assumptions=VIEWS_SETUP + ("(60): V21 = V23 S", "(80): Λ21 = g Λ23"))


def _eq84_87() -> Evidence:
    unnormalised = nu.eq83(20)
    good, example = nu.lambda13(20)
    return Evidence(good == 20, False, r"\Lambda_{13} = g^{-1} I / |(A_{23} A_{21}^{-1})_{33}|",
                    f"With V21 = V23 S (S = diag(±1)) and Λ21 = g Λ23, A23 A21^{{-1}} = g^{{-1}} U23 S U21^T and all its "
                    f"singular values equal 1/g ({unnormalised}/20 such three views). But Λ13 are the singular values "
                    f"of the pure-parameter matrix A13, normalised to (A13)_33 = 1 by (4): A13 = A23 A21^{{-1}} / "
                    f"(A23 A21^{{-1}})_33 (th3.a33-normalisation), so the three equal singular values are "
                    f"g^{{-1}}/|(A23 A21^{{-1}})_33|; Λ13 = g^{{-1}} I in {good}/20 instances with A21, A23 normalised. "
                    f"The conclusion that follows, three equal singular values, holds.",
                    {"point": example} if example else None,
                    assumptions=VIEWS_SETUP + ("A21, A23 pure-parameter matrices ((A)_33 = 1, (4))",
                                               "(60): V21 = V23 S", "(80): Λ21 = g Λ23"))


CLAIMS = [
    claim("eq32", "(32)", r"\begin{bmatrix} x' \\ y' \\ z' \end{bmatrix} = k_{21}^{A_{21}} \begin{bmatrix} x \\ y \\ z \end{bmatrix}",
          f"{_pt('1')} = k21*{mat('A21')}*{_pt('2')}", _views(lambda: forms.pure_map("21", "2", "1")), seed_lines=(1708, 1711),
          transcription="k_{21}^{A_{21}} is k_21 A_21 (the matrix set as a superscript)."),
    claim("eq33", "(33)", r"\begin{bmatrix} x \\ y \end{bmatrix} = k_{12}^{A}_{12} \begin{bmatrix} x' \\ y' \\ z' \end{bmatrix}",
          f"{_pt('2')} = k12*{mat('A12')}*{_pt('1')}", _views(lambda: forms.pure_map("12", "1", "2")), seed_lines=(1713, 1716),
          transcription="The row z of the left vector is lost and 'k_{12}^{A}_{12}' is k_12 A_12, as in (38)."),
    claim("eq34", "(34)", r"k_{21}^{-1} A_{21} \begin{bmatrix} x^{t} \\ y^{t} \\ z^{t} \end{bmatrix} = \begin{bmatrix} x \\ y \\ z \end{bmatrix}",
          f"1/k21*{mat('A21')}*{_pt('1')} = {_pt('2')}", _views(forms.inverse_map, NO_INVERSE), seed_lines=(1718, 1721),
          finding=F.A21_INVERSE,
          transcription="x^t is x' (the seed's rendering of a prime, as the dagger of (1))."),
    claim("eq35", "(35)", r"A_{12} = A_{21}^{-1}", f"{mat('A12')} = {mat('A21')}^(-1)",
          _views(lambda: forms.inverse_pure()[0], SCALE), seed_lines=(1723, 1728), finding=F.NORMALISED,
          notes="From (32)-(34): k12 A12 = (k21 A21)^{-1}, so A12 = A21^{-1}/(A21^{-1})_33 and k12 = (A21^{-1})_33/k21."),
    claim("IV.inverse", "Section IV, A_ij = A_ji^{-1}", r"It can be shown that A_{ij} = A_{ji}^{-1}",
          f"{mat('A13')} = {mat('A31')}^(-1)", _views(lambda: sp.Eq(forms.A("13"), forms.normalised(forms.A("31").inv())), SCALE),
          seed_lines=(1708, 1708), finding=F.NORMALISED, transcription="Checked for i = 1, j = 3."),
    claim("eq35.k", "(35) k", r"k_{12} = k_{21}^{-1}", "k12 = 1/k21", _views(lambda: forms.inverse_pure()[1]),
          try_latex_parser=True, seed_lines=(1723, 1728), finding=F.NORMALISED),
    claim("eq36", "(36)", r"A_{ij} = A_{nj} A_{in}", f"{mat('A13')} = {mat('A23')}*{mat('A12')}",
          _views(lambda: forms.composed_pure()[0], SCALE), seed_lines=(1728, 1736), finding=F.NORMALISED,
          transcription="Checked for i = 1, j = 3, n = 2 (the case the text proves).",
          notes="k13 A13 = k23 k12 A23 A12 (th3.eq40.product) holds; the split into (36) and (37) does not."),
    claim("eq37", "(37)", r"k_{ij} = k_{nj} k_{in}", "k13 = k23*k12", _views(lambda: forms.composed_pure()[1]),
          try_latex_parser=True, seed_lines=(1733, 1736), finding=F.NORMALISED,
          transcription="Checked for i = 1, j = 3, n = 2."),
    claim("eq38", "(38)", r"\begin{bmatrix} x \\ y \\ z \end{bmatrix} = k_{12} A_{12} \begin{bmatrix} x' \\ y' \\ z' \end{bmatrix}",
          f"{_pt('2')} = k12*{mat('A12')}*{_pt('1')}", _views(lambda: forms.pure_map("12", "1", "2")), notes="(33) restated.",
          seed_lines=(1736, 1739)),
    claim("eq39", "(39)", r"\begin{bmatrix} x'' \\ y'' \end{bmatrix} = k_{23} A_{23} \begin{bmatrix} x \\ y \\ z \end{bmatrix}",
          f"{_pt('3')} = k23*{mat('A23')}*{_pt('2')}", _views(lambda: forms.pure_map("23", "2", "3")),
          transcription="The row z'' of the left vector is lost.", seed_lines=(1741, 1744)),
    claim("eq40", "(40)", r"\begin{bmatrix} \mathbf{x}'' \\ \mathbf{y}'' \\ \mathbf{z}'' \end{bmatrix} = k_{23}k_{12}A_{23}A_{12} \qquad \begin{bmatrix} \mathbf{x}^{\dagger} \\ \mathbf{y}^{\dagger} \\ \mathbf{z}^{\dagger} \end{bmatrix}",
          f"{_pt('3')} = k23*k12*{mat('A23')}*{mat('A12')}*{_pt('1')}", _views(forms.product_map), seed_lines=(1746, 1749),
          transcription="The dagger is the seed's prime: (x', y', z')."),
    claim("eq41", "(41)", r"\begin{bmatrix} x'' \\ y'' \\ z'' \end{bmatrix} = k_{13}A_{13} \begin{bmatrix} x' \\ y' \\ z'' \end{bmatrix}",
          f"{_pt('3')} = k13*{mat('A13')}*Matrix([x', y', z''])", _views(lambda: forms.pure_map("13", "1", "3"), EVERY_ENTRY),
          seed_lines=(1751, 1754), finding=F.Z_PRIMED),
    claim("eq40.product", "(40)-(41)", r"k_{23}k_{12}A_{23}A_{12}, k_{13}A_{13}",
          f"k13*{mat('A13')} = k23*k12*{mat('A23')}*{mat('A12')}", _views(forms.product), seed_lines=(1746, 1754),
          composed="(40) and (41) have the same left side for every point of the plane, so their matrices agree: "
                   "k13 A13 = k23 k12 A23 A12 (what 'From (40) and (41), we see that' can conclude)."),
    claim("threeviews", "Section IV result", "We have thus proved that given four image point correspondences in three image frames, the solution for the motion parameters is unique.",
          None, lambda: PropertyTarget(check=_three_views), seed_lines=(2077, 2077), finding=F.THREE_VIEWS),
    claim("step_ii", "Section IV (ii)", r"(ii) Prove that \Lambda_{21} = g \Lambda_{23} for some constant g.",
          None, lambda: PropertyTarget(check=_step_ii), seed_lines=(1788, 1788), inherited_from="th3.IV.concentric",
          notes="Under the proof's hypothesis (both solutions for the orientation at t2 the same for 2 -> 1 and 2 -> 3)."),
    claim("step_iii", "Section IV (iii)", r"(iii) Prove that \Lambda_{13} = g^{2} I. Then the three singular values for the motion from t_{1} to t_{3} are identical, which implies from [2] that the solution of the motion parameters for the motion from t_{1} to t_{3} is unique, contradicting to the assumption that there are two solutions.",
          None, lambda: PropertyTarget(check=_step_iii), seed_lines=(1789, 1789), finding=F.THREE_VIEWS,
          notes="The outline prints Λ13 = g² I; (83)-(87) derive g^{-1} I (th3.eq84_87). The finding does not depend on which."),
    claim("eq44_45", "(44)-(45)", r"\lambda_1^{(2,1)} \ge \lambda_2^{(2,1)} \ge \lambda_3^{(2,1)}; \lambda_1^{(2,3)} \ge \lambda_2^{(2,3)} \ge \lambda_3^{(2,3)}; If any of the equality signs in (44) holds … the solution for the motion parameters and the orientation of the object surface at t_2 are unique according to Theorem I in [2] … solution for the motion parameters must also be unique",
          None, lambda: PropertyTarget(check=_multiple_first), seed_lines=(1793, 1805), finding=F.MULTIPLE,
          transcription="The ordering (44)-(45) itself is a labelling (columns of U, V permuted); the claim checked is the case "
                        "analysis that follows it. 'the inequality signs in (34) and (35)' in the seed means (44) and (45): a further "
                        "slip, restored because the claim is already a discrepancy (th3.multiple-singular-values)."),
    claim("eq46_49", "(46)-(49)", r"\frac{\Delta}{d_2} \stackrel{\Delta}{=} \begin{bmatrix} a_2 \\ b_2 \\ c_2 \end{bmatrix} \stackrel{\Delta}{=} w v_{21} \begin{bmatrix} -\delta \\ 0 \\ 1 \end{bmatrix}; \overrightarrow{d_{i}} \stackrel{\triangle}{=} \begin{bmatrix} a_{1}' \\ b_{1}' \\ c_{1}' \end{bmatrix} \stackrel{\triangle}{=} w v_{23} \begin{bmatrix} \delta' \\ 0 \\ 1 \end{bmatrix}; \frac{1}{d_2!} \stackrel{\Delta}{=} \begin{bmatrix} a_2! \\ b_2! \\ c_2! \end{bmatrix} \stackrel{\Delta}{=} w! v_{23} \begin{bmatrix} -\delta! \\ 0 \\ 1 \end{bmatrix}",
          None, lambda: PropertyTarget(check=_printed_normals), seed_lines=(1805, 1826), finding=F.W_IN_48,
          transcription="(46) is lost in the seed; reconstructed from (47) and the sum before (52): d1 = w V21 (δ, 0, 1). "
                        "The seed renders the arrows over d as 'Δ/' or '1/' and the primes of (49) as '!'. (48)'s w, "
                        "where (49) and the text have w', is judged as printed (a lost prime: th3.eq48-w)."),
    claim("eq50_51", "(50)-(51)", r"\overline{d_1} = \overline{d_1'}, \quad \overline{d_2} = \overline{d_2'}; \frac{1}{d_1} = \frac{1}{d_2}, \quad \frac{1}{d_2} = \frac{1}{d_1}; v_{21} = v_{23}; \begin{bmatrix} \pm 1 \\ & \pm 1 \\ & \pm 1 \end{bmatrix}",
          None, lambda: PropertyTarget(check=_eq50_51), seed_lines=(1783, 1836), finding=F.THREE_VIEWS,
          transcription="(51) is printed '1/d1 = 1/d2, 1/d2 = 1/d1' (arrows and primes lost); read as d1 = d2', d2 = d1'. "
                        "The conclusion V21 = V23 diag(±1) is step (i) as the outline states it and the text after (59) draws it."),
    claim("eq52_56", "(52)-(56)", r"\frac{\overrightarrow{d_1} + \overrightarrow{d_2}}{\parallel \overrightarrow{d_1} + \overrightarrow{d_2} \parallel} = \pm v_3^{(2,1)}; \frac{1}{d_1} \times \frac{1}{d_2} = 2w^2 \delta V_1^{(2,1)} \times V_3^{(2,1)}; \frac{\overrightarrow{d_1} \times \overrightarrow{d_2}}{\parallel \overrightarrow{d_1} \times \overrightarrow{d_2} \parallel} = \pm v_2^{(2,1)}",
          None, lambda: PropertyTarget(check=_identities), seed_lines=(1838, 1892),
          transcription="'1/d' is the seed's rendering of the arrow over d."),
    claim("eq57_59", "(57)-(59)", r"v_3^{(2,3)} = \pm \frac{\overline{d_1'} + \overline{d_2'}}{\|\overline{d_1'} + \overline{d_2'}\|}; v_{2}^{(2,3)} = \pm \frac{\frac{1}{d_{1}!} \times \frac{1}{d_{2}!}}{\| \frac{1}{d_{1}!} \times \frac{1}{d_{2}!} \|}; v_{1}^{(2,3)} = \pm \frac{\overrightarrow{d_{1}'} + \overrightarrow{d_{2}'}}{\|\overrightarrow{d_{1}'} + \overrightarrow{d_{2}'}\|} \times \frac{\overrightarrow{d_{1}'} \times \overrightarrow{d_{2}'}}{\|\overrightarrow{d_{1}'} \times \overrightarrow{d_{2}'}\|}",
          None, lambda: PropertyTarget(check=_identities23), seed_lines=(1894, 1903),
          transcription="The seed renders the arrows over d as bars or '1/' and the primes of (58) as '!'; read as d'_1, d'_2 of (48)-(49)."),
    claim("eq64_65", "(64)-(65)", r"\begin{bmatrix} s_1 & x_n \\ s_2 & y_n \\ s_3 & z_n \end{bmatrix} = \begin{bmatrix} x \\ y \\ z \end{bmatrix}; \begin{bmatrix} s_1 & x_n \\ s_2 & y_n \\ s_3 & z_n \end{bmatrix} = \begin{bmatrix} x^n \\ y^n \\ z^n \end{bmatrix}",
          None, lambda: PropertyTarget(check=_eq64_65), seed_lines=(1905, 1937), finding=F.V23_LOST,
          transcription="(60) (V21 = V23 diag(±1), the result of step (i)) and (62)-(63) are lost or garbled in the seed; "
                        "(61) defines x_n = V21^T x. In (65) x^n, y^n, z^n is x'', y'', z'' and the left side the V21 coordinates of the t3 point."),
    claim("IV.normals21", "after (61), t2 -> t1", r"V_{21}^{T} w V_{21} \begin{bmatrix} \pm \delta \\ 0 \\ 1 \end{bmatrix} = w' \begin{bmatrix} \pm \delta \\ 0 \\ 1 \end{bmatrix}",
          f"{mat_t('v')}*w*{mat('v')}*Matrix([delta, 0, 1]) = w'*Matrix([delta, 0, 1])", _frame_normal(sc.w_, sc.delta_),
          seed_lines=(1959, 1961), finding=F.W_PRIMED,
          transcription="Checked for +δ; the columns of V21 are v_ij."),
    claim("IV.normals23", "after (61), t2 -> t3", r"v_{23}^{T} \cdot w'v_{23} \begin{bmatrix} \pm \delta' \\ 0 \\ 1 \end{bmatrix} = w' \begin{bmatrix} \pm \delta' \\ 0 \\ 1 \end{bmatrix}",
          f"{mat_t('v')}*w'*{mat('v')}*Matrix([delta', 0, 1]) = w'*Matrix([delta', 0, 1])", _frame_normal(sc.wp_, sc.deltap_),
          seed_lines=(1963, 1965), transcription="Checked for +δ'; the columns of V23 are v_ij (the same scene)."),
    claim("eq66_69", "(66)-(69)", r"d_{1} = k_{21}^{2} \left\{ \left[ \lambda_{1}^{(2,1)} \right]^{2} x_{n}^{2} + \left[ \lambda_{2}^{(2,1)} \right]^{2} y_{n}^{2} + \left[ \lambda_{3}^{(2,1)} \right]^{2} z_{n}^{2} \right\}, d_1 = x_n^{12} + y_n^{12} + z_n^{12}",
          "k^2*(lambda1^2*xn^2 + lambda2^2*yn^2 + lambda3^2*zn^2) = xn^12 + yn^12 + zn^12", _ellipsoid(),
          seed_lines=(1937, 1957), finding=F.PRIMES,
          readings=(Reading("primes restored",
                            "k^2*(lambda1^2*xn^2 + lambda2^2*yn^2 + lambda3^2*zn^2) = xn'^2 + yn'^2 + zn'^2",
                            "x_n^{12} read as x_n'^2: the t1 point's sphere, as the text says ('at t_1 ... the "
                            "sphere')"),),
          transcription="Judged as printed, with the exponent 12 (the seed renders the prime of x_n'^2 as a 1, and "
                        "x_n''^2 of (69) as x_n^{112}). The two equations (66), (67) share the constant d1 on the "
                        "circle, so they are checked as one identity for every point of the patch: the t2 ellipsoid "
                        "value equals the t1 sphere value. Part III's k21, λ^(2,1) and the t2, t1 coordinates in the "
                        "V21 frame are Part II's k, λ, x_n, x'_n; checked on Part II's Theorem II scene. (68)-(69) are "
                        "the same identity for the pair (2, 3).",
          try_latex_parser=False),
    claim("IV.centres", "after (69), the circles' centres", r"Obviously, for a particular planar patch, as \mathbf{d}_1 increases, the dimension of the ellipsoid in (66) also increases and, consequently, the center of the rigid circle that lies on the intersection of the planar patch and the ellipsoid becomes closer to the z_n axis. In the limit, as d_1 goes to infinity, the center is on the z axis.",
          None, lambda: PropertyTarget(check=_centres), seed_lines=(1967, 1967), finding=F.CENTRES),
    claim("IV.concentric", "after (69), concentric circles", r"From the above, it is obvious that there exist at least two rigid circles lying on the intersections of the planar patch and the ellipsoids in (66) and (68), respectively, such that the centers coincide with each other",
          None, lambda: PropertyTarget(check=_concentric), seed_lines=(1973, 1973), finding=F.CENTRES),
    claim("eq71", "(71)", r"\left\{ \left[ \lambda_{1}^{(2,1)} \right]^{2} + \left[ \frac{\lambda_{3}^{(2,1)}}{\gamma} \alpha \right]^{2} \right\} x_{n}^{2} - \frac{2 d}{\gamma^{2}} \left[ \lambda_{3}^{(2,1)} \right]^{2} x_{n} + \left[ \lambda_{2}^{(2,1)} \right]^{2} y_{n}^{2}, + \left[ \frac{\lambda_3^{(2,1)}}{\gamma} \right]^2 = d_1",
          "(lambda1^2 + (lambda3/gamma*alpha)^2)*xn^2 - 2*alpha/gamma^2*lambda3^2*xn + lambda2^2*yn^2 + (lambda3/gamma)^2 = d1",
          _ellipse(sc.lam21, sc.k21, sc.dd[0]), seed_lines=(1975, 1983), finding=F.K_DROPPED,
          readings=(Reading("2d as 2 d_1", "(lambda1^2 + (lambda3/gamma*alpha)^2)*xn^2 - 2*d1/gamma^2*lambda3^2*xn + "
                                           "lambda2^2*yn^2 + (lambda3/gamma)^2 = d1", "the printed d taken as the d_1 of (66)"),),
          transcription="'2d/γ²' is OCR for 2α/γ² (the x_n term of (1 − α x_n)²/γ², as (72) prints it); λ_j^(2,1) is lambda_j. "
                        "(70) is the plane α x_n + β y_n + γ z_n = 1 with β = 0 (its normal is ⊥ y_n, the text after (59))."),
    claim("eq72", "(72)", r"\left\{ \left[ \lambda_{1}^{(2,3)} \right]^{2} + \left[ \frac{\lambda_{3}^{(2,3)}}{\gamma} \alpha \right]^{2} \right\} x_{n}^{2} - 2\alpha \left[ \frac{\lambda_{3}^{(2,3)}}{\gamma} \right]^{2} x_{n} + \left[ \lambda_{2}^{(2,3)} \right]^{2} y_{n}^{2}, + \left[ \frac{\lambda_3^{(2,3)}}{Y} \right]^2 = d_2",
          "(lambda1'^2 + (lambda3'/gamma*alpha)^2)*xn^2 - 2*alpha*(lambda3'/gamma)^2*xn + lambda2'^2*yn^2 + (lambda3'/gamma)^2 = d2",
          _ellipse(sc.lam23, sc.k23, sc.dd[1]), seed_lines=(1985, 1989), finding=F.K_DROPPED,
          transcription="'Y' in the last bracket is OCR for γ, a further slip restored since the dropped k_23^2 makes "
                        "(72) a discrepancy either way; λ_j^(2,3) is lambda_j'."),
    claim("eq73_76", "(73)-(76)", r"By equating the coefficients in (71) and (72) up to a positive proportionality constant h … \left[\lambda_{1}^{(2,1)}\right]^{2} + \left[\frac{\lambda_{3}^{(2,1)}}{\gamma}\alpha\right]^{2} - \frac{\mathrm{hd}_{1}}{\mathrm{d}_{2}}\left\{\left[\lambda_{1}^{(2,3)}\right]^{2} + \left[\frac{\lambda_{3}^{(2,3)}}{\gamma}\alpha\right]^{2}\right\}; -2\frac{\alpha}{d_1}\left[\frac{\lambda_3^{(2,1)}}{\gamma}\right]^2 = \frac{h}{d_2}\left\{-2\alpha\left[\frac{\lambda_3^{(2,3)}}{\gamma}\right]^2\right\}; \frac{\left[\lambda_{2}^{(2,1)}\right]^{2}}{d_{1}} = \frac{h}{d_{2}} \left[\lambda_{2}^{(2,3)}\right]^{2}; \frac{1}{d_1} \left[ \frac{\lambda_3^{(2,1)}}{\gamma} \right]^2 = \frac{h}{d_2} \left[ \frac{\lambda_3^{(2,3)}}{\gamma} \right]^2",
          None, lambda: PropertyTarget(check=_eq73_76), seed_lines=(1991, 2001),
          transcription="The '−' after the first bracket of (73) is OCR for '='."),
    claim("eq77_80", "(77)-(80)", r"Let g = \left(\frac{d_1}{d_2}h\right)^{\frac{1}{2}}; \lambda_3^{(2,1)} = g \cdot \lambda_3^{(2,3)}; \lambda_1^{(2,1)} = g \lambda_1^{(2,3)}; ^{\Lambda}_{21} = g ^{\Lambda}_{23}",
          None, lambda: PropertyTarget(check=_eq77_80), seed_lines=(2003, 2029),
          transcription="'^{Λ}_{21}' is Λ_21 (layout)."),
    claim("eq73.substituted", "(73) with (77)", r"Substituting (78) into (73) gives [\lambda_1^{(2,1)}]^2 + [\frac{g\alpha}{\gamma} \lambda_3^{(2,3)}]^2 = [g\lambda_1^{(2,3)}]^2 + [\frac{g\alpha}{\gamma} \lambda_3^{(2,3)}]^2",
          None, lambda: PropertyTarget(check=_eq73_substituted), seed_lines=(2016, 2018), finding=F.CITES_78),
    claim("eq78", "(78)", r"-\lambda_2^{(2,1)} = g \lambda_2^{(2,3)}", "-lambda2 = g*lambda2'",
          lambda: Target(derived=sp.Eq(sc.lam21[1], sc.g_ * sc.lam23[1]), scene=sc.scale_scene()), seed_lines=(2012, 2014),
          finding=F.LAMBDA2_SIGN, transcription="λ_2^(2,1) is lambda2, λ_2^(2,3) is lambda2'."),
    claim("eq81", "(81)", r"^{A}_{13} = ^{A}_{23} + ^{A}_{12}", f"{mat('A13')} = {mat('A23')}*{mat('A12')}",
          _views(lambda: forms.composed_pure()[0], SCALE), seed_lines=(2031, 2034), inherited_from="th3.eq36",
          readings=(Reading("'+' as printed", f"{mat('A13')} = {mat('A23')} + {mat('A12')}", "the '+' taken literally"),),
          transcription="'From (36), we have': the '+' between the garbled '^{A}_{23}' and '^{A}_{12}' is read as the product "
                        "(36) gives, A_13 = A_23 A_12; the literal sum is judged as a reading."),
    claim("eq82", "(82)", r"A_{13} = A_{23} A_{21}^{-1}", f"{mat('A13')} = {mat('A23')}*{mat('A21')}^(-1)",
          _views(forms.composed_inverse, SCALE), seed_lines=(2036, 2038), inherited_from="th3.eq81",
          notes="(35) and (81) give it; with the normalisation A13 = A23 A21^{-1}/(A23 A21^{-1})_33."),
    claim("eq82.svd", "(82) SVD", r"= (U_{23} A_{23} V_{23}^{T})(U_{21} A_{21} V_{21}^{T})^{-1}, = (U_{23} A_{23} V_{23}^{T})(V_{21} A_{21}^{-1} U_{21}^{T})",
          None, lambda: PropertyTarget(check=_svd_chain), seed_lines=(2040, 2043), finding=F.LAMBDA_AS_A,
          transcription="Judged as printed, with A_23, A_21 inside the SVD brackets (the seed renders Λ as A there; "
                        "the details give the chain with Λ23, Λ21 too)."),
    claim("eq83", "(83)", r"= U_{23} \begin{bmatrix} \pm 1 \\ \pm 1 \end{bmatrix} (g^{-1} I) U_{23}^{T}",
          None, lambda: PropertyTarget(check=_eq83_printed), seed_lines=(2045, 2059), finding=F.U23_LAST,
          transcription="diag(±1, ±1, ±1) printed as a two-row column."),
    claim("eq84_87", "(84)-(87)", r"\Lambda \stackrel{\triangle}{=} g^{-1} I; \Lambda_{13} = \Lambda = g^{-1} \cdot I",
          None, lambda: PropertyTarget(check=_eq84_87), seed_lines=(2061, 2075), inherited_from="th3.eq82",
          transcription="(85)-(86), the U and V of the decomposition, are lost or garbled; the claim checked is Λ13 = g^{-1} I."),
]
