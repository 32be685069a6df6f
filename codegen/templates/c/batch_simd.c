/* ----- The vector batch path (eq_svd3_batch, eq_planar_motion_batch): structure-of-arrays
 * blocks of EQ_SIMD_W instances, branch-free arithmetic, EQ_SIMD_SWEEPS fixed Jacobi sweeps,
 * compiled once per instruction set and chosen at run time (eq_batch_isa).  A lane that the
 * block cannot serve as the single call would (the header lists the cases: flagged by
 * eq_svd3_soa_*, eq_motion_soa_* and eq_planar_lane) is solved by the single-call code, so its
 * result is that call's, bit for bit; a lane near Theorem I's fold gets the single call's
 * refinement step, applied to the block's solutions. */

/* The kernels of eqaudit_batch.c, one pair per variant (weak: a build without that file, or
 * without a variant, leaves them null and the batch takes the scalar code). */
#if defined(__GNUC__) || defined(__clang__)
#define EQ_SOA_DECLARE(isa) \
    void eq_svd3_soa_##isa(const double *EQ_RESTRICT A, size_t stride, double u[9][EQ_SIMD_W], double sv[3][EQ_SIMD_W], \
                           double v[9][EQ_SIMD_W], int ok[EQ_SIMD_W]) __attribute__((weak)); \
    void eq_motion_soa_##isa(double u[9][EQ_SIMD_W], double sv[3][EQ_SIMD_W], double v[9][EQ_SIMD_W], \
                             int normalise, double sol[32][EQ_SIMD_W], int done[EQ_SIMD_W]) __attribute__((weak));
EQ_SOA_DECLARE(portable)
EQ_SOA_DECLARE(avx2)
EQ_SOA_DECLARE(avx512)
#define EQ_SOA_LINKED 1
#endif

typedef void (*eq_svd3_soa_fn)(const double *EQ_RESTRICT, size_t, double[9][EQ_SIMD_W], double[3][EQ_SIMD_W],
                               double[9][EQ_SIMD_W], int[EQ_SIMD_W]);
typedef void (*eq_motion_soa_fn)(double[9][EQ_SIMD_W], double[3][EQ_SIMD_W], double[9][EQ_SIMD_W], int,
                                 double[32][EQ_SIMD_W], int[EQ_SIMD_W]);

/* The kernels of variant isa, null where that variant is not linked or does not run here. */
static void eq_soa_kernels(int isa, eq_svd3_soa_fn *svd, eq_motion_soa_fn *motion)
{
    *svd = 0;
    *motion = 0;
#ifdef EQ_SOA_LINKED
    if (isa == EQ_ISA_PORTABLE) {
        *svd = eq_svd3_soa_portable;
        *motion = eq_motion_soa_portable;
    }
#if defined(__x86_64__)
    if (isa == EQ_ISA_AVX2 && __builtin_cpu_supports("avx2")) {
        *svd = eq_svd3_soa_avx2;
        *motion = eq_motion_soa_avx2;
    }
    if (isa == EQ_ISA_AVX512 && __builtin_cpu_supports("avx512f")) {
        *svd = eq_svd3_soa_avx512;
        *motion = eq_motion_soa_avx512;
    }
#endif
    if (!*svd || !*motion)
        *svd = 0, *motion = 0;
#else
    (void)isa;
#endif
}

int eq_batch_isa(void)
{
    int isa;
    for (isa = EQ_ISA_AVX512; isa > EQ_ISA_NONE; --isa) {
        eq_svd3_soa_fn svd;
        eq_motion_soa_fn motion;
        eq_soa_kernels(isa, &svd, &motion);
        if (svd)
            return isa;
    }
    return EQ_ISA_NONE;
}

