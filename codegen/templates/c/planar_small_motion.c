int eq_planar_small_motion(const double *EQ_RESTRICT in, double *EQ_RESTRICT out)
{
    /*@inputs@*/
    const double tol = in[9];
    double roots[6];
    int nroots, i, j, kept = 0;
    if (!eq_finite(in, 10))
        return EQ_ERR_NONFINITE;
    if (!(tol >= 0.0 && tol < 1.0))
        return EQ_ERR_ARGUMENT;
    {
        /*@sextic@*/
        const double coef[7] = {d0, d1, d2, d3, d4, d5, d6};
        nroots = eq_real_roots(6, coef, roots);
        if (nroots < 0) /* a coefficient of the sextic overflowed, or F = 0: no sextic */
            return nroots == EQ_ERR_NONFINITE ? EQ_ERR_DEGENERATE : nroots;
    }
    for (i = 0; i < nroots; ++i) {
        const double dxpp = roots[i];
        /*@back@*/
        if (ok && 1.0 + cbar > 0.0) {
            /*@model@*/
            const double m[8] = {m1, m2, m3, m4, m5, m6, m7, m8};
            const double sol[8] = {dxpp, dypp, app, bpp, cbar, phi1, phi2, phi3};
            int good = eq_finite(sol, 8);
            for (j = 0; j < 8; ++j)
                good = good && fabs(m[j] - in[j]) <= tol * (1.0 + fabs(in[j]));
            if (good) {
                memcpy(out + 8 * kept, sol, sizeof sol);
                ++kept;
            }
        }
    }
    return kept ? kept : EQ_ERR_NO_SOLUTION;
}
