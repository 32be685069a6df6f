"""Exact arithmetic of rational functions over Q, in FLINT's multivariate polynomials.

SymPy's ``factor``, ``cancel`` and its field of rational functions are pure Python and
take seconds on the 10- to 15-variable determinants of the seeds (Part III's Lemma I);
python-flint's ``fmpq_mpoly`` does the same arithmetic in C.  :func:`fraction` writes an
expression built from symbols, rationals, ``+``, ``×`` and integer powers as a quotient of
two such polynomials; anything else (a radical, ``cos``, a float) raises
:class:`NotRational` and the caller keeps SymPy's route.  The answers are SymPy expressions.
"""
from __future__ import annotations

import flint
import sympy as sp
from flint.utils.flint_exceptions import DomainError
from sympy.core.mul import _keep_coeff


class NotRational(ValueError):
    """The expression is not a rational function of its symbols with rational coefficients."""


def _context(gens: tuple[sp.Symbol, ...]):
    return flint.fmpq_mpoly_ctx.get([f"x{i}" for i in range(max(1, len(gens)))], "lex")


def _constant(ctx, value):
    return ctx.from_dict({(0,) * ctx.nvars(): value}) if value else ctx.from_dict({})


def _build(expr: sp.Expr, ctx, index: dict, memo: dict, field: "Field | None" = None):
    """(numerator, denominator) of ``expr`` as fmpq_mpoly, without cancelling common factors.

    Within a :class:`Field` each sum is reduced to lowest terms (cheaper when its terms' values share
    large factors), and absolute values and square roots go to :meth:`Field.radical`."""
    hit = memo.get(expr)
    if hit is not None:
        return hit
    if expr.is_Symbol:
        out = (ctx.gens()[index[expr]], _constant(ctx, 1))
    elif expr.is_Rational:
        out = (_constant(ctx, flint.fmpq(int(expr.p), int(expr.q))), _constant(ctx, 1))
    elif expr.is_Add:
        num, den = _build(expr.args[0], ctx, index, memo, field)
        for a in expr.args[1:]:
            n, d = _build(a, ctx, index, memo, field)
            if d == den:
                num = num + n
            else:  # over the least common multiple, so that denominators do not grow needlessly
                g = den.gcd(d)
                num, den = num * (d / g) + n * (den / g), den * (d / g)
        if field is not None and not den.is_constant():
            g = num.gcd(den)
            num, den = num / g, den / g
        out = (num, den)
    elif expr.is_Mul:
        num, den = _build(expr.args[0], ctx, index, memo, field)
        for a in expr.args[1:]:
            n, d = _build(a, ctx, index, memo, field)
            if not d.is_constant() or not den.is_constant():  # cancel across the product
                g1, g2 = num.gcd(d), n.gcd(den)
                num, d, n, den = num / g1, d / g1, n / g2, den / g2
            num, den = num * n, den * d
        out = (num, den)
    elif expr.is_Pow and expr.exp.is_Integer:
        n, d = _build(expr.base, ctx, index, memo, field)
        e = int(expr.exp)
        if e < 0:
            if n.is_zero():
                raise ZeroDivisionError("a negative power of 0")
            n, d, e = d, n, -e
        out = (n ** e, d ** e)
    elif field is not None:
        out = field.radical(expr, memo)
    else:
        raise NotRational(f"not a rational function: {type(expr).__name__}")
    memo[expr] = out
    return out


def fraction(expr: sp.Expr, gens: tuple[sp.Symbol, ...] | None = None):
    """(numerator, denominator, gens) of ``expr`` as FLINT polynomials in ``gens`` (default: its symbols by name)."""
    expr = sp.sympify(expr)
    if gens is None:
        gens = tuple(sorted(expr.free_symbols, key=lambda s: s.name))
    ctx = _context(gens)
    num, den = _build(expr, ctx, {g: i for i, g in enumerate(gens)}, {})
    if den.is_zero():
        raise ZeroDivisionError("the denominator is identically 0")
    return num, den, gens


class Undecided(Exception):
    """The sign of a value is not fixed by the known positive quantities (``cls``: its class, a bit set)."""

    def __init__(self, cls: int):
        super().__init__(cls)
        self.cls = cls


