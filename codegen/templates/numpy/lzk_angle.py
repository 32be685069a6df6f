def lzk_angle(inp):
    """Turntable rotation angle from one correspondence (Li, Zang, Klette, Section 3); see eq_lzk_angle."""
    x, finite = _inputs(inp, 9)
    #@inputs@
    with numpy.errstate(all="ignore"):
        #@angle@
        sgn = numpy.where(den < 0.0, -1.0, 1.0)
        theta = 2.0 * numpy.arctan2(sgn * num, sgn * den)
        ok = numpy.hypot(num, den) > DEGENERATE_RTOL * scale
    status = numpy.where(~finite, ERR_NONFINITE, numpy.where(ok, 1, ERR_DEGENERATE))
    return _finish(theta[..., None], status)
