"""Compare a published statement with the model at admissible points, symbolically and numerically."""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mpmath
import sympy as sp

from . import algebra
from .claim import Target
from .formula import alias
from .numeric import MP, Arithmetic, NotReal, close, evaluate
from .statement import Statement

POINTS = 24      # random admissible points per claim (>= 20, see the brief)
DPS = 50         # working precision of the numeric check
DIGITS = 35      # digits that must agree
MODEL_PROOF_OPS = 1500  # larger substituted residuals are left to the numeric check (keeps the audit fast)
CLAIM_PROOF_OPS = 6000  # the same cap for residuals in the claim's own symbols


@dataclass(frozen=True)
class Comparison:
    """How the published statement relates to the model at the sampled points."""

    relation: str | None           # "equal", "sign", "scale", or None (no relation found)
    factor: mpmath.mpf | None      # the constant for "scale"
    first_bad: int | None          # index of the first point where "equal" fails
    values: list                   # per point: list of (model, published) pairs, or an error string


def derived_is_quantity(target: Target) -> bool:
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
    if not derived_is_quantity(target):
        return prs
    return [(d, l - r) for d, (l, r) in zip(derived_entries(target, len(prs)), prs)]


def derived_entries(target: Target, n: int) -> list[sp.Expr]:
    """The entries of a derived quantity, checked against the published statement's ``n``."""
    derived = list(target.derived) if isinstance(target.derived, sp.MatrixBase) else [target.derived]
    if len(derived) != n:
        raise ValueError(f"the published statement has {n} entries, the derived one {len(derived)}")
    return derived


def as_pairs(sides: list, target: Target, model: list | None) -> list:
    """:func:`pairs`' values from the values of the published sides, ``[(left, right), ...]``, and for
    a derived quantity the values ``model`` of its entries (from :func:`derived_entries`, which
    checked their number)."""
    if not derived_is_quantity(target):
        return list(sides)
    return [(m, l - r) for m, (l, r) in zip(model, sides, strict=True)]


def values_at(statement: Statement, target: Target, point: dict, arith: Arithmetic = MP, cache: dict | None = None):
    """(model, published) values at ``point``, or a string saying why they are undefined.

    ``cache`` (optional) keeps definition values across statements that share definition
    objects (the repair search edits one equation at a time), and, for statements without
    definitions, the value of each entry.
    """
    try:
        pt = statement.with_definitions(point, arith, cache)
        if cache is None or statement.definitions:
            memo = {}  # matrix products repeat their partial products in every entry
            return [(evaluate(m, pt, arith, memo), evaluate(p, pt, arith, memo)) for m, p in pairs(statement, target)]
        return [(_cached(m, point, pt, arith, cache), _cached(p, point, pt, arith, cache))
                for m, p in pairs(statement, target)]
    except (NotReal, ZeroDivisionError, ValueError) as exc:
        return f"not defined at this point ({exc})"
    except KeyError as exc:  # a name of the claim's namespace that the scene gives no value
        return f"not defined at this point ({exc.args[0]})"


def _cached(expr: sp.Basic, point: dict, pt: dict, arith: Arithmetic, cache: dict):
    """The value of one entry, kept per point: candidates one edit apart share every other entry,
    and within an edited entry every node the edit did not touch."""
    key = (id(point), expr)
    if key not in cache:
        try:
            cache[key] = evaluate(expr, pt, arith, cache.setdefault(("nodes", id(point)), {}))
        except (NotReal, ZeroDivisionError, ValueError, KeyError) as exc:
            cache[key] = exc
    value = cache[key]
    if isinstance(value, Exception):
        raise value
    return value


def numeric(statement: Statement, target: Target, points: list[dict], digits: int = DIGITS,
            arith: Arithmetic = MP, cache: dict | None = None) -> Comparison:
    """Find the relation (equal / sign / scale) that holds at every point, if any."""
    return relation([values_at(statement, target, p, arith, cache) for p in points], digits, arith)


def relation(vals: list, digits: int = DIGITS, arith: Arithmetic = MP) -> Comparison:
    """The relation that holds at every point, from the (model, published) values per point."""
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
    tiny = arith.num(10) ** (-digits)
    ratios = [p / m for m, p in flat if abs(m) > tiny]
    if ratios and len(ratios) == len(flat) and all(close(q, ratios[0], digits) for q in ratios) \
            and abs(ratios[0]) > tiny:
        return Comparison("scale", ratios[0], first_bad, vals)
    return Comparison(None, None, first_bad, vals)


