"""Compare a published statement with the model at admissible points, symbolically and numerically."""
from __future__ import annotations

from dataclasses import dataclass

import mpmath
import sympy as sp

from .claim import Target
from .numeric import NotReal, close, evaluate
from .statement import Statement

POINTS = 24      # random admissible points per claim (>= 20, see the brief)
DPS = 50         # working precision of the numeric check
DIGITS = 35      # digits that must agree


@dataclass(frozen=True)
class Comparison:
    """How the published statement relates to the model at the sampled points."""

    relation: str | None           # "equal", "sign", "scale", or None (no relation found)
    factor: mpmath.mpf | None      # the constant for "scale"
    first_bad: int | None          # index of the first point where "equal" fails
    values: list                   # per point: list of (model, published) pairs, or an error string


def _derived_is_quantity(target: Target) -> bool:
    return isinstance(target.derived, sp.MatrixBase) or (
        isinstance(target.derived, sp.Basic) and not isinstance(target.derived, sp.Eq))


def pairs(statement: Statement, target: Target, expanded: bool = False) -> list[tuple[sp.Expr, sp.Expr]]:
    """(model side, published side) expression pairs to be compared.

    For a target with a derived equation the published equation is checked on the model
    (its left side against its right side).  For a target with a derived *quantity* (an
    expression or a matrix, such as a denominator or R_θ) the published expression
    (``expr`` or ``lhs - rhs``) is compared with it entry by entry.
    """
    prs = statement.expanded() if expanded else statement.pairs()
    if not _derived_is_quantity(target):
        return prs
    derived = list(target.derived) if isinstance(target.derived, sp.MatrixBase) else [target.derived]
    if len(derived) != len(prs):
        raise ValueError(f"the published statement has {len(prs)} entries, the derived one {len(derived)}")
    return [(d, l - r) for d, (l, r) in zip(derived, prs)]


def values_at(statement: Statement, target: Target, point: dict):
    """(model, published) values at ``point``, or a string saying why they are undefined."""
    try:
        pt = statement.with_definitions(point)
        return [(evaluate(m, pt), evaluate(p, pt)) for m, p in pairs(statement, target)]
    except (NotReal, ZeroDivisionError) as exc:
        return f"not defined at this point ({exc})"


def numeric(statement: Statement, target: Target, points: list[dict], digits: int = DIGITS) -> Comparison:
    """Find the relation (equal / sign / scale) that holds at every point, if any."""
    vals = [values_at(statement, target, p) for p in points]
    first_bad = None
    for i, v in enumerate(vals):
        if isinstance(v, str) or not all(close(m, p, digits) for m, p in v):
            first_bad = i
            break
    if first_bad is None:
        return Comparison("equal", None, None, vals)
    if any(isinstance(v, str) for v in vals):
        return Comparison(None, None, first_bad, vals)
    flat = [(m, p) for v in vals for m, p in v]
    if all(close(m, -p, digits) for m, p in flat) and any(abs(m) > 0 for m, _ in flat):
        return Comparison("sign", None, first_bad, vals)
    ratios = [p / m for m, p in flat if abs(m) > mpmath.mpf(10) ** (-digits)]
    if ratios and len(ratios) == len(flat) and all(close(q, ratios[0], digits) for q in ratios) \
            and abs(ratios[0]) > mpmath.mpf(10) ** (-digits):
        return Comparison("scale", ratios[0], first_bad, vals)
    return Comparison(None, None, first_bad, vals)


def is_zero(expr: sp.Expr) -> bool:
    """Exact zero test by arithmetic in the field of rational functions (no blind simplify).

    Expressions that are not rational in their symbols (radicals, unexpanded functions)
    fall back to cancelling the numerator of ``together``.
    """
    expr = sp.sympify(expr)
    gens = sorted(expr.free_symbols, key=lambda s: s.name)
    if not gens:
        return sp.nsimplify(expr) == 0 if expr.has(sp.Float) else expr == 0
    try:
        return sp.QQ.frac_field(*gens).from_sympy(expr) == 0
    except (sp.polys.polyerrors.CoercionFailed, ValueError, TypeError):
        num, _ = sp.fraction(sp.cancel(sp.together(sp.expand(expr))))
        return sp.expand(num) == 0


def symbolic(statement: Statement, target: Target, relation: str = "equal", factor=None) -> str:
    """A short description of a symbolic proof of ``relation``, or ``""`` if none was found."""
    defs = dict(target.definitions)
    try:
        prs = [(m.xreplace(defs), p.xreplace(defs)) for m, p in pairs(statement, target, expanded=True)]
    except ValueError:
        return ""
    derived = target.derived if isinstance(target.derived, list) else [target.derived]
    derived_rhs = {}
    for d in derived:
        if isinstance(d, sp.Eq) and not _derived_is_quantity(target):
            for (l, r) in Statement(d).pairs():
                derived_rhs[l] = r.xreplace(defs)

    def rel(m, p):
        if relation == "equal":
            return m - p
        if relation == "sign":
            return m + p
        c = sp.nsimplify(factor, rational=True) if factor is not None else None
        return p - c * m if c is not None else None

    # 1. in the claim's own symbols, against the derived formula
    if derived_rhs and all(m in derived_rhs for m, _ in prs):
        exprs = [rel(derived_rhs[m], p) for m, p in prs]
        if all(e is not None for e in exprs) and all(is_zero(e) for e in exprs):
            return "published − derived cancels to 0 by rational-function arithmetic in the claim's symbols"
    if _derived_is_quantity(target):
        exprs = [rel(m, p) for m, p in prs]
        if all(e is not None for e in exprs) and all(is_zero(e) for e in exprs):
            return "published − derived cancels to 0 by rational-function arithmetic"
    # 2. on the forward model, in its free parameters
    if target.prove_on_model:
        exprs = [rel(target.scene.substitute(m), target.scene.substitute(p)) for m, p in prs]
        if all(e is not None for e in exprs) and all(is_zero(e) for e in exprs):
            return "with the forward model substituted, the residual cancels to 0 in the model's free parameters"
    return ""

