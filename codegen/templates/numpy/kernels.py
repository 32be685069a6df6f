"""NumPy solvers generated from the eqaudit derivations: same layout and semantics as the C
library ``eqaudit_solvers.h``.  Each solver takes an array of shape (..., n_in) and returns
``(out, status)``: out of shape (..., n_out) (NaN where no solution), status of shape (...)
holding the number of solutions or a negative error code.  Degenerate instances get a
status, never an exception; malformed arguments raise TypeError / ValueError.
"""
import math

import numpy

ERR_NONFINITE = -1
ERR_DEGENERATE = -2
ERR_NO_SOLUTION = -3
ERR_ARGUMENT = -4
EPS = 2.220446049250313e-16
DEGENERATE_RTOL = EQ_DEGENERATE_RTOL = 1e-12
PIVOT_RTOL = 1e-13
THREE_VIEW_NTOL = 1e-6
MAX_DEGREE = 8          # EQ_MAX_DEGREE
ROOT_MAX_STEPS = 400    # EQ_ROOT_MAX_STEPS


def _inputs(x, n_in):
    """``x`` as a float64 array of shape (..., n_in), or a clear error; and where a row is finite."""
    a = _input_array(x, n_in)
    return a, numpy.isfinite(a).all(axis=-1)


def _input_array(x, n_in):
    """``x`` as a float64 array of shape (..., n_in), or a clear error."""
    a = numpy.asarray(x)
    if a.dtype.kind not in "fiu":
        raise TypeError(f"expected a real numeric array, got dtype {a.dtype}")
    if a.ndim < 1 or a.shape[-1] != n_in:
        raise ValueError(f"expected shape (..., {n_in}), got {a.shape}")
    return a.astype(numpy.float64, copy=False)


def _finish(out, status):
    """NaN in every output row whose status is not a solution count."""
    out[status < 0] = numpy.nan
    return out, status


def _stack(*cols):
    """Columns (arrays or scalars, broadcast together) -> an array with a last axis of outputs."""
    out = numpy.stack(numpy.broadcast_arrays(*cols)).astype(numpy.float64, copy=False)   # outputs first:
    return numpy.moveaxis(out, 0, -1)   # contiguous writes, and a column of the view is contiguous


def _empty(shape):
    """numpy.empty(shape) (float64) starting on a 64-byte boundary, a cache line: NumPy aligns to 16
    bytes, and an operation on operands that straddle cache lines takes up to twice as long (AVX-512
    loads and stores); the rows of an (..., N) array are aligned where N is a multiple of 8."""
    size = math.prod(shape)
    buf = numpy.empty(size + 7)
    skip = -buf.ctypes.data % 64 // 8
    return buf[skip:skip + size].reshape(shape)


def svd3(A):
    """A = U diag(s) V^T over a (..., 3, 3) batch, s descending (LAPACK via numpy.linalg.svd)."""
    U, s, Vt = numpy.linalg.svd(A)
    return U, s, numpy.swapaxes(Vt, -1, -2)


def _two_sum(a, b):
    """a + b = s + e exactly (Knuth's TwoSum)."""
    s = a + b
    z = s - a
    return s, (a - (s - z)) + (b - z)


def _two_prod(a, b):
    """a b = p + e exactly (Dekker's TwoProduct with Veltkamp's split: NumPy has no fma), the
    split's halves and e = ((a1 b1 - p) + a1 b2 + a2 b1) + a2 b2 updated in place."""
    p = a * b
    a1, b1 = 134217729.0 * a, 134217729.0 * b   # 2^27 + 1: c a - (c a - a), the high half
    a1 -= a1 - a
    b1 -= b1 - b
    a2, b2 = a - a1, b - b1
    e = a1 * b1
    e -= p
    e += a1 * b2
    e += a2 * b1
    e += a2 * b2
    return p, e


def dot2(x, y, c=0.0):
    """c + the sum of x[k] y[k] over k, in that order, element-wise (arrays broadcast together) as
    if computed in twice the precision (Dot2, like eq_dot2); every product and its error in one
    pass over the stacked terms, then the sums."""
    p, pe = _two_prod(x, y)
    s, e = c, 0.0
    for pk, pek in zip(p, pe):
        s, t = _two_sum(s, pk)
        e = e + (t + pek)
    return s + e


