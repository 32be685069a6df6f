

SIMD_SWEEPS = 4                # EQ_SIMD_SWEEPS
SVD_RTOL = 1e-14               # EQ_SVD_RTOL
SIMD_RANK_RTOL = 2.0 ** -20    # EQ_SIMD_RANK_RTOL
_JACOBI_PLANES = ((0, 1, 2), (0, 2, 1), (1, 2, 0))   # (p, q, the third index o)


def _pair(rows, i, j):
    """Rows i < j of rows as one (2, ...) view, so that one operation updates both."""
    return rows[i:j + 1:j - i]


def _jacobi_rotate(gram, V, p, q, o, t, tv, idle):
    """One Jacobi rotation of every matrix in the plane (p, q) of the Gram matrices gram ((6, N):
    g00, g11, g22, then g_ij (i < j) in row i + j + 2), updating the columns V[p], V[q] ((3, N)
    each), in place: the C blocks' EQ_SOA_ROTATE, skipped where g_pq^2 <= EPS^2 |g_pp g_qq|
    (eq_gram_rotate's test; bench/FINDINGS.md F21).  Where no matrix skips it, _jacobi_rotation
    runs on all; where at most a quarter rotate, on theirs alone (gathered, then written back), the
    others left as they are, which is what EQ_SOA_ROTATE's identity (c = 1, s = t = +0, g_pq kept)
    does to them but for the sign of a zero off the diagonal, which no later step reads (V holds no
    -0.0: it starts as I, and c >= 1/sqrt(2) makes c v zero only where v is +0); else on all with
    the flags of the skipped ones.  t holds seven (N,) temporaries, tv two (3, N), idle (N,) bools."""
    vpq, n = _pair(V, p, q), len(idle)
    gam2, lim = t[:2]
    numpy.multiply(gram[p + q + 2], gram[p + q + 2], out=gam2)   # g_pq
    numpy.multiply(gram[p], gram[q], out=lim)
    numpy.abs(lim, out=lim)
    lim *= EPS * EPS
    numpy.less_equal(gam2, lim, out=idle)
    rotated = n - numpy.count_nonzero(idle)
    if rotated == n:
        _jacobi_rotation(gram, vpq, p, q, o, t, tv)
    elif 4 * rotated <= n:
        lanes = numpy.flatnonzero(~idle)
        g, v = numpy.take(gram, lanes, axis=1), numpy.take(vpq, lanes, axis=-1)
        _jacobi_rotation(g, v, p, q, o, t[:, :rotated], tv[..., :rotated])
        gram[:, lanes], vpq[..., lanes] = g, v
    else:
        flags = t[6]
        numpy.copyto(flags, idle)
        _jacobi_rotation(gram, vpq, p, q, o, t, tv, flags)


