/* ------------------------------------------------------------------------------------
 * Kernels: what SymPy cannot give in closed form.  Written for robustness, verified
 * against mpmath exactly like the generated parts (tests/codegen/test_kernels.py).
 * ---------------------------------------------------------------------------------- */

#if defined(__FAST_MATH__) || defined(__ASSOCIATIVE_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "eqaudit_solvers.c needs IEEE 754 arithmetic (NaN and inf tests, error-free sums): compile it without -ffast-math, -ffinite-math-only and -fassociative-math"
#endif

#define EQ_LANES 4 /* matrices whose Jacobi sweeps eq_svd3_lanes interleaves */

int eq_finite(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

/* x 2^e for |e| <= 2046, in two exact steps (2^e itself may overflow or underflow). */
static double eq_scale2(double x, int e)
{
    return x * ldexp(1.0, e / 2) * ldexp(1.0, e - e / 2);
}

/* The binary exponent that brings max |x_i| (> 0) into [1/2, 1) when it lies outside [2^-100, 2^100]
 * (0 otherwise): scaling by a power of two is exact, and keeps the fourth powers (squares of Gram
 * entries) of the scaled values, times eps^2, in the normal range. */
static int eq_range_exponent(const double *x, size_t n)
{
    double big = 0.0;
    size_t i;
    int e = 0;
    for (i = 0; i < n; ++i)
        if (fabs(x[i]) > big)
            big = fabs(x[i]);
    if (big > 0.0 && (big < 0x1p-100 || big > 0x1p100))
        frexp(big, &e);
    return e;
}

/* The Jacobi rotation (c, s, t = s / c) that zeroes the off-diagonal of [[alpha, gamma], [gamma, beta]]
 * (gamma != 0): with d = beta - alpha and r = sqrt(d^2 + 4 gamma^2), t = 2 gamma / (d + sign(d) r) is
 * the smaller root of t^2 + (d / gamma) t - 1 = 0, and c = (|d| + r) / q, s = +-2 gamma / q with
 * q = sqrt(2 r (|d| + r)), two independent divisions after two square roots; for |gamma| < 1e-8 |d|,
 * t = gamma / d and c = 1 to double precision (the neglected terms are below (gamma / d)^2).  d and
 * gamma are first scaled by a power of two when tiny or huge (their squares must not under- or
 * overflow; on a rank-deficient matrix the diagonal and gamma can both tend to zero). */
static inline void eq_jacobi_rotation(double alpha, double beta, double gamma, double *c, double *s, double *t)
{
    double d = beta - alpha;
    const double m = fabs(d) > fabs(gamma) ? fabs(d) : fabs(gamma);
    if (m > 0.0 && (m < 0x1p-400 || m > 0x1p400)) {
        const int e = ilogb(m);
        d = eq_scale2(d, -e);
        gamma = eq_scale2(gamma, -e);
    }
    if (fabs(gamma) < 1e-8 * fabs(d)) {
        *t = *s = gamma / d;
        *c = 1.0;
    } else {
        const double r = sqrt(d * d + 4.0 * gamma * gamma), w = fabs(d) + r;
        const double g2 = d >= 0.0 ? 2.0 * gamma : -2.0 * gamma, q = sqrt(2.0 * r * w);
        *t = g2 / w;
        *c = w / q;
        *s = g2 / q;
    }
}

/* out = a x b. */
static void eq_cross(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* A unit vector orthogonal to the unit vector u. */
static void eq_orthogonal(const double u[3], double out[3])
{
    int k = fabs(u[0]) <= fabs(u[1]) ? (fabs(u[0]) <= fabs(u[2]) ? 0 : 2) : (fabs(u[1]) <= fabs(u[2]) ? 1 : 2);
    double e[3] = {0.0, 0.0, 0.0}, n;
    e[k] = 1.0;
    eq_cross(u, e, out);
    n = sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
    out[0] /= n; out[1] /= n; out[2] /= n;
}

/* One Jacobi rotation of lane l in the plane (p, q) (k the third index); returns 1 if it rotated. */
static inline int eq_gram_rotate(double g[3][3][EQ_LANES], double V[9][EQ_LANES], int l, int p, int q, int k)
{
    const double gpq = g[p][q][l];
    double c, s, t, xp, xq;
    int r;
    if (gpq * gpq <= EQ_EPS * EQ_EPS * fabs(g[p][p][l] * g[q][q][l]))
        return 0;
    eq_jacobi_rotation(g[p][p][l], g[q][q][l], gpq, &c, &s, &t);
    g[p][p][l] -= t * gpq;
    g[q][q][l] += t * gpq;
    g[p][q][l] = g[q][p][l] = 0.0;
    xp = g[k][p][l];
    xq = g[k][q][l];
    g[k][p][l] = g[p][k][l] = c * xp - s * xq;
    g[k][q][l] = g[q][k][l] = s * xp + c * xq;
    for (r = 0; r < 3; ++r) {
        const double vp = V[3 * r + p][l], vq = V[3 * r + q][l];
        V[3 * r + p][l] = c * vp - s * vq;
        V[3 * r + q][l] = s * vp + c * vq;
    }
    return 1;
}

/* Cyclic Jacobi on the Gram matrices G = B^T B of `lanes` (<= EQ_LANES) 3x3 matrices at once,
 * g[i][j][l] and V[i][l] (row-major 3x3, starts as I) for lane l: on return each G is diagonal to
 * rounding, G = V^T B^T B V.  The lanes are independent, so their rotations (latency-bound chains
 * of square roots and divisions) overlap in the pipeline; a lane stops rotating once converged. */
static void eq_gram_jacobi(int lanes, double g[3][3][EQ_LANES], double V[9][EQ_LANES])
{
    int sweep, l;
    for (sweep = 0; sweep < EQ_JACOBI_MAX_SWEEPS; ++sweep) {
        int rotated = 0;
        for (l = 0; l < lanes; ++l)
            rotated |= eq_gram_rotate(g, V, l, 0, 1, 2);
        for (l = 0; l < lanes; ++l)
            rotated |= eq_gram_rotate(g, V, l, 0, 2, 1);
        for (l = 0; l < lanes; ++l)
            rotated |= eq_gram_rotate(g, V, l, 1, 2, 0);
        if (!rotated)
            break;
    }
}

/* One-sided (Hestenes) Jacobi on the columns of W (row-major 3x3), the same rotations applied to
 * V, until every pair of columns is orthogonal to working precision relative to their norms,
 * |w_p . w_q| <= 8 eps |w_p| |w_q| (the dot product's own rounding is up to 3.3 eps |w_p| |w_q|).
 * The dot products are formed from the columns themselves, so small singular values keep their
 * accuracy (Demmel and Veselic 1992).  A pair with a column below 2^-300 |W|_F is left alone:
 * that column is below eps^5 |A| (and its square may be subnormal).  Returns 0, or
 * EQ_ERR_DEGENERATE when EQ_JACOBI_MAX_SWEEPS sweeps do not converge. */
static int eq_hestenes(double W[9], double V[9])
{
    static const int P[3] = {0, 0, 1}, Q[3] = {1, 2, 2};
    double total = 0.0; /* |W|_F^2, which the rotations keep */
    int sweep, k, r;
    for (k = 0; k < 9; ++k)
        total += W[k] * W[k];
    for (sweep = 0; sweep < EQ_JACOBI_MAX_SWEEPS; ++sweep) {
        int rotated = 0;
        for (k = 0; k < 3; ++k) {
            const int p = P[k], q = Q[k];
            double alpha = 0.0, beta = 0.0, gamma = 0.0, c, s, t;
            for (r = 0; r < 3; ++r) {
                alpha += W[3 * r + p] * W[3 * r + p];
                beta += W[3 * r + q] * W[3 * r + q];
                gamma += W[3 * r + p] * W[3 * r + q];
            }
            if (fabs(gamma) <= 8.0 * EQ_EPS * sqrt(alpha) * sqrt(beta) || (alpha < beta ? alpha : beta) <= 0x1p-600 * total)
                continue;
            rotated = 1;
            eq_jacobi_rotation(alpha, beta, gamma, &c, &s, &t);
            for (r = 0; r < 3; ++r) {
                const double wp = W[3 * r + p], wq = W[3 * r + q], vp = V[3 * r + p], vq = V[3 * r + q];
                W[3 * r + p] = c * wp - s * wq;
                W[3 * r + q] = s * wp + c * wq;
                V[3 * r + p] = c * vp - s * vq;
                V[3 * r + q] = s * vp + c * vq;
            }
        }
        if (!rotated)
            return 0;
    }
    return EQ_ERR_DEGENERATE;
}

/* U, sv and the sorted V of B = 2^-e A from the eigenvectors V of B^T B (one lane): W = B V,
 * made orthogonal by eq_hestenes, has columns sv_j U_j. */
static int eq_svd3_finish(const double B[9], int e, double U[9], double sv[3], double V[9])
{
    double W[9], n[3];
    int i, j, r;
    for (r = 0; r < 3; ++r)
        for (j = 0; j < 3; ++j)
            W[3 * r + j] = B[3 * r] * V[j] + B[3 * r + 1] * V[3 + j] + B[3 * r + 2] * V[6 + j];
    if (eq_hestenes(W, V))
        return EQ_ERR_DEGENERATE;
    for (j = 0; j < 3; ++j)
        n[j] = sqrt(W[j] * W[j] + W[3 + j] * W[3 + j] + W[6 + j] * W[6 + j]);
    for (i = 1; i < 3; ++i) { /* sort the columns by decreasing singular value (insertion sort of 3) */
        for (j = i; j > 0 && n[j] > n[j - 1]; --j) {
            double t = n[j];
            n[j] = n[j - 1];
            n[j - 1] = t;
            for (r = 0; r < 3; ++r) {
                t = W[3 * r + j]; W[3 * r + j] = W[3 * r + j - 1]; W[3 * r + j - 1] = t;
                t = V[3 * r + j]; V[3 * r + j] = V[3 * r + j - 1]; V[3 * r + j - 1] = t;
            }
        }
    }
    for (j = 0; j < 3; ++j)
        sv[j] = e ? eq_scale2(n[j], e) : n[j];
    if (!(n[0] > 0.0) || !isfinite(sv[0]))
        return EQ_ERR_DEGENERATE; /* A = 0 to rounding, or singular values beyond double range */
    for (r = 0; r < 3; ++r)
        U[3 * r] = W[3 * r] / n[0];
    {
        const double u1[3] = {U[0], U[3], U[6]}, proj = u1[0] * W[1] + u1[1] * W[4] + u1[2] * W[7];
        double u2[3], u3[3], norm, side;
        for (r = 0; r < 3; ++r) /* U2: W2 made orthogonal to U1 (Gram-Schmidt) */
            u2[r] = W[3 * r + 1] - proj * u1[r];
        norm = sqrt(u2[0] * u2[0] + u2[1] * u2[1] + u2[2] * u2[2]);
        if (norm > EQ_EPS * n[0]) {
            for (r = 0; r < 3; ++r)
                u2[r] /= norm;
        } else { /* rank 1: any unit vector orthogonal to U1 */
            eq_orthogonal(u1, u2);
        }
        eq_cross(u1, u2, u3); /* U3 = +-U1 x U2, on the side of W3 (orthonormal even when sv3 << sv1) */
        side = u3[0] * W[2] + u3[1] * W[5] + u3[2] * W[8] < 0.0 ? -1.0 : 1.0;
        for (r = 0; r < 3; ++r) {
            U[3 * r + 1] = u2[r];
            U[3 * r + 2] = side * u3[r];
        }
    }
    return 0;
}

/* eq_svd3 of the matrices A + 9 l, l < lanes (<= EQ_LANES), into U + 9 l, sv + 3 l, V + 9 l,
 * with the return codes in rc[l]: the Jacobi sweeps of all lanes run interleaved. */
static void eq_svd3_lanes(int lanes, const double *A, double *U, double *sv, double *V, int *rc)
{
    double B[EQ_LANES][9], g[3][3][EQ_LANES], W[9][EQ_LANES];
    int e[EQ_LANES], i, j, l;
    for (l = 0; l < lanes; ++l) {
        const double *a = A + 9 * l;
        rc[l] = eq_finite(a, 9) ? 0 : EQ_ERR_NONFINITE;
        e[l] = rc[l] ? 0 : eq_range_exponent(a, 9);
        for (i = 0; i < 9; ++i) { /* B = 2^-e A, so that B^T B neither overflows nor underflows */
            B[l][i] = rc[l] ? 0.0 : e[l] ? eq_scale2(a[i], -e[l]) : a[i];
            W[i][l] = (i % 4 == 0) ? 1.0 : 0.0;
        }
        for (i = 0; i < 3; ++i)
            for (j = i; j < 3; ++j)
                g[i][j][l] = g[j][i][l] = B[l][i] * B[l][j] + B[l][3 + i] * B[l][3 + j] + B[l][6 + i] * B[l][6 + j];
    }
    eq_gram_jacobi(lanes, g, W);
    for (l = 0; l < lanes; ++l) {
        if (rc[l])
            continue;
        for (i = 0; i < 9; ++i)
            V[9 * l + i] = W[i][l];
        rc[l] = eq_svd3_finish(B[l], e[l], U + 9 * l, sv + 3 * l, V + 9 * l);
    }
}

int eq_svd3(const double *EQ_RESTRICT A, double *EQ_RESTRICT U, double *EQ_RESTRICT sv, double *EQ_RESTRICT V)
{
    int rc;
    eq_svd3_lanes(1, A, U, sv, V, &rc);
    return rc;
}

int eq_sym_eig(int n, const double *EQ_RESTRICT S, double *EQ_RESTRICT w, double *EQ_RESTRICT V)
{
    double a[EQ_MAX_N * EQ_MAX_N];
    int sweep, p, q, r, i, j, e;
    if (n < 1 || n > EQ_MAX_N)
        return EQ_ERR_ARGUMENT;
    if (!eq_finite(S, (size_t)n * (size_t)n))
        return EQ_ERR_NONFINITE;
    e = eq_range_exponent(S, (size_t)n * (size_t)n);
    for (i = 0; i < n * n; ++i) { /* a = 2^-e S: no overflow in the rotations */
        a[i] = e ? eq_scale2(S[i], -e) : S[i];
        V[i] = (i % (n + 1) == 0) ? 1.0 : 0.0;
    }
    for (sweep = 0;; ++sweep) {
        int rotated = 0;
        if (sweep == EQ_JACOBI_MAX_SWEEPS)
            return EQ_ERR_DEGENERATE; /* not converged */
        for (p = 0; p < n - 1; ++p) {
            for (q = p + 1; q < n; ++q) {
                double apq = a[n * p + q], c, s, t;
                if (fabs(apq) <= EQ_EPS * sqrt(fabs(a[n * p + p])) * sqrt(fabs(a[n * q + q])) || apq == 0.0)
                    continue;
                rotated = 1;
                eq_jacobi_rotation(a[n * p + p], a[n * q + q], apq, &c, &s, &t);
                for (r = 0; r < n; ++r) { /* columns p, q */
                    double xp = a[n * r + p], xq = a[n * r + q];
                    a[n * r + p] = c * xp - s * xq;
                    a[n * r + q] = s * xp + c * xq;
                }
                for (r = 0; r < n; ++r) { /* rows p, q */
                    double xp = a[n * p + r], xq = a[n * q + r];
                    a[n * p + r] = c * xp - s * xq;
                    a[n * q + r] = s * xp + c * xq;
                }
                a[n * p + q] = a[n * q + p] = 0.0;
                for (r = 0; r < n; ++r) {
                    double vp = V[n * r + p], vq = V[n * r + q];
                    V[n * r + p] = c * vp - s * vq;
                    V[n * r + q] = s * vp + c * vq;
                }
            }
        }
        if (!rotated)
            break;
    }
    for (i = 0; i < n; ++i)
        w[i] = e ? eq_scale2(a[n * i + i], e) : a[n * i + i];
    if (!eq_finite(w, (size_t)n))
        return EQ_ERR_DEGENERATE; /* an eigenvalue beyond the double range */
    for (i = 1; i < n; ++i) { /* ascending eigenvalues, columns of V follow */
        for (j = i; j > 0 && w[j] < w[j - 1]; --j) {
            double t = w[j];
            w[j] = w[j - 1];
            w[j - 1] = t;
            for (r = 0; r < n; ++r) {
                t = V[n * r + j]; V[n * r + j] = V[n * r + j - 1]; V[n * r + j - 1] = t;
            }
        }
    }
    return 0;
}

int eq_solve(int n, const double *EQ_RESTRICT A, const double *EQ_RESTRICT b, double *EQ_RESTRICT x)
{
    double m[EQ_MAX_N * (EQ_MAX_N + 1)], big = 0.0;
    int i, j, k, w = n + 1, ea, eb;
    if (n < 1 || n > EQ_MAX_N)
        return EQ_ERR_ARGUMENT;
    if (!eq_finite(A, (size_t)n * (size_t)n) || !eq_finite(b, (size_t)n))
        return EQ_ERR_NONFINITE;
    ea = eq_range_exponent(A, (size_t)n * (size_t)n);
    eb = eq_range_exponent(b, (size_t)n);
    for (i = 0; i < n; ++i) { /* (2^-ea A) y = 2^-eb b, x = 2^(eb-ea) y: no overflow in the elimination */
        for (j = 0; j < n; ++j) {
            m[w * i + j] = ea ? eq_scale2(A[n * i + j], -ea) : A[n * i + j];
            if (fabs(m[w * i + j]) > big)
                big = fabs(m[w * i + j]);
        }
        m[w * i + n] = eb ? eq_scale2(b[i], -eb) : b[i];
    }
    for (k = 0; k < n; ++k) {
        int piv = k;
        for (i = k + 1; i < n; ++i)
            if (fabs(m[w * i + k]) > fabs(m[w * piv + k]))
                piv = i;
        if (!(fabs(m[w * piv + k]) > EQ_PIVOT_RTOL * big))
            return EQ_ERR_DEGENERATE;
        if (piv != k)
            for (j = k; j <= n; ++j) {
                double t = m[w * k + j];
                m[w * k + j] = m[w * piv + j];
                m[w * piv + j] = t;
            }
        for (i = k + 1; i < n; ++i) {
            double f = m[w * i + k] / m[w * k + k];
            for (j = k + 1; j <= n; ++j)
                m[w * i + j] -= f * m[w * k + j];
        }
    }
    for (i = n - 1; i >= 0; --i) {
        double s = m[w * i + n];
        for (j = i + 1; j < n; ++j)
            s -= m[w * i + j] * x[j];
        x[i] = s / m[w * i + i];
    }
    for (i = 0; ea != eb && i < n; ++i)
        x[i] = eq_scale2(x[i], eb - ea);
    return eq_finite(x, (size_t)n) ? 0 : EQ_ERR_DEGENERATE; /* x beyond double range */
}

/* a + b = s + *e exactly (Knuth's TwoSum). */
static double eq_two_sum(double a, double b, double *e)
{
    const double s = a + b, z = s - a;
    *e = (a - (s - z)) + (b - z);
    return s;
}

/* c + sum_k x[k] y[k] as if computed in twice the working precision, then rounded (Ogita, Rump,
 * Oishi's Dot2: products split exactly by fma, sums by TwoSum). */
static double eq_dot2(int n, const double *x, const double *y, double c)
{
    double s = c, e = 0.0, t;
    int k;
    for (k = 0; k < n; ++k) {
        const double p = x[k] * y[k], pe = fma(x[k], y[k], -p);
        s = eq_two_sum(s, p, &t);
        e += t + pe;
    }
    return s + e;
}

/* p and its derivatives at one point, in a scaled form that cannot overflow: with xs = x 2^-k and
 * the coefficients c_i 2^(k i - m) (cs), f = p(x) 2^-m, d1 = p'(x) 2^(k-m), d2 = p''(x) 2^(2k-m),
 * err bounds the rounding error of f.  k = m = 0 (c itself) unless the plain evaluation over- or
 * underflows; then 2^k is the binary order of x and 2^m that of the largest term c_i x^i. */
typedef struct {
    double f, err, d1, d2, xs;
    int k, m;
    const double *c; /* the coefficients evaluated: c or cs */
} eq_value;

/* Horner's rule for p, p', p'' on the coefficients v->c at v->xs, with Higham's running bound on the
 * rounding error of p (Accuracy and Stability of Numerical Algorithms, Alg. 5.1); returns the bound's
 * running sum mu. */
static double eq_horner_pass(int d, eq_value *v)
{
    const double *c = v->c, x = v->xs, ax = fabs(x);
    double p = c[d], q = 0.0, r = 0.0, mu = 0.5 * fabs(p);
    int i;
    for (i = d - 1; i >= 0; --i) {
        r = r * x + q;
        q = q * x + p;
        p = p * x + c[i];
        mu = mu * ax + fabs(p);
    }
    v->f = p;
    v->d1 = q;
    v->d2 = 2.0 * r;
    v->err = EQ_EPS * (2.0 * mu - fabs(p));
    return mu;
}

/* p(x) (coefficients c[0..d], c[i] of x^i) into *v by eq_horner_pass, rescaled into cs[0..d] when
 * the plain evaluation leaves the range where its rounding bound holds.  A scaled coefficient
 * below the normal range loses at most 2^-1075 (times xs^i <= 2^d), which err includes. */
static void eq_horner(int d, const double *c, double x, double *cs, eq_value *v)
{
    double mu;
    int i, top = -(1 << 20);
    v->c = c;
    v->xs = x;
    v->k = v->m = 0;
    mu = eq_horner_pass(d, v);
    if (x == 0.0)
        v->err = 0.0; /* p(0) = c_0 exactly */
    if (x == 0.0 || (mu < 0x1p1000 && mu > 0x1p-900))
        return; /* mu = 0 at x != 0 is an underflow (c_d != 0 makes the exact sum positive, F12) */
    v->k = ilogb(x);
    for (i = 0; i <= d; ++i)
        if (c[i] != 0.0 && ilogb(c[i]) + v->k * i > top)
            top = ilogb(c[i]) + v->k * i;
    v->m = top;
    for (i = 0; i <= d; ++i)
        cs[i] = ldexp(c[i], v->k * i - v->m);
    v->c = cs;
    v->xs = ldexp(x, -v->k);
    eq_horner_pass(d, v);
    v->err += (double)(d + 1) * ldexp(1.0, d - 1074);
}

/* v->f recomputed to twice the working precision, on the same (scaled) coefficients: the
 * compensated Horner scheme (Graillat, Langlois, Louvet 2009; TwoProduct by fma, TwoSum by
 * Knuth), with its error bound eps |p| + (2 d eps)^2 sum |c_i x^i| (and the scaling's) in v->err. */
static void eq_horner_compensated(int d, eq_value *v)
{
    const double *c = v->c, x = v->xs, ax = fabs(x);
    double p = c[d], e = 0.0, mu = fabs(p);
    int i;
    for (i = d - 1; i >= 0; --i) {
        const double prod = p * x, perr = fma(p, x, -prod);
        double serr;
        p = eq_two_sum(prod, c[i], &serr);
        e = e * x + (perr + serr);
        mu = mu * ax + fabs(c[i]);
    }
    v->f = p + e;
    v->err = EQ_EPS * fabs(p + e) + 4.0 * (double)(d * d) * EQ_EPS * EQ_EPS * mu +
             (v->k || v->m ? (double)(d + 1) * ldexp(1.0, d - 1074) : 0.0);
}

/* p(x) into *v with its sign certain whenever possible: the compensated value where the plain one
 * is zero to rounding and precise is allowed; returns 1 when even that is zero to rounding. */
static int eq_sign_value(int d, const double *c, double x, int precise, double *cs, eq_value *v)
{
    eq_horner(d, c, x, cs, v);
    if (fabs(v->f) <= v->err && precise)
        eq_horner_compensated(d, v);
    return !(fabs(v->f) > v->err);
}

/* A point inside the bracket (lo, hi) that halves it in the floating-point sense: 0 when it
 * straddles 0, the power of two halfway between the ends' exponents when they are more than a
 * factor 4 apart (an end may be 0), else the midpoint; a bracket of any width, (-DBL_MAX, DBL_MAX)
 * included, shrinks to an ulp in at most about 11 + 53 halvings, and nothing overflows. */
static double eq_midpoint(double lo, double hi)
{
    const double a = fabs(lo) < fabs(hi) ? fabs(lo) : fabs(hi), b = fabs(lo) < fabs(hi) ? fabs(hi) : fabs(lo);
    if (lo < 0.0 && hi > 0.0)
        return 0.0;
    if (b > 4.0 * a) { /* the exponents only then: ilogb is a library call */
        const int ea = a > 0.0 ? ilogb(a) : -1074, eb = ilogb(b);
        if (eb - ea >= 2) {
            const double m = ldexp(1.0, (ea + eb) / 2);
            return hi > 0.0 ? m : -m;
        }
    }
    return 0.5 * lo + 0.5 * hi;
}

/* x 2^k (exact): the library call only where k != 0, the rare rescaled evaluation of eq_horner. */
static double eq_unscaled(double x, int k)
{
    return k ? ldexp(x, k) : x;
}

/* The root of p in [lo, hi] where p changes sign (rising: p(lo) < 0 < p(hi)), from x, into *root:
 * Halley steps kept inside the shrinking bracket, a bisection (eq_midpoint) whenever a step would
 * leave it or is not half the one before (rtsafe, Numerical Recipes 9.4) or the bracket has not
 * been halved in three steps (Halley from far away moves by a constant factor only).  The bracket
 * moves only on certain signs.  Once p(x) is zero to rounding, if precise and the root is not yet
 * known to a few units in the last place, the search goes on with compensated values.  Every
 * test is on the scaled values of eq_horner (the ratios do not depend on the scale).  Returns 0,
 * or EQ_ERR_DEGENERATE when EQ_ROOT_MAX_STEPS steps do not converge. */
static int eq_bracketed_root(int d, const double *c, double lo, double hi, int rising, int precise, double x,
                             double *root)
{
    double step = hi - lo, last = step, split = eq_midpoint(lo, hi), cs[EQ_MAX_DEGREE + 1];
    int it, compensated = 0;
    for (it = 0; it < EQ_ROOT_MAX_STEPS; ++it) {
        double nx;
        eq_value v;
        eq_horner(d, c, x, cs, &v);
        if (compensated)
            eq_horner_compensated(d, &v);
        if (fabs(v.f) <= v.err) {
            if (compensated || !precise || v.err <= 4.0 * EQ_EPS * fabs(v.xs * v.d1))
                break;
            compensated = 1;
            last = step = hi - lo;
            continue;
        }
        if ((v.f < 0.0) == rising) lo = x; else hi = x;
        if (fabs(v.f) <= EQ_EPS * fabs(v.xs * v.d1))
            break; /* the Newton step is below the rounding of x */
        nx = x - eq_unscaled(2.0 * v.f * v.d1 / (2.0 * v.d1 * v.d1 - v.f * v.d2), v.k); /* Halley */
        if (!(nx > lo && nx < hi) || fabs(nx - x) > 0.5 * last)
            nx = eq_midpoint(lo, hi);
        if (it % 3 == 2) { /* the bracket must lie in one half of the one three steps ago */
            if (lo < split && hi > split)
                nx = eq_midpoint(lo, hi);
            split = eq_midpoint(lo, hi);
        }
        last = step;
        step = fabs(nx - x);
        x = nx;
        if (step <= EQ_EPS * fabs(x))
            break;
    }
    *root = x;
    return it < EQ_ROOT_MAX_STEPS && isfinite(x) ? 0 : EQ_ERR_DEGENERATE;
}

/* The real roots of p (degree m) given the sorted real roots crit[0..nc) of p': p is monotone
 * between consecutive critical points, so each such interval (and the two out to the bound)
 * holds a root exactly when p changes sign across it; a critical point where p is zero to
 * rounding is a multiple root.  At most m roots, ascending and distinct; EQ_ERR_DEGENERATE when a
 * root search does not converge. */
static int eq_roots_between(int m, const double *c, const double *crit, int nc, double bound, int precise,
                            double *out)
{
    double u = -bound, cv[EQ_MAX_DEGREE + 1];
    eq_value vu = {0.0, 0.0, 0.0, 0.0, 0.0, 0, 0, 0}, vv = vu;
    int j, n = 0, zu = 0, zv = 0;
    vu.f = m % 2 ? -c[m] : c[m]; /* beyond the bound: the sign of c_m x^m */
    for (j = 0; j <= nc && n < m; ++j) {
        const double v = j < nc ? crit[j] : bound;
        if (j < nc) {
            zv = eq_sign_value(m, c, v, precise, cv, &vv);
        } else {
            vv.f = c[m];
            vv.m = 0;
        }
        if (!zu && !zv && v > u && (vu.f < 0.0) != (vv.f < 0.0)) {
            /* start where p's Taylor parabola at the nearer critical end (p' = 0 there) vanishes */
            const int from_u = j > 0 && (j == nc || ilogb(vu.f) + vu.m < ilogb(vv.f) + vv.m);
            const eq_value *w = from_u ? &vu : &vv;
            const double q = -2.0 * w->f / w->d2, r = q > 0.0 ? eq_unscaled(sqrt(q), w->k) : 0.0;
            const double x0 = q > 0.0 ? (from_u ? u + r : v - r) : eq_midpoint(u, v);
            if (eq_bracketed_root(m, c, u, v, vu.f < 0.0, precise, x0 > u && x0 < v ? x0 : eq_midpoint(u, v), out + n++))
                return EQ_ERR_DEGENERATE;
        }
        if (zv && j < nc && n < m && (n == 0 || v > out[n - 1]))
            out[n++] = v;
        u = v; vu = vv; zu = zv;
    }
    return n;
}

/* 1 if x is 0 or a normal double (finite, not subnormal). */
static int eq_normal_or_zero(double x)
{
    return x == 0.0 || (isfinite(x) && fabs(x) >= DBL_MIN);
}

/* floor(a / b) for b > 0. */
static int eq_floor_div(int a, int b)
{
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

/* Whether 2^e bounds the moduli of the roots of p of degree d (c[0..d], c[d] != 0): Cauchy's
 * sum_{i<d} |c_i / c_d| 2^(e(i-d)) < 1, each term formed from the ratio of the mantissas, r[i],
 * and the difference of the exponents, x[i] (no over- or underflow of c_i / c_d), with room for
 * the rounding of the sum. */
static int eq_bounds_roots(int d, const double *r, const int *x, int e)
{
    double s = 0.0;
    int i;
    for (i = 0; i < d; ++i)
        s += ldexp(r[i], x[i] + e * (i - d));
    return s * (1.0 + 4.0 * (double)d * EQ_EPS) < 1.0;
}

/* The exponent of a power of two B beyond every root of p of degree d (c[0..d], c[d] != 0),
 * within a factor 2 of the positive root of Cauchy's polynomial: bisection on the exponent,
 * started between max |c_i / c_d|^(1/(d-i)) and Fujiwara's bound 2 max |c_i / c_d|^(1/(d-i))
 * from the exponents of c_i and c_d (one more either side: the ratio's exponent is theirs +-1). */
static int eq_root_bound(int d, const double *c)
{
    double r[EQ_MAX_DEGREE];
    int x[EQ_MAX_DEGREE], lo = -1076, hi = -1075, i, xd;
    const double md = fabs(frexp(c[d], &xd));
    for (i = 0; i < d; ++i) {
        r[i] = fabs(frexp(c[i], &x[i])) / md;
        x[i] -= xd;
    }
    for (i = 0; i < d; ++i)
        if (c[i] != 0.0) {
            const int e = ilogb(c[i]) - ilogb(c[d]);
            const int l = eq_floor_div(e, d - i) - 2, h = 3 - eq_floor_div(-e - 1, d - i);
            lo = lo > l ? lo : l;
            hi = hi > h ? hi : h;
        }
    while (!eq_bounds_roots(d, r, x, hi))
        ++hi;
    while (hi - lo > 1) {
        const int mid = lo + (hi - lo) / 2;
        if (eq_bounds_roots(d, r, x, mid)) hi = mid; else lo = mid;
    }
    return hi;
}

/* The distinct real roots, ascending, of the monic x^2 + c[1] x + c[0] (a derivative of p: a root
 * counts as double when the discriminant is zero to rounding). */
static int eq_quadratic_roots(const double *c, double *out)
{
    const double h = 0.5 * c[1], disc = h * h - c[0], err = 2.0 * EQ_EPS * (h * h + fabs(c[0]));
    double r, other;
    if (fabs(disc) <= err) {
        out[0] = -h;
        return 1;
    }
    if (disc < 0.0)
        return 0;
    r = -h - (h >= 0.0 ? sqrt(disc) : -sqrt(disc)); /* the root of larger modulus, no cancellation */
    other = c[0] / r; /* Vieta */
    out[0] = h >= 0.0 ? r : other;
    out[1] = h >= 0.0 ? other : r;
    return 2;
}

int eq_real_roots(int degree, const double *EQ_RESTRICT coef, double *EQ_RESTRICT roots)
{
    double der[EQ_MAX_DEGREE][EQ_MAX_DEGREE + 1], crit[EQ_MAX_DEGREE], next[EQ_MAX_DEGREE], bound;
    int d = degree, i, k, nc, e;
    if (degree < 0 || degree > EQ_MAX_DEGREE)
        return EQ_ERR_ARGUMENT;
    if (!eq_finite(coef, (size_t)degree + 1))
        return EQ_ERR_NONFINITE;
    while (d > 0 && coef[d] == 0.0)
        --d;
    if (d == 0)
        return coef[0] == 0.0 ? EQ_ERR_DEGENERATE : 0;
    e = eq_root_bound(d, coef); /* by Gauss-Lucas it also bounds the roots of every derivative */
    if (e > 1023)
        return EQ_ERR_DEGENERATE; /* roots possibly beyond the double range */
    bound = ldexp(1.0, e);
    for (i = 0; i <= d; ++i)
        der[0][i] = coef[i];
    for (k = 1; k < d; ++k) /* der[k]: the k-th derivative over d (d - 1) ... (d - k + 1): no overflow */
        for (i = 0; i <= d - k; ++i)
            der[k][i] = (double)(i + 1) / (double)(d - k + 1) * der[k - 1][i + 1];
    {
        const double *q = der[d - 2 > 0 ? d - 2 : 0], mc[2] = {q[0] / q[2], q[1] / q[2]};
        if (d > 2 && eq_normal_or_zero(mc[0]) && eq_normal_or_zero(mc[1])) {
            nc = eq_quadratic_roots(mc, crit); /* the roots of the quadratic (d-2)-th derivative, made monic */
            k = d - 3;
        } else { /* the root of the linear (d-1)-th derivative (inside the bound up to rounding) */
            crit[0] = -der[d - 1][0] / der[d - 1][1];
            crit[0] = crit[0] < -bound ? -bound : crit[0] > bound ? bound : crit[0];
            nc = 1;
            k = d - 2;
        }
    }
    for (; k >= 0; --k) { /* the roots of der[k] from those of der[k+1]; p itself unrounded */
        nc = eq_roots_between(d - k, der[k], crit, nc, bound, k == 0, next);
        if (nc < 0)
            return nc;
        for (i = 0; i < nc; ++i)
            crit[i] = next[i];
    }
    for (i = 0; i < nc; ++i)
        roots[i] = crit[i];
    return nc;
}

void eq_real_roots_batch(size_t n, int degree, const double *EQ_RESTRICT coef, double *EQ_RESTRICT roots,
                         int *EQ_RESTRICT status)
{
    size_t i;
    const size_t w = degree > 0 ? (size_t)degree : 1;
    for (i = 0; i < n; ++i)
        status[i] = eq_real_roots(degree, coef + (size_t)(degree + 1) * i, roots + w * i);
}
