"""NumPy solvers generated from the eqaudit derivations: same layout and semantics as the C
library ``eqaudit_solvers.h``.  Each solver takes an array of shape (..., n_in) and returns
``(out, status)``: out of shape (..., n_out) (NaN where no solution), status of shape (...)
holding the number of solutions or a negative error code.  Degenerate instances get a
status, never an exception; malformed arguments raise TypeError / ValueError.
"""
import numpy

ERR_NONFINITE = -1
ERR_DEGENERATE = -2
ERR_NO_SOLUTION = -3
ERR_ARGUMENT = -4
EPS = 2.220446049250313e-16
DEGENERATE_RTOL = EQ_DEGENERATE_RTOL = 1e-12
PIVOT_RTOL = 1e-13
THREE_VIEW_NTOL = 1e-6


def _inputs(x, n_in):
    """``x`` as a float64 array of shape (..., n_in), or a clear error."""
    a = numpy.asarray(x)
    if a.dtype.kind not in "fiu":
        raise TypeError(f"expected a real numeric array, got dtype {a.dtype}")
    if a.ndim < 1 or a.shape[-1] != n_in:
        raise ValueError(f"expected shape (..., {n_in}), got {a.shape}")
    a = a.astype(numpy.float64, copy=False)
    return a, numpy.isfinite(a).all(axis=-1)


def _finish(out, status):
    """NaN in every output row whose status is not a solution count."""
    out[status < 0] = numpy.nan
    return out, status


def _stack(*cols):
    """Columns (arrays or scalars, broadcast together) -> an array with a last axis of outputs."""
    out = numpy.stack(numpy.broadcast_arrays(*cols)).astype(numpy.float64, copy=False)   # outputs first:
    return numpy.moveaxis(out, 0, -1)   # contiguous writes, and a column of the view is contiguous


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
    """a b = p + e exactly (Dekker's TwoProduct with Veltkamp's split: NumPy has no fma)."""
    p = a * b
    ca, cb = 134217729.0 * a, 134217729.0 * b   # 2^27 + 1
    a1, b1 = ca - (ca - a), cb - (cb - b)
    a2, b2 = a - a1, b - b1
    return p, ((a1 * b1 - p) + a1 * b2 + a2 * b1) + a2 * b2


def dot2(x, y, c=0.0):
    """c + sum_k x[..., k] y[..., k] as if computed in twice the precision (Dot2, like eq_dot2)."""
    x, y = numpy.broadcast_arrays(x, y)
    s, e = numpy.broadcast_to(numpy.asarray(c, dtype=numpy.float64), x.shape[:-1]), 0.0
    for k in range(x.shape[-1]):
        p, pe = _two_prod(x[..., k], y[..., k])
        s, t = _two_sum(s, p)
        e = e + (t + pe)
    return s + e


def _range_exponent(x):
    """Vectorised eq_range_exponent over the last axis: the exponent that brings max |x_i| into
    [1/2, 1) when it lies outside [2^-100, 2^100], else 0."""
    big = numpy.abs(x).max(axis=-1)
    return numpy.where((big > 0.0) & ((big < 2.0 ** -100) | (big > 2.0 ** 100)), numpy.frexp(big)[1], 0)


def _scale2(x, e):
    """Vectorised eq_scale2: x 2^e in two exact steps (e, an integer array, broadcast against x)."""
    h = numpy.fix(e / 2.0).astype(int)
    return x * numpy.ldexp(1.0, h) * numpy.ldexp(1.0, e - h)


