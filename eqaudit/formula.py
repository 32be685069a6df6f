"""Formulas as users and papers write them: names, parsing, limits and clear errors.

Symbols carry LaTeX-like names (``a'_1``, ``Z_k``, ``\\theta``); every symbol also has a
plain alias for typing (``a1'`` or ``a1p``, ``Zk``, ``theta``).  A formula in the plain
syntax is arithmetic with ``^`` (or ``**``) for powers, ``'`` for primes, the functions of
:data:`FUNCTIONS` (``cbrt`` is the real cube root), ``pi``, ``Matrix([[...], [...]])``, and
``;`` between the statement and the definitions it uses (``x = -f/3 + ...; f = ...``).

A formula is data, never code: it is read by walking Python's syntax tree of the text and
admitting only numbers, the claim's names, the listed functions and arithmetic; nothing in
it is evaluated by Python.  The typographic characters of :data:`TYPOGRAPHIC` (a PDF's
minus, times, dot, primes, superscript digits) are read as their ASCII meaning; any other
non-ASCII character is an error at its column.  Text containing a LaTeX command (a
backslash followed by a letter, ``\\frac``) is read by SymPy's LaTeX parser instead.
The sizes of :data:`LIMITS` bound the work a formula can ask for before it is judged.
"""
from __future__ import annotations

import ast
import difflib
import math
import re
import unicodedata
from dataclasses import dataclass

import sympy as sp


class RealCbrt(sp.Function):
    """The real cube root, as printed by Cardano's formula (``\\sqrt[3]{...}`` of a real)."""

    nargs = 1

    def _latex(self, printer, exp=None):
        root = r"\sqrt[3]{%s}" % printer._print(self.args[0])
        return root if exp is None else r"\left(%s\right)^{%s}" % (root, exp)  # exp: SymPy prints a power of it

    def _eval_evalf(self, prec):
        v = self.args[0]._eval_evalf(prec)
        if v is not None and v.is_real:
            return sp.sign(v) * sp.Abs(v) ** sp.Rational(1, 3)
        return None


class FormulaError(ValueError):
    """A formula that cannot be read; ``position`` is the 0-based column, or None.

    The message shows the line of ``text`` holding the position with a ``^`` under it.
    """

    def __init__(self, message: str, text: str = "", position: int | None = None):
        self.text, self.position = text, position
        if position is not None and text:
            start = text.rfind("\n", 0, position) + 1
            end = text.find("\n", position)
            line = text[start:] if end < 0 else text[start:end]
            # the marker keeps tabs, and double width under wide characters, so it lines up in a terminal
            pad = "".join(c if c == "\t" else "  " if unicodedata.east_asian_width(c) in "WF" else " "
                          for c in text[start:position])
            message = f"{message}\n  {line}\n  {pad}^"
        super().__init__(message)


MAX_LENGTH = 10_000
MAX_NODES = 5_000
MAX_DEPTH = 100
MAX_EXPONENT = 1_000
MAX_LITERAL_DIGITS = 100
MAX_DIGITS = 1_000
LIMITS = {
    "length": (MAX_LENGTH, "characters in a formula"),
    "nodes": (MAX_NODES, "syntax nodes in a formula (numbers, names, operators, calls), counted before any expansion"),
    "depth": (MAX_DEPTH, "nesting depth of the syntax tree (a call, a power, a sign or a bracketed term is one level; "
                         "a + b - c * d / e ... adds one level however long)"),
    "exponent": (MAX_EXPONENT, "absolute value of a numeric exponent (numerator and denominator of a fraction)"),
    "literal": (MAX_LITERAL_DIGITS, "digits of a number written in a formula"),
    "digits": (MAX_DIGITS, "digits of a number the formula computes (numerator and denominator)"),
}
"""What a formula may ask for: name -> (bound, what is bounded).  Exceeding one is a usage error."""

TYPOGRAPHIC = {"\u2212": "-", "\u00d7": "*", "\u00b7": "*", "\u2032": "'", "\u2033": "''", "\u2034": "'''"}
"""Characters a PDF gives, read as ASCII: minus sign, multiplication sign, middle dot, primes.
Superscript digits (with an optional superscript minus) are a power: ``x²`` is ``x^2``, ``x⁻¹`` is ``x^-1``."""
_SUPERSCRIPT = dict(zip("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-"))
_SUPER_RUN = re.compile("⁻?[⁰¹²³⁴⁵⁶⁷⁸⁹]+")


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


