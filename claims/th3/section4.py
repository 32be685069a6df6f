"""Part III, Section IV: three views, (32)-(41), the uniqueness result and the statements of its proof.

Derivations: :mod:`eqaudit.derivations.planar.part3_scenes` (one plane, motions 2 -> 1 and
2 -> 3, every A_ij and k_ij from the model), :mod:`eqaudit.derivations.planar.part3_numeric`.
"""
from __future__ import annotations

import sympy as sp

from eqaudit import Evidence, PropertyTarget, Target
from eqaudit.derivations.planar import part3 as d
from eqaudit.derivations.planar import part3_numeric as nu
from eqaudit.derivations.planar import part3_scenes as sc

from ..th2.common import claimer, mat

claim = claimer("th3", "IV Uniqueness of the motion parameters given four point correspondences in three image frames")
CHECK = sp.Eq(d.a_[0], d.a_[0], evaluate=False)
SCALE = ("A_ij is normalised to (A_ij)_33 = 1 by (4); a product or inverse of such matrices is not, so the identity "
         "holds only up to the varying factor (3,3) of the right side; no single edit supplies it")


def _views(no_repair=""):
    return lambda: Target(derived=CHECK, scene=sc.views_scene(), prove_on_model=False, no_repair=no_repair)


def _pt(v):
    return {"1": "Matrix([x', y', z'])", "2": "Matrix([x, y, z])", "3": "Matrix([x'', y'', z''])"}[v]


def _three_views() -> Evidence:
    t = nu.three_views(20)
    ok = t.common_normals == (1,) and t.truth_is_common == t.instances and t.two_each == t.instances
    return Evidence(ok, False, "one common plane orientation at t2",
                    f"{t.instances} random planes seen in three views (two independent motions t2 -> t1, t2 -> t3, points "
                    f"in front in all views, k > 0): Theorem II gives two solutions for each pair in {t.two_each}/"
                    f"{t.instances}; the two normals at t2 of the pair (2, 1) and of the pair (2, 3) have "
                    f"{'/'.join(map(str, t.common_normals))} direction(s) in common, and the common one is the true "
                    f"normal in {t.truth_is_common}/{t.instances}: the third view selects the solution.")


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
    claim("eq35", "(35)", r"A_{12} = A_{21}^{-1}", f"{mat('A12')} = {mat('A21')}^(-1)", _views(SCALE),
          notes="From (32)-(34): k12 A12 = (k21 A21)^{-1}, so A12 = A21^{-1}/(A21^{-1})_33 and k12 = (A21^{-1})_33/k21."),
    claim("eq35.k", "(35) k", r"k_{12} = k_{21}^{-1}", "k12 = 1/k21", _views(), try_latex_parser=True),
    claim("eq36", "(36)", r"A_{ij} = A_{nj} A_{in}", f"{mat('A13')} = {mat('A23')}*{mat('A12')}", _views(SCALE),
          transcription="Checked for i = 1, j = 3, n = 2 (the case the text proves).",
          notes="k13 A13 = k23 k12 A23 A12 (th3.eq40.product) holds; the split into (36) and (37) does not."),
    claim("eq37", "(37)", r"k_{ij} = k_{nj} k_{in}", "k13 = k23*k12", _views(), try_latex_parser=True),
    claim("eq40", "(40)", r"\begin{bmatrix} x'' \\ y'' \\ z'' \end{bmatrix} = k_{23}k_{12}A_{23}A_{12} \begin{bmatrix} x' \\ y' \\ z' \end{bmatrix}",
          f"{_pt('3')} = k23*k12*{mat('A23')}*{mat('A12')}*{_pt('1')}", _views()),
    claim("eq40.product", "(40)-(41)", r"k_{13}A_{13} = k_{23}k_{12}A_{23}A_{12}",
          f"k13*{mat('A13')} = k23*k12*{mat('A23')}*{mat('A12')}", _views(),
          notes="What (40) and (41) do give: equality of the products."),
    claim("threeviews", "Section IV result", "given four image point correspondences in three image frames, the solution for the motion parameters is unique",
          None, lambda: PropertyTarget(check=_three_views)),
    claim("eq52_56", "(52)-(56)", r"\frac{\vec d_1 + \vec d_2}{\| \vec d_1 + \vec d_2 \|} = \pm V_3^{(2,1)}, \quad \vec d_1 \times \vec d_2 = 2w^2 \delta V_1^{(2,1)} \times V_3^{(2,1)}, \quad \frac{\vec d_1 \times \vec d_2}{\| \vec d_1 \times \vec d_2 \|} = \pm V_2^{(2,1)}",
          None, lambda: PropertyTarget(check=_identities)),
    claim("eq71_80", "(71)-(80)", r"\left\{ [\lambda_1^{(2,1)}]^2 + [\frac{\lambda_3^{(2,1)}}{\gamma}\alpha]^2 \right\} x_n^2 - \frac{2 d}{\gamma^2} [\lambda_3^{(2,1)}]^2 x_n + \dots = d_1",
          None, lambda: PropertyTarget(missing=(
              "a legible (70)-(80): the seed's (71) and (72) differ in the linear term (2d/γ² against 2α), (73)-(76) "
              "mix d_1, d_2 and h inconsistently, and (78) reads -λ2 = g λ2; moreover they describe circles under an "
              "assumption (two common orientations) that th3.threeviews shows never holds"))),
    claim("eq83_87", "(83)-(87)", r"A_{13} = U_{23} \begin{bmatrix} \pm 1 & & \\ & \pm 1 & \\ & & \pm 1 \end{bmatrix} (g^{-1} I) U_{23}^T, \quad \Lambda_{13} = g^{-1} I",
          None, lambda: PropertyTarget(check=_eq83),
          transcription="The last factor U23^T of (83) is read as U21^T (from (82))."),
]
