"""Part II, Sections II-III up to the key equation: (1), (2), (5), (6), (9), (10), (13)-(16).

Derivations: :mod:`eqaudit.derivations.th2.theorems` (the model and A),
:mod:`eqaudit.derivations.th2.frames` (motions drawn in their SVD frame).
"""
from __future__ import annotations

import sympy as sp

from eqaudit import Evidence, PropertyTarget, Target
from eqaudit.models.planar import pa, pb, pc
from eqaudit.derivations.th2 import theorems as d
from eqaudit.derivations.th2 import facts as fa
from eqaudit.derivations.th2 import frames as fr

from .common import ABC_ROW, A_MAT, A_MAT_T, DELTA, claimer, mat, mat_t
from .findings import A6_SIGN

claim = claimer("th2", "II The eight pure parameters and the motion of planar patches")
SEC3 = "III Computing actual motion parameters from pure parameters"

RODRIGUES = ("Matrix([[n1^2 + (1 - n1^2)*cos(theta), n1*n2*(1 - cos(theta)) - n3*sin(theta), n1*n3*(1 - cos(theta)) + n2*sin(theta)],"
             " [n1*n2*(1 - cos(theta)) + n3*sin(theta), n2^2 + (1 - n2^2)*cos(theta), n2*n3*(1 - cos(theta)) - n1*sin(theta)],"
             " [n1*n3*(1 - cos(theta)) - n2*sin(theta), n2*n3*(1 - cos(theta)) + n1*sin(theta), n3^2 + (1 - n3^2)*cos(theta)]])")
KDEN = "(n3^2 + (1 - n3^2)*cos(theta) + c*Deltaz)"
A6 = [  # the printed numerators of (6), F = 1
    ("a_1", r"a_{1} = \frac{n_{1}^{2} + (1 - n_{1}^{2})\cos\theta + a \cdot \Delta x}{n_{3}^{2} + (1 - n_{3}^{2})\cos\theta + c \cdot \Delta z}",
     "n1^2 + (1 - n1^2)*cos(theta) + a*Deltax"),
    ("a_2", r"a_{2} = \frac{n_{1}n_{2}(1 - \cos\theta) - n_{3}\sin\theta + b \cdot \Delta x}{n_{3}^{2} + (1 - n_{3}^{2})\cos\theta + c \cdot \Delta z}",
     "n1*n2*(1 - cos(theta)) - n3*sin(theta) + b*Deltax"),
    ("a_3", r"a_{3} = \frac{[n_{1}n_{3}(1 - \cos\theta) + n_{2}\sin\theta + c \cdot \Delta x]F}{n_{3}^{2} + (1 - n_{3}^{2})\cos\theta + c \cdot \Delta z}",
     "n1*n3*(1 - cos(theta)) + n2*sin(theta) + c*Deltax"),
    ("a_4", r"a_{4} = \frac{n_{1}n_{2}(1 - \cos\theta) + n_{3}\sin\theta + a \cdot \Delta y}{n_{3}^{2} + (1 - n_{3}^{2})\cos\theta + c \cdot \Delta z}",
     "n1*n2*(1 - cos(theta)) + n3*sin(theta) + a*Deltay"),
    ("a_5", r"a_{5} = \frac{n_{2}^{2} + (1 - n_{2}^{2})\cos\theta + b \cdot \Delta y}{n_{3}^{2} + (1 - n_{3}^{2})\cos\theta + c \cdot \Delta z}",
     "n2^2 + (1 - n2^2)*cos(theta) + b*Deltay"),
    ("a_6", r"a_{6} = \frac{[n_{2}n_{3}(1 - \cos\theta) + n_{1}\sin\theta + c \cdot \Delta y]F}{n_{3}^{2} + (1 - n_{3}^{2})\cos\theta + c \cdot \Delta z}",
     "n2*n3*(1 - cos(theta)) + n1*sin(theta) + c*Deltay"),
    ("a_7", r"a_{7} = \frac{n_{1}n_{3}(1 - \cos\theta) - n_{2}\sin\theta + a \cdot \Delta z}{n_{3}^{2} + (1 - n_{3}^{2})\cos\theta + c \cdot \Delta z}",
     "n1*n3*(1 - cos(theta)) - n2*sin(theta) + a*Deltaz"),
    ("a_8", r"a_{8} = \frac{n_{2}n_{3}(1 - \cos\theta) + n_{1}\sin\theta + b \cdot \Delta z}{n_{3}^{2} + (1 - n_{3}^{2})\cos\theta + c \cdot \Delta z}",
     "n2*n3*(1 - cos(theta)) + n1*sin(theta) + b*Deltaz"),
]


def _motion(derived):
    return lambda: Target(derived=derived(), scene=d.MOTION)


def _pure(i):
    return _motion(lambda: sp.Eq(d.a_[i], d.pure_parameters()[d.a_[i]]))


def _frame(derived, case="II"):
    return lambda: Target(derived=derived(), scene=fr.scene(case))