def _max_exponent(big):
    """Vectorised eq_range_exponent from big = max |x_i|: the exponent that brings it into [1/2, 1)
    (big's binary exponent) where big lies outside [2^-100, 2^100] (and is not 0 or NaN), else 0."""
    e = numpy.zeros(big.shape, dtype=numpy.intc)
    far = (big > 0.0) & ((big < 2.0 ** -100) | (big > 2.0 ** 100))
    e[far] = numpy.frexp(big[far])[1]
    return e


def _scale2(x, e):
    """Vectorised eq_scale2: x 2^e in two exact steps (e, an integer array, broadcast against x)."""
    h = numpy.fix(e / 2.0).astype(int)
    return x * numpy.ldexp(1.0, h) * numpy.ldexp(1.0, e - h)


def solve(A, b):
    """x with A x = b over a batch by eq_solve's algorithm, operation for operation: A and b scaled
    by powers of two into range, elimination with partial pivoting, a pivot <= PIVOT_RTOL max |A|
    found singular; ok[i] False there, for a non-finite input, and where x leaves the double range."""
    A, b = numpy.asarray(A, dtype=numpy.float64), numpy.asarray(b, dtype=numpy.float64)
    shape, n = A.shape[:-2], A.shape[-1]
    x, ok = _solve_columns(A.reshape(-1, n, n).transpose(1, 2, 0), b.reshape(-1, n).T)
    return numpy.ascontiguousarray(x.T).reshape(shape + (n,)), ok.reshape(shape)


@numpy.errstate(all="ignore")   # the systems found singular are flagged, not warned about
def _solve_columns(A, b):
    """solve on systems stored by entry: A[i, j] ((n, n, K)) and b[i] ((n, K)) hold entry (i, j)
    of the K matrices and i of the right-hand sides; (x (n, K), ok (K,)), the same bits as solve."""
    n, count = b.shape
    big, bmax = numpy.abs(A).max(axis=(0, 1)), numpy.abs(b).max(axis=0)   # NaN where an entry is NaN
    ok = numpy.isfinite(big) & numpy.isfinite(bmax)
    ea, eb = _max_exponent(big), _max_exponent(bmax)
    m = numpy.empty((n, n + 1, count))                       # m[i, j]: entry (i, j) of every [A | b]
    m[:, :n], m[:, n] = A, b
    r = numpy.flatnonzero(ea)   # the systems out of range (rare), scaled by 2^-e
    if r.size:
        m[:, :n, r] = _scale2(m[:, :n, r], -ea[r])
    r = numpy.flatnonzero(eb)
    if r.size:
        m[:, n, r] = _scale2(m[:, n, r], -eb[r])
    r = numpy.flatnonzero(~ok)
    if r.size:
        m[:, :n, r], m[:, n, r] = numpy.eye(n)[:, :, None], 0.0
    r = numpy.flatnonzero((ea != 0) | ~ok)   # big: max |A_ij| of the systems solved, where changed
    if r.size:
        big[r] = numpy.abs(m[:, :n, r]).max(axis=(0, 1))
    flat, at = m.reshape(-1), numpy.arange((n + 1) * count).reshape(n + 1, count)   # at: row 0's flat indices
    for k in range(n):
        col = numpy.abs(m[k:, k])    # the first largest, as eq_solve: a row replaces it only if larger
        piv, best = numpy.full(count, k), col[0]
        for i in range(1, n - k):
            numpy.putmask(piv, col[i] > best, k + i)
            numpy.maximum(best, col[i], out=best)   # no NaN before a pivot fails (ok is then False)
        rows = at[k:] + piv * ((n + 1) * count)      # columns k..n of row piv (the others are not used again)
        row = flat[rows]
        ok &= numpy.abs(row[0]) > PIVOT_RTOL * big
        flat[rows] = m[k, k:]
        m[k, k:] = row
        f = m[k + 1:, k] / m[k, k]
        m[k + 1:, k + 1:] -= f[:, None] * m[k, None, k + 1:]
    x = numpy.empty((n, count))
    for i in range(n - 1, -1, -1):
        s = m[i, n].copy()
        for j in range(i + 1, n):
            s -= m[i, j] * x[j]
        x[i] = s / m[i, i]
    r = numpy.flatnonzero(ea != eb)
    if r.size:
        x[:, r] = _scale2(x[:, r], (eb - ea)[r])
    ok &= numpy.isfinite(x).all(axis=0)
    return x, ok


