def planar_three_views(inp, npts=0):
    """The unique motion from three views (Part III, Section IV); see eq_planar_three_views."""
    if not isinstance(npts, (int, numpy.integer)) or npts < 0:
        raise ValueError(f"npts must be a non-negative integer, got {npts!r}")
    x, finite = _inputs(inp, 19 + 2 * npts)
    shape = x.shape[:-1]
    x = numpy.where(finite[..., None], x, 1.0).reshape(-1, x.shape[-1])
    A1, A2, A3, A4, A5, A6, A7, A8, A9 = numpy.array(x[:, :9].T)   # contiguous rows: the inverse's operands
    with numpy.errstate(all="ignore"):
        #@inverse@
        A21 = _stack(B1, B2, B3, B4, B5, B6, B7, B8, B9)
    m, both = len(x), numpy.empty((2 * len(x), x.shape[1] - 9))   # A21's rows, then A23's, each with tol and points
    both[:m, :9], both[m:, :9], both[:m, 9:], both[m:, 9:] = A21, x[:, 9:18], x[:, 18:], x[:, 18:]
    sol, count = planar_motion(both, npts)   # one batch: its blocks and refinement shared by both decompositions
    s21, s23, n21, n23 = sol[:m].reshape(-1, 2, 16), sol[m:].reshape(-1, 2, 16), count[:m], count[m:]
    d = numpy.linalg.norm(s21[:, :, None, 12:15] - s23[:, None, :, 12:15], axis=-1)        # (N, 2, 2)
    d = numpy.where(numpy.isnan(d), numpy.inf, d).reshape(-1, 4)
    order = numpy.argsort(d, axis=1)
    best, second = numpy.take_along_axis(d, order[:, :2], axis=1).T
    bi, bj = order[:, 0] // 2, order[:, 0] % 2
    rows = numpy.arange(len(x))
    a, b = s21[rows, bi], s23[rows, bj]
    n = a[:, 12:15] + b[:, 12:15]
    with numpy.errstate(all="ignore"):   # a zero normal is flagged by the status
        n = n / numpy.linalg.norm(n, axis=-1, keepdims=True)
    out = numpy.concatenate([a[:, :12], b[:, :12], n], axis=1)
    rotation = (s21[:, 0, 15] == 3.0) | (s23[:, 0, 15] == 3.0)
    status = numpy.where(best <= THREE_VIEW_NTOL, numpy.where(second <= THREE_VIEW_NTOL, ERR_DEGENERATE, 1),
                         ERR_NO_SOLUTION)
    status = numpy.where(rotation, ERR_DEGENERATE, status)
    failed = (n21 < 0) | (n23 < 0)
    status = numpy.where(failed, numpy.where((n21 == ERR_NO_SOLUTION) | (n23 == ERR_NO_SOLUTION),
                                             ERR_NO_SOLUTION, ERR_DEGENERATE), status)
    status = numpy.where(ok, status, ERR_DEGENERATE)
    status = numpy.where((x[:, 18] >= 0.0) & (x[:, 18] < 1.0), status, ERR_ARGUMENT)
    status = numpy.where(finite.reshape(-1), status, ERR_NONFINITE)
    return _finish(out.reshape(shape + (27,)), status.reshape(shape))
