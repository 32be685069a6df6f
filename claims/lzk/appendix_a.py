"""Appendix A of the turntable paper: the proof of Theorem 2.1, steps (20)-(34).

The two-column layout of the PDF interleaved several displays in the plain text
(e.g. (21) with (26), (24)-(25) with (33)); each claim says what was reconstructed.
Derivations: :mod:`eqaudit.derivations.lzk.section2`.
"""
from __future__ import annotations

import sympy as sp

from eqaudit import Evidence, PropertyTarget, Reading, Target
from eqaudit.derivations.lzk import section2 as d
from eqaudit.derivations.lzk import section3 as d3

from .common import claim
from .findings import F_CITES_10, F_CITES_24, F_EQ21, F_SIDES_31
from .section2 import RT, RTH, T, TC

SECTION = "A Proof of Theorem 2.1"
EP, EE = "Matrix([e1', e2', 1])", "Matrix([e1, e2, 1])"
AZB = "Matrix([a1*Zk + b1, a2*Zk + b2, a3*Zk + b3])"
ROW1 = "cos(theta)*(a1*Zk + b1) + sin(theta)*(a3*Zk + b3)"
ROW3 = "-sin(theta)*(a1*Zk + b1) + cos(theta)*(a3*Zk + b3)"
B_EQUALS_B = {d.b1p: d.b1, d.b2p: d.b2, d.b3p: d.b3}  # proven as lzk.def.b'
INTERLEAVED = "The plain text interleaves this display with others from the second column; reconstructed from the derivation around it."


def _model(derived, **kw):
    return lambda: Target(derived=derived(), scene=d.SCENE, **kw)


def _rotated():
    """R_θ (a Z_k + b): the right-hand side of (20) in the abbreviations."""
    return d.turntable_rotation() * (d.a * d.Zk + d.b)


def _second():
    """a' Z'_k + b': the left-hand side of (20) in the abbreviations."""
    return d.ap * d.Zkp + d.bp


def _premises() -> dict:
    """The equations a step of Appendix A may cite, by label, each as its rows: (20) in the abbreviations
    (21)-(22), its X, Y and Z rows (24)-(26), and (27)."""
    whole = [sp.Eq(_second()[i], _rotated()[i]) for i in range(3)]
    return {"(20)": whole, "(24)": [sp.Eq(_rotated()[0], _second()[0])], "(25)": [sp.Eq(_rotated()[1], _second()[1])],
            "(26)": [sp.Eq(_rotated()[2], _second()[2])], "(27)": [d.height_equation()]}


def _is_row(conclusion: sp.Eq, rows: list) -> bool:
    """Whether ``conclusion`` is one of ``rows`` (either side first)."""
    r = sp.expand(conclusion.lhs - conclusion.rhs)
    return any(sp.expand(r - sg * (row.lhs - row.rhs)) == 0 for row in rows for sg in (1, -1))


def _digits_changed(a: str, b: str) -> int:
    """How many digits of the label ``a`` are changed to give ``b`` (labels of one length)."""
    return sum(x != y for x, y in zip(a, b)) if len(a) == len(b) else len(a) + len(b)