def _exponent(x):
    """C's ilogb for finite x != 0 (subnormals included): the binary exponent e with 2^e <= |x| < 2^(e+1)."""
    return numpy.frexp(x)[1] - 1


def _midpoint(lo, hi):
    """eq_midpoint over a batch: 0 when (lo, hi) straddles 0, the power of two halfway between the
    ends' exponents when they are more than a factor 4 apart, else the midpoint."""
    a, b = numpy.minimum(numpy.abs(lo), numpy.abs(hi)), numpy.maximum(numpy.abs(lo), numpy.abs(hi))
    ea, eb = numpy.where(a > 0.0, _exponent(a), -1074), _exponent(b)
    m = numpy.ldexp(1.0, numpy.fix((ea + eb) / 2.0).astype(numpy.intc))   # C's integer division
    out = numpy.where((b > 4.0 * a) & (eb - ea >= 2), numpy.where(hi > 0.0, m, -m), 0.5 * lo + 0.5 * hi)
    return numpy.where((lo < 0.0) & (hi > 0.0), 0.0, out)


def _scaled(c, x):
    """eq_horner's rescaling of p (c: (d + 1) x n, c[i] of x^i) at x: k = ilogb(x) (0 at x = 0),
    m the binary order of the largest term c_i x^i, and cs = c_i 2^(k i - m), xs = x 2^-k."""
    i = numpy.arange(len(c), dtype=numpy.intc)[:, None]
    k = numpy.where(x != 0.0, _exponent(x), 0)
    m = numpy.where(c != 0.0, _exponent(c) + k * i, -(1 << 20)).max(axis=0)
    return numpy.ldexp(c, k * i - m), numpy.ldexp(x, -k), k, m


def _horner_pass(c, x):
    """eq_horner_pass over a batch: p, p', p'' by Horner's rule on c ((d + 1) x n) at x, with
    Higham's running error bound on p (Accuracy and Stability, Alg. 5.1); (f, d1, d2, err, mu)."""
    d, ax = len(c) - 1, numpy.abs(x)
    p, q, r = numpy.array(c[d]), numpy.zeros_like(x), numpy.zeros_like(x)
    mu = 0.5 * numpy.abs(p)
    for i in range(d - 1, -1, -1):   # in place: the same operations, fewer temporaries
        r *= x
        r += q
        q *= x
        q += p
        p *= x
        p += c[i]
        mu *= ax
        mu += numpy.abs(p)
    return p, q, 2.0 * r, EPS * (2.0 * mu - numpy.abs(p)), mu


def _horner(c, x):
    """eq_horner over a batch: (f, err, d1, d2, xs, k, m), p and its derivatives in eq_horner's
    scaled form (k = m = 0 unless the plain evaluation leaves the range of its bound)."""
    d = len(c) - 1
    f, d1, d2, err, mu = _horner_pass(c, x)
    err[x == 0.0] = 0.0   # p(0) = c_0 exactly
    xs, k, m = x, numpy.zeros(len(x), dtype=numpy.intc), numpy.zeros(len(x), dtype=numpy.intc)
    far = numpy.flatnonzero((x != 0.0) & ~((mu < 2.0 ** 1000) & (mu > 2.0 ** -900)))
    if far.size:
        cs, xs_f, k_f, m_f = _scaled(c[:, far], x[far])
        f_f, d1_f, d2_f, err_f, _ = _horner_pass(cs, xs_f)
        f, d1, d2, err, xs, k, m = (numpy.array(a) for a in (f, d1, d2, err, xs, k, m))
        f[far], d1[far], d2[far], xs[far], k[far], m[far] = f_f, d1_f, d2_f, xs_f, k_f, m_f
        err[far] = err_f + (d + 1) * numpy.ldexp(1.0, d - 1074)
    return f, err, d1, d2, xs, k, m


