"""SymPy expressions -> C99 and NumPy statements, with common subexpressions shared.

A :class:`Step` is one named group of assignments taken from one derivation function;
a solver's generated body is a sequence of steps, later steps using earlier names.
Printing is deterministic: canonical CSE order, fixed temporary names, no stamps.
"""
from __future__ import annotations

import ast
from dataclasses import dataclass

import sympy as sp
from sympy.codegen.rewriting import create_expand_pow_optimization
from sympy.printing.c import C99CodePrinter
from sympy.printing.numpy import NumPyPrinter

_expand_pow = create_expand_pow_optimization(4)


@dataclass(frozen=True)
class Step:
    """Assignments ``names[i] = exprs[i]`` from the derivation function ``source``.

    The expressions are in code symbols (plain identifiers, see :func:`code_symbols`).
    """

    source: str
    names: tuple[str, ...]
    exprs: tuple[sp.Expr, ...]


def code_symbols(mapping: dict[sp.Symbol, str]) -> dict[sp.Symbol, sp.Symbol]:
    """Derivation symbol -> real symbol named by a C/Python identifier."""
    return {s: sp.Symbol(name, real=True) for s, name in mapping.items()}


def step(source: str, names, exprs, rename: dict[sp.Symbol, str]) -> Step:
    """A step with the derivation's symbols renamed to identifiers; fails on a stray symbol."""
    subs = code_symbols(rename)
    known = set(subs.values()) | {RTOL}
    out = []
    for name, e in zip(names, exprs, strict=True):
        e = sp.sympify(e).xreplace(subs)
        stray = {s for s in e.free_symbols if s not in known}
        if stray:
            raise ValueError(f"{source}: {name} uses symbols with no code name: {sorted(map(str, stray))}")
        out.append(e)
    return Step(source, tuple(names), tuple(out))


def magnitude(expr: sp.Expr) -> sp.Expr:
    """Sum of the absolute values of the terms of the expanded polynomial ``expr``.

    ``|expr| <= rtol * magnitude(expr)`` says that ``expr`` vanishes to working precision
    (the cancellation it suffers is measured against its own terms).
    """
    return sp.Add(*[sp.Abs(t) for t in sp.Add.make_args(sp.expand(expr))])


class _C(C99CodePrinter):
    def _print_Abs(self, expr):
        return f"fabs({self._print(expr.args[0])})"


class _Py(NumPyPrinter):
    def __init__(self):
        super().__init__({"fully_qualified_modules": True, "allow_unknown_functions": False})


def _cse(st: Step, tag: str):
    temps = sp.numbered_symbols(f"{tag}_", real=True)
    return sp.cse(list(st.exprs), symbols=temps, order="canonical")


def c_lines(st: Step, tag: str) -> list[str]:
    """C99 statements: ``const double`` temporaries, then the named results."""
    p = _C()
    repl, red = _cse(st, tag)
    lines = [f"/* {st.source} */"]
    lines += [f"const double {s} = {p.doprint(_expand_pow(e))};" for s, e in repl]
    lines += [f"const double {n} = {p.doprint(_expand_pow(e))};" for n, e in zip(st.names, red)]
    return lines


def numpy_lines(st: Step, tag: str) -> list[str]:
    """NumPy statements (element-wise over any batch shape)."""
    p = _Py()
    repl, red = _cse(st, tag)
    lines = [f"# {st.source}"]
    lines += [f"{s} = {p.doprint(e)}" for s, e in repl]
    lines += [f"{n} = {p.doprint(e)}" for n, e in zip(st.names, red)]
    return lines


_UFUNCS = {ast.Add: "add", ast.Sub: "subtract", ast.Mult: "multiply", ast.Div: "divide", ast.Pow: "power",
           ast.USub: "negative"}
_POWERS = {-1.0: "reciprocal", 0.5: "sqrt", 2.0: "square"}   # NumPy's own x ** c for these c