def _cited(conclusion: sp.Eq, name: str, label: str, cited: list) -> Evidence:
    """Whether step ``name`` is a row of the equation the text cites (``label``, its rows ``cited``), which of the
    appendix's equations it is a row of, and the citations one fewest digits away that repair it."""
    works = [lab for lab, rows in _premises().items() if _is_row(conclusion, rows)]
    fewest = min(_digits_changed(label, lab) for lab in works)
    repairs = [f"cite {lab} for {label}" for lab in works if _digits_changed(label, lab) == fewest]
    own = conclusion.free_symbols - {d.theta}
    # a point where the cited equation holds and the step fails: cos θ, sin θ = 3/5, 4/5, the step's symbols
    # k/7, the cited row's other symbols k/11 but one, which it is solved for
    trig = {sp.cos(d.theta): sp.Rational(3, 5), sp.sin(d.theta): sp.Rational(4, 5)}
    point = {v: sp.Rational(k + 2, 7) for k, v in enumerate(sorted(own, key=str))}
    solved = []
    for row in cited:
        res = row.lhs - row.rhs
        unknown, *others = sorted(res.free_symbols - own - {d.theta} - set(point), key=str)
        point.update({v: sp.Rational(k + 2, 11) for k, v in enumerate(others)})
        point[unknown] = sp.solve(res.subs(trig).subs(point), unknown)[0]
        assert sp.simplify(res.subs(trig).subs(point)) == 0
        solved.append(f"${sp.latex(unknown)}$")
    left, right = (side.subs(trig).subs(point) for side in (conclusion.lhs, conclusion.rhs))
    how = (f"{label} holds at the point below (solved for {', '.join(solved)}), {name} does not, so {name} does not "
           f"follow from {label} (on the model it holds, as a row of (20))")
    return Evidence(
        holds=_is_row(conclusion, cited), proved=True, derived=f"{name} is a row of {' and of '.join(works)}",
        details=f"{name} is a row of {' and of '.join(works)} (the appendix's vector equation (20) in the "
                f"abbreviations (21)-(22), and its rows (24)-(26)); it is not a row of the cited {label}: {how}. Repair: {'; or '.join(repairs)} ({fewest} digit{'s' * (fewest != 1)} changed).",
        counterexample={"point": {str(k): str(v) for k, v in point.items()}, "left": str(left), "right": str(right),
                        "note": f"cos θ = 3/5, sin θ = 4/5; {how}"},
        repairs=tuple(repairs))


def _eq28_from() -> Evidence:
    return _cited(sp.Eq(_second()[0], _rotated()[0]), "(28)", "(10)", [sp.Eq(d3.z1, d3.z1_from(0))])


def _eq29_from() -> Evidence:
    return _cited(sp.Eq(_second()[2], _rotated()[2]), "(29)", "(24)", _premises()["(24)"])


def _sq(v):
    return sp.expand(v[0] ** 2 + v[2] ** 2)


def _sides_of_31() -> Evidence:
    """'then the left hand side of equation (31) equals to [(31)] … And the right hand side of (31) equals to [(32)]':
    (31) is an expression, with no sides; the sides expanded are (30)'s."""
    left30, right30 = _second()[0] ** 2 + _second()[2] ** 2, _rotated()[0] ** 2 + _rotated()[2] ** 2
    a1p, a3p, b1, b3, zp = d.ap[0], d.ap[2], d.b1, d.b3, d.Zkp
    printed31 = (a1p**2 + a3p**2) * zp**2 + 2 * (a1p * d.b1p + a3p * d.b3p) * zp + (b1**2 + b3**2)
    left_is_30 = sp.expand(left30.xreplace(B_EQUALS_B) - printed31.xreplace(B_EQUALS_B)) == 0
    a1, a3, zk = d.a[0], d.a[2], d.Zk
    printed32 = (a1**2 + a3**2) * zk**2 + 2 * (a1 * b1 + a3 * b3) * zk + (b1**2 + b3**2)
    right_is_30 = sp.expand(sp.expand(right30 - printed32).subs(sp.sin(d.theta)**2, 1 - sp.cos(d.theta)**2)) == 0
    return Evidence(False, left_is_30 and right_is_30, "the left and right sides of (30)",
                    f"(31) is printed as an expression, not an equation, so it has no sides; the left side the text "
                    f"expands into (31) is (30)'s, (a'_1 Z'_k + b'_1)^2 + (a'_3 Z'_k + b'_3)^2 with b' = b ({left_is_30}), "
                    f"and the right side it expands into (32) is (30)'s ({right_is_30}). Repair: (30) for (31), twice.",
                    {"point": {}, "published": "the sides of (31), an expression",
                     "model": "the sides of (30), expanded in (31) and (32)"}, repairs=("(30) for (31)",))