def _pretty(name: str) -> str:
    """The user's spelling of an un-primed identifier: ``a1__p2`` -> ``a1''``."""
    return re.sub(r"__p(\d+)", lambda m: "'" * int(m.group(1)), name)


FUNCTIONS = {
    "sin": sp.sin, "cos": sp.cos, "tan": sp.tan, "atan": sp.atan, "arctan": sp.atan,
    "atan2": sp.atan2, "asin": sp.asin, "acos": sp.acos, "sqrt": sp.sqrt, "cbrt": RealCbrt,
    "exp": sp.exp, "log": sp.log, "abs": sp.Abs,
}
"""The functions a plain formula may call (``log(x, b)`` is the logarithm to base b, ``atan2(y, x)``)."""
_ARITY = {"atan2": (2, 2), "log": (1, 2)}
_CONSTANTS = {"pi": sp.pi}


@dataclass(frozen=True)
class Namespace:
    """The names a claim's formulas may use, and their symbols."""

    symbols: tuple[sp.Symbol, ...]

    def lookup(self) -> dict[str, sp.Basic]:
        """Identifier (with primes as ``__pN``) -> symbol, for every spelling of every symbol."""
        table: dict[str, sp.Basic] = {}
        for s in self.symbols:
            a = alias(s.name)
            for key in {a, a.replace("'", "p"), s.name}:
                table[_unprime(key)] = s
        return table


def _digits(n: int) -> int:
    """Decimal digits of ``n`` (within one, without converting it to text)."""
    return int(abs(n).bit_length() * 0.30103) + 1


class _Refused(Exception):
    """A value a formula may not compute (a limit of :data:`LIMITS` exceeded, an infinity): the message says which."""


def _check_number(v: sp.Basic) -> None:
    if v in (sp.oo, -sp.oo, sp.zoo, sp.nan):
        raise _Refused("the value is infinite or undefined (a division by zero?)")
    if isinstance(v, sp.Rational) and max(_digits(v.p), _digits(v.q)) > MAX_DIGITS:
        raise _Refused(f"formula too large: a number with more than {MAX_DIGITS} digits (limit 'digits')")


def _check_result(v) -> None:
    """Bound the numbers and exponents of a freshly computed value (and of the terms SymPy merged into it)."""
    items = list(v) if isinstance(v, sp.MatrixBase) else [v]
    for e in items:
        for x in (e, *(e.args if isinstance(e, (sp.Mul, sp.Pow)) else ())):  # a Mul merges powers, a Pow folds them
            _check_number(x)
            if isinstance(x, sp.Pow) and isinstance(x.exp, sp.Rational) and max(abs(x.exp.p), x.exp.q) > MAX_EXPONENT:
                raise _Refused(f"formula too large: an exponent beyond ±{MAX_EXPONENT} (limit 'exponent'): {x.exp}")


def power(base, exp):
    """``base ** exp`` once the limits allow it: a numeric exponent within ±MAX_EXPONENT, a numeric
    result within MAX_DIGITS digits (checked before SymPy computes it, so ``10^(10^10)`` costs nothing)."""
    if isinstance(exp, sp.Number):
        if isinstance(exp, sp.Rational):
            size = max(abs(exp.p), exp.q)
        else:
            size = abs(float(exp)) if exp.is_finite else math.inf
        if size > MAX_EXPONENT:
            raise _Refused(f"formula too large: an exponent beyond ±{MAX_EXPONENT} (limit 'exponent'): {exp}")
        if isinstance(base, sp.Rational) and isinstance(exp, sp.Integer) and base != 0:
            if abs(int(exp)) * max(math.log10(abs(base.p)), math.log10(base.q)) + 1 > MAX_DIGITS:
                raise _Refused(f"formula too large: a number with more than {MAX_DIGITS} digits (limit 'digits')")
    return _real(base ** exp)


def _real(v):
    """``v``, unless it holds the imaginary unit (a power or function of a negative number: ``sqrt(-1)``, ``log(-2)``)."""
    if isinstance(v, sp.Basic) and v.has(sp.I):
        raise _Refused("the value is not real (a root or logarithm of a negative number?)")
    return v


