"""eqaudit.algebra: FLINT's rational-function arithmetic gives SymPy's answers, or declines."""
import random

import pytest
import sympy as sp

from eqaudit import algebra
from eqaudit.models.rigid import quaternion_rotation

x, y, z = sp.symbols("x y z")


def test_factor_and_cancel_agree_with_sympy():
    cases = [(x**2 - y**2) / (x - y), (x**3 - 1) * (y + 2) / (4 * x - 4), x / 2 + sp.Rational(1, 2),
             (x * y - x * z) ** 2 / (y**2 - z**2), sp.Rational(-3, 7) * (x + y) ** 3]
    for e in cases:
        assert algebra.factor(e) == sp.factor(e)
        assert sp.expand(algebra.cancel(e) - sp.cancel(e)) == 0
        num, den = sp.fraction(algebra.cancel(e))
        assert sp.gcd(num, den).is_number  # reduced


def test_zero_test_is_exact():
    assert algebra.is_zero((x + 1) ** -2 * (x**2 + 2 * x + 1) - 1)
    assert not algebra.is_zero((x + 1) ** -2 * (x**2 + 2 * x + 1) - 1 + sp.Rational(1, 10**30))
    # nested quotients whose common denominators grow if nothing cancels
    e = sum(1 / (x + i) for i in range(8)) - sp.together(sum(1 / (x + i) for i in range(8)))
    assert algebra.is_zero(e)


def test_non_rational_input_is_declined_or_left_to_sympy():
    for e in (sp.sqrt(x) + 1, sp.cos(x) * y, sp.Float(0.5) * x):
        with pytest.raises(algebra.NotRational):
            algebra.fraction(e)
    assert algebra.factor(sp.cos(x) ** 2 - 1) == sp.factor(sp.cos(x) ** 2 - 1)
    with pytest.raises(ZeroDivisionError):
        algebra.fraction(x / (y * (y + 1) - y**2 - y))


def test_determinant_and_inverse_of_a_rational_rotation_homography():
    q = sp.symbols("q1:4")
    t, n = sp.Matrix(sp.symbols("t1:4")), sp.Matrix(sp.symbols("n1:4"))
    H = quaternion_rotation(1, *q) + t * n.T
    Hi = algebra.inverse(H)
    assert all(algebra.is_zero(e) for e in Hi * H - sp.eye(3))
    # det(R + t n^T) = 1 + n^T R^T t (the matrix determinant lemma), at exact random points too
    R = quaternion_rotation(1, *q)
    d = algebra.det(H)
    assert algebra.is_zero(d - 1 - (n.T * R.T * t)[0])
    rng = random.Random(3)
    p = {s: sp.Rational(rng.randint(-9, 9), 7) for s in (*q, *t, *n)}
    assert d.xreplace(p) == H.xreplace(p).det()
    assert Hi.xreplace(p) == H.xreplace(p).inv()
    with pytest.raises(ZeroDivisionError):
        algebra.inverse(sp.Matrix([[x, y, 1], [2 * x, 2 * y, 2], [1, z, 3]]))


def test_factor_list_is_sympys_normal_form():
    a, b = sp.symbols("a b")
    cases = [(2 * (y + 1) * (x + y) * (x - 1) * (-3 * x**2 + y), (x,)), (-(x - y) ** 2 * (y - 2) / 6, ()),
             ((a * x**2 - b) * (x + a * b) ** 3 * (a - b), (x,)), ((x**2 + 1) * (a * x - b), (x,))]
    for e, gens in cases:
        coeff, factors = sp.factor_list(e, *gens)
        mine = algebra.factor_list(e, *gens)
        assert mine[0] == coeff
        assert mine[1] == sorted(factors, key=lambda fk: sp.default_sort_key(fk[0]))


def test_evaluator_gives_the_exact_values_that_substitution_gives():
    e = [(x**2 - y) / (3 * z + 1), x * y * z - sp.Rational(5, 7), sp.Integer(4)]
    f = algebra.Evaluator(e)
    rng = random.Random(11)
    for _ in range(20):
        p = {s: sp.Rational(rng.randint(-50, 50), rng.randint(1, 30)) for s in (x, y, z)}
        if 3 * p[z] + 1 == 0:
            continue
        assert f(p) == [v.xreplace(p) for v in e]
    with pytest.raises(ZeroDivisionError):
        f({x: 1, y: 1, z: sp.Rational(-1, 3)})