CLAIMS = [
    claim("eq20", "(20)", SECTION, r"R^T \cdot (Z'_k \cdot E' - T) - T_c = R_\theta \cdot (R^T \cdot (Z_k \cdot E - T) - T_c)(20)",
          f"{RT}*(Zk'*{EP} - {T}) - {TC} = {RTH}*({RT}*(Zk*{EE} - {T}) - {TC})",
          _model(lambda: sp.Eq(d.world_point(d.Zkp, d.Ep) - d.Tc, d.turntable_rotation() * (d.world_point(d.Zk, d.E) - d.Tc))),
          try_latex_parser=False, seed_lines=(272, 272)),
    claim("eq21", "(21)", SECTION,
          r"= \begin{bmatrix} r_1 & r_4 & r_7 \\ r_2 & r_5 & r_8 \\ r_3 & r_6 & r_9 \end{bmatrix} \begin{pmatrix} Z_k' \begin{bmatrix} e_1' \\ e_2' \\ 1 \end{bmatrix} - \begin{bmatrix} T_x \\ T_y \\ T_z \end{bmatrix} \end{pmatrix} - \begin{bmatrix} X_c \\ 0 \\ Z_c \end{bmatrix} \text{…} = \left| \begin{array}{c} a_1' Z_k' + b_1' \\ a_2' Z_k' + b_2' \\ a_1' Z_1' + b_1' \end{array} \right|.",
          f"{RT}*(Zk'*{EP} - {T}) - {TC} = Matrix([a1'*Zk' + b1', a2'*Zk' + b2', a1'*Zk' + b1'])",
          lambda: Target(derived=sp.Eq(d.world_point(d.Zkp, d.Ep) - d.Tc, _second()), scene=d.SCENE_UNDEFINED,
                         no_repair="the third row's a'_1, b'_1 (and Z'_1) stand for a'_3, b'_3 (and Z'_k), edits "
                                   "the reading 'third row' makes"),
          transcription="The third row prints a_1' Z_1' + b_1'. Z'_1 is defined nowhere in the paper (garbled): read "
                        "as Z'_k, the one depth at t2. The legible a'_1, b'_1 are judged as printed. The reading 'third "
                        "row' takes the row for a_3' Z_k' + b_3', the third row of a' Z'_k + b' that (26) uses; the "
                        "reading 'Z'_1 as printed' takes Z'_1 as a symbol of its own. " + INTERLEAVED,
          readings=(Reading("third row", f"{RT}*(Zk'*{EP} - {T}) - {TC} = Matrix([a1'*Zk' + b1', a2'*Zk' + b2', a3'*Zk' + b3'])",
                            "the third entry of a' Z'_k + b', as in (26)"),
                    Reading("Z'_1 as printed",
                            f"{RT}*(Zk'*{EP} - {T}) - {TC} = Matrix([a1'*Zk' + b1', a2'*Zk' + b2', a1'*Z1' + b1'])",
                            "the undefined Z'_1 taken as a symbol of its own (the scene draws it freely)")),
          finding=F_EQ21, try_latex_parser=False, seed_lines=(278, 283)),
    claim("eq22", "(22)", SECTION, r"= R_{\theta} \begin{bmatrix} r_{1} & r_{4} & r_{7} \\ r_{2} & r_{5} & r_{8} \\ r_{3} & r_{6} & r_{9} \end{bmatrix} \begin{pmatrix} Z_{k} \begin{bmatrix} e_{1} \\ e_{2} \\ 1 \end{bmatrix} - \begin{bmatrix} T_{x} \\ T_{y} \\ T_{z} \end{bmatrix} \end{pmatrix} -R_{\theta} \begin{bmatrix} X_{c} \\ 0 \\ Z_{c} \end{bmatrix} = R_{\theta} \begin{vmatrix} a_1 Z_k + b_1 \\ a_2 Z_k + b_2 \\ a_3 Z_k + b_3 \end{vmatrix}.(22)",
          f"{RTH}*({RT}*(Zk*{EE} - {T})) - {RTH}*{TC} = {RTH}*{AZB}",
          _model(lambda: sp.Eq(d.turntable_rotation() * (d.world_point(d.Zk, d.E) - d.Tc), _rotated())),
          notes="The first form of the right-hand side of (20), with X_{u_1}/f, Y_{u_1}/f in capitals, is the same "
                "expression before e_1 = x_{u_1}/f, e_2 = y_{u_1}/f are introduced.",
          try_latex_parser=False, seed_lines=(313, 317)),
    claim("eq23", "(23)", SECTION,
          r"\begin{bmatrix} \cos \theta & 0 & \sin \theta \\ 0 & 1 & 0 \\ -\sin \theta & 0 & \cos \theta \end{bmatrix} \begin{bmatrix} a_1 Z_k + b_1 \\ a_2 Z_k + b_2 \\ a_3 Z_k + b_3 \end{bmatrix} = \begin{bmatrix} \cos\theta \cdot (a_{1}Z_{k} + b_{1}) + \\ \sin\theta \cdot (a_{3}Z_{k} + b_{3}) \\ a_{2}Z_{k} + b_{2} \\ (-\sin\theta) \cdot (a_{1}Z_{k} + b_{1}) + \\ \cos\theta \cdot (a_{3}Z_{k} + b_{3}) \end{bmatrix}.",
          f"{RTH}*{AZB} = Matrix([{ROW1}, a2*Zk + b2, {ROW3}])", _model(lambda: sp.Eq(_rotated(), sp.expand(_rotated()))),
          transcription="Layout: the right-hand vector prints its first and third entries each over two rows (a row "
                        "break after the '+'); read as the three entries of R_θ (a Z_k + b).",
          try_latex_parser=False, seed_lines=(321, 323)),
    claim("eq24", "(24)", SECTION, r"\cos\theta \cdot (a_1 Z_k + b_1) + \sin\theta \cdot (a_3 Z_k + b_3) = a'_1 Z'_k + b'_1,",
          f"{ROW1} = a1'*Zk' + b1'", _model(lambda: sp.Eq(_rotated()[0], _second()[0])),
          transcription="The label (24) is printed detached from its display; " + INTERLEAVED, try_latex_parser=False, seed_lines=(328, 329)),
    claim("eq25", "(25)", SECTION, r"a_2Z_k + b_2 = a'_2Z'_k + b'_2, \text{ and}", "a2*Zk + b2 = a2'*Zk' + b2'",
          _model(lambda: sp.Eq(_rotated()[1], _second()[1])), transcription=INTERLEAVED, try_latex_parser=False, seed_lines=(357, 358)),
    claim("eq26", "(26)", SECTION, r"(-\sin\theta) \cdot (a_1 Z_k + b_1) + \cos\theta \cdot (a_3 Z_k + b_3) = a'_3 Z'_k + b'_3.",
          f"{ROW3} = a3'*Zk' + b3'", _model(lambda: sp.Eq(_rotated()[2], _second()[2])), try_latex_parser=False, seed_lines=(280, 280)),
    claim("eq27", "(27)", SECTION, r"a_2 Z_k = a_2' Z_k'. (27)", "a2*Zk = a2'*Zk'", _model(d.height_equation),
          notes="From (25) with b_2 = b_2'.", try_latex_parser=False, seed_lines=(285, 285)),
    claim("eq28", "(28)", SECTION, r"a_1'Z_k' + b_1' = \cos\theta \cdot (a_1Z_k + b_1) + \sin\theta \cdot (a_3Z_k + b_3).",
          f"a1'*Zk' + b1' = {ROW1}", _model(lambda: sp.Eq(_second()[0], _rotated()[0])),
          try_latex_parser=False, seed_lines=(289, 289)),
    claim("eq28.from", "Appendix A, the step to (28)", SECTION, "From equation (10), it follows that", None,
          lambda: PropertyTarget(check=_eq28_from), seed_lines=(287, 287), finding=F_CITES_10),
    claim("eq29", "(29)", SECTION, r"a_3'Z_k' + b_3' = (-\sin\theta) \cdot (a_1Z_k + b_1) + \cos\theta \cdot (a_3Z_k + b_3).",
          f"a3'*Zk' + b3' = {ROW3}", _model(lambda: sp.Eq(_second()[2], _rotated()[2])),
          try_latex_parser=False, seed_lines=(294, 294)),
    claim("eq29.from", "Appendix A, the step to (29)", SECTION, "From equation (24), it follows that", None,
          lambda: PropertyTarget(check=_eq29_from), seed_lines=(292, 292), finding=F_CITES_24),
    claim("eq30", "(30)", SECTION,
          r"(a_1'Z_k' + b_1')^2 + (a_3'Z_k' + b_3')^2 = [\cos\theta \cdot (a_1Z_k + b_1) + \sin\theta \cdot (a_3Z_k + b_3)]^2 + [(-\sin\theta) \cdot (a_1Z_k + b_1) + \cos\theta \cdot (a_3Z_k + b_3)]^2",
          f"(a1'*Zk' + b1')^2 + (a3'*Zk' + b3')^2 = ({ROW1})^2 + ({ROW3})^2",
          _model(lambda: sp.Eq(_second()[0] ** 2 + _second()[2] ** 2, _rotated()[0] ** 2 + _rotated()[2] ** 2)),
          try_latex_parser=False, seed_lines=(299, 304)),
    claim("eq31.sides", "Appendix A, the sides of (31)", SECTION,
          r"then the left hand side of equation (31) equals to … And the right hand side of (31) equals to", None,
          lambda: PropertyTarget(check=_sides_of_31), seed_lines=(338, 343), finding=F_SIDES_31),
    claim("eq31", "(31)", SECTION,
          r"(a_1^{\prime 2} + a_3^{\prime 2})Z_k^{\prime 2} + 2(a_1^{\prime}b_1^{\prime} + a_3^{\prime}b_3^{\prime})Z_k^{\prime} + (b_1^2 + b_3^2)",
          "(a1'*Zk' + b1')^2 + (a3'*Zk' + b3')^2 = (a1'^2 + a3'^2)*Zk'^2 + 2*(a1'*b1' + a3'*b3')*Zk' + (b1^2 + b3^2)",
          _model(lambda: sp.Eq(_second()[0] ** 2 + _second()[2] ** 2, _sq(_second())), definitions=B_EQUALS_B),
          composed="(31) prints only the expansion of the left-hand side of (30) (with b'_1 = b_1, b'_3 = b_3, as the "
                   "text before it says, which calls it the left side 'of equation (31)': lzk.eq31.sides); the claim "
                   "states the two equal.",
          try_latex_parser=False, seed_lines=(338, 340)),
    claim("eq32", "(32)", SECTION,
          r"= (a_1 Z_k + b_1)^2 (\cos^2 \theta + \sin^2 \theta) + (a_3 Z_k + b_3)^2 (\sin^2 \theta + \cos^2 \theta) + 2\cos \theta \cdot (a_1 Z_k + b_1) \cdot \sin \theta \cdot (a_3 Z_k + b_3) - 2\cos \theta \cdot (a_1 Z_k + b_1) \cdot \sin \theta \cdot (a_3 Z_k + b_3) = (a_1^2 + a_3^2) Z_k^2 + 2(a_1 b_1 + a_3 b_3) Z_k + (b_1^2 + b_3^2)",
          f"({ROW1})^2 + ({ROW3})^2 = (a1^2 + a3^2)*Zk^2 + 2*(a1*b1 + a3*b3)*Zk + (b1^2 + b3^2)",
          _model(lambda: sp.Eq(_rotated()[0] ** 2 + _rotated()[2] ** 2, _sq(d.a * d.Zk + d.b))),
          notes="The middle expression of (32) is checked implicitly: it is an algebraic rearrangement of both ends.",
          try_latex_parser=False, seed_lines=(345, 345)),
    claim("eq33", "(33)", SECTION,
          r"(a_1'^2 + a_3'^2)Z_k'^2 + 2(a_1'b_1' + a_3'b_3')Z_k' = (a_1^2 + a_3^2)Z_k^2 + 2(a_1b_1 + a_3b_3)Z_k.",
          "(a1'^2 + a3'^2)*Zk'^2 + 2*(a1'*b1' + a3'*b3')*Zk' = (a1^2 + a3^2)*Zk^2 + 2*(a1*b1 + a3*b3)*Zk",
          _model(d.distance_equation, definitions=B_EQUALS_B), transcription="The label (25) and the display (33) share a line in the plain text.",
          try_latex_parser=False, seed_lines=(351, 353)),
    claim("eq34", "(34)", SECTION, r"Z'_{k} = \frac{a_{2}}{a'_{2}} Z_{k} = k' Z_{k}, \text{ where } k' = \frac{a_{2}}{a'_{2}}.",
          "Zk' = a2/a2'*Zk", _model(lambda: sp.Eq(d.Zkp, sp.solve(d.height_equation(), d.Zkp)[0])),
          transcription="The chain's first equation; the rest names k' = a_2/a'_2 (lzk.def.k').",
          notes="Uses the hypothesis a'_2 != 0, part of 'the second condition in the theorem' (Z'_k != 0 and a'_2 != 0).",
          try_latex_parser=False, seed_lines=(362, 364)),
    claim("quadratic", "Appendix A, quadratic in Z_k", SECTION,
          r"[(a_1^2 + a_3^2) - k'^2(a_1'^2 + a_3'^2)]Z_k^2 + 2[(a_1b_1 + a_3b_3) - k'(a'_1b_1 + a'_3b_3)]Z_k = 0.",
          "((a1^2 + a3^2) - k'^2*(a1'^2 + a3'^2))*Zk^2 + 2*((a1*b1 + a3*b3) - k'*(a1'*b1 + a3'*b3))*Zk = 0",
          _model(lambda: sp.Eq(d.depth_quadratic(), 0)), try_latex_parser=False, seed_lines=(369, 371)),
    claim("hyp3.used", "Appendix A, third condition", SECTION,
          r"\text{In accordance with the third condition in the theorem: } a_1^2 + a_3^2 - k'^2(a_1'^2 + a_3'^2) \neq 0.",
          "a1^2 + a3^2 - k'^2*(a1'^2 + a3'^2)",
          lambda: Target(derived=d.depth_divisors()["leading"], scene=d.SCENE, defined_up_to="scale"),
          notes="The condition as the proof uses it (the theorem's list calls it the third condition; its printed form there is garbled, "
                "see lzk.theorem2.1.hyp4).", try_latex_parser=False, seed_lines=(378, 380)),
    claim("zk.form1", "Appendix A, Z_k (first form)", SECTION,
          r"Z_k = \frac{-2[(a_1b_1 + a_3b_3) - k'(a'_1b_1 + a'_3b_3)]}{(a_1^2 + a_3^2) - k'^2(a'_1^2 + a'_3^2)}.",
          "Zk = -2*((a1*b1 + a3*b3) - k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^2) - k'^2*(a1'^2 + a3'^2))",
          _model(lambda: sp.Eq(d.Zk, d.depth()[0])), try_latex_parser=False, seed_lines=(384, 384)),
    claim("zk.form2", "Appendix A, Z_k (second form)", SECTION,
          r"Z_k = \frac{2[-(a_1b_1 + a_3b_3) + k'(a_1'b_1 + a_3'b_3)]}{(a_1^2 + a_3^2) - k'^2(a_1'^2 + a_3'^2)}.",
          "Zk = 2*(-(a1*b1 + a3*b3) + k'*(a1'*b1 + a3'*b3))/((a1^2 + a3^2) - k'^2*(a1'^2 + a3'^2))",
          _model(lambda: sp.Eq(d.Zk, d.depth()[0])), try_latex_parser=False, seed_lines=(388, 388),
          notes="The form the theorem states (lzk.theorem2.1)."),
]