_OPS = {ast.Add: (lambda a, b: a + b, "+"), ast.Sub: (lambda a, b: a - b, "-"), ast.Mult: (lambda a, b: a * b, "*"),
        ast.Div: (lambda a, b: a / b, "/"), ast.Pow: (power, "^")}
_CHAINED = (ast.Add, ast.Sub, ast.Mult, ast.Div)  # left-associative: a chain of them adds no depth


def _is_matrix(x) -> bool:
    return isinstance(x, (sp.MatrixBase, sp.MatrixExpr))


def _as_expr(x):
    """``x`` as an operand of a matrix expression (an explicit matrix made immutable)."""
    return sp.ImmutableMatrix(x) if isinstance(x, sp.MatrixBase) else x


def _terms(x, kind) -> tuple:
    """The operands of ``x`` as an unevaluated ``kind`` (MatMul or MatAdd) takes them (flattened)."""
    x = _as_expr(x)
    return x.args if isinstance(x, kind) else (x,)


def _mat_pow(a, b):
    if not isinstance(b, sp.Integer):
        raise TypeError("a matrix power needs an integer exponent")
    return sp.MatPow(_as_expr(a), b)


def _mat_div(a, b):
    if _is_matrix(b):
        raise TypeError("a division by a matrix")
    return sp.MatMul(*_terms(a, sp.MatMul), 1 / b, evaluate=False)


def _keeping_matrices(kind, op):
    """The plain syntax's operator ``kind``; on a matrix operand, the unevaluated matrix expression ``op``."""
    scalar, symbol = _OPS[kind]

    def apply(a, b):
        return op(a, b) if _is_matrix(a) or _is_matrix(b) else scalar(a, b)
    return apply, symbol


#: the operators of the reading that keeps matrix arithmetic unevaluated (``parse(..., unexpanded=True)``)
_UNEXPANDED_OPS = {
    ast.Add: _keeping_matrices(ast.Add, lambda a, b: sp.MatAdd(*_terms(a, sp.MatAdd), *_terms(b, sp.MatAdd),
                                                              evaluate=False)),
    ast.Sub: _keeping_matrices(ast.Sub, lambda a, b: sp.MatAdd(*_terms(a, sp.MatAdd), sp.MatMul(
        -1, *_terms(b, sp.MatMul), evaluate=False), evaluate=False)),
    ast.Mult: _keeping_matrices(ast.Mult, lambda a, b: sp.MatMul(*_terms(a, sp.MatMul), *_terms(b, sp.MatMul),
                                                                evaluate=False)),
    ast.Div: _keeping_matrices(ast.Div, _mat_div),
    ast.Pow: _keeping_matrices(ast.Pow, _mat_pow),
}
_KINDS = {ast.Attribute: "attribute access ('.')", ast.Subscript: "subscripts ('[...]')", ast.Lambda: "lambda",
          ast.Dict: "braces", ast.Set: "braces", ast.Starred: "'*' unpacking", ast.IfExp: "if/else",
          ast.BoolOp: "and/or", ast.NamedExpr: "':='", ast.JoinedStr: "strings", ast.List: "a list outside Matrix(...)",
          ast.Tuple: "a tuple (a comma outside a call)", ast.ListComp: "comprehensions", ast.SetComp: "comprehensions",
          ast.DictComp: "comprehensions", ast.GeneratorExp: "comprehensions", ast.Await: "await", ast.Yield: "yield",
          ast.YieldFrom: "yield", ast.Slice: "slices", ast.FormattedValue: "strings"}
_NUMBER = re.compile(r"(\d+)|(\d*\.\d*(?:[eE][+-]?\d+)?|\d+[eE][+-]?\d+)")


