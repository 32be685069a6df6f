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

/* p(x) by Horner's rule (coefficients c[0..d], c[i] of x^i), p'(x) and p''(x) in dp[0], dp[1],
 * and in *err Higham's running bound on the rounding error of p(x) (Accuracy and Stability of
 * Numerical Algorithms, Alg. 5.1). */
static double eq_horner(int d, const double *c, double x, double dp[2], double *err)
{
    double p = c[d], q = 0.0, r = 0.0, mu = 0.5 * fabs(p);
    const double ax = fabs(x);
    int i;
    for (i = d - 1; i >= 0; --i) {
        r = r * x + q;
        q = q * x + p;
        p = p * x + c[i];
        mu = mu * ax + fabs(p);
    }
    dp[0] = q;
    dp[1] = 2.0 * r;
    *err = EQ_EPS * (2.0 * mu - fabs(p));
    return p;
}

/* p(x) to twice the working precision: the compensated Horner scheme (Graillat, Langlois,
 * Louvet 2009; TwoProduct by fma, TwoSum by Knuth), and in *err its error bound
 * eps |p| + (2 d eps)^2 sum |c_i x^i|. */
static double eq_horner_compensated(int d, const double *c, double x, double *err)
{
    double p = c[d], e = 0.0, mu = fabs(p);
    const double ax = fabs(x);
    int i;
    for (i = d - 1; i >= 0; --i) {
        const double prod = p * x, perr = fma(p, x, -prod), sum = prod + c[i], z = sum - prod;
        e = e * x + (perr + ((prod - (sum - z)) + (c[i] - z)));
        p = sum;
        mu = mu * ax + fabs(c[i]);
    }
    *err = EQ_EPS * fabs(p + e) + 4.0 * (double)(d * d) * EQ_EPS * EQ_EPS * mu;
    return p + e;
}

/* p(x) with its sign certain whenever possible: the compensated value where the plain one is
 * zero to rounding and precise is allowed; *zero is set when even that is zero to rounding,
 * *d2 is p''(x). */
static double eq_sign_value(int d, const double *c, double x, int precise, int *zero, double *d2)
{
    double dp[2], err, f = eq_horner(d, c, x, dp, &err);
    if (fabs(f) <= err && precise)
        f = eq_horner_compensated(d, c, x, &err);
    *zero = !(fabs(f) > err);
    *d2 = dp[1];
    return f;
}

/* The root of p in [lo, hi] where p changes sign (rising: p(lo) < 0 < p(hi)), from x: Halley
 * steps kept inside the shrinking bracket, a bisection whenever a step would leave it or is not
 * half the one before (rtsafe, Numerical Recipes 9.4).  The bracket moves only on certain signs.
 * Once p(x) is zero to rounding, if precise and the root is not yet known to a few units in the
 * last place, the search goes on with compensated values (and the last plain derivatives). */
static double eq_bracketed_root(int d, const double *c, double lo, double hi, int rising, int precise, double x)
{
    double step = hi - lo, last = step, dp[2], f, err;
    int it, compensated = 0;
    for (it = 0; it < 200; ++it) {
        double nx;
        f = compensated ? eq_horner_compensated(d, c, x, &err) : eq_horner(d, c, x, dp, &err);
        if (fabs(f) <= err) {
            if (compensated || !precise || err <= 4.0 * EQ_EPS * fabs(x * dp[0]))
                break;
            compensated = 1;
            last = step = hi - lo;
            continue;
        }
        if ((f < 0.0) == rising) lo = x; else hi = x;
        if (fabs(f) <= EQ_EPS * fabs(x * dp[0]))
            break; /* the Newton step is below the rounding of x */
        nx = x - 2.0 * f * dp[0] / (2.0 * dp[0] * dp[0] - f * dp[1]); /* Halley */
        if (!(nx > lo && nx < hi) || fabs(nx - x) > 0.5 * last)
            nx = 0.5 * (lo + hi);
        last = step;
        step = fabs(nx - x);
        x = nx;
        if (step <= EQ_EPS * fabs(x))
            break;
    }
    return x;
}

/* The real roots of p (degree m) given the sorted real roots crit[0..nc) of p': p is monotone
 * between consecutive critical points, so each such interval (and the two out to the bound)
 * holds a root exactly when p changes sign across it; a critical point where p is zero to
 * rounding is a multiple root.  At most m roots, ascending and distinct. */
static int eq_roots_between(int m, const double *c, const double *crit, int nc, double bound, int precise,
                            double *out)
{
    int j, n = 0, zu = 0, zv = 0;
    double u = -bound, fu = m % 2 ? -c[m] : c[m], d2u = 0.0, d2v = 0.0; /* beyond the bound: the sign of c_m x^m */
    for (j = 0; j <= nc && n < m; ++j) {
        const double v = j < nc ? crit[j] : bound, fv = j < nc ? eq_sign_value(m, c, v, precise, &zv, &d2v) : c[m];
        if (!zu && !zv && v > u && (fu < 0.0) != (fv < 0.0)) {
            /* start where p's Taylor parabola at the nearer critical end (p' = 0 there) vanishes */
            const int from_u = j > 0 && (j == nc || fabs(fu) < fabs(fv));
            const double q = from_u ? -2.0 * fu / d2u : -2.0 * fv / d2v;
            const double x0 = q > 0.0 ? (from_u ? u + sqrt(q) : v - sqrt(q)) : 0.5 * (u + v);
            out[n++] = eq_bracketed_root(m, c, u, v, fu < 0.0, precise, x0 > u && x0 < v ? x0 : 0.5 * (u + v));
        }
        if (zv && j < nc && n < m && (n == 0 || v > out[n - 1]))
            out[n++] = v;
        u = v; fu = fv; zu = zv; d2u = d2v;
    }
    return n;
}

