"""Turn a claim and its derivation target into an earned verdict.

Equation claims: agreement at :data:`~eqaudit.compare.POINTS` random admissible points at
:data:`~eqaudit.compare.DPS` digits, plus a symbolic proof, gives ``confirmed``; a stated
sign, scale or convention gives ``confirmed_up_to``; otherwise ``discrepancy`` with the
first failing point and the repair search.  Polynomial and property claims are handled
in :mod:`eqaudit.polynomial` and here respectively.
"""
from __future__ import annotations

import mpmath
import sympy as sp

from . import compare, repair
from .claim import Claim, PolynomialTarget, PropertyTarget, Target
from .formula import FormulaError, parse, parse_latex_statement
from .numeric import FLOAT, close
from .result import Result
from .statement import Statement


def fmt(v, digits: int = compare.DPS) -> str:
    """A number at ``digits`` significant digits, as text."""
    if isinstance(v, sp.Rational):
        return str(v)
    return mpmath.nstr(v, digits, strip_zeros=False) if isinstance(v, mpmath.mpf) else str(v)


def nice(v) -> str:
    """A constant factor as a small fraction when it is one (to 30 digits), else at 15 digits."""
    from fractions import Fraction
    q = Fraction(mpmath.nstr(v, 40)).limit_denominator(1000)
    if abs(v - mpmath.mpf(q.numerator) / q.denominator) < mpmath.mpf(10) ** -30:
        return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"
    return fmt(v, 15)


def published_statement(claim: Claim, namespace, formula: str | None = None) -> Statement:
    text = formula if formula is not None else claim.formula
    return Statement.from_eqs(parse(text, namespace))


def latex_parser_status(claim: Claim, namespace, statement: Statement, scene) -> str:
    """What SymPy's LaTeX parser makes of the printed LaTeX, compared with the transcription."""
    if not claim.try_latex_parser or not claim.latex:
        return "not attempted (the printed text is not a single formula)"
    try:
        parsed = Statement(parse_latex_statement(claim.latex, namespace))
    except FormulaError as exc:
        return f"fails: {str(exc).splitlines()[0].removeprefix('LaTeX parser: ')}"
    unknown = parsed.main.free_symbols - set(namespace.symbols) - {d.lhs for d in statement.definitions}
    if unknown:
        names = ", ".join(sorted(s.name for s in unknown))
        return f"parses, but yields names outside the model ({names}); the hand transcription is used"
    pts = scene.points(3, 30)
    try:
        a = [statement.values(p) for p in pts]
        b = [parsed.values(p) for p in pts]
    except Exception:
        return "parses, but cannot be evaluated on the model; the hand transcription is used"
    same = all(close(x[0] - x[1], y[0] - y[1], 20) or close(x[0] - x[1], y[1] - y[0], 20)
               for u, v in zip(a, b) for x, y in zip(u, v))
    return "parses and agrees with the transcription" if same else \
        "parses, but the result differs from the transcription (the printed LaTeX is ambiguous or garbled); the transcription is used"


def _base(claim: Claim, verdict: str, published: str, derived: str, summary: str, **kw) -> Result:
    return Result(id=claim.id, source=claim.source, equation=claim.label, section=claim.section,
                  verdict=verdict, published=published, printed=claim.latex, derived=derived, summary=summary,
                  hypotheses=list(claim.hypotheses), transcription=claim.transcription,
                  notes=[n for n in [claim.notes] if n], **kw)


def _derived_latex(target: Target) -> str:
    d = target.derived if isinstance(target.derived, list) else [target.derived]
    return r",\quad ".join(Statement(x).latex() if isinstance(x, sp.Eq) else sp.latex(x) for x in d)


def _counterexample(target: Target, comp: compare.Comparison, points: list[dict]) -> dict:
    """The first point where both sides are defined and differ (else the first undefined one)."""
    undefined = [i for i, v in enumerate(comp.values) if isinstance(v, str)]
    differ = [i for i, v in enumerate(comp.values) if not isinstance(v, str)
              and not all(close(m, p, compare.DIGITS) for m, p in v)]
    i = differ[0] if differ else undefined[0]
    p, v = points[i], comp.values[i]
    out = {"point": {s.name: fmt(p[s], 20) for s in target.scene.params}}
    if undefined:
        out["note"] = f"the published formula is not defined at {len(undefined)} of {len(points)} points ({comp.values[undefined[0]]})"
    if not isinstance(v, str):
        worst = max(v, key=lambda mp: abs(mp[0] - mp[1]))
        out.update(model=fmt(worst[0]), published=fmt(worst[1]))
    return out


