"""A published statement made executable: its equations, definitions, and values at a point."""
from __future__ import annotations

from dataclasses import dataclass

import mpmath
import sympy as sp

from .numeric import evaluate


def _sides(eq: sp.Eq) -> list[tuple[sp.Expr, sp.Expr]]:
    lhs, rhs = eq.lhs, eq.rhs
    if isinstance(lhs, sp.MatrixBase) or isinstance(rhs, sp.MatrixBase):
        lhs, rhs = sp.ImmutableMatrix(lhs), sp.ImmutableMatrix(rhs)
        if lhs.shape != rhs.shape:
            raise ValueError(f"the two sides have shapes {lhs.shape} and {rhs.shape}")
        return list(zip(lhs, rhs))
    return [(lhs, rhs)]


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
        """Definitions in an order where each uses only those before it."""
        pending, done, names = list(self.definitions), [], set()
        defined = {d.lhs for d in self.definitions}
        while pending:
            for d in pending:
                if not ((d.rhs.free_symbols & defined) - names):
                    done.append(d)
                    names.add(d.lhs)
                    pending.remove(d)
                    break
            else:
                raise ValueError("the definitions refer to each other in a cycle")
        return done

    def expanded(self) -> list[tuple[sp.Expr, sp.Expr]]:
        """``pairs()`` with every definition substituted (for symbolic comparison)."""
        subs = {}
        for d in self.ordered_definitions():
            subs[d.lhs] = d.rhs.xreplace(subs)
        return [(l.xreplace(subs), r.xreplace(subs)) for l, r in self.pairs()]

    def with_definitions(self, point: dict) -> dict:
        """``point`` extended by the values of the definitions, evaluated in order."""
        pt = dict(point)
        for d in self.ordered_definitions():
            pt[d.lhs] = evaluate(d.rhs, pt)
        return pt

    def values(self, point: dict) -> list[tuple[mpmath.mpf, mpmath.mpf]]:
        """(left, right) values at ``point``."""
        pt = self.with_definitions(point)
        return [(evaluate(l, pt), evaluate(r, pt)) for l, r in self.pairs()]

    def replace(self, index: int, eq: sp.Eq) -> "Statement":
        """A copy with equation ``index`` (0 = main) replaced."""
        eqs = [self.main, *self.definitions]
        eqs[index] = eq
        return Statement(eqs[0], tuple(eqs[1:]))

    def equations(self) -> list[sp.Eq]:
        return [self.main, *self.definitions]

    def latex(self) -> str:
        parts = [_latex_eq(self.main)] + [_latex_eq(d) for d in self.definitions]
        return r",\quad ".join(parts)


def _latex_eq(eq: sp.Eq) -> str:
    if eq.rhs == 0 and not isinstance(eq.lhs, sp.MatrixBase):
        return sp.latex(eq.lhs) + " = 0"
    return f"{sp.latex(eq.lhs)} = {sp.latex(eq.rhs)}"
