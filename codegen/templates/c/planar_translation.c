/* Whether o = (dx'', dy'', a'', b'', c_bar) solves, to 32 eps kappa times the magnitude of its terms,
 * the five equations of Part I eq. (12) (phi = 0) that the closed form uses, multiplied by 1 + c_bar:
 * a1 (1 + c) = a'' dx'' + 1, a2 (1 + c) = b'' dx'', a4 (1 + c) = a'' dy'', a7 F (1 + c) = a'',
 * a8 F (1 + c) = b'' (bench/FINDINGS.md F14: a quotient inside the closed form, e.g. F / D, can fall
 * below the normal range and lose its digits while every output is representable).
 * kappa = 1 + (|a1 a8| + |a2 a7|) / |a8| is the condition of 1 + c_bar = a8 / D, D = a1 a8 - a2 a7;
 * 2^-1070 times the coefficients allows outputs below the normal range. */
static int eq_translation_accurate(const double *in, const double *o)
{
    const double a1 = in[0], a2 = in[1], a4 = in[3], a7 = in[6], a8 = in[7], F = in[8], u = 1.0 + o[4];
    const double kappa = 1.0 + (fabs(a1 * a8) + fabs(a2 * a7)) / fabs(a8);
    const double lhs[5] = {a1 * u, a2 * u, a4 * u, a7 * F * u, a8 * F * u};
    const double rhs[5] = {o[2] * o[0], o[3] * o[0], o[2] * o[1], o[2], o[3]};
    const double coef[5] = {fabs(a1) + fabs(o[2]) + fabs(o[0]), fabs(a2) + fabs(o[3]) + fabs(o[0]),
                            fabs(a4) + fabs(o[2]) + fabs(o[1]), fabs(a7 * F) + 1.0, fabs(a8 * F) + 1.0};
    int k;
    for (k = 0; k < 5; ++k) {
        const double one = k == 0 ? 1.0 : 0.0, size = fabs(lhs[k]) + fabs(rhs[k]) + one;
        if (!(fabs(lhs[k] - rhs[k] - one) <= 32.0 * EQ_EPS * kappa * size + 0x1p-1070 * coef[k]))
            return 0;
    }
    return 1;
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
    /* a quotient overflowed (no representable solution), or one underflowed (no accurate one) */
    return eq_finite(out, 5) && eq_translation_accurate(in, out) ? 1 : EQ_ERR_DEGENERATE;
}