def distance(comp: Comparison, digits: int) -> float:
    """How far the published values are from the model's: 0 when they agree.

    The whole part counts the (point, scalar entry) pairs that disagree (an undefined point
    counts as every entry); the fraction is their mean relative error (capped at 1).  The repair
    search ranks partial repairs by it (an edit that fixes one entry, or one of two typos).
    """
    width = max((len(v) for v in comp.values if not isinstance(v, str)), default=1)
    bad, rel = 0, []
    for v in comp.values:
        if isinstance(v, str):
            bad += width
            rel.append(1.0)
            continue
        for m, p in v:
            if not close(m, p, digits):
                bad += 1
                rel.append(min(1.0, float(abs(p - m) / max(abs(m), abs(p)))))
    return bad + 0.999 * sum(rel) / len(rel) if bad else 0.0


def _trig_as_symbols(expr: sp.Expr) -> tuple[sp.Expr, list[sp.Expr]]:
    """Replace cos(u), sin(u) by symbols; return the relations cos² + sin² − 1 they satisfy."""
    rels, repl = [], {}
    for arg in sorted({f.args[0] for f in expr.atoms(sp.cos, sp.sin)}, key=sp.default_sort_key):
        c, s = sp.Dummy("c"), sp.Dummy("s")
        repl[sp.cos(arg)], repl[sp.sin(arg)] = c, s
        rels.append((s, c ** 2 + s ** 2 - 1))
    return expr.xreplace(repl), rels


def _radicals_as_symbols(expr: sp.Expr) -> tuple[sp.Expr, list]:
    """Replace each base^(p/q) by a power of a symbol w with w^q = base; return those relations."""
    groups: dict = {}
    for a in expr.atoms(sp.Pow):
        if a.exp.is_Rational and not a.exp.is_Integer:
            groups.setdefault(a.base, []).append(a)
    repl, rels = {}, []
    for base in sorted(groups, key=sp.default_sort_key):
        q = sp.ilcm(*[a.exp.q for a in groups[base]]) if len(groups[base]) > 1 else groups[base][0].exp.q
        w = sp.Dummy("w")
        repl.update({a: w ** int(a.exp * q) for a in groups[base]})
        num, den = sp.fraction(sp.together(base))
        rels.append((w, w ** q * den - num))
    return expr.xreplace(repl), rels


FALLBACK_OPS = 300  # larger non-polynomial residuals are left to the numeric check (expand can explode)


def is_zero(expr: sp.Expr) -> bool:
    """Exact zero test by polynomial arithmetic (no blind simplify).

    cos u, sin u become indeterminates reduced modulo cos² u + sin² u = 1, and each radical
    b^(p/q) a power of an indeterminate w reduced modulo w^q = b; the result is tested in the
    field of rational functions.  Anything else falls back to cancelling the numerator of
    ``together`` when it is small; ``False`` means "no proof found", never "non-zero".
    """
    expr, rels = _trig_as_symbols(sp.sympify(expr))
    expr, radicals = _radicals_as_symbols(expr)
    rels += radicals
    gens = sorted(expr.free_symbols, key=lambda s: s.name)
    if not gens:
        return sp.nsimplify(expr) == 0 if expr.has(sp.Float) else expr == 0
    try:
        num, den, gens = algebra.fraction(expr, tuple(gens))
        if num.is_zero() or not rels:
            return num.is_zero()
        num = algebra.as_expr(num / num.gcd(den), gens)
    except ZeroDivisionError:  # a denominator identically 0: no proof
        return False
    except algebra.NotRational:
        if sp.count_ops(expr) > FALLBACK_OPS:
            return False
        num, _ = sp.fraction(sp.cancel(sp.together(sp.expand(expr))))
    try:
        for s, rel in rels:
            num = sp.rem(sp.expand(num), rel, s)
    except (sp.polys.polyerrors.PolynomialError, sp.polys.polyerrors.CoercionFailed):
        return False
    return sp.expand(num) == 0


def _model_aliases(target: Target) -> dict:
    """Claim symbols the model gives the same value (e.g. b'_1 = b_1), each mapped to the first of its class."""
    first, out = {}, {}
    for s, v in target.scene.values.items():
        if v == s:
            continue
        rep = first.setdefault(v, s)
        if rep != s:
            out[s] = rep
    return out


