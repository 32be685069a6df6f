/* Hartley's normalisation of one image: x_n = s (x - c) with mean distance sqrt(2). */
static int eq_hartley(int npts, const double *in, int off, double *c, double *s)
{
    double mx = 0.0, my = 0.0, md = 0.0;
    int i;
    for (i = 0; i < npts; ++i) {
        mx += in[4 * i + off];
        my += in[4 * i + off + 1];
    }
    mx /= npts;
    my /= npts;
    for (i = 0; i < npts; ++i)
        md += hypot(in[4 * i + off] - mx, in[4 * i + off + 1] - my);
    md /= npts;
    if (!(md > 0.0))
        return EQ_ERR_DEGENERATE;
    c[0] = mx;
    c[1] = my;
    *s = sqrt(2.0) / md;
    return 0;
}

int eq_planar_pure_lsq(int npts, const double *EQ_RESTRICT in, double *EQ_RESTRICT out)
{
    double S[81], w[9], V[81], c1[2], c2[2], s1, s2, Hn[9], H[9];
    int i, j, k, rc;
    if (npts < 4)
        return EQ_ERR_ARGUMENT;
    if (!eq_finite(in, 4 * (size_t)npts))
        return EQ_ERR_NONFINITE;
    if (eq_hartley(npts, in, 0, c1, &s1) || eq_hartley(npts, in, 2, c2, &s2))
        return EQ_ERR_DEGENERATE;
    memset(S, 0, sizeof S);
    for (i = 0; i < npts; ++i) {
        const double X = s1 * (in[4 * i] - c1[0]), Y = s1 * (in[4 * i + 1] - c1[1]);
        const double Xp = s2 * (in[4 * i + 2] - c2[0]), Yp = s2 * (in[4 * i + 3] - c2[1]);
        /*@rows@*/
        const double r1[9] = {r1_0, r1_1, r1_2, r1_3, r1_4, r1_5, r1_6, r1_7, r1_8};
        const double r2[9] = {r2_0, r2_1, r2_2, r2_3, r2_4, r2_5, r2_6, r2_7, r2_8};
        for (j = 0; j < 9; ++j)
            for (k = 0; k < 9; ++k)
                S[9 * j + k] += r1[j] * r1[k] + r2[j] * r2[k];
    }
    rc = eq_sym_eig(9, S, w, V);
    if (rc)
        return rc == EQ_ERR_NONFINITE ? EQ_ERR_DEGENERATE : rc; /* the normal matrix overflowed */
    if (!(w[1] > EQ_PIVOT_RTOL * w[8]))
        return EQ_ERR_DEGENERATE;
    for (j = 0; j < 9; ++j)
        Hn[j] = V[9 * j];
    /* H = T2^-1 Hn T1 with T = [[s, 0, -s cx], [0, s, -s cy], [0, 0, 1]] */
    for (i = 0; i < 3; ++i) {
        const double row[3] = {Hn[3 * i] * s1, Hn[3 * i + 1] * s1,
                               Hn[3 * i + 2] - s1 * (Hn[3 * i] * c1[0] + Hn[3 * i + 1] * c1[1])};
        for (j = 0; j < 3; ++j)
            H[3 * i + j] = row[j];
    }
    for (j = 0; j < 3; ++j) {
        H[j] = H[j] / s2 + c2[0] * H[6 + j];
        H[3 + j] = H[3 + j] / s2 + c2[1] * H[6 + j];
    }
    if (!(fabs(H[8]) > EQ_PIVOT_RTOL * (fabs(H[6]) + fabs(H[7]) + fabs(H[8]))))
        return EQ_ERR_DEGENERATE;
    for (j = 0; j < 8; ++j)
        out[j] = H[j] / H[8];
    /* the de-normalisation or the quotients left the double range (bench/FINDINGS.md F16) */
    return eq_finite(out, 8) ? 1 : EQ_ERR_DEGENERATE;
}
