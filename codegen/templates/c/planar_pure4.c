int eq_planar_pure4(const double *EQ_RESTRICT in, double *EQ_RESTRICT out)
{
    double M[64], b[8];
    int i;
    if (!eq_finite(in, 16))
        return EQ_ERR_NONFINITE;
    for (i = 0; i < 4; ++i) {
        const double X = in[4 * i], Y = in[4 * i + 1], Xp = in[4 * i + 2], Yp = in[4 * i + 3];
        /*@rows@*/
        const double r1[9] = {r1_0, r1_1, r1_2, r1_3, r1_4, r1_5, r1_6, r1_7, r1_8};
        const double r2[9] = {r2_0, r2_1, r2_2, r2_3, r2_4, r2_5, r2_6, r2_7, r2_8};
        memcpy(M + 16 * i, r1, 8 * sizeof(double));
        memcpy(M + 16 * i + 8, r2, 8 * sizeof(double));
        b[2 * i] = -r1[8];
        b[2 * i + 1] = -r2[8];
    }
    i = eq_solve(8, M, b, out);
    if (i == EQ_ERR_NONFINITE)
        return EQ_ERR_DEGENERATE; /* finite points whose products overflow: no representable system */
    return i ? i : 1;
}