class _Side:
    """One side of one statement: the Python text made from ``full[start:end]`` and where each character came from."""

    def __init__(self, full: str, start: int, end: int):
        self.full = full
        raw = full[start:end]
        lead = len(raw) - len(raw.lstrip())
        out: list[tuple[str, int]] = []
        i = start + lead
        while i < end:
            c = full[i]
            if c in _SUPERSCRIPT:
                m = _SUPER_RUN.match(full, i, end)
                if not m or (m.end() < end and full[m.end()] in _SUPERSCRIPT):
                    raise FormulaError("a superscript exponent is digits with an optional leading minus (x², x⁻¹)",
                                       full, m.end() if m else i)
                out += [(ch, i) for ch in "**"] + [(_SUPERSCRIPT[full[k]], k) for k in range(i, m.end())]
                i = m.end()
                continue
            out += [(ch, i) for ch in TYPOGRAPHIC.get(c, " " if c in "\t\r\n" else c)]
            i += 1
        text = "".join(ch for ch, _ in out)
        origin = [o for _, o in out]
        src, self.origin = [], []  # primes and '^' rewritten, keeping each character's origin
        pos = 0
        for m in _PRIMED.finditer(text):
            src.append(text[pos:m.end(1)])
            self.origin += origin[pos:m.end(1)]
            mark = f"__p{len(m.group(2))}"
            src.append(mark)
            self.origin += [origin[m.start(2)]] * len(mark)
            pos = m.end()
        src.append(text[pos:])
        self.origin += origin[pos:]
        self.src = "".join(src)
        self.src, self.origin = self._xor(self.src, self.origin)
        self.origin.append(end)

    @staticmethod
    def _xor(src: str, origin: list[int]) -> tuple[str, list[int]]:
        out, orig = [], []
        for ch, o in zip(src, origin):
            out.append("**" if ch == "^" else ch)
            orig += [o] * (2 if ch == "^" else 1)
        return "".join(out), orig

    def at(self, col: int) -> int:
        """Position in the user's text of column ``col`` of the Python text."""
        return self.origin[min(max(col, 0), len(self.origin) - 1)]