def _horner_compensated(c, x, k, m):
    """eq_horner_compensated over a batch: (f, err) to twice the working precision in the scale of
    eq_horner's (k, m) (Graillat, Langlois, Louvet 2009), with Dekker's TwoProduct for the fma.
    Always run on the scaled form (powers of two scale every step exactly), where the split
    cannot overflow; where eq_horner did not scale, f and err are scaled back by 2^m."""
    d = len(c) - 1
    cs, xs, _, ms = _scaled(c, x)
    ax = numpy.abs(xs)
    p, e, mu = cs[d], 0.0, numpy.abs(cs[d])
    for i in range(d - 1, -1, -1):
        prod, perr = _two_prod(p, xs)
        p, serr = _two_sum(prod, cs[i])
        e = e * xs + (perr + serr)
        mu = mu * ax + numpy.abs(cs[i])
    f = p + e
    err = EPS * numpy.abs(f) + 4.0 * d * d * EPS * EPS * mu
    scaled = (k != 0) | (m != 0)
    return (numpy.where(scaled, f, numpy.ldexp(f, ms)),
            numpy.where(scaled, err + (d + 1) * numpy.ldexp(1.0, d - 1074), numpy.ldexp(err, ms)))


def _sign_values(c, x, precise):
    """eq_sign_value over a batch: eq_horner's (f, err, d1, d2, xs, k, m) with f recomputed by the
    compensated scheme where it is zero to rounding and precise, and whether it is zero even then."""
    f, err, d1, d2, xs, k, m = _horner(c, x)
    if precise:
        z = numpy.flatnonzero(numpy.abs(f) <= err)
        f, err = numpy.array(f), numpy.array(err)
        f[z], err[z] = _horner_compensated(c[:, z], x[z], k[z], m[z])
    return (f, err, d1, d2, xs, k, m), ~(numpy.abs(f) > err)


def _bracketed_roots(c, lo, hi, rising, precise, x):
    """eq_bracketed_root over a batch of brackets (lo, hi) of the polynomials c ((d + 1) x n), each
    from its own x: safeguarded Halley steps with eq_midpoint bisections, step for step as C (the
    steps run in lock-step; a bracket whose search stops is frozen, and the batch is compacted when
    a quarter of it is frozen).  (roots, ok)."""
    n = len(x)
    root, ok = numpy.array(x), numpy.zeros(n, dtype=bool)
    at, run = numpy.arange(n), numpy.ones(n, dtype=bool)   # the brackets in the batch, and those searched
    step = hi - lo
    last, split, comp = step, _midpoint(lo, hi), numpy.zeros(n, dtype=bool)
    for it in range(ROOT_MAX_STEPS):
        if not at.size:
            break
        f, err, d1, d2, xs, k, m = _horner(c, x)
        if comp.any():
            w = numpy.flatnonzero(comp)
            f[w], err[w] = _horner_compensated(c[:, w], x[w], k[w], m[w])
        slope = EPS * numpy.abs(xs * d1)
        zero = numpy.abs(f) <= err
        stop = run & zero & (comp | (not precise) | (err <= 4.0 * slope))
        switch = run & zero & ~stop                                       # go on with compensated values
        go = run & ~zero
        below = go & ((f < 0.0) == rising)
        lo, hi = numpy.where(below, x, lo), numpy.where(go & ~below, x, hi)
        stop |= go & (numpy.abs(f) <= slope)                             # the Newton step is below the rounding of x
        move = go & ~stop
        nx = x - numpy.ldexp(2.0 * f * d1 / (2.0 * d1 * d1 - f * d2), k)  # Halley
        bisect = ~((nx > lo) & (nx < hi)) | (numpy.abs(nx - x) > 0.5 * last)
        if it % 3 == 2:   # the bracket must lie in one half of the one three steps ago
            mid = _midpoint(lo, hi)
            nx = numpy.where(bisect | ((lo < split) & (hi > split)), mid, nx)
            split = numpy.where(move, mid, split)
        else:
            b = numpy.flatnonzero(bisect)
            nx[b] = _midpoint(lo[b], hi[b])
        nstep = numpy.abs(nx - x)
        last, step, x = numpy.where(move, step, last), numpy.where(move, nstep, step), numpy.where(move, nx, x)
        sw = numpy.flatnonzero(switch)
        last[sw] = step[sw] = hi[sw] - lo[sw]
        comp[sw] = True
        stop |= move & (nstep <= EPS * numpy.abs(nx))
        done = numpy.flatnonzero(stop)
        root[at[done]], ok[at[done]] = x[done], numpy.isfinite(x[done])
        run &= ~stop
        if 4 * (run.size - numpy.count_nonzero(run)) >= run.size:
            keep = numpy.flatnonzero(run)   # take() by index: much faster than a boolean mask
            c = c.take(keep, axis=1)
            at, x, lo, hi, rising, step, last, split, comp = (
                a.take(keep) for a in (at, x, lo, hi, rising, step, last, split, comp))
            run = numpy.ones(keep.size, dtype=bool)
    root[at[run]] = x[run]
    return root, ok


