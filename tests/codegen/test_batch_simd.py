"""The vector batch path (codegen/simd.py, templates/c/batch_simd*.c): every variant that runs
here returns the same bits, the lanes it serves agree with the single call within the error
bounds, the lanes it flags are the single call's bit for bit, and eq_svd3_batch keeps
eq_svd3's guarantees (header: |A - U S V^T|, |U^T U - I|, |V^T V - I| <= EQ_SVD_RTOL)."""
from __future__ import annotations

import ctypes
import itertools
import re
import sys
from pathlib import Path

import numpy as np
import pytest

from eqaudit.codegen import simd
from eqaudit.codegen.bindings import library, numpy_solvers
from eqaudit.codegen.generate import GENERATED

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
from instances import motions  # noqa: E402

NONE = -1
EQ_SVD_RTOL = 1e-14
SIMD_W = int(re.search(r"#define EQ_SIMD_W (\d+)", (GENERATED / "eqaudit_solvers.h").read_text()).group(1))


@pytest.fixture(scope="module")
def lib():
    return library()


@pytest.fixture(scope="module")
def cases():
    """Random valid motions (bench/instances.py), with lanes the blocks must flag mixed in:
    a NaN, an infinity, rank 1, a repeated singular value (Theorem I), a pure rotation
    (Theorem III), entries beyond 2^100, a tolerance outside [0, 1)."""
    m = motions(2003, seed=15)  # not a multiple of EQ_SIMD_W: the last lanes take the scalar batch
    X = np.c_[m.A.reshape(-1, 9), np.full(len(m.A), 1e-12)]
    R = m.R[0]
    special = [np.r_[np.nan, X[0, 1:]], np.r_[np.inf, X[0, 1:]],
               np.r_[np.outer([1.0, 2.0, 3.0], [1.0, -1.0, 0.5]).ravel(), 1e-12],
               np.r_[R.ravel(), 1e-12],
               np.r_[(R @ np.diag([2.0, 2.0, 1.0])).ravel(), 1e-12],
               np.r_[X[1, :9] * 2.0**120, 1e-12], np.r_[X[2, :9], 1.5]]
    for k, row in enumerate(special):
        X[97 * k + 3] = row
    return m, X


def _bits(out, st):
    """The returned values as integers (solutions beyond the count and failed rows zeroed)."""
    live = np.arange(out.shape[1])[None, :] < 16 * np.maximum(st, 0)[:, None]
    return np.where(live, out, 0.0).view(np.int64)


def _isas(lib):
    return list(range(lib.eq_batch_isa() + 1))


def test_variants_built_and_dispatched(lib):
    """Every variant built here is linked; the dispatcher picks one that runs (the best)."""
    assert 0 <= lib.eq_batch_isa() <= len(simd.variants()) - 1


@pytest.mark.parametrize("npts", [0, 1])
def test_batch_statuses_and_bits(lib, cases, npts):
    m, X = cases
    if npts:  # one point in front of the camera: (X, Y) = (0, 0) lies on the plane's optical axis point
        X = np.c_[X, np.zeros((len(X), 2))]
    single = [lib.planar_motion(x, npts) for x in X]
    ref = np.array([o for o, _ in single])
    st0 = np.array([s for _, s in single])
    none, st_none = lib.planar_motion_isa(NONE, X, npts)
    assert np.array_equal(st_none, st0) and np.array_equal(_bits(none, st0), _bits(ref, st0))
    first = None
    for isa in _isas(lib):
        out, st = lib.planar_motion_isa(isa, X, npts)
        assert np.array_equal(st, st0), isa
        live = st0 > 0
        cols = np.arange(32)[None, :] < 16 * st0[:, None]
        err = np.where(live[:, None] & cols, np.abs(out - ref) / np.maximum(1.0, np.abs(ref)), 0.0)
        assert err.max() <= 1e-12, (isa, err.max())
        # the flagged lanes (statuses other than Theorem II's 2 solutions) are the single call's, bit for bit
        flagged = st0 != 2
        assert flagged.sum() >= 5
        assert np.array_equal(_bits(out, st0)[flagged], _bits(ref, st0)[flagged])
        if first is None:
            first = out
        assert np.array_equal(_bits(out, st0), _bits(first, st0)), isa


def test_batch_finds_truth(lib, cases):
    m, X = cases
    out, st = lib.planar_motion(X, 0)
    truth = np.c_[m.R.reshape(-1, 9), m.t, m.n]
    ok = np.isfinite(X).all(axis=1) & (np.abs(X[:, :9]).max(axis=1) < 2.0**100) & (X[:, 9] < 1.0)
    ok[[97 * k + 3 for k in range(7)]] = False
    sols = out.reshape(-1, 2, 16)[:, :, :15]
    err = np.nan_to_num(np.abs(sols - truth[:, None, :]).max(axis=-1), nan=np.inf).min(axis=1)
    assert np.all(err[ok] < 1e-8) and np.median(err[ok]) < 1e-14


