int eq_lzk_depth(const double *in, double *out)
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
                if (!(hypot(sin_part, cos_part) > EQ_DEGENERATE_RTOL * arm_scale))
                    return EQ_ERR_DEGENERATE;
                out[0] = Zk; out[1] = Zkp;
                out[2] = X; out[3] = Y; out[4] = Z;
                out[5] = Xp; out[6] = Yp; out[7] = Zp;
                out[8] = atan2(sin_part, cos_part);
            }
        }
    }
    return 1;
}
