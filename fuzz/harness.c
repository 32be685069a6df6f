/* Fuzz harness for every entry point of generated/eqaudit_solvers.h (libFuzzer, or the plain
 * driver fuzz/driver.c).  Compile with -DEQ_FUZZ_TARGET=<index into TARGETS below>, e.g.
 *   clang -fsanitize=fuzzer,address,undefined -DEQ_FUZZ_TARGET=5 -Igenerated \
 *         fuzz/harness.c generated/eqaudit_solvers.c -lm
 *
 * Input bytes: byte 0 picks the decoding (even: raw little-endian doubles, the form of the
 * seed corpus; odd: each byte is a value on the grid (int8) / 8, so exact zeros, repeats,
 * collinear points and equal singular values are common), byte 1 picks the size argument
 * (npts, n or the degree, one invalid value below and, for the kernels, one above the valid
 * range), the rest are the values (missing ones are 0).
 * With -DEQ_FUZZ_MAX_EXP=E, a finite raw double with a binary exponent outside [-E, E] gets
 * its exponent reduced modulo E (its mantissa and sign kept); without it every double occurs.
 *
 * The harness aborts (a crash libFuzzer records) when
 *   - a return value is neither a documented error code nor a count in [0, max solutions];
 *   - a size argument out of range does not give EQ_ERR_ARGUMENT, a non-finite input does not
 *     give EQ_ERR_NONFINITE, or a finite one does;
 *   - a solution the return value calls valid contains NaN or infinity;
 *   - an answer is wrong (the oracles, computed in long double from the inputs):
 *       svd3      |A - U diag(s) V^T| <= EQ_SVD_RTOL |A| + 2^-1074, U, V orthogonal to EQ_SVD_RTOL, s sorted
 *                 and >= 0; EQ_ERR_DEGENERATE only for A = 0 or |A|_F beyond DBL_MAX / 2;
 *       sym_eig   |S V - V diag(w)| <= n EQ_SVD_RTOL |S| + 2^-1074, V orthogonal, w ascending;
 *                 EQ_ERR_DEGENERATE only for |S|_F beyond DBL_MAX / 2;
 *       solve     |A x - b| <= SOLVE_K eps (|A| |x| + |b|) (the backward error of pivoted elimination);
 *       real_roots  p changes sign within 16 ulps of every root, or the root has a backward
 *                 error |p(r)| <= ROOT_K eps sum |c_i r^i| (a multiple root), and no
 *                 sign of p that long double evaluation with Higham's running error bound
 *                 certifies changes between two sample points with no root between them
 *                 (points 16 ulps either side of each root, between roots and beyond them);
 *                 EQ_ERR_DEGENERATE only for the zero polynomial or one whose monic form or
 *                 root bound overflows;
 *       planar_motion, planar_three_views  every solution is a rotation (|R^T R - I| <=
 *                 MOTION_RTOL, det R > 0) with |n| = 1 and R + t n^T = k A to MOTION_RTOL
 *                 |R + t n^T| (three views: for A21 = A12^-1 and A23, plus |t| EQ_THREE_VIEW_NTOL);
 *       planar_pure4  the pure parameters solve the 8 equations of Part III eq. (5) to
 *                 SOLVE_K eps times the sum of the magnitudes of their terms;
 *       planar_small_motion  every solution satisfies Part I eq. (12) to the caller's tol, has
 *                 1 + c_bar > 0, and the solutions are in increasing dx'';
 *       planar_translation  the five equations of Part I eq. (12) with phi = 0 that the closed
 *                 form solves, to 64 eps kappa (the condition of 1 + c_bar) times their terms;
 *       planar_pure_lsq  the normal equations S h = lambda h of the normalised problem, lambda the
 *                 smallest eigenvalue, to (27 EQ_SVD_RTOL + 1024 eps cond T1 cond T2) tr S;
 *       lzk_angle  det[a, R(theta) b, (I - R(theta)) c] = 0 to the running error bound of theta;
 *       lzk_depth  the points on their rays (eqs. (3), (4)), the height Z'_k a'_2 = Z_k a_2, eq. (27)
 *                 and the angle from P - T_c to P' - T_c, each to 4 times its running error bound
 *                 (rv below: first-order running error analysis in long double);
 *   - the batch entry point, given five different instances (the input and four rotations of
 *     its values, so the interleaved lanes of the scalar batch see different instances; for
 *     planar_motion and svd3 EQ_SIMD_W + 1 instances, so that a whole vector block runs: the
 *     input and rotations and negations of A's entries, tol and the points kept), disagrees
 *     with the single calls: bit for bit, or, for eq_planar_motion_batch and eq_svd3_batch (and
 *     every variant eq_*_batch_isa up to eq_batch_isa(), whose vector lanes agree within the
 *     error bounds), the same status and answers that pass the same oracles;
 * and AddressSanitizer sees every read past the documented input and write past the
 * documented output, since both are allocated to exactly their documented sizes.
 * eq_fuzz_report() prints, per oracle, the largest measured error as a fraction of its bound. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eqaudit_solvers.h"

typedef long double ld;

#define SOLVE_K 4096.0L   /* pivoted elimination on n <= 9: growth 2^(n-1) <= 256 times 2n */
#define ROOT_K 64.0L      /* 8 d: a root within a few ulps of the exact one */
#define MOTION_RTOL 1e-12L
#define BATCH 5           /* a full group of EQ_LANES lanes and one more */
#define BATCH_SIMD (EQ_SIMD_W + 1) /* a full vector block and one lane of the scalar batch */

/* Entry i of matrix b of a vector-block batch built from the 3x3 A: A's entries rotated by b
 * places, negated in alternate nines, so that the lanes hold different valid matrices. */
static double block_entry(const double *A, int i, int b)
{
    return (b / 9 % 2 ? -1.0 : 1.0) * A[(i + b) % 9];
}

typedef int (*single_fn)(int npts, const double *in, double *out);
typedef void (*batch_fn)(size_t n, int npts, const double *in, double *out, int *status);
typedef void (*oracle_fn)(int npts, const double *in, const double *out, int rc);

