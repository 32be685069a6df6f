"""The repair search's screen: an edited statement's values at one point, without building it.

Most edits (:class:`eqaudit.repair.Edit`) replace one node of the main equation below ancestors
that are sums, products, powers or a matrix.  Their value at the screening point is the new
node's value carried up through those ancestors, whose other children keep the values they have
in the statement edited (one node memo per point, as in :func:`eqaudit.numeric.evaluate`), so
the thousands of edited trees are built only when they pass the screen.  The sides' values are
those the whole edited tree evaluates to, bit for bit (a derived quantity is compared with their
difference, as :func:`eqaudit.compare.pairs` does).  Any other edit (in a definition, a swap
everywhere, below a function) is built and evaluated whole.
"""
from __future__ import annotations

import sympy as sp

from . import compare
from .claim import Target
from .numeric import FLOAT, Arithmetic, NotReal, add, evaluate, mul, power
from .repair import Edit
from .statement import Statement

UNDEFINED = "undefined"  # the values of an edit that is not defined at the point
_ERRORS = (NotReal, ZeroDivisionError, ValueError, KeyError, OverflowError)


class Screen:
    """(model, published) values (:func:`eqaudit.compare.values_at`) of the edits of ``statement``
    as ``target``'s published text at ``point``, in ``arith`` (floating point by default)."""

    def __init__(self, statement: Statement, target: Target, point: dict, arith: Arithmetic = FLOAT):
        self.statement, self.target, self.point, self.arith = statement, target, point, arith
        self.memo: dict = {}
        self.sides = {"lhs": statement.main.lhs, "rhs": statement.main.rhs}
        self.entries = {k: list(v) if isinstance(v, sp.MatrixBase) else [v] for k, v in self.sides.items()}
        try:
            self.pt = statement.with_definitions(point, arith)
            self.model = self._model(self.pt, self.memo, len(statement.pairs()))
        except _ERRORS:
            self.pt = None
        else:
            self.kept = {k: [self._kept(e) for e in v] for k, v in self.entries.items()}

    def _model(self, pt: dict, memo: dict, n: int) -> list | None:
        """The derived quantity's values at ``pt`` (None for a derived equation)."""
        if not compare.derived_is_quantity(self.target):
            return None
        return [evaluate(d, pt, self.arith, memo) for d in compare.derived_entries(self.target, n)]

    def values(self, edit: Edit):
        """The (model, published) values of the edited statement at the point, or :data:`UNDEFINED`."""
        return self._fast(edit) if self._carries(edit) else self._whole(edit.statement)

    def _carries(self, edit: Edit) -> bool:
        """Whether ``edit`` replaces one node of the main equation below sums, products and powers."""
        if edit.site is None or edit.base is not self.statement or self.pt is None or edit.site[0] != 0:
            return False
        _, side, path, new = edit.site
        node = self.sides[side]
        if isinstance(node, sp.MatrixBase):
            if not path or isinstance(new, sp.MatrixBase):
                return False
            node, path = self.entries[side][path[0]], path[1:]
        for i in path:
            if not (node.is_Add or node.is_Mul or node.is_Pow):
                return False
            node = node.args[i]
        return True

    def _value(self, expr: sp.Basic):
        return evaluate(expr, self.pt, self.arith, self.memo)

    def _kept(self, expr: sp.Basic):
        """The value of an entry of the statement edited, or the error it raises."""
        try:
            return self._value(expr)
        except _ERRORS as exc:
            return exc

    def _whole(self, statement: Statement):
        same = statement.definitions == self.statement.definitions and self.pt is not None
        try:
            pt, memo = (self.pt, self.memo) if same else (statement.with_definitions(self.point, self.arith), {})
            sides = [(evaluate(l, pt, self.arith, memo), evaluate(r, pt, self.arith, memo))
                     for l, r in statement.pairs()]
            return tuple(compare.as_pairs(sides, self.target, self.model if same else self._model(pt, memo, len(sides))))
        except _ERRORS:
            return UNDEFINED

    def _fast(self, edit: Edit):
        _, side, path, new = edit.site
        entries = self.entries[side]
        entry = 0
        if isinstance(self.sides[side], sp.MatrixBase):
            entry, path = path[0], path[1:]
        node = entries[entry]
        try:
            chain = []
            for i in path:
                chain.append((node, i))
                node = node.args[i]
            value, child = self._value(new), new
            for node, i in reversed(chain):
                values = [value if j == i else self._value(a) for j, a in enumerate(node.args)]
                if node.is_Add:
                    value = add(values, self.arith)
                elif node.is_Mul:
                    value = mul(values, self.arith)
                else:
                    value = power(values[0], child if i == 1 else node.exp, lambda: values[1])
                child = node  # a rebuilt sum, product or power: never an integer exponent
        except _ERRORS:
            return UNDEFINED
        edited = list(self.kept[side])
        edited[entry] = value
        rest = self.kept["rhs" if side == "lhs" else "lhs"]
        if any(isinstance(v, Exception) for v in edited) or any(isinstance(v, Exception) for v in rest):
            return UNDEFINED
        pairs = list(zip(edited, rest)) if side == "lhs" else list(zip(rest, edited))
        return tuple(compare.as_pairs(pairs, self.target, self.model))  # the shapes are the published ones
