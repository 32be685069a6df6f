REFINE_ERROR = 3e-14   # as EQ_REFINE_ERROR: refine where eps l2 / sqrt(gap (l1 - l3)) exceeds it


def _planar_refine(A, sol, rows):
    """Vectorised eq_planar_refine on sol[rows] (normalised solutions, (N, 16)): one Newton step on
    kappa A = R + t n^T, R^T R = I, |n| = 1 with the residuals in twice the precision (dot2)."""
    idx = numpy.flatnonzero(rows)
    if not len(idx):
        return sol
    A, o = A[idx], sol[idx]
    R, t, n = o[:, :9].reshape(-1, 3, 3), o[:, 9:12], o[:, 12:15]
    H = R + t[:, :, None] * n[:, None, :]
    kappa = (H * A).sum(axis=(1, 2)) / (A * A).sum(axis=(1, 2))
    x = numpy.stack(numpy.broadcast_arrays(R, t[:, :, None], -kappa[:, None, None]), axis=-1)
    y = numpy.stack(numpy.broadcast_arrays(1.0, n[:, None, :], A), axis=-1)
    E = dot2(x, y)                                               # R + t n^T - kappa A
    Rc = numpy.swapaxes(R, 1, 2)                                 # Rc[:, i] is column i of R
    O = dot2(Rc[:, :, None, :], Rc[:, None, :, :], -numpy.eye(3))  # R^T R - I
    N = dot2(n, n, -1.0)
    RtE, RtA = numpy.einsum("mki,mkj->mij", R, E), numpy.einsum("mki,mkj->mij", R, A)
    b = numpy.einsum("mki,mk->mi", R, t)
    M, rhs, I3 = numpy.zeros((len(idx), 7, 7)), numpy.zeros((len(idx), 7)), numpy.eye(3)
    for r, (i, j) in enumerate(((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))):
        M[:, r, :3] = -(I3[i][None, :] * n[:, j, None] + n[:, i, None] * I3[j][None, :])
        M[:, r, 3:6] = -(b[:, i, None] * I3[j][None, :] + I3[i][None, :] * b[:, j, None])
        M[:, r, 6] = RtA[:, i, j] + RtA[:, j, i]
        rhs[:, r] = RtE[:, i, j] + RtE[:, j, i] - O[:, i, j]
    M[:, 6, 3:6] = 2.0 * n
    rhs[:, 6] = -N
    z, ok = solve(M, rhs)
    dt = numpy.einsum("mij,mj->mi", R, z[:, :3])
    Rn = R + (-E - dt[:, :, None] * n[:, None, :] - t[:, :, None] * z[:, None, 3:6] + z[:, 6, None, None] * A)
    nxt = numpy.concatenate([Rn.reshape(-1, 9), t + dt, n + z[:, 3:6]], axis=1)
    ok &= (numpy.abs(nxt - o[:, :15]) <= 1e-6 * (1.0 + numpy.abs(o[:, :15]))).all(axis=1)   # a polish only
    sol = sol.copy()
    sol[idx[ok], :15] = nxt[ok]
    return sol


def _planar_keep(sol, pts):
    """Vectorised eq_planar_keep: normalise (|n| = 1, sign) and test the points; sol is (N, 16)."""
    n = sol[:, 12:15]
    nn = numpy.linalg.norm(n, axis=-1)
    undetermined = nn == 0.0
    if pts.shape[1] == 0:
        sgn = numpy.where(n[:, 2] >= 0.0, 1.0, -1.0)
        keep = numpy.ones(len(sol), dtype=bool)
    else:
        m = numpy.concatenate([pts, numpy.ones(pts.shape[:-1] + (1,))], axis=-1)   # (N, npts, 3)
        v = numpy.einsum("nk,npk->np", n, m)
        sgn = numpy.where(v[:, 0] >= 0.0, 1.0, -1.0)
        keep = (sgn[:, None] * v > 0.0).all(axis=1)
    f = numpy.where(undetermined, 1.0, sgn * nn)
    sol = sol.copy()
    sol[:, 9:12] *= f[:, None]
    sol[:, 12:15] /= f[:, None]
    if pts.shape[1]:
        m = numpy.concatenate([pts, numpy.ones(pts.shape[:-1] + (1,))], axis=-1)
        nm = numpy.einsum("nk,npk->np", sol[:, 12:15], m)
        z2 = numpy.einsum("nk,npk->np", sol[:, 6:9], m) + sol[:, 11, None] * nm
        keep &= (z2 > 0.0).all(axis=1)
    keep = numpy.where(undetermined, True, keep) & numpy.isfinite(sol).all(axis=1)
    return sol, keep


