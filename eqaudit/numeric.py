"""Evaluate SymPy trees in mpmath at a point, node by node.

A hand-written evaluator (rather than ``lambdify``) so that the repair search can
evaluate hundreds of edited trees without compiling each one, and so that high
precision survives (lambdify loses it, see ANCHORS.md).
"""
from __future__ import annotations

import mpmath
import sympy as sp

from .formula import RealCbrt


class NotReal(ArithmeticError):
    """The expression leaves the reals at this point (e.g. sqrt of a negative)."""


_FUNCS = {
    sp.sin: mpmath.sin, sp.cos: mpmath.cos, sp.tan: mpmath.tan,
    sp.atan: mpmath.atan, sp.asin: mpmath.asin, sp.acos: mpmath.acos,
    sp.exp: mpmath.exp, sp.log: mpmath.log, sp.Abs: abs,
    sp.sinh: mpmath.sinh, sp.cosh: mpmath.cosh,
}


def evaluate(expr: sp.Basic, point: dict) -> mpmath.mpf:
    """Value of ``expr`` at ``point`` (symbol -> mpf) at the current mpmath precision."""
    if expr.is_Symbol:
        try:
            return point[expr]
        except KeyError:
            raise KeyError(f"symbol {expr} has no value at this point") from None
    if expr.is_Integer:
        return mpmath.mpf(int(expr))
    if expr.is_Rational:
        return mpmath.mpf(int(expr.p)) / int(expr.q)
    if expr.is_Float:
        return mpmath.mpf(expr)
    if expr is sp.zoo or expr is sp.nan:  # e.g. a repair candidate that divides by an exact zero
        raise ZeroDivisionError("division by zero")
    if expr is sp.pi:
        return +mpmath.pi
    if expr is sp.E:
        return mpmath.e
    if expr.is_Add:
        return mpmath.fsum(evaluate(a, point) for a in expr.args)
    if expr.is_Mul:
        out = mpmath.mpf(1)
        for a in expr.args:
            out *= evaluate(a, point)
        return out
    if expr.is_Pow:
        base = evaluate(expr.base, point)
        e = expr.exp
        if e.is_Integer:
            if base == 0 and e < 0:
                raise ZeroDivisionError("division by zero")
            return base ** int(e)
        if base < 0:
            raise NotReal(f"{sp.sstr(expr.base)} < 0 under a fractional power")
        if base == 0 and evaluate(e, point) < 0:
            raise ZeroDivisionError("division by zero")
        return base ** evaluate(e, point)
    if isinstance(expr, RealCbrt):
        v = evaluate(expr.args[0], point)
        return mpmath.cbrt(v) if v >= 0 else -mpmath.cbrt(-v)
    if isinstance(expr, sp.atan2):
        return mpmath.atan2(evaluate(expr.args[0], point), evaluate(expr.args[1], point))
    if isinstance(expr, sp.sign):
        return mpmath.sign(evaluate(expr.args[0], point))
    f = _FUNCS.get(expr.func)
    if f is not None:
        return f(*(evaluate(a, point) for a in expr.args))
    raise TypeError(f"cannot evaluate {expr.func.__name__} numerically")


def close(a, b, digits: int) -> bool:
    """Whether a and b agree to ``digits`` significant digits (absolute near zero)."""
    scale = max(abs(a), abs(b), mpmath.mpf(1))
    return abs(a - b) <= scale * mpmath.mpf(10) ** (-digits)
