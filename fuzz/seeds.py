"""Seed corpus for the fuzz harnesses: valid instances in the harness's raw encoding.

    python fuzz/seeds.py OUT_DIR [-n N]

Writes OUT_DIR/<target>/seed-<i>: byte 0 = 0 (raw doubles), byte 1 = the size argument,
then the instance as little-endian doubles.  Solver instances come from the verification
cases of :mod:`eqaudit.codegen.verify` (the forward model), kernel inputs from the same
matrices (SVD), normal matrices (eigen, solve) and polynomials with chosen real roots,
double roots included (real_roots); planar_motion also gets motions near Theorem I's fold,
which take the refinement step.  libFuzzer mutates these, so it spends its time near
admissible inputs as well as on the byte noise it makes itself.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from eqaudit.codegen import verify

# target name -> (verification cases, the harness's size argument byte)
SOLVERS = {"lzk_depth": ("lzk_depth", 0), "lzk_angle": ("lzk_angle", 0), "planar_pure4": ("planar_pure4", 0),
           "planar_pure_lsq": ("planar_pure_lsq", 8 - 3), "planar_motion": ("planar_motion", 1 + 1),
           "planar_three_views": ("planar_three_views", 4 + 1), "planar_small_motion": ("planar_small_motion", 0),
           "planar_translation": ("planar_translation", 0)}
# the harness maps byte b to npts = b % (npts_max - npts_min + 2) + npts_min - 1 (npts_min - 1 is the
# invalid one): planar_pure_lsq 5 -> 8 points, planar_motion 2 -> 1 point, planar_three_views 5 -> 4;
# for the kernels n = b % 11 (sym_eig, solve) and degree = b % 11 - 1 (real_roots)


def encode(size_arg: int, values) -> bytes:
    return bytes([0, size_arg]) + np.asarray(values, dtype="<f8").tobytes()


def kernel_seeds(rng: np.random.Generator, motion_inputs: np.ndarray) -> dict[str, list[bytes]]:
    out: dict[str, list[bytes]] = {"svd3": [encode(0, a[:9]) for a in motion_inputs]}
    out["sym_eig"], out["solve"], out["real_roots"] = [], [], []
    for n in range(1, 10):
        B = rng.standard_normal((n, n))
        out["sym_eig"].append(encode(n, np.r_[(B @ B.T).ravel(), np.zeros(n)]))
        out["solve"].append(encode(n, np.r_[B.ravel(), rng.standard_normal(n)]))
    for d in range(1, 9):
        roots = rng.uniform(-3, 3, d)
        if d >= 2:
            roots[1] = roots[0]          # a double root
        out["real_roots"].append(encode(d + 1, np.polynomial.polynomial.polyfromroots(roots)))
    return out


def near_fold(rng: np.random.Generator, n: int) -> list[bytes]:
    """planar_motion inputs near Theorem I's fold (t almost along R n: lambda1 - lambda2 tiny), where
    eq_planar_refine runs: A = R + t n^T with t = 0.3 R n + a perpendicular part 1e-9 .. 1e-3."""
    out = []
    for i in range(n):
        R, _ = np.linalg.qr(rng.standard_normal((3, 3)))
        R *= np.sign(np.linalg.det(R))
        nrm = rng.standard_normal(3)
        nrm /= np.linalg.norm(nrm)
        t = 0.3 * R @ nrm + 10.0 ** rng.uniform(-9, -3) * rng.standard_normal(3)
        A = R + np.outer(t, nrm)
        out.append(encode(1, np.r_[A.ravel(), 1e-12 if i % 2 else 0.0]))  # byte 1: npts = 0
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path)
    ap.add_argument("-n", type=int, default=16)
    a = ap.parse_args()
    seeds: dict[str, list[bytes]] = {}
    for target, (cases, size_arg) in SOLVERS.items():
        c = verify.CASES[cases](a.n, "fuzz-seed")
        seeds[target] = [encode(size_arg, row) for row in c.inputs]
    seeds.update(kernel_seeds(np.random.default_rng(0), verify.CASES["planar_motion"](a.n, "fuzz-seed").inputs))
    seeds["planar_motion"] += near_fold(np.random.default_rng(1), a.n)
    for target, items in seeds.items():
        d = a.out / target
        d.mkdir(parents=True, exist_ok=True)
        for i, b in enumerate(items):
            (d / f"seed-{i}").write_bytes(b)
        print(f"{target}: {len(items)} seeds")


if __name__ == "__main__":
    main()
