"""Property tests (hypothesis) on the real-root kernels of the sextic (Part I, eq. (14)): the
C eq_real_roots (Sturm, bisection, Newton) and the NumPy real_roots return every real root
of a polynomial built from chosen roots, ascending and distinct, and nothing else; the
failures found earlier (bench/FINDINGS.md F2, F3, since fixed) are regression tests."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eqaudit.codegen.bindings import library, numpy_solvers

LIB, NP = library(), numpy_solvers()
root = st.floats(-3, 3, allow_nan=False)


def poly(real, pairs, scale):
    """coef[i] of x^i for the given real roots and complex pairs a +- b i (b >= 0.3)."""
    z = list(real) + [complex(a, b) for a, b in pairs] + [complex(a, -b) for a, b in pairs]
    return np.real(np.polynomial.polynomial.polyfromroots(z)) * scale


@settings(max_examples=200, deadline=None)
@given(st.lists(root, min_size=0, max_size=6, unique=True), st.data(), st.floats(0.1, 10))
def test_every_separated_real_root_is_found(real, data, scale):
    real = sorted(real)
    if any(b - a < 1e-2 for a, b in zip(real, real[1:])):   # well separated (see F3 for closer ones)
        real = real[:1]
    pairs = data.draw(st.lists(st.tuples(root, st.floats(0.3, 3)), min_size=(6 - len(real)) // 2,
                               max_size=(6 - len(real)) // 2))
    c = poly(real, pairs, scale)
    for name, (r, n) in (("C", LIB.real_roots(c)), ("NumPy", tuple(np.asarray(v) for v in NP.real_roots(c)))):
        r = np.asarray(r, dtype=float)[: int(n)]
        assert int(n) == len(real), (name, c.tolist(), r, real)
        assert np.all(np.diff(r) > 0), (name, r)
        assert np.abs(r - real).max(initial=0) <= 1e-9 * (1 + np.abs(real).max(initial=0)), (name, r, real)


def test_finding_f3_close_roots_kept():
    c = [432.5838863920722, 164.61988765734932, -364.32437011080754, -100.67995316601134,
         42.21606356466978, 25.61133029950937, 6.474335000416325]
    r, n = LIB.real_roots(c)
    assert n == 4 and np.allclose(r, [-2.46395544, -1.05378209, 1.54004194, 1.54024079], atol=1e-7), (r, n)


def test_finding_f2_no_duplicate_non_roots():
    c = np.array([480086261847928.12, 120672212919.75195, 9.6662197034963473, -1.481189514352265e+18,
                  9.8263128456806189e-20, 0, 0, 0, 0])
    r, n = LIB.real_roots(c)
    assert np.all(np.diff(r) > 0), r
    p = np.polynomial.polynomial.polyval(r, c)
    dp = np.polynomial.polynomial.polyval(r, np.polynomial.polynomial.polyder(c))
    assert np.all(np.abs(p) <= 1e-6 * (np.abs(dp) * np.abs(r) + np.abs(c).sum())), (r, p)