/* Adapters to one signature (npts ignored by the solvers without it). */
#define NO_NPTS(name)                                                                         \
    static int name##_1(int npts, const double *in, double *out)                             \
    { (void)npts; return eq_##name(in, out); }                                                 \
    static void name##_n(size_t n, int npts, const double *in, double *out, int *st)         \
    { (void)npts; eq_##name##_batch(n, in, out, st); }
#define WITH_NPTS(name)                                                                       \
    static int name##_1(int npts, const double *in, double *out)                             \
    { return eq_##name(npts, in, out); }                                                       \
    static void name##_n(size_t n, int npts, const double *in, double *out, int *st)         \
    { eq_##name##_batch(n, npts, in, out, st); }
NO_NPTS(lzk_depth)
NO_NPTS(lzk_angle)
NO_NPTS(planar_pure4)
WITH_NPTS(planar_pure_lsq)
WITH_NPTS(planar_motion)
WITH_NPTS(planar_three_views)
NO_NPTS(planar_small_motion)
NO_NPTS(planar_translation)

static void oracle_pure4(int npts, const double *in, const double *out, int rc);
static void oracle_motion(int npts, const double *in, const double *out, int rc);
static void oracle_three_views(int npts, const double *in, const double *out, int rc);
static void oracle_small_motion(int npts, const double *in, const double *out, int rc);
static void oracle_translation(int npts, const double *in, const double *out, int rc);
static void oracle_turntable_angle(int npts, const double *in, const double *out, int rc);
static void oracle_lzk_depth(int npts, const double *in, const double *out, int rc);
static void oracle_pure_lsq(int npts, const double *in, const double *out, int rc);

typedef struct {
    const char *name;
    single_fn single;
    batch_fn batch;
    int n_fixed, n_per_pt; /* n_in = n_fixed + n_per_pt * npts */
    int per_solution, max_solutions;
    int npts_max;          /* npts drawn in [npts_min - 1, npts_max]; npts_max < 0: no size argument */
    int npts_min;          /* the smallest valid npts (npts_min - 1 must give EQ_ERR_ARGUMENT) */
    oracle_fn oracle;      /* the answer check of a solver (0: none beyond finiteness) */
} target;

static const target TARGETS[] = {
    {"lzk_depth", lzk_depth_1, lzk_depth_n, 26, 0, 9, 1, -1, 0, oracle_lzk_depth},
    {"lzk_angle", lzk_angle_1, lzk_angle_n, 9, 0, 1, 1, -1, 0, oracle_turntable_angle},
    {"planar_pure4", planar_pure4_1, planar_pure4_n, 16, 0, 8, 1, -1, 0, oracle_pure4},
    {"planar_pure_lsq", planar_pure_lsq_1, planar_pure_lsq_n, 0, 4, 8, 1, 10, 4, oracle_pure_lsq},
    {"planar_motion", planar_motion_1, planar_motion_n, 10, 2, 16, 2, 6, 0, oracle_motion},
    {"planar_three_views", planar_three_views_1, planar_three_views_n, 19, 2, 27, 1, 6, 0, oracle_three_views},
    {"planar_small_motion", planar_small_motion_1, planar_small_motion_n, 10, 0, 8, 6, -1, 0, oracle_small_motion},
    {"planar_translation", planar_translation_1, planar_translation_n, 9, 0, 5, 1, -1, 0, oracle_translation},
    /* the kernels (n / degree drawn in [min - 1, max + 1]) */
    {"svd3", 0, 0, 9, 0, 0, 0, -1, 0, 0},
    {"sym_eig", 0, 0, 0, 0, 0, 0, EQ_MAX_N, 1, 0},
    {"solve", 0, 0, 0, 0, 0, 0, EQ_MAX_N, 1, 0},
    {"real_roots", 0, 0, 1, 1, 0, 0, EQ_MAX_DEGREE, 0, 0},
};
#define N_TARGETS ((int)(sizeof TARGETS / sizeof TARGETS[0]))

#ifndef EQ_FUZZ_TARGET
#error "define EQ_FUZZ_TARGET (an index into TARGETS)"
#endif

/* Set by a driver that wants to save the failing input before the abort. */
void (*eq_fuzz_on_fail)(void) = 0;

/* The decoded input of the current call, printed on a failure (and before every call when
 * the environment has EQ_FUZZ_PRINT, to read a crash file that a sanitizer stopped). */
static const double *current;
static int current_n, current_size_arg;

static void print_input(void)
{
    int i;
    fprintf(stderr, "eqaudit fuzz [%s]: size argument %d, %d values:", TARGETS[EQ_FUZZ_TARGET].name,
            current_size_arg, current_n);
    for (i = 0; i < current_n; ++i) fprintf(stderr, "%s%.17g", i ? ", " : " ", current[i]);
    fprintf(stderr, "\n");
}

static void set_current(const double *x, int n, int size_arg)
{
    current = x; current_n = n; current_size_arg = size_arg;
    if (getenv("EQ_FUZZ_PRINT")) print_input();
}

static void fail(const char *what, int rc)
{
    fprintf(stderr, "eqaudit fuzz [%s]: %s (rc = %d)\n", TARGETS[EQ_FUZZ_TARGET].name, what, rc);
    print_input();
    if (eq_fuzz_on_fail) eq_fuzz_on_fail();
    abort();
}

/* The oracles' bounds: check() fails when err > bound and keeps the largest err / bound. */
enum { O_RECON, O_ORTHO, O_RESID, O_SIGN, O_ROOT, O_ROT, O_PROP, O_MODEL, O_TRANS, O_COPLANAR, O_POINT,
       O_HEIGHT, O_DEPTH, O_ANGLE, O_EIGEN, O_SMALLEST, N_ORACLES };
static const char *const ORACLE_NAMES[N_ORACLES] = {
    "reconstruction", "orthogonality", "residual", "root: sign change within 16 ulps",
    "root: backward error (no sign change)", "rotation", "R + t n^T = k A", "eq. (12)",
    "eq. (12) with phi = 0", "det[a, R b, (I - R) c] = 0", "world points on their rays (eqs. (3), (4))",
    "height Z'_k a'_2 = Z_k a_2", "depth eq. (27)", "rotation angle", "normal equations S h = lambda h",
    "lambda the smallest eigenvalue (S - (lambda - bound) I positive definite)"};
static double worst[N_ORACLES];
static long checked[N_ORACLES];
static long vector_lanes; /* lanes of whole EQ_SIMD_W blocks given to a vector variant (F18) */

static void check(int oracle, ld err, ld bound, const char *what, int rc)
{
    const double ratio = (double)(err / bound);
    ++checked[oracle];
    if (!(err <= bound)) {
        fprintf(stderr, "eqaudit fuzz [%s]: error %.3Lg, bound %.3Lg\n", TARGETS[EQ_FUZZ_TARGET].name, err, bound);
        fail(what, rc);
    }
    if (ratio > worst[oracle]) worst[oracle] = ratio;
}

void eq_fuzz_report(void);
void eq_fuzz_report(void)
{
    int i;
    if (!strcmp(TARGETS[EQ_FUZZ_TARGET].name, "planar_motion") || !strcmp(TARGETS[EQ_FUZZ_TARGET].name, "svd3"))
        printf("%s: batch variants checked: EQ_ISA_NONE .. %d (eq_batch_isa(); -1: the vector unit is not linked); "
               "vector lanes run: %ld\n", TARGETS[EQ_FUZZ_TARGET].name, eq_batch_isa(), vector_lanes);
    else if (!strcmp(TARGETS[EQ_FUZZ_TARGET].name, "planar_three_views"))
        printf("%s: batch variant eq_batch_isa() = %d; vector lanes run: %ld\n", TARGETS[EQ_FUZZ_TARGET].name,
               eq_batch_isa(), vector_lanes);
    for (i = 0; i < N_ORACLES; ++i)
        if (checked[i])
            printf("%s: oracle %s: %ld checks, largest error %.3g of its bound\n", TARGETS[EQ_FUZZ_TARGET].name,
                   ORACLE_NAMES[i], checked[i], worst[i]);
}

/* n values decoded from the fuzz input into a buffer of exactly n doubles (caller frees). */
static double *decode(const uint8_t *data, size_t size, int n)
{
    double *x = malloc(n > 0 ? (size_t)n * sizeof(double) : 1);
    int grid = size > 0 && (data[0] & 1);
    const uint8_t *p = data + (size > 2 ? 2 : size);
    size_t left = size > 2 ? size - 2 : 0;
    int i;
    for (i = 0; i < n; ++i) {
        if (grid) {
            x[i] = (size_t)i < left ? (double)(int8_t)p[i] / 8.0 : 0.0;
        } else if ((size_t)(8 * i + 8) <= left) {
            memcpy(&x[i], p + 8 * i, 8);
#ifdef EQ_FUZZ_MAX_EXP
            if (isfinite(x[i]) && x[i] != 0.0) {
                int e;
                double m = frexp(x[i], &e);
                if (e > EQ_FUZZ_MAX_EXP || e < -EQ_FUZZ_MAX_EXP) x[i] = ldexp(m, e % EQ_FUZZ_MAX_EXP);
            }
#endif
        } else {
            x[i] = 0.0;
        }
    }
    return x;
}

static int all_finite(const double *x, int n)
{
    int i;
    for (i = 0; i < n; ++i)
        if (!isfinite(x[i])) return 0;
    return 1;
}

/* ---------------------------------------------------------------- long double helpers */

static ld max_abs(const double *x, int n)
{
    ld m = 0.0L;
    int i;
    for (i = 0; i < n; ++i)
        if (fabsl(x[i]) > m) m = fabsl(x[i]);
    return m;
}

static ld frobenius(const double *x, int n)
{
    ld s = 0.0L;
    int i;
    for (i = 0; i < n; ++i) s += (ld)x[i] * x[i];
    return sqrtl(s);
}

/* max |Q^T Q - I| for the row-major n x n Q. */
static ld orthogonality(int n, const double *Q)
{
    ld m = 0.0L;
    int i, j, k;
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            ld s = i == j ? -1.0L : 0.0L;
            for (k = 0; k < n; ++k) s += (ld)Q[n * k + i] * Q[n * k + j];
            if (fabsl(s) > m) m = fabsl(s);
        }
    return m;
}

static ld det3(const ld *M)
{
    return M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) +
           M[2] * (M[3] * M[7] - M[4] * M[6]);
}

/* A motion (R, t, n) against the 3x3 A (long double): R a rotation, |n| = 1 (or t = n = 0 for
 * Theorem III), R + t n^T = k A for the least-squares k, to (MOTION_RTOL + rel) |R + t n^T| plus slack |t|. */
static void check_motion(const double *R, const double *t, const double *n, const ld *A, ld rel, ld slack, int rc)
{
    ld H[9], Rl[9], HA = 0.0L, AA = 0.0L, HH = 0.0L, k, res = 0.0L, nn, tt;
    int i;
    for (i = 0; i < 9; ++i) Rl[i] = R[i];
    check(O_ROT, orthogonality(3, R), MOTION_RTOL, "R is not orthogonal", rc);
    if (!(det3(Rl) > 0.0L)) fail("det R <= 0", rc);
    nn = sqrtl((ld)n[0] * n[0] + (ld)n[1] * n[1] + (ld)n[2] * n[2]);
    tt = sqrtl((ld)t[0] * t[0] + (ld)t[1] * t[1] + (ld)t[2] * t[2]);
    if (nn != 0.0L || tt != 0.0L) check(O_ROT, fabsl(nn - 1.0L), MOTION_RTOL, "|n| != 1", rc);
    for (i = 0; i < 9; ++i) {
        H[i] = Rl[i] + (ld)t[i / 3] * n[i % 3];
        HA += H[i] * A[i];
        AA += A[i] * A[i];
        HH += H[i] * H[i];
    }
    k = HA / AA;
    for (i = 0; i < 9; ++i) res += (H[i] - k * A[i]) * (H[i] - k * A[i]);
    check(O_PROP, sqrtl(res), (MOTION_RTOL + rel) * sqrtl(HH) + slack * tt, "R + t n^T is not proportional to A", rc);
}

/* ---------------------------------------------------------------- running error bounds */

/* A quantity as the solver computes it in double: v, its value (long double), and e, a bound on
 * |the solver's double - v| by first-order running error analysis (Higham, Accuracy and Stability
 * of Numerical Algorithms, 2nd ed., Section 3.3) with the second-order term of products and
 * quotients kept: each double operation adds u |result| (u = eps / 2, plus the long double
 * rounding of v) and 2^-1074 (a result below the normal range).  The solvers' generated
 * expressions associate sums differently from these, so the oracles allow 4 times e. */
typedef struct { ld v, e; } rv;
#define RV_MARGIN 4.0L

static ld rv_round(ld v) { return (0.5L * DBL_EPSILON + 4.0L * LDBL_EPSILON) * fabsl(v) + 0x1p-1074L; }
static rv rv_in(double x) { const rv r = {x, 0.0L}; return r; }
static rv rv_add(rv a, rv b) { rv r; r.v = a.v + b.v; r.e = a.e + b.e + rv_round(r.v); return r; }
static rv rv_sub(rv a, rv b) { rv r; r.v = a.v - b.v; r.e = a.e + b.e + rv_round(r.v); return r; }
static rv rv_mul(rv a, rv b)
{
    rv r;
    r.v = a.v * b.v;
    r.e = fabsl(a.v) * b.e + fabsl(b.v) * a.e + a.e * b.e + rv_round(r.v);
    return r;
}
static rv rv_div(rv a, rv b) /* |a'/b' - a/b| <= (e_a + |a/b| e_b) / (|b| - e_b) */
{
    rv r;
    r.v = a.v / b.v;
    r.e = fabsl(b.v) > b.e ? (a.e + fabsl(r.v) * b.e) / (fabsl(b.v) - b.e) + rv_round(r.v) : INFINITY;
    return r;
}
/* x y + z w + c (the solvers' dot products of length 3) */
static rv rv_dot3(rv x, rv y, rv z, rv w, rv c) { return rv_add(rv_add(rv_mul(x, y), rv_mul(z, w)), c); }

/* ---------------------------------------------------------------- solver oracles */

/* Part III eq. (5): X' (a7 X + a8 Y + 1) = a1 X + a2 Y + a3, Y' (a7 X + a8 Y + 1) = a4 X + a5 Y + a6. */
static void oracle_pure4(int npts, const double *in, const double *a, int rc)
{
    ld res = 0.0L, rows = 0.0L, amax = max_abs(a, 8); /* norm-wise: |r| <= K eps (|M| |a| + |b|) */
    int i, j;
    (void)npts;
    for (i = 0; i < 4; ++i) {
        const ld X = in[4 * i], Y = in[4 * i + 1], img[2] = {in[4 * i + 2], in[4 * i + 3]};
        const ld den = a[6] * X + a[7] * Y + 1.0L;
        for (j = 0; j < 2; ++j) {
            const ld num = a[3 * j] * X + a[3 * j + 1] * Y + a[3 * j + 2];
            const ld row = fabsl(X) + fabsl(Y) + 1.0L + fabsl(img[j] * X) + fabsl(img[j] * Y);
            if (fabsl(img[j] * den - num) > res) res = fabsl(img[j] * den - num);
            if (row > rows) rows = row;
            if (fabsl(img[j]) > rows) rows = fabsl(img[j]);
        }
    }
    check(O_RESID, res, SOLVE_K * DBL_EPSILON * rows * (amax > 1.0L ? amax : 1.0L), "Part III eq. (5) not solved", rc);
}

/* Theorems I and III take singular values within tol lambda1 as equal: their answers decompose A
 * to about tol; Theorem II's to rounding. */
static void oracle_motion(int npts, const double *in, const double *out, int rc)
{
    ld A[9];
    int i, j;
    (void)npts;
    for (i = 0; i < 9; ++i) A[i] = in[i];
    for (j = 0; j < rc; ++j) {
        const double *o = out + 16 * j;
        if (o[15] != 1.0 && o[15] != 2.0 && o[15] != 3.0) fail("case is not 1, 2 or 3", rc);
        if (o[15] == 3.0 && !(o[9] == 0.0 && o[10] == 0.0 && o[11] == 0.0)) fail("Theorem III with t != 0", rc);
        check_motion(o, o + 9, o + 12, A, o[15] == 2.0 ? 0.0L : 2.0L * in[9], 0.0L, rc);
    }
}

static void oracle_three_views(int npts, const double *in, const double *out, int rc)
{
    const double *B = in; /* A21 = A12^-1, proportional to the adjugate of A12 */
    ld adj[9], A23[9], det, cond, rel, tol = in[18];
    int i;
    (void)npts;
    if (rc != 1) return;
    adj[0] = (ld)B[4] * B[8] - (ld)B[5] * B[7]; adj[1] = (ld)B[2] * B[7] - (ld)B[1] * B[8];
    adj[2] = (ld)B[1] * B[5] - (ld)B[2] * B[4]; adj[3] = (ld)B[5] * B[6] - (ld)B[3] * B[8];
    adj[4] = (ld)B[0] * B[8] - (ld)B[2] * B[6]; adj[5] = (ld)B[2] * B[3] - (ld)B[0] * B[5];
    adj[6] = (ld)B[3] * B[7] - (ld)B[4] * B[6]; adj[7] = (ld)B[1] * B[6] - (ld)B[0] * B[7];
    adj[8] = (ld)B[0] * B[4] - (ld)B[1] * B[3];
    for (i = 0; i < 9; ++i) A23[i] = in[9 + i];
    det = B[0] * adj[0] + B[1] * adj[3] + B[2] * adj[6];
    cond = frobenius(B, 9) * sqrtl(adj[0] * adj[0] + adj[1] * adj[1] + adj[2] * adj[2] + adj[3] * adj[3] +
                                   adj[4] * adj[4] + adj[5] * adj[5] + adj[6] * adj[6] + adj[7] * adj[7] +
                                   adj[8] * adj[8]) / fabsl(det);
    rel = 2.0L * tol + 64.0L * DBL_EPSILON * cond; /* the solver's A12^-1 is accurate to cond(A12) eps */
    check_motion(out, out + 9, out + 24, adj, rel, EQ_THREE_VIEW_NTOL, rc);
    check_motion(out + 12, out + 21, out + 24, A23, 2.0L * tol, EQ_THREE_VIEW_NTOL, rc);
}

/* Part I eq. (12), transcribed independently of the generated model: the pure parameters of
 * the solution (dx'', dy'', a'', b'', c_bar, phi) with focal length F. */
static void oracle_small_motion(int npts, const double *in, const double *out, int rc)
{
    const ld F = in[8], tol = in[9];
    int j, k;
    (void)npts;
    for (j = 0; j < rc; ++j) {
        const double *o = out + 8 * j;
        const ld dx = o[0], dy = o[1], a = o[2], b = o[3], c = o[4], p1 = o[5], p2 = o[6], p3 = o[7];
        const ld m[8] = {(a * dx + 1) / (1 + c), (b * dx - p3) / (1 + c), (F * p2 + F * c * dx) / (1 + c),
                         (a * dy + p3) / (1 + c), (b * dy + 1) / (1 + c), (-F * p1 + F * c * dy) / (1 + c),
                         (a - p2) / (F * (1 + c)), (b + p1) / (F * (1 + c))};
        if (!(1 + c > 0)) fail("1 + c_bar <= 0", rc);
        if (j > 0 && !(o[0] > o[-8])) fail("solutions not in increasing dx''", rc);
        const ld terms[8] = {(fabsl(a * dx) + 1) / fabsl(1 + c), (fabsl(b * dx) + fabsl(p3)) / fabsl(1 + c),
                             (fabsl(F * p2) + fabsl(F * c * dx)) / fabsl(1 + c), (fabsl(a * dy) + fabsl(p3)) / fabsl(1 + c),
                             (fabsl(b * dy) + 1) / fabsl(1 + c), (fabsl(F * p1) + fabsl(F * c * dy)) / fabsl(1 + c),
                             (fabsl(a) + fabsl(p2)) / fabsl(F * (1 + c)), (fabsl(b) + fabsl(p1)) / fabsl(F * (1 + c))};
        for (k = 0; k < 8; ++k) /* the solver's test in double: allow the rounding of the terms (and of 1 + c) */
            check(O_MODEL, fabsl(m[k] - in[k]), tol * (1 + fabsl(in[k])) * (1 + 64 * DBL_EPSILON) +
                  64 * DBL_EPSILON * (terms[k] * (1 + fabsl(c) / fabsl(1 + c)) + fabsl(in[k])),
                  "eq. (12) not satisfied to tol", rc);
    }
}

/* Part I eq. (12) with phi = 0: the five of its eight equations that the closed form of pure
 * translation (eq. (18), corrected) solves, each multiplied by 1 + c_bar:
 *   a1 (1 + c) = a'' dx'' + 1,  a2 (1 + c) = b'' dx'',  a4 (1 + c) = a'' dy'',  a7 F (1 + c) = a'',  a8 F (1 + c) = b''.
 * The solver forms 1 + c_bar as 1 - N / D with D = a1 a8 - a2 a7 and N = D - a8 rounded apart, so
 * it is accurate to about 2 eps kappa relatively, kappa = 1 + (|a1 a8| + |a2 a7|) / |a8|; a'', b'',
 * dx'', dy'' share the same D and are accurate to a few eps.  Each residual is therefore below
 * 64 eps kappa times the sum of the magnitudes of its terms, plus, for an output below the
 * normal range (absolute error 2^-1075), 2^-1070 times the sum of its coefficients. */
static void oracle_translation(int npts, const double *in, const double *o, int rc)
{
    const ld a1 = in[0], a2 = in[1], a4 = in[3], a7 = in[6], a8 = in[7], F = in[8];
    const ld dx = o[0], dy = o[1], ap = o[2], bp = o[3], u = 1.0L + (ld)o[4];
    const ld kappa = 1.0L + (fabsl(a1 * a8) + fabsl(a2 * a7)) / fabsl(a8);
    const ld lhs[5] = {a1 * u, a2 * u, a4 * u, a7 * F * u, a8 * F * u};
    const ld rhs[5] = {ap * dx + 1.0L, bp * dx, ap * dy, ap, bp};
    const ld coef[5] = {fabsl(a1) + fabsl(ap) + fabsl(dx), fabsl(a2) + fabsl(bp) + fabsl(dx),
                        fabsl(a4) + fabsl(ap) + fabsl(dy), fabsl(a7 * F) + 1.0L, fabsl(a8 * F) + 1.0L};
    int k;
    (void)npts;
    for (k = 0; k < 5; ++k) {
        const ld size = fabsl(lhs[k]) + fabsl(rhs[k] - (k == 0 ? 1.0L : 0.0L)) + (k == 0 ? 1.0L : 0.0L);
        check(O_TRANS, fabsl(lhs[k] - rhs[k]), 64.0L * DBL_EPSILON * kappa * size + 0x1p-1070L * coef[k],
              "Part I eq. (12) with phi = 0 not solved", rc);
    }
}

static ld norm3(const double *x) { return sqrtl((ld)x[0] * x[0] + (ld)x[1] * x[1] + (ld)x[2] * x[2]); }

#define PI_L 3.14159265358979323846264338327950288L

/* Li, Zang, Klette, Section 3: z1 a - c = R(theta) (z2 b - c), R(theta) about the third axis, has
 * a solution (z1, z2) exactly when det[a, R(theta) b, (I - R(theta)) c] = 0 (the third entry of
 * (I - R) c is 0: c3 does not enter).  theta = 2 atan2(num, den) errs by at most
 * dtheta = 2 E / (hypot(num, den) - E) + 2 pi eps, E = 4 (e_num + e_den) from the running error
 * bounds of num and den (atan2 to an ulp); |d det / d theta| <= 3 |a| |b| |c_12| for every theta
 * (Hadamard's inequality), so |det| <= 3 |a| |b| |c_12| dtheta, plus its evaluation in long double. */
static void oracle_turntable_angle(int npts, const double *in, const double *o, int rc)
{
    const rv a1 = rv_in(in[0]), a2 = rv_in(in[1]), a3 = rv_in(in[2]), b1 = rv_in(in[3]), b2 = rv_in(in[4]);
    const rv b3 = rv_in(in[5]), c1 = rv_in(in[6]), c2 = rv_in(in[7]);
    /* num = b3 (a1 c1 + a2 c2) - a3 (b1 c1 + b2 c2), den = b3 (a1 c2 - a2 c1) + a3 (b1 c2 - b2 c1),
     * as sums of products of three, as the solver forms them */
    const rv num = rv_sub(rv_add(rv_mul(rv_mul(a1, b3), c1), rv_mul(rv_mul(a2, b3), c2)),
                          rv_add(rv_mul(rv_mul(a3, b1), c1), rv_mul(rv_mul(a3, b2), c2)));
    const rv den = rv_sub(rv_add(rv_mul(rv_mul(a1, b3), c2), rv_mul(rv_mul(a3, b1), c2)),
                          rv_add(rv_mul(rv_mul(a2, b3), c1), rv_mul(rv_mul(a3, b2), c1)));
    const ld h = hypotl(num.v, den.v), E = RV_MARGIN * (num.e + den.e);
    const ld dtheta = h > E ? 2.0L * E / (h - E) + 2.0L * PI_L * DBL_EPSILON : 2.0L * PI_L;
    const ld C = cosl((ld)o[0]), S = sinl((ld)o[0]), scale = norm3(in) * norm3(in + 3) * hypotl(in[6], in[7]);
    const ld Rb[3] = {C * b1.v - S * b2.v, S * b1.v + C * b2.v, b3.v};
    const ld w[2] = {c1.v - (C * c1.v - S * c2.v), c2.v - (S * c1.v + C * c2.v)}; /* (I - R) c, w3 = 0 */
    const ld det = a1.v * (-Rb[2] * w[1]) - a2.v * (-Rb[2] * w[0]) + a3.v * (Rb[0] * w[1] - Rb[1] * w[0]);
    (void)npts;
    check(O_COPLANAR, fabsl(det), 3.0L * scale * dtheta + 256.0L * LDBL_EPSILON * scale,
          "det[a, R(theta) b, (I - R(theta)) c] != 0", rc);
}

/* E = (e1, e2, 1), the ray of the pixel of view `view` (0, 1) through Tsai's camera as the
 * solver computes it: the inverse pixel map, the radial undistortion, the projection solved for E. */
static void lzk_ray(const double *in, int view, rv e[2])
{
    const rv xb = rv_in(in[2 * view]), yb = rv_in(in[2 * view + 1]), sx = rv_in(in[4]), dxp = rv_in(in[5]);
    const rv dy = rv_in(in[6]), cx = rv_in(in[7]), cy = rv_in(in[8]), k1 = rv_in(in[9]), k2 = rv_in(in[10]);
    const rv xv = rv_div(rv_mul(dxp, rv_sub(xb, cx)), sx), yv = rv_mul(dy, rv_sub(yb, cy));
    const rv r2 = rv_add(rv_mul(xv, xv), rv_mul(yv, yv));
    const rv g = rv_add(rv_add(rv_mul(k1, r2), rv_mul(k2, rv_mul(r2, r2))), rv_in(1.0));
    const rv finv = rv_div(rv_in(1.0), rv_in(in[11]));
    e[0] = rv_mul(finv, rv_mul(g, xv));
    e[1] = rv_mul(finv, rv_mul(g, yv));
}

/* Li, Zang, Klette, Section 2, at the solver's depths (every bound RV_MARGIN times the running
 * error bound of the quantity as the solver evaluates it from the inputs and its own outputs):
 *   eqs. (3), (4): P = R^T (Z_k E - T) and P' = R^T (Z'_k E' - T), the points on their rays;
 *   the height (the turntable turns about the world Y axis, Assumption 1): Z'_k a'_2 = Z_k a_2, a = R^T E;
 *   eq. (27) (|P - T_c| = |P' - T_c| in the XZ plane, the root Z_k = 0 divided out):
 *     Z_k (k'^2 (a'_1^2 + a'_3^2) - a_1^2 - a_3^2) = 2 (a_1 b_1 + a_3 b_3 - k' (a'_1 b_1 + a'_3 b_3)),
 *     k' = a_2 / a'_2, b = -R^T T - (X_c, ., Z_c);
 *   theta turns P - T_c onto the direction of P' - T_c about Y: sin(theta) (u . u') = cos(theta) (u x u')_Y,
 *     u = (X - X_c, Z - Z_c), u' = (X' - X_c, Z' - Z_c), with cos(theta) (u . u') + sin(theta) (u x u')_Y > 0
 *     (theta from atan2 to an ulp: 2 pi eps |u . u', u x u'|). */
static void oracle_lzk_depth(int npts, const double *in, const double *o, int rc)
{
    const double *R = in + 12, *T = in + 21;
    const rv Zk = rv_in(o[0]), Zkp = rv_in(o[1]), Xc = rv_in(in[24]), Zc = rv_in(in[25]);
    rv e[2], ep[2], a[3], ap[3], b[3], kp, lead, N, s, c;
    int i;
    (void)npts;
    lzk_ray(in, 0, e);
    lzk_ray(in, 1, ep);
    for (i = 0; i < 3; ++i) { /* a = R^T E, a' = R^T E', b = -R^T T (R row-major) */
        a[i] = rv_dot3(e[0], rv_in(R[i]), e[1], rv_in(R[3 + i]), rv_in(R[6 + i]));
        ap[i] = rv_dot3(ep[0], rv_in(R[i]), ep[1], rv_in(R[3 + i]), rv_in(R[6 + i]));
        b[i] = rv_sub(rv_in(0.0), rv_dot3(rv_in(T[0]), rv_in(R[i]), rv_in(T[1]), rv_in(R[3 + i]),
                                          rv_mul(rv_in(T[2]), rv_in(R[6 + i]))));
    }
    for (i = 0; i < 3; ++i) { /* eqs. (3), (4) */
        const rv P = rv_dot3(rv_in(R[i]), rv_sub(rv_mul(Zk, e[0]), rv_in(T[0])), rv_in(R[3 + i]),
                             rv_sub(rv_mul(Zk, e[1]), rv_in(T[1])), rv_mul(rv_in(R[6 + i]), rv_sub(Zk, rv_in(T[2]))));
        const rv Pp = rv_dot3(rv_in(R[i]), rv_sub(rv_mul(Zkp, ep[0]), rv_in(T[0])), rv_in(R[3 + i]),
                              rv_sub(rv_mul(Zkp, ep[1]), rv_in(T[1])), rv_mul(rv_in(R[6 + i]), rv_sub(Zkp, rv_in(T[2]))));
        check(O_POINT, fabsl(o[2 + i] - P.v), RV_MARGIN * P.e, "P is not on the first ray at depth Z_k", rc);
        check(O_POINT, fabsl(o[5 + i] - Pp.v), RV_MARGIN * Pp.e, "P' is not on the second ray at depth Z'_k", rc);
    }
    check(O_HEIGHT, fabsl(Zkp.v * ap[1].v - Zk.v * a[1].v),
          RV_MARGIN * (fabsl(Zk.v) * a[1].e + fabsl(Zkp.v) * ap[1].e + 2.0L * rv_round(Zk.v * a[1].v)),
          "Z'_k a'_2 != Z_k a_2 (P and P' at different heights)", rc);
    kp = rv_div(a[1], ap[1]);
    b[0] = rv_sub(b[0], Xc);
    b[2] = rv_sub(b[2], Zc);
    lead = rv_sub(rv_mul(rv_mul(kp, kp), rv_add(rv_mul(ap[0], ap[0]), rv_mul(ap[2], ap[2]))),
                  rv_add(rv_mul(a[0], a[0]), rv_mul(a[2], a[2])));
    N = rv_sub(rv_add(rv_mul(a[0], b[0]), rv_mul(a[2], b[2])),
               rv_mul(kp, rv_add(rv_mul(ap[0], b[0]), rv_mul(ap[2], b[2]))));
    check(O_DEPTH, fabsl(Zk.v * lead.v - 2.0L * N.v),
          RV_MARGIN * (fabsl(Zk.v) * lead.e + 2.0L * N.e + 2.0L * rv_round(Zk.v * lead.v)), "eq. (27) not solved", rc);
    {
        const rv ux = rv_sub(rv_in(o[2]), Xc), uz = rv_sub(rv_in(o[4]), Zc);
        const rv vx = rv_sub(rv_in(o[5]), Xc), vz = rv_sub(rv_in(o[7]), Zc);
        const ld C = cosl((ld)o[8]), S = sinl((ld)o[8]);
        ld h, bound;
        s = rv_sub(rv_mul(vx, uz), rv_mul(ux, vz));
        c = rv_add(rv_mul(ux, vx), rv_mul(vz, uz));
        h = hypotl(s.v, c.v);
        bound = RV_MARGIN * (s.e + c.e) + 2.0L * PI_L * DBL_EPSILON * h;
        check(O_ANGLE, fabsl(S * c.v - C * s.v), bound, "theta does not turn P - T_c onto P' - T_c", rc);
        if (h > 2.0L * bound && !(C * c.v + S * s.v > 0.0L)) fail("theta turns P - T_c away from P' - T_c", rc);
    }
}

/* Hartley's normalisation of image `off` (0, 2) in long double: centroid c, scale s = sqrt 2 / mean distance. */
static void hartley_ld(int npts, const double *in, int off, ld c[2], ld *s)
{
    ld md = 0.0L;
    int i;
    c[0] = c[1] = 0.0L;
    for (i = 0; i < npts; ++i) {
        c[0] += in[4 * i + off];
        c[1] += in[4 * i + off + 1];
    }
    c[0] /= npts;
    c[1] /= npts;
    for (i = 0; i < npts; ++i) md += hypotl(in[4 * i + off] - c[0], in[4 * i + off + 1] - c[1]);
    *s = sqrtl(2.0L) * npts / md;
}

/* max row sum of T = [[s, 0, -s cx], [0, s, -s cy], [0, 0, 1]] times that of T^-1 (its condition number). */
static ld hartley_cond(const ld c[2], ld s)
{
    const ld m = fabsl(c[0]) > fabsl(c[1]) ? fabsl(c[0]) : fabsl(c[1]), t = s * (1.0L + m), ti = 1.0L / s + m;
    return (t > 1.0L ? t : 1.0L) * (ti > 1.0L ? ti : 1.0L);
}

/* The least-squares pure parameters (Part III eq. (5) for npts points after Hartley's
 * normalisation): h_n = T2 H T1^-1 (H = [[a1, a2, a3], [a4, a5, a6], [a7, a8, 1]], as a unit
 * vector) solves the normal equations of min |M h_n| / |h_n|, S h_n = lambda h_n with S = M^T M
 * (residual M h_n orthogonal to the sphere), lambda the smallest eigenvalue.  Bound
 * (27 EQ_SVD_RTOL + 1024 eps kappa1 kappa2) tr S: eq_sym_eig's residual (9 EQ_SVD_RTOL max |S|
 * per entry, 27 EQ_SVD_RTOL tr S as a 2-norm), the rounding of S (20 products per entry: 216 eps
 * tr S as a 2-norm), and of the normalisation and denormalisation of h (kappa_i = cond T_i; 2 |S|
 * times about 16 eps kappa1 kappa2), with room.  "Smallest": S - (lambda - bound) I is positive
 * definite (Cholesky in long double). */
static void oracle_pure_lsq(int npts, const double *in, const double *o, int rc)
{
    ld c1[2], c2[2], s1, s2, S[81], M[9], h[9], Sh[9], L[81], nrm = 0.0L, lam = 0.0L, r = 0.0L, tr = 0.0L, bound;
    int i, j, k;
    hartley_ld(npts, in, 0, c1, &s1);
    hartley_ld(npts, in, 2, c2, &s2);
    for (i = 0; i < 81; ++i) S[i] = 0.0L;
    for (i = 0; i < npts; ++i) {
        const ld X = s1 * (in[4 * i] - c1[0]), Y = s1 * (in[4 * i + 1] - c1[1]);
        const ld Xp = s2 * (in[4 * i + 2] - c2[0]), Yp = s2 * (in[4 * i + 3] - c2[1]);
        const ld r1[9] = {-X, -Y, -1.0L, 0.0L, 0.0L, 0.0L, Xp * X, Xp * Y, Xp};
        const ld r2[9] = {0.0L, 0.0L, 0.0L, -X, -Y, -1.0L, Yp * X, Yp * Y, Yp};
        for (j = 0; j < 9; ++j)
            for (k = 0; k < 9; ++k) S[9 * j + k] += r1[j] * r1[k] + r2[j] * r2[k];
    }
    for (i = 0; i < 3; ++i) { /* M = H T1^-1, T1^-1 = [[1/s1, 0, c1x], [0, 1/s1, c1y], [0, 0, 1]] */
        const ld Hi0 = o[3 * i], Hi1 = o[3 * i + 1], Hi2 = i < 2 ? o[3 * i + 2] : 1.0L;
        M[3 * i] = Hi0 / s1;
        M[3 * i + 1] = Hi1 / s1;
        M[3 * i + 2] = Hi0 * c1[0] + Hi1 * c1[1] + Hi2;
    }
    for (j = 0; j < 3; ++j) { /* h = T2 M */
        h[j] = s2 * (M[j] - c2[0] * M[6 + j]);
        h[3 + j] = s2 * (M[3 + j] - c2[1] * M[6 + j]);
        h[6 + j] = M[6 + j];
    }
    for (i = 0; i < 9; ++i) nrm += h[i] * h[i];
    nrm = sqrtl(nrm);
    for (i = 0; i < 9; ++i) h[i] /= nrm;
    for (i = 0; i < 9; ++i) {
        Sh[i] = 0.0L;
        for (k = 0; k < 9; ++k) Sh[i] += S[9 * i + k] * h[k];
        lam += h[i] * Sh[i];
        tr += S[10 * i];
    }
    for (i = 0; i < 9; ++i) r += (Sh[i] - lam * h[i]) * (Sh[i] - lam * h[i]);
    bound = (27.0L * EQ_SVD_RTOL + 1024.0L * DBL_EPSILON * hartley_cond(c1, s1) * hartley_cond(c2, s2)) * tr;
    check(O_EIGEN, sqrtl(r), bound, "S h != lambda h (the normal equations)", rc);
    for (i = 0; i < 81; ++i) L[i] = S[i] - (i % 10 == 0 ? lam - bound : 0.0L);
    for (j = 0; j < 9; ++j) { /* Cholesky L L^T of S - (lambda - bound) I, in place (lower triangle) */
        ld d = L[10 * j];
        for (k = 0; k < j; ++k) d -= L[9 * j + k] * L[9 * j + k];
        if (!(d > 0.0L)) fail("lambda is not the smallest eigenvalue of S", rc);
        L[10 * j] = sqrtl(d);
        for (i = j + 1; i < 9; ++i) {
            ld v = L[9 * i + j];
            for (k = 0; k < j; ++k) v -= L[9 * i + k] * L[9 * j + k];
            L[9 * i + j] = v / L[10 * j];
        }
    }
    check(O_SMALLEST, 0.0L, 1.0L, "", rc);
}

/* ---------------------------------------------------------------- the solvers */

static void check_solver(const target *t, const uint8_t *data, size_t size)
{
    const int span = t->npts_max - t->npts_min + 2; /* [npts_min - 1, npts_max] */
    const int npts = t->npts_max < 0 ? 0 : (size > 1 ? data[1] % span : 0) + t->npts_min - 1;
    const int n_in = t->n_fixed + t->n_per_pt * (npts > 0 ? npts : 0);
    const int n_out = t->per_solution * t->max_solutions;
    /* the batches that may run vector lanes: eq_planar_motion_batch (every variant), and
     * eq_planar_three_views_batch, which decomposes A21 and A23 by it (the default variant) */
    const int variants = !strcmp(t->name, "planar_motion");
    const int simd = variants || (!strcmp(t->name, "planar_three_views") && npts <= EQ_THREE_VIEW_BLOCK_PTS);
    const int nmat = variants ? 1 : 2; /* the 3x3 matrices at the start of the input: A, or A12 and A23 */
    const int nb = simd ? BATCH_SIMD : BATCH;
    double *in = decode(data, size, n_in), *ins = malloc((size_t)nb * (size_t)n_in * sizeof(double) + 1);
    double *out = malloc((size_t)n_out * sizeof(double)), *outs = malloc((size_t)nb * (size_t)n_out * sizeof(double));
    int st[BATCH_SIMD], rc, b, i, isa;
    set_current(in, n_in, npts);
    rc = t->single(npts, in, out);
    if (rc < EQ_ERR_ARGUMENT || rc > t->max_solutions) fail("return value out of range", rc);
    if (npts < t->npts_min) {
        if (rc != EQ_ERR_ARGUMENT) fail("npts below the minimum without EQ_ERR_ARGUMENT", rc);
    } else if (!all_finite(in, n_in) && rc != EQ_ERR_NONFINITE) {
        fail("non-finite input without EQ_ERR_NONFINITE", rc);
    } else if (all_finite(in, n_in) && rc == EQ_ERR_NONFINITE) {
        fail("EQ_ERR_NONFINITE for a finite input", rc);
    }
    if (rc > 0 && !all_finite(out, rc * t->per_solution)) fail("NaN or inf in a valid solution", rc);
    if (rc > 0 && t->oracle) t->oracle(npts, in, out, rc);
    for (b = 0; b < nb; ++b) /* instance b: the values rotated by b places; for a vector batch only the matrices' */
        for (i = 0; i < n_in; ++i)
            ins[(size_t)n_in * b + i] = !simd ? in[(i + b) % n_in]
                                        : i < 9 * nmat ? block_entry(in + i / 9 * 9, i % 9, b) : in[i];
    for (isa = EQ_ISA_NONE - 1; isa <= (variants ? eq_batch_isa() : EQ_ISA_NONE - 1); ++isa) {
        if (isa < EQ_ISA_NONE) t->batch((size_t)nb, npts, ins, outs, st); /* the default entry point */
        else eq_planar_motion_batch_isa(isa, (size_t)nb, npts, ins, outs, st);
        if (isa >= EQ_ISA_PORTABLE || (simd && !variants && eq_batch_isa() >= EQ_ISA_PORTABLE))
            vector_lanes += nb / EQ_SIMD_W * EQ_SIMD_W;
        for (b = 0; b < nb; ++b) {
            const double *xb = ins + (size_t)n_in * b, *ob = outs + (size_t)n_out * b;
            const int rb = t->single(npts, xb, out);
            if (st[b] != rb) fail("batch status differs from the single call", rb);
            if (rb > 0 && simd) { /* the vector lanes agree within the error bounds: the oracle */
                if (!all_finite(ob, rb * t->per_solution)) fail("NaN or inf in a valid batch solution", rb);
                set_current(xb, n_in, npts);
                t->oracle(npts, xb, ob, rb);
                set_current(in, n_in, npts);
            } else if (rb > 0 && memcmp(ob, out, (size_t)rb * t->per_solution * sizeof(double))) {
                fail("batch solutions differ from the single call", rb);
            }
        }
    }
    free(in); free(ins); free(out); free(outs);
}

/* ---------------------------------------------------------------- the kernels */

static void check_svd3(const double *A, int rc, const double *U, const double *s, const double *V)
{
    const ld amax = max_abs(A, 9);
    ld err = 0.0L;
    int i, j;
    if (rc != 0 && rc != EQ_ERR_NONFINITE && rc != EQ_ERR_DEGENERATE) fail("bad return value", rc);
    if (!all_finite(A, 9)) {
        if (rc != EQ_ERR_NONFINITE) fail("non-finite input without EQ_ERR_NONFINITE", rc);
        return;
    }
    if (rc == EQ_ERR_DEGENERATE && amax > 0.0L && frobenius(A, 9) <= DBL_MAX / 2)
        fail("EQ_ERR_DEGENERATE for a non-zero A with representable singular values", rc);
    if (rc) return;
    if (!all_finite(U, 9) || !all_finite(s, 3) || !all_finite(V, 9)) fail("NaN or inf in a valid SVD", rc);
    if (!(s[0] >= s[1] && s[1] >= s[2] && s[2] >= 0)) fail("singular values not sorted", rc);
    for (i = 0; i < 3; ++i)
        for (j = 0; j < 3; ++j) {
            const ld usv = (ld)U[3 * i] * s[0] * V[3 * j] + (ld)U[3 * i + 1] * s[1] * V[3 * j + 1] +
                           (ld)U[3 * i + 2] * s[2] * V[3 * j + 2];
            if (fabsl(usv - A[3 * i + j]) > err) err = fabsl(usv - A[3 * i + j]);
        }
    /* relative to |A|, plus the header's floor 2^-1074 (F12): the kernel works on 2^-e A (exact), and
     * only a singular value rounded back below the normal range errs by up to 2^-1075 absolutely;
     * sum_k |U_ik| |V_jk| <= 1 (unit rows) keeps its share of an entry of U diag(s) V^T below that */
    check(O_RECON, err, EQ_SVD_RTOL * amax + 0x1p-1074L, "A != U diag(s) V^T", rc);
    check(O_ORTHO, orthogonality(3, U), EQ_SVD_RTOL, "U is not orthogonal", rc);
    check(O_ORTHO, orthogonality(3, V), EQ_SVD_RTOL, "V is not orthogonal", rc);
}

static void check_sym_eig(int n, const double *S, int rc, const double *w, const double *V)
{
    ld err = 0.0L;
    int i, j, k;
    if (rc) {
        if (rc == EQ_ERR_DEGENERATE && frobenius(S, n * n) <= DBL_MAX / 2)
            fail("EQ_ERR_DEGENERATE with representable eigenvalues", rc);
        return;
    }
    if (!all_finite(w, n) || !all_finite(V, n * n)) fail("NaN or inf in a valid result", rc);
    for (i = 1; i < n; ++i)
        if (!(w[i - 1] <= w[i])) fail("eigenvalues not ascending", rc);
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            ld r = -(ld)V[n * i + j] * w[j];
            for (k = 0; k < n; ++k) r += (ld)S[n * i + k] * V[n * k + j];
            if (fabsl(r) > err) err = fabsl(r);
        }
    /* plus the header's floor 2^-1074 (F12): the kernel works on 2^-e S, and an eigenvalue rounded back
     * below the normal range errs by up to 2^-1075, times |V_ij| <= 1 in V diag(w) */
    check(O_RESID, err, n * EQ_SVD_RTOL * max_abs(S, n * n) + 0x1p-1074L, "S V != V diag(w)", rc);
    check(O_ORTHO, orthogonality(n, V), n * EQ_SVD_RTOL, "V is not orthogonal", rc);
}

static void check_solve(int n, const double *A, const double *b, const double *x)
{
    ld err = 0.0L, size = 0.0L;
    int i, k;
    if (!all_finite(x, n)) fail("NaN or inf in a valid result", 0);
    for (i = 0; i < n; ++i) {
        ld r = -(ld)b[i], m = fabsl(b[i]);
        for (k = 0; k < n; ++k) {
            r += (ld)A[n * i + k] * x[k];
            m += fabsl((ld)A[n * i + k] * x[k]);
        }
        if (fabsl(r) > err) err = fabsl(r);
        if (m > size) size = m;
    }
    /* an x entry below the normal range is off by up to 2^-1074: allow its product with |A| */
    check(O_RESID, err, SOLVE_K * DBL_EPSILON * size + n * 0x1p-1070L * max_abs(A, n * n), "A x != b", 0);
}

/* p(x) in long double by Horner's rule, with Higham's running error bound in *err. */
static ld horner_ld(int d, const double *c, ld x, ld *err)
{
    ld p = c[d], mu = 0.5L * fabsl(p);
    int i;
    for (i = d - 1; i >= 0; --i) {
        p = p * x + c[i];
        mu = mu * fabsl(x) + fabsl(p);
    }
    *err = LDBL_EPSILON * (2.0L * mu - fabsl(p)) + 0x1p-16000L;
    return p;
}

/* The sign of p(x) when long double evaluation certifies it, else 0. */
static int certain_sign(int d, const double *c, ld x)
{
    ld err, p = horner_ld(d, c, x, &err);
    return fabsl(p) > err ? (p > 0 ? 1 : -1) : 0;
}

/* x moved by k units in the last place of double precision (k may be negative). */
static ld ulps(double x, int k)
{
    const double u = nextafter(fabs(x), INFINITY) - fabs(x);
    return (ld)x + k * (ld)(isfinite(u) ? u : DBL_MAX * DBL_EPSILON);
}

static void check_real_roots(int degree, const double *c, int rc, const double *r)
{
    int d = degree, i, j, prev, prev_j;
    ld lead, bound = 0.0L, pts[3 * EQ_MAX_DEGREE + 8];
    int npt = 0;
    if (rc > degree || rc < EQ_ERR_ARGUMENT) fail("bad return value", rc);
    if (degree < 0 || degree > EQ_MAX_DEGREE) {
        if (rc != EQ_ERR_ARGUMENT) fail("degree out of range without EQ_ERR_ARGUMENT", rc);
        return;
    }
    if (!all_finite(c, degree + 1)) {
        if (rc != EQ_ERR_NONFINITE) fail("non-finite input without EQ_ERR_NONFINITE", rc);
        return;
    }
    while (d > 0 && c[d] == 0.0) --d;
    lead = c[d];
    for (i = 0; i < d; ++i) { /* Fujiwara's bound 2 max |c_i / c_d|^(1/(d-i)) in long double */
        const ld q = powl(fabsl(c[i] / lead), 1.0L / (d - i));
        if (2.0L * q > bound) bound = 2.0L * q;
    }
    if (rc == EQ_ERR_DEGENERATE) {
        int overflow = bound > 0x1p1020L;
        for (i = 0; i < d; ++i) overflow |= fabsl(c[i] / lead) > DBL_MAX;
        if (c[d] != 0.0 && !overflow) fail("EQ_ERR_DEGENERATE for a polynomial with representable roots", rc);
        return;
    }
    if (rc < 0) fail("bad return value", rc);
    if (!all_finite(r, rc)) fail("NaN or inf in a root", rc);
    for (i = 1; i < rc; ++i)
        if (!(r[i - 1] < r[i])) fail("roots not strictly ascending", rc);
    for (i = 0; i < rc; ++i) { /* backward error of each root, unless p changes sign within 16 ulps */
        ld err, mag = 0.0L, p = horner_ld(d, c, r[i], &err);
        const int below = certain_sign(d, c, ulps(r[i], -16)), above = certain_sign(d, c, ulps(r[i], 16));
        for (j = d; j >= 0; --j) mag = mag * fabsl(r[i]) + fabsl(c[j]);
        if (below && above && below != above)
            check(O_SIGN, 0.0L, 1.0L, "", rc);
        else
            check(O_ROOT, fabsl(p), ROOT_K * DBL_EPSILON * mag + err, "a root with a large residual", rc);
    }
    /* sample points: beyond the roots, 16 ulps either side of each root (the kernel stops within
     * 4 eps |x| of a root, by the running error bound), between roots */
    bound = bound > 1.0L ? 2.0L * bound : 2.0L;
    pts[npt++] = -bound;
    for (i = 0; i < rc; ++i) {
        if (i > 0 && !(ulps(r[i], -16) > ulps(r[i - 1], 16))) return; /* too close to sample between them */
        if (i > 0) pts[npt++] = 0.5L * ((ld)r[i - 1] + r[i]);
        pts[npt++] = ulps(r[i], -16);
        pts[npt++] = ulps(r[i], 16);
    }
    pts[npt++] = bound;
    for (i = 0, j = 0, prev = 0, prev_j = 0; i < npt; ++i) { /* j: the number of roots below pts[i] */
        const int s = certain_sign(d, c, pts[i]);
        while (j < rc && r[j] < pts[i]) ++j;
        if (s && prev && s != prev && j == prev_j) fail("a sign change of p with no root returned in between", rc);
        if (s) {
            prev = s;
            prev_j = j;
        }
    }
}

static void check_kernel(const target *t, const uint8_t *data, size_t size)
{
    /* n / degree in [min - 1, max + 1]: one invalid value either side */
    const int k = t->npts_max < 0 ? 0 : (size > 1 ? data[1] % (t->npts_max - t->npts_min + 3) : 0) + t->npts_min - 1;
    int rc, b;
    if (!strcmp(t->name, "svd3")) { /* eq_svd3, then eq_svd3_batch and its variants on a block and one more */
        double *A = decode(data, size, 9), U[9], s[3], V[9], As[9 * BATCH_SIMD], Us[9 * BATCH_SIMD];
        double ss[3 * BATCH_SIMD], Vs[9 * BATCH_SIMD];
        int st[BATCH_SIMD], isa, i;
        set_current(A, 9, 0);
        rc = eq_svd3(A, U, s, V);
        check_svd3(A, rc, U, s, V);
        for (b = 0; b < BATCH_SIMD; ++b)
            for (i = 0; i < 9; ++i) As[9 * b + i] = block_entry(A, i, b);
        for (isa = EQ_ISA_NONE - 1; isa <= eq_batch_isa(); ++isa) {
            if (isa < EQ_ISA_NONE) eq_svd3_batch(BATCH_SIMD, As, Us, ss, Vs, st);
            else eq_svd3_batch_isa(isa, BATCH_SIMD, As, Us, ss, Vs, st);
            if (isa >= EQ_ISA_PORTABLE) vector_lanes += BATCH_SIMD / EQ_SIMD_W * EQ_SIMD_W;
            for (b = 0; b < BATCH_SIMD; ++b) {
                if (st[b] != eq_svd3(As + 9 * b, U, s, V)) fail("batch status differs from the single call", st[b]);
                set_current(As + 9 * b, 9, 0);
                check_svd3(As + 9 * b, st[b], Us + 9 * b, ss + 3 * b, Vs + 9 * b);
            }
        }
        free(A);
    } else if (!strcmp(t->name, "sym_eig") || !strcmp(t->name, "solve")) {
        const int n = k, valid = n >= 1 && n <= EQ_MAX_N, m = valid ? n * n + n : 0;
        double *M = decode(data, size, m), *w = malloc((size_t)(m + 1) * sizeof(double));
        set_current(M, m, n);
        if (!strcmp(t->name, "sym_eig")) {
            int r, c;
            for (r = 0; r < n && valid; ++r) /* the kernel's contract: S symmetric */
                for (c = 0; c < r; ++c) M[r * n + c] = M[c * n + r];
            for (r = 0; r < n && valid; ++r) M[n * n + r] = 0.0; /* the right-hand side is solve's only */
            rc = eq_sym_eig(n, M, w, w + n);
        } else {
            rc = eq_solve(n, M, M + (valid ? n * n : 0), w);
        }
        if (rc > 0 || rc < EQ_ERR_ARGUMENT) fail("bad return value", rc);
        if (!valid && rc != EQ_ERR_ARGUMENT) fail("n out of range without EQ_ERR_ARGUMENT", rc);
        if (valid && !all_finite(M, m) && rc != EQ_ERR_NONFINITE) fail("non-finite input without EQ_ERR_NONFINITE", rc);
        if (valid && all_finite(M, m)) {
            if (!strcmp(t->name, "sym_eig")) check_sym_eig(n, M, rc, w, w + n);
            else if (rc == 0) check_solve(n, M, M + n * n, w);
        }
        free(M); free(w);
    } else { /* real_roots, and eq_real_roots_batch on five different polynomials */
        const int degree = k, valid = degree >= 0 && degree <= EQ_MAX_DEGREE, nc = valid ? degree + 1 : 0;
        const int w = degree > 0 ? degree : 1;
        double *c = decode(data, size, nc), *r = malloc((size_t)w * sizeof(double));
        double *cs = malloc(BATCH * (size_t)nc * sizeof(double) + 1), *rs = malloc(BATCH * (size_t)w * sizeof(double));
        int st[BATCH], i;
        set_current(c, nc, degree);
        rc = eq_real_roots(degree, c, r);
        check_real_roots(degree, c, rc, r);
        for (b = 0; b < BATCH; ++b)
            for (i = 0; i < nc; ++i) cs[(size_t)nc * b + i] = c[(i + b) % nc];
        eq_real_roots_batch(valid ? BATCH : 1, degree, cs, rs, st);
        for (b = 0; b < (valid ? BATCH : 1); ++b) {
            rc = eq_real_roots(degree, cs + (size_t)nc * b, r);
            if (st[b] != rc) fail("batch status differs from the single call", rc);
            if (rc > 0 && memcmp(rs + (size_t)w * b, r, (size_t)rc * sizeof(double)))
                fail("batch roots differ from the single call", rc);
        }
        free(c); free(r); free(cs); free(rs);
    }
}

/* libFuzzer (and fuzz/driver.c) call this once: the oracle summary is printed at exit. */
int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc; (void)argv;
    atexit(eq_fuzz_report);
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const target *t = &TARGETS[EQ_FUZZ_TARGET];
    if (t->single) check_solver(t, data, size);
    else check_kernel(t, data, size);
    return 0;
}

/* The target's name, for fuzz/run.sh and the plain driver. */
const char *eq_fuzz_target_name(void);
const char *eq_fuzz_target_name(void) { return TARGETS[EQ_FUZZ_TARGET].name; }
int eq_fuzz_n_targets(void);
int eq_fuzz_n_targets(void) { return N_TARGETS; }