/* The kernels of variant isa into *svd, *motion (null for EQ_ISA_NONE); 0 if it cannot run here. */
static int eq_isa_runs(int isa, eq_svd3_soa_fn *svd, eq_motion_soa_fn *motion)
{
    eq_soa_kernels(isa, svd, motion);
    return isa == EQ_ISA_NONE || *svd;
}
void eq_svd3_batch_isa(int isa, size_t n, const double *EQ_RESTRICT A, double *EQ_RESTRICT U, double *EQ_RESTRICT sv,
                       double *EQ_RESTRICT V, int *EQ_RESTRICT status)
{
    eq_svd3_soa_fn svd;
    eq_motion_soa_fn motion;
    size_t i = 0;
    int l, k;
    if (!eq_isa_runs(isa, &svd, &motion)) {
        for (; i < n; ++i)
            status[i] = EQ_ERR_ARGUMENT;
        return;
    }
    for (; svd && i + EQ_SIMD_W <= n; i += EQ_SIMD_W) {
        double u[9][EQ_SIMD_W], s[3][EQ_SIMD_W], v[9][EQ_SIMD_W];
        int ok[EQ_SIMD_W];
        svd(A + 9 * i, 9, u, s, v, ok);
        for (l = 0; l < EQ_SIMD_W; ++l) {
            const size_t j = i + (size_t)l;
            if (!ok[l]) {
                status[j] = eq_svd3(A + 9 * j, U + 9 * j, sv + 3 * j, V + 9 * j);
                continue;
            }
            for (k = 0; k < 9; ++k) {
                U[9 * j + (size_t)k] = u[k][l];
                V[9 * j + (size_t)k] = v[k][l];
            }
            for (k = 0; k < 3; ++k)
                sv[3 * j + (size_t)k] = s[k][l];
            status[j] = 0;
        }
    }
    for (; i < n; ++i)
        status[i] = eq_svd3(A + 9 * i, U + 9 * i, sv + 3 * i, V + 9 * i);
}

void eq_svd3_batch(size_t n, const double *EQ_RESTRICT A, double *EQ_RESTRICT U, double *EQ_RESTRICT sv,
                   double *EQ_RESTRICT V, int *EQ_RESTRICT status)
{
    eq_svd3_batch_isa(eq_batch_isa(), n, A, U, sv, V, status);
}

/* How a block serves a lane whose singular values are within EQ_SIMD_MARGIN lambda1 of the single
 * call's: EQ_LANE_PLAIN where eq_planar_motion_svd's tests, each with that margin, say the single
 * call takes Theorem II without refinement, EQ_LANE_REFINE where they say it takes Theorem II and
 * refines (eq_planar_refine: both refine to the exact decomposition of the lane's A), and
 * EQ_LANE_SCALAR where the margin cannot tell or another theorem applies (the single call), or
 * where lambda3 <= EQ_SIMD_COND_RTOL lambda1: there the block's SVD, from A^T A, is less
 * accurate than eq_svd3's, by more than the margin of eq_planar_points_clear allows for (a depth
 * 1.2e-10 off at lambda1 / lambda3 = 6e5 where the single call's was 7e-21: bench/FINDINGS.md F22). */
#define EQ_LANE_SCALAR 0
#define EQ_LANE_PLAIN 1
#define EQ_LANE_REFINE 2
static int eq_planar_lane(double l1, double l2, double l3, double tol)
{
    const double gap = l1 - l2 < l2 - l3 ? l1 - l2 : l2 - l3, margin = EQ_SIMD_MARGIN * l1;
    const double estimate = EQ_EPS * l2, bound = EQ_REFINE_ERROR * EQ_REFINE_ERROR;
    if (!(gap > tol * l1 + margin && l2 > EQ_DEGENERATE_RTOL * l1 + margin && l3 > EQ_SIMD_COND_RTOL * l1))
        return EQ_LANE_SCALAR;
    if (!(estimate * estimate > bound * (gap - margin) * (l1 - l3 - margin)))
        return EQ_LANE_PLAIN;
    return estimate * estimate > bound * (gap + margin) * (l1 - l3 + margin) ? EQ_LANE_REFINE : EQ_LANE_SCALAR;
}

/* 1 if every point test of eq_planar_keep on the block's solution o (16 values, not normalised)
 * clears zero by EQ_SIMD_MARGIN times its scale, so that the single call's solution, within that
 * of o, takes the same decisions: the signs of n . m_i (each against that of n . m_1) and of the
 * depth at t2, (R m_i)_3 + t_3 (n . m_i) (eq_planar_keep's after normalisation), m_i = (X, Y, 1). */
