#include <fenv.h>

/* Not inlined, so that no floating-point operation of the callee moves across the caller's
 * feholdexcept and fetestexcept (gcc and clang do not honour #pragma STDC FENV_ACCESS); another
 * compiler must keep that order itself. */
#if defined(__GNUC__)
#define EQ_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define EQ_NOINLINE __declspec(noinline)
#else
#define EQ_NOINLINE
#endif

/* eq_lzk_depth's formulas into out (9 values) when they give a solution (EQ_NOINLINE: its floating-
 * point operations must all lie between eq_lzk_depth's feholdexcept and fetestexcept). */
static EQ_NOINLINE int eq_lzk_depth_formulas(const double *EQ_RESTRICT in, double *EQ_RESTRICT out)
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

int eq_lzk_depth(const double *EQ_RESTRICT in, double *EQ_RESTRICT out)
{
    double o[9];
    fenv_t env;
    int rc;
    feholdexcept(&env); /* the caller's flags are kept aside and restored (with ours) below */
    rc = eq_lzk_depth_formulas(in, o);
    if (rc == 1 && fetestexcept(FE_UNDERFLOW | FE_OVERFLOW))
        rc = EQ_ERR_DEGENERATE; /* a step left the normal range: no accurate solution (bench/FINDINGS.md F15) */
    feupdateenv(&env);
    if (rc == 1)
        memcpy(out, o, sizeof o);
    return rc;
}
