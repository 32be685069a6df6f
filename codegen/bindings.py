"""Python access to the generated solvers: the C library through ctypes, and the NumPy module.

:func:`library` compiles ``generated/eqaudit_solvers.c`` with gcc, linked with
``generated/eqaudit_batch.c`` once per vector variant (codegen/simd.py), into ``generated/build/``
on first use (the file name carries a hash of the sources, so a stale library is never
loaded) and returns a :class:`Library` whose attributes call each solver with prebuilt
argtypes: ``lib.lzk_angle(x)`` takes x of shape (n_in,) (one call) or (n, n_in) (the batch
entry point) and returns ``(out, status)`` like the NumPy solvers.
"""
from __future__ import annotations

import ctypes
import hashlib
import importlib.util
import os
import subprocess
from functools import lru_cache
from pathlib import Path

import numpy as np

from . import simd
from .generate import GENERATED, LIB
from .solvers import SOLVERS

CFLAGS = ("-std=c99", "-O2", "-Wall", "-Wextra", "-Wpedantic", "-Werror")


class BuildError(RuntimeError):
    """gcc failed on the generated sources (its output is the message)."""


def build(src: Path = GENERATED, out: Path | None = None, cc: str = "gcc") -> Path:
    """The shared library for the sources in ``src``, compiled if not built yet."""
    out = out or src / "build"
    c, h, b = src / f"{LIB}.c", src / f"{LIB}.h", src / f"{simd.BATCH}.c"
    variants = simd.variants()
    flags = " ".join(CFLAGS) + "".join(f" {v}: {' '.join(simd.VARIANTS[v])}" for v in variants)
    digest = hashlib.sha256(c.read_bytes() + h.read_bytes() + b.read_bytes() + flags.encode()).hexdigest()[:12]
    lib = out / f"lib{LIB}-{digest}.so"
    if lib.exists():
        return lib
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / f".{lib.name}.{os.getpid()}"
    objs = [tmp.with_name(f"{tmp.name}.{v}.o") for v in variants]
    try:
        for v, o in zip(variants, objs):  # the vector batch kernels, once per variant (codegen/simd.py)
            _gcc([cc, *CFLAGS, *simd.VARIANTS[v], f"-DEQ_ISA_NAME={v}", "-fPIC", "-c", "-o", str(o), str(b)])
        _gcc([cc, *CFLAGS, "-fPIC", "-shared", "-o", str(tmp), str(c), *map(str, objs), "-lm"])
    finally:
        for o in objs:
            o.unlink(missing_ok=True)
    os.replace(tmp, lib)
    return lib


def _gcc(cmd: list[str]) -> None:
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode:
        raise BuildError(proc.stderr)


_P = ctypes.c_void_p
_CHAR = ctypes.c_char


def _addr(a: np.ndarray) -> int:
    """The data address of a C-contiguous array (the fast path avoids ``a.ctypes``, ~1 us)."""
    try:
        return ctypes.addressof(_CHAR.from_buffer(a))
    except (TypeError, ValueError):  # read-only or empty buffers
        return a.ctypes.data


class _Entry:
    """One solver: a single call for x of shape (n_in,), the batch entry point for (n, n_in)."""

    def __init__(self, dll, s):
        self.name, self.n_args = s.name, len(s.args)
        self._single = getattr(dll, f"eq_{s.name}")
        self._single.argtypes = [ctypes.c_int] * self.n_args + [_P, _P]
        self._single.restype = ctypes.c_int
        self._batch = getattr(dll, f"eq_{s.name}_batch")
        self._batch.argtypes = [ctypes.c_size_t] + [ctypes.c_int] * self.n_args + [_P, _P, _P]
        self._batch.restype = None
        self._n_in = eval(f"lambda {', '.join(s.arg_names)}: ({s.n_in}, {s.n_out})")  # spec sizes

    def __call__(self, x, *args):
        if len(args) != self.n_args:
            raise TypeError(f"{self.name} takes {self.n_args} size argument(s), got {len(args)}")
        n_in, n_out = self._n_in(*args)
        if type(x) is not np.ndarray or x.dtype != np.float64 or not x.flags.c_contiguous:
            x = np.ascontiguousarray(x, dtype=np.float64)
        if x.shape[-1:] != (n_in,) or x.ndim > 2:
            raise ValueError(f"{self.name}: expected shape ({n_in},) or (n, {n_in}), got {x.shape}")
        if x.ndim == 1:
            out = np.empty(n_out)
            rc = self._single(*args, _addr(x), _addr(out))
            if rc < 0:
                out[:] = np.nan
            return out, rc
        n = x.shape[0]
        out = np.empty((n, n_out))
        status = np.empty(n, dtype=np.intc)
        self._batch(n, *args, _addr(x), _addr(out), _addr(status))
        out[status < 0] = np.nan
        return out, status


