"""Load-time checks of a user's claims module, each failure a message that names the fix.

Called by :func:`eqaudit.registry.load_module` on every module given on the command line
(the built-in papers are covered by their own tests).  The checks catch the mistakes a
new user makes before a single verdict is computed: a scene whose ``values`` miss a
parameter, a ``target`` that is a Target instead of a function returning one, a formula
with a name the scene does not define, and a derived statement that is literally the
transcription (a symbolic "proof" of ``x = x``).
"""
from __future__ import annotations

import dataclasses
import sys
from pathlib import Path
from typing import Callable

import sympy as sp

from .claim import Claim, PolynomialTarget, PropertyTarget, Target
from .formula import FormulaError, alias, parse
from .registry import RegistryError
from .scene import Scene

TARGETS = (Target, PolynomialTarget, PropertyTarget)
TAUTOLOGY_NOTE = ("The derived statement is the transcription itself, so comparing them would prove nothing; "
                  "that step was skipped and the verdict rests on the model (the scene) alone.")


class GuardError(RegistryError):
    """A claims module that is wired up wrongly; the message names the claim and the fix."""


def importable(path: Path, run: Callable, module) -> None:
    """``run(module)`` with the module's own folder importable (for helper modules next to it).

    The folder stays on ``sys.path`` for the audit: targets are built lazily, in the workers.
    """
    folder = str(path.resolve().parent)
    if folder not in sys.path:
        sys.path.insert(0, folder)
    run(module)


def check_scene(scene: Scene, where: str) -> None:
    """Every parameter must appear in ``values`` mapped to itself (the audit evaluates through it)."""
    missing = [p for p in scene.params if p not in scene.values]
    if missing:
        names = ", ".join(p.name for p in missing)
        fix = ", ".join(f"{alias(p.name)}: {alias(p.name)}" for p in missing)
        raise GuardError(f"{where}: scene '{scene.name}': the values miss the parameter(s) {names}; "
                         f"Scene.values must map each parameter to itself: add {{{fix}}} to the values")
    wrong = [p for p in scene.params if scene.values[p] != p]
    if wrong:
        raise GuardError(f"{where}: scene '{scene.name}': values[{wrong[0].name}] is {scene.values[wrong[0]]}, "
                         f"but a parameter must map to itself; use another symbol for the derived quantity")


def _target(claim: Claim):
    if isinstance(claim.target, TARGETS):
        kind = type(claim.target).__name__
        raise GuardError(f"claim {claim.id}: target must be a function returning a {kind}, not a {kind}: "
                         f"write target=lambda: {kind}(...) (or def a function and pass its name)")
    if not callable(claim.target):
        raise GuardError(f"claim {claim.id}: target must be a function returning a Target, "
                         f"not {type(claim.target).__name__}")
    try:
        target = claim.target()
    except Exception as exc:
        raise GuardError(f"claim {claim.id}: its target function fails: {type(exc).__name__}: {exc}") from None
    if not isinstance(target, TARGETS):
        raise GuardError(f"claim {claim.id}: the target function returned {type(target).__name__}; "
                         f"it must return a Target, PolynomialTarget or PropertyTarget")
    return target


def _same(a: sp.Eq, b: sp.Eq) -> bool:
    """The same equation up to orientation, after automatic simplification only (no algebra)."""
    def residual(e):
        if isinstance(e.lhs, sp.MatrixBase) or isinstance(e.rhs, sp.MatrixBase):
            return sp.ImmutableMatrix(e.lhs) - sp.ImmutableMatrix(e.rhs)
        return e.lhs - e.rhs
    try:
        ra, rb = residual(a), residual(b)
        return ra == rb or ra == -rb
    except (TypeError, ValueError, sp.ShapeError):
        return False


def is_tautology(claim: Claim, target: Target) -> bool:
    """Whether the derived statement is the claim's own transcription (so comparing them proves nothing)."""
    derived = target.derived if isinstance(target.derived, list) else [target.derived]
    if not claim.formula or not derived or not all(isinstance(d, sp.Eq) for d in derived):
        return False
    published = parse(claim.formula, target.namespace)
    return len(published) >= len(derived) and all(_same(p, d) for p, d in zip(published, derived))


def _without_symbolic_step(claim: Claim) -> Claim:
    """The claim with a target whose derived statement is dropped: only the model can earn the verdict."""
    make = claim.target

    def target():
        t = make()
        note = f"{t.note} {TAUTOLOGY_NOTE}".strip()
        return dataclasses.replace(t, derived=[], note=note)
    return dataclasses.replace(claim, target=target, notes=f"{claim.notes} {TAUTOLOGY_NOTE}".strip())


def check(claims: list[Claim], path: str, warn=print) -> list[Claim]:
    """The module's claims, checked; a tautological derivation is reported and rests on the model alone,
    and a formula that cannot be read is reported here and judged ``error`` by the audit."""
    out, scenes = [], set()
    for claim in claims:
        target = _target(claim)
        scene = getattr(target, "scene", None)
        if scene is not None and id(scene) not in scenes:
            check_scene(scene, path)
            scenes.add(id(scene))
        readable = True
        if isinstance(target, (Target, PolynomialTarget)) and claim.formula:
            try:
                parse(claim.formula, target.namespace)
            except FormulaError as exc:
                readable = False
                first, _, where = str(exc).partition("\n")
                hint = ""
                if first.startswith("unknown name"):
                    hint = ("; the names a formula may use are the scene's values (add the symbol and its model "
                            "expression there)" + (" or Target(extra_symbols=...)" if isinstance(target, Target) else ""))
                # not fatal: the audit reports the claim with verdict `error` and this message, and counts it
                warn(f"eqaudit: {path}: claim {claim.id}, its formula: {first}{hint}\n{where}".rstrip(), file=sys.stderr)
        if readable and isinstance(target, Target) and is_tautology(claim, target):
            warn(f"eqaudit: {path}: claim {claim.id}: the derived statement is literally the transcription, so "
                 f"comparing them proves nothing; the verdict rests on the model alone. Fix: if you typed it from "
                 f"the paper, derive it from the model (e.g. from the scene's expressions) instead",
                 file=sys.stderr)
            claim = _without_symbolic_step(claim)
        out.append(claim)
    return out