class Field:
    """Rational functions of ``gens`` over Q in which named symbols stand for fixed elements.

    Each value of ``values`` (symbol -> rational function of ``gens``) is reduced to lowest terms
    once; an expression in those symbols is then built on the reduced values, with no substituted
    SymPy expression in between (substituting a model's values multiplies out large products first).

    ``positive`` lists expressions (in the same symbols) known to be > 0 where the values are used.
    They decide signs: |g| and sqrt(h^2) = |h| are ±g, ±h when g (h) is, up to squares, factors with
    even exponents and positive coefficients, and a constant, a product of powers of those quantities.
    Signs they leave open fall into classes (the odd-multiplicity factors modulo theirs, over GF(2));
    :meth:`is_zero` then proves the expression 0 for every sign of every class it meets.
    """

    def __init__(self, gens: tuple[sp.Symbol, ...], values: dict, positive: tuple = ()):
        self.ctx = _context(gens)
        self.index = {g: i for i, g in enumerate(gens)}
        self.factors: list = []   # the irreducible factors met, bit i of a class is factors[i]
        self.basis: list = []     # (pivot, (odd factors, sign)) of products of the positive quantities, echelon form
        self.signs: dict = {}     # the sign given to each open class in the current case of is_zero
        self.values, memo = {}, {}
        for sym, v in values.items():
            num, den = _build(sp.sympify(v), self.ctx, self.index, memo, self)
            if den.is_zero():
                raise ZeroDivisionError(f"the value of {sym} has a denominator identically 0")
            g = num.gcd(den)
            self.values[sym] = (num / g, den / g)
        for e in positive:
            bits, sign = self._odd(*_build(sp.sympify(e), self.ctx, self.index, dict(self.values), self))
            self._add_positive(bits, sign)

    def is_zero(self, *exprs: sp.Expr) -> bool:
        """Whether every one of ``exprs`` (in ``gens`` and the named symbols) is identically 0, for every sign of
        the classes :attr:`positive` leaves open; raises :class:`NotRational` outside the rational functions and
        their absolute values and square roots, KeyError for a symbol that is neither, ZeroDivisionError for 1/0."""
        return self._zero([sp.sympify(e) for e in exprs], dict(self.values))

    def _zero(self, exprs: list, memo: dict) -> bool:
        """:meth:`is_zero` with the signs of :attr:`signs`; ``memo`` holds what was built before a class opened
        (none of it depends on that class's sign), and each sign continues from a copy of it."""
        try:
            return all(_build(e, self.ctx, self.index, memo, self)[0].is_zero() for e in exprs)
        except Undecided as undecided:
            try:
                for sign in (1, -1):
                    self.signs[undecided.cls] = sign
                    if not self._zero(exprs, dict(memo)):
                        return False
                return True
            finally:
                del self.signs[undecided.cls]

    def radical(self, expr: sp.Expr, memo: dict):
        """(numerator, denominator) of |g|, or of sqrt(g)^p for ``expr`` a power with exponent p/2."""
        is_abs = isinstance(expr, sp.Abs)
        if not (is_abs or expr.is_Pow and expr.exp.is_Rational and expr.exp.q == 2):
            raise NotRational(f"not a rational function: {type(expr).__name__}")
        num, den = _build(expr.args[0], self.ctx, self.index, memo, self)
        if not is_abs:
            try:
                num = (num * den).sqrt()  # sqrt(num/den) = |sqrt(num den)/den|
            except DomainError as exc:    # not a perfect square
                raise NotRational("the square root of a non-square") from exc
        if not num.is_zero():
            num = self.sign(num, den) * num
        if is_abs:
            return num, den
        p = int(expr.exp * 2)
        if p < 0:
            if num.is_zero():
                raise ZeroDivisionError("a negative power of 0")
            num, den, p = den, num, -p
        return num ** p, den ** p

    def sign(self, num, den) -> int:
        """The sign of num/den (where it is not 0), from the positive quantities and the current case."""
        bits, sign = self._odd(num, den)
        for pivot, (vec, vsign) in self.basis:
            if bits >> pivot & 1:
                bits, sign = bits ^ vec, sign * vsign
        if bits and bits not in self.signs:
            raise Undecided(bits)
        return sign * self.signs.get(bits, 1)

    def _odd(self, num, den) -> tuple[int, int]:
        """(the bit set of the factors of num/den with odd exponents, the sign of its constant), factors that
        are evidently positive (even exponents, positive coefficients) left out."""
        if num.is_zero():
            raise ZeroDivisionError("the sign of 0")
        bits, sign = 0, 1
        for p in (num, den):
            const, facs = p.factor()
            sign *= 1 if const > 0 else -1
            for f, k in facs:
                if k % 2 and not _evidently_positive(f):
                    i = next((j for j, h in enumerate(self.factors) if h == f), None)
                    if i is None:
                        i = len(self.factors)
                        self.factors.append(f)
                    bits ^= 1 << i
        return bits, sign

    def _add_positive(self, bits: int, sign: int) -> None:
        for pivot, (vec, vsign) in self.basis:
            if bits >> pivot & 1:
                bits, sign = bits ^ vec, sign * vsign
        if bits:
            self.basis.append((bits.bit_length() - 1, (bits, sign)))
            self.basis.sort(reverse=True, key=lambda b: b[0])
        elif sign < 0:
            raise ValueError("the quantities declared positive contradict each other")


