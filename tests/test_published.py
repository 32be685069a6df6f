"""The published statement as the report shows it (eqaudit/published.py): multiplied out, or, for a
statement too large for that to be read, with the matrix arithmetic unevaluated as the text writes it;
both readings are the same statement."""
from __future__ import annotations

import pytest
import sympy as sp

from eqaudit.formula import FormulaError, Namespace, parse, symbols
from eqaudit.published import UNEXPANDED_NODES, published_latex, published_statement
from eqaudit.statement import Statement

a, b, k = symbols("a b k")
NS = Namespace((a, b, k))


def _evaluated(eq: sp.Eq) -> sp.Eq:
    """An unexpanded reading with its matrix arithmetic carried out."""
    return sp.Eq(sp.ImmutableMatrix(eq.lhs.doit()), sp.ImmutableMatrix(eq.rhs.doit()), evaluate=False)


def test_unexpanded_reading_keeps_matrix_products_and_powers():
    text = "Matrix([[a, b]])*Matrix([[a, b], [b, a]])^(-1)*Matrix([a, b]) = k^2*Matrix([[a*b + a*b]])"
    eq = parse(text, NS, unexpanded=True)[0]
    assert isinstance(eq.lhs, sp.MatMul) and len(eq.lhs.args) == 3 and isinstance(eq.lhs.args[1], sp.MatPow)
    assert eq.rhs.args[0] == k ** 2 and eq.rhs.args[1] == sp.ImmutableMatrix([[2 * a * b]])  # scalars computed
    plain = parse(text, NS)[0]
    same = _evaluated(eq)
    assert (same.lhs - plain.lhs).applyfunc(sp.cancel) == sp.zeros(1, 1) and same.rhs == plain.rhs


def test_unexpanded_reading_refuses_what_the_plain_syntax_refuses():
    with pytest.raises(FormulaError, match="division by a matrix"):
        parse("a = k/Matrix([[a]])", NS, unexpanded=True)
    with pytest.raises(FormulaError, match="integer exponent"):
        parse("Matrix([[a]]) = Matrix([[a]])^k", NS, unexpanded=True)


@pytest.mark.parametrize("cid", ["th2.eq15", "th2.eq14", "th3.eq82"])
def test_a_large_statement_is_shown_as_written_and_is_the_same_statement(claims, cid):
    claim = claims[cid]
    ns = claim.target().namespace
    statement = published_statement(claim, ns)
    assert sum(sum(1 for _ in sp.preorder_traversal(e)) for e in statement.equations()) > UNEXPANDED_NODES
    shown = published_latex(claim, ns, statement)
    assert len(shown) < 2000 < len(statement.latex())
    written = parse(claim.formula, ns, unexpanded=True)[0]
    assert shown == Statement(written).latex()
    diff = _evaluated(written).lhs - _evaluated(written).rhs - (statement.main.lhs - statement.main.rhs)
    pts = [{s: sp.Rational(3 * i + 1, 7 + j) for j, s in enumerate(sorted(diff.free_symbols, key=str))} for i in range(2)]
    assert all(d == 0 for p in pts for d in diff.xreplace(p))   # exact rational values: the same statement


def test_a_small_statement_is_shown_multiplied_out(claims):
    claim = claims["th2.eq37"]
    ns = claim.target().namespace
    statement = published_statement(claim, ns)
    assert published_latex(claim, ns, statement) == statement.latex()


@pytest.mark.parametrize("text, plain, quantity", [
    ("a*b - k", r"a b - k = 0", r"a b - k"),
    ("Matrix([[a, b], [b, a]])", r"\left[\begin{matrix}a & b\\b & a\end{matrix}\right] = "
     r"\left[\begin{matrix}0 & 0\\0 & 0\end{matrix}\right]", r"\left[\begin{matrix}a & b\\b & a\end{matrix}\right]"),
    ("a = b", "a = b", "a = b"),
])
def test_a_bare_expression_compared_with_a_quantity_is_shown_bare(text, plain, quantity):
    """A condition (Z_k != 0) or a matrix (R_theta) is written as an expression: compared with a derived quantity it
    is shown as written, not as the equation expr = 0 the engine stores (which reads as the opposite of Z_k != 0)."""
    st = Statement.from_eqs(parse(text, NS))
    assert st.latex() == plain and st.latex(quantity=True) == quantity