@numpy.errstate(all="ignore")   # the rows found singular are flagged, not warned about
def solve(A, b):
    """x with A x = b over a batch by eq_solve's algorithm, operation for operation: A and b scaled
    by powers of two into range, elimination with partial pivoting, a pivot <= PIVOT_RTOL max |A|
    found singular; ok[i] False there, for a non-finite input, and where x leaves the double range."""
    A, b = numpy.asarray(A, dtype=numpy.float64), numpy.asarray(b, dtype=numpy.float64)
    shape, n = A.shape[:-2], A.shape[-1]
    A, b = A.reshape(-1, n, n), b.reshape(-1, n)
    ok = numpy.isfinite(A).all(axis=(1, 2)) & numpy.isfinite(b).all(axis=1)
    ea, eb = _range_exponent(A.reshape(len(A), -1)), _range_exponent(b)
    m = numpy.empty((len(A), n, n + 1))
    m[:, :, :n] = numpy.where(ok[:, None, None], _scale2(A, -ea[:, None, None]), numpy.eye(n))
    m[:, :, n] = numpy.where(ok[:, None], _scale2(b, -eb[:, None]), 0.0)
    big = numpy.abs(m[:, :, :n]).max(axis=(1, 2))
    rows = numpy.arange(len(A))
    for k in range(n):
        piv = k + numpy.argmax(numpy.abs(m[:, k:, k]), axis=1)   # the first largest, as eq_solve
        ok &= numpy.abs(m[rows, piv, k]) > PIVOT_RTOL * big
        mk = m[rows, k].copy()
        m[rows, k] = m[rows, piv]
        m[rows, piv] = mk
        f = m[:, k + 1:, k] / m[:, k, k, None]
        m[:, k + 1:, k + 1:] -= f[:, :, None] * m[:, k, None, k + 1:]
    x = numpy.empty((len(A), n))
    for i in range(n - 1, -1, -1):
        s = m[:, i, n].copy()
        for j in range(i + 1, n):
            s -= m[:, i, j] * x[:, j]
        x[:, i] = s / m[:, i, i]
    x = numpy.where((ea != eb)[:, None], _scale2(x, (eb - ea)[:, None]), x)
    ok &= numpy.isfinite(x).all(axis=1)
    return x.reshape(shape + (n,)), ok.reshape(shape)


def real_roots(coef):
    """Real roots (ascending, NaN-padded) of the polynomials coef[..., i] x^i, and their number.

    Eigenvalues of the companion matrix (batched), kept when their imaginary part is
    within a tolerance, then polished by two Newton steps on the polynomial.
    """
    coef = numpy.asarray(coef, dtype=numpy.float64)
    shape, d = coef.shape[:-1], coef.shape[-1] - 1
    coef = coef.reshape(-1, d + 1)
    lead = coef[..., -1]
    ok = (lead != 0.0) & numpy.isfinite(coef).all(axis=-1)
    with numpy.errstate(over="ignore"):
        monic = coef[..., :-1] / numpy.where(ok, lead, 1.0)[..., None]
    ok &= numpy.isfinite(monic).all(axis=-1)  # else too badly scaled to normalise, like eq_real_roots
    comp = numpy.zeros(coef.shape[:-1] + (d, d))
    comp[..., 1:, :-1] = numpy.eye(d - 1)
    comp[..., :, -1] = -numpy.where(ok[..., None], monic, 0.0)
    z = numpy.linalg.eigvals(comp)
    scale = 1.0 + numpy.abs(z)
    real = (numpy.abs(z.imag) <= 1e-7 * scale) & (z.imag >= 0.0) & ok[..., None]  # one of a conjugate pair
    x = numpy.where(real, z.real, numpy.nan)
    for _ in range(2):
        p = numpy.zeros_like(x)
        dp = numpy.zeros_like(x)
        for k in range(d, -1, -1):
            dp = dp * x + p
            p = p * x + coef[..., k, None]
        step = numpy.where(dp != 0.0, p / numpy.where(dp != 0.0, dp, 1.0), 0.0)
        x = x - step
    x = numpy.sort(x, axis=-1)
    count = numpy.where(ok, numpy.isfinite(x).sum(axis=-1), ERR_DEGENERATE)
    lower = (lead == 0.0) & numpy.isfinite(coef).all(axis=-1) & (coef != 0.0).any(axis=-1)
    for i in numpy.flatnonzero(lower):   # rare: the degree drops; recurse on the trimmed polynomial
        c = coef[i]
        k = int(numpy.flatnonzero(c)[-1])
        r, n = real_roots(c[:k + 1]) if k > 0 else (numpy.empty(0), 0)
        x[i] = numpy.nan
        x[i, :int(n)] = r[:int(n)]
        count[i] = n
    return x.reshape(shape + (d,)), count.reshape(shape)