class _Reader:
    """Builds SymPy values from a syntax tree, admitting only the plain syntax."""

    def __init__(self, table: dict[str, sp.Basic], side: _Side, nodes: list[int], ops: dict = _OPS):
        self.table, self.side, self.nodes = table, side, nodes  # nodes: [syntax nodes read so far] of the formula
        self.ops = ops

    def fail(self, message: str, node: ast.AST | int) -> FormulaError:
        col = node if isinstance(node, int) else node.col_offset
        return FormulaError(message, self.side.full, self.side.at(col))

    def read(self) -> sp.Basic:
        src = self.side.src
        if not src.strip():
            raise self.fail("an empty side of an equation", 0)
        try:
            tree = ast.parse(src, mode="eval")
        except (RecursionError, MemoryError):  # Python's parser gives up on very deep nesting
            raise FormulaError(f"formula too large: nested more than {MAX_DEPTH} levels deep (limit 'depth')") from None
        except SyntaxError as exc:
            if not exc.offset:  # Python's mark for input that ends too early
                raise self.fail("syntax error: the expression is incomplete", len(src.rstrip())) from None
            col = exc.offset - 1
            if exc.msg.endswith("was never closed"):
                raise self.fail(f"syntax error: {exc.msg}", col) from None
            raise self.fail("syntax error", min(col, len(src.rstrip()))) from None
        stack, count = [(tree.body, 1)], 0
        while stack:  # size and depth, counted before anything is computed
            node, depth = stack.pop()
            count += 1
            if depth > MAX_DEPTH:
                raise self.fail(f"formula too large: nested more than {MAX_DEPTH} levels deep (limit 'depth')", node)
            chained = isinstance(node, ast.BinOp) and isinstance(node.op, _CHAINED)
            stack += [(c, depth + (not (chained and c is node.left)))
                      for c in ast.iter_child_nodes(node) if isinstance(c, ast.expr)]
        self.nodes[0] += count
        if self.nodes[0] > MAX_NODES:
            raise FormulaError(f"formula too large: more than {MAX_NODES} syntax nodes (limit 'nodes')")
        return self.value(tree.body)

    def value(self, node: ast.AST) -> sp.Basic:
        if isinstance(node, ast.Constant):
            return self.number(node)
        if isinstance(node, ast.Name):
            return self.name(node)
        if isinstance(node, ast.BinOp):
            chain = []  # a left-associative chain (a + b - c ...) is read in a loop, not by recursion
            while isinstance(node, ast.BinOp) and (not chain or isinstance(node.op, _CHAINED)):
                if type(node.op) not in self.ops:
                    raise self.fail("operator not in the plain syntax (only + - * / ^)", self.operator(node))
                chain.append(node)
                node = node.left
            acc = self.value(node)
            for n in reversed(chain):
                fn, sym = self.ops[type(n.op)]
                left, right = acc, self.value(n.right)
                acc = self.compute(lambda: fn(left, right), self.operator(n), f"'{sym}'")
            return acc
        if isinstance(node, ast.UnaryOp):
            if not isinstance(node.op, (ast.USub, ast.UAdd)):
                raise self.fail("operator not in the plain syntax (only + - * / ^)", node)
            v = self.value(node.operand)
            return self.compute(lambda: -v if isinstance(node.op, ast.USub) else +v, node, "the sign")
        if isinstance(node, ast.Call):
            return self.call(node)
        if isinstance(node, ast.Compare):
            op = self.operator(node)
            if isinstance(node.ops[0], ast.Eq):
                raise self.fail("'==' is a comparison: an equation has a single '='", op)
            raise self.fail("comparisons (<, >, <=, >=, !=) are not formulas eqaudit checks", op)
        kind = _KINDS.get(type(node), type(node).__name__)
        raise self.fail(f"{kind} is not part of the plain syntax", node)

    def operator(self, node: ast.BinOp | ast.Compare) -> int:
        """Column of the operator after the left operand."""
        left = node.left
        col = left.end_col_offset
        src = self.side.src
        while col < len(src) and src[col] in " )":
            col += 1
        return col

    def compute(self, fn, node, what: str):
        try:
            v = fn()
            _check_result(v)
            return v
        except _Refused as exc:
            raise self.fail(str(exc), node) from None
        except (TypeError, ValueError, ArithmeticError, AttributeError, NotImplementedError) as exc:
            raise self.fail(f"cannot compute {what} here: {exc}", node) from None

    def number(self, node: ast.Constant) -> sp.Number:
        text = self.side.src[node.col_offset:node.end_col_offset]
        m = _NUMBER.fullmatch(text)
        if not isinstance(node.value, (int, float)) or isinstance(node.value, bool) or not m:
            what = "strings" if isinstance(node.value, (str, bytes)) else f"'{text}'"
            raise self.fail(f"{what} not in the plain syntax (numbers are decimal: 3, 0.25, 1e-3)", node)
        if sum(ch.isdigit() for ch in text) > MAX_LITERAL_DIGITS:
            raise self.fail(f"formula too large: a number of more than {MAX_LITERAL_DIGITS} digits (limit 'literal')",
                            node)
        return sp.Integer(text) if m.group(1) else sp.Float(text)

    def name(self, node: ast.Name) -> sp.Basic:
        if node.id in self.table:
            return self.table[node.id]
        if node.id in _CONSTANTS:
            return _CONSTANTS[node.id]
        if node.id in FUNCTIONS or node.id == "Matrix":
            raise self.fail(f"'{node.id}' is a function: write {node.id}(...)", node)
        pretty = _pretty(node.id)
        names = sorted({alias(s.name) for s in self.table.values()})
        close = difflib.get_close_matches(pretty, names, n=3, cutoff=0.4)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise self.fail(f"unknown name '{pretty}'{hint}", node)

    def call(self, node: ast.Call) -> sp.Basic:
        fname = node.func.id if isinstance(node.func, ast.Name) else None
        if fname not in FUNCTIONS and fname != "Matrix":
            if fname is None:
                raise self.fail("only the listed functions can be called (see README)", node)
            raise self.fail(f"'{_pretty(fname)}' is not a function of the plain syntax "
                            f"({', '.join(sorted(FUNCTIONS))}, Matrix)", node)
        if node.keywords:  # only ** can get here: a keyword's '=' splits the statement first
            raise self.fail(f"{fname}() takes no keyword arguments", node.keywords[0].value)
        if fname == "Matrix":
            return self.matrix(node)
        lo, hi = _ARITY.get(fname, (1, 1))
        if not lo <= len(node.args) <= hi:
            n = f"{lo}" if lo == hi else f"{lo} or {hi}"
            raise self.fail(f"{fname}() takes {n} argument{'s' * (hi > 1)}, not {len(node.args)}", node)
        args = [self.value(a) for a in node.args]
        for a, v in zip(node.args, args):
            if isinstance(v, sp.MatrixBase):
                raise self.fail(f"{fname}() of a matrix", a)
        return self.compute(lambda: _real(FUNCTIONS[fname](*args)), node, f"{fname}()")

    def matrix(self, node: ast.Call) -> sp.Matrix:
        if len(node.args) != 1 or not isinstance(node.args[0], ast.List) or not node.args[0].elts:
            raise self.fail("write a matrix as Matrix([[a, b], [c, d]]) or a column as Matrix([a, b])", node)
        rows = node.args[0].elts
        if all(isinstance(r, ast.List) for r in rows):
            if len({len(r.elts) for r in rows}) != 1 or not rows[0].elts:
                raise self.fail("the rows of a matrix must have the same, non-zero length", node.args[0])
            cells = [[self.value(c) for c in r.elts] for r in rows]
        else:
            cells = [self.value(c) for c in rows]  # a column, or matrices stacked
        return self.compute(lambda: sp.Matrix(cells), node, "Matrix()")


