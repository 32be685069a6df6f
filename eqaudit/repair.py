"""The smallest-edit repair search: single edits a typesetter or transcriber makes.

Every candidate is one edit of the published statement: a symbol replaced by another of
its family (same letter; other index or primes), two symbols of a family swapped everywhere
(an index transposition), the sign of one term or of a whole side flipped, one exponent
changed by ±1 or negated, one term or factor dropped, one factor (a symbol of the statement,
2, or a constant the comparison found) multiplied in or divided out, one matrix transposed.
Candidates are screened at a few points at low precision and the survivors re-checked at
every point at full precision.  When no single edit works, pairs of edits are tried within
a fixed budget of candidates (so the result never depends on the machine's speed), starting
from the single edits that come closest.
"""
from __future__ import annotations

import re
from collections import Counter
from functools import lru_cache
from typing import Callable, Iterator

import sympy as sp

from . import algebra
from .formula import alias
from .statement import Statement

Path = tuple[int, ...]


class Edit:
    """One candidate: what was edited (rendered only when asked) and the edited statement (built
    only when asked).

    ``site`` = (equation index, side, path, new node) when the edit replaces one node of ``base``,
    so that a screen can value it without building it (:mod:`eqaudit.screen`); ``values`` keeps
    the screen's values.
    """

    __slots__ = ("template", "objects", "where", "base", "site", "_statement", "values", "locate")

    def __init__(self, template: str, objects: tuple, where: str, statement: Statement | None = None,
                 base: Statement | None = None, site: tuple | None = None):
        self.template = template  # e.g. "replace {} by {}"; each {} is one of ``objects`` in LaTeX
        self.objects, self.where = objects, where
        self.base, self.site, self._statement = base, site, statement
        self.values = None
        self.locate = None   # (expr, path, side, equation, suffix): :func:`_occurrence`'s words, made when described

    @property
    def statement(self) -> Statement:
        if self._statement is None:
            k, side, path, new = self.site
            eq = self.base.equations()[k]
            edited = _replace(eq.lhs if side == "lhs" else eq.rhs, path, new)
            neq = sp.Eq(edited, eq.rhs, evaluate=False) if side == "lhs" else sp.Eq(eq.lhs, edited, evaluate=False)
            self._statement = self.base.replace(k, neq)
        return self._statement

    @property
    def description(self) -> str:
        where = self.where
        if self.locate is not None:
            *args, suffix = self.locate
            where += _occurrence(*args) + suffix
        return self.template.format(*(f"${sp.latex(o)}$" for o in self.objects)) + where

    def on(self, base: Statement) -> "Edit":
        """The same node edit (site and wording) made on ``base``, a statement of the same shape."""
        moved = Edit(self.template, self.objects, self.where, base=base, site=self.site)
        moved.locate = self.locate
        return moved


def family(sym: sp.Symbol) -> str:
    """Family of a symbol: its letters without index or primes (``a'_1`` -> ``a``)."""
    return re.sub(r"[0-9']", "", alias(sym.name))


def _nodes(expr: sp.Basic, path: Path = ()) -> Iterator[tuple[Path, sp.Basic]]:
    yield path, expr
    if isinstance(expr, sp.MatrixBase):
        for i, a in enumerate(expr):
            yield from _nodes(a, path + (i,))
        return
    for i, a in enumerate(expr.args):
        yield from _nodes(a, path + (i,))


def _replace(expr: sp.Basic, path: Path, new: sp.Basic) -> sp.Basic:
    """``expr`` with the node at ``path`` replaced by ``new``; the ancestors are rebuilt without
    evaluation (flattening a large sum for every candidate would cost more than judging it)."""
    if not path:
        return new
    i = path[0]
    if isinstance(expr, sp.MatrixBase):
        flat = list(expr)
        flat[i] = _replace(flat[i], path[1:], new)
        return sp.ImmutableMatrix(expr.rows, expr.cols, flat)
    args = list(expr.args)
    args[i] = _replace(args[i], path[1:], new)
    if isinstance(expr, (sp.Add, sp.Mul, sp.Pow)):
        return expr.func(*args, evaluate=False)
    return expr.func(*args)


