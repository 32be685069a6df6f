"""Accuracy degrades gracefully toward each degeneracy (short versions of `verify --sweeps`)."""
from __future__ import annotations

from eqaudit.codegen.verify import a2p_sweep, collinear_sweep, planar_motion_sweep


def test_translation_to_zero():
    for r in planar_motion_sweep([1e-2, 1e-5, 1e-10], n=30):
        for lang in ("C", "NumPy"):
            bound = 1e-12 if r["eps"] >= 1e-5 else 10 * r["eps"]   # Theorem III: R = U V^T is off by ~|t|/d
            assert r[lang]["R_max"] < bound, (r["eps"], lang, r[lang])


def test_translation_toward_the_normal():
    for r in planar_motion_sweep([1e-2, 1e-7], n=30, toward="normal"):
        for lang in ("C", "NumPy"):
            bound = 1e-11 if r["eps"] >= 1e-2 else 10 * r["eps"]   # below tol, Theorem I: error ~ the angle
            assert r[lang]["R_max"] < bound, (r["eps"], lang, r[lang])


def test_nearly_collinear_points_and_horizontal_ray():
    for sweep, k in ((collinear_sweep([1e-2, 1e-6], n=30), 1e-9), (a2p_sweep([1e-2, 1e-6], n=20), 1e-11)):
        for r in sweep:
            for lang in ("C", "NumPy"):
                assert r[lang]["returned"] == 1.0 and r[lang]["max"] < k / r["eps"], (r["eps"], lang, r[lang])
