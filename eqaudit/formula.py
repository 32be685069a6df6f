"""Formulas as users and papers write them: names, parsing, and clear errors.

Symbols carry LaTeX-like names (``a'_1``, ``Z_k``, ``\\theta``); every symbol also has a
plain alias for typing (``a1'`` or ``a1p``, ``Zk``, ``theta``).  A formula in the plain
syntax is Python/SymPy syntax with ``^`` for powers, ``'`` for primes, ``cbrt`` for the
real cube root, ``;`` between the statement and the definitions it uses
(``x = -f/3 + ...; f = ...``).  Anything with a backslash is tried as LaTeX.
"""
from __future__ import annotations

import difflib
import re
import tokenize
from dataclasses import dataclass

import sympy as sp
from sympy.parsing.sympy_parser import (
    convert_xor, parse_expr, standard_transformations,
)


class RealCbrt(sp.Function):
    """The real cube root, as printed by Cardano's formula (``\\sqrt[3]{...}`` of a real)."""

    nargs = 1

    def _latex(self, printer):
        return r"\sqrt[3]{%s}" % printer._print(self.args[0])

    def _eval_evalf(self, prec):
        v = self.args[0]._eval_evalf(prec)
        if v is not None and v.is_real:
            return sp.sign(v) * sp.Abs(v) ** sp.Rational(1, 3)
        return None


class FormulaError(ValueError):
    """A formula that cannot be read; ``position`` is the 0-based column, or None."""

    def __init__(self, message: str, text: str = "", position: int | None = None):
        self.text, self.position = text, position
        if position is not None and text:
            message = f"{message}\n  {text}\n  {' ' * position}^"
        super().__init__(message)


def symbols(names: str) -> tuple[sp.Symbol, ...]:
    """Real symbols from whitespace-separated LaTeX-like names: ``symbols("a_1 a'_1 Z_k")``."""
    return tuple(sp.Symbol(n, real=True) for n in names.split())


def alias(name: str) -> str:
    """Plain alias of a symbol name: ``a'_1`` -> ``a1'``, ``x_{u_1}`` -> ``xu1``, ``\\theta`` -> ``theta``."""
    primes = name.count("'")
    core = re.sub(r"[\\{}_' ]", "", name)
    return core + "'" * primes


_PRIMED = re.compile(r"([A-Za-z][A-Za-z0-9]*)('+)")


def _unprime(text: str) -> str:
    """Replace ``a1''`` by the identifier ``a1__p2`` so that Python can tokenize it."""
    return _PRIMED.sub(lambda m: f"{m.group(1)}__p{len(m.group(2))}", text)


_FUNCTIONS = {
    "sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "atan": sp.atan, "arctan": sp.atan,
    "atan2": sp.atan2, "asin": sp.asin, "acos": sp.acos, "sqrt": sp.sqrt, "cbrt": RealCbrt,
    "exp": sp.exp, "log": sp.log, "abs": sp.Abs, "pi": sp.pi, "Matrix": sp.Matrix,
}


@dataclass(frozen=True)
class Namespace:
    """The names a claim's formulas may use, and their symbols."""

    symbols: tuple[sp.Symbol, ...]

    def lookup(self) -> dict[str, sp.Basic]:
        table: dict[str, sp.Basic] = dict(_FUNCTIONS)
        for s in self.symbols:
            a = alias(s.name)
            for key in {a, a.replace("'", "p"), s.name}:
                table[_unprime(key)] = s
        return table


def _parse_one(text: str, table: dict, offset: int, full: str, new_names: set[str]) -> sp.Basic:
    local = dict(table)
    for n in new_names:
        local.setdefault(_unprime(n), sp.Symbol(n, real=True))
    src = _unprime(text)
    for tok in re.finditer(r"[A-Za-z_][A-Za-z0-9_]*", src):
        name = tok.group(0)
        if name not in local:
            pretty = re.sub(r"__p(\d)", lambda m: "'" * int(m.group(1)), name)
            close = difflib.get_close_matches(pretty, sorted({alias(s.name) for s in table.values() if isinstance(s, sp.Symbol)}), n=3, cutoff=0.4)
            pos = full.find(pretty, offset)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            raise FormulaError(f"unknown name '{pretty}'{hint}", full, pos if pos >= 0 else None)
    try:
        return parse_expr(src, local_dict=local, global_dict={"Integer": sp.Integer, "Float": sp.Float,
                          "Rational": sp.Rational, "Symbol": sp.Symbol},
                          transformations=standard_transformations + (convert_xor,), evaluate=True)
    except (SyntaxError, tokenize.TokenError) as exc:
        col = getattr(exc, "offset", None)
        if isinstance(exc, tokenize.TokenError):
            col = len(src) + 1  # unterminated: point at the end
        pos = None
        if isinstance(col, int):
            # map the column in the un-primed text back to the user's text
            pos = offset + len(re.sub(r"__p(\d)", lambda m: "'" * int(m.group(1)), src[: max(col - 1, 0)]))
        raise FormulaError("syntax error", full, pos) from None
    except (TypeError, ValueError, AttributeError) as exc:
        raise FormulaError(f"cannot read the formula: {exc}", full, None) from None


