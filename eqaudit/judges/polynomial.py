"""Audit a published polynomial against one derived by elimination.

Coefficient by coefficient, then up to a common factor (an equation ``= 0`` is only defined
up to a non-zero factor, so that is ``confirmed_up_to`` scale); the derived polynomial is
factored, each factor is tested at the model's true root (the physical one vanishes
there), and the simplest equivalent form is stated.
"""
from __future__ import annotations

import mpmath
import sympy as sp

from .. import compare
from ..claim import Claim, PolynomialTarget, Target
from ..numeric import NotReal, close, evaluate
from ..outcome import base_result as _base, fmt, location
from ..published import latex_parser_status, published_statement
from ..result import Result
from ..statement import Statement
from .equation import find_repairs


def factor_report(target: PolynomialTarget) -> tuple[list[str], sp.Expr | None]:
    """One line per irreducible factor of the derived polynomial; and the physical factor."""
    _, factors = sp.factor_list(target.poly, target.var)
    points = target.scene.points(compare.POINTS, compare.DPS)
    lines, physical = [], None
    for f, mult in factors:
        if not f.has(target.var):
            continue
        with mpmath.workdps(compare.DPS):
            vanishes = all(close(evaluate(f, p), 0, compare.DIGITS) for p in points)
        tex = f"${sp.latex(f)}$" + (f" (multiplicity {mult})" if mult > 1 else "")
        if vanishes:
            physical = f
            lines.append(f"{tex}: vanishes at the true {target.var} at every sampled scene — carries the physical solution")
            continue
        reason = target.spurious.get(str(f))
        if reason is None and sp.degree(f, target.var) == 2:
            a, b, c = sp.Poly(f, target.var).all_coeffs()
            disc = sp.factor(b ** 2 - 4 * a * c)
            reason = f"discriminant ${sp.latex(disc)}$" + (" < 0: no real roots" if disc.is_negative else "")
        lines.append(f"{tex}: carries no physical solution ({reason or 'does not vanish at the true root'})")
    return lines, physical


def printed_coefficients(expr: sp.Expr, x: sp.Symbol) -> dict[int, sp.Expr] | None:
    """The coefficients as printed (unexpanded), when ``expr`` is written as Σ c_k x^k.

    The repair search needs the printed form: expanding merges terms and hides a
    single-character typo (e.g. 2 a₃b₂c₂ + a₃b₂c₂ = 3 a₃b₂c₂).
    """
    out: dict[int, sp.Expr] = {}
    for term in sp.Add.make_args(expr):
        coeff, xpart = term.as_independent(x, as_Add=False)
        if xpart == 1:
            k = 0
        elif xpart == x:
            k = 1
        elif xpart.is_Pow and xpart.base == x and xpart.exp.is_Integer and xpart.exp > 0:
            k = int(xpart.exp)
        else:
            return None
        out[k] = out.get(k, 0) + coeff
    return out


def judge_polynomial(claim: Claim, target: PolynomialTarget, formula: str | None = None) -> Result:
    x = target.var
    ns = target.namespace
    statement = published_statement(claim, ns, formula)
    (lhs, rhs), = statement.expanded()
    P = sp.Poly(sp.expand((lhs - rhs).xreplace(dict(target.definitions))), x)
    D = sp.Poly(sp.expand(target.poly), x)
    parser = latex_parser_status(claim, ns, statement, target.scene) if formula is None else "not applicable (user formula)"
    factor_lines, physical = factor_report(target)
    derived_tex = sp.latex(sp.factor(target.poly, x)) + " = 0"
    notes = [f"Factors of the derived polynomial: " + "; ".join(factor_lines)] if factor_lines else []
    if physical is not None and sp.degree(physical, x) == 1:
        root = sp.solve(physical, x)[0]
        notes.append(f"Simplest equivalent form: ${sp.latex(physical)} = 0$, i.e. ${sp.latex(x)} = {sp.latex(sp.factor(root))}$.")
    elif physical is not None:
        notes.append(f"Simplest equivalent form: ${sp.latex(physical)} = 0$.")
    if target.note:
        notes.append(target.note)
    common = dict(points=compare.POINTS, digits=compare.DIGITS, latex_parser=parser)
    pub_tex = statement.latex()
    deg_p, deg_d = P.degree(), D.degree()
    if deg_p != deg_d:
        r = _base(claim, "discrepancy", pub_tex, derived_tex,
                  f"The published polynomial has degree {deg_p}; the derived one has degree {deg_d}.", **common)
        r.notes += notes
        return r
    pc, dc = P.all_coeffs(), D.all_coeffs()
    lam = sp.cancel(pc[0] / dc[0]) if dc[0] != 0 else None
    if all(compare.is_zero(a - b) for a, b in zip(pc, dc)):
        r = _base(claim, "confirmed", pub_tex, derived_tex,
                  f"Every coefficient equals the derived one (polynomial arithmetic); degree {deg_p}.",
                  proof="coefficient-wise expansion of published − derived is 0", **common)
        r.notes += notes
        return r
    if lam is not None and not lam.has(x) and all(compare.is_zero(sp.cancel(a - lam * b)) for a, b in zip(pc, dc)):
        r = _base(claim, "confirmed_up_to", pub_tex, derived_tex,
                  f"The coefficients equal the derived ones times ${sp.latex(lam)}$.",
                  up_to=f"scale (common factor {sp.sstr(lam)})", proof="coefficient-wise, published − λ·derived is 0", **common)
        r.notes += notes
        return r
    # coefficient-by-coefficient discrepancies, each with its own counterexample and repairs
    if lam is None or lam.has(x):
        lam = sp.Integer(1)
    points = target.scene.points(compare.POINTS, compare.DPS)
    repairs, cex, bad, tried = [], None, [], 0
    printed = printed_coefficients(lhs - rhs, x) or {}
    for k, (a, b) in enumerate(zip(pc, dc)):
        power = deg_p - k
        if power in printed and compare.is_zero(printed[power] - a):
            a = printed[power]
        ref = sp.expand(lam * b)
        if compare.is_zero(a - ref):
            continue
        label = f"coefficient of ${sp.latex(x ** power)}$"
        bad.append(label)
        sub = Target(derived=ref, scene=target.scene)
        st = Statement(sp.Eq(a, 0, evaluate=False))
        if cex is None:
            with mpmath.workdps(compare.DPS):
                p = points[0]
                try:
                    cex = {**location(target.scene, points, 0, a.free_symbols | ref.free_symbols),
                           "coefficient": label, "model": fmt(evaluate(ref, p)), "published": fmt(evaluate(a, p))}
                except (NotReal, ZeroDivisionError):
                    cex = None
        edits, n, _ = find_repairs(st, sub, points)
        tried += n
        repairs += [f"{label}: {e.description}" for e in edits]
        notes.append(f"{label}: published ${sp.latex(a)}$, derived ${sp.latex(sp.factor(ref))}$.")
    summary = "Disagrees with the derived polynomial in the " + ", ".join(bad) + "."
    summary += (" 1 single edit repairs it." if len(repairs) == 1 else f" {len(repairs)} single edits repair it.") if repairs else " No single edit repairs it."
    r = _base(claim, "discrepancy", pub_tex, derived_tex, summary, repairs=repairs, repairs_tried=tried, counterexample=cex, **common)
    r.notes += notes
    return r
