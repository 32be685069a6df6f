REFINE_ERROR = 3e-14   # as EQ_REFINE_ERROR: refine where eps l2 / sqrt(gap (l1 - l3)) exceeds it


_REFINE_PAIRS = numpy.array(((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))).T   # the rows (i, j) of R^T R = I
_REFINE_C = numpy.array([[-1.0], [0.0], [0.0], [-1.0], [0.0], [-1.0], [-1.0]])   # -delta_ij at the pairs, -1


def _planar_refine(a, o):
    """Vectorised eq_planar_refine, in place, one column per solution: the normalised solutions o
    ((16, K): value k of each in o[k]) of the matrices whose entries (r, k) are a[3 r + k] ((9, K)).
    One Newton step on kappa A = R + t n^T, R^T R = I, |n| = 1 with the residuals in twice the
    precision (dot2); o keeps the step where it is a polish.  The operations of the C, in its order."""
    (I, J), delta = _REFINE_PAIRS, numpy.eye(3)
    R, t, n = o[:9], o[9:12], o[12:15]
    Rc, count = R.reshape(3, 3, -1), o.shape[1]              # Rc[k, i]: entry (k, i) of R
    # the residuals in twice the precision (dot2): E = R + t n^T - kappa A from c = R (the C's first
    # term, R x 1, is exact: its sum is R + 0.0 and its error +0.0), then R^T R - I at the pairs and
    # n^T n - 1, three terms each
    xe, ye = _empty((2, 2, 9, count))                        # E's terms: t_i n_j, -kappa A_ij
    tr, nc = xe[0], ye[0]                                    # t_i and n_j at entry 3 i + j
    tr.reshape(3, 3, count)[...], nc.reshape(3, 3, count)[...] = t[:, None], n[None]
    kappa = ((R + tr * nc) * a).sum(axis=0) / (a * a).sum(axis=0)   # summed over the entries in order
    xe[1], ye[1] = -kappa, a
    xo, yo = _empty((2, 3, 7, count))                        # term k: R_ki R_kj at the pairs, n_k n_k
    xo[:, :6], yo[:, :6], xo[:, 6], yo[:, 6] = Rc[:, I], Rc[:, J], n, n
    E, O = dot2(xe, ye, R + 0.0), dot2(xo, yo, _REFINE_C)
    Ec, Ac = E.reshape(3, 3, -1), a.reshape(3, 3, -1)
    RtE = Rc[0, :, None] * Ec[0, None] + Rc[1, :, None] * Ec[1, None] + Rc[2, :, None] * Ec[2, None]
    RtA = Rc[0, :, None] * Ac[0, None] + Rc[1, :, None] * Ac[1, None] + Rc[2, :, None] * Ac[2, None]
    b = Rc[0] * t[0] + Rc[1] * t[1] + Rc[2] * t[2]                # R^T t
    M, rhs = numpy.zeros((7, 7, count)), numpy.empty((7, count))
    dI, dJ = delta[I][:, :, None], delta[J][:, :, None]      # row (i, j), column k: (i == k), (j == k)
    # row (i, j): -(a n^T + n a^T) - (b dn^T + dn b^T) + dkappa S(R^T A) = -O + S(R^T E)
    M[:6, :3] = -(dI * n[J][:, None] + n[I][:, None] * dJ)
    M[:6, 3:6] = -(b[I][:, None] * dJ + dI * b[J][:, None])
    M[:6, 6] = RtA[I, J] + RtA[J, I]
    rhs[:6] = RtE[I, J] + RtE[J, I] - O[:6]
    M[6, 3:6] = 2.0 * n
    rhs[6] = -O[6]
    z, ok = _solve_columns(M, rhs)
    dt = Rc[:, 0] * z[0] + Rc[:, 1] * z[1] + Rc[:, 2] * z[2]
    nxt = numpy.concatenate((R + (-E - dt.repeat(3, axis=0) * nc - tr * numpy.tile(z[3:6], (3, 1)) + z[6] * a),
                             t + dt, n + z[3:6]))
    ok &= (numpy.abs(nxt - o[:15]) <= 1e-6 * (1.0 + numpy.abs(o[:15]))).all(axis=0)   # a polish only
    o[:15, ok] = nxt[:, ok]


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
    f, g = sgn * nn, sgn / nn                                # t sgn nn and n sgn / nn; where n = 0,
    if undetermined.any():                                   # sgn nn + 1 = 1 and sgn / (nn + 1) = sgn
        f[undetermined] += 1.0
        g[undetermined] = sgn[undetermined]
    t *= f
    nv *= g
    if len(pts):   # depth at t2 has the sign of (H m)_3, H = R + t n^T, m = (X, Y, 1)
        depth2 = [sol[6] * X + sol[7] * Y + sol[8] + sol[11] * (nv[0] * X + nv[1] * Y + nv[2]) for X, Y in pts]
        keep &= numpy.logical_and.reduce([z > 0.0 for z in depth2])
    return (keep | undetermined) & numpy.isfinite(sol).all(axis=0)