def _image_map():
    return fa.eq(sp.Matrix([d.Xp, d.Yp]), sp.Matrix(d.image_map()))


def _kA():
    return fa.eq(d.k * d.A_matrix(), d.homography())


def _norms():
    """(16) from the model: |x'|^2 = |V^T x'|^2 and x' = k A x with A^T A = V Λ^2 V^T."""
    lhs = (d.xnp.T * d.xnp)[0]
    return sp.Eq(lhs, d.k**2 * sum(d.lam[i]**2 * d.xn[i]**2 for i in range(3)))


def _norms_matrix():
    """(16) as a 1 x 1 matrix, with the SVD identity A^T A = V Λ^2 V^T it rests on."""
    e = _norms()
    return [fa.eq(sp.Matrix([[e.lhs]]), sp.Matrix([[e.rhs]])), fa.eq(fa.A_SYM.T * fa.A_SYM, d.V * fa.LAM**2 * d.V.T)]


XN = "Matrix([xn, yn, zn])"
XNP = "Matrix([xn', yn', zn'])"
LAM = "Matrix([[lambda1, 0, 0], [0, lambda2, 0], [0, 0, lambda3]])"


def _eq2_first_order() -> Evidence:
    """(2) against the model's a_i ((6) derived, F = 1): equal at θ = 0 and in the first θ-derivative."""
    printed = [(1 + pa * d.dx), (-d.n3 * d.theta + pb * d.dx), (d.n2 * d.theta + pc * d.dx), (d.n3 * d.theta + pa * d.dy),
               (1 + pb * d.dy), (-d.n1 * d.theta + pc * d.dy), (-d.n2 * d.theta + pa * d.dz), (d.n1 * d.theta + pb * d.dz)]
    true = d.pure_parameters()
    orders = []
    for i, num in enumerate(printed):
        diff = num / (1 + pc * d.dz) - true[d.a_[i]]
        orders.append(all(sp.simplify(sp.diff(diff, d.theta, j).subs(d.theta, 0)) == 0 for j in (0, 1)))
    ok = all(orders)
    return Evidence(ok, ok, r"a_i^{(2)} - a_i^{(6)} = O(\theta^2),\ i = 1, \dots, 8",
                    f"Each printed a_i of (2) (F = 1) minus the model's a_i (Rodrigues' R, (6)) vanishes at θ = 0 with its "
                    f"first θ-derivative, symbolically: {sum(orders)}/8 entries. (2) is (6) to first order in θ, as the "
                    f"text says ('applicable when the rotation angle is small'); the repeated a_8 line of the seed is one entry.")


