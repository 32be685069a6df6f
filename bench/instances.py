"""Benchmark instances with ground truth from the forward model (Tsai, Huang, Zhu, Part II).

A random rigid motion (R of a random quaternion), a plane n . x = 1 at t1 (unit normal,
n_3 >= 0.6 so the optical axis meets it in front of the camera) and a translation t = Δ/d;
the matrix A = H / H_33 with H = R + t n^T comes from
:func:`eqaudit.models.planar.homography` evaluated at 50 digits
(:func:`eqaudit.codegen.verify._motion_model`), never from a solver's formulas.  An instance
is physically valid: the point of the plane on the optical axis is in front of the camera at
t1 and t2 (depth >= 0.2), and k = H_33 > 0 (so that a solver given only A may assume k > 0).
"""
from __future__ import annotations

import random
from dataclasses import dataclass

import mpmath
import numpy as np

from eqaudit.codegen.verify import DPS, _motion_model


@dataclass(frozen=True)
class Motions:
    A: np.ndarray   # (n, 3, 3), A_33 = 1
    R: np.ndarray   # (n, 3, 3)
    t: np.ndarray   # (n, 3): Δ / d, so k A = R + t n^T
    n: np.ndarray   # (n, 3): unit normal at t1


def motions(count: int, seed: int = 0, scale: float | None = None) -> Motions:
    """``count`` valid instances; |t| uniform in (0, 0.5] unless ``scale`` fixes |t|/d."""
    A_of, R_of = _motion_model()
    rng = random.Random(seed)
    A, Rs, ts, ns = [], [], [], []
    with mpmath.workdps(DPS):
        while len(A) < count:
            q = [mpmath.mpf(rng.uniform(-1, 1)) for _ in range(4)]
            r = R_of(*q)
            nv = [mpmath.mpf(rng.uniform(-0.5, 0.5)), mpmath.mpf(rng.uniform(-0.5, 0.5)), mpmath.mpf(1)]
            nn = mpmath.sqrt(sum(v * v for v in nv))
            nv = [v / nn for v in nv]
            u = [mpmath.mpf(rng.gauss(0, 1)) for _ in range(3)]
            un = mpmath.sqrt(sum(v * v for v in u))
            size = mpmath.mpf(scale) if scale is not None else mpmath.mpf(rng.uniform(0.01, 0.5))
            tv = [size * v / un for v in u]
            x0 = [0, 0, 1 / nv[2]]                                  # the plane on the optical axis
            z2 = sum(r[6 + j] * x0[j] for j in range(3)) + tv[2]    # its depth at t2
            k = r[8] + tv[2] * nv[2]                                # H_33
            if nv[2] < 0.6 or z2 < 0.2 or k < 0.2:
                continue
            A.append([float(v) for v in A_of(*q, *tv, *nv)])
            Rs.append([float(v) for v in r])
            ts.append([float(v) for v in tv])
            ns.append([float(v) for v in nv])
    return Motions(np.array(A).reshape(-1, 3, 3), np.array(Rs).reshape(-1, 3, 3), np.array(ts), np.array(ns))
