/* Fuzz harness for every entry point of generated/eqaudit_solvers.h (libFuzzer, or the plain
 * driver fuzz/driver.c).  Compile with -DEQ_FUZZ_TARGET=<index into TARGETS below>, e.g.
 *   clang -fsanitize=fuzzer,address,undefined -DEQ_FUZZ_TARGET=5 -Igenerated \
 *         fuzz/harness.c generated/eqaudit_solvers.c -lm
 *
 * Input bytes: byte 0 picks the decoding (even: raw little-endian doubles, the form of the
 * seed corpus; odd: each byte is a value on the grid (int8) / 8, so exact zeros, repeats,
 * collinear points and equal singular values are common), byte 1 picks the size argument
 * (npts, or n for the kernels), the rest are the values (missing ones are 0).
 * With -DEQ_FUZZ_MAX_EXP=E, a finite raw double with a binary exponent outside [-E, E] gets
 * its exponent reduced modulo E (its mantissa and sign kept): the contracts are then checked
 * on inputs whose products cannot overflow, apart from the overflow class of findings that
 * the full range finds at once (bench/FINDINGS.md).
 *
 * The harness aborts (a crash libFuzzer records) when
 *   - a return value is neither a documented error code nor a count in [0, max solutions];
 *   - a solution the return value calls valid contains NaN or infinity;
 *   - an input is non-finite and the return value is not EQ_ERR_NONFINITE;
 *   - the batch entry point (two copies of the instance) disagrees with the single call;
 * and AddressSanitizer sees every read past the documented input and write past the
 * documented output, since both are allocated to exactly their documented sizes. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eqaudit_solvers.h"

typedef int (*single_fn)(int npts, const double *in, double *out);
typedef void (*batch_fn)(size_t n, int npts, const double *in, double *out, int *status);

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

typedef struct {
    const char *name;
    single_fn single;
    batch_fn batch;
    int n_fixed, n_per_pt; /* n_in = n_fixed + n_per_pt * npts */
    int per_solution, max_solutions;
    int npts_max;          /* npts drawn in [npts_min, npts_max]; npts_max < 0: no size argument */
    int npts_min;          /* the smallest valid npts (smaller ones must give EQ_ERR_ARGUMENT) */
} target;

