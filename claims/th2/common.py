"""Shared helpers of the Part II and Part III claim modules: ids, and matrices as plain text."""
from __future__ import annotations

from eqaudit import Claim

SOURCE = "001_0e42c9827a20e409.txt"


def claimer(prefix: str, section: str):
    """A claim constructor for one paper section (ids ``prefix.key``)."""
    def make(key, label, latex, formula, target, **kw):
        kw.setdefault("try_latex_parser", False)
        return Claim(id=f"{prefix}.{key}", source=SOURCE, label=label, section=kw.pop("section", section),
                     latex=latex, formula=formula, target=target, **kw)
    return make


def mat(name: str) -> str:
    """``Matrix([[U11, U12, U13], ...])`` for the 3x3 matrix of symbols ``name_{ij}``."""
    return "Matrix([" + ", ".join("[" + ", ".join(f"{name}{i}{j}" for j in (1, 2, 3)) + "]" for i in (1, 2, 3)) + "])"


def mat_t(name: str) -> str:
    """The transpose of :func:`mat` (the parser has no ``.T``)."""
    return "Matrix([" + ", ".join("[" + ", ".join(f"{name}{j}{i}" for j in (1, 2, 3)) + "]" for i in (1, 2, 3)) + "])"


def col(name: str, j: int) -> str:
    """Column ``j`` of :func:`mat` as a plain-text column vector."""
    return "Matrix([" + ", ".join(f"{name}{i}{j}" for i in (1, 2, 3)) + "])"


DELTA = "Matrix([Deltax, Deltay, Deltaz])"
DELTAP = "Matrix([Deltax', Deltay', Deltaz'])"
ABC = "Matrix([a, b, c])"
ABC_ROW = "Matrix([[a, b, c]])"
A_MAT = "Matrix([[a1, a2, a3], [a4, a5, a6], [a7, a8, 1]])"
A_MAT_T = "Matrix([[a1, a4, a7], [a2, a5, a8], [a3, a6, 1]])"


def row(name: str, j: int) -> str:
    """Column ``j`` of :func:`mat`, transposed (a row)."""
    return "Matrix([[" + ", ".join(f"{name}{i}{j}" for i in (1, 2, 3)) + "]])"


def det(name: str) -> str:
    """The determinant of :func:`mat` written out (the parser has no ``det``)."""
    m = [[f"{name}{i}{j}" for j in (1, 2, 3)] for i in (1, 2, 3)]
    return (f"({m[0][0]}*({m[1][1]}*{m[2][2]} - {m[1][2]}*{m[2][1]}) - {m[0][1]}*({m[1][0]}*{m[2][2]} - {m[1][2]}*{m[2][0]})"
            f" + {m[0][2]}*({m[1][0]}*{m[2][1]} - {m[1][1]}*{m[2][0]}))")