def test_unknown_variant_is_an_argument_error(lib, cases):
    _, X = cases
    _, st = lib.planar_motion_isa(lib.eq_batch_isa() + 1, X[:20], 0)
    assert np.all(st == -4)
    _, _, _, st = lib.svd3_batch(X[:20, :9].reshape(-1, 3, 3), isa=7)
    assert np.all(st == -4)


def test_svd3_batch_guarantees(lib, cases):
    m, X = cases
    rng = np.random.default_rng(15)
    A = np.concatenate([m.A, rng.standard_normal((800, 3, 3)), np.tile(np.eye(3), (8, 1, 1)),
                        rng.standard_normal((80, 3, 3)) * np.array([1.0, 1e-3, 1e-9])[None, None, :]])
    for isa in [NONE, *_isas(lib)]:
        U, s, V, st = lib.svd3_batch(A, isa)
        assert np.all(st == 0)
        scale = np.abs(A).max(axis=(1, 2))
        rec = np.abs(A - np.einsum("nij,nj,nkj->nik", U, s, V)).max(axis=(1, 2)) / scale
        I = np.eye(3)
        assert rec.max() <= EQ_SVD_RTOL, (isa, rec.max())
        assert np.abs(np.einsum("nji,njk->nik", U, U) - I).max() <= EQ_SVD_RTOL
        assert np.abs(np.einsum("nji,njk->nik", V, V) - I).max() <= EQ_SVD_RTOL
        assert np.all(np.diff(s, axis=1) <= 0)
        single = [lib.svd3(a) for a in A]
        ref_s = np.array([x[1] for x in single])
        assert np.abs(s - ref_s).max() <= 4 * EQ_SVD_RTOL * scale.max()


# Matrices whose lanes the blocks once served with A != U diag(s) V^T beyond EQ_SVD_RTOL |A|
# (bench/FINDINGS.md): F19, singular values 1.6e7, 28, 26 (the components of A V that U diag(s)
# drops reached 2.1e-14 |A|); F21, 52 (R + t n^T) with n = (3e-37, 8e-129, 1), where d^2 + 4 g_pq^2
# underflowed in the first rotation (singular values 74.1, 45.5, 43.3 for 74.9, 52, 48.9).
FINDINGS = {"F19": [-61.947810964440649, -0.02755983370991422, -1.2049221571476678e-10, 1.0988131556149726e-05,
                    26.205561281314608, 3.5727666981791106e-10, -14215965.250607224, 3.0356210045789834e-15,
                    -7146775.221589406],
            "F21": [1.154631946e-14, -52.0, 0.0, 52.0, 1.154631946e-14, 18.38477628, 5.57103957026037e-36,
                    1.4501332151824313e-127, 70.38477628000001]}