_DEFINED = re.compile(r"\s*([A-Za-z][A-Za-z0-9_]*'*)\s*")
_LATEX = re.compile(r"\\[A-Za-z]")


def is_latex(text: str) -> bool:
    """Whether ``text`` is read as LaTeX: it contains a LaTeX command (a backslash and a letter)."""
    return bool(_LATEX.search(text))


def has_equation(text: str) -> bool:
    """Whether the first statement of a plain formula has an ``=`` (else it reads ``expr = 0``)."""
    return bool(re.search(r"(?<![<>!=])=(?!=)", text.split(";")[0]))


def _ascii(text: str) -> str:
    """``text`` with the typographic characters mapped, after checking every character is admitted."""
    if len(text) > MAX_LENGTH:
        raise FormulaError(f"formula too large: more than {MAX_LENGTH} characters (limit 'length')")
    for i, c in enumerate(text):
        if c == "\\":
            raise FormulaError("a backslash outside a LaTeX command: the plain syntax has none (text with a command "
                               "such as \\frac is read as LaTeX)", text, i)
        if (c.isascii() and (c.isprintable() or c in "\t\r\n")) or c in TYPOGRAPHIC or c in _SUPERSCRIPT:
            continue
        name = unicodedata.name(c, "")
        raise FormulaError(f"character {c!r} (U+{ord(c):04X}{' ' + name if name else ''}) is not part of the plain "
                           "syntax", text, i)
    return "".join(TYPOGRAPHIC.get(c, _SUPERSCRIPT.get(c, c)) for c in text)


def parse(text: str, namespace: Namespace, bare: bool = True, unexpanded: bool = False) -> list[sp.Eq]:
    """Parse ``lhs = rhs; name = definition; ...`` into equations.

    The first statement is the claim; each later one, ``name = ...``, defines an auxiliary
    name (a new name is allowed on the left of a definition).  A first statement without
    ``=`` is read as ``expr = 0`` when ``bare`` (a claim whose own transcription is a bare
    expression), else it is an error.  Text with a LaTeX command goes to :func:`parse_latex_statement`.
    With ``unexpanded`` (for display only) products, sums, quotients and powers of matrices stay
    unevaluated matrix expressions, as the text writes them.
    """
    if not text or not text.strip():
        raise FormulaError("empty formula", text, 0)
    if is_latex(text):
        return [_user_latex(text, namespace)]
    _ascii(text)
    table = namespace.lookup()
    parts, offset = [], 0
    for chunk in text.split(";"):
        parts.append((offset, offset + len(chunk)))
        offset += len(chunk) + 1
    for start, end in parts[1:]:
        lhs = text[start:end].split("=")[0]
        m = _DEFINED.fullmatch(_ascii(lhs))
        if "=" not in text[start:end] or not m:
            raise FormulaError("a definition after ';' is 'name = expression'", text, start + len(lhs) - len(lhs.lstrip()))
        name = m.group(1)
        table.setdefault(_unprime(name), sp.Symbol(name, real=True))
    out, nodes = [], [0]
    for k, (start, end) in enumerate(parts):
        chunk = text[start:end]
        if not chunk.strip():
            raise FormulaError("empty statement", text, start)
        eqs = [m.start() for m in re.finditer(r"(?<![<>!=])=(?!=)", chunk)]
        if len(eqs) > 1:
            raise FormulaError("more than one '=' in a statement", text, start + eqs[1])
        ops = _UNEXPANDED_OPS if unexpanded else _OPS
        if eqs:
            lhs = _Reader(table, _Side(text, start, start + eqs[0]), nodes, ops).read()
            rhs = _Reader(table, _Side(text, start + eqs[0] + 1, end), nodes, ops).read()
        else:
            lhs, rhs = _Reader(table, _Side(text, start, end), nodes, ops).read(), sp.Integer(0)
            if k == 0 and not bare:
                raise FormulaError("the formula needs '=': write 'lhs = rhs' (this claim is an equation)", text,
                                   start + len(chunk.rstrip()))
        eq = sp.Eq(lhs, rhs, evaluate=False) if unexpanded and (_is_matrix(lhs) or _is_matrix(rhs)) else \
            _equation(lhs, rhs, text, start)
        if k and _is_matrix(eq.lhs):
            raise FormulaError("a definition after ';' names a number, not a matrix", text, start)
        out.append(eq)
    return out