/* floor(a / b) for b > 0. */
static int eq_floor_div(int a, int b)
{
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

/* Whether 2^e bounds the moduli of the roots of the monic p of degree d (c[0..d)): Cauchy's
 * sum_{i<d} |c_i| 2^(e(i-d)) < 1, with room for the rounding of the sum. */
static int eq_bounds_roots(int d, const double *c, int e)
{
    const double inv = ldexp(1.0, -e);
    double s = 0.0;
    int i;
    for (i = 0; i < d; ++i)
        s = (s + fabs(c[i])) * inv;
    return s * (1.0 + 4.0 * (double)d * EQ_EPS) < 1.0;
}

/* A power of two B beyond every root of the monic p of degree d (c[0..d)), within a factor 2 of
 * the positive root of Cauchy's polynomial: bisection on the exponent, started between
 * max |c_i|^(1/(d-i)) and Fujiwara's bound 2 max |c_i|^(1/(d-i)) from the exponents of c_i. */
static double eq_root_bound(int d, const double *c)
{
    int lo = -1022, hi = -1021, i;
    for (i = 0; i < d; ++i)
        if (c[i] != 0.0) {
            const int e = ilogb(c[i]), l = eq_floor_div(e, d - i) - 1, h = 2 - eq_floor_div(-e - 1, d - i);
            lo = lo > l ? lo : l;
            hi = hi > h ? hi : h;
        }
    while (!eq_bounds_roots(d, c, hi))
        ++hi;
    while (hi - lo > 1) {
        const int mid = lo + (hi - lo) / 2;
        if (eq_bounds_roots(d, c, mid)) hi = mid; else lo = mid;
    }
    return ldexp(1.0, hi);
}

/* The distinct real roots, ascending, of the monic x^2 + c[1] x + c[0] (a derivative of p: a root
 * counts as double when the discriminant is zero to rounding). */
static int eq_quadratic_roots(const double *c, double *out)
{
    const double h = 0.5 * c[1], disc = h * h - c[0], err = 2.0 * EQ_EPS * (h * h + fabs(c[0]));
    double r;
    if (fabs(disc) <= err) {
        out[0] = -h;
        return 1;
    }
    if (disc < 0.0)
        return 0;
    r = -h - (h >= 0.0 ? sqrt(disc) : -sqrt(disc)); /* the root of larger modulus, no cancellation */
    out[0] = fmin(r, c[0] / r);
    out[1] = fmax(r, c[0] / r);
    return 2;
}

int eq_real_roots(int degree, const double *coef, double *roots)
{
    double der[EQ_MAX_DEGREE][EQ_MAX_DEGREE + 1], crit[EQ_MAX_DEGREE], next[EQ_MAX_DEGREE], bound;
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
    if (!eq_finite(der[0], (size_t)d + 1))
        return EQ_ERR_DEGENERATE; /* too badly scaled to normalise in double precision */
    bound = eq_root_bound(d, der[0]); /* by Gauss-Lucas it also bounds the roots of every derivative */
    if (!isfinite(bound))
        return EQ_ERR_DEGENERATE;
    for (k = 1; k < d; ++k) /* der[k]: the k-th derivative, monic */
        for (i = 0; i <= d - k; ++i)
            der[k][i] = (double)(i + 1) * der[k - 1][i + 1] / (double)(d - k + 1);
    if (d > 2) { /* the roots of the quadratic (d-2)-th derivative */
        nc = eq_quadratic_roots(der[d - 2], crit);
        k = d - 3;
    } else { /* the root of the linear (d-1)-th derivative */
        crit[0] = -der[d - 1][0];
        nc = 1;
        k = d - 2;
    }
    for (; k >= 0; --k) { /* the roots of der[k] from those of der[k+1]; p itself unrounded */
        nc = eq_roots_between(d - k, k ? der[k] : coef, crit, nc, bound, k == 0, next);
        for (i = 0; i < nc; ++i)
            crit[i] = next[i];
    }
    for (i = 0; i < nc; ++i)
        roots[i] = crit[i];
    return nc;
}

void eq_real_roots_batch(size_t n, int degree, const double *coef, double *roots, int *status)
{
    size_t i;
    const size_t w = degree > 0 ? (size_t)degree : 1;
    for (i = 0; i < n; ++i)
        status[i] = eq_real_roots(degree, coef + (size_t)(degree + 1) * i, roots + w * i);
}