CLAIMS = [
    claim("eq1", "(1)", r"X' = \frac{a_1 X + a_2 Y + a_3}{a_7 X + a_8 Y + 1}, Y' = \frac{a_4 X + a_5 Y + a_6}{a_7 X + a_8 Y + 1}",
          "Matrix([X', Y']) = Matrix([(a1*X + a2*Y + a3)/(a7*X + a8*Y + 1), (a4*X + a5*Y + a6)/(a7*X + a8*Y + 1)])",
          _motion(_image_map), notes="The a_i are the entries of A = (R + Δ n^T)/k read off the model; F = 1.",
          seed_lines=(470, 475)),
    claim("eq2", "(2)", r"a_{1} = \frac{1 + a \cdot \Delta x}{1 + c \cdot \Delta z}, a_{2} = \frac{-n_{3}\theta + b \cdot \Delta x}{1 + c \cdot \Delta z}, … a_{8} = \frac{n_{1}\theta + b \cdot \Delta z}{(1 + c \cdot \Delta z)F}, … Eqs. (2) are applicable when the rotation angle is small.",
          None, lambda: PropertyTarget(check=_eq2_first_order), seed_lines=(477, 508),
          transcription="The eight printed a_i (a_8 printed twice) with F = 1; checked as (6) to first order in θ."),
    claim("eq5", "(5)", r"R = \begin{bmatrix} n_1^2 + (1 - n_1^2)\cos\theta & n_1 n_2 (1 - \cos\theta) - n_3 \sin\theta & n_1 n_3 (1 - \cos\theta) + n_2 \sin\theta \\ n_1 n_2 (1 - \cos\theta) + n_3 \sin\theta & n_2^2 + (1 - n_2^2)\cos\theta & n_2 n_3 (1 - \cos\theta) - n_1 \sin\theta \\ n_1 n_3 (1 - \cos\theta) - n_2 \sin\theta & n_2 n_3 (1 - \cos\theta) + n_1 \sin\theta & n_3^2 + (1 - n_3^2)\cos\theta \end{bmatrix}",
          f"{mat('R')} = {RODRIGUES}", _motion(lambda: fa.eq(d.Rs, d.rotation())), seed_lines=(513, 516)),
] + [
    claim(f"eq6.{name.replace('_', '')}", f"(6) {name}", latex, f"a{i + 1} = ({num})/{KDEN}", _pure(i),
          notes="F = 1 as the paper sets it; the printed F in a3 and a6 is then 1.", seed_lines=(518 + 2 * i, 536),
          finding=A6_SIGN if name == "a_6" else None)
    for i, (name, latex, num) in enumerate(A6)
] + [
    claim("eq9", "(9)", r"kA = R + \begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} \begin{bmatrix} a & b & c \end{bmatrix}",
          f"k*{A_MAT} = {mat('R')} + {DELTA}*{ABC_ROW}", _motion(_kA), section=SEC3, seed_lines=(553, 559)),
    claim("eq9.k", "(9) k", r"k = n_3^2 + (1-n_3^2)\cos\theta + c \cdot \Delta z",
          "k = n3^2 + (1 - n3^2)*cos(theta) + c*Deltaz", _motion(lambda: sp.Eq(d.k, d.k_value())), section=SEC3,
          seed_lines=(553, 553)),
    claim("eq10", "(10)", r"\begin{bmatrix} x' \\ y' \\ z' \end{bmatrix} = R \begin{bmatrix} x \\ y \\ z \end{bmatrix} + \begin{bmatrix} \Delta x \\ \Delta y \\ \Delta z \end{bmatrix} \begin{bmatrix} a & b & c \end{bmatrix} \begin{bmatrix} x \\ y \\ z \end{bmatrix}, = k A \begin{bmatrix} x \\ y \\ z \end{bmatrix}",
          f"Matrix([x', y', z']) = k*{A_MAT}*Matrix([x, y, z])",
          _motion(lambda: fa.eq(sp.Matrix([d.xp, d.yp, d.zp]), d.homography() * sp.Matrix([d.x, d.y, d.z]))), section=SEC3,
          seed_lines=(563, 570), composed="The chain's first line read as its last member, x' = k A x."),
    claim("eq13", "(13)", r"V \begin{bmatrix} x_n' \\ y_n' \\ z_n' \end{bmatrix} = k A V \begin{bmatrix} x_n \\ y_n \\ z_n \end{bmatrix}",
          f"{mat('V')}*{XNP} = k*{A_MAT}*{mat('V')}*{XN}",
          _frame(lambda: fa.eq(d.V * d.xnp, d.k * d.A_matrix(d.Rs, d.T) * d.V * d.xn)), section=SEC3,
          seed_lines=(582, 590),
          notes="Checked on motions drawn in their SVD frame (Theorem II's scene), with (11), (12): x = V x_n, x' = V x'_n."),
    claim("eq14", "(14)", r"\begin{bmatrix} x_{n}^{\prime} & y_{n}^{\prime} & z_{n}^{\prime} \end{bmatrix} \quad V^{T} \quad V \quad \begin{bmatrix} x_{n}^{\prime} \\ y_{n}^{\prime} \\ z_{n}^{\prime} \end{bmatrix} = k^{2} \begin{bmatrix} x_{n} & y_{n} & z_{n} \end{bmatrix} \quad V^{T} \quad A^{T} \quad A \quad V \quad \begin{bmatrix} x_{n} \\ y_{n} \\ z_{n} \end{bmatrix}",
          f"Matrix([[xn', yn', zn']])*{mat_t('V')}*{mat('V')}*{XNP} = k^2*Matrix([[xn, yn, zn]])*{mat_t('V')}*{A_MAT_T}*{A_MAT}*{mat('V')}*{XN}",
          _frame(_norms_matrix), section=SEC3, seed_lines=(592, 594)),
    claim("eq15", "(15)", r"x_n^{\prime 2} + y_n^{\prime 2} + z_n^{\prime 2} = k^2 \left[ x_n \quad y_n \quad z_n \right] \quad v^T V \Lambda U^T U \Lambda V^T V \quad \begin{bmatrix} x_n \\ y_n \\ z_n \end{bmatrix}",
          f"Matrix([[xn'^2 + yn'^2 + zn'^2]]) = k^2*Matrix([[xn, yn, zn]])*{mat_t('V')}*{mat('V')}*{LAM}*{mat_t('U')}*{mat('U')}*{LAM}*{mat_t('V')}*{mat('V')}*{XN}",
          _frame(_norms_matrix), section=SEC3, seed_lines=(596, 599),
          transcription="The lowercase 'v^T' is read as V^T (the only matrix of that name); Λ = diag(λ1, λ2, λ3)."),
    claim("eq16", "(16)", r"x_n^{i^2} + y_n^{i^2} + z_n^{i^2} = k^2 (\lambda_1^2 x_n^2 + \lambda_2^2 y_n^2 + \lambda_3^2 z_n^2)",
          "xn'^2 + yn'^2 + zn'^2 = k^2*(lambda1^2*xn^2 + lambda2^2*yn^2 + lambda3^2*zn^2)", _frame(_norms), section=SEC3,
          transcription="The seed prints the primes as 'i' (x_n^{i^2}); read as x'_n^2, as (17) confirms.",
          try_latex_parser=True, seed_lines=(601, 604)),
]
