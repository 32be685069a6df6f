def lzk_depth(inp):
    """Turntable reconstruction from one correspondence (Li, Zang, Klette, Section 2); see eq_lzk_depth."""
    x, finite = _inputs(inp, 26)
    #@inputs@
    with numpy.errstate(all="ignore"):
        #@rays@
        #@depth@
        #@world@
        status = numpy.where(
            ~finite, ERR_NONFINITE, numpy.where(
                ~(numpy.abs(a2p) > DEGENERATE_RTOL * a2p_scale) | ~(numpy.abs(lead) > DEGENERATE_RTOL * lead_scale),
                ERR_DEGENERATE, numpy.where(
                    ~((Zk > 0.0) & (Zkp > 0.0)), ERR_NO_SOLUTION, numpy.where(
                        numpy.hypot(sin_part, cos_part) > DEGENERATE_RTOL * arm_scale, 1, ERR_DEGENERATE))))
        out = numpy.stack(numpy.broadcast_arrays(Zk, Zkp, X, Y, Z, Xp, Yp, Zp,
                                                 numpy.arctan2(sin_part, cos_part)), axis=-1)
    return _finish(out.astype(numpy.float64), status)
