def planar_translation(inp):
    """Pure translation in closed form (Part I, eq. (18) corrected); see eq_planar_translation."""
    x, finite = _inputs(inp, 9)
    #@inputs@
    with numpy.errstate(all="ignore"):
        #@translation@
        out = _stack(dxpp, dypp, app, bpp, cbar)
    ok = ok & numpy.isfinite(out).all(axis=-1)   # overflow of a quotient: no representable solution
    status = numpy.where(~finite, ERR_NONFINITE, numpy.where(ok, 1, ERR_DEGENERATE))
    return _finish(out, status)
