"""Claims (what a paper prints) and targets (what a first-principles derivation says).

A :class:`Claim` keeps the statement exactly as printed (LaTeX verbatim, from the seed
lines it names), its transcription into eqaudit's plain syntax, its hypotheses as printed,
and a lazy link to the derivation it is compared with.  A :class:`Finding` is one root
cause behind one or more discrepancies.  The verdict is computed by :mod:`eqaudit.verdict`;
nothing here decides it.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Mapping

import sympy as sp

from .formula import Namespace
from .scene import Scene


CAUSES = ("misprint", "transcription", "error", "hidden_assumption", "inherited")
"""Why a claim is a discrepancy: a single edit repairs the printed text (``misprint``); the seed's
text is garbled and a reconstruction holds (``transcription``); the argument or statement is wrong
(``error``); it holds only under a condition the paper does not state (``hidden_assumption``);
it follows correctly from an earlier wrong claim (``inherited``)."""

UP_TO = ("", "sign", "scale")
"""What a derived quantity may be defined up to: nothing, its sign, a non-zero factor."""


@dataclass(frozen=True)
class Finding:
    """One root cause, however many claims it touches.

    ``id`` is stable (``lzk.b3-index``); ``summary`` says what is wrong in one sentence;
    ``cause`` is one of :data:`CAUSES`; ``assumption`` names the unstated condition of a
    ``hidden_assumption``.  Claims point at it with ``Claim(finding=...)``.
    """

    id: str
    summary: str
    cause: str
    assumption: str = ""

    def __post_init__(self):
        if self.cause not in CAUSES:
            raise ValueError(f"finding {self.id}: cause must be one of {', '.join(CAUSES)}, not {self.cause!r}")
        if self.cause == "hidden_assumption" and not self.assumption:
            raise ValueError(f"finding {self.id}: a hidden_assumption must name the assumption")


@dataclass(frozen=True)
class Reading:
    """One reading of garbled seed text: a name, its transcription, and why the text allows it."""

    name: str
    formula: str
    note: str = ""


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
    before the symbolic comparison; ``defined_up_to`` (one of :data:`UP_TO`) is what the
    quantity itself is only defined up to: ``"scale"`` for a homogeneous matrix, a
    condition ``X != 0`` or an equation ``= 0``, ``"sign"`` for a quantity whose sign the
    paper leaves open.  Anything else that differs by a factor or a sign is a discrepancy.
    ``conventions`` are alternative conventions the paper leaves open (a sign that
    contradicts another equation of the same paper is not one); ``note`` is appended to a
    discrepancy's summary (what the numbers alone do not say).  ``lost`` (when set) says that the
    printed formula is not in the seeds, only what survives of it: the claim is then
    ``unverifiable`` (its formula, a reconstruction, would be checked against the derivation it was
    made from), and ``eqaudit check`` judges a reader's transcription against the derivation.
    ``built_in`` (when set) says what of the claim the scene's construction builds in: a proof on the
    scene then proves nothing, and agreement counts as ``confirmed_numerically``, earned at the scene's
    unbuilt points (:attr:`eqaudit.scene.Scene.unbuilt`, required).
    """

    derived: sp.Basic | list
    scene: Scene
    definitions: Mapping[sp.Symbol, sp.Expr] = field(default_factory=dict)
    defined_up_to: str = ""
    conventions: tuple[Convention, ...] = ()
    prove_on_model: bool = True
    note: str = ""
    extra_symbols: tuple[sp.Symbol, ...] = ()
    no_repair: str = ""  # when set: why a single-edit repair search is pointless here (it is skipped)
    lost: str = ""
    built_in: str = ""

    def __post_init__(self):
        if self.defined_up_to not in UP_TO:
            raise ValueError(f"defined_up_to must be one of {UP_TO}, not {self.defined_up_to!r}")
        if self.built_in and self.scene.unbuilt is None:
            raise ValueError(f"scene {self.scene.name} builds the claim in ({self.built_in}) but has no unbuilt points")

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
    """The outcome of checking a property claim.

    ``counterexample`` (when the property fails) is a dict with ``"point"`` (the model's
    parameters) and what the check found there; ``assumptions`` lists the paper's standing
    assumptions up to this claim that every drawn instance (the counterexample included)
    satisfies; ``repairs`` the smallest edits of the statement that the check found to make it hold.
    """

    holds: bool
    proved: bool
    derived: str  # LaTeX or text of what the model gives
    details: str
    counterexample: dict | None = None
    assumptions: tuple[str, ...] = ()
    repairs: tuple[str, ...] = ()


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
    ``latex`` is the printed formula verbatim, copied from the seed's ``seed_lines``
    (first, last; 1-based, inclusive); ``formula`` its transcription in the plain syntax
    (see :mod:`eqaudit.formula`), judged as printed; ``transcription`` declares every
    difference between printed and transcribed text (what was garbled, what was
    reconstructed, from what); ``readings`` are the other readings of garbled text, each
    judged too; ``composed`` says how the auditor composed a claim from several places.
    ``finding`` is the root cause (a :class:`Finding`, shared by every claim it touches) of
    a discrepancy; ``inherited_from`` the id of the earlier wrong claim it correctly
    follows from (its finding is then that claim's).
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
    seed_lines: tuple[int, int] | None = None
    readings: tuple[Reading, ...] = ()
    composed: str = ""
    finding: Finding | None = None
    inherited_from: str = ""