def _evidently_positive(p) -> bool:
    """Every exponent even and every coefficient positive: p > 0 wherever it is not 0."""
    return all(c > 0 for c in p.to_dict().values()) and all(k % 2 == 0 for m in p.to_dict() for k in m)


def solve_linear(expr: sp.Expr, var: sp.Symbol) -> sp.Expr:
    """The root -c0/c1 of ``expr`` = c1 var + c0, which the model makes linear in ``var`` (else AssertionError)."""
    p = sp.Poly(expr, var)
    if p.degree() != 1:
        raise AssertionError(f"{expr} is not linear in {var}")
    c1, c0 = p.all_coeffs()
    return -c0 / c1


def is_zero(expr: sp.Expr) -> bool:
    """Whether the rational function ``expr`` is identically 0 (raises :class:`NotRational`)."""
    num, _, _ = fraction(expr)
    return num.is_zero()


def as_expr(p, gens) -> sp.Expr:
    """The FLINT polynomial ``p`` in ``gens`` as an (expanded) SymPy expression."""
    terms = []
    for monom, c in p.to_dict().items():
        term = sp.Rational(int(c.p), int(c.q))
        for g, k in zip(gens, monom):
            if k:
                term *= g ** int(k)
        terms.append(term)
    return sp.Add(*terms)


def cancel(expr: sp.Expr) -> sp.Expr:
    """``expr`` as one reduced quotient p/q (numerator and denominator expanded), as :func:`sympy.cancel` gives it."""
    try:
        num, den, gens = fraction(expr)
    except NotRational:
        return sp.cancel(expr)
    return _quotient(num, den, gens)


def _factored(p, gens) -> sp.Expr:
    const, factors = p.factor()
    return _keep_coeff(sp.Rational(int(const.p), int(const.q)), sp.Mul(*[as_expr(f, gens) ** int(k) for f, k in factors]))


def factor(expr: sp.Expr) -> sp.Expr:
    """``expr`` factored into irreducibles over Q (numerator over denominator); SymPy's ``factor`` otherwise."""
    try:
        num, den, gens = fraction(expr)
    except NotRational:
        return sp.factor(expr)
    if num.is_zero():
        return sp.S.Zero
    g = num.gcd(den)
    return _factored(num / g, gens) / _factored(den / g, gens)


def det(matrix: sp.MatrixBase) -> sp.Expr:
    """The determinant of a square matrix of rational functions, as one reduced quotient (fraction-free elimination)."""
    from sympy.polys.matrices import DomainMatrix
    dm = DomainMatrix.from_Matrix(sp.Matrix(matrix))
    if dm.domain.is_EX:  # radicals, trigonometric functions: no polynomial domain
        return sp.cancel(sp.Matrix(matrix).det(method="berkowitz"))
    return cancel(dm.domain.to_sympy(dm.det()))


def _quotient(num, den, gens) -> sp.Expr:
    g = num.gcd(den)
    num, den = num / g, den / g
    lc = den.leading_coefficient()
    return as_expr(num / lc, gens) / as_expr(den / lc, gens)


