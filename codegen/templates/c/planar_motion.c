/* Normalise solution o (|n| = 1, sign convention of the header) and test it against the
 * points; returns 1 if it is kept. */
static int eq_planar_keep(int npts, const double *pts, double *o)
{
    double nn = sqrt(o[12] * o[12] + o[13] * o[13] + o[14] * o[14]), sgn = 1.0;
    int i, j;
    if (nn == 0.0) /* Theorem III: t = 0, the plane is undetermined */
        return 1;
    if (npts == 0) {
        sgn = o[14] >= 0.0 ? 1.0 : -1.0;
    } else {
        for (i = 0; i < npts; ++i) {
            const double v = o[12] * pts[2 * i] + o[13] * pts[2 * i + 1] + o[14];
            if (i == 0)
                sgn = v >= 0.0 ? 1.0 : -1.0;
            if (!(sgn * v > 0.0))
                return 0;
        }
    }
    for (j = 0; j < 3; ++j) {
        o[9 + j] *= sgn * nn;
        o[12 + j] *= sgn / nn;
    }
    for (i = 0; i < npts; ++i) { /* depth at t2 has the sign of (H m)_3, H = R + t n^T, m = (X, Y, 1) */
        const double X = pts[2 * i], Y = pts[2 * i + 1];
        const double nm = o[12] * X + o[13] * Y + o[14];
        if (!(o[6] * X + o[7] * Y + o[8] + o[11] * nm > 0.0))
            return 0;
    }
    return 1;
}

/* k A with k = +-1 and (k A m)_3 > 0 at the first point, if any (the pure parameters fix A only
 * up to sign; the depth at t2 has the sign of (k A m)_3). */
static void eq_planar_signed(const double *A, int npts, const double *pts, double *Ak)
{
    const double sgn = npts > 0 && A[6] * pts[0] + A[7] * pts[1] + A[8] < 0.0 ? -1.0 : 1.0;
    int i;
    for (i = 0; i < 9; ++i)
        Ak[i] = sgn * A[i];
}

/* The solutions from the SVD Um diag(lam) Vm^T of k A (Theorems I-III), normalised and tested
 * against the points. */
static int eq_planar_motion_svd(const double *Um, const double *lam, const double *Vm, double tol, int npts,
                                const double *pts, double *out)
{
    double sol[32];
    int nsol, i, kept = 0;
    {
        const double U11 = Um[0], U12 = Um[1], U13 = Um[2], U21 = Um[3], U22 = Um[4], U23 = Um[5];
        const double U31 = Um[6], U32 = Um[7], U33 = Um[8];
        const double V11 = Vm[0], V12 = Vm[1], V13 = Vm[2], V21 = Vm[3], V22 = Vm[4], V23 = Vm[5];
        const double V31 = Vm[6], V32 = Vm[7], V33 = Vm[8];
        const double l1 = lam[0], l2 = lam[1], l3 = lam[2];
        const int equal12 = l1 - l2 <= tol * l1, equal23 = l2 - l3 <= tol * l1;
        /*@sign@*/
        if (equal12 && equal23) {
            if (s < 0.0)
                return EQ_ERR_DEGENERATE;
            {
                /*@theorem3@*/
                const double r[9] = {a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32, a_R33};
                memcpy(sol, r, sizeof r);
                for (i = 9; i < 15; ++i)
                    sol[i] = 0.0;
                sol[15] = 3.0;
                nsol = 1;
            }
        } else if (equal12 || equal23) {
            if (equal12) {
                /*@theorem1@*/
                const double r[15] = {a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32, a_R33,
                                      a_t1, a_t2, a_t3, a_n1, a_n2, a_n3};
                memcpy(sol, r, sizeof r);
            } else {
                /*@theorem1_mirror@*/
                const double r[15] = {a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32, a_R33,
                                      a_t1, a_t2, a_t3, a_n1, a_n2, a_n3};
                memcpy(sol, r, sizeof r);
            }
            sol[15] = 1.0;
            nsol = 1;
        } else {
            /*@theorem2@*/
            const double r[32] = {a_R11, a_R12, a_R13, a_R21, a_R22, a_R23, a_R31, a_R32, a_R33,
                                  a_t1, a_t2, a_t3, a_n1, a_n2, a_n3, 2.0,
                                  b_R11, b_R12, b_R13, b_R21, b_R22, b_R23, b_R31, b_R32, b_R33,
                                  b_t1, b_t2, b_t3, b_n1, b_n2, b_n3, 2.0};
            memcpy(sol, r, sizeof r);
            nsol = 2;
        }
    }
    for (i = 0; i < nsol; ++i) {
        if (eq_planar_keep(npts, pts, sol + 16 * i) && eq_finite(sol + 16 * i, 16)) {
            memcpy(out + 16 * kept, sol + 16 * i, 16 * sizeof(double));
            ++kept;
        }
    }
    return kept ? kept : EQ_ERR_NO_SOLUTION;
}

/* eq_planar_motion with A, tol and the points passed separately (inputs already checked). */
static int eq_planar_motion_core(const double *A, double tol, int npts, const double *pts, double *out)
{
    double Ak[9], Um[9], lam[3], Vm[9];
    int rc;
    eq_planar_signed(A, npts, pts, Ak);
    rc = eq_svd3(Ak, Um, lam, Vm);
    return rc ? rc : eq_planar_motion_svd(Um, lam, Vm, tol, npts, pts, out);
}

/* The argument checks of eq_planar_motion: 0 or an error code. */
static int eq_planar_motion_check(int npts, const double *in)
{
    if (npts < 0)
        return EQ_ERR_ARGUMENT;
    if (!eq_finite(in, 10 + 2 * (size_t)npts))
        return EQ_ERR_NONFINITE;
    return in[9] >= 0.0 ? 0 : EQ_ERR_ARGUMENT;
}

int eq_planar_motion(int npts, const double *in, double *out)
{
    const int rc = eq_planar_motion_check(npts, in);
    return rc ? rc : eq_planar_motion_core(in, in[9], npts, in + 10, out);
}

/* The batch takes EQ_LANES instances at a time, their SVDs interleaved (eq_svd3_lanes). */
void eq_planar_motion_batch(size_t n, int npts, const double *in, double *out, int *status)
{
    const size_t w = 10 + 2 * (size_t)(npts > 0 ? npts : 0);
    size_t i;
    for (i = 0; npts < 0 && i < n; ++i)
        status[i] = EQ_ERR_ARGUMENT;
    for (i = 0; npts >= 0 && i < n; i += EQ_LANES) {
        double Ak[9 * EQ_LANES], Um[9 * EQ_LANES], lam[3 * EQ_LANES], Vm[9 * EQ_LANES];
        int rc[EQ_LANES], l;
        const int lanes = n - i < EQ_LANES ? (int)(n - i) : EQ_LANES;
        for (l = 0; l < lanes; ++l) {
            const double *x = in + w * (i + (size_t)l);
            status[i + (size_t)l] = eq_planar_motion_check(npts, x);
            eq_planar_signed(x, status[i + (size_t)l] ? 0 : npts, x + 10, Ak + 9 * l);
        }
        eq_svd3_lanes(lanes, Ak, Um, lam, Vm, rc);
        for (l = 0; l < lanes; ++l) {
            const size_t j = i + (size_t)l;
            const double *x = in + w * j;
            if (!status[j])
                status[j] = rc[l] ? rc[l] : eq_planar_motion_svd(Um + 9 * l, lam + 3 * l, Vm + 9 * l, x[9], npts, x + 10,
                                                                 out + 32 * j);
        }
    }
}
