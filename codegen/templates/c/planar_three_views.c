int eq_planar_three_views(int npts, const double *EQ_RESTRICT in, double *EQ_RESTRICT out)
{
    double A21[9], s21[32], s23[32], best = INFINITY, second = INFINITY;
    const double tol = in[18];
    const double *pts = in + 19;
    int n21, n23, i, j, bi = -1, bj = -1;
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
    n21 = eq_planar_motion_core(A21, tol, npts, pts, s21);
    n23 = eq_planar_motion_core(in + 9, tol, npts, pts, s23);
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