class Library:
    """The loaded C library; one attribute per solver, plus the kernels as ctypes functions."""

    def __init__(self, path: Path):
        self.path = path
        self.dll = ctypes.CDLL(str(path))
        for s in SOLVERS:
            setattr(self, s.name, _Entry(self.dll, s))
        for name, args in {"eq_svd3": [_P] * 4, "eq_sym_eig": [ctypes.c_int] + [_P] * 3,
                           "eq_solve": [ctypes.c_int] + [_P] * 3,
                           "eq_real_roots": [ctypes.c_int, _P, _P]}.items():
            fn = getattr(self.dll, name)
            fn.argtypes, fn.restype = args, ctypes.c_int
            setattr(self, name, fn)
        self.eq_batch_isa = self.dll.eq_batch_isa
        self.eq_batch_isa.argtypes, self.eq_batch_isa.restype = [], ctypes.c_int
        for name, args in {"eq_svd3_batch_isa": [ctypes.c_int, ctypes.c_size_t] + [_P] * 5,
                           "eq_planar_motion_batch_isa": [ctypes.c_int, ctypes.c_size_t, ctypes.c_int] + [_P] * 3}.items():
            fn = getattr(self.dll, name)
            fn.argtypes, fn.restype = args, None
            setattr(self, name, fn)
        self.eq_real_roots_batch = self.dll.eq_real_roots_batch
        self.eq_real_roots_batch.argtypes = [ctypes.c_size_t, ctypes.c_int, _P, _P, _P]
        self.eq_real_roots_batch.restype = None

    def svd3(self, A):
        """(U, s, V, rc) from eq_svd3 for one row-major 3x3 A."""
        A = np.ascontiguousarray(A, dtype=np.float64)
        U, s, V = np.empty((3, 3)), np.empty(3), np.empty((3, 3))
        rc = self.eq_svd3(A.ctypes.data, U.ctypes.data, s.ctypes.data, V.ctypes.data)
        return U, s, V, rc

    def svd3_batch(self, A, isa: int | None = None):
        """(U, s, V, status) from eq_svd3_batch_isa for A of shape (n, 3, 3); isa None: eq_batch_isa()."""
        A = np.ascontiguousarray(A, dtype=np.float64).reshape(-1, 9)
        n = len(A)
        U, s, V, st = np.empty((n, 3, 3)), np.empty((n, 3)), np.empty((n, 3, 3)), np.empty(n, dtype=np.intc)
        self.eq_svd3_batch_isa(self.eq_batch_isa() if isa is None else isa, n, _addr(A), _addr(U), _addr(s),
                               _addr(V), _addr(st))
        return U, s, V, st

    def planar_motion_isa(self, isa: int, X, npts: int):
        """(out, status) of eq_planar_motion_batch_isa: the batch in variant isa (EQ_ISA_*), X (n, 10 + 2 npts)."""
        X = np.ascontiguousarray(X, dtype=np.float64)
        out, st = np.empty((len(X), 32)), np.empty(len(X), dtype=np.intc)
        self.eq_planar_motion_batch_isa(isa, len(X), npts, _addr(X), _addr(out), _addr(st))
        out[st < 0] = np.nan
        return out, st

    def real_roots(self, coef):
        """From eq_real_roots, coef[..., i] multiplying x^i: for one polynomial (shape (d + 1,)) the
        ascending distinct real roots and the return code; for a batch (shape (n, d + 1),
        eq_real_roots_batch) roots (n, max(d, 1)) padded with NaN and the codes (n,)."""
        c = np.ascontiguousarray(coef, dtype=np.float64)
        d = c.shape[-1] - 1
        if c.ndim == 1:
            r = np.empty(max(d, 1))
            rc = self.eq_real_roots(d, c.ctypes.data, r.ctypes.data)
            return r[:max(rc, 0)], rc
        r = np.empty((len(c), max(d, 1)))
        status = np.empty(len(c), dtype=np.intc)
        self.eq_real_roots_batch(len(c), d, _addr(c), _addr(r), _addr(status))
        r[np.arange(r.shape[1])[None, :] >= status[:, None]] = np.nan
        return r, status

    def solve(self, A, b):
        A = np.ascontiguousarray(A, dtype=np.float64)
        b = np.ascontiguousarray(b, dtype=np.float64)
        x = np.empty(len(b))
        rc = self.eq_solve(len(b), A.ctypes.data, b.ctypes.data, x.ctypes.data)
        return x, rc

    def sym_eig(self, S):
        S = np.ascontiguousarray(S, dtype=np.float64)
        n = S.shape[0]
        w, V = np.empty(n), np.empty((n, n))
        rc = self.eq_sym_eig(n, S.ctypes.data, w.ctypes.data, V.ctypes.data)
        return w, V, rc


@lru_cache(maxsize=None)
def library(src: Path = GENERATED) -> Library:
    """The C library built from ``src`` (default: the committed ``generated/``)."""
    return Library(build(src))


@lru_cache(maxsize=None)
def numpy_solvers(src: Path = GENERATED):
    """The generated NumPy module ``eqaudit_solvers.py`` from ``src``."""
    path = src / f"{LIB}.py"
    spec = importlib.util.spec_from_file_location(f"eqaudit_generated_{abs(hash(str(path)))}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod
