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

/* Theorem II's formulas take square roots of singular-value gaps: their error is about
 * eps lambda2 / sqrt(gap (lambda1 - lambda3)), gap the smaller of lambda1 - lambda2 and
 * lambda2 - lambda3 (within a factor 3.4 on the 20,000 instances of bench/decomposition.py).
 * Where that estimate exceeds this (near the fold of Theorem I, where the two solutions
 * merge: about 2 % of random motions), a solution is refined by eq_planar_refine. */
#define EQ_REFINE_ERROR 3e-14

/* One Newton step on kappa A = R + t n^T (eq. (9)) with R^T R = I and |n| = 1, residuals in twice
 * the working precision (eq_dot2), for the normalised solution o: near the fold the formulas lose
 * about eps / sqrt(gap) and a double-precision residual no better, while this step brings the
 * solution to the exact decomposition of the given A (to its conditioning times eps).
 * Unknowns dR (eliminated: dR = -E - R a n^T - t dn^T + dkappa A with E = R + t n^T - kappa A),
 * a = R^T dt, dn and dkappa: the 6 equations sym(R^T dR) = -(R^T R - I)/2 and n . dn = -(|n|^2 - 1)/2. */
static void eq_planar_refine(const double *A, double *o)
{
    static const int I[6] = {0, 0, 0, 1, 1, 2}, J[6] = {0, 1, 2, 1, 2, 2};
    double R[9], t[3], n[3], E[9], RtE[9], RtA[9], b[3], M[49], rhs[7], z[7], next[15], HA = 0.0, AA = 0.0, kappa;
    int i, j, k, r;
    memcpy(R, o, sizeof R);
    memcpy(t, o + 9, sizeof t);
    memcpy(n, o + 12, sizeof n);
    for (i = 0; i < 9; ++i) {
        HA += (R[i] + t[i / 3] * n[i % 3]) * A[i];
        AA += A[i] * A[i];
    }
    kappa = HA / AA;
    for (i = 0; i < 9; ++i) {
        const double x[3] = {R[i], t[i / 3], -kappa}, y[3] = {1.0, n[i % 3], A[i]};
        E[i] = eq_dot2(3, x, y, 0.0);
    }
    for (i = 0; i < 3; ++i) {
        b[i] = R[i] * t[0] + R[3 + i] * t[1] + R[6 + i] * t[2]; /* b = R^T t */
        for (j = 0; j < 3; ++j) {
            RtE[3 * i + j] = R[i] * E[j] + R[3 + i] * E[3 + j] + R[6 + i] * E[6 + j];
            RtA[3 * i + j] = R[i] * A[j] + R[3 + i] * A[3 + j] + R[6 + i] * A[6 + j];
        }
    }
    memset(M, 0, sizeof M);
    for (r = 0; r < 6; ++r) { /* row (i, j): -(a n^T + n a^T) - (b dn^T + dn b^T) + dkappa S(R^T A) = -O + S(R^T E) */
        const double ci[3] = {R[I[r]], R[3 + I[r]], R[6 + I[r]]}, cj[3] = {R[J[r]], R[3 + J[r]], R[6 + J[r]]};
        i = I[r];
        j = J[r];
        for (k = 0; k < 3; ++k) {
            M[7 * r + k] = -((i == k) * n[j] + n[i] * (j == k));
            M[7 * r + 3 + k] = -(b[i] * (j == k) + (i == k) * b[j]);
        }
        M[7 * r + 6] = RtA[3 * i + j] + RtA[3 * j + i];
        rhs[r] = RtE[3 * i + j] + RtE[3 * j + i] - eq_dot2(3, ci, cj, i == j ? -1.0 : 0.0);
    }
    for (k = 0; k < 3; ++k)
        M[7 * 6 + 3 + k] = 2.0 * n[k];
    rhs[6] = -eq_dot2(3, n, n, -1.0);
    if (eq_solve(7, M, rhs, z))
        return; /* t = 0 to rounding: nothing to refine */
    for (i = 0; i < 3; ++i) {
        const double dt = R[3 * i] * z[0] + R[3 * i + 1] * z[1] + R[3 * i + 2] * z[2];
        for (j = 0; j < 3; ++j)
            next[3 * i + j] = R[3 * i + j] + (-E[3 * i + j] - dt * n[j] - t[i] * z[3 + j] + z[6] * A[3 * i + j]);
        next[9 + i] = t[i] + dt;
        next[12 + i] = n[i] + z[3 + i];
    }
    for (i = 0; i < 15; ++i) /* a polish: o is kept unless every entry moves by at most 1e-6 (relative) */
        if (!(fabs(next[i] - o[i]) <= 1e-6 * (1.0 + fabs(o[i]))))
            return;
    memcpy(o, next, sizeof next);
}

/* k A with k = +-2^-e and (k A m)_3 > 0 at the first point, if any (the pure parameters fix A only
 * up to sign; the depth at t2 has the sign of (k A m)_3); 2^-e brings max |A_ij| into [1/2, 1) when
 * it lies outside [2^-100, 2^100] (eq_range_exponent), so that the squared singular values of
 * Theorem II neither under- nor overflow (bench/FINDINGS.md F13); the solutions do not depend on k > 0. */
static void eq_planar_signed(const double *A, int npts, const double *pts, double *Ak)
{
    const double sgn = npts > 0 && A[6] * pts[0] + A[7] * pts[1] + A[8] < 0.0 ? -1.0 : 1.0;
    const int e = eq_range_exponent(A, 9);
    int i;
    for (i = 0; i < 9; ++i)
        Ak[i] = e ? eq_scale2(sgn * A[i], -e) : sgn * A[i];
}

/* The nsol solutions sol (16 values each) that pass eq_planar_keep and are finite, refined by
 * eq_planar_refine if refine, into out; their number, or EQ_ERR_NO_SOLUTION. */
static int eq_planar_kept(const double *Ak, int nsol, int refine, int npts, const double *pts, double *sol,
                          double *out)
{
    int i, kept = 0;
    for (i = 0; i < nsol; ++i) {
        if (eq_planar_keep(npts, pts, sol + 16 * i) && eq_finite(sol + 16 * i, 16)) {
            if (refine)
                eq_planar_refine(Ak, sol + 16 * i);
            memcpy(out + 16 * kept, sol + 16 * i, 16 * sizeof(double));
            ++kept;
        }
    }
    return kept ? kept : EQ_ERR_NO_SOLUTION;
}

/* The solutions from the SVD Um diag(lam) Vm^T of k A (Theorems I-III), normalised and tested
 * against the points. */
static int eq_planar_motion_svd(const double *Ak, const double *Um, const double *lam, const double *Vm, double tol,
                                int npts, const double *pts, double *out)
{
    double sol[32];
    const double gap = lam[0] - lam[1] < lam[1] - lam[2] ? lam[0] - lam[1] : lam[1] - lam[2];
    const double estimate = EQ_EPS * lam[1]; /* times 1 / sqrt(gap (lambda1 - lambda3)), compared squared */
    const int refine = estimate * estimate > EQ_REFINE_ERROR * EQ_REFINE_ERROR * gap * (lam[0] - lam[2]);
    int nsol, i;
    if (!(lam[1] > EQ_DEGENERATE_RTOL * lam[0]))
        return EQ_ERR_DEGENERATE; /* rank <= 1: no motion has A = k (R + t n^T) with k = lambda2 = 0 */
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
    return eq_planar_kept(Ak, nsol, nsol == 2 && refine, npts, pts, sol, out);
}

/* eq_planar_motion with A, tol and the points passed separately (inputs already checked). */
static int eq_planar_motion_core(const double *A, double tol, int npts, const double *pts, double *out)
{
    double Ak[9], Um[9], lam[3], Vm[9];
    int rc;
    eq_planar_signed(A, npts, pts, Ak);
    rc = eq_svd3(Ak, Um, lam, Vm);
    return rc ? rc : eq_planar_motion_svd(Ak, Um, lam, Vm, tol, npts, pts, out);
}

/* The argument checks of eq_planar_motion: 0 or an error code. */
static int eq_planar_motion_check(int npts, const double *in)
{
    if (npts < 0)
        return EQ_ERR_ARGUMENT;
    if (!eq_finite(in, 10 + 2 * (size_t)npts))
        return EQ_ERR_NONFINITE;
    return in[9] >= 0.0 && in[9] < 1.0 ? 0 : EQ_ERR_ARGUMENT;
}

int eq_planar_motion(int npts, const double *EQ_RESTRICT in, double *EQ_RESTRICT out)
{
    const int rc = eq_planar_motion_check(npts, in);
    return rc ? rc : eq_planar_motion_core(in, in[9], npts, in + 10, out);
}

/* The scalar batch (EQ_ISA_NONE, and the lanes after the last full vector block): EQ_LANES
 * instances at a time, their SVDs interleaved (eq_svd3_lanes); each result is the single call's. */
static void eq_planar_motion_lanes(size_t n, int npts, const double *EQ_RESTRICT in, double *EQ_RESTRICT out,
                                   int *EQ_RESTRICT status)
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
                status[j] = rc[l] ? rc[l] : eq_planar_motion_svd(Ak + 9 * l, Um + 9 * l, lam + 3 * l, Vm + 9 * l, x[9],
                                                                 npts, x + 10, out + 32 * j);
        }
    }
}

/*@simd@*/