def _shape(eq: sp.Eq) -> str:
    return f"a {eq.lhs.shape[0]}×{eq.lhs.shape[1]} matrix equation" if isinstance(eq.lhs, sp.MatrixBase) \
        else "a scalar equation"


def parse_like(text: str, namespace: Namespace, like: str | None) -> list[sp.Eq]:
    """A user's ``text`` for the claim transcribed as ``like``: it needs ``=`` if ``like`` has one, and its
    statement has the same shape (scalar, or a matrix of the same size)."""
    eqs = parse(text, namespace, bare=like is None or not has_equation(like))
    if like is not None:
        want, got = _shape(parse(like, namespace)[0]), _shape(eqs[0])
        if want != got:
            raise FormulaError(f"the claim is {want}; this formula is {got}", text, 0)
    return eqs


def _equation(lhs, rhs, text: str, start: int) -> sp.Eq:
    if isinstance(lhs, sp.MatrixBase) or isinstance(rhs, sp.MatrixBase):
        shape = (lhs if isinstance(lhs, sp.MatrixBase) else rhs).shape
        lhs, rhs = (m if isinstance(m, sp.MatrixBase) else m * sp.ones(*shape) for m in (lhs, rhs))
        if lhs.shape != rhs.shape:
            raise FormulaError(f"the two sides have shapes {lhs.shape} and {rhs.shape}", text, start)
        return sp.Eq(sp.ImmutableMatrix(lhs), sp.ImmutableMatrix(rhs), evaluate=False)
    return sp.Eq(lhs, rhs, evaluate=False)


def _latex_to_symbols(expr: sp.Basic, namespace: Namespace) -> sp.Basic:
    """Rename the LaTeX parser's symbols (``a_{1}``, ``a'_{1}``) to the namespace's."""
    by_alias = {alias(s.name): s for s in namespace.symbols}
    repl = {}
    for s in expr.free_symbols:
        key = alias(s.name)
        if key in by_alias:
            repl[s] = by_alias[key]
    return expr.xreplace(repl)


def _latex_error(exc: Exception, latex: str) -> FormulaError:
    """The LaTeX parser's message, with its column when it marks one (``~~~^`` under the text)."""
    lines = str(exc).strip().splitlines()
    marker = next((ln for ln in lines[1:] if ln.endswith("^") and set(ln) <= {"~", "^", " "}), None)
    pos = len(marker) - 1 if marker is not None and len(marker) <= len(latex) + 1 else None
    return FormulaError(f"LaTeX parser: {lines[0] if lines else type(exc).__name__}", latex, pos)