def _roots_between(c, crit, nc, bound, precise, live):
    """eq_roots_between over a batch: the real roots of the polynomials c ((m + 1) x n) given the
    sorted real roots crit[i, :nc[i]] of their derivatives, for the i in live.  Every sign-changing
    interval of every row is searched in one batch; the roots are then taken interval by interval as
    C takes them (at most m; a critical point where p is zero to rounding kept as a multiple root).
    (roots n x m, count or ERR_DEGENERATE)."""
    m, n = c.shape[0] - 1, c.shape[1]
    w = crit.shape[1]
    j = numpy.arange(w + 1)
    f, d2, z = numpy.zeros((n, w)), numpy.zeros((n, w)), numpy.zeros((n, w), dtype=bool)
    k, ms = numpy.zeros((n, w), dtype=numpy.intc), numpy.zeros((n, w), dtype=numpy.intc)
    ri, ji = numpy.nonzero(live[:, None] & (j[None, :w] < nc[:, None]))
    if ri.size:   # p at the critical points, in eq_horner's scaled form
        (f[ri, ji], _, _, d2[ri, ji], _, k[ri, ji], ms[ri, ji]), z[ri, ji] = _sign_values(
            c[:, ri], crit[ri, ji], precise)
    lead = c[m][:, None]
    first, end = j[None, :] == 0, j[None, :] == nc[:, None]
    pad, pad_int, pad_bool = numpy.zeros((n, 1)), numpy.zeros((n, 1), dtype=numpy.intc), numpy.zeros((n, 1), dtype=bool)
    # interval j runs from u (critical point j - 1, or -bound) to v (critical point j, or bound)
    ux = numpy.where(first, -bound[:, None], numpy.c_[pad, crit])
    uf = numpy.where(first, -lead if m % 2 else lead, numpy.c_[pad, f])
    ud2 = numpy.where(first, 0.0, numpy.c_[pad, d2])
    um, uk = (numpy.where(first, 0, numpy.c_[pad_int, a]) for a in (ms, k))
    uz = ~first & numpy.c_[pad_bool, z]
    vx = numpy.where(end, bound[:, None], numpy.c_[crit, pad])
    vf = numpy.where(end, lead, numpy.c_[f, pad])
    vd2 = numpy.where(end, 0.0, numpy.c_[d2, pad])
    vm, vk = (numpy.where(end, 0, numpy.c_[a, pad_int]) for a in (ms, k))
    vz = ~end & numpy.c_[z, pad_bool]
    cand = (live[:, None] & (j[None, :] <= nc[:, None]) & ~uz & ~vz & (vx > ux) & ((uf < 0.0) != (vf < 0.0)))
    ri, ji = numpy.nonzero(cand)
    root, ok = numpy.zeros((n, w + 1)), numpy.zeros((n, w + 1), dtype=bool)
    if ri.size:
        u, v, fu, fv = ux[ri, ji], vx[ri, ji], uf[ri, ji], vf[ri, ji]
        # start where p's Taylor parabola at the nearer critical end (p' = 0 there) vanishes
        from_u = (ji > 0) & ((ji == nc[ri]) | (_exponent(fu) + um[ri, ji] < _exponent(fv) + vm[ri, ji]))
        q = -2.0 * numpy.where(from_u, fu, fv) / numpy.where(from_u, ud2[ri, ji], vd2[ri, ji])
        r = numpy.where(q > 0.0, numpy.ldexp(numpy.sqrt(q), numpy.where(from_u, uk[ri, ji], vk[ri, ji])), 0.0)
        mid = _midpoint(u, v)
        x0 = numpy.where(q > 0.0, numpy.where(from_u, u + r, v - r), mid)
        x0 = numpy.where((x0 > u) & (x0 < v), x0, mid)
        root[ri, ji], ok[ri, ji] = _bracketed_roots(c[:, ri], u, v, fu < 0.0, precise, x0)
    rows = numpy.arange(n)
    out, cnt, fail = numpy.full((n, m), numpy.nan), numpy.zeros(n, dtype=int), numpy.zeros(n, dtype=bool)
    for jj in range(w + 1):
        alive = live & (jj <= nc) & (cnt < m)
        b = alive & cand[:, jj]
        fail |= b & ~ok[:, jj]
        out[rows[b], cnt[b]] = root[b, jj]
        cnt += b
        if jj < w:
            prev = out[rows, numpy.maximum(cnt - 1, 0)]
            mult = alive & (jj < nc) & z[:, jj] & (cnt < m) & ((cnt == 0) | (crit[:, jj] > prev))
            out[rows[mult], cnt[mult]] = crit[mult, jj]
            cnt += mult
    return out, numpy.where(fail, ERR_DEGENERATE, cnt)


