REFINE_ERROR = 3e-14   # as EQ_REFINE_ERROR: refine where eps l2 / sqrt(gap (l1 - l3)) exceeds it


def _planar_refine(A, o):
    """Vectorised eq_planar_refine of the normalised solutions o ((K, 16)) of the matrices A
    ((K, 3, 3)): one Newton step on kappa A = R + t n^T, R^T R = I, |n| = 1 with the residuals in
    twice the precision (dot2).  Returns o with the rows refined where the step is a polish."""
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
    M, rhs, I3 = numpy.zeros((len(o), 7, 7)), numpy.zeros((len(o), 7)), numpy.eye(3)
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
    o = o.copy()
    o[ok, :15] = nxt[ok]
    return o


def _planar_keep(sol, pts):
    """Vectorised eq_planar_keep, in place: the solutions sol (16 rows, one per value, each
    (..., N)) normalised (|n| = 1, the sign) and tested at the points pts ((npts, 2, N)); the same
    operations as the C.  Returns where a solution is kept (finite, and the points in front)."""
    t, nv = sol[9:12], sol[12:15]
    nn = nv[0] * nv[0]
    nn += nv[1] * nv[1]
    nn += nv[2] * nv[2]
    numpy.sqrt(nn, out=nn)
    undetermined = nn == 0.0                                 # Theorem III: t = n = 0, left as it is
    if len(pts) == 0:
        sgn = numpy.copysign(1.0, nv[2] + 0.0)               # +1 where n_3 >= 0 (-0.0 included)
        keep = True
    else:
        v = [nv[0] * X + nv[1] * Y + nv[2] for X, Y in pts]
        sgn = numpy.copysign(1.0, v[0] + 0.0)
        keep = numpy.logical_and.reduce([sgn * vi > 0.0 for vi in v])
    t *= sgn * nn + undetermined                             # t sgn nn and n sgn / nn; 1 where n = 0
    nv *= sgn / (nn + undetermined)
    if len(pts):   # depth at t2 has the sign of (H m)_3, H = R + t n^T, m = (X, Y, 1)
        depth2 = [sol[6] * X + sol[7] * Y + sol[8] + sol[11] * (nv[0] * X + nv[1] * Y + nv[2]) for X, Y in pts]
        keep &= numpy.logical_and.reduce([z > 0.0 for z in depth2])
    return (keep | undetermined) & numpy.isfinite(sol).all(axis=0)


def planar_motion(inp, npts=0):
    """Motion and plane from the pure parameters (Part II, Theorems I-III); see eq_planar_motion.
    Computed on one contiguous array per value (the inputs transposed, the SVD's entries, the
    solutions' values), the output transposed back once."""
    if not isinstance(npts, (int, numpy.integer)) or npts < 0:
        raise ValueError(f"npts must be a non-negative integer, got {npts!r}")
    x, finite = _inputs(inp, 10 + 2 * npts)
    shape = x.shape[:-1]
    x = numpy.array(x.reshape(-1, x.shape[-1]).T, order="C")   # x[k]: input value k of every row (a copy)
    finite = finite.reshape(-1)
    n = x.shape[1]
    tol, a, pts = x[9], x[:9], x[10:].reshape(npts, 2, n)    # a[3 r + k]: entry (r, k) of A
    if not finite.all():
        a[:, ~finite] = 1.0
    with numpy.errstate(all="ignore"):   # non-finite rows are flagged by the status, not by warnings
        if npts:   # the sign of A: (k A m)_3 > 0 at the first point (its depth at t2)
            a *= numpy.where(a[6] * pts[0, 0] + a[7] * pts[0, 1] + a[8] < 0.0, -1.0, 1.0)
        big = numpy.abs(a).max(axis=0)
        e = _max_exponent(big)
        far = numpy.flatnonzero(e)
        if len(far):   # 2^-e A with max |A_ij| in [1/2, 1), as eq_planar_signed: exact, and the
            a[:, far] = numpy.ldexp(a[:, far], -e[far])   # solutions do not depend on it
            big[far] = numpy.ldexp(big[far], -e[far])
        U, lam, V = _svd3_jacobi_soa(a, big)
        (U11, U12, U13), (U21, U22, U23), (U31, U32, U33) = U
        (V11, V12, V13), (V21, V22, V23), (V31, V32, V33) = V
        l1, l2, l3 = lam
        equal12, equal23 = l1 - l2 <= tol * l1, l2 - l3 <= tol * l1
        #@sign@
        case3, case1 = equal12 & equal23, equal12 ^ equal23
        #@theorem2@
        sol = numpy.empty((32, n))   # sol[16 m + k]: value k of solution m
        first, second = sol[:16], sol[16:]
        numpy.stack((a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32, a_R33,
                     a_t1, a_t2, a_t3, a_n1, a_n2, a_n3), out=first[:15])
        numpy.stack((b_R11, b_R12, b_R13, b_R21, b_R22, b_R23, b_R31, b_R32, b_R33,
                     b_t1, b_t2, b_t3, b_n1, b_n2, b_n3), out=second[:15])
        first[15] = second[15] = 2.0
        if case1.any():   # two equal singular values (Theorem I), in either order: rare, computed only then
            #@theorem1@
            sol1 = _stack(a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32, a_R33,
                          a_t1, a_t2, a_t3, a_n1, a_n2, a_n3, 1.0).T
            #@theorem1_mirror@
            sol1m = _stack(a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32, a_R33,
                           a_t1, a_t2, a_t3, a_n1, a_n2, a_n3, 1.0).T
            numpy.copyto(first, numpy.where(equal12, sol1, sol1m), where=case1)
        if case3.any():   # three equal singular values (Theorem III)
            #@theorem3@
            numpy.copyto(first, _stack(a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32, a_R33,
                                       *([0.0 * l1] * 6), 3.0).T, where=case3)
        one = case3 | case1   # a single solution
        if one.any():
            second[:, one] = numpy.nan
        both = sol.reshape(2, 16, n).transpose(1, 0, 2)     # both[k, m]: value k of solution m
        keep = _planar_keep(both, pts)
        gap = numpy.minimum(l1 - l2, l2 - l3)
        refine = ~one & ((EPS * l2) ** 2 > REFINE_ERROR ** 2 * gap * (l1 - l3))
        m, i = divmod(numpy.flatnonzero(keep & refine), n)   # solution m of row i
        if len(i):
            both[:, m, i] = _planar_refine(a[:, i].T.reshape(-1, 3, 3), both[:, m, i].T).T
    keep1, keep2 = keep
    keep2 &= ~one
    swap = ~keep1 & keep2
    if swap.any():
        first[:, swap] = second[:, swap]
    count = keep1.astype(int) + keep2
    status = numpy.where(count > 0, count, ERR_NO_SOLUTION)
    status[case3 & (s < 0.0)] = ERR_DEGENERATE
    status[~(l2 > DEGENERATE_RTOL * l1)] = ERR_DEGENERATE   # rank <= 1 (or A = 0)
    status[~((tol >= 0.0) & (tol < 1.0))] = ERR_ARGUMENT
    status[~finite] = ERR_NONFINITE
    second[:, ~(keep1 & keep2)] = numpy.nan
    sol[:, status < 1] = numpy.nan   # an error row is NaN throughout (both solution slots)
    return numpy.ascontiguousarray(sol.T).reshape(shape + (32,)), status.reshape(shape)
