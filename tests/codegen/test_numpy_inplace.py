"""The NumPy Theorem II block written in place (codegen.printing.numpy_inplace_lines): the bits of
the plain NumPy statements (numpy_lines), with the solutions in the caller's rows."""
from __future__ import annotations

import numpy as np

from eqaudit.codegen.generate import _numpy_theorem2
from eqaudit.codegen.printing import numpy_lines
from eqaudit.codegen.solvers.planar_motion import SOLVER


def test_theorem2_in_place_is_the_plain_block_bit_for_bit():
    (st,) = SOLVER.blocks()["theorem2"]
    rng = np.random.default_rng(4)
    l1, l2, l3 = np.sort(rng.uniform(0.1, 2.0, (3, 500)), axis=0)[::-1]
    env = {"numpy": np, "l1": l1, "l2": l2, "l3": l3, "s": rng.choice([-1.0, 1.0], 500),
           **{f"{m}{i}{j}": rng.standard_normal(500) for m in "UV" for i in (1, 2, 3) for j in (1, 2, 3)}}
    plain, inplace = dict(env), {**env, "first": np.full((16, 500), np.nan), "second": np.full((16, 500), np.nan)}
    exec("\n".join(numpy_lines(st, "theorem20")), plain)
    lines = _numpy_theorem2(SOLVER)
    exec("\n".join(lines), inplace)
    want = np.array([plain[name] for name in st.names]).reshape(2, 15, 500)
    assert np.array_equal(inplace["first"][:15], want[0]) and np.array_equal(inplace["second"][:15], want[1])
    assert np.isnan(inplace["first"][15]).all() and np.isnan(inplace["second"][15]).all()   # the case, not touched
    calls = [ln for ln in lines[2:] if not ln.startswith("#")]   # after the source and the one allocation
    assert lines[1].startswith("theorem20_rows = numpy.empty(")
    assert all(ln.endswith("])") and "out=" in ln for ln in calls)
