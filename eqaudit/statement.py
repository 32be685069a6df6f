"""A published statement made executable: its equations, definitions, and values at a point."""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache

import mpmath
import sympy as sp

from .numeric import MP, Arithmetic, evaluate


def _sides(eq: sp.Eq) -> list[tuple[sp.Expr, sp.Expr]]:
    lhs, rhs = eq.lhs, eq.rhs
    if isinstance(lhs, sp.MatrixBase) or isinstance(rhs, sp.MatrixBase):
        lhs, rhs = (m if isinstance(m, sp.ImmutableMatrix) else sp.ImmutableMatrix(m) for m in (lhs, rhs))
        if lhs.shape != rhs.shape:
            raise ValueError(f"the two sides have shapes {lhs.shape} and {rhs.shape}")
        return list(zip(lhs, rhs))
    return [(lhs, rhs)]


@lru_cache(maxsize=8192)
def _free(expr: sp.Basic) -> frozenset:
    """Free symbols, memoised: the repair search asks for the same definitions many times."""
    return frozenset(expr.free_symbols)


@dataclass(frozen=True)
class Statement:
    """``main`` (an ``Eq``, possibly of matrices) and the auxiliary ``definitions`` it uses."""

    main: sp.Eq
    definitions: tuple[sp.Eq, ...] = ()

    @classmethod
    def from_eqs(cls, eqs: list[sp.Eq]) -> "Statement":
        return cls(eqs[0], tuple(eqs[1:]))

    def pairs(self) -> list[tuple[sp.Expr, sp.Expr]]:
        """(left, right) expression pairs, one per scalar component of ``main``."""
        return _sides(self.main)

    def ordered_definitions(self) -> list[sp.Eq]:
        """Definitions in an order where each uses only those before it (raises on a cycle)."""
        if isinstance(self._order, ValueError):
            raise self._order
        return self._order

    @cached_property
    def _order(self) -> list[sp.Eq] | ValueError:
        pending, done, names = list(self.definitions), [], set()
        defined = {d.lhs for d in self.definitions}
        while pending:
            for d in pending:
                if not ((_free(d.rhs) & defined) - names):
                    done.append(d)
                    names.add(d.lhs)
                    pending.remove(d)
                    break
            else:
                return ValueError("the definitions refer to each other in a cycle")
        return done

    def expanded(self) -> list[tuple[sp.Expr, sp.Expr]]:
        """``pairs()`` with every definition substituted (for symbolic comparison)."""
        subs = {}
        for d in self.ordered_definitions():
            subs[d.lhs] = d.rhs.xreplace(subs)
        return [(l.xreplace(subs), r.xreplace(subs)) for l, r in self.pairs()]

    def with_definitions(self, point: dict, arith: Arithmetic = MP, cache: dict | None = None) -> dict:
        """``point`` extended by the values of the definitions, evaluated in order.

        With ``cache``, a definition's value is kept per point and per identity of the
        definition objects it depends on, so statements one edit apart reuse the rest.
        """
        pt, sig = dict(point), {}
        for d in self.ordered_definitions():
            sig[d.lhs] = (id(d),) + tuple(sig[s] for s in sorted(_free(d.rhs) & sig.keys(), key=str))
            key = (id(point), sig[d.lhs])
            if cache is not None and key in cache:
                pt[d.lhs] = cache[key]
                continue
            pt[d.lhs] = evaluate(d.rhs, pt, arith)
            if cache is not None:
                cache[key] = pt[d.lhs]
        return pt

    def values(self, point: dict, arith: Arithmetic = MP) -> list[tuple[mpmath.mpf, mpmath.mpf]]:
        """(left, right) values at ``point``."""
        pt = self.with_definitions(point, arith)
        return [(evaluate(l, pt, arith), evaluate(r, pt, arith)) for l, r in self.pairs()]

    def replace(self, index: int, eq: sp.Eq) -> "Statement":
        """A copy with equation ``index`` (0 = main) replaced."""
        eqs = [self.main, *self.definitions]
        eqs[index] = eq
        return Statement(eqs[0], tuple(eqs[1:]))

    def equations(self) -> list[sp.Eq]:
        return [self.main, *self.definitions]

    def latex(self, quantity: bool = False) -> str:
        """LaTeX of the equations; with ``quantity`` (the statement is compared with a derived quantity, its main
        equation read as ``lhs - rhs``) a main equation ``expr = 0`` is shown as the bare ``expr`` it was written as."""
        bare = quantity and all(r == 0 for _, r in self.pairs())
        parts = [sp.latex(self.main.lhs) if bare else _latex_eq(self.main)] + [_latex_eq(d) for d in self.definitions]
        return r",\quad ".join(parts)


@lru_cache(maxsize=1024)
def _latex_eq(eq: sp.Eq) -> str:
    """LaTeX of one equation, memoised (a claim's statement is printed for several fields)."""
    if eq.rhs == 0 and not isinstance(eq.lhs, sp.MatrixBase):
        return sp.latex(eq.lhs) + " = 0"
    return f"{sp.latex(eq.lhs)} = {sp.latex(eq.rhs)}"
