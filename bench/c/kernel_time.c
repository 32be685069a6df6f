/* Time eq_real_roots and eq_planar_motion_batch in C, without Python's call overhead.
 *   kernel_time roots DEGREE N REPEAT < coefficients   (N x (DEGREE + 1) float64, coef[i] of x^i)
 *   kernel_time motion N REPEAT [ISA] < inputs         (N x 10 float64: A, tol; npts = 0; ISA: EQ_ISA_* variant)
 *   kernel_time svd N REPEAT < inputs                  (the same inputs: eq_svd3 of each A alone)
 * prints the best time over REPEAT passes in ns per instance.  Built by bench/sextic_roots.py
 * with the library's flags (gcc -std=c99 -O2), linked with the library built by eqaudit.codegen.bindings. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "eqaudit_solvers.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(int argc, char **argv)
{
    int roots = argc > 1 && !strcmp(argv[1], "roots"), svd = argc > 1 && !strcmp(argv[1], "svd");
    int degree = roots && argc > 2 ? atoi(argv[2]) : 0;
    long n = argc > 2 + roots ? atol(argv[2 + roots]) : 0, i;
    int repeat = argc > 3 + roots ? atoi(argv[3 + roots]) : 5, r;
    const int isa = argc > 4 + roots ? atoi(argv[4 + roots]) : eq_batch_isa();
    size_t width = roots ? (size_t)degree + 1 : 10;
    double *in = malloc((size_t)n * width * sizeof(double)), *out = malloc((size_t)n * 32 * sizeof(double));
    int *status = malloc((size_t)n * sizeof(int));
    double best = 1e300, sink = 0.0;
    if (!in || !out || !status || n <= 0 || fread(in, sizeof(double), (size_t)n * width, stdin) != (size_t)n * width) {
        fprintf(stderr, "usage: kernel_time roots DEGREE N REPEAT | motion N REPEAT | svd N REPEAT, inputs on stdin\n");
        return 2;
    }
    for (r = 0; r < repeat; ++r) {
        double t = now();
        if (roots) {
            for (i = 0; i < n; ++i)
                sink += eq_real_roots(degree, in + (size_t)i * width, out);
        } else if (svd) {
            for (i = 0; i < n; ++i)
                sink += eq_svd3(in + (size_t)i * width, out, out + 9, out + 12);
        } else {
            eq_planar_motion_batch_isa(isa, (size_t)n, 0, in, out, status);
            sink += status[0];
        }
        t = now() - t;
        if (t < best) best = t;
    }
    printf("%.1f %g\n", best / (double)n * 1e9, sink);
    return 0;
}