def _bounds_roots(r, x, e):
    """eq_bounds_roots over a batch: whether 2^e bounds the moduli of the roots (Cauchy's
    sum_{i<d} |c_i / c_d| 2^(e (i - d)) < 1, with r[i] = |mantissa(c_i) / mantissa(c_d)| and
    x[i] the difference of their exponents, as eq_root_bound forms them once)."""
    d = len(r)
    s = 0.0
    for i in range(d):
        s = s + numpy.ldexp(r[i], x[i] + e * (i - d))
    return s * (1.0 + 4.0 * d * EPS) < 1.0


def _root_bound(c):
    """eq_root_bound over a batch: the exponent of a power of two beyond every root, within a
    factor 2 of Cauchy's radius (bisection on the exponent between Fujiwara-type bounds)."""
    d = len(c) - 1
    md, xd = numpy.frexp(c[d])
    mant, expo = numpy.frexp(c[:d])
    r, x = numpy.abs(mant) / numpy.abs(md), expo - xd
    lo, hi = numpy.full(c.shape[1], -1076, dtype=numpy.intc), numpy.full(c.shape[1], -1075, dtype=numpy.intc)
    for i in range(d):
        nz = c[i] != 0.0
        e = numpy.where(nz, _exponent(c[i]), 0) - _exponent(c[d])
        lo = numpy.where(nz, numpy.maximum(lo, e // (d - i) - 2), lo)
        hi = numpy.where(nz, numpy.maximum(hi, 3 - (-e - 1) // (d - i)), hi)
    while True:
        short = ~_bounds_roots(r, x, hi)
        if not short.any():
            break
        hi = hi + short
    while (hi - lo > 1).any():
        mid = lo + (hi - lo) // 2
        wide, b = hi - lo > 1, _bounds_roots(r, x, mid)
        hi, lo = numpy.where(wide & b, mid, hi), numpy.where(wide & ~b, mid, lo)
    return hi


def _quadratic_roots(c0, c1):
    """eq_quadratic_roots over a batch: the distinct real roots, ascending, of x^2 + c1 x + c0 (one
    double root when the discriminant is zero to rounding); (roots n x 2, count)."""
    h = 0.5 * c1
    disc = h * h - c0
    double = numpy.abs(disc) <= 2.0 * EPS * (h * h + numpy.abs(c0))
    r = -h - numpy.where(h >= 0.0, numpy.sqrt(numpy.abs(disc)), -numpy.sqrt(numpy.abs(disc)))
    other = c0 / r   # Vieta
    out = numpy.stack([numpy.where(double, -h, numpy.where(h >= 0.0, r, other)), numpy.where(h >= 0.0, other, r)], 1)
    return out, numpy.where(double, 1, numpy.where(disc < 0.0, 0, 2))


def _normal_or_zero(x):
    """eq_normal_or_zero over a batch: x is 0 or a normal double (finite, not subnormal)."""
    return (x == 0.0) | (numpy.isfinite(x) & (numpy.abs(x) >= 2.2250738585072014e-308))


def _real_roots_of_degree(c):
    """eq_real_roots after the degree is known (c: n x (d + 1), finite, c_d != 0, d >= 1): the
    derivative cascade level by level, each level batched over the rows; (roots n x d, status)."""
    n, d = c.shape[0], c.shape[1] - 1
    c = numpy.ascontiguousarray(c.T)   # c[i]: the coefficients of x^i, contiguous
    e = _root_bound(c)   # by Gauss-Lucas it also bounds the roots of every derivative
    live = e <= 1023     # else the roots may lie beyond the double range
    bound = numpy.ldexp(1.0, numpy.minimum(e, 1023))
    der = [c]
    for k in range(1, d):   # the k-th derivative over d (d - 1) ... (d - k + 1): no overflow
        der.append(numpy.stack([(i + 1) / (d - k + 1) * der[k - 1][i + 1] for i in range(d - k + 1)]))
    crit, nc = numpy.full((n, d), numpy.nan), numpy.ones(n, dtype=int)
    lin = -der[d - 1][0] / der[d - 1][1]   # the root of the linear (d-1)-th derivative
    crit[:, 0] = numpy.where(lin < -bound, -bound, numpy.where(lin > bound, bound, lin))
    start = numpy.full(n, d - 2)
    if d > 2:   # the roots of the quadratic (d-2)-th derivative, made monic, where it is normal
        q = der[d - 2]
        mc0, mc1 = q[0] / q[2], q[1] / q[2]
        quad = _normal_or_zero(mc0) & _normal_or_zero(mc1)
        qr, qn = _quadratic_roots(mc0, mc1)
        crit[quad, :2], nc[quad], start[quad] = qr[quad], qn[quad], d - 3
    status = numpy.where(live, 0, ERR_DEGENERATE)
    for k in range(d - 2, -1, -1):   # the roots of der[k] from those of der[k + 1]; p itself unrounded
        act = live & (start >= k)
        out, cnt = _roots_between(der[k], crit[:, :d - k - 1], nc, bound, k == 0, act)
        bad = act & (cnt < 0)
        status[bad], live[bad] = ERR_DEGENERATE, False
        act &= ~bad
        crit[act, :d - k], nc[act] = out[act], cnt[act]
    status = numpy.where(status < 0, status, nc)
    crit[numpy.arange(d)[None, :] >= status[:, None]] = numpy.nan
    return crit, status


@numpy.errstate(all="ignore")   # over- and underflows are part of the algorithm, as in C
def real_roots(coef):
    """The distinct real roots (ascending, NaN-padded) of the polynomials coef[..., i] x^i and their
    number, by eq_real_roots's algorithm over the batch (derivative cascade, safeguarded Halley
    steps, signs by Horner's rule with a running error bound and compensated Horner where that is
    inconclusive, all in eq_horner's scaled form): the same contract at every magnitude, the same
    status codes (ERR_ARGUMENT for degree > MAX_DEGREE, ERR_NONFINITE, ERR_DEGENERATE for p = 0, a
    root bound above 2^1023 or no convergence) and the same counts; roots agree with C's to a few
    ulps (TwoProduct here is Dekker's, not fma)."""
    coef = numpy.asarray(coef)
    if coef.ndim < 1 or coef.dtype.kind not in "fiu":
        raise ValueError(f"expected real coefficients of shape (..., degree + 1), got {coef.dtype} {coef.shape}")
    shape, d = coef.shape[:-1], coef.shape[-1] - 1
    coef = coef.astype(numpy.float64, copy=False).reshape(int(numpy.prod(shape)), d + 1)
    roots = numpy.full((len(coef), max(d, 0)), numpy.nan)
    if not 0 <= d <= MAX_DEGREE:
        return roots.reshape(shape + roots.shape[-1:]), numpy.full(shape, ERR_ARGUMENT)
    finite = numpy.isfinite(coef).all(axis=1)
    nonzero = coef != 0.0
    deg = numpy.where(nonzero.any(axis=1), d - numpy.argmax(nonzero[:, ::-1], axis=1), -1)   # -1: p = 0
    status = numpy.where(finite, numpy.where(deg < 0, ERR_DEGENERATE, 0), ERR_NONFINITE)
    for k in range(1, d + 1):   # the degree drops where the leading coefficients are 0
        rows = numpy.flatnonzero(finite & (deg == k))
        if rows.size:
            roots[rows, :k], status[rows] = _real_roots_of_degree(coef[rows, :k + 1])
    return roots.reshape(shape + roots.shape[-1:]), status.reshape(shape)