def numpy_inplace_lines(st: Step, tag: str, targets: dict[str, str], like: str) -> list[str]:
    """numpy_lines' operations, in their order (Python's, left to right), each written out= into a
    row of one scratch array ``{tag}_rows`` (a row reused once its value is dead) and each named
    result into its target row (``targets``: name -> an array expression the caller holds, e.g.
    ``first[0]``): no array allocated per operation.  ``like`` names an input array of the
    batch's shape."""
    p = _Py()
    repl, red = _cse(st, tag)
    assigns = [(str(s), p.doprint(e)) for s, e in repl] + [(n, p.doprint(e)) for n, e in zip(st.names, red)]
    ops = []   # (value, function, operands): a value is a name or an intermediate's index

    def constant(node):
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            c = constant(node.operand)
            return None if c is None else -c
        return float(node.value) if isinstance(node, ast.Constant) else None

    def flatten(node):
        if constant(node) is not None:
            return repr(constant(node))
        if isinstance(node, ast.Name):
            return node.id
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow) and constant(node.right) in _POWERS:
            args, fn = [flatten(node.left)], _POWERS[constant(node.right)]
        elif isinstance(node, ast.BinOp):
            args, fn = [flatten(node.left), flatten(node.right)], _UFUNCS[type(node.op)]
        elif isinstance(node, ast.UnaryOp):
            args, fn = [flatten(node.operand)], _UFUNCS[type(node.op)]
        elif isinstance(node, ast.Call) and ast.unparse(node.func).startswith("numpy."):
            args, fn = [flatten(a) for a in node.args], ast.unparse(node.func)[len("numpy."):]
        else:
            raise ValueError(f"{st.source}: no in-place form for {ast.unparse(node)}")
        ops.append([len(ops), fn, args])
        return len(ops) - 1

    notes = {}   # the first operation of an assignment of several -> the assignment, as a comment
    for name, text in assigns:
        first = len(ops)
        if not isinstance(flatten(ast.parse(text, mode="eval").body), int):
            raise ValueError(f"{st.source}: {name} = {text} is not an operation")
        ops[-1][0] = name
        if len(ops) - first > 1:
            notes[first] = f"# {name} = {text}"
    last = {}
    for i, (_, _, args) in enumerate(ops):
        last.update((a, i) for a in args)
    row, free, where, lines = {}, [], {}, [f"# {st.source}, in place"]
    count = 0
    for i, (value, fn, args) in enumerate(ops):
        for a in dict.fromkeys(args):   # a row whose value dies here takes the result
            if a in row and last[a] == i:
                free.append(row.pop(a))
        if value in targets:
            out = targets[value]
        else:
            free.sort()
            row[value] = free.pop(0) if free else count
            count = max(count, row[value] + 1)
            out = f"{tag}_rows[{row[value]}]"
        where[value] = value if isinstance(value, str) and value not in targets else out
        call = f"numpy.{fn}({', '.join(where.get(a, a) for a in args)}, out={out})"
        if i in notes:
            lines.append(notes[i])
        lines.append(f"{value} = {call}" if isinstance(value, str) and value not in targets else call)
    lines.insert(1, f"{tag}_rows = numpy.empty(({count},) + {like}.shape)")
    return lines


RTOL = sp.Symbol("EQ_DEGENERATE_RTOL", positive=True)
"""The degeneracy tolerance, printed by name (defined in the C header and the NumPy module)."""


def nonzero_denominators(exprs) -> sp.Boolean:
    """True where every denominator of ``exprs`` is non-zero to working precision:
    ``|den| > EQ_DEGENERATE_RTOL * magnitude(den)`` for each distinct non-constant denominator."""
    dens = []
    for e in exprs:
        for den in sp.Mul.make_args(sp.denom(sp.together(e))):
            base = den.base if den.is_Pow else den
            if not base.is_number and base not in dens:
                dens.append(base)
    return sp.And(*[sp.Abs(d) > RTOL * magnitude(d) for d in sorted(dens, key=sp.default_sort_key)])