def judge(claim: Claim, formula: str | None = None) -> Result:
    """Audit ``claim`` (or, with ``formula``, a user's candidate for the same target)."""
    target = claim.target()
    if isinstance(target, PropertyTarget):
        return _judge_property(claim, target)
    if isinstance(target, PolynomialTarget):
        from .polynomial import judge_polynomial
        return judge_polynomial(claim, target, formula)
    ns = target.namespace
    statement = published_statement(claim, ns, formula)
    points = target.scene.points(compare.POINTS, compare.DPS)
    derived_tex = _derived_latex(target)
    parser = latex_parser_status(claim, ns, statement, target.scene) if formula is None else "not applicable (user formula)"
    with mpmath.workdps(compare.DPS):
        comp = compare.numeric(statement, target, points)
    common = dict(points=len(points), digits=compare.DIGITS, latex_parser=parser)
    pub_tex = statement.latex()
    if comp.relation == "equal" or (target.relation == "proportional" and comp.relation in ("sign", "scale")):
        proof = compare.symbolic(statement, target, comp.relation, comp.factor)
        scale = "" if comp.relation == "equal" else f" (as a condition; the factor is {nice(comp.factor or -1)})"
        if proof:
            return _base(claim, "confirmed", pub_tex, derived_tex,
                         f"Agrees with the derivation{scale}: symbolic proof and {len(points)} random admissible points at {compare.DPS} digits.",
                         proof=proof, **common)
        return _base(claim, "confirmed_numerically", pub_tex, derived_tex,
                     f"Agrees at {len(points)} random admissible points at {compare.DPS} digits{scale}; no symbolic proof was found.",
                     **common)
    if comp.relation in ("sign", "scale"):
        up_to = "sign" if comp.relation == "sign" else f"scale (published = {nice(comp.factor)} × derived)"
        proof = compare.symbolic(statement, target, comp.relation, comp.factor)
        return _base(claim, "confirmed_up_to", pub_tex, derived_tex,
                     f"Agrees with the derivation up to {up_to}.", up_to=up_to, proof=proof, **common)
    for conv in target.conventions:
        alt = Statement(conv.rewrite(statement.main), statement.definitions)
        with mpmath.workdps(compare.DPS):
            c2 = compare.numeric(alt, target, points)
        if c2.relation == "equal":
            proof = compare.symbolic(alt, target)
            return _base(claim, "confirmed_up_to", pub_tex, derived_tex,
                         f"Agrees with the derivation under the convention: {conv.name}.",
                         up_to=f"convention: {conv.name}", proof=proof, **common)
    cex = _counterexample(target, comp, points)
    tried = 0
    if target.no_repair:
        repairs, fix = [], f" Repair search not run: {target.no_repair}."
    else:
        edits, tried = find_repairs(statement, target, points)
        repairs = [e.description for e in edits]
        fix = f" Single-edit repair: {repairs[0]}." if len(repairs) == 1 else (
            f" {len(repairs)} single edits repair it." if repairs else f" None of {tried} single edits repairs it.")
    return _base(claim, "discrepancy", pub_tex, derived_tex,
                 "Disagrees with the derivation." + fix, repairs=repairs, repairs_tried=tried, counterexample=cex, **common)


def find_repairs(statement: Statement, target: Target, points: list[dict]):
    """Single edits of ``statement`` that make it agree with ``target`` (see :mod:`eqaudit.repair`).

    Candidates are screened in floating point at three points (9 digits), then confirmed
    at every point at full precision.
    """
    pool = statement.main.free_symbols | set().union(*(d.free_symbols for d in statement.definitions))
    families = {repair.family(p) for p in pool}
    derived = target.derived if isinstance(target.derived, list) else [target.derived]
    used = set().union(*(d.free_symbols for d in derived)) & set(target.namespace.symbols)  # e.g. a factor the parser cancelled
    pool = sorted(pool | used | {s for s in target.namespace.symbols if repair.family(s) in families},
                  key=lambda s: s.name)
    screen = [{k: float(v) for k, v in p.items()} for p in points[:3]]
    cache_float, cache_mp = {}, {}

    def agrees(st: Statement, n: int) -> bool:
        if n:
            c = compare.numeric(st, target, screen[:n], 9, FLOAT, cache_float)
        else:
            c = compare.numeric(st, target, points, compare.DIGITS, cache=cache_mp)
        if c.relation == "equal":
            return True
        return target.relation == "proportional" and c.relation in ("sign", "scale")

    with mpmath.workdps(compare.DPS):
        return repair.search(statement, pool, agrees)


def _judge_property(claim: Claim, target: PropertyTarget) -> Result:
    if target.missing or target.check is None:
        how = f" Check a transcription with: eqaudit check {target.check_target} '<formula>'." if target.check_target else ""
        return _base(claim, "unverifiable", claim.latex, target.note, f"Depends on text not in the seeds: {target.missing}.{how}",
                     latex_parser="not applicable")
    ev = target.check()
    if not ev.holds:
        return _base(claim, "discrepancy", claim.latex, ev.derived, ev.details,
                     counterexample=ev.counterexample, latex_parser="not applicable")
    verdict = "confirmed" if ev.proved else "confirmed_numerically"
    return _base(claim, verdict, claim.latex, ev.derived, ev.details, latex_parser="not applicable")