def inverse(matrix: sp.MatrixBase) -> sp.Matrix:
    """The inverse of a 3 × 3 matrix of rational functions, each entry one reduced quotient (the adjugate over the determinant)."""
    M = sp.Matrix(matrix)
    if M.shape != (3, 3):
        raise ValueError("inverse: a 3 x 3 matrix is expected")
    gens = tuple(sorted(M.free_symbols, key=lambda s: s.name))
    ctx, index, memo = _context(gens), {g: i for i, g in enumerate(gens)}, {}
    parts = [_build(e, ctx, index, memo) for e in M]
    common = _constant(ctx, 1)
    for _, den in parts:
        common = common * (den / common.gcd(den))
    P = [num * (common / den) for num, den in parts]  # M = P / common, P polynomial
    cof = [[P[(r + 1) % 3 * 3 + (c + 1) % 3] * P[(r + 2) % 3 * 3 + (c + 2) % 3]
            - P[(r + 1) % 3 * 3 + (c + 2) % 3] * P[(r + 2) % 3 * 3 + (c + 1) % 3] for c in range(3)] for r in range(3)]
    detP = P[0] * cof[0][0] + P[1] * cof[0][1] + P[2] * cof[0][2]
    if detP.is_zero():
        raise ZeroDivisionError("the matrix is singular")
    return sp.Matrix(3, 3, lambda i, j: _quotient(cof[j][i] * common, detP, gens))


def _leading_sign(p: sp.Expr, gens: tuple) -> int:
    return 1 if sp.Poly(p, *gens).LC() > 0 else -1


def factor_list(expr: sp.Expr, *gens: sp.Symbol) -> tuple[sp.Expr, list[tuple[sp.Expr, int]]]:
    """:func:`sympy.factor_list` of a polynomial with rational coefficients, by FLINT (the same
    coefficient and factors; their order is SymPy's sort key, not necessarily SymPy's order).

    As in SymPy, with ``gens`` the factors free of them go into the coefficient and each factor
    is written collected in ``gens``; every factor is primitive with a positive leading
    coefficient (``gens`` first, the other symbols after them in SymPy's order).
    """
    expr = sp.sympify(expr)
    try:
        num, den, syms = fraction(expr)
    except NotRational:
        return sp.factor_list(expr, *gens)
    if not den.is_constant() or not syms:
        return sp.factor_list(expr, *gens)
    order = tuple(gens) + tuple(sorted(set(syms) - set(gens), key=sp.default_sort_key))
    const, factors = num.factor()
    lc = den.leading_coefficient()
    coeff = sp.Rational(int(const.p), int(const.q)) / sp.Rational(int(lc.p), int(lc.q))
    out = []
    for f, k in factors:
        e = as_expr(f, syms)
        if _leading_sign(e, order) < 0:
            e, coeff = -e, -coeff if k % 2 else coeff
        if gens and not e.has(*gens):
            coeff *= e ** int(k)
        else:
            out.append((sp.Poly(e, *gens).as_expr() if gens else e, int(k)))
    return coeff, sorted(out, key=lambda fk: sp.default_sort_key(fk[0]))


class Evaluator:
    """Exact values of fixed rational functions at many rational points (each written once in FLINT;
    :meth:`sympy.Basic.xreplace` rebuilds the whole tree at every point)."""

    def __init__(self, exprs):
        self.exprs = [sp.sympify(e) for e in exprs]
        self.gens = tuple(sorted(set().union(*(e.free_symbols for e in self.exprs)), key=lambda s: s.name))
        self.parts = [fraction(e, self.gens)[:2] for e in self.exprs]

    def __call__(self, point: dict) -> list[sp.Rational]:
        """The values at ``point`` (symbol -> rational; every symbol of the expressions)."""
        vals = [sp.Rational(point[g]) for g in self.gens]
        args = [flint.fmpq(int(v.p), int(v.q)) for v in vals] or [flint.fmpq(0)]
        out = []
        for num, den in self.parts:
            d = den(*args)
            if d == 0:
                raise ZeroDivisionError("division by zero")
            v = num(*args) / d
            out.append(sp.Rational(int(v.p), int(v.q)))
        return out
