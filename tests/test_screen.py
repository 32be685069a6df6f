"""The repair search's shortcuts change nothing: the screen's values are the built trees' values, and
the duplicates removed without building the trees are exactly the equal edited statements."""
from __future__ import annotations

import pytest
import sympy as sp

from eqaudit import compare, repair
from eqaudit.judges.equation import repair_pool
from eqaudit.numeric import FLOAT, evaluate
from eqaudit.published import published_statement
from eqaudit.registry import builtin_claims, find
from eqaudit.screen import UNDEFINED, Screen
from eqaudit.statement import Statement

CLAIMS = builtin_claims()
# a scalar equation, a matrix equation, one with definitions, a derived quantity (matrix), a condition
SAMPLE = ["lzk.theorem2.1", "lzk.def.a", "th1.eq24", "lzk.Rtheta", "lzk.theorem2.1.hyp4", "th2.eq33"]


def _setup(claim_id: str):
    claim = find(CLAIMS, claim_id)
    target = claim.target()
    statement = published_statement(claim, target.namespace)
    point = {k: float(v) for k, v in target.scene.points(1, compare.DPS)[0].items()}
    return target, statement, repair_pool(statement, target), point


def _every_edit(statement: Statement, pool: list) -> list[tuple[str, Statement]]:
    """Every single edit, built whole by SymPy, in the search's order (swaps first), before removing duplicates."""
    present = set().union(*(e.free_symbols for e in statement.equations()))
    free = [s for s in pool if s not in {d.lhs for d in statement.definitions}]
    out = []
    for i, a in enumerate(free):
        for b in free[i + 1:]:
            if repair.family(a) == repair.family(b) and a in present and b in present:
                eqs = [sp.Eq(e.lhs.xreplace({a: b, b: a}), e.rhs.xreplace({a: b, b: a}), evaluate=False)
                       for e in statement.equations()]
                out.append((f"swap ${sp.latex(a)}$ and ${sp.latex(b)}$ everywhere", Statement.from_eqs(eqs)))
    for k, eq in enumerate(statement.equations()):
        sides = [("rhs", eq.rhs)] + ([] if (eq.lhs.is_Symbol and k > 0) else [("lhs", eq.lhs)])
        for side, expr in sides:
            parents = {}
            for path, node in repair._nodes(expr):
                parent = parents.get(path[:-1]) if path else eq
                parents[path] = node
                for template, objects, new in repair._node_edits(node, parent, pool):
                    try:
                        edited = repair._replace(expr, path, new)
                    except (TypeError, ValueError):
                        continue
                    neq = sp.Eq(edited, eq.rhs, evaluate=False) if side == "lhs" else sp.Eq(eq.lhs, edited, evaluate=False)
                    out.append((repair.Edit(template, objects, "").description, statement.replace(k, neq)))
    return out


@pytest.mark.parametrize("claim_id", SAMPLE)
def test_duplicates_removed_are_exactly_the_equal_statements(claim_id):
    _, statement, pool, _ = _setup(claim_id)
    seen, expected, every = {tuple(statement.equations())}, [], _every_edit(statement, pool)
    for description, st in every:
        if tuple(st.equations()) not in seen:
            seen.add(tuple(st.equations()))
            expected.append((description, tuple(st.equations())))
    got = [(e.template.format(*(f"${sp.latex(o)}$" for o in e.objects)), tuple(e.statement.equations()))
           for e in repair.candidates(statement, pool)]
    assert got == expected
    assert len(expected) < len(every)  # there were duplicates to remove


def test_a_difference_is_equal_exactly_when_the_statements_are():
    _, statement, pool, _ = _setup("lzk.theorem2.1")
    built = [st for _, st in _every_edit(statement, pool)][:400]
    for a in built[::7]:
        for b in built[::5]:
            same = tuple(a.equations()) == tuple(b.equations())
            assert (repair.difference(statement, a) == repair.difference(statement, b)) == same


@pytest.mark.parametrize("claim_id", SAMPLE)
def test_the_screen_gives_the_built_statements_values(claim_id):
    """Bit for bit where the published value is a side; to rounding where it is a difference of sides."""
    target, statement, pool, point = _setup(claim_id)
    screen = Screen(statement, target, point)
    checked = 0
    for edit in repair.candidates(statement, pool):
        got = screen.values(edit)
        want = compare.values_at(edit.statement, target, point, FLOAT)
        if isinstance(want, str):
            assert got == UNDEFINED
            continue
        checked += 1
        assert len(got) == len(want)
        for (m1, p1), (m2, p2) in zip(got, want):
            assert m1 == m2
            if compare.derived_is_quantity(target):
                assert abs(p1 - p2) <= 1e-12 * max(1.0, abs(p2))
            else:
                assert p1 == p2
    assert checked >= 10


def test_the_screen_values_an_edit_without_building_it():
    target, statement, pool, point = _setup("lzk.def.a")
    screen = Screen(statement, target, point)
    edits = [e for e in repair.candidates(statement, pool) if e.template == "replace {} by {}"]
    values = [screen.values(e) for e in edits]
    assert all(e._statement is None for e in edits)  # valued from the published statement's nodes
    assert values == [tuple(compare.values_at(e.statement, target, point, FLOAT)) for e in edits]
