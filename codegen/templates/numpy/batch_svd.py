

SIMD_SWEEPS = 4                # EQ_SIMD_SWEEPS
SIMD_RANK_RTOL = 2.0 ** -20    # EQ_SIMD_RANK_RTOL
_JACOBI_PLANES = ((0, 1, 2), (0, 2, 1), (1, 2, 0))   # (p, q, the third index o)


def _jacobi_rotate(g, V, p, q, o, t):
    """One Jacobi rotation of every matrix in the plane (p, q) of the Gram matrices g (entries (N,),
    keyed (i, j), i <= j), updating the columns p, q of V (3, 3, N): the operations of the C blocks'
    EQ_SOA_ROTATE in the same order, in place, t holding six preallocated (N,) temporaries."""
    gam, gpp, gqq = g[p, q], g[p, p], g[q, q]
    d, rr, ww, sg, c, s = t
    op, oq = g[min(o, p), max(o, p)], g[min(o, q), max(o, q)]
    numpy.subtract(gqq, gpp, out=d)
    numpy.multiply(4.0, gam, out=ww)
    ww *= gam
    numpy.multiply(d, d, out=rr)
    rr += ww
    numpy.sqrt(rr, out=rr)                                   # rr = sqrt(d^2 + 4 gam^2)
    numpy.abs(d, out=ww)
    ww += rr                                                 # ww = |d| + rr
    numpy.greater_equal(d, 0.0, out=c, casting="unsafe")
    numpy.multiply(c, 2.0, out=sg)
    sg -= 1.0                                                # sign(d), +1 at d = 0
    idle = ww == 0.0                                         # g_pq = 0 = g_qq - g_pp: the identity
    numpy.multiply(2.0, rr, out=d)
    d *= ww
    numpy.sqrt(d, out=d)
    d[idle] = 1.0                                            # q = sqrt(2 rr ww)
    numpy.multiply(2.0, gam, out=s)
    s *= sg                                                  # g2 = sign(d) 2 gam
    numpy.divide(ww, d, out=c)
    c[idle] = 1.0                                            # c = ww / q
    ww[idle] = 1.0
    numpy.divide(s, ww, out=ww)                              # t = g2 / ww
    numpy.divide(s, d, out=s)                                # s = g2 / q
    numpy.multiply(ww, gam, out=d)                           # t gam
    gpp -= d
    gqq += d
    gam.fill(0.0)
    numpy.multiply(c, op, out=d)
    numpy.multiply(s, oq, out=ww)
    numpy.multiply(s, op, out=rr)
    numpy.subtract(d, ww, out=op)
    oq *= c
    oq += rr
    vp, vq = V[:, p], V[:, q]
    cp = vp.copy()
    vp *= c
    vp -= s * vq
    vq *= c
    vq += s * cp


def _order(nrm, W, V, p, q):
    """Columns p < q of W and V (and their norms nrm) exchanged where the norm of q is larger, in
    place: by the bits (x ^= d, y ^= d with d = (x ^ y) & mask), the values numpy.where would give,
    without its cost on a mask that changes from lane to lane."""
    mask = numpy.negative((nrm[q] > nrm[p]).astype(numpy.uint64))   # all ones where exchanged
    for x, y in ((nrm[p], nrm[q]), (W[:, p], W[:, q]), (V[:, p], V[:, q])):
        x, y = x.view(numpy.uint64), y.view(numpy.uint64)
        d = numpy.bitwise_xor(x, y)
        d &= mask
        x ^= d
        y ^= d


@numpy.errstate(all="ignore")   # the rows that over- or underflow are flagged and recomputed
def svd3_jacobi(A):
    """svd3 without a LAPACK call per matrix: the C batch path's SVD (EQ_SIMD_SWEEPS fixed cyclic
    Jacobi sweeps on A^T A, the columns sorted, U from A V by Gram-Schmidt and a cross product;
    codegen/README.md, "Batch path"), one NumPy operation over all matrices per arithmetic step
    on contiguous per-entry arrays.  The rows the C blocks flag (a non-finite entry, max |A|
    outside [2^-100, 2^100], the sweeps not converged, sv3 <= EQ_SIMD_RANK_RTOL sv1) are
    recomputed by svd3."""
    a = A.reshape(-1, 9)
    n = len(a)
    x = numpy.ascontiguousarray(a.T).reshape(3, 3, n)        # x[r, k]: entry (r, k) of every A
    g = {}
    for i in range(3):
        for j in range(i, 3):
            gij = numpy.multiply(x[0, i], x[0, j])
            gij += x[1, i] * x[1, j]
            gij += x[2, i] * x[2, j]
            g[i, j] = gij
    V = numpy.zeros((3, 3, n))
    V[0, 0] = V[1, 1] = V[2, 2] = 1.0
    t = numpy.empty((6, n))
    for _ in range(SIMD_SWEEPS):
        for p, q, o in _JACOBI_PLANES:
            _jacobi_rotate(g, V, p, q, o, t)
    e2 = EPS * EPS
    converged = numpy.ones(n, dtype=bool)
    for p, q, _ in _JACOBI_PLANES:
        converged &= g[p, q] * g[p, q] <= e2 * numpy.abs(g[p, p] * g[q, q])
    W = numpy.empty((3, 3, n))                               # W = A V
    for r in range(3):
        for j in range(3):
            w = numpy.multiply(x[r, 0], V[0, j], out=W[r, j])
            w += x[r, 1] * V[1, j]
            w += x[r, 2] * V[2, j]
    nrm = numpy.sqrt((W[0] * W[0] + W[1] * W[1]) + W[2] * W[2])   # (3, N): the column norms
    _order(nrm, W, V, 0, 1)                                  # sort by decreasing norm
    _order(nrm, W, V, 1, 2)
    _order(nrm, W, V, 0, 1)
    U = numpy.empty((3, 3, n))
    u1, u2, u3 = U[:, 0], U[:, 1], U[:, 2]
    numpy.divide(W[:, 0], numpy.where(nrm[0] > 0.0, nrm[0], 1.0), out=u1)
    proj = (u1[0] * W[0, 1] + u1[1] * W[1, 1]) + u1[2] * W[2, 1]
    numpy.subtract(W[:, 1], proj * u1, out=u2)
    n2 = numpy.sqrt((u2[0] * u2[0] + u2[1] * u2[1]) + u2[2] * u2[2])
    u2 /= numpy.where(n2 > 0.0, n2, 1.0)
    for k, (i, j) in enumerate(((1, 2), (2, 0), (0, 1))):
        numpy.subtract(u1[i] * u2[j], u1[j] * u2[i], out=u3[k])
    side = (u3[0] * W[0, 2] + u3[1] * W[1, 2]) + u3[2] * W[2, 2]
    u3 *= numpy.where(side < 0.0, -1.0, 1.0)
    big = numpy.abs(a).max(axis=1)
    redo = ~(numpy.isfinite(big) & (big >= 2.0 ** -100) & (big <= 2.0 ** 100) & converged
             & (nrm[2] > SIMD_RANK_RTOL * nrm[0]))
    U, sv, V = U.transpose(2, 0, 1), nrm.T, V.transpose(2, 0, 1)
    if redo.any():
        U[redo], sv[redo], V[redo] = svd3(a[redo].reshape(-1, 3, 3))
    return U.reshape(A.shape), sv.reshape(A.shape[:-1]), V.reshape(A.shape)
