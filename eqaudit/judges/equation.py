"""Judge an equation claim against a derived equation or quantity.

Agreement at :data:`~eqaudit.compare.POINTS` random admissible points at
:data:`~eqaudit.compare.DPS` digits plus a symbolic proof gives ``confirmed``, agreement
alone ``confirmed_numerically``.  A constant factor or a sign is ``confirmed_up_to`` only
where the target declares its quantity defined up to it (``Target.defined_up_to``), and a
convention only where the target lists it; any other difference is a ``discrepancy`` with
its counterexample and the repair search (which then includes the factor that was found).
"""
from __future__ import annotations

import mpmath
import sympy as sp

from .. import compare, repair
from ..claim import Claim, Target
from ..numeric import FLOAT, close
from ..formula import alias
from ..outcome import base_result, fmt, location, nice
from ..published import latex_parser_status, published_latex, published_statement
from ..result import Result
from ..screen import Screen
from ..statement import Statement


def derived_latex(target: Target) -> str:
    d = target.derived if isinstance(target.derived, list) else [target.derived]
    return r",\quad ".join(Statement(x).latex() if isinstance(x, sp.Eq) else sp.latex(x) for x in d)


def counterexample(statement: Statement, target: Target, comp: compare.Comparison, points: list[dict]) -> dict:
    """For a condition, a point where one holds and the other fails (:func:`zero_witness`); else the
    first point where both sides are defined and differ (else the first undefined one), with
    the values there: ``model`` and ``published`` for a derived quantity, else ``left`` and ``right``
    (the published equation's sides on the model, the printed slip on either)."""
    witness = zero_witness(statement, target, points, comp.values)
    if witness:
        return witness
    undefined = [i for i, v in enumerate(comp.values) if isinstance(v, str)]
    differ = [i for i, v in enumerate(comp.values) if not isinstance(v, str)
              and not all(close(m, p, compare.DIGITS) for m, p in v)]
    i = differ[0] if differ else undefined[0]
    v = comp.values[i]
    used = set().union(*(e.free_symbols for e in statement.equations()))
    out = location(target.scene, points, i, used)
    if undefined:
        out["note"] = f"the published formula is not defined at {len(undefined)} of {len(points)} points ({comp.values[undefined[0]]})"
    if not isinstance(v, str):   # a derived quantity against the published one, or the published equation's sides
        worst = max(v, key=lambda mp: abs(mp[0] - mp[1]))
        keys = ("model", "published") if compare.derived_is_quantity(target) else ("left", "right")
        out.update(zip(keys, (fmt(worst[0]), fmt(worst[1]))))
    return out


WITNESS_STEPS = 64   # bisections of the segment between two admissible points: a bracket of 2^-64 of it


