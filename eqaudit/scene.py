"""Random admissible points of a first-principles model (Fungrim-style hypotheses).

A scene draws exact rational parameters (so symbolic substitution is exact), and maps
them through the forward model to a value for every symbol a claim may use.
"""
from __future__ import annotations

import hashlib
import random
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable, Mapping

import mpmath
import sympy as sp

from .numeric import evaluate


def rational(rng: random.Random, lo: float = -1.0, hi: float = 1.0, den: int = 997) -> sp.Rational:
    """A random exact rational in [lo, hi] with denominator ``den``."""
    return sp.Rational(rng.randint(int(lo * den), int(hi * den)), den)


def seed_of(text: str) -> int:
    """A stable integer seed from a string (Python's hash() is salted per process)."""
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:8], "big")


@dataclass(frozen=True, eq=False)
class Scene:
    """Admissible points of a model.

    ``values`` gives every claim symbol as an expression of ``params`` (the forward
    model); ``draw(rng)`` returns one admissible parameter point as exact rationals
    (redrawing internally until the stated ``hypotheses`` hold).  Angles enter as
    ``2*atan(t)`` of a rational ``t``, so symbolic substitution stays rational.  ``unbuilt``
    (optional) gives points of the same model drawn without the scene's construction, every
    claim symbol's value computed numerically (e.g. a motion's SVD frame from its SVD rather
    than drawn in it): a published statement must agree there too, so that what the
    construction builds in is tested.
    """

    name: str
    params: tuple[sp.Symbol, ...]
    values: Mapping[sp.Symbol, sp.Expr]
    draw: Callable[[random.Random], Mapping[sp.Symbol, sp.Rational]]
    hypotheses: tuple[str, ...] = ()
    admissible: Callable[[Mapping[sp.Symbol, sp.Rational]], bool] | None = None   # the draw's screen, if stated
    unbuilt: Callable[[], list[dict[sp.Symbol, mpmath.mpf]]] | None = None
    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        bound = [p for p in self.params if p in self.values and self.values[p] != p]
        if bound:   # a parameter is drawn, never computed: a value given for it would be ignored
            raise ValueError(f"scene {self.name}: parameters given values: {', '.join(map(str, bound))}")

    @property
    def symbols(self) -> tuple[sp.Symbol, ...]:
        return tuple(self.values)

    def exact_points(self, n: int, seed: str = "audit") -> list[dict[sp.Symbol, sp.Rational]]:
        """The first ``n`` parameter points of the stream named ``seed`` (drawn once, reused)."""
        stream = self._cache.setdefault(("exact", seed), [random.Random(seed_of(f"{self.name}/{seed}")), []])
        rng, pts = stream
        while len(pts) < n:
            pts.append(dict(self.draw(rng)))
        return pts[:n]

    def points(self, n: int, dps: int, seed: str = "audit") -> list[dict[sp.Symbol, mpmath.mpf]]:
        """``n`` admissible points at ``dps`` digits: parameter and claim-symbol values."""
        done = self._cache.setdefault(("mp", dps, seed), [])
        done += [self.complete(exact, dps) for exact in self.exact_points(n, seed)[len(done):]]
        return done[:n]

    def complete(self, exact: Mapping[sp.Symbol, sp.Rational], dps: int) -> dict[sp.Symbol, mpmath.mpf]:
        """The parameter point ``exact`` at ``dps`` digits with every claim symbol's value."""
        steps, reduced = self._program()
        with mpmath.workdps(dps):
            pt = {p: mpmath.mpf(int(v.p)) / int(v.q) for p, v in exact.items()}
            tmp = dict(pt)
            for s, e in steps:
                tmp[s] = evaluate(e, tmp)
            for s, e in reduced:
                pt[s] = evaluate(e, tmp)
        return pt

    def _program(self):
        """The values with common subexpressions shared (``sympy.cse``), built once per scene.

        Scenes built from products of rotations repeat large subexpressions; evaluating
        each shared piece once per point keeps the numeric check cheap.
        """
        if "program" not in self._cache:
            keys = [s for s in self.values if s not in self.params]
            steps, reduced = sp.cse([self.values[s] for s in keys], symbols=sp.numbered_symbols("_cse"),
                                    optimizations=None)
            self._cache["program"] = (steps, list(zip(keys, reduced)))
        return self._cache["program"]

    def substitute(self, expr: sp.Expr) -> sp.Expr:
        """``expr`` with every claim symbol replaced by its model expression in ``params``."""
        out = expr.xreplace({s: v for s, v in self.values.items() if s not in self.params})
        if out.has(sp.sin, sp.cos, sp.tan):
            out = sp.expand_trig(out)  # sin(2*atan(t)) -> 2*t/(1 + t**2)
        return out