static int eq_planar_points_clear(const double *o, int npts, const double *pts)
{
    const double nn = sqrt(o[12] * o[12] + o[13] * o[13] + o[14] * o[14]);
    int i;
    for (i = 0; i < npts; ++i) {
        const double X = pts[2 * i], Y = pts[2 * i + 1], m = 1.0 + fabs(X) + fabs(Y);
        const double v = o[12] * X + o[13] * Y + o[14], z = o[6] * X + o[7] * Y + o[8] + o[11] * v;
        if (!(fabs(v) > EQ_SIMD_MARGIN * nn * m && fabs(z) > EQ_SIMD_MARGIN * m * (1.0 + fabs(o[11]) * nn)))
            return 0;
    }
    return nn > 0.0;
}

void eq_planar_motion_batch_isa(int isa, size_t n, int npts, const double *EQ_RESTRICT in, double *EQ_RESTRICT out,
                                int *EQ_RESTRICT status)
{
    const size_t w = 10 + 2 * (size_t)(npts > 0 ? npts : 0);
    eq_svd3_soa_fn svd;
    eq_motion_soa_fn motion;
    size_t i = 0;
    int l, k;
    if (!eq_isa_runs(isa, &svd, &motion) || npts < 0) {
        for (; i < n; ++i)
            status[i] = EQ_ERR_ARGUMENT;
        return;
    }
    for (; svd && i + EQ_SIMD_W <= n; i += EQ_SIMD_W) {
        double Ak[9 * EQ_SIMD_W], u[9][EQ_SIMD_W], s[3][EQ_SIMD_W], v[9][EQ_SIMD_W], sol[32][EQ_SIMD_W];
        int ok[EQ_SIMD_W], done[EQ_SIMD_W];
        for (l = 0; npts > 0 && l < EQ_SIMD_W; ++l)
            eq_planar_signed(in + w * (i + (size_t)l), npts, in + w * (i + (size_t)l) + 10, Ak + 9 * l);
        if (npts > 0)
            svd(Ak, 9, u, s, v, ok);
        else /* k = 1: the SVD of A itself, read in place */
            svd(in + w * i, w, u, s, v, ok);
        motion(u, s, v, npts == 0, sol, done);
        for (l = 0; l < EQ_SIMD_W; ++l) {
            const size_t j = i + (size_t)l;
            const double *x = in + w * j;
            double o[32];
            /* ok: A finite (and in range); with tol in [0, 1) and finite points, eq_planar_motion_check passes */
            const int lane = ok[l] && x[9] >= 0.0 && x[9] < 1.0 ? eq_planar_lane(s[0][l], s[1][l], s[2][l], x[9])
                                                                : EQ_LANE_SCALAR;
            if (npts == 0) { /* normalised (done: both finite), the single call keeps both (A in range: Ak = A) */
                if (lane == EQ_LANE_SCALAR || !done[l]) {
                    status[j] = eq_planar_motion(npts, x, out + 32 * j);
                    continue;
                }
                for (k = 0; k < 32; ++k)
                    out[32 * j + (size_t)k] = sol[k][l];
                if (lane == EQ_LANE_REFINE) {
                    eq_planar_refine(x, out + 32 * j);
                    eq_planar_refine(x, out + 32 * j + 16);
                }
                status[j] = 2;
                continue;
            }
            for (k = 0; k < 32; ++k)
                o[k] = sol[k][l];
            if (lane == EQ_LANE_SCALAR || !(eq_finite(x + 10, 2 * (size_t)npts) &&
                                            eq_planar_points_clear(o, npts, x + 10) &&
                                            eq_planar_points_clear(o + 16, npts, x + 10)))
                status[j] = eq_planar_motion(npts, x, out + 32 * j);
            else
                status[j] = eq_planar_kept(Ak + 9 * l, 2, lane == EQ_LANE_REFINE, npts, x + 10, o, out + 32 * j);
        }
    }
    eq_planar_motion_lanes(n - i, npts, in + w * i, out + 32 * i, status + i);
}

void eq_planar_motion_batch(size_t n, int npts, const double *EQ_RESTRICT in, double *EQ_RESTRICT out,
                            int *EQ_RESTRICT status)
{
    eq_planar_motion_batch_isa(eq_batch_isa(), n, npts, in, out, status);
}
