def _products_in_range(factors):
    """Vectorised eq_products_in_range: factors, a list of (binary exponent, is zero) array pairs."""
    ok = numpy.ones(factors[0][0].shape, dtype=bool)
    for mask in range(1, 1 << len(factors)):
        total = sum(e for i, (e, _) in enumerate(factors) if mask >> i & 1)
        ok &= (total >= -1018) & (total <= 1018)
    return ok | numpy.any([z for _, z in factors], axis=0)


def _ilogb(x):
    """(ilogb(x), x == 0) elementwise (exponent 0 for x = 0)."""
    zero = x == 0.0
    return numpy.where(zero, 0, numpy.frexp(x)[1] - 1), zero


def _translation_in_range(x):
    """Vectorised eq_translation_in_range: no product or quotient of the closed form leaves the
    normal range (bench/FINDINGS.md F14)."""
    a1, a2, a4, a7, a8, F = (x[..., k] for k in (0, 1, 3, 6, 7, 8))
    D, N = a1 * a8 - a2 * a7, a1 * a8 - a8 - a2 * a7
    f1, f2, f4, f7, f8, fF, fD, fN = map(_ilogb, (a1, a2, a4, a7, a8, F, D, N))
    inv = [(-f[0] - 1, numpy.zeros_like(f[1])) for f in (fF, f8, f7, fD)]   # 1/F, 1/a8, 1/a7, 1/D
    return (numpy.isfinite(D) & numpy.isfinite(N) & _products_in_range([f1, f8]) & _products_in_range([f2, f7])
            & _products_in_range([f2, inv[0], inv[1]]) & _products_in_range([f4, inv[0], inv[2]])
            & _products_in_range([f7, (f8[0], inv[3][1]), (fF[0], inv[3][1]), inv[3]])
            & _products_in_range([(fF[0], inv[3][1]), (f8[0], inv[3][1]), (f8[0], inv[3][1]), inv[3]])
            & _products_in_range([fN, inv[3]]))


def planar_translation(inp):
    """Pure translation in closed form (Part I, eq. (18) corrected); see eq_planar_translation."""
    x, finite = _inputs(inp, 9)
    #@inputs@
    with numpy.errstate(all="ignore"):
        #@translation@
        out = _stack(dxpp, dypp, app, bpp, cbar)
        # a product or quotient left the normal range: no representable, or no accurate, solution
        ok = ok & numpy.isfinite(out).all(axis=-1) & _translation_in_range(x)
    status = numpy.where(~finite, ERR_NONFINITE, numpy.where(ok, 1, ERR_DEGENERATE))
    return _finish(out, status)
