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
    return eq_finite(out, 5) ? 1 : EQ_ERR_DEGENERATE; /* overflow of a quotient: no representable solution */
}
