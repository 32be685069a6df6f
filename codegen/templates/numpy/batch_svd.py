

SIMD_SWEEPS = 4                # EQ_SIMD_SWEEPS
SVD_RTOL = 1e-14               # EQ_SVD_RTOL
SIMD_RANK_RTOL = 2.0 ** -20    # EQ_SIMD_RANK_RTOL
_JACOBI_PLANES = ((0, 1, 2), (0, 2, 1), (1, 2, 0))   # (p, q, the third index o)


def _jacobi_rotate(g, V, p, q, o, t, tv):
    """One Jacobi rotation of every matrix in the plane (p, q) of the Gram matrices g (entries (N,),
    keyed (i, j), i <= j), updating the columns V[p], V[q] ((3, N) each), in place: the operations
    of the C blocks' EQ_SOA_ROTATE in its order (c = (|d| + r) / q, s = g2 / q, t = g2 / (|d| + r)
    with d = g_qq - g_pp, r = sqrt(d^2 + 4 g_pq^2), g2 = 2 g_pq sign(d), q = sqrt(2 r (|d| + r))),
    skipped where g_pq^2 <= EPS^2 |g_pp g_qq| (eq_gram_rotate's test; bench/FINDINGS.md F21).  The
    flag idle, 1.0 there and 0.0 elsewhere, and busy = 1 - idle give EQ_SOA_ROTATE's identity
    (c = 1, s = t = +0, g_pq kept) without a masked store: busy multiplies |d| + r and g2, idle is
    then added to |d| + r and to q^2 (so both are 1 and c = 1), and + 0.0 turns g2's -0.0 into the
    +0.0 that s and t get.  Where busy, g_pq != 0 and x 1.0, + 0.0 change no bit: the C's values.
    t holds seven (N,) temporaries, tv two (3, N)."""
    gam, gpp, gqq = g[p, q], g[p, p], g[q, q]
    op, oq = g[min(o, p), max(o, p)], g[min(o, q), max(o, q)]
    d, g2, rr, ww, idle, c, s = t
    numpy.subtract(gqq, gpp, out=d)
    numpy.copysign(2.0, d, out=g2)     # 2 sign(d), +2 at d = 0: the diagonal never holds -0.0
    g2 *= gam
    numpy.multiply(d, d, out=rr)
    numpy.multiply(g2, g2, out=c)      # 4 g_pq^2, the bits of 4.0 * gam * gam
    rr += c
    numpy.sqrt(rr, out=rr)
    numpy.abs(d, out=ww)
    ww += rr                           # |d| + r
    numpy.multiply(gam, gam, out=s)
    numpy.multiply(gpp, gqq, out=c)
    numpy.abs(c, out=c)
    c *= EPS * EPS
    numpy.less_equal(s, c, out=idle, casting="unsafe")
    busy = numpy.subtract(1.0, idle, out=d)
    rr += rr
    ww *= busy                         # |d| + r, 0 where idle
    numpy.multiply(rr, ww, out=s)
    s += idle
    numpy.sqrt(s, out=s)               # q, 1 where idle
    ww += idle                         # 1 where idle
    numpy.divide(ww, s, out=c)         # c, 1 where idle
    g2 *= busy
    g2 += 0.0                          # g2, +0.0 where idle
    numpy.divide(g2, s, out=s)         # s, +0.0 where idle
    numpy.divide(g2, ww, out=g2)       # t, +0.0 where idle
    g2 *= gam                          # t g_pq
    gpp -= g2
    gqq += g2
    gam *= idle
    gam += 0.0
    numpy.multiply(s, oq, out=rr)      # (g_op, g_oq) <- (c g_op - s g_oq, s g_op + c g_oq)
    numpy.multiply(s, op, out=ww)
    op *= c
    op -= rr
    oq *= c
    oq += ww
    vp, vq = V[p], V[q]
    sq, sp = tv
    numpy.multiply(s, vq, out=sq)
    numpy.multiply(s, vp, out=sp)
    vp *= c
    vp -= sq
    vq *= c
    vq += sp


def _order(cols, p, q):
    """Columns p < q exchanged where the norm of q is larger, in place: cols[j] ((7, N)) holds the
    norm of column j, then that column of W and of V.  By the bits (x ^= d, y ^= d with
    d = (x ^ y) & mask): the values numpy.where would give, without its cost on a mask that
    changes from matrix to matrix."""
    mask = numpy.negative((cols[q, 0] > cols[p, 0]).astype(numpy.uint64))   # all ones where exchanged
    x, y = cols[p].view(numpy.uint64), cols[q].view(numpy.uint64)
    d = numpy.bitwise_xor(x, y)
    d &= mask
    x ^= d
    y ^= d


def _dot3(x, y, out, tmp):
    """x[0] y[0] + x[1] y[1] + x[2] y[2] over the matrices (x, y: three (N,) rows, or three
    stacks of rows broadcast together, for several dot products in each operation), summed left
    to right as the C blocks' dot products, into out (tmp: scratch of out's shape)."""
    numpy.multiply(x[0], y[0], out=out)
    out += numpy.multiply(x[1], y[1], out=tmp)
    out += numpy.multiply(x[2], y[2], out=tmp)
    return out


