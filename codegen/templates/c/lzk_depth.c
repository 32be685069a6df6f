int eq_lzk_depth(const double *EQ_RESTRICT in, double *EQ_RESTRICT out)
{
    /*@inputs@*/
    if (!eq_finite(in, 26))
        return EQ_ERR_NONFINITE;
    {
        /*@rays@*/
        if (!(fabs(a2p) > EQ_DEGENERATE_RTOL * a2p_scale))
            return EQ_ERR_DEGENERATE;
        {
            /*@depth@*/
            if (!(fabs(lead) > EQ_DEGENERATE_RTOL * lead_scale))
                return EQ_ERR_DEGENERATE;
            if (!(Zk > 0.0 && Zkp > 0.0))
                return EQ_ERR_NO_SOLUTION;
            {
                /*@world@*/
                const double o[9] = {Zk, Zkp, X, Y, Z, Xp, Yp, Zp, atan2(sin_part, cos_part)};
                if (!(hypot(sin_part, cos_part) > EQ_DEGENERATE_RTOL * arm_scale))
                    return EQ_ERR_DEGENERATE;
                if (!eq_finite(o, 9))
                    return EQ_ERR_DEGENERATE; /* a quotient overflowed (bench/FINDINGS.md F4) */
                memcpy(out, o, sizeof o);
            }
        }
    }
    return 1;
}
