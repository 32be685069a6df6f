"""Part I, Section IV "Determining the 8 pure parameters": eqs. (19)-(25).

Derivations: :mod:`eqaudit.derivations.th1.lie`.
"""
from __future__ import annotations

import random
from functools import lru_cache

import sympy as sp

from eqaudit import Claim, PropertyTarget, Scene, Target, rational, symbols
from eqaudit.derivations.th1 import elimination as p, lie
from eqaudit.models.planar import X, Y
from eqaudit.formula import Namespace, parse
from .findings import F_EQ24, F_EQ25, F_GROUP

SOURCE = "001_0e42c9827a20e409.txt"
SECTION = "IV. Determining the 8 pure parameters"


def _claim(key, label, latex, formula, target, **kw):
    return Claim(id=f"th1.{key}", source=SOURCE, label=label, section=SECTION, latex=latex, formula=formula,
                 target=target, try_latex_parser=kw.pop("try_latex_parser", False), **kw)


@lru_cache(maxsize=None)
def _operator_scene() -> Scene:
    values = {X: X, Y: Y}
    for (xi, eta), sx, sy in zip(lie.operators(), lie.XI, lie.ETA):
        values[sx], values[sy] = xi, eta
    return Scene("th1.operators", (X, Y), values,
                 lambda rng: {X: rational(rng, -2, 2), Y: rational(rng, -2, 2)}, hypotheses=("any image point",))


@lru_cache(maxsize=None)
def _composition_scene() -> Scene:
    """λ1..λ8 and the a_i of the composition in (22)'s stated order."""
    values = {l: l for l in lie.LAM}
    values.update(dict(zip(p.A, lie.as_pure_parameters(lie.composition(lie.ORDER_22)))))

    def draw(rng: random.Random):
        return {l: rational(rng, -0.6, 0.6) for l in lie.LAM}
    return Scene("th1.composition", tuple(lie.LAM), values, draw, hypotheses=("|λ_k| <= 0.6",))


def _eq20():
    ops = lie.operators()
    lhs = [s for pair in zip(lie.XI, lie.ETA) for s in pair]
    rhs = [e for pair in ops for e in pair]
    return Target(derived=sp.Eq(sp.ImmutableMatrix(lhs), sp.ImmutableMatrix(rhs), evaluate=False),
                  scene=_operator_scene())


LAM_DEF = ("lam = 1/(1 - lambda7*(lambda3*exp(lambda1) + lambda6*lambda2) - lambda6*exp(lambda5)*lambda8 "
           "- lambda4*exp(lambda5)*lambda8*(lambda3*exp(lambda1) + lambda6*lambda2))")
L24 = {
    1: r"a_{1} = e^{\lambda_{1}} \lambda", 2: r"a_{2} = \lambda_{2} \lambda",
    3: r"a_{3} = (\lambda_{3}e^{\lambda_{1}} + \lambda_{6}\lambda_{2})\lambda",
    4: r"a_{4} = e^{\lambda_{1}} \lambda_{4}e^{\lambda_{5}} \lambda",
    5: r"a_{5} = e^{\lambda_{5}} (1 + \lambda_{2}\lambda_{4})\lambda",
    6: r"a_{6} = [\lambda_{6}e^{\lambda_{5}} + \lambda_{4}e^{\lambda_{5}} (\lambda_{3}e^{\lambda_{1}} + \lambda_{6}\lambda_{2})]\lambda",
    7: r"a_{7} = -(\lambda_{7}e^{\lambda_{1}} + \lambda_{8}e^{\lambda_{1}} \lambda_{4}e^{\lambda_{5}})\lambda",
    8: r"a_{8} = -[\lambda_{7}\lambda_{2} + e^{\lambda_{5}} \lambda_{8} (1 + \lambda_{2}\lambda_{4})]\lambda",
}
LAM_LATEX = (r"\lambda = [1 - \lambda_{7}(\lambda_{3}e^{\lambda_{1}} + \lambda_{6}\lambda_{2}) - \lambda_{6}e^{\lambda_{5}} "
             r"\lambda_{8} - \lambda_{4}e^{\lambda_{5}} \lambda_{8} (\lambda_{3}e^{\lambda_{1}} + \lambda_{6}\lambda_{2})]^{-1}")