BLOCK = 5000   # rows per block (a multiple of 8): a block's SVD arrays fit in L2, a call's fresh memory small


def planar_motion(inp, npts=0):
    """Motion and plane from the pure parameters (Part II, Theorems I-III); see eq_planar_motion.
    Computed block by block (BLOCK rows) on one contiguous array per value (the inputs transposed,
    the SVD's entries, the solutions' values), each block's output transposed back once; then the
    solutions near the fold are refined, all blocks' at once."""
    if not isinstance(npts, (int, numpy.integer)) or npts < 0:
        raise ValueError(f"npts must be a non-negative integer, got {npts!r}")
    x = _input_array(inp, 10 + 2 * npts)
    shape = x.shape[:-1]
    x = x.reshape(-1, x.shape[-1])
    n = len(x)
    out, status = _empty((n, 32)), numpy.empty(n, dtype=int)
    blocks = -(-n // BLOCK)   # the fewest blocks of at most BLOCK rows, of equal size (the last one shorter),
    size = 8 * -(-n // (8 * blocks)) if n else 1   # a multiple of 8, so that their rows stay aligned (_empty)
    near, kA = [numpy.empty(0, dtype=int)], [numpy.empty((9, 0))]   # per block: its rows near the fold, their k A
    for lo in range(0, n, size):
        b = slice(lo, lo + size)
        rows, a = _planar_block(x[b], npts, out[b], status[b])
        near.append(lo + rows)
        kA.append(a)
    # the kept solutions near the fold, in their slots of out (the first, and the second where there are
    # two): each is refined on its own, so refining them there is eq_planar_kept's refining before it copies
    one, a = numpy.concatenate(near), numpy.concatenate(kA, axis=1)
    if len(one):
        two = status[one] == 2
        rows, slot = numpy.concatenate((one, one[two])), numpy.repeat((0, 16), (len(one), two.sum()))
        cols = slot[:, None] + numpy.arange(16)
        o = numpy.ascontiguousarray(out[rows[:, None], cols].T)   # per value, contiguous rows
        with numpy.errstate(all="ignore"):
            _planar_refine(numpy.concatenate((a, a[:, two]), axis=1), o)
        out[rows[:, None], cols] = o.T
    return out.reshape(shape + (32,)), status.reshape(shape)


def _planar_block(x, npts, out, status):
    """planar_motion on the rows x ((B, 10 + 2 npts)) into out ((B, 32)) and status ((B,)), the
    solutions unrefined; returns the rows near the fold that have a solution, and their k A ((9, K))."""
    n = len(x)
    a = _empty((9, n))                                      # a[3 r + k]: entry (r, k) of k A (signed, scaled)
    numpy.copyto(a, x[:, :9].T)
    rest = numpy.array(x[:, 9:].T, order="C")               # tol, then the points
    big = numpy.abs(a).max(axis=0)                           # max |A_ij|, NaN where an entry is NaN
    finite = numpy.isfinite(big) & numpy.isfinite(rest).all(axis=0)
    tol, pts = rest[0], rest[1:].reshape(npts, 2, n)
    if not finite.all():
        a[:, ~finite], big[~finite] = 1.0, 1.0
    with numpy.errstate(all="ignore"):   # non-finite rows are flagged by the status, not by warnings
        if npts:   # the sign of A: (k A m)_3 > 0 at the first point (its depth at t2)
            a *= numpy.where(a[6] * pts[0, 0] + a[7] * pts[0, 1] + a[8] < 0.0, -1.0, 1.0)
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
        sol = _empty((32, n))   # sol[16 m + k]: value k of solution m (R, t, n, the case)
        first, second = sol[:16], sol[16:]
        #@theorem2@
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
    keep1, keep2 = keep
    keep2 &= ~one
    swap = ~keep1 & keep2
    if swap.any():
        first[:, swap] = second[:, swap]
    numpy.add(keep1, keep2, out=status, dtype=int)
    status[status == 0] = ERR_NO_SOLUTION
    status[case3 & (s < 0.0)] = ERR_DEGENERATE
    status[~(l2 > DEGENERATE_RTOL * l1)] = ERR_DEGENERATE   # rank <= 1 (or A = 0)
    status[~((tol >= 0.0) & (tol < 1.0))] = ERR_ARGUMENT
    status[~finite] = ERR_NONFINITE
    second[:, ~(keep1 & keep2)] = numpy.nan
    sol[:, status < 1] = numpy.nan   # an error row is NaN throughout (both solution slots)
    numpy.copyto(out, sol.T)
    near = numpy.flatnonzero(refine & (status >= 1))
    return near, a[:, near]
