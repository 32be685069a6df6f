/* ------------------------------------------------------------------------------------
 * Kernels: what SymPy cannot give in closed form.  Written for robustness, verified
 * against mpmath exactly like the generated parts (tests/codegen/test_kernels.py).
 * ---------------------------------------------------------------------------------- */

int eq_finite(const double *x, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

/* Jacobi rotation (c, s) that zeroes the off-diagonal of [[alpha, gamma], [gamma, beta]]. */
static void eq_jacobi_rotation(double alpha, double beta, double gamma, double *c, double *s)
{
    const double zeta = (beta - alpha) / (2.0 * gamma);
    const double t = (zeta >= 0.0 ? 1.0 : -1.0) / (fabs(zeta) + sqrt(1.0 + zeta * zeta));
    *c = 1.0 / sqrt(1.0 + t * t);
    *s = *c * t;
}

/* A unit vector orthogonal to the unit vector u. */
static void eq_orthogonal(const double u[3], double out[3])
{
    int k = fabs(u[0]) <= fabs(u[1]) ? (fabs(u[0]) <= fabs(u[2]) ? 0 : 2) : (fabs(u[1]) <= fabs(u[2]) ? 1 : 2);
    double e[3] = {0.0, 0.0, 0.0}, n;
    e[k] = 1.0;
    out[0] = u[1] * e[2] - u[2] * e[1];
    out[1] = u[2] * e[0] - u[0] * e[2];
    out[2] = u[0] * e[1] - u[1] * e[0];
    n = sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
    out[0] /= n; out[1] /= n; out[2] /= n;
}

int eq_svd3(const double A[9], double U[9], double sv[3], double V[9])
{
    double B[9], n[3];
    int sweep, p, q, r, i, j;
    if (!eq_finite(A, 9))
        return EQ_ERR_NONFINITE;
    memcpy(B, A, sizeof B);
    for (i = 0; i < 9; ++i)
        V[i] = (i % 4 == 0) ? 1.0 : 0.0;
    for (sweep = 0; sweep < EQ_JACOBI_MAX_SWEEPS; ++sweep) {
        int rotated = 0;
        for (p = 0; p < 2; ++p) {
            for (q = p + 1; q < 3; ++q) {
                double alpha = 0.0, beta = 0.0, gamma = 0.0, c, s;
                for (r = 0; r < 3; ++r) {
                    alpha += B[3 * r + p] * B[3 * r + p];
                    beta += B[3 * r + q] * B[3 * r + q];
                    gamma += B[3 * r + p] * B[3 * r + q];
                }
                if (fabs(gamma) <= EQ_EPS * sqrt(alpha) * sqrt(beta))
                    continue;
                rotated = 1;
                eq_jacobi_rotation(alpha, beta, gamma, &c, &s);
                for (r = 0; r < 3; ++r) {
                    double bp = B[3 * r + p], bq = B[3 * r + q], vp = V[3 * r + p], vq = V[3 * r + q];
                    B[3 * r + p] = c * bp - s * bq;
                    B[3 * r + q] = s * bp + c * bq;
                    V[3 * r + p] = c * vp - s * vq;
                    V[3 * r + q] = s * vp + c * vq;
                }
            }
        }
        if (!rotated)
            break;
    }
    for (j = 0; j < 3; ++j)
        n[j] = sqrt(B[j] * B[j] + B[3 + j] * B[3 + j] + B[6 + j] * B[6 + j]);
    /* sort the columns by decreasing singular value (insertion sort of 3) */
    for (i = 1; i < 3; ++i) {
        for (j = i; j > 0 && n[j] > n[j - 1]; --j) {
            double t = n[j];
            n[j] = n[j - 1];
            n[j - 1] = t;
            for (r = 0; r < 3; ++r) {
                t = B[3 * r + j]; B[3 * r + j] = B[3 * r + j - 1]; B[3 * r + j - 1] = t;
                t = V[3 * r + j]; V[3 * r + j] = V[3 * r + j - 1]; V[3 * r + j - 1] = t;
            }
        }
    }
    if (!(n[0] > 0.0))
        return EQ_ERR_DEGENERATE;
    for (j = 0; j < 3; ++j) {
        sv[j] = n[j];
        for (r = 0; r < 3; ++r)
            U[3 * r + j] = n[j] > EQ_EPS * n[0] ? B[3 * r + j] / n[j] : 0.0;
    }
    if (!(n[1] > EQ_EPS * n[0])) { /* rank 1: any unit vector orthogonal to U1 */
        double u[3] = {U[0], U[3], U[6]}, w[3];
        eq_orthogonal(u, w);
        U[1] = w[0]; U[4] = w[1]; U[7] = w[2];
    }
    if (!(n[2] > EQ_EPS * n[0])) { /* rank <= 2: U3 = U1 x U2 */
        U[2] = U[3] * U[7] - U[6] * U[4];
        U[5] = U[6] * U[1] - U[0] * U[7];
        U[8] = U[0] * U[4] - U[3] * U[1];
    }
    return 0;
}

int eq_sym_eig(int n, const double *S, double *w, double *V)
{
    double a[EQ_MAX_N * EQ_MAX_N];
    int sweep, p, q, r, i, j;
    if (n < 1 || n > EQ_MAX_N)
        return EQ_ERR_ARGUMENT;
    if (!eq_finite(S, (size_t)n * (size_t)n))
        return EQ_ERR_NONFINITE;
    memcpy(a, S, sizeof(double) * (size_t)n * (size_t)n);
    for (i = 0; i < n * n; ++i)
        V[i] = (i % (n + 1) == 0) ? 1.0 : 0.0;
    for (sweep = 0; sweep < EQ_JACOBI_MAX_SWEEPS; ++sweep) {
        int rotated = 0;
        for (p = 0; p < n - 1; ++p) {
            for (q = p + 1; q < n; ++q) {
                double apq = a[n * p + q], c, s;
                if (fabs(apq) <= EQ_EPS * sqrt(fabs(a[n * p + p])) * sqrt(fabs(a[n * q + q])) || apq == 0.0)
                    continue;
                rotated = 1;
                eq_jacobi_rotation(a[n * p + p], a[n * q + q], apq, &c, &s);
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
        w[i] = a[n * i + i];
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

int eq_solve(int n, const double *A, const double *b, double *x)
{
    double m[EQ_MAX_N * (EQ_MAX_N + 1)], big = 0.0;
    int i, j, k, w = n + 1;
    if (n < 1 || n > EQ_MAX_N)
        return EQ_ERR_ARGUMENT;
    if (!eq_finite(A, (size_t)n * (size_t)n) || !eq_finite(b, (size_t)n))
        return EQ_ERR_NONFINITE;
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            m[w * i + j] = A[n * i + j];
            if (fabs(A[n * i + j]) > big)
                big = fabs(A[n * i + j]);
        }
        m[w * i + n] = b[i];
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
    return 0;
}

/* Horner evaluation of p (coefficients c[0..d], c[i] of x^i) and of its derivative. */
static double eq_horner(int d, const double *c, double x, double *dp)
{
    double p = c[d], q = 0.0;
    int i;
    for (i = d - 1; i >= 0; --i) {
        q = q * x + p;
        p = p * x + c[i];
    }
    if (dp)
        *dp = q;
    return p;
}

/* Rounding-error bound of Horner's rule for p at x: 2 d eps sum |c_i| |x|^i. */
static double eq_horner_error(int d, const double *c, double x)
{
    double e = fabs(c[d]), ax = fabs(x);
    int i;
    for (i = d - 1; i >= 0; --i)
        e = e * ax + fabs(c[i]);
    return 2.0 * (double)d * EQ_EPS * e;
}

/* The root of p in [lo, hi] where p changes sign: Newton steps kept inside a shrinking bracket,
 * and a bisection whenever Newton leaves the bracket or failed to halve it (so the bracket
 * shrinks geometrically even from a far start on a badly scaled polynomial). */
static double eq_bracketed_root(int d, const double *c, double lo, double hi)
{
    double flo = eq_horner(d, c, lo, 0), x = 0.5 * (lo + hi);
    int it;
    for (it = 0; it < 600; ++it) {
        const double width = hi - lo;
        double dp, fx = eq_horner(d, c, x, &dp), nx;
        if (fx == 0.0)
            return x;
        if ((fx < 0.0) == (flo < 0.0)) { lo = x; flo = fx; } else { hi = x; }
        nx = dp != 0.0 ? x - fx / dp : 0.5 * (lo + hi);
        if (!(nx > lo && nx < hi) || hi - lo > 0.5 * width)
            nx = 0.5 * (lo + hi);
        if (fabs(nx - x) <= 2.0 * EQ_EPS * fabs(nx) || hi - lo <= 2.0 * EQ_EPS * fabs(nx) || nx == x)
            return nx;
        x = nx;
    }
    return x;
}

/* The real roots of p (degree m) given the sorted real roots crit[0..nc) of p': p is monotone
 * between consecutive critical points, so each such interval (and the two out to the Cauchy
 * bound) holds a root exactly when p changes sign across it; a critical point where p is zero
 * to rounding is a multiple root.  At most m roots, ascending and distinct. */
static int eq_roots_between(int m, const double *c, const double *crit, int nc, double bound, double *out)
{
    double u = -bound, fu = eq_horner(m, c, u, 0);
    int j, n = 0, zu = 0;
    for (j = 0; j <= nc && n < m; ++j) {
        const double v = j < nc ? crit[j] : bound, fv = eq_horner(m, c, v, 0);
        const double err = eq_horner_error(m, c, v);
        const int zv = j < nc && isfinite(err) && fabs(fv) <= err;
        if (!zu && !zv && v > u && (fu < 0.0) != (fv < 0.0))
            out[n++] = eq_bracketed_root(m, c, u, v);
        if (zv && n < m && (n == 0 || v > out[n - 1]))
            out[n++] = v;
        u = v; fu = fv; zu = zv;
    }
    return n;
}

int eq_real_roots(int degree, const double *coef, double *roots)
{
    double der[EQ_MAX_DEGREE][EQ_MAX_DEGREE + 1], crit[EQ_MAX_DEGREE], next[EQ_MAX_DEGREE], bound = 0.0;
    int d = degree, i, k, nc;
    if (degree < 0 || degree > EQ_MAX_DEGREE)
        return EQ_ERR_ARGUMENT;
    if (!eq_finite(coef, (size_t)degree + 1))
        return EQ_ERR_NONFINITE;
    while (d > 0 && coef[d] == 0.0)
        --d;
    if (d == 0)
        return coef[0] == 0.0 ? EQ_ERR_DEGENERATE : 0;
    for (i = 0; i <= d; ++i) /* der[0]: monic p */
        der[0][i] = coef[i] / coef[d];
    for (i = 0; i < d; ++i)
        bound = fmax(bound, fabs(der[0][i]));
    if (!eq_finite(der[0], (size_t)d + 1) || !isfinite(bound + 1.0))
        return EQ_ERR_DEGENERATE; /* too badly scaled to normalise in double precision */
    bound += 1.0; /* Cauchy's bound; by Gauss-Lucas it also bounds the roots of every derivative */
    for (k = 1; k < d; ++k) /* der[k]: the k-th derivative, monic */
        for (i = 0; i <= d - k; ++i)
            der[k][i] = (double)(i + 1) * der[k - 1][i + 1] / (double)(d - k + 1);
    crit[0] = -der[d - 1][0]; /* the root of the linear (d-1)-th derivative */
    nc = 1;
    for (k = d - 2; k >= 0; --k) { /* the roots of der[k] from those of der[k+1] */
        nc = eq_roots_between(d - k, der[k], crit, nc, bound, next);
        for (i = 0; i < nc; ++i)
            crit[i] = next[i];
    }
    for (i = 0; i < nc; ++i)
        roots[i] = crit[i];
    return nc;
}
