"""eqaudit: audit published formulas by re-deriving them from first principles.

The public API a paper module needs:

* :class:`Claim` -- one published statement, transcribed verbatim;
* :class:`Target` / :class:`PolynomialTarget` / :class:`PropertyTarget` -- what the derivation says;
* :class:`Scene` -- random admissible points of the first-principles model;
* :func:`symbols` -- LaTeX-named real symbols, :func:`rational` -- a random exact rational.
"""
from .claim import Claim, Target, PolynomialTarget, PropertyTarget, Convention, Evidence, Finding, Reading
from .scene import Scene, rational
from .formula import symbols, RealCbrt

__all__ = [
    "Claim", "Target", "PolynomialTarget", "PropertyTarget", "Convention", "Evidence", "Finding", "Reading",
    "Scene", "rational", "symbols", "RealCbrt",
]
