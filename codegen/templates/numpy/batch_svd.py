

SIMD_SWEEPS = 4                # EQ_SIMD_SWEEPS
SIMD_RANK_RTOL = 2.0 ** -20    # EQ_SIMD_RANK_RTOL
_JACOBI_PLANES = ((0, 1, 2), (0, 2, 1), (1, 2, 0))   # (p, q, the third index o)


@numpy.errstate(all="ignore")   # the rows that over- or underflow are flagged and recomputed
def svd3_jacobi(A):
    """svd3 without a LAPACK call per matrix: the C batch path's SVD (EQ_SIMD_SWEEPS fixed cyclic
    Jacobi sweeps on A^T A, one NumPy operation over all matrices per arithmetic step, the
    columns sorted, U from A V by Gram-Schmidt and a cross product; codegen/README.md, "Batch
    path").  The rows the C blocks flag (a non-finite entry, max |A| outside [2^-100, 2^100], the
    sweeps not converged, sv3 <= EQ_SIMD_RANK_RTOL sv1) are recomputed by svd3."""
    a = A.reshape(-1, 9)
    col = [a[:, k::3].T for k in range(3)]   # columns of each A, shape (3, N)
    g = {(i, j): (col[i] * col[j]).sum(axis=0) for i in range(3) for j in range(i, 3)}
    V = numpy.zeros((3, 3, len(a)))
    V[0, 0] = V[1, 1] = V[2, 2] = 1.0
    for _ in range(SIMD_SWEEPS):
        for p, q, o in _JACOBI_PLANES:
            gam, gpp, gqq = g[p, q], g[p, p], g[q, q]
            d = gqq - gpp
            rr = numpy.sqrt(d * d + 4.0 * gam * gam)
            ww = numpy.abs(d) + rr
            idle = ww == 0.0   # g_pq = 0 = g_qq - g_pp: the identity
            wq = numpy.where(idle, 1.0, ww)
            qq = numpy.where(idle, 1.0, numpy.sqrt(2.0 * rr * wq))
            g2 = numpy.where(d >= 0.0, 2.0 * gam, -2.0 * gam)
            t, c, s = g2 / wq, numpy.where(idle, 1.0, ww / qq), g2 / qq
            op, oq = (min(o, p), max(o, p)), (min(o, q), max(o, q))
            xp, xq = g[op], g[oq]
            g[p, p], g[q, q], g[p, q] = gpp - t * gam, gqq + t * gam, 0.0 * gam
            g[op], g[oq] = c * xp - s * xq, s * xp + c * xq
            vp, vq = V[:, p].copy(), V[:, q].copy()
            V[:, p], V[:, q] = c * vp - s * vq, s * vp + c * vq
    converged = numpy.ones(len(a), dtype=bool)
    for p, q, _ in _JACOBI_PLANES:
        converged &= g[p, q] ** 2 <= EPS ** 2 * numpy.abs(g[p, p] * g[q, q])
    W = numpy.einsum("nrk,kjn->rjn", a.reshape(-1, 3, 3), V)
    norm = numpy.sqrt((W * W).sum(axis=0))
    order = numpy.argsort(-norm, axis=0, kind="stable")
    W, V = numpy.take_along_axis(W, order[None], axis=1), numpy.take_along_axis(V, order[None], axis=1)
    norm = numpy.take_along_axis(norm, order, axis=0)
    u1 = W[:, 0] / numpy.where(norm[0] > 0.0, norm[0], 1.0)
    u2 = W[:, 1] - (u1 * W[:, 1]).sum(axis=0) * u1
    n2 = numpy.sqrt((u2 * u2).sum(axis=0))
    u2 = u2 / numpy.where(n2 > 0.0, n2, 1.0)
    u3 = numpy.cross(u1, u2, axis=0)
    u3 = u3 * numpy.where((u3 * W[:, 2]).sum(axis=0) < 0.0, -1.0, 1.0)
    U, sv, V = numpy.stack([u1, u2, u3], axis=1).transpose(2, 0, 1), norm.T.copy(), V.transpose(2, 0, 1)
    big = numpy.abs(a).max(axis=1)
    redo = ~(numpy.isfinite(a).all(axis=1) & (big >= 2.0 ** -100) & (big <= 2.0 ** 100) & converged
             & (sv[:, 2] > SIMD_RANK_RTOL * sv[:, 0]))
    if redo.any():
        U[redo], sv[redo], V[redo] = svd3(a[redo].reshape(-1, 3, 3))
    return U.reshape(A.shape), sv.reshape(A.shape[:-1]), V.reshape(A.shape)