@numpy.errstate(all="ignore")   # the rows that over- or underflow are flagged and recomputed
def _svd3_jacobi_soa(a, big):
    """The SVD of the matrices whose entries (r, k) are a[3 r + k] ((9, N), contiguous rows), big
    their max |A_ij| (NaN where an entry is not finite): (U (3, 3, N), sv (3, N), V (3, 3, N)),
    entry (i, j) of every U in U[i, j]; see svd3_jacobi."""
    n = a.shape[1]
    t, tv = numpy.empty((7, n)), numpy.empty((2, 3, n))     # the rotations' temporaries, else scratch rows
    gram = numpy.empty((6, n))
    g = dict(zip(((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)), gram))   # g[i, j]: entry (i, j) of A^T A, i <= j
    for i, gi in enumerate((gram[:3], gram[3:5], gram[5:])):   # column i of A with columns i, ..., 2
        _dot3(a[i::3, None], [a[3 * r + i:3 * r + 3] for r in range(3)], gi, t[:len(gi)])
    cols = numpy.zeros((3, 7, n))                            # per column j: its norm, W[:, j], V[:, j]
    V = cols[:, 4:]                                          # V[j, r]: entry (r, j)
    V[0, 0] = V[1, 1] = V[2, 2] = 1.0
    for _ in range(SIMD_SWEEPS):
        for p, q, o in _JACOBI_PLANES:
            _jacobi_rotate(g, V, p, q, o, t, tv)
    ok = (big >= 2.0 ** -100) & (big <= 2.0 ** 100)
    e2 = EPS * EPS
    for p, q, _ in _JACOBI_PLANES:                           # converged by eq_svd3's test
        ok &= g[p, q] * g[p, q] <= e2 * numpy.abs(g[p, p] * g[q, q])
    W, nrm = cols[:, 1:4], cols[:, 0]                        # W = A V, W[j, r]: entry (r, j)
    for j in range(3):                                       # rows r of A times column j of V
        _dot3((a[0::3], a[1::3], a[2::3]), V[j, :, None], W[j], tv[0])
    Wr = W.transpose(1, 0, 2)                                # Wr[r, j]: entry (r, j)
    _dot3(Wr, Wr, nrm, tv[0])
    numpy.sqrt(nrm, out=nrm)
    _order(cols, 0, 1)                                       # sort by decreasing norm
    _order(cols, 1, 2)
    _order(cols, 0, 1)
    ok &= nrm[2] > SIMD_RANK_RTOL * nrm[0]
    U = numpy.empty((3, 3, n))                               # U[j, r]: entry (r, j), as W and V
    u1, u2, u3 = U
    tmp, nz, proj, n2, side, dropped, p = t                  # nz: the norm, 1 where it is 0
    numpy.equal(nrm[0], 0.0, out=nz, casting="unsafe")
    nz += nrm[0]
    numpy.divide(W[0], nz, out=u1)
    _dot3(u1, W[1], proj, tmp)
    numpy.multiply(proj, u1, out=u2)
    numpy.subtract(W[1], u2, out=u2)
    _dot3(u2, u2, n2, tmp)
    numpy.sqrt(n2, out=n2)
    numpy.equal(n2, 0.0, out=nz, casting="unsafe")
    nz += n2
    u2 /= nz
    for k, (i, j) in enumerate(((1, 2), (2, 0), (0, 1))):
        numpy.multiply(u1[i], u2[j], out=u3[k])
        u3[k] -= numpy.multiply(u1[j], u2[i], out=tmp)
    _dot3(u3, W[2], side, tmp)
    numpy.abs(proj, out=dropped)                             # the components of A V that U diag(sv) drops (F19)
    for u in (u1, u2):
        _dot3(u, W[2], p, tmp)
        dropped += numpy.abs(p, out=p)
    ok &= dropped <= 0.25 * SVD_RTOL * big
    u3 *= numpy.copysign(1.0, side, out=side)                # side 0 only where sv3 = 0: flagged
    U, sv, V = U.transpose(1, 0, 2), nrm.copy(), V.transpose(1, 0, 2)
    redo = numpy.flatnonzero(~ok)
    if len(redo):
        Ur, sr, Vr = svd3(a[:, redo].T.reshape(-1, 3, 3))
        U[..., redo], sv[:, redo], V[..., redo] = Ur.transpose(1, 2, 0), sr.T, Vr.transpose(1, 2, 0)
    return U, sv, V


def svd3_jacobi(A):
    """svd3 without a LAPACK call per matrix: the C batch path's SVD (EQ_SIMD_SWEEPS fixed cyclic
    Jacobi sweeps on A^T A, the columns sorted, U from A V by Gram-Schmidt and a cross product;
    codegen/README.md, "Batch path"), one NumPy operation over all matrices per arithmetic step
    on contiguous per-entry arrays.  The rows the C blocks flag (a non-finite entry, max |A|
    outside [2^-100, 2^100], the sweeps not converged, sv3 <= EQ_SIMD_RANK_RTOL sv1, components
    of A V that U diag(sv) drops above EQ_SVD_RTOL |A| / 4) are recomputed by svd3."""
    a = numpy.ascontiguousarray(A.reshape(-1, 9).T)          # a[3 r + k]: entry (r, k) of every A
    U, sv, V = _svd3_jacobi_soa(a, numpy.abs(a).max(axis=0))
    return (U.transpose(2, 0, 1).reshape(A.shape), sv.T.reshape(A.shape[:-1]),
            V.transpose(2, 0, 1).reshape(A.shape))