static const target TARGETS[] = {
    {"lzk_depth", lzk_depth_1, lzk_depth_n, 26, 0, 9, 1, -1, 0},
    {"lzk_angle", lzk_angle_1, lzk_angle_n, 9, 0, 1, 1, -1, 0},
    {"planar_pure4", planar_pure4_1, planar_pure4_n, 16, 0, 8, 1, -1, 0},
    {"planar_pure_lsq", planar_pure_lsq_1, planar_pure_lsq_n, 0, 4, 8, 1, 10, 4},
    {"planar_motion", planar_motion_1, planar_motion_n, 10, 2, 16, 2, 6, 0},
    {"planar_three_views", planar_three_views_1, planar_three_views_n, 19, 2, 27, 1, 6, 0},
    {"planar_small_motion", planar_small_motion_1, planar_small_motion_n, 10, 0, 8, 6, -1, 0},
    {"planar_translation", planar_translation_1, planar_translation_n, 9, 0, 5, 1, -1, 0},
    /* the kernels (single entry points only) */
    {"svd3", 0, 0, 9, 0, 0, 0, -1, 0},
    {"sym_eig", 0, 0, 0, 0, 0, 0, EQ_MAX_N, 1},
    {"solve", 0, 0, 0, 0, 0, 0, EQ_MAX_N, 1},
    {"real_roots", 0, 0, 1, 1, 0, 0, EQ_MAX_DEGREE, 0},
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

static void check_solver(const target *t, const uint8_t *data, size_t size)
{
    int span = t->npts_max - t->npts_min + 1 + (t->npts_min > 0); /* one invalid value below */
    int npts = t->npts_max < 0 ? 0 : (size > 1 ? data[1] % span : 0) + t->npts_min - (t->npts_min > 0);
    int n_in = t->n_fixed + t->n_per_pt * (npts > 0 ? npts : 0);
    int n_out = t->per_solution * t->max_solutions;
    double *in = decode(data, size, n_in), *in2 = malloc(2 * (size_t)n_in * sizeof(double));
    double *out = malloc((size_t)n_out * sizeof(double)), *out2 = malloc(2 * (size_t)n_out * sizeof(double));
    int st[2], rc;
    set_current(in, n_in, npts);
    rc = t->single(npts, in, out);
    if (rc < EQ_ERR_ARGUMENT || rc > t->max_solutions) fail("return value out of range", rc);
    if (npts < t->npts_min) {
        if (rc != EQ_ERR_ARGUMENT) fail("npts below the minimum without EQ_ERR_ARGUMENT", rc);
    } else if (!all_finite(in, n_in) && rc != EQ_ERR_NONFINITE) {
        fail("non-finite input without EQ_ERR_NONFINITE", rc);
    }
    if (rc > 0 && !all_finite(out, rc * t->per_solution)) fail("NaN or inf in a valid solution", rc);
    memcpy(in2, in, (size_t)n_in * sizeof(double));
    memcpy(in2 + n_in, in, (size_t)n_in * sizeof(double));
    t->batch(2, npts, in2, out2, st);
    if (st[0] != rc || st[1] != rc) fail("batch status differs from the single call", rc);
    if (rc > 0 && (memcmp(out2, out, (size_t)rc * t->per_solution * sizeof(double))
                   || memcmp(out2 + n_out, out, (size_t)rc * t->per_solution * sizeof(double))))
        fail("batch solutions differ from the single call", rc);
    free(in); free(in2); free(out); free(out2);
}

static void check_kernel(const target *t, const uint8_t *data, size_t size)
{
    int k = t->npts_max < 0 ? 0 : (size > 1 ? data[1] % (t->npts_max + 1) : 0);
    int rc, i, ok;
    if (!strcmp(t->name, "svd3")) {
        double *A = decode(data, size, 9), U[9], s[3], V[9];
        set_current(A, 9, 0);
        rc = eq_svd3(A, U, s, V);
        ok = all_finite(A, 9);
        if (rc != 0 && rc != EQ_ERR_NONFINITE && rc != EQ_ERR_DEGENERATE) fail("bad return value", rc);
        if (!ok && rc != EQ_ERR_NONFINITE) fail("non-finite input without EQ_ERR_NONFINITE", rc);
        if (rc == 0 && (!all_finite(U, 9) || !all_finite(s, 3) || !all_finite(V, 9)))
            fail("NaN or inf in a valid SVD", rc);
        if (rc == 0 && !(s[0] >= s[1] && s[1] >= s[2] && s[2] >= 0)) fail("singular values not sorted", rc);
        free(A);
    } else if (!strcmp(t->name, "sym_eig") || !strcmp(t->name, "solve")) {
        int n = k; /* 0 is invalid: must be EQ_ERR_ARGUMENT */
        double *M = decode(data, size, n * n + n), *w = malloc((size_t)(n * n + n + 1) * sizeof(double));
        set_current(M, n * n + n, n);
        if (!strcmp(t->name, "sym_eig")) {
            int r, c;
            for (r = 0; r < n; ++r) /* the kernel's contract: S symmetric */
                for (c = 0; c < r; ++c) M[r * n + c] = M[c * n + r];
            rc = eq_sym_eig(n, M, w, w + n);
            ok = all_finite(w, n + n * n);
            for (r = 0; r < n; ++r) M[n * n + r] = 0.0; /* the right-hand side is solve's only */
        } else {
            rc = eq_solve(n, M, M + n * n, w);
            ok = all_finite(w, n);
        }
        if (rc > 0 || rc < EQ_ERR_ARGUMENT) fail("bad return value", rc);
        if (n < 1 && rc != EQ_ERR_ARGUMENT) fail("n < 1 without EQ_ERR_ARGUMENT", rc);
        if (n >= 1 && !all_finite(M, n * n + n) && rc != EQ_ERR_NONFINITE)
            fail("non-finite input without EQ_ERR_NONFINITE", rc);
        if (rc == 0 && !ok) fail("NaN or inf in a valid result", rc);
        free(M); free(w);
    } else { /* real_roots */
        int degree = k;
        double *c = decode(data, size, degree + 1), *r = malloc((size_t)(degree > 0 ? degree : 1) * sizeof(double));
        set_current(c, degree + 1, degree);
        rc = eq_real_roots(degree, c, r);
        if (rc > degree || rc < EQ_ERR_ARGUMENT) fail("bad return value", rc);
        if (!all_finite(c, degree + 1) && rc != EQ_ERR_NONFINITE) fail("non-finite input without EQ_ERR_NONFINITE", rc);
        if (rc > 0 && !all_finite(r, rc)) fail("NaN or inf in a root", rc);
        for (i = 1; i < rc; ++i)
            if (!(r[i - 1] < r[i])) fail("roots not strictly ascending", rc);
        { /* the batch entry point: the same answers, bit for bit */
            const int w = degree > 0 ? degree : 1;
            double *c2 = malloc(2 * (size_t)(degree + 1) * sizeof(double)), *r2 = malloc(2 * (size_t)w * sizeof(double));
            int st[2];
            memcpy(c2, c, (size_t)(degree + 1) * sizeof(double));
            memcpy(c2 + degree + 1, c, (size_t)(degree + 1) * sizeof(double));
            eq_real_roots_batch(2, degree, c2, r2, st);
            if (st[0] != rc || st[1] != rc) fail("batch status differs from the single call", rc);
            if (rc > 0 && (memcmp(r2, r, (size_t)rc * sizeof(double)) || memcmp(r2 + w, r, (size_t)rc * sizeof(double))))
                fail("batch roots differ from the single call", rc);
            free(c2); free(r2);
        }
        free(c); free(r);
    }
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