def _node_edits(node: sp.Basic, parent: sp.Basic | None, pool: list[sp.Symbol],
                factors: tuple = ()) -> tuple[tuple[str, tuple, sp.Basic], ...]:
    """(template, objects, replacement) for every single edit of one node.

    They depend on the parent only through whether ``node`` is a whole side, a base or exponent,
    or may take a factor, and are kept for the nodes seen last (the pair search and planted
    typos edit statements that share most of their nodes)."""
    side = parent is None or isinstance(parent, sp.Eq)  # a whole side of the equation
    context = (side, parent is not None and parent.is_Pow,
               side or parent.is_Add or parent.is_Pow or parent.is_Function)
    if isinstance(node, sp.MatrixBase) and not isinstance(node, sp.ImmutableMatrix):  # not hashable
        return tuple(_edits(node, *context, tuple(pool), tuple(factors)))
    return _kept_edits(node, *context, tuple(pool), tuple(factors))


@lru_cache(maxsize=4096)
def _kept_edits(node: sp.Basic, side: bool, in_power: bool, scalable: bool, pool: tuple, factors: tuple) -> tuple:
    return tuple(_edits(node, side, in_power, scalable, pool, factors))


def _edits(node: sp.Basic, side: bool, in_power: bool, scalable: bool, pool: tuple,
           factors: tuple) -> Iterator[tuple[str, tuple, sp.Basic]]:
    if node.is_Symbol:
        for t in pool:
            if t != node and family(t) == family(node):
                yield "replace {} by {}", (node, t), t
        if not in_power:
            yield "square {}", (node,), node ** 2
    if node.is_Pow and node.exp.is_Integer:
        for d in (1, -1):
            e = node.exp + d
            if e != 0:
                yield f"change the exponent of {{}} from {node.exp} to {e}", (node.base,), node.base ** e
    if node.is_Pow and node.exp.is_Rational and node.exp not in (1, -1):
        yield f"change the exponent of {{}} from {node.exp} to {-node.exp}", (node.base,), node.base ** (-node.exp)
    if isinstance(node, sp.MatrixBase) and node.is_square and node != node.T:
        yield "transpose {}", (node,), sp.ImmutableMatrix(node.T)
    if node.is_Add:
        for i, a in enumerate(node.args):
            rest = node.args[:i] + node.args[i + 1:]
            yield "flip the sign of the term {}", (a,), sp.Add(*rest, -a)
            yield "drop the term {}", (a,), sp.Add(*rest)
        for s in pool:
            yield "add the term {}", (s,), node + s
            yield "add the term {}", (-s,), node - s
    if node.is_Mul:
        for i, a in enumerate(node.args):
            if a != -1:
                yield "drop the factor {} from {}", (a, node), sp.Mul(*(node.args[:i] + node.args[i + 1:]))
    if node.is_Number:
        return
    if not isinstance(node, sp.MatrixBase) and scalable:
        for s in list(pool) + [sp.Integer(2)]:
            yield "multiply {} by {}", (node, s), node * s
            yield "divide {} by {}", (node, s), node / s
    if side:
        for c in factors:
            yield "multiply {} by {}", (node, c), node * c
        yield "flip the sign of {}", (node,), -node


def _entry(expr: sp.Basic, path: Path) -> str:
    """Where ``path`` points inside ``expr``: the matrix entry it passes through, if any."""
    node = expr
    for depth, i in enumerate(path):
        if isinstance(node, sp.MatrixBase):
            r, c = divmod(i, node.cols)
            return f" in entry ({r + 1}, {c + 1})" if node.cols > 1 else f" in entry {r + 1}"
        node = node.args[i]
    return ""


