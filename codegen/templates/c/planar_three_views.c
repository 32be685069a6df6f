/* The argument checks of eq_planar_three_views and A21 = A12^-1 (Part III eq. (36)): 0 or an error code. */
static int eq_three_views_inverse(int npts, const double *EQ_RESTRICT in, double *EQ_RESTRICT A21)
{
    const double tol = in[18];
    if (npts < 0)
        return EQ_ERR_ARGUMENT;
    if (!eq_finite(in, 19 + 2 * (size_t)npts))
        return EQ_ERR_NONFINITE;
    if (!(tol >= 0.0 && tol < 1.0))
        return EQ_ERR_ARGUMENT;
    {
        const double A1 = in[0], A2 = in[1], A3 = in[2], A4 = in[3], A5 = in[4], A6 = in[5];
        const double A7 = in[6], A8 = in[7], A9 = in[8];
        /*@inverse@*/
        const double b[9] = {B1, B2, B3, B4, B5, B6, B7, B8, B9};
        if (!ok)
            return EQ_ERR_DEGENERATE;
        memcpy(A21, b, sizeof b);
    }
    return 0;
}

/* The last step of eq_planar_three_views: the n21 solutions s21 of A21 and the n23 solutions s23
 * of A23 (or their error codes, as eq_planar_motion returns them) paired by their normals at t2. */
static int eq_three_views_pair(int n21, const double *s21, int n23, const double *s23, double *EQ_RESTRICT out)
{
    double best = INFINITY, second = INFINITY;
    int i, j, bi = -1, bj = -1;
    if (n21 < 0 || n23 < 0)
        return n21 == EQ_ERR_NO_SOLUTION || n23 == EQ_ERR_NO_SOLUTION ? EQ_ERR_NO_SOLUTION : EQ_ERR_DEGENERATE;
    if (s21[15] == 3.0 || s23[15] == 3.0) /* a pure rotation leaves the normal undetermined */
        return EQ_ERR_DEGENERATE;
    for (i = 0; i < n21; ++i) {
        for (j = 0; j < n23; ++j) {
            const double *na = s21 + 16 * i + 12, *nb = s23 + 16 * j + 12;
            const double d = sqrt((na[0] - nb[0]) * (na[0] - nb[0]) + (na[1] - nb[1]) * (na[1] - nb[1]) +
                                  (na[2] - nb[2]) * (na[2] - nb[2]));
            if (d < best) {
                second = best;
                best = d;
                bi = i;
                bj = j;
            } else if (d < second) {
                second = d;
            }
        }
    }
    if (!(best <= EQ_THREE_VIEW_NTOL))
        return EQ_ERR_NO_SOLUTION;
    if (second <= EQ_THREE_VIEW_NTOL)
        return EQ_ERR_DEGENERATE;
    memcpy(out, s21 + 16 * bi, 12 * sizeof(double));
    memcpy(out + 12, s23 + 16 * bj, 12 * sizeof(double));
    for (i = 0; i < 3; ++i)
        out[24 + i] = 0.5 * (s21[16 * bi + 12 + i] + s23[16 * bj + 12 + i]);
    {
        const double nn = sqrt(out[24] * out[24] + out[25] * out[25] + out[26] * out[26]);
        for (i = 0; i < 3; ++i)
            out[24 + i] /= nn;
    }
    return 1;
}

int eq_planar_three_views(int npts, const double *EQ_RESTRICT in, double *EQ_RESTRICT out)
{
    double A21[9], s21[32], s23[32];
    const int rc = eq_three_views_inverse(npts, in, A21);
    int n21, n23;
    if (rc)
        return rc;
    n21 = eq_planar_motion_core(A21, in[18], npts, in + 19, s21);
    n23 = eq_planar_motion_core(in + 9, in[18], npts, in + 19, s23);
    return eq_three_views_pair(n21, s21, n23, s23, out);
}

/* EQ_SIMD_W instances at a time (npts <= EQ_THREE_VIEW_BLOCK_PTS): both decompositions of the
 * block by eq_planar_motion_batch, on the rows {A21 or A23, tol, points} that eq_planar_motion
 * takes (its checks pass wherever eq_three_views_inverse's do, so its statuses are those of
 * eq_planar_motion_core), then paired per instance; the last instances, and every instance
 * when npts is larger, by eq_planar_three_views. */
void eq_planar_three_views_batch(size_t n, int npts, const double *EQ_RESTRICT in, double *EQ_RESTRICT out,
                                 int *EQ_RESTRICT status)
{
    const size_t w = 19 + 2 * (size_t)(npts > 0 ? npts : 0), wm = w - 9, np = 2 * (size_t)(npts > 0 ? npts : 0);
    size_t i = 0;
    for (; npts >= 0 && npts <= EQ_THREE_VIEW_BLOCK_PTS && i + EQ_SIMD_W <= n; i += EQ_SIMD_W) {
        double m21[EQ_SIMD_W * (10 + 2 * EQ_THREE_VIEW_BLOCK_PTS)], m23[EQ_SIMD_W * (10 + 2 * EQ_THREE_VIEW_BLOCK_PTS)];
        double s21[32 * EQ_SIMD_W], s23[32 * EQ_SIMD_W];
        int rc[EQ_SIMD_W], n21[EQ_SIMD_W], n23[EQ_SIMD_W], l;
        for (l = 0; l < EQ_SIMD_W; ++l) {
            const double *x = in + w * (i + (size_t)l);
            double *a = m21 + wm * (size_t)l, *b = m23 + wm * (size_t)l;
            rc[l] = eq_three_views_inverse(npts, x, a);
            if (rc[l]) { /* a zero row, which eq_planar_motion rejects at once; the status is rc[l] */
                memset(a, 0, wm * sizeof(double));
                memset(b, 0, wm * sizeof(double));
                continue;
            }
            memcpy(b, x + 9, 9 * sizeof(double));
            a[9] = b[9] = x[18];
            memcpy(a + 10, x + 19, np * sizeof(double));
            memcpy(b + 10, x + 19, np * sizeof(double));
        }
        eq_planar_motion_batch(EQ_SIMD_W, npts, m21, s21, n21);
        eq_planar_motion_batch(EQ_SIMD_W, npts, m23, s23, n23);
        for (l = 0; l < EQ_SIMD_W; ++l) {
            const size_t j = i + (size_t)l;
            status[j] = rc[l] ? rc[l] : eq_three_views_pair(n21[l], s21 + 32 * l, n23[l], s23 + 32 * l, out + 27 * j);
        }
    }
    for (; i < n; ++i)
        status[i] = eq_planar_three_views(npts, in + w * i, out + 27 * i);
}
