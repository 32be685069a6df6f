int eq_lzk_angle(const double *EQ_RESTRICT in, double *EQ_RESTRICT out)
{
    /*@inputs@*/
    if (!eq_finite(in, 9))
        return EQ_ERR_NONFINITE;
    {
        /*@angle@*/
        const double sgn = den < 0.0 ? -1.0 : 1.0;
        if (!(hypot(num, den) > EQ_DEGENERATE_RTOL * scale))
            return EQ_ERR_DEGENERATE;
        out[0] = 2.0 * atan2(sgn * num, sgn * den);
    }
    return 1;
}