def _occurrence(expr: sp.Basic, path: Path, side: str, eq: sp.Eq) -> str:
    """Which copy of the node at ``path`` of ``expr`` (the ``side`` of ``eq``) an edit changes, when the equation has
    more than one: the side, if the other side has copies too, and the smallest enclosing term that holds no other
    copy and occurs once; inside a matrix entry, counted in that entry."""
    counts = {s_: Counter(n for _, n in _nodes(e)) for s_, e in (("lhs", eq.lhs), ("rhs", eq.rhs))}
    chain, node, scope = [], expr, None
    for i in path:
        if isinstance(node, sp.MatrixBase):
            if scope is not None:
                return ""
            scope = node = list(node)[i]
            chain = [scope]
            continue
        node = node.args[i]
        chain.append(node)
    if node.is_Number:
        return ""
    if scope is not None:
        here = sum(1 for _, n in _nodes(scope) if n == node)
        there = 0
        total = Counter(n for _, n in _nodes(scope))
    else:
        here, there = counts[side][node], counts["rhs" if side == "lhs" else "lhs"][node]
        total = counts[side]
    if here + there == 1:
        return ""
    name = "left" if side == "lhs" else "right"
    where = f" on the {name} side" if there and scope is None else ""
    if here == 1:
        return where
    for term in reversed(chain[:-1]):   # the nearest enclosing term with this copy only, itself unique
        if total[term] == 1 and sum(1 for _, n in _nodes(term) if n == node) == 1:
            return f" in ${sp.latex(term)}$" + where
    return f" (one of its {here} copies{' in that entry' if scope is not None else where})"


def _symbols_below(expr: sp.Basic, out: dict) -> frozenset:
    """The symbols in ``expr``, recorded in ``out`` for every compound node below it."""
    if expr in out:
        return out[expr]
    if expr.is_Symbol:
        return frozenset((expr,))
    parts = expr if isinstance(expr, sp.MatrixBase) else expr.args
    found = out[expr] = frozenset().union(*(_symbols_below(a, out) for a in parts if isinstance(a, sp.Basic)))
    return found


def _exchanged(expr: sp.Basic, rule: dict, below: dict) -> sp.Basic:
    """``expr.xreplace(rule)``, skipping the subtrees that hold none of the symbols exchanged."""
    if expr in rule:
        return rule[expr]
    if expr.is_Atom or not (below.get(expr, frozenset()) & rule.keys()):
        return expr
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(lambda e: _exchanged(e, rule, below))
    args = tuple(_exchanged(a, rule, below) if isinstance(a, sp.Basic) else a for a in expr.args)
    return expr.func(*args) if any(x is not y for x, y in zip(args, expr.args)) else expr


def _swaps(statement: Statement, pool: list[sp.Symbol]) -> Iterator[tuple[str, tuple, Statement]]:
    """Two symbols of one family exchanged everywhere (e.g. r_{ij} and r_{ji}), both in the statement."""
    below: dict = {}
    present = frozenset().union(*(_symbols_below(side, below) for e in statement.equations() for side in e.args))
    defined = {d.lhs for d in statement.definitions}
    pool = [s for s in pool if s not in defined]
    for i, a in enumerate(pool):
        for b in pool[i + 1:]:
            if family(a) == family(b) and a in present and b in present:
                rule = {a: b, b: a}
                eqs = [sp.Eq(_exchanged(e.lhs, rule, below), _exchanged(e.rhs, rule, below), evaluate=False)
                       for e in statement.equations()]
                yield "swap {} and {} everywhere", (a, b), Statement(eqs[0], tuple(eqs[1:]))


def _rebuilt_safely(expr: sp.Basic, path: Path, new: sp.Basic) -> bool:
    """Whether ``_replace`` rebuilds every ancestor of ``path`` as it was, without evaluating (a sum,
    product or power, or a matrix of scalars): the edit can then be built later without raising,
    and its tree differs from ``expr`` only below ``path``."""
    if path and isinstance(new, sp.MatrixBase):
        return False
    node = expr
    for i in path:
        if not (isinstance(node, sp.ImmutableMatrix) or node.is_Add or node.is_Mul or node.is_Pow):
            return False
        node = node[i] if isinstance(node, sp.MatrixBase) else node.args[i]
    return True


def _children(node: sp.Basic) -> tuple:
    return tuple(node) if isinstance(node, sp.MatrixBase) else node.args


def _descend(old: sp.Basic, new: sp.Basic, path: Path) -> tuple:
    """(path, subtree) of the smallest subtree outside which ``new`` (at ``path``) equals ``old``;
    () when they are equal."""
    while True:
        if old == new:
            return ()
        a, b = _children(old), _children(new)
        if type(old) is not type(new) or not a or len(a) != len(b) or getattr(old, "shape", None) != getattr(new, "shape", None):
            return path, new
        differ = [j for j, (x, y) in enumerate(zip(a, b)) if x != y]
        if len(differ) != 1:
            return path, new
        path, old, new = path + (differ[0],), a[differ[0]], b[differ[0]]


