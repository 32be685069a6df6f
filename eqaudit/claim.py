"""Claims (what a paper prints) and targets (what a first-principles derivation says).

A :class:`Claim` keeps the statement exactly as printed (LaTeX verbatim), its
transcription into eqaudit's plain syntax, its hypotheses as printed, and a lazy
link to the derivation it is compared with.  The verdict is computed by
:mod:`eqaudit.verdict`; nothing here decides it.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Mapping

import sympy as sp

from .formula import Namespace
from .scene import Scene


@dataclass(frozen=True)
class Convention:
    """A stated alternative convention: a name and a rewrite of the published statement."""

    name: str
    rewrite: Callable[[sp.Basic], sp.Basic]


@dataclass(frozen=True, eq=False)
class Target:
    """A derived statement in the claim's symbols, checked on the model's scene.

    ``derived`` is an ``Eq`` (or a list of them) the derivation produced from the model;
    ``definitions`` are the paper's abbreviations (e.g. ``k' = a_2/a'_2``), expanded
    before the symbolic comparison; ``relation`` is ``"equal"`` or ``"proportional"``
    (a quantity only defined up to a non-zero factor, such as a condition ``X != 0``).
    """

    derived: sp.Basic | list
    scene: Scene
    definitions: Mapping[sp.Symbol, sp.Expr] = field(default_factory=dict)
    relation: str = "equal"
    conventions: tuple[Convention, ...] = ()
    prove_on_model: bool = True
    note: str = ""
    extra_symbols: tuple[sp.Symbol, ...] = ()
    no_repair: str = ""  # when set: why a single-edit repair search is pointless here (it is skipped)

    @property
    def namespace(self) -> Namespace:
        return Namespace(tuple(self.scene.symbols) + tuple(self.extra_symbols))


@dataclass(frozen=True, eq=False)
class PolynomialTarget:
    """A derived polynomial ``poly`` in ``var`` (from elimination, not from the paper).

    The published statement is ``expr = 0`` with ``expr`` polynomial in ``var``; the
    scene's value of ``var`` is the physical root.  ``spurious`` explains factors that
    carry no physical solution (keyed by ``str`` of the factor, optional);
    ``definitions`` are the paper's abbreviations (as for :class:`Target`), expanded in the
    published coefficients before they are compared.
    """

    poly: sp.Expr
    var: sp.Symbol
    scene: Scene
    spurious: Mapping[str, str] = field(default_factory=dict)
    note: str = ""
    definitions: Mapping[sp.Symbol, sp.Expr] = field(default_factory=dict)

    @property
    def namespace(self) -> Namespace:
        return Namespace(tuple(self.scene.symbols))


@dataclass(frozen=True)
class Evidence:
    """The outcome of checking a property claim."""

    holds: bool
    proved: bool
    derived: str  # LaTeX or text of what the model gives
    details: str
    counterexample: dict | None = None


@dataclass(frozen=True, eq=False)
class PropertyTarget:
    """A statement that is not an equation (a count, a uniqueness claim, an inequality).

    ``check()`` returns :class:`Evidence`; ``missing`` (when set) says which text the
    check would need that is not in the seeds, and makes the claim unverifiable.
    """

    check: Callable[[], Evidence] | None = None
    missing: str = ""
    check_target: str = ""  # id of the claim whose target a user transcription is checked against
    note: str = ""


@dataclass(frozen=True, eq=False)
class Claim:
    """One published statement.

    ``id`` is stable (``lzk.eq18``); ``label`` is exactly as printed (``"(18)"``);
    ``latex`` is the printed formula verbatim; ``formula`` its transcription in the
    plain syntax (see :mod:`eqaudit.formula`); ``transcription`` says where the plain
    text was garbled and what was reconstructed, and from what.
    """

    id: str
    source: str
    label: str
    section: str
    latex: str
    formula: str | None
    target: Callable[[], Target | PolynomialTarget | PropertyTarget]
    hypotheses: tuple[str, ...] = ()
    transcription: str = ""
    notes: str = ""
    try_latex_parser: bool = True