def _jacobi_rotation(gram, vpq, p, q, o, t, tv, idle=None):
    """EQ_SOA_ROTATE, in place, its operations in its order: with d = g_qq - g_pp,
    g2 = 2 g_pq sign(d), r = sqrt(d^2 + 4 g_pq^2) and q = sqrt(2 r (|d| + r)): c = (|d| + r) / q,
    s = g2 / q, t = g2 / (|d| + r); g_pp - t g_pq, g_qq + t g_pq, g_pq = 0, and (g_op, g_oq) and
    the columns (v_p, v_q) of V to (c x_p - s x_q, c x_q + s x_p).  gram ((6, K)) as in
    _jacobi_rotate, vpq ((2, 3, K)) the columns p, q of V; t seven (K,) temporaries, tv two
    (3, K).  idle, if given (t[6]), is 1.0 where the rotation is skipped and 0.0 elsewhere: there
    |d| + r and q^2 are multiplied by 0 and then given 1 (c = 1), g2 by 0 and given +0.0 (s = t =
    +0), g_pq kept: EQ_SOA_ROTATE's identity, without a masked store (the other values, x 1.0 and
    + 0.0, are unchanged)."""
    gpp, gqq, gam = gram[p], gram[q], gram[p + q + 2]
    x = _pair(gram, o + p + 2, o + q + 2)                    # (g_op, g_oq)
    d, g2, rr, qq, c, s, ms = t
    numpy.subtract(gqq, gpp, out=d)
    numpy.copysign(2.0, d, out=g2)     # 2 sign(d), +2 at d = 0: the diagonal never holds -0.0
    g2 *= gam
    numpy.square(t[:2], out=t[2:4])    # d^2, 4 g_pq^2 (the bits of 4.0 * gam * gam)
    numpy.add(rr, qq, out=rr)
    numpy.sqrt(rr, out=rr)
    ww = numpy.abs(d, out=d)
    ww += rr                           # |d| + r
    rr += rr
    if idle is None:
        numpy.multiply(rr, ww, out=qq)
    else:
        busy = numpy.subtract(1.0, idle, out=qq)
        ww *= busy
        g2 *= busy
        g2 += 0.0
        numpy.multiply(rr, ww, out=qq)
        qq += idle
        ww += idle
    numpy.sqrt(qq, out=qq)
    numpy.divide(t[:2], qq, out=t[4:6])   # c, s: (|d| + r, g2) / q
    numpy.divide(g2, ww, out=g2)       # t
    g2 *= gam                          # t g_pq
    gpp -= g2
    gqq += g2
    if idle is None:
        gam[...] = 0.0
    else:
        gam *= idle
    numpy.negative(s, out=ms)
    ss = t[6:4:-1]                     # (-s, s)
    tx = t[2:4]
    numpy.multiply(ss, x[::-1], out=tx)   # (-s x_q, s x_p)
    x *= c
    x += tx
    numpy.multiply(ss[:, None], vpq[::-1], out=tv)
    vpq *= c
    vpq += tv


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
    t, tv = _empty((7, n)), _empty((2, 3, n))               # the rotations' temporaries, else scratch rows
    gram = _empty((6, n))                                    # A^T A: g00, g11, g22, then g01, g02, g12
    rows = [a[3 * r:3 * r + 3] for r in range(3)]            # rows[r][k]: entry (r, k)
    _dot3(rows, rows, gram[:3], t[:3])
    _dot3([x[0, None] for x in rows], [x[1:] for x in rows], gram[3:5], t[:2])
    _dot3([x[1] for x in rows], [x[2] for x in rows], gram[5], t[0])
    cols = _empty((3, 7, n))                                 # per column j: its norm, W[:, j], V[:, j]
    V = cols[:, 4:]                                          # V[j, r]: entry (r, j), from I
    V[...] = 0.0
    V[0, 0] = V[1, 1] = V[2, 2] = 1.0
    idle = numpy.empty(n, dtype=bool)
    for _ in range(SIMD_SWEEPS):
        for p, q, o in _JACOBI_PLANES:
            _jacobi_rotate(gram, V, p, q, o, t, tv, idle)
    ok = (big >= 2.0 ** -100) & (big <= 2.0 ** 100)
    e2 = EPS * EPS
    for p, q, _ in _JACOBI_PLANES:                           # converged by eq_svd3's test
        ok &= gram[p + q + 2] * gram[p + q + 2] <= e2 * numpy.abs(gram[p] * gram[q])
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
    U = _empty((3, 3, n))                                    # U[j, r]: entry (r, j), as W and V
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
    U, sv, V = U.transpose(1, 0, 2), nrm, V.transpose(1, 0, 2)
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
    a = _empty((9, A.size // 9))                             # a[3 r + k]: entry (r, k) of every A
    numpy.copyto(a, A.reshape(-1, 9).T)
    U, sv, V = _svd3_jacobi_soa(a, numpy.abs(a).max(axis=0))
    return (U.transpose(2, 0, 1).reshape(A.shape), sv.T.reshape(A.shape[:-1]),
            V.transpose(2, 0, 1).reshape(A.shape))
