"""Evaluate SymPy trees at a point, node by node, in mpmath or in floats.

A hand-written evaluator (rather than ``lambdify``) so that the repair search can
evaluate thousands of edited trees without compiling each one, and so that high
precision survives (lambdify loses it, see ANCHORS.md).  ``FLOAT`` is for fast
screening only; every verdict is decided in ``MP``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import mpmath
import sympy as sp

from .formula import RealCbrt


class NotReal(ArithmeticError):
    """The expression leaves the reals at this point (e.g. sqrt of a negative)."""


@dataclass(frozen=True)
class Arithmetic:
    """The number system an expression is evaluated in."""

    num: Callable[[int], object]
    fsum: Callable
    funcs: dict
    pi: Callable[[], object]
    e: Callable[[], object]


def _float_cbrt(v):
    return math.copysign(abs(v) ** (1.0 / 3.0), v)


def _mp_cbrt(v):
    return mpmath.cbrt(v) if v >= 0 else -mpmath.cbrt(-v)


MP = Arithmetic(mpmath.mpf, mpmath.fsum, {
    sp.sin: mpmath.sin, sp.cos: mpmath.cos, sp.tan: mpmath.tan, sp.atan: mpmath.atan, sp.asin: mpmath.asin,
    sp.acos: mpmath.acos, sp.exp: mpmath.exp, sp.log: mpmath.log, sp.Abs: abs, sp.sinh: mpmath.sinh,
    sp.cosh: mpmath.cosh, sp.atan2: mpmath.atan2, sp.sign: mpmath.sign, RealCbrt: _mp_cbrt,
}, lambda: +mpmath.pi, lambda: +mpmath.e)

FLOAT = Arithmetic(float, math.fsum, {
    sp.sin: math.sin, sp.cos: math.cos, sp.tan: math.tan, sp.atan: math.atan, sp.asin: math.asin,
    sp.acos: math.acos, sp.exp: math.exp, sp.log: math.log, sp.Abs: abs, sp.sinh: math.sinh,
    sp.cosh: math.cosh, sp.atan2: math.atan2, sp.sign: lambda v: math.copysign(1.0, v) if v else 0.0,
    RealCbrt: _float_cbrt,
}, lambda: math.pi, lambda: math.e)


def evaluate(expr: sp.Basic, point: dict, arith: Arithmetic = MP, memo: dict | None = None):
    """Value of ``expr`` at ``point`` (symbol -> number) in ``arith`` (default: mpmath at its precision).

    ``memo`` (optional, one per point and arithmetic) keeps the value of every compound node, so
    trees that share most of their nodes (the repair search's edits) evaluate only what differs.
    """
    if memo is None or expr.is_Atom:
        return _node(expr, point, arith, memo)
    try:
        return memo[expr]
    except KeyError:
        value = memo[expr] = _node(expr, point, arith, memo)
        return value


def _node(expr: sp.Basic, point: dict, arith: Arithmetic, memo: dict | None):
    if expr.is_Symbol:
        try:
            return point[expr]
        except KeyError:
            raise KeyError(f"symbol {expr} has no value at this point") from None
    if expr is sp.zoo or expr is sp.nan:  # e.g. a repair candidate that divides by an exact zero
        raise ZeroDivisionError("division by zero")
    if expr.is_Integer:
        return arith.num(int(expr))
    if expr.is_Rational:
        return arith.num(int(expr.p)) / arith.num(int(expr.q))
    if expr.is_Float:
        return arith.num(expr) if arith is MP else float(expr)
    if expr is sp.pi:
        return arith.pi()
    if expr is sp.E:
        return arith.e()
    if expr.is_Add:
        return add([evaluate(a, point, arith, memo) for a in expr.args], arith)
    if expr.is_Mul:
        return mul([evaluate(a, point, arith, memo) for a in expr.args], arith)
    if expr.is_Pow:
        return power(evaluate(expr.base, point, arith, memo), expr.exp,
                     lambda: evaluate(expr.exp, point, arith, memo))
    f = arith.funcs.get(expr.func)
    if f is not None:
        try:
            return f(*(evaluate(a, point, arith, memo) for a in expr.args))
        except (ValueError, OverflowError) as exc:  # math domain errors in FLOAT
            raise NotReal(str(exc)) from None
    raise TypeError(f"cannot evaluate {expr.func.__name__} numerically")


def add(values: list, arith: Arithmetic):
    """Value of a sum whose terms have ``values``."""
    return arith.fsum(values)


def mul(values: list, arith: Arithmetic):
    """Value of a product whose factors have ``values``, multiplied left to right."""
    out = arith.num(1)
    for v in values:
        out *= v
    return out


def power(base, exp: sp.Basic, exponent: Callable[[], object]):
    """Value of ``base_node ** exp`` whose base has the value ``base``; ``exponent()`` gives the
    exponent's value (asked only when ``exp`` is not an integer)."""
    if exp.is_Integer:
        if base == 0 and exp < 0:
            raise ZeroDivisionError("division by zero")
        return base ** int(exp)
    if base < 0:
        raise NotReal("a negative number under a fractional power")
    ev = exponent()
    if base == 0 and ev < 0:
        raise ZeroDivisionError("division by zero")
    return base ** ev


def close(a, b, digits: int) -> bool:
    """Whether a and b agree to ``digits`` significant digits (absolute near zero)."""
    scale = max(abs(a), abs(b), 1)
    tol = 10.0 ** (-digits) if isinstance(a, float) and isinstance(b, float) else mpmath.mpf(10) ** (-digits)
    return abs(a - b) <= scale * tol