def difference(base: Statement, edited: Statement) -> tuple:
    """Where ``edited`` differs from ``base``: (equation, side, path, subtree) when the differences lie
    in one subtree, else the edited equations; () when they are equal.  Equal statements, and only
    those, have equal differences, and finding it compares a few nodes instead of whole trees."""
    ks = [k for k, (a, b) in enumerate(zip(base.equations(), edited.equations())) if a != b]
    if not ks:
        return ()
    a, b = base.equations()[ks[0]], edited.equations()[ks[0]]
    sides = [side for side, x, y in (("lhs", a.lhs, b.lhs), ("rhs", a.rhs, b.rhs)) if x != y]
    if len(ks) > 1 or len(sides) > 1:
        return tuple(edited.equations())
    old, new = (a.lhs, b.lhs) if sides[0] == "lhs" else (a.rhs, b.rhs)
    where = _descend(old, new, ())
    return (ks[0], sides[0]) + where


def candidates(statement: Statement, pool: list[sp.Symbol], factors: tuple = ()) -> Iterator[Edit]:
    """Every single edit of every equation of ``statement``, duplicates (equal edited statements) removed.

    An edit that replaces one node below sums, products, powers and matrices is not built: its
    tree differs from ``statement`` only below that node, so its :func:`difference` is found from
    the node alone.
    """
    seen = {()}  # the differences of the statements yielded, and of ``statement`` itself
    pool, factors = tuple(pool), tuple(factors)  # once: the kept node edits are looked up by them
    for template, objects, st in _swaps(statement, pool):
        key = difference(statement, st)
        if key not in seen:
            seen.add(key)
            yield Edit(template, objects, "", st)
    for k, eq in enumerate(statement.equations()):
        sides = [("rhs", eq.rhs)] + ([] if (eq.lhs.is_Symbol and k > 0) else [("lhs", eq.lhs)])
        for side, expr in sides:
            parents: dict[Path, sp.Basic] = {}
            for path, node in _nodes(expr):
                parent = parents.get(path[:-1]) if path else eq
                parents[path] = node
                for template, objects, new in _node_edits(node, parent, pool, factors):
                    edit = Edit(template, objects, "", base=statement, site=(k, side, path, new))
                    if _rebuilt_safely(expr, path, new):
                        where = _descend(node, new, path)
                        key = (k, side) + where if where else ()
                    else:
                        try:
                            key = difference(statement, edit.statement)
                        except (TypeError, ValueError):
                            continue
                    if key in seen:
                        continue
                    seen.add(key)
                    edit.where = _entry(expr, path)
                    edit.locate = (expr, path, side, eq,
                                   "" if k == 0 else f" (in the definition of ${sp.latex(eq.lhs)}$)")
                    yield edit


SINGLE_LIMIT = 8000    # single edits tried at most (a count, so the result never depends on the machine)
PAIR_SEEDS = 24        # partial repairs (closest to the derivation) that the pair search starts from
PAIR_LIMIT = 1200      # pairs of edits the pair search may try per statement
PAIR_PARTNERS = 48     # closest single edits paired with each other first (outside the budget)


TAUTOLOGY_OPS = 400    # larger edited statements are not tested for being identities (none is, in practice)


def tautology(statement: Statement) -> bool:
    """Whether ``statement`` holds whatever values its symbols take (each side pair cancels to 0 by
    rational-function arithmetic, as k12 k21 / k21 = k12 does): such an edit agrees with every model
    and so repairs nothing."""
    if statement.main == sp.true:   # an Eq SymPy evaluated when the edit was built
        return True
    def cancels(e: sp.Expr) -> bool:
        if sp.count_ops(e) > TAUTOLOGY_OPS:
            return False
        try:
            return algebra.is_zero(e)
        except algebra.NotRational:   # cos θ, sin θ, ...: an identity with them as free symbols still is one
            return sp.expand(e) == 0

    try:
        pairs = statement.pairs()
        return bool(pairs) and all(cancels(l - r) for l, r in pairs)
    except (ValueError, TypeError, ZeroDivisionError, sp.PolynomialError):   # not an identity it can show
        return False


