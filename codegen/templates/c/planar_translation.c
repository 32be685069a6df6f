/* 1 if the product of every non-empty subset of the n factors 2^e[i] lies within [2^-1018, 2^1018]
 * (a factor 0, zero[i], makes the product exactly 0): then no association of the product leaves
 * the normal range. */
static int eq_products_in_range(const int *e, const int *zero, int n)
{
    int mask, i;
    for (i = 0; i < n; ++i)
        if (zero[i])
            return 1;
    for (mask = 1; mask < 1 << n; ++mask) {
        int sum = 0;
        for (i = 0; i < n; ++i)
            if (mask >> i & 1)
                sum += e[i];
        if (sum < -1018 || sum > 1018)
            return 0;
    }
    return 1;
}

/* Whether every product and quotient inside the closed form stays in the normal range, whatever the
 * association SymPy's printer chose (bench/FINDINGS.md F14: F / D = 3e-251 / 7e99 underflowed and
 * a'' came out 0): the terms a1 a8, a2 a7 of D, dx'' = a2 / (F a8), dy'' = a4 / (F a7),
 * a'' = F a7 a8 / D, b'' = F a8^2 / D and c_bar = -(D - a8) / D, from the binary exponents (ilogb) of
 * their factors.  Then every output has the accuracy of D and D - a8. */
static int eq_translation_in_range(const double *in)
{
    const double a1 = in[0], a2 = in[1], a4 = in[3], a7 = in[6], a8 = in[7], F = in[8];
    const double D = a1 * a8 - a2 * a7, N = a1 * a8 - a8 - a2 * a7;
    const double x[7] = {a1, a2, a4, a7, a8, F, D};
    int e[7], z[7], i, ok = isfinite(D) && isfinite(N);
    for (i = 0; i < 7; ++i) {
        z[i] = x[i] == 0.0;
        e[i] = z[i] ? 0 : ilogb(x[i]);
    }
    {
        const int s1[2] = {e[0], e[4]}, z1[2] = {z[0], z[4]}, s2[2] = {e[1], e[3]}, z2[2] = {z[1], z[3]};
        const int s3[3] = {e[1], -e[5] - 1, -e[4] - 1}, z3[3] = {z[1], 0, 0};
        const int s4[3] = {e[2], -e[5] - 1, -e[3] - 1}, z4[3] = {z[2], 0, 0};
        const int s5[4] = {e[3], e[4], e[5], -e[6] - 1}, z5[4] = {z[3], 0, 0, 0};
        const int s6[4] = {e[5], e[4], e[4], -e[6] - 1}, z6[4] = {0, 0, 0, 0};
        const int s7[2] = {N == 0.0 ? 0 : ilogb(N), -e[6] - 1}, z7[2] = {N == 0.0, 0};
        return ok && eq_products_in_range(s1, z1, 2) && eq_products_in_range(s2, z2, 2) &&
               eq_products_in_range(s3, z3, 3) && eq_products_in_range(s4, z4, 3) &&
               eq_products_in_range(s5, z5, 4) && eq_products_in_range(s6, z6, 4) && eq_products_in_range(s7, z7, 2);
    }
}

int eq_planar_translation(const double *EQ_RESTRICT in, double *EQ_RESTRICT out)
{
    /*@inputs@*/
    if (!eq_finite(in, 9))
        return EQ_ERR_NONFINITE;
    {
        /*@translation@*/
        if (!ok)
            return EQ_ERR_DEGENERATE;
        out[0] = dxpp; out[1] = dypp; out[2] = app; out[3] = bpp; out[4] = cbar;
    }
    /* a product or quotient left the normal range: no representable, or no accurate, solution */
    return eq_finite(out, 5) && eq_translation_in_range(in) ? 1 : EQ_ERR_DEGENERATE;
}
