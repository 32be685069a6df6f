def _rows(X, Y, Xp, Yp):
    """The two rows (..., 2, 9) of Part III eq. (5) for correspondences (X, Y) -> (Xp, Yp)."""
    with numpy.errstate(all="ignore"):
        #@rows@
        return numpy.stack([_stack(r1_0, r1_1, r1_2, r1_3, r1_4, r1_5, r1_6, r1_7, r1_8),
                            _stack(r2_0, r2_1, r2_2, r2_3, r2_4, r2_5, r2_6, r2_7, r2_8)], axis=-2)


def planar_pure4(inp):
    """The eight pure parameters from four correspondences (Part III); see eq_planar_pure4."""
    x, finite = _inputs(inp, 16)
    shape = x.shape[:-1]
    p = numpy.where(finite[..., None], x, 0.0).reshape(-1, 4, 4)
    r = _rows(p[..., 0], p[..., 1], p[..., 2], p[..., 3]).reshape(-1, 8, 9)
    a, ok = solve(r[..., :8], -r[..., 8])
    status = numpy.where(finite.reshape(-1), numpy.where(ok, 1, ERR_DEGENERATE), ERR_NONFINITE)
    return _finish(a.reshape(shape + (8,)), status.reshape(shape))