F24 = {
    1: "exp(lambda1)*lam", 2: "lambda2*lam", 3: "(lambda3*exp(lambda1) + lambda6*lambda2)*lam",
    4: "exp(lambda1)*lambda4*exp(lambda5)*lam", 5: "exp(lambda5)*(1 + lambda2*lambda4)*lam",
    6: "(lambda6*exp(lambda5) + lambda4*exp(lambda5)*(lambda3*exp(lambda1) + lambda6*lambda2))*lam",
    7: "-(lambda7*exp(lambda1) + lambda8*exp(lambda1)*lambda4*exp(lambda5))*lam",
    8: "-(lambda7*lambda2 + exp(lambda5)*lambda8*(1 + lambda2*lambda4))*lam",
}
T24 = "λ (without index) is written lam in the transcription (lambda is reserved in the plain syntax)."


def printed_24() -> list[sp.Expr]:
    """The printed (24) as expressions in λ1..λ8 (from the transcriptions below)."""
    ns = Namespace(tuple(lie.LAM) + tuple(p.A))
    lam_eq = parse(LAM_DEF.replace("lam =", "a1 ="), ns)[0]
    return [parse(f"a{k} = {F24[k]}; {LAM_DEF}", ns)[0].rhs.xreplace({sp.Symbol("lam", real=True): lam_eq.rhs})
            for k in range(1, 9)]


def _eq24():
    H = lie.composition(lie.ORDER_22)
    return Target(derived=sp.Eq(sp.ImmutableMatrix(p.A), sp.ImmutableMatrix(lie.as_pure_parameters(H)), evaluate=False),
                  scene=_composition_scene(),
                  no_repair="(24) differs from the stated composition in its structure (order and the signs of λ7, λ8), "
                            "not in one symbol; th1.eq24.order searches all orders and sign conventions instead")


BETA = symbols(r"\beta_1 \beta_2 \beta_3 \beta_4 \beta_5 \beta_6 \beta_7 \beta_8")


@lru_cache(maxsize=None)
def _beta_scene() -> Scene:
    """β_i free (any increments), a_i = β_i + e_i with e the identity element solved from (10)."""
    e = lie.identity_element()
    values = {b: b for b in BETA}
    values.update({a: b + ei for a, b, ei in zip(p.A, BETA, e)})
    return Scene("th1.beta", tuple(BETA), values, lambda rng: {b: rational(rng, -0.5, 0.5) for b in BETA},
                 hypotheses=("β_i = a_i − e_i, e the parameters of the identity map (X, Y) -> (X, Y)",))


def _beta():
    e = lie.identity_element()
    return Target(derived=sp.Eq(sp.ImmutableMatrix(p.A), sp.ImmutableMatrix([b + ei for b, ei in zip(BETA, e)]),
                                evaluate=False), scene=_beta_scene())