def _decoration(sym: sp.Symbol) -> str:
    """A symbol's indices and primes without its letters (``Y'_0`` -> ``0'``)."""
    return re.sub(r"[^0-9']", "", alias(sym.name))


def parallel(a: Edit, b: Edit) -> bool:
    """Whether ``b`` undoes ``a``'s slip in another family: the same change of indices or primes (``Y'_0 -> Y_0``,
    ``X'_0 -> X_0``: a prime lost on both coordinates of a point)."""
    if a.template != "replace {} by {}" or b.template != a.template:
        return False
    (x, y), (u, v) = a.objects, b.objects
    return (all(isinstance(q, sp.Symbol) for q in (x, y, u, v)) and family(x) != family(u)
            and (_decoration(x), _decoration(y)) == (_decoration(u), _decoration(v)))


def _overlap(a: tuple, b: tuple) -> bool:
    """Whether two edit sites (equation, side, path, new node) touch one subtree: one path is the other's prefix."""
    if a[:2] != b[:2]:
        return False
    n = min(len(a[2]), len(b[2]))
    return a[2][:n] == b[2][:n]


def search(statement: Statement, pool: list[sp.Symbol], mismatch: Callable[[Edit, int], float],
           factors: tuple = (), limit: int = SINGLE_LIMIT, pair_limit: int = PAIR_LIMIT,
           identities: bool = True) -> tuple[list[Edit], int, str]:
    """Edits whose statement agrees with the derivation (and, unless ``identities``, is not a
    :func:`tautology`: where the derivation says something, an edit that says nothing is no repair).

    ``mismatch(edit, n)`` is how far the edited statement is from the derivation (0 = agrees):
    with ``n > 0`` a cheap screen at ``n`` points, with ``n = 0`` the decisive check at every
    point at full precision.  Returns the confirmed edits, the number of single edits tried, and a
    sentence on the pair search or on the budget of single edits running out (else empty).
    """
    def edits_of(st: Statement) -> Iterator[Edit]:
        return candidates(st, pool, factors)

    def agrees(edit: Edit) -> bool:
        return mismatch(edit, 1) == 0 and mismatch(edit, 3) == 0 and mismatch(edit, 0) == 0 \
            and (identities or not tautology(edit.statement))

    found, partial, singles, tried = [], [], [], 0
    base = mismatch(Edit("", (), "", statement), 1)
    for edit in edits_of(statement):
        if tried == limit:
            return found, tried, f" The budget of {limit} single edits ran out before every edit was tried."
        tried += 1
        m = mismatch(edit, 1)
        if m == 0:
            if agrees(edit):
                found.append(edit)
        elif m < base:
            partial.append((m, tried, edit))
        if edit.site is not None:
            singles.append(edit)
    if found or pair_limit <= 0 or not partial:
        return found, tried, ""
    partial.sort(key=lambda x: (x[0], x[1]))
    pairs, complete, kept = 0, True, set()

    def keep(first: Edit, second: Edit) -> None:
        key = difference(statement, second.statement)
        if key not in kept and agrees(second):
            kept.add(key)
            both = f"{first.description}, and {second.description}".replace("{", "{{").replace("}", "}}")
            found.append(Edit(both, (), "", second.statement))

    closest = [e for _, _, e in partial[:PAIR_PARTNERS]]
    for r, first in enumerate(closest[:PAIR_SEEDS]):   # first, two edits that each come closer, or alike
        alike = [e for e in singles if parallel(first, e)]
        for second in dict.fromkeys(closest[r + 1:] + alike):
            if first.site is None or second.site is None or _overlap(first.site, second.site):
                continue
            pairs += 1
            keep(first, second.on(first.statement))
    budget = pairs + pair_limit
    for first in closest[:PAIR_SEEDS]:   # then each of them with any other edit, within the budget
        for second in edits_of(first.statement):
            if pairs >= budget:
                complete = False
                break
            pairs += 1
            keep(first, second)
        if not complete:
            break
    seeds = min(len(partial), PAIR_SEEDS)
    scope = (f"{pairs} pairs of edits from the {seeds} single edits that come closest (first with each other and "
             f"with the same slip made elsewhere)" + ("" if complete else f" (the budget of {pair_limit} pairs ran out)"))
    return found, tried, (f" Pairs: {len(found)} of {scope} repair it." if found else f" No pair among {scope} repairs it either.")
