def _translation_accurate(x, o):
    """Vectorised eq_translation_accurate: o solves the five equations of Part I eq. (12) (phi = 0)
    that the closed form uses to 32 eps kappa (bench/FINDINGS.md F14)."""
    a1, a2, a4, a7, a8, F = (x[..., k] for k in (0, 1, 3, 6, 7, 8))
    u = 1.0 + o[..., 4]
    kappa = 1.0 + (numpy.abs(a1 * a8) + numpy.abs(a2 * a7)) / numpy.abs(a8)
    lhs = (a1 * u, a2 * u, a4 * u, a7 * F * u, a8 * F * u)
    rhs = (o[..., 2] * o[..., 0], o[..., 3] * o[..., 0], o[..., 2] * o[..., 1], o[..., 2], o[..., 3])
    coef = (numpy.abs(a1) + numpy.abs(o[..., 2]) + numpy.abs(o[..., 0]),
            numpy.abs(a2) + numpy.abs(o[..., 3]) + numpy.abs(o[..., 0]),
            numpy.abs(a4) + numpy.abs(o[..., 2]) + numpy.abs(o[..., 1]), numpy.abs(a7 * F) + 1.0, numpy.abs(a8 * F) + 1.0)
    ok = numpy.ones(u.shape, dtype=bool)
    for k in range(5):
        one = 1.0 if k == 0 else 0.0
        size = numpy.abs(lhs[k]) + numpy.abs(rhs[k]) + one
        ok &= numpy.abs(lhs[k] - rhs[k] - one) <= 32.0 * EPS * kappa * size + 2.0 ** -1070 * coef[k]
    return ok


def planar_translation(inp):
    """Pure translation in closed form (Part I, eq. (18) corrected); see eq_planar_translation."""
    x, finite = _inputs(inp, 9)
    #@inputs@
    with numpy.errstate(all="ignore"):
        #@translation@
        out = _stack(dxpp, dypp, app, bpp, cbar)
        # a quotient overflowed (no representable solution), or one underflowed (no accurate one)
        ok = ok & numpy.isfinite(out).all(axis=-1) & _translation_accurate(x, out)
    status = numpy.where(~finite, ERR_NONFINITE, numpy.where(ok, 1, ERR_DEGENERATE))
    return _finish(out, status)
