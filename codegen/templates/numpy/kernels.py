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
    return numpy.stack(numpy.broadcast_arrays(*cols), axis=-1).astype(numpy.float64, copy=False)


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


def solve(A, b):
    """x with A x = b over a batch; ok[i] False where the pivoted elimination finds A singular."""
    A = numpy.asarray(A, dtype=numpy.float64)
    n = A.shape[-1]
    cond_ok = numpy.isfinite(A).all(axis=(-1, -2)) & numpy.isfinite(b).all(axis=-1)
    safe = numpy.where(cond_ok[..., None, None], A, numpy.eye(n))
    sv = numpy.linalg.svd(safe, compute_uv=False)
    ok = cond_ok & (sv[..., -1] > PIVOT_RTOL * sv[..., 0])
    safe = numpy.where(ok[..., None, None], safe, numpy.eye(n))
    x = numpy.linalg.solve(safe, numpy.where(ok[..., None], b, 0.0)[..., None])[..., 0]
    return x, ok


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