def zero_witness(statement: Statement, target: Target, points: list[dict], vals: list) -> dict | None:
    """For a condition (a scalar defined up to scale, read "X != 0"): a point where the published
    expression changes sign, within a bracket too short to see, while the derived one keeps its sign
    and stays away from 0 -- one condition fails there and the other holds.  Values that differ at a
    point say nothing about a condition (any multiple is the same condition); differing zero sets
    do.  Searched by bisection on the segments between the audit's points whose published values
    have opposite signs (``vals``: the comparison's (derived, published) values there); both ends of the
    bracket pass the scene's own screen (``Scene.admissible``).  None if the scene states no screen or no
    segment gives such a point."""
    scene = target.scene
    if scene.admissible is None or target.defined_up_to != "scale" or not compare.derived_is_quantity(target):
        return None
    if any(isinstance(v, str) or len(v) != 1 for v in vals):
        return None
    exact = scene.exact_points(len(points))
    signs = [mpmath.sign(v[0][1]) for v in vals]
    for i, j in ((i, j) for i in range(len(points)) for j in range(i + 1, len(points)) if signs[i] * signs[j] < 0):
        def at(u):   # (the exact parameter point, with its claim symbols, the values there) at u of the segment
            pt = {q: exact[i][q] + u * (exact[j][q] - exact[i][q]) for q in scene.params}
            full = scene.complete(pt, compare.DPS)
            return pt, full, compare.values_at(statement, target, full)
        lo, hi = sp.Integer(0), sp.Integer(1)
        for _ in range(WITNESS_STEPS):
            mid = (lo + hi) / 2
            v = at(mid)[2]
            if isinstance(v, str):
                break
            lo, hi = (mid, hi) if mpmath.sign(v[0][1]) == signs[i] else (lo, mid)
        (p_lo, full, v_lo), (p_hi, _, v_hi) = at(lo), at(hi)
        if isinstance(v_lo, str) or isinstance(v_hi, str) or hi - lo > sp.Integer(2) ** -WITNESS_STEPS \
                or not (scene.admissible(p_lo) and scene.admissible(p_hi)):
            continue
        (d_lo, f_lo), (d_hi, f_hi) = v_lo[0], v_hi[0]
        scale = max(abs(d_lo), mpmath.mpf(1))
        if mpmath.sign(d_lo) != mpmath.sign(d_hi) or abs(d_lo) < mpmath.mpf(10) ** -6 * scale \
                or max(abs(f_lo), abs(f_hi)) > mpmath.mpf(10) ** -12 * scale:
            continue
        used = set().union(*(e.free_symbols for e in statement.equations()))
        own = sorted((x for x in used if x not in scene.params), key=lambda x: x.name)
        return {"point": {q.name: str(p_lo[q]) for q in scene.params},
                "symbols": {alias(x.name): fmt(full[x], 20) for x in own if x in full},
                "assumptions": list(scene.hypotheses), "model": fmt(d_lo),
                "published": f"0: it changes sign ({fmt(f_lo, 3)} to {fmt(f_hi, 3)}) across 2^-{WITNESS_STEPS} of a "
                             f"segment between two audit points, where the derived value keeps its sign",
                "note": "the published condition fails here (its expression vanishes) while the derived one holds"}
    return None


def _allowed(target: Target, relation: str) -> bool:
    """Whether a ``sign`` or ``scale`` relation is within what the target's quantity is defined up to."""
    return target.defined_up_to == "scale" or (target.defined_up_to == "sign" and relation == "sign")


def _difference(comp: compare.Comparison) -> str:
    return "the opposite sign" if comp.relation == "sign" else f"{nice(comp.factor)} times the derived value"


def judge_equation(claim: Claim, target: Target, formula: str | None = None) -> Result:
    """Audit ``claim`` (or, with ``formula``, a user's candidate for the same target)."""
    if target.lost and formula is None:
        return base_result(claim, "unverifiable", claim.latex, derived_latex(target),
                           f"Depends on text not in the seeds: {target.lost}. The derivation is shown; check a "
                           f"transcription of the printed formula with: eqaudit check {claim.id} '<formula>'.",
                           latex_parser="not applicable")
    ns = target.namespace
    statement = published_statement(claim, ns, formula)
    parser = latex_parser_status(claim, ns, statement, target.scene) if formula is None else "not applicable (user formula)"
    shown = published_latex(claim, ns, statement, formula, compare.derived_is_quantity(target))
    return judge_statement(claim, target, statement, parser, shown)[0]


def judge_statement(claim: Claim, target: Target, statement: Statement, parser: str = "not applicable",
                    shown: str | None = None) -> tuple[Result, list[repair.Edit]]:
    """The verdict on ``statement`` read as ``claim``'s published text (shown as ``shown``, by default
    ``statement.latex()``), and the repairing edits found."""
    points = target.scene.points(compare.POINTS, compare.DPS)
    with mpmath.workdps(compare.DPS):
        comp = compare.numeric(statement, target, points)
    common = dict(published=shown or statement.latex(compare.derived_is_quantity(target)),
                  derived=derived_latex(target), points=len(points), digits=compare.DIGITS, latex_parser=parser)
    agreement = _agreement(claim, target, statement, comp, points, common)
    if agreement is not None:
        return _on_unbuilt(claim, target, statement, agreement, common), []
    found = f" The published value is {_difference(comp)} at every point." if comp.relation in ("sign", "scale") else ""
    tried, edits = 0, []
    if target.no_repair:
        fix = f" Repair search not run: {target.no_repair}."
    else:
        with mpmath.workdps(compare.DPS):
            factors = [1 / comp.factor] if comp.relation == "scale" else []
        edits, tried, pairs = find_repairs(statement, target, points, factors)
        if pairs.startswith(" The budget"):
            fix = (f" Single-edit repairs: {'; '.join(e.description for e in edits)}." if edits
                   else f" None of the first {tried} single edits repairs it.") + pairs
        elif pairs or not edits:
            fix = f" None of {tried} single edits repairs it." + pairs
        else:
            fix = f" Single-edit repair: {edits[0].description}." if len(edits) == 1 else f" {len(edits)} single edits repair it."
    note = f" {target.note}" if target.note else ""
    return base_result(claim, "discrepancy", summary="Disagrees with the derivation." + found + fix + note,
                       repairs=[e.description for e in edits], repairs_tried=tried,
                       counterexample=counterexample(statement, target, comp, points), **common), edits


