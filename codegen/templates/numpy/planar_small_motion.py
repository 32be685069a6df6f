def planar_small_motion(inp):
    """Small rotation: all valid solutions from the sextic (Part I); see eq_planar_small_motion."""
    x, finite = _inputs(inp, 10)
    shape = x.shape[:-1]
    x = numpy.where(finite[..., None], x, 1.0).reshape(-1, 10)
    finite = finite.reshape(-1)
    tol = x[:, 9]
    #@inputs@
    with numpy.errstate(all="ignore"):
        #@sextic@
        roots, nroots = real_roots(_stack(d0, d1, d2, d3, d4, d5, d6))
        dxpp = roots
        a1, a2, a3, a4, a5, a6, a7, a8, F = (v[:, None] for v in (a1, a2, a3, a4, a5, a6, a7, a8, F))
        #@back@
        #@model@
        sol = _stack(dxpp, dypp, app, bpp, cbar, phi1, phi2, phi3)          # (N, 6, 8)
        m = _stack(m1, m2, m3, m4, m5, m6, m7, m8)
        good = (ok & (1.0 + cbar > 0.0) & numpy.isfinite(sol).all(axis=-1)
                & (numpy.abs(m - x[:, None, :8]) <= tol[:, None, None] * (1.0 + numpy.abs(x[:, None, :8]))).all(axis=-1))
    order = numpy.argsort(~good, axis=1, kind="stable")                     # kept solutions first, in root order
    sol = numpy.take_along_axis(sol, order[..., None], axis=1)
    count = good.sum(axis=1)
    sol[numpy.arange(6)[None, :] >= count[:, None]] = numpy.nan
    status = numpy.where(count > 0, count, ERR_NO_SOLUTION)
    # as eq_planar_small_motion: a sextic that is not finite from finite input is degenerate
    status = numpy.where(nroots < 0, numpy.where(nroots == ERR_NONFINITE, ERR_DEGENERATE, nroots), status)
    status = numpy.where((tol >= 0.0) & (tol < 1.0), status, ERR_ARGUMENT)
    status = numpy.where(finite, status, ERR_NONFINITE)
    out = sol.reshape(-1, 48)
    out[status < 1] = numpy.nan
    return out.reshape(shape + (48,)), status.reshape(shape)
