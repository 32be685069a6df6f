"""What a generated solver is: its derivation source, its array layout, its templates."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from .printing import Step


@dataclass(frozen=True)
class Solver:
    """One solver: C ``int eq_<name>(<args>, const double *in, double *out)`` + batch, and NumPy ``<name>``.

    ``blocks()`` returns the generated parts (placeholder name -> steps), built lazily from
    the derivation functions; the templates ``<name>.c`` / ``<name>.py`` hold the control
    flow around them (checks, kernel calls, loops), and ``doc`` the header comment.
    ``inputs`` names the leading entries of ``in`` (the ``inputs`` placeholder unpacks
    those the generated blocks use); ``args`` are extra leading C parameters (e.g. ``int npts``) and ``n_in`` may use them.
    ``own_batch``: the C template defines ``eq_<name>_batch`` itself (else it is the plain loop).
    """

    name: str
    title: str
    sources: tuple[str, ...]
    doc: str
    n_in: str
    n_out: str
    blocks: Callable[[], dict[str, list[Step]]]
    inputs: tuple[str, ...] = field(default=())
    args: tuple[str, ...] = field(default=())
    own_batch: bool = False

    @property
    def arg_names(self) -> tuple[str, ...]:
        return tuple(a.split()[-1] for a in self.args)