def _two_stage(latex: str):
    """SymPy's ``parse_latex`` in ANTLR's two-stage mode, first stage: SLL prediction (several
    times faster than the LL prediction SymPy uses).  A parse by SLL that reads the whole text
    without a syntax error is the tree LL gives; otherwise (None) SymPy's own call decides, with
    its errors and messages."""
    try:
        import antlr4
        from antlr4.atn.PredictionMode import PredictionMode
        from sympy.parsing.latex import _parse_latex_antlr as impl
        text = latex.strip()
        listener = impl.MathErrorListener(text)
        lexer = impl.LaTeXLexer(antlr4.InputStream(text))
        lexer.removeErrorListeners()
        lexer.addErrorListener(listener)
        parser = impl.LaTeXParser(antlr4.CommonTokenStream(lexer))
        parser.removeErrorListeners()
        parser.addErrorListener(listener)
        parser._interp.predictionMode = PredictionMode.SLL
        relation = parser.math().relation()
        if relation.start.start == 0 and relation.stop.stop == len(text) - 1:
            return impl.convert_relation(relation)
    except Exception:  # a syntax error, a construct the converter rejects, another SymPy: the second stage decides
        pass
    return None


def parse_latex_statement(latex: str, namespace: Namespace, strict: bool = False) -> sp.Eq:
    """Parse one printed LaTeX statement with SymPy's LaTeX parser (ANTLR backend).

    With ``strict`` the whole text must parse (the parser otherwise stops quietly where it
    gets lost, e.g. ``x = a +* b`` reads ``x = a``).
    """
    try:
        from sympy.parsing.latex import parse_latex
    except ImportError as exc:  # pragma: no cover - depends on the install
        raise FormulaError(f"SymPy's LaTeX parser is unavailable: {exc}") from None
    try:
        expr = _two_stage(latex)
        if expr is None:
            expr = parse_latex(latex)
            if strict:
                parse_latex(latex, strict=True)
    except Exception as exc:  # the parser raises its own LaTeXParsingError, or ImportError for antlr
        if strict and str(exc).strip() == "Invalid LaTeX":
            raise FormulaError("LaTeX parser: the text does not parse as a whole (it stops before the end)",
                               latex, None) from None
        raise _latex_error(exc, latex) from None
    if not isinstance(expr, sp.Eq):
        expr = sp.Eq(expr, 0, evaluate=False)
    return sp.Eq(_latex_to_symbols(expr.lhs, namespace), _latex_to_symbols(expr.rhs, namespace), evaluate=False)


_LATEX_FUNCS = {sp.Add, sp.Mul, sp.Pow, sp.Eq, *(f for f in FUNCTIONS.values() if isinstance(f, type))}


def _rebuild(expr: sp.Basic, text: str, names: dict) -> sp.Basic:
    """``expr`` rebuilt bottom-up under the limits, with only the plain syntax's functions and ``names``."""
    if isinstance(expr, sp.Symbol):
        if expr.name == "pi" and expr not in names:  # the LaTeX parser reads \pi as a symbol
            return sp.pi
        if expr not in names:
            near = difflib.get_close_matches(alias(expr.name), sorted(names.values()), n=3, cutoff=0.4)
            hint = f"; did you mean {', '.join(near)}?" if near else ""
            spelled = re.escape(expr.name.split("_")[0].lstrip("\\"))
            m = re.search(r"\\?" + spelled, text)
            raise FormulaError(f"unknown name '{alias(expr.name)}'{hint}", text, m.start() if m else None)
        return expr
    if expr.func not in _LATEX_FUNCS and not isinstance(expr, sp.Number) and expr not in (sp.pi, sp.zoo):
        raise FormulaError(f"LaTeX: {expr.func.__name__} is not part of what a formula may use", text, None)
    try:
        if not expr.args:  # a number, or pi
            _check_number(expr)
            return expr
        args = [_rebuild(a, text, names) for a in expr.args]
        if expr.func is sp.Pow:
            return power(*args)
        v = expr.func(*args, evaluate=False) if expr.func is sp.Eq else _real(expr.func(*args))
        _check_result(v)
        return v
    except _Refused as exc:
        raise FormulaError(str(exc), text, None) from None


def _user_latex(text: str, namespace: Namespace) -> sp.Eq:
    """A user's LaTeX formula: the whole text parses, within the limits, naming only the claim's symbols."""
    if len(text) > MAX_LENGTH:
        raise FormulaError(f"formula too large: more than {MAX_LENGTH} characters (limit 'length')")
    eq = parse_latex_statement(text, namespace, strict=True)
    names = {s: alias(s.name) for s in namespace.symbols}
    return _rebuild(eq, text, names)
