def planar_pure_lsq(inp, npts):
    """The pure parameters from N >= 4 correspondences, normalised least squares; see eq_planar_pure_lsq."""
    if not isinstance(npts, (int, numpy.integer)) or npts < 4:
        raise ValueError(f"npts must be an integer >= 4, got {npts!r}")
    x, finite = _inputs(inp, 4 * npts)
    shape = x.shape[:-1]
    p = numpy.where(finite[..., None], x, 0.0).reshape(-1, npts, 4)
    with numpy.errstate(all="ignore"):
        c1, c2 = p[..., 0:2].mean(axis=1), p[..., 2:4].mean(axis=1)
        d1 = numpy.linalg.norm(p[..., 0:2] - c1[:, None], axis=-1).mean(axis=1)
        d2 = numpy.linalg.norm(p[..., 2:4] - c2[:, None], axis=-1).mean(axis=1)
        spread = (d1 > 0) & (d2 > 0)
        s1, s2 = numpy.sqrt(2.0) / numpy.where(spread, d1, 1.0), numpy.sqrt(2.0) / numpy.where(spread, d2, 1.0)
        q1 = s1[:, None, None] * (p[..., 0:2] - c1[:, None])
        q2 = s2[:, None, None] * (p[..., 2:4] - c2[:, None])
        r = _rows(q1[..., 0], q1[..., 1], q2[..., 0], q2[..., 1]).reshape(len(p), -1, 9)
        S = numpy.einsum("nij,nik->njk", r, r)
        w, V = numpy.linalg.eigh(S)
        Hn = V[..., 0].reshape(-1, 3, 3)
        T1 = numpy.zeros((len(p), 3, 3))
        T1[:, 0, 0] = T1[:, 1, 1] = s1
        T1[:, :2, 2] = -s1[:, None] * c1
        T1[:, 2, 2] = 1.0
        T2i = numpy.zeros((len(p), 3, 3))
        T2i[:, 0, 0] = T2i[:, 1, 1] = 1.0 / s2
        T2i[:, :2, 2] = c2
        T2i[:, 2, 2] = 1.0
        H = T2i @ Hn @ T1
        h9 = H[:, 2, 2]
        ok = spread & (w[:, 1] > PIVOT_RTOL * w[:, 8]) & (numpy.abs(h9) > PIVOT_RTOL * numpy.abs(H[:, 2]).sum(axis=-1))
        a = (H.reshape(-1, 9)[:, :8] / h9[:, None])
        ok &= numpy.isfinite(a).all(axis=-1)   # beyond the double range, as eq_planar_pure_lsq (F16)
    status = numpy.where(finite.reshape(-1), numpy.where(ok, 1, ERR_DEGENERATE), ERR_NONFINITE)
    return _finish(a.reshape(shape + (8,)), status.reshape(shape))
