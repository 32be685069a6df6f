"""Part I, Section II "The basic motion equations": eqs. (1)-(7).

Derivations: :mod:`eqaudit.derivations.th1.checks`, the projection of :mod:`eqaudit.models.planar`.
"""
from __future__ import annotations

import sympy as sp

from eqaudit import Claim, PropertyTarget, Reading, Target
from eqaudit.derivations.th1 import checks as chk, elimination as p, scenes as sc
from eqaudit.models.planar import X, Y
from .findings import F_EQ1

SOURCE = "001_0e42c9827a20e409.txt"
SECTION = "II. The basic motion equations"

R_PRINTED = sp.Matrix([[0, -p.phi[2], p.phi[1]], [p.phi[2], 0, -p.phi[0]], [-p.phi[1], p.phi[0], 0]])
"""R of (4) as printed (φ in the seed is \\phi in (4), \\varphi in (5): the same symbols)."""


def _eq1():
    lhs = sp.ImmutableMatrix([X, sc.Xp, Y, sc.Yp])
    scene = sc.projection()
    return Target(derived=sp.Eq(lhs, sp.ImmutableMatrix([scene.values[s] for s in lhs]), evaluate=False), scene=scene,
                  no_repair="the case loss touches all four numerators; the reading 'object coordinates' is judged instead")


CLAIMS = [
    Claim(id="th1.eq1", source=SOURCE, label="(1)", section=SECTION,
          latex=r"X = F \frac{X}{z} \qquad X' = F \frac{X'}{z'}; Y = F \frac{Y}{z} \qquad Y' = F \frac{Y'}{z'}",
          formula="Matrix([X, X', Y, Y']) = Matrix([F*X/z, F*X'/z', F*Y/z, F*Y'/z'])", target=_eq1,
          seed_lines=(95, 108), finding=F_EQ1, try_latex_parser=False,
          transcription="Judged as printed: the seed writes the object coordinates x, y (x', y') of lines 95-97 as "
                        "the image coordinates X, Y (X', Y') in (1) (OCR case loss).",
          readings=(Reading("object coordinates", "Matrix([X, X', Y, Y']) = Matrix([F*x/z, F*x'/z', F*y/z, F*y'/z'])",
                            "the numerators read as the object coordinates (x, y, z) defined just above (1)"),),
          hypotheses=("camera at the origin looking along +z, image plane at distance F",)),
    Claim(id="th1.eq4", source=SOURCE, label="(4)-(6)", section=SECTION,
          latex=r"R = \begin{bmatrix} 0 & -\phi_3 & \phi_2 \\ \phi_3 & 0 & -\phi_1 \\ -\phi_2 & \phi_1 & 0 \end{bmatrix}; "
                r"\varphi_1 = n_1 \theta, \quad \varphi_2 = n_2 \theta, \quad \varphi_3 = n_3 \theta; "
                r"n_1^2 + n_2^2 + n_3^2 = 1; "
                r"The rotation is around an axis through the origin and with directional cosines … The amount of "
                r"rotation is  $\theta$ . Therefore, the  "
                r"$\phi_1$ ,  $\phi_2$ ,  $\phi_3$  defined in (5) are the x, y and z components of the rotation "
                r"vector with length  $\theta$  and directional cosines  $(n_1, n_2, n_3)$",
          formula=None, target=lambda: PropertyTarget(check=lambda: chk.rotation_check(R_PRINTED)),
          seed_lines=(120, 128), try_latex_parser=False,
          composed="(4), (5), (6) and the sentences after them, checked together",
          notes="Checked against Rodrigues' formula for the rotation by θ about n: I + R is its first-order part "
                "('(R+I) … is the rotation matrix' itself is th1.eq12.first_order)."),
    Claim(id="th1.eq7", source=SOURCE, label="(2), (3), (7)", section=SECTION,
          latex=r"= \mathbf{S} \begin{bmatrix} \mathbf{x} \\ \mathbf{y} \\ \mathbf{z} \end{bmatrix} + \mathbf{R} "
                r"\begin{bmatrix} \mathbf{x} \\ \mathbf{y} \\ \mathbf{z} \end{bmatrix} + \begin{bmatrix} \Delta "
                r"\mathbf{x} \\ \Delta \mathbf{y} \\ \Delta \mathbf{z} \end{bmatrix}; "
                r"S = \begin{bmatrix} s_{11} & s_{12} & s_{13} \\ s_{12} & s_{22} & s_{23} \\ s_{13} & s_{23} & "
                r"s_{33} \end{bmatrix}; "
                "Clearly, Eq. (2) represents an afine transformation … Conversely, any afine transformation can be "
                "decomposed as in Eq. (2).",
          formula=None, target=lambda: PropertyTarget(check=chk.decomposition_check), try_latex_parser=False,
          seed_lines=(110, 135), composed="(2) with (3), and the sentences around (7)",
          notes="(2) with S symmetric (3) and R of the form (4) is every affine map (7), and conversely."),
]
