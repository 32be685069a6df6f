"""The published statement of a claim: its transcription parsed, and what SymPy's LaTeX parser makes of the print."""
from __future__ import annotations

import sympy as sp

from .claim import Claim
from .formula import FormulaError, parse, parse_latex_statement
from .numeric import close
from .statement import Statement


def _text(claim: Claim, formula: str | None) -> str:
    """The text judged: a user's ``formula`` for the claim's target, else the claim's transcription."""
    return formula if formula is not None else claim.formula


def published_statement(claim: Claim, namespace, formula: str | None = None) -> Statement:
    """The claim's transcription (or a user's ``formula`` for the same target) as a :class:`Statement`."""
    return Statement.from_eqs(parse(_text(claim, formula), namespace))


UNEXPANDED_NODES = 1000  # a statement larger than this, multiplied out, is shown with its matrix products kept


def published_latex(claim: Claim, namespace, statement: Statement, formula: str | None = None,
                    quantity: bool = False) -> str:
    """The LaTeX the report shows for ``statement``, the :func:`published_statement` of the same
    arguments (``quantity``: compared with a derived quantity, see :meth:`Statement.latex`).

    As the engine reads it (products multiplied out), unless that has more than
    :data:`UNEXPANDED_NODES` nodes: then with the matrix products, sums and powers as the text
    writes them (Part II (15) is 71 kB of LaTeX multiplied out, 1 kB as written).
    """
    if sum(sum(1 for _ in sp.preorder_traversal(e)) for e in statement.equations()) > UNEXPANDED_NODES:
        try:
            return Statement.from_eqs(parse(_text(claim, formula), namespace, unexpanded=True)).latex(quantity)
        except FormulaError:  # a text only the evaluating reading accepts: shown multiplied out
            pass
    return statement.latex(quantity)


def latex_parser_status(claim: Claim, namespace, statement: Statement, scene) -> str:
    """What SymPy's LaTeX parser makes of the printed LaTeX, compared with the transcription."""
    if not claim.try_latex_parser or not claim.latex:
        return "not attempted (the printed text is not a single formula)"
    try:
        parsed = Statement(parse_latex_statement(claim.latex, namespace))
    except FormulaError as exc:
        return f"fails: {str(exc).splitlines()[0].removeprefix('LaTeX parser: ')}"
    unknown = parsed.main.free_symbols - set(namespace.symbols) - {d.lhs for d in statement.definitions}
    if unknown:
        names = ", ".join(sorted(s.name for s in unknown))
        return f"parses, but yields names outside the model ({names}); the hand transcription is used"
    pts = scene.points(3, 30)
    try:
        a = [statement.values(p) for p in pts]
        b = [parsed.values(p) for p in pts]
    except Exception:
        return "parses, but cannot be evaluated on the model; the hand transcription is used"
    same = all(close(x[0] - x[1], y[0] - y[1], 20) or close(x[0] - x[1], y[1] - y[0], 20)
               for u, v in zip(a, b) for x, y in zip(u, v))
    return "parses and agrees with the transcription" if same else \
        "parses, but the result differs from the transcription (the printed LaTeX is ambiguous or garbled); the transcription is used"
