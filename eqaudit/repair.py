"""The smallest-edit repair search: single edits a typesetter or transcriber makes.

Every candidate is one edit of one node of the published statement: a symbol replaced
by another of its family (same letter; other index or primes), the sign of one term
flipped, one exponent changed by ±1, one term or factor dropped, one factor (a symbol
of the statement, or 2) multiplied in or divided out.  Candidates are screened at a few
points at low precision and the survivors re-checked at every point at full precision.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Callable, Iterator

import sympy as sp

from .formula import alias
from .statement import Statement

Path = tuple[int, ...]


@dataclass(frozen=True)
class Edit:
    """One candidate: the edited statement and what was edited (rendered only when asked)."""

    template: str          # e.g. "replace {} by {}"; each {} is one of ``objects`` in LaTeX
    objects: tuple
    where: str
    statement: Statement

    @property
    def description(self) -> str:
        return self.template.format(*(f"${sp.latex(o)}$" for o in self.objects)) + self.where


def family(sym: sp.Symbol) -> str:
    """Family of a symbol: its letters without index or primes (``a'_1`` -> ``a``)."""
    return re.sub(r"[0-9']", "", alias(sym.name))


def _nodes(expr: sp.Basic, path: Path = ()) -> Iterator[tuple[Path, sp.Basic]]:
    yield path, expr
    if isinstance(expr, sp.MatrixBase):
        for i, a in enumerate(expr):
            yield from _nodes(a, path + (i,))
        return
    for i, a in enumerate(expr.args):
        yield from _nodes(a, path + (i,))


def _replace(expr: sp.Basic, path: Path, new: sp.Basic) -> sp.Basic:
    if not path:
        return new
    i = path[0]
    if isinstance(expr, sp.MatrixBase):
        flat = list(expr)
        flat[i] = _replace(flat[i], path[1:], new)
        return sp.ImmutableMatrix(expr.rows, expr.cols, flat)
    args = list(expr.args)
    args[i] = _replace(args[i], path[1:], new)
    return expr.func(*args)


def _node_edits(node: sp.Basic, parent: sp.Basic | None, pool: list[sp.Symbol]) -> Iterator[tuple[str, tuple, sp.Basic]]:
    """(template, objects, replacement) for every single edit of one node."""
    if node.is_Symbol:
        for t in pool:
            if t != node and family(t) == family(node):
                yield "replace {} by {}", (node, t), t
        if not (parent is not None and parent.is_Pow):
            yield "square {}", (node,), node ** 2
    if node.is_Pow and node.exp.is_Integer:
        for d in (1, -1):
            e = node.exp + d
            if e != 0:
                yield f"change the exponent of {{}} from {node.exp} to {e}", (node.base,), node.base ** e
    if node.is_Add:
        for i, a in enumerate(node.args):
            rest = node.args[:i] + node.args[i + 1:]
            yield "flip the sign of the term {}", (a,), sp.Add(*rest, -a)
            yield "drop the term {}", (a,), sp.Add(*rest)
        for s in pool:
            yield "add the term {}", (s,), node + s
            yield "add the term {}", (-s,), node - s
    if node.is_Mul:
        for i, a in enumerate(node.args):
            if a != -1:
                yield "drop the factor {} from {}", (a, node), sp.Mul(*(node.args[:i] + node.args[i + 1:]))
    if not node.is_Number and not isinstance(node, sp.MatrixBase):
        if parent is None or parent.is_Add or parent.is_Pow or parent.is_Function or isinstance(parent, sp.Eq):
            for s in list(pool) + [sp.Integer(2)]:
                yield "multiply {} by {}", (node, s), node * s
                yield "divide {} by {}", (node, s), node / s
            if parent is None or isinstance(parent, sp.Eq):
                yield "flip the sign of {}", (node,), -node


def candidates(statement: Statement, pool: list[sp.Symbol]) -> Iterator[Edit]:
    """Every single edit of every equation of ``statement`` (duplicates removed)."""
    seen = {tuple(statement.equations())}  # structural equality of SymPy trees (hashable), cheaper than srepr
    for k, eq in enumerate(statement.equations()):
        sides = [("rhs", eq.rhs)] + ([] if (eq.lhs.is_Symbol and k > 0) else [("lhs", eq.lhs)])
        for side, expr in sides:
            parents: dict[Path, sp.Basic] = {}
            for path, node in _nodes(expr):
                parent = parents.get(path[:-1]) if path else eq
                parents[path] = node
                for template, objects, new in _node_edits(node, parent, pool):
                    try:
                        edited = _replace(expr, path, new)
                    except (TypeError, ValueError):
                        continue
                    neq = sp.Eq(edited, eq.rhs, evaluate=False) if side == "lhs" else sp.Eq(eq.lhs, edited, evaluate=False)
                    st = statement.replace(k, neq)
                    key = tuple(st.equations())
                    if key in seen:
                        continue
                    seen.add(key)
                    where = "" if k == 0 else f" (in the definition of ${sp.latex(eq.lhs)}$)"
                    yield Edit(template, objects, where, st)


def search(statement: Statement, pool: list[sp.Symbol], agrees: Callable[[Statement, int], bool],
           limit: int = 20000) -> tuple[list[Edit], int]:
    """Edits whose statement agrees with the derivation.

    ``agrees(statement, n)`` checks a candidate: with ``n > 0`` a cheap screen at ``n``
    points, with ``n = 0`` the decisive check at every point at full precision.
    Returns the confirmed edits and the number of candidates tried.
    """
    found, tried = [], 0
    for edit in candidates(statement, pool):
        tried += 1
        if tried > limit:
            break
        if not agrees(edit.statement, 3):
            continue
        if agrees(edit.statement, 0):
            found.append(edit)
    return found, tried