def planar_motion(inp, npts=0):
    """Motion and plane from the pure parameters (Part II, Theorems I-III); see eq_planar_motion."""
    if not isinstance(npts, (int, numpy.integer)) or npts < 0:
        raise ValueError(f"npts must be a non-negative integer, got {npts!r}")
    x, finite = _inputs(inp, 10 + 2 * npts)
    shape = x.shape[:-1]
    x = x.reshape(-1, x.shape[-1])
    finite = finite.reshape(-1)
    tol = x[:, 9]
    A = numpy.where(finite[:, None], x[:, :9], 1.0).reshape(-1, 3, 3)
    pts = x[:, 10:].reshape(len(x), npts, 2)
    with numpy.errstate(all="ignore"):   # non-finite rows are flagged by the status, not by warnings
        if npts:   # the sign of A: (k A m)_3 > 0 at the first point (its depth at t2)
            A = A * numpy.where(A[:, 2, 0] * pts[:, 0, 0] + A[:, 2, 1] * pts[:, 0, 1] + A[:, 2, 2] < 0.0,
                                -1.0, 1.0)[:, None, None]
        e = _range_exponent(A.reshape(len(A), 9))   # 2^-e A with max |A_ij| in [1/2, 1) when out of [2^-100, 2^100]
        A = numpy.ldexp(A, -e[:, None, None])   # as eq_planar_signed: exact, and the solutions do not depend on it
        U, lam, V = svd3_jacobi(A)
        U11, U12, U13, U21, U22, U23, U31, U32, U33 = U.reshape(-1, 9).T
        V11, V12, V13, V21, V22, V23, V31, V32, V33 = V.reshape(-1, 9).T
        l1, l2, l3 = lam.T
        equal12, equal23 = l1 - l2 <= tol * l1, l2 - l3 <= tol * l1
        #@sign@
        case3, case1 = equal12 & equal23, equal12 ^ equal23
        #@theorem2@
        first = _stack(a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32, a_R33,
                       a_t1, a_t2, a_t3, a_n1, a_n2, a_n3, 2.0 + 0 * l1)
        second = _stack(b_R11, b_R12, b_R13, b_R21, b_R22, b_R23, b_R31, b_R32, b_R33,
                        b_t1, b_t2, b_t3, b_n1, b_n2, b_n3, 2.0 + 0 * l1)
        if case1.any():   # two equal singular values (Theorem I), in either order: rare, computed only then
            #@theorem1@
            sol1 = _stack(a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32, a_R33,
                          a_t1, a_t2, a_t3, a_n1, a_n2, a_n3, 1.0 + 0 * l1)
            #@theorem1_mirror@
            sol1m = _stack(a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32, a_R33,
                           a_t1, a_t2, a_t3, a_n1, a_n2, a_n3, 1.0 + 0 * l1)
            first = numpy.where(case1[:, None], numpy.where(equal12[:, None], sol1, sol1m), first)
        if case3.any():   # three equal singular values (Theorem III)
            #@theorem3@
            first = numpy.where(case3[:, None], _stack(a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32,
                                                       a_R33, *([0.0 * l1] * 6), 3.0 + 0 * l1), first)
        second = numpy.where((case3 | case1)[:, None], numpy.nan, second)
        first, keep1 = _planar_keep(first, pts)
        second, keep2 = _planar_keep(second, pts)
        gap = numpy.minimum(l1 - l2, l2 - l3)
        refine = ~(case3 | case1) & ((EPS * l2) ** 2 > REFINE_ERROR ** 2 * gap * (l1 - l3))
        first = _planar_refine(A, first, refine & keep1)
        second = _planar_refine(A, second, refine & keep2)
    keep2 &= ~(case3 | case1)
    swap = ~keep1 & keep2
    out = numpy.concatenate([numpy.where(swap[:, None], second, first), second], axis=-1)
    count = keep1.astype(int) + keep2
    status = numpy.where(count > 0, count, ERR_NO_SOLUTION)
    status = numpy.where(case3 & (s < 0.0), ERR_DEGENERATE, status)
    status = numpy.where(l2 > DEGENERATE_RTOL * l1, status, ERR_DEGENERATE)   # rank <= 1 (or A = 0)
    status = numpy.where((tol >= 0.0) & (tol < 1.0), status, ERR_ARGUMENT)
    status = numpy.where(finite, status, ERR_NONFINITE)
    out[:, 16:][~(keep1 & keep2)] = numpy.nan
    out[status < 1] = numpy.nan   # an error row is NaN throughout (both solution slots)
    return out.reshape(shape + (32,)), status.reshape(shape)