def parse(text: str, namespace: Namespace) -> list[sp.Eq]:
    """Parse ``lhs = rhs; name = definition; ...`` into equations.

    The first statement is the claim; each later ``name = ...`` defines an auxiliary
    name (new names are allowed on the left of a definition).  A statement without
    ``=`` is read as ``expr = 0``.
    """
    if not text or not text.strip():
        raise FormulaError("empty formula", text, 0)
    if "\\" in text:
        return [parse_latex_statement(text, namespace)]
    table = namespace.lookup()
    parts, offset = [], 0
    for chunk in text.split(";"):
        parts.append((chunk, offset))
        offset += len(chunk) + 1
    new_names = set()
    for chunk, _ in parts[1:]:
        if "=" in chunk:
            new_names.add(chunk.split("=")[0].strip())
    out = []
    for chunk, off in parts:
        if not chunk.strip():
            raise FormulaError("empty statement", text, off)
        pieces = re.split(r"(?<![<>!=])=(?!=)", chunk)
        if len(pieces) > 2:
            raise FormulaError("more than one '=' in a statement", text, off + chunk.rfind("="))
        if len(pieces) == 2:
            lhs = _parse_one(pieces[0], table, off, text, new_names)
            rhs = _parse_one(pieces[1], table, off + len(pieces[0]) + 1, text, new_names)
        else:
            lhs, rhs = _parse_one(chunk, table, off, text, new_names), sp.Integer(0)
        if isinstance(lhs, sp.MatrixBase) or isinstance(rhs, sp.MatrixBase):
            shape = (lhs if isinstance(lhs, sp.MatrixBase) else rhs).shape
            lhs, rhs = (m if isinstance(m, sp.MatrixBase) else m * sp.ones(*shape) for m in (lhs, rhs))
            if lhs.shape != rhs.shape:
                raise FormulaError(f"the two sides have shapes {lhs.shape} and {rhs.shape}", text, off)
            out.append(sp.Eq(sp.ImmutableMatrix(lhs), sp.ImmutableMatrix(rhs), evaluate=False))
        else:
            out.append(sp.Eq(lhs, rhs, evaluate=False))
    return out


def _latex_to_symbols(expr: sp.Basic, namespace: Namespace) -> sp.Basic:
    """Rename the LaTeX parser's symbols (``a_{1}``, ``a'_{1}``) to the namespace's."""
    by_alias = {alias(s.name): s for s in namespace.symbols}
    repl = {}
    for s in expr.free_symbols:
        key = alias(s.name)
        if key in by_alias:
            repl[s] = by_alias[key]
    return expr.xreplace(repl)


def parse_latex_statement(latex: str, namespace: Namespace) -> sp.Eq:
    """Parse one printed LaTeX statement with SymPy's LaTeX parser (ANTLR backend)."""
    try:
        from sympy.parsing.latex import parse_latex
    except ImportError as exc:  # pragma: no cover - depends on the install
        raise FormulaError(f"SymPy's LaTeX parser is unavailable: {exc}") from None
    try:
        expr = parse_latex(latex)
    except Exception as exc:  # the parser raises its own LaTeXParsingError, or ImportError for antlr
        msg = str(exc).strip().splitlines()
        raise FormulaError(f"LaTeX parser: {msg[0] if msg else type(exc).__name__}", latex, None) from None
    if not isinstance(expr, sp.Eq):
        expr = sp.Eq(expr, 0, evaluate=False)
    return sp.Eq(_latex_to_symbols(expr.lhs, namespace), _latex_to_symbols(expr.rhs, namespace), evaluate=False)
