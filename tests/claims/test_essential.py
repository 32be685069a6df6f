"""The third worked audit (examples/essential.py, Hartley & Zisserman Sect. 9.6): verdicts pinned, model checked."""
from __future__ import annotations

from pathlib import Path

import pytest
import sympy as sp

from eqaudit.registry import load_module
from eqaudit.verdict import judge

MODULE = Path(__file__).resolve().parents[2] / "examples" / "essential.py"

PINNED = {
    "hz.eq9.11": "confirmed",
    "hz.eq9.12": "confirmed_numerically",
    "hz.result9.18": "confirmed_numerically",
    "hz.eq9.14.W": "confirmed_numerically",
    "hz.eq9.14.WT": "confirmed_numerically",
    "hz.result9.19": "confirmed_numerically",
    "hz.in_front": "confirmed_numerically",
    "hz.twisted_pair": "confirmed_numerically",
}


@pytest.fixture(scope="module")
def claims():
    return {c.id: c for c in load_module(str(MODULE))}


@pytest.fixture(scope="module")
def results(claims):
    return {k: judge(c) for k, c in claims.items()}


def test_verdicts_are_pinned(results):
    assert {k: r.verdict for k, r in results.items()} == PINNED


def test_the_sign_of_the_second_factorisation_is_reported(results):
    r = results["hz.eq9.14.WT"]
    assert "up to sign" in r.summary  # U Z W^T V^T = -E: the book's "ignoring signs"
    assert "in 48 of 48 cases (it was [UWV^T | -u_3] and [UW^TV^T | +u_3])" in results["hz.result9.19"].summary
    assert results["hz.in_front"].summary.startswith("At 24 of 24 random motions")


def test_the_derived_svd_is_an_svd():
    import importlib.util
    spec = importlib.util.spec_from_file_location("essential_model", MODULE)
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    for pt in m.SCENE.exact_points(5):
        U, V, E = (x.xreplace(pt) for x in (m.U_MODEL, m.V_MODEL, m.E_MODEL))
        assert V.T * V == sp.eye(3) and V.det() == 1 and U.T * U == sp.eye(3)
        assert U * m.D * V.T == E


@pytest.mark.parametrize("claim_id, wrong", [
    ("hz.eq9.14.W", "W"),      # R = U W V (V not transposed) is not a factor of E
    ("hz.twisted_pair", "Z"),  # a wrong middle matrix
])
def test_a_misprinted_decomposition_is_a_discrepancy(claims, claim_id, wrong):
    c = claims[claim_id]
    if wrong == "W":
        formula = c.formula.replace("Matrix([[v11, v21, v31], [v12, v22, v32], [v13, v23, v33]])",
                                    "Matrix([[v11, v12, v13], [v21, v22, v23], [v31, v32, v33]])")
    else:
        formula = c.formula.replace("Matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])",
                                    "Matrix([[0, 1, 0], [-1, 0, 0], [0, 0, 0]])", 1)
    assert formula != c.formula
    assert judge(c, formula=formula).verdict == "discrepancy"
