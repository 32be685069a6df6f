"""Arbitrary inputs (any scale, any sign) never crash a solver, and every solution it reports is finite."""
from __future__ import annotations

import numpy as np
import pytest

from eqaudit.codegen.solvers import SOLVERS

ARGS = {"planar_pure_lsq": (5,), "planar_motion": (2,), "planar_three_views": (2,)}
TOL_INDEX = {"planar_motion": 9, "planar_small_motion": 9, "planar_three_views": 18}
SOLUTION = {"planar_motion": 16, "planar_small_motion": 8}


@pytest.mark.parametrize("decades", [3, 300])  # 300: the full double range (bench/FINDINGS.md F4)
@pytest.mark.parametrize("s", SOLVERS, ids=lambda s: s.name)
def test_random_inputs_give_a_status_and_finite_solutions(solve, s, decades):
    rng = np.random.default_rng(6)
    args = ARGS.get(s.name, ())
    env = dict(zip(s.arg_names, args))
    n_in, n_out = eval(s.n_in, {}, env), eval(s.n_out, {}, env)
    x = rng.normal(size=(3000, n_in)) * 10.0 ** rng.uniform(-decades, decades, size=(3000, n_in))
    if s.name in TOL_INDEX:
        x[:, TOL_INDEX[s.name]] = 1e-9 if s.name != "planar_small_motion" else 1e-8
    x[::7, rng.integers(n_in)] = 0.0
    out, st = solve(s.name, x, *args)
    assert st.shape == (3000,) and out.shape == (3000, n_out)
    assert np.all((st >= -4) & (st != 0))
    k = SOLUTION.get(s.name, n_out)
    for row, n in zip(out, st):
        if n > 0:
            assert np.isfinite(row[:n * k]).all()
        else:
            assert np.isnan(row).all()
