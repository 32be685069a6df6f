"""Every solution the multi-answer solvers return passes the independent model check of verify.py."""
from __future__ import annotations

import numpy as np
import pytest

from eqaudit.codegen.verify import (planar_motion_cases, planar_small_motion_cases, planar_three_views_cases,
                                    valid)

CASES = {"planar_motion": lambda: planar_motion_cases(200, "validity"),
         "planar_small_motion": lambda: planar_small_motion_cases(200, "validity"),
         "planar_three_views": lambda: planar_three_views_cases(100, "validity")}


@pytest.mark.parametrize("name", sorted(CASES))
def test_all_returned_solutions_are_valid(solve, name):
    cases = CASES[name]()
    out, st = solve(name, cases.inputs, *cases.args)
    assert valid(name, cases, out, st).all()


def test_the_check_rejects_a_wrong_solution(lib):
    cases = planar_motion_cases(5, "validity")
    out, st = lib.planar_motion(cases.inputs, *cases.args)
    out = out.copy()
    out[:, 9] += 1e-3                 # perturb t_x of the first solution
    assert not valid("planar_motion", cases, out, st).any()