def symbolic(statement: Statement, target: Target, relation: str = "equal", factor=None) -> str:
    """A short description of a symbolic proof of ``relation``, or ``""`` if none was found.

    In the claim's own symbols, symbols the model defines by the same expression are identified
    first (a proof that uses the model only for those identities); then, on the forward model.
    """
    defs, aliases = dict(target.definitions), _model_aliases(target)

    def own(e):  # the paper's abbreviations expanded first, then the symbols the model identifies
        return e.xreplace(defs).xreplace(aliases)

    try:
        prs = [(own(m), own(p)) for m, p in pairs(statement, target, expanded=True)]
    except ValueError:
        return ""
    derived_pairs = []
    if not derived_is_quantity(target):
        for d in (target.derived if isinstance(target.derived, list) else [target.derived]):
            derived_pairs += [(own(l), own(r)) for l, r in Statement(d).pairs()]

    def rel(m, p):
        if relation == "equal":
            return m - p
        if relation == "sign":
            return m + p
        c = sp.nsimplify(factor, rational=True) if factor is not None else None
        return p - c * m if c is not None else None

    # 1. in the claim's own symbols: the same equation as the derived one (either orientation)
    if relation == "equal" and len(derived_pairs) == len(prs) and \
            all(sp.count_ops((l - r) - (dl - dr)) <= CLAIM_PROOF_OPS for (l, r), (dl, dr) in zip(prs, derived_pairs)):
        if all(is_zero((l - r) - (dl - dr)) or is_zero((l - r) + (dl - dr))
               for (l, r), (dl, dr) in zip(prs, derived_pairs)):
            return "published − derived cancels to 0 by polynomial arithmetic in the claim's symbols"
    if derived_is_quantity(target):
        exprs = [rel(m, p) for m, p in prs]
        if all(e is not None and sp.count_ops(e) <= CLAIM_PROOF_OPS for e in exprs) and all(is_zero(e) for e in exprs):
            return "published − derived cancels to 0 by rational-function arithmetic"
    # 2. on the forward model, in its free parameters
    if target.prove_on_model:
        residuals = [rel(m, p) for m, p in prs]
        if any(e is None for e in residuals):
            return ""
        proof = _in_model_field(residuals, target.scene)
        if proof is not None:  # the field's answer is final: an identity it misses does not hold on the model
            return proof
        exprs = [rel(target.scene.substitute(m), target.scene.substitute(p)) for m, p in prs]
        if all(sp.count_ops(e) <= MODEL_PROOF_OPS for e in exprs) and all(is_zero(e) for e in exprs):
            return "with the forward model substituted, the residual cancels to 0 in the model's free parameters"
    return ""


def _in_model_field(exprs: list, scene) -> str | None:
    """A proof that each of ``exprs`` (in the claim's symbols) is 0 on ``scene`` ("" if one is not, None if the
    model's values or ``exprs`` are outside what the field can build): built in the field of rational
    functions of the scene's parameters on its values, each reduced once (:class:`algebra.Field`), in every case
    the scene lists (``scene.cases``, parameter values such as s = ±1 that its draws take; none: one case), the
    signs of absolute values and square roots decided by the quantities it declares positive (``scene.positive``)."""
    cases = getattr(scene, "cases", ()) or ({},)
    fields = [_model_field(scene, tuple(case.items())) for case in cases]
    if None in fields:
        return None
    try:
        if not all(f.is_zero(*exprs) for f in fields):
            return ""
    except (algebra.NotRational, KeyError, ZeroDivisionError):
        return None
    where = " and ".join(", ".join(f"{k} = {v}" for k, v in case.items()) for case in cases if case)
    signs = ""
    if any(e.has(sp.Abs) or any(p.exp.is_Rational and not p.exp.is_Integer for p in e.atoms(sp.Pow)) for e in exprs):
        named = [str(q.xreplace({s: sp.Symbol(alias(s.name)) for s in q.free_symbols}))
                 for q in getattr(scene, "positive", ())]
        signs = ("; |g| = ±g and sqrt(h^2) = ±h, each sign decided by the quantities the scene's hypotheses make "
                 f"positive ({', '.join(named) or 'none'}) or, where they leave it open, proved for both")
    return ("with the forward model substituted as rational functions of its free parameters (each value reduced "
            "once), the residual is 0 in their field" + (f", for {where}" if where else "") + signs)


@lru_cache(maxsize=None)
def _model_field(scene, case: tuple) -> algebra.Field | None:
    """The model's values on ``scene`` with the parameters of ``case`` fixed, as a :class:`algebra.Field`
    (None if they are not rational functions of the other parameters)."""
    fixed = dict(case)
    gens = tuple(p for p in scene.params if p not in fixed)
    values = {s: sp.sympify(v).xreplace(fixed) for s, v in scene.values.items() if s not in gens}
    try:
        return algebra.Field(gens, values, getattr(scene, "positive", ()))
    except (algebra.NotRational, ZeroDivisionError):
        return None