@pytest.mark.parametrize("finding", sorted(FINDINGS))
def test_findings_block_svd_keeps_the_bound(lib, finding):
    """A whole block of the matrix (its entries rotated and negated, as fuzz/harness.c builds the
    batch) in every variant and in svd3_jacobi: eq_svd3's guarantees, and eq_svd3's singular values."""
    a = np.array(FINDINGS[finding])
    A = np.array([(-1.0 if b // 9 % 2 else 1.0) * a[(np.arange(9) + b) % 9]
                  for b in range(SIMD_W + 1)]).reshape(-1, 3, 3)
    scale = np.abs(A).max(axis=(1, 2))
    ref = np.array([lib.svd3(x)[1] for x in A])
    results = {isa: lib.svd3_batch(A, isa)[:3] for isa in [NONE, *_isas(lib)]}
    results["NumPy"] = numpy_solvers().svd3_jacobi(A)
    for name, (U, s, V) in results.items():
        rec = np.abs(A - np.einsum("nij,nj,nkj->nik", U, s, V)).max(axis=(1, 2)) / scale
        assert rec.max() <= EQ_SVD_RTOL, (name, rec.max())
        for Q in (U, V):
            assert np.abs(np.einsum("nji,njk->nik", Q, Q) - np.eye(3)).max() <= EQ_SVD_RTOL, name
        assert np.all(np.abs(s - ref).max(axis=1) <= 4 * EQ_SVD_RTOL * scale), name


def test_fixed_sweeps_converge(lib):
    """EQ_SIMD_SWEEPS = 4 suffices: every lane of 20,000 random motions meets eq_svd3's convergence
    test (|g_pq| <= EQ_EPS sqrt(g_pp g_qq)) after the fixed sweeps, so none falls back for that."""
    A = np.ascontiguousarray(motions(20000, seed=16).A.reshape(-1, 9))
    kernel = lib.dll.eq_svd3_soa_portable
    kernel.argtypes = [ctypes.c_void_p, ctypes.c_size_t] + [ctypes.c_void_p] * 4
    w = SIMD_W
    ok = []
    for i in range(0, len(A) - w + 1, w):
        u, s, v, flag = np.empty((9, w)), np.empty((3, w)), np.empty((9, w)), np.empty(w, dtype=np.intc)
        kernel(A[i:].ctypes.data, 9, u.ctypes.data, s.ctypes.data, v.ctypes.data, flag.ctypes.data)
        ok.append(flag)
    assert np.concatenate(ok).all()


def test_numpy_jacobi_svd(lib, cases):
    """The NumPy batch's SVD (svd3_jacobi, no LAPACK call per matrix) keeps eq_svd3's guarantees,
    agrees with the C blocks, and hands the rows the C blocks flag to svd3 (LAPACK)."""
    npm = numpy_solvers()
    m, X = cases
    assert (npm.SIMD_SWEEPS, npm.SIMD_RANK_RTOL) == (4, 2.0 ** -20)   # the header's EQ_SIMD_SWEEPS, EQ_SIMD_RANK_RTOL
    rng = np.random.default_rng(17)
    A = np.concatenate([m.A, rng.standard_normal((500, 3, 3)), np.tile(np.eye(3), (4, 1, 1)),
                        rng.standard_normal((40, 3, 3)) * np.array([1.0, 1e-3, 1e-9])[None, None, :],
                        rng.standard_normal((4, 3, 3)) * 2.0 ** 300])
    U, s, V = npm.svd3_jacobi(A)
    scale = np.abs(A).max(axis=(1, 2))
    assert (np.abs(A - np.einsum("nij,nj,nkj->nik", U, s, V)).max(axis=(1, 2)) / scale).max() <= EQ_SVD_RTOL
    for Q in (U, V):
        assert np.abs(np.einsum("nji,njk->nik", Q, Q) - np.eye(3)).max() <= EQ_SVD_RTOL
    _, s_c, _, st = lib.svd3_batch(A)
    assert np.all(st == 0) and np.all(np.abs(s - s_c).max(axis=1) <= 4 * EQ_SVD_RTOL * scale)
    flagged = slice(len(A) - 44, len(A))   # rank-deficient and out-of-range rows: LAPACK's answer
    U2, s2, V2 = npm.svd3(A[flagged])
    assert np.array_equal(s[flagged], s2) and np.array_equal(U[flagged], U2) and np.array_equal(V[flagged], V2)


def test_numpy_jacobi_is_the_c_blocks_bit_for_bit(lib):
    """svd3_jacobi runs the C blocks' operations in the same order (the two copies of the
    rotation, sort and Gram-Schmidt cannot drift apart): on motions that every block serves
    (whole blocks, none flagged: test_fixed_sweeps_converge) U, s, V equal every variant's bits."""
    A = motions(40 * SIMD_W, seed=18).A
    U, s, V = numpy_solvers().svd3_jacobi(A)
    for isa in _isas(lib):
        Uc, sc, Vc, st = lib.svd3_batch(A, isa)
        assert np.all(st == 0)
        assert np.array_equal(s, sc) and np.array_equal(U, Uc) and np.array_equal(V, Vc), isa


def test_numpy_jacobi_skipped_rotations_bit_for_bit(lib):
    """Where a rotation is skipped (g_pq^2 <= EPS^2 |g_pp g_qq|) svd3_jacobi gives EQ_SOA_ROTATE's
    identity to the bit, the signs of zeros included (np.array_equal takes -0.0 for +0.0): on
    signed, scaled permutation matrices, half of them with -0.0 for their zeros (every rotation
    skipped), and on motions (the last sweep skips most), U, s, V are every variant's bits."""
    rng = np.random.default_rng(19)
    n = 8 * SIMD_W
    P = np.zeros((n, 3, 3))
    perm = np.array(list(itertools.permutations(range(3))))[rng.integers(0, 6, n)]
    P[np.arange(n)[:, None], np.arange(3), perm] = rng.choice([-1.0, 1.0], (n, 3)) * rng.uniform(0.5, 4.0, (n, 3))
    P[n // 2:][P[n // 2:] == 0.0] = -0.0
    A = np.concatenate([P, motions(8 * SIMD_W, seed=19).A])
    U, s, V = numpy_solvers().svd3_jacobi(A)
    for isa in _isas(lib):
        Uc, sc, Vc, st = lib.svd3_batch(A, isa)
        assert np.all(st == 0), isa
        for x, y in ((U, Uc), (s, sc), (V, Vc)):
            assert np.array_equal(np.ascontiguousarray(x).view(np.uint64), np.ascontiguousarray(y).view(np.uint64)), isa


def test_numpy_jacobi_rotation_ways_bit_for_bit(lib, monkeypatch):
    """_jacobi_rotate runs a rotation one of three ways by how many matrices skip it: none (all
    rotated), most (the rotated ones gathered, the others left as they are) or some (all, with the
    skipped ones' flags).  On motions, whose sweeps take each way (the first none skip, the last
    most), U, s, V are every variant's bits, the signs of zeros included."""
    npm = numpy_solvers()
    A = motions(40 * SIMD_W, seed=20).A
    rotation, ways = npm._jacobi_rotation, set()

    def spy(gram, vpq, p, q, o, t, tv, idle=None):
        ways.add("flags" if idle is not None else "gathered" if gram.shape[1] < len(A) else "all")
        rotation(gram, vpq, p, q, o, t, tv, idle)

    monkeypatch.setattr(npm, "_jacobi_rotation", spy)
    U, s, V = npm.svd3_jacobi(A)
    assert ways == {"all", "gathered", "flags"}
    for isa in _isas(lib):
        Uc, sc, Vc, st = lib.svd3_batch(A, isa)
        assert np.all(st == 0), isa
        for x, y in ((U, Uc), (s, sc), (V, Vc)):
            assert np.array_equal(np.ascontiguousarray(x).view(np.uint64), np.ascontiguousarray(y).view(np.uint64)), isa


def test_numpy_batch_statuses_match_c(lib, cases):
    """The NumPy batch on svd3_jacobi: the C batch's statuses and solutions (in either order)."""
    _, X = cases
    out, st = numpy_solvers().planar_motion(X, 0)
    out_c, st_c = lib.planar_motion(X, 0)
    assert np.array_equal(st, st_c)
    live = np.arange(32)[None, :] < 16 * np.maximum(st, 0)[:, None]
    swapped = np.where(st[:, None] == 2, np.roll(out_c, 16, axis=1), out_c)   # the two solutions in either order
    diff = np.minimum(np.abs(np.where(live, out - out_c, 0.0)).max(axis=1),
                      np.abs(np.where(live, out - swapped, 0.0)).max(axis=1))
    assert diff.max() <= 1e-12


@pytest.mark.parametrize("npts", [0, 4, 9])
def test_three_views_batch_is_the_single_call(lib, npts):
    """eq_planar_three_views_batch decomposes A21 and A23 in vector blocks: the single call's statuses,
    its values within 1e-12, and its bits where no block runs (npts > EQ_THREE_VIEW_BLOCK_PTS, the last
    lanes, the rows that fail a check before the decompositions)."""
    from eqaudit.codegen.verify import planar_three_views_cases
    c = planar_three_views_cases(3 * SIMD_W + 5, "tests")
    pts = np.tile(c.inputs[:, 19:27], 3)[:, :2 * npts]
    X = np.c_[c.inputs[:, :19], pts]
    rot = np.linalg.qr(np.arange(1.0, 10.0).reshape(3, 3) + np.eye(3) * 5)[0]
    X[3, 0] = np.nan                   # EQ_ERR_NONFINITE
    X[40, :9] = np.outer([1.0, 2.0, 3.0], [1.0, 1.0, 1.0]).ravel()  # A12 singular: EQ_ERR_DEGENERATE
    X[41, 18] = 1.5                    # tol outside [0, 1): EQ_ERR_ARGUMENT
    X[70, 9:18] = (rot / rot[2, 2]).ravel()  # t2 -> t3 a pure rotation: EQ_ERR_DEGENERATE
    single = [lib.planar_three_views(x, npts) for x in X]
    ref, st0 = np.array([o for o, _ in single]), np.array([s for _, s in single])
    out, st = lib.planar_three_views(X, npts)
    assert np.array_equal(st, st0) and list(st0[[3, 40, 41, 70]]) == [-1, -2, -4, -2]
    ok = st0 == 1
    assert ok.sum() == len(X) - 4
    assert np.abs(out[ok] - ref[ok]).max() <= 1e-12
    tail = np.arange(len(X)) >= len(X) // SIMD_W * SIMD_W
    exact = ok & (tail if npts <= 8 else True)
    assert np.array_equal(out[exact], ref[exact])