def _on_unbuilt(claim, target, statement, agreement: Result, common: dict) -> Result:
    """``agreement`` if the statement also agrees at the scene's unbuilt points (:attr:`Scene.unbuilt`), else a
    discrepancy there: what the scene's construction builds in is then what the statement gets wrong."""
    if target.scene.unbuilt is None:
        return agreement
    extra = target.scene.unbuilt()
    conv = next((c for c in target.conventions if agreement.up_to and c.name in agreement.up_to), None)
    if conv is not None:   # agreement under a stated convention: the statement as that convention reads it
        statement = Statement(conv.rewrite(statement.main), statement.definitions)
    with mpmath.workdps(compare.DPS):
        comp = compare.numeric(statement, target, extra)
    if comp.relation == "equal" or (comp.relation in ("sign", "scale") and _allowed(target, comp.relation)):
        if target.built_in:   # the scene's proof is of what the scene assumes: only the unbuilt points count
            return base_result(claim, "confirmed_numerically", up_to=agreement.up_to,
                               summary=f"Holds on the scene by its construction ({target.built_in}), so no proof is "
                                       f"counted; agrees at {len(extra)} points drawn without that construction.",
                               **common)
        agreement.summary += f" It agrees also at {len(extra)} points drawn without the scene's construction."
        return agreement
    agree = [not isinstance(v, str) and all(close(m, p, compare.DIGITS) for m, p in v) for v in comp.values]
    bad = agree.index(False)
    used = set().union(*(e.free_symbols for e in statement.equations()))
    cex = {"point": {"motion": f"drawn without the scene's construction, #{bad + 1} of {len(extra)}"},
           "symbols": {alias(x.name): fmt(extra[bad][x], 20) for x in sorted(used & set(extra[bad]), key=lambda x: x.name)},
           "assumptions": list(target.scene.hypotheses)}
    vals = comp.values[bad]
    if not isinstance(vals, str):
        m, p = next((m, p) for m, p in vals if not close(m, p, compare.DIGITS))
        cex.update({"model": fmt(m), "published": fmt(p)} if compare.derived_is_quantity(target)
                   else {"left": fmt(m), "right": fmt(p)})
    return base_result(claim, "discrepancy", counterexample=cex,
                       summary=f"Agrees on the scene, which is built in the frame the statement describes, but not at "
                               f"{agree.count(False)} of {len(extra)} points drawn without that construction: what the "
                               f"scene builds in is what the statement gets wrong. Repair search not run (it uses the "
                               f"scene's points).", **common)


def _agreement(claim, target, statement, comp, points, common) -> Result | None:
    """The confirming verdict when the published statement agrees (exactly, within what the quantity
    is defined up to, or under a stated convention); None when it does not."""
    at = f"{len(points)} random admissible points at {compare.DPS} digits"
    if comp.relation == "equal":
        proof = compare.symbolic(statement, target)
        if proof:
            return base_result(claim, "confirmed", summary=f"Agrees with the derivation: symbolic proof and {at}.",
                               proof=proof, **common)
        return base_result(claim, "confirmed_numerically", summary=f"Agrees at {at}; no symbolic proof was found.", **common)
    if comp.relation in ("sign", "scale") and _allowed(target, comp.relation):
        up_to = "sign" if comp.relation == "sign" else f"scale (published = {nice(comp.factor)} × derived)"
        proof = compare.symbolic(statement, target, comp.relation, comp.factor)
        return base_result(claim, "confirmed_up_to" if proof else "confirmed_numerically",
                           summary=f"Agrees with the derivation up to {up_to}, which the quantity is only defined up to: "
                                   f"{'symbolic proof and ' if proof else ''}{at}.",
                           up_to=up_to, proof=proof, **common)
    for conv in target.conventions:
        alt = Statement(conv.rewrite(statement.main), statement.definitions)
        with mpmath.workdps(compare.DPS):
            c2 = compare.numeric(alt, target, points)
        if c2.relation == "equal":
            proof = compare.symbolic(alt, target)
            return base_result(claim, "confirmed_up_to" if proof else "confirmed_numerically",
                               summary=f"Agrees with the derivation under the convention: {conv.name}.",
                               up_to=f"convention: {conv.name}", proof=proof, **common)
    return None