CLAIMS = [
    _claim("sec4.group", "IV, the group G",
           r"Let us consider the collection G of transformation corresponding to all  $(a_1,a_2,\ldots,a_8)\in\mathbb{R}^8$ . "
           r"We shall show that it is a continuous (Lie) group of dimension eight … G satisfies the four group axioms",
           None, lambda: PropertyTarget(check=lie.group_check), seed_lines=(294, 296), finding=F_GROUP),
    _claim("sec4.essential", "IV, essential parameters",
           r"the  $a_i$ 's in (10) are essential parameters in the sense that the  $a_i$ 's are functionally independent",
           None, lambda: PropertyTarget(check=lie.essential_check), seed_lines=(296, 296)),
    _claim("sec4.identity", "identity e", r"The identity element of the group is obviously e = (1,0,0,0,1,0,0,0)", None,
           lambda: PropertyTarget(check=lie.identity_check), seed_lines=(298, 298)),
    _claim("eq20", "(20)", r"X_{1} = X \frac{\partial}{\partial X}; X_{2} = Y \frac{\partial}{\partial X}; "
                           r"X_{3} = \frac{\partial}{\partial X}; X_{4} = X \frac{\partial}{\partial Y}; "
                           r"X_{5} = Y \frac{\partial}{\partial Y}; X_{6} = \frac{\partial}{\partial Y}; "
                           r"X_{7} = -X^{2} \frac{\partial}{\partial X} - XY \frac{\partial}{\partial Y}; "
                           r"X_{8} = -XY \frac{\partial}{\partial X} - Y^{2} \frac{\partial}{\partial Y}",
           "Matrix([xi1, eta1, xi2, eta2, xi3, eta3, xi4, eta4, xi5, eta5, xi6, eta6, xi7, eta7, xi8, eta8]) = "
           "Matrix([X, 0, Y, 0, 1, 0, 0, X, 0, Y, 0, 1, -X^2, -X*Y, -X*Y, -Y^2])", _eq20, seed_lines=(298, 320),
           transcription="X_j = ξ_j ∂/∂X + η_j ∂/∂Y; the transcription lists (ξ_j, η_j) for j = 1..8.",
           notes="(19) defines X_j from (10) at the identity; the model side is that derivative."),
    _claim("sec4.independent", "IV, before (21)",
           r"It can be easily verified that none of the  $X_j$  can be expressed as a linear combination of the others",
           None, lambda: PropertyTarget(check=lie.independence_check), seed_lines=(322, 322)),
    _claim("eq21", "(21)", r"[X_{i},X_{j}] \stackrel{\triangle}{=} X_{i}X_{j} - X_{j}X_{i} = \sum_{k} c_{ij}^{k} X_{k}",
           None, lambda: PropertyTarget(check=lie.closure_check), seed_lines=(322, 327)),
    _claim("eq22", "(22), (23)", r"X' = \exp(\lambda_8 X_8) \exp(\lambda_7 X_7) \dots \exp(\lambda_1 X_1) X; "
                                 r"Y' = \exp(\lambda_8 X_8) \exp(\lambda_7 X_7) \dots \exp(\lambda_1 X_1) Y; "
                                 r"It is proved in [6] that (22) is equivalent to the following:; "
                                 r"X' = \frac{a_1 X + a_2 Y + a_3}{a_7 X + a_8 Y + 1} \qquad "
                                 r"Y' = \frac{a_4 X + a_5 Y + a_6}{a_7 X + a_8 Y + 1}",
           None, lambda: PropertyTarget(check=lie.equivalence_check), seed_lines=(329, 339),
           composed="(22), the sentence after it and (23)"),
    _claim("eq24", "(24)", "; ".join(L24.values()) + "; " + LAM_LATEX,
           "Matrix([a1, a2, a3, a4, a5, a6, a7, a8]) = Matrix([" + ", ".join(F24[k] for k in range(1, 9)) + "]); " + LAM_DEF,
           _eq24, transcription=T24, seed_lines=(341, 351), finding=F_EQ24,
           hypotheses=("the composition of (22) in its stated order, exp(λ X) as the Lie series (flow of X)",)),
    _claim("eq24.order", "(24), composition order",
           r"It is proved in [6] that (22) is equivalent to the following: … where … (24)", None,
           lambda: PropertyTarget(check=lambda: lie.order_check(printed_24())), seed_lines=(336, 347),
           finding=F_EQ24, notes="Exhaustive search over the 8! orders, the signs fixed by the first-order terms of (24)."),
    _claim("eq25", "(25)", r"\Delta f = \sum_{i=1}^{8} \beta_{i} X_{i} f; \beta_i = a_i - e_i", None,
           lambda: PropertyTarget(check=lie.taylor_check), seed_lines=(355, 362), finding=F_EQ25,
           notes="Checked as a first-order relation (the paper derives it from Lie group theory)."),
    _claim("sec4.beta", "IV, after (25)", r"Clearly,; a_1 = \beta_1 + 1; a_5 = \beta_5 + 1; a_i = \beta_i, i = 2,3,4,6,7,8",
           "Matrix([a1, a2, a3, a4, a5, a6, a7, a8]) = Matrix([beta1 + 1, beta2, beta3, beta4, beta5 + 1, beta6, "
           "beta7, beta8])", _beta, seed_lines=(366, 370), try_latex_parser=False,
           transcription="The three printed lines written as one vector a1..a8."),
]