def repair_pool(statement: Statement, target: Target) -> list[sp.Symbol]:
    """The symbols an edit may bring in: the statement's, the derivation's, and their families'."""
    pool = statement.main.free_symbols | set().union(*(d.free_symbols for d in statement.definitions))
    families = {repair.family(p) for p in pool}
    derived = target.derived if isinstance(target.derived, list) else [target.derived]
    used = set().union(*(d.free_symbols for d in derived)) & set(target.namespace.symbols)  # e.g. a factor the parser cancelled
    return sorted(pool | used | {s for s in target.namespace.symbols if repair.family(s) in families},
                  key=lambda s: s.name)


def find_repairs(statement: Statement, target: Target, points: list[dict], factors=()):
    """Edits of ``statement`` that make it agree with ``target`` (see :mod:`eqaudit.repair`).

    Candidates are screened in floating point at one point without being built
    (:mod:`eqaudit.screen`), then at three (9 digits), then confirmed at every point at full
    precision, and at the scene's unbuilt points (:attr:`eqaudit.scene.Scene.unbuilt`) when it has
    them; a relation the target allows (its ``defined_up_to``) counts as agreement.
    ``factors`` are constants to try as overall factors (the inverse of a factor the comparison
    found).  Returns (edits, single edits tried, a sentence on
    the pair search when it ran).
    """
    pool = repair_pool(statement, target)
    screen = [{k: float(v) for k, v in p.items()} for p in points[:3]]
    every = points + (list(target.scene.unbuilt()) if target.scene.unbuilt is not None else [])
    cache_float, cache_mp = {}, {}

    screens: dict[Statement, Screen] = {}  # per statement edited: the original and the pair search's seeds

    def mismatch(edit: repair.Edit, n: int) -> float:
        """:func:`eqaudit.compare.distance` at the first ``n`` screening points (every point when 0)."""
        if n == 1 and edit.base is not None:
            if edit.values is None:
                if edit.base not in screens:
                    screens[edit.base] = Screen(edit.base, target, screen[0])
                edit.values = screens[edit.base].values(edit)
            if target.defined_up_to not in ("sign", "scale"):  # only equality counts: 0 exactly when equal
                return compare.distance(compare.Comparison(None, None, None, [edit.values]), 9)
            c = compare.relation([edit.values], 9, FLOAT)
        elif n:
            c = compare.numeric(edit.statement, target, screen[:n], 9, FLOAT, cache_float)
        else:
            c = compare.numeric(edit.statement, target, every, compare.DIGITS, cache=cache_mp)
        if c.relation == "equal" or (c.relation in ("sign", "scale") and _allowed(target, c.relation)):
            return 0
        return compare.distance(c, 9 if n else compare.DIGITS)

    derived = [] if compare.derived_is_quantity(target) else [
        d for d in (target.derived if isinstance(target.derived, list) else [target.derived]) if isinstance(d, sp.Eq)]
    with mpmath.workdps(compare.DPS):   # an identity repairs nothing unless the derivation is one (an expansion)
        return repair.search(statement, pool, mismatch, [nice_constant(f) for f in factors],
                             identities=not derived or any(repair.tautology(Statement(d)) for d in derived))


def nice_constant(v):
    """A factor found numerically as an exact small fraction when it is one, else as a Float."""
    text = nice(v)
    return sp.Rational(text) if "/" in text or text.lstrip("-").isdigit() else sp.Float(mpmath.nstr(v, 30), 30)
