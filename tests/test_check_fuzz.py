"""``eqaudit check`` on random text: exit 0 or 2, never a traceback, never a side effect (issue 11).

The inputs are random Unicode, random ASCII token soup (with Python's dangerous names and syntax), random
expressions of the plain syntax (many of them valid, so the judge runs within a small budget), valid formulas
with one random character inserted, and random LaTeX.  CI runs ``EQAUDIT_FUZZ_EXAMPLES`` inputs (default 300);
the documented long run (README, "Formulas, limits and the cache") is
``EQAUDIT_FUZZ_EXAMPLES=10000 .venv/bin/python -m pytest tests/test_check_fuzz.py -q``.
"""
from __future__ import annotations

import contextlib
import io
import os
import time

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from eqaudit.cli import main

EXAMPLES = int(os.environ.get("EQAUDIT_FUZZ_EXAMPLES", "300"))
BUDGET = 1.0  # seconds per check: a random formula that is slow to judge ends as a usage error (exit 2)
B3 = "b3 = -(r3*Tx + r6*Ty + r9*Tz + Zc)"
NAMES = ["r3", "r6", "r9", "Tx", "Ty", "Tz", "Zc", "b3", "pi", "x", "k'", "a1''", "theta", "E", "I", "oo"]
FUNCS = ["sin", "cos", "tan", "atan", "atan2", "sqrt", "cbrt", "exp", "log", "abs", "Matrix", "open", "eval",
         "exec", "__import__", "getattr", "print", "foo"]
DANGER = ["__import__('os').system('touch pwned')", "open('pwned', 'w')", "exec('x=1')", "().__class__",
          "lambda: 0", "[c for c in ()]", "import os", "r3.__dict__", "globals()", "{1: 2}", "'s'", '"s"', "b'x'",
          "...", "None", "True", "@", "%", "//", "|", "&", "~", "<<", ":=", "!", "?", "$", "`", "\\", "#", ";", "=",
          "==", "!=", "<", ">=", "if", "else", "for", "in", "not", "and", "await", "yield", "0x1f", "1_0", "1j", "1e999"]
NUMBERS = st.one_of(st.integers(-10**6, 10**6).map(str), st.sampled_from(
    ["0", "0.5", ".059", "1e-300", "1e308", "10^(10^10)", "2^1000", "2^-1000", "1" + "0" * 120, "(1/3)"]))
LEAF = st.one_of(st.sampled_from(NAMES), NUMBERS)
EXPR = st.recursive(LEAF, lambda e: st.one_of(
    st.tuples(e, st.sampled_from(["+", "-", "*", "/", "^", "**", "^-", " "]), e).map(" ".join),
    st.tuples(st.sampled_from(FUNCS), st.lists(e, min_size=1, max_size=2)).map(lambda t: f"{t[0]}({', '.join(t[1])})"),
    e.map(lambda s: f"({s})"), e.map(lambda s: f"-{s}"), e.map(lambda s: f"Matrix([{s}, {s}])"),
), max_leaves=10)
LATEX = st.lists(st.sampled_from([r"\frac{", "}", "{", r"\alpha", "r_3", "T_x", "Z_c", "^", "_", r"\sqrt", r"\cdot",
                                  "+", "-", "=", r"\int", r"\sum_{i=1}^{n}", r"\infty", r"\pi", r"\sin", "(", ")",
                                  "10^{10^{10}}", r"\begin{pmatrix}", "&", r"\\", r"\,", "!", r"\lim_{x \to 0}",
                                  "|", r"\theta", "2", "x"]), max_size=14).map(lambda t: "b_3 = " + " ".join(t))
INSERTED = st.tuples(st.integers(0, len(B3)), st.characters()).map(lambda t: B3[:t[0]] + t[1] + B3[t[0]:])
FORMULAS = st.one_of(
    st.text(max_size=40),
    st.text(max_size=40).map(lambda s: "b3 = " + s),
    st.lists(st.sampled_from(DANGER + NAMES + FUNCS + ["(", ")", "[", "]", ",", ".", "'", "+", "*", "^"]),
             max_size=20).map(" ".join),
    EXPR.map(lambda s: "b3 = " + s),
    st.tuples(EXPR, EXPR).map(lambda t: f"{t[0]} = {t[1]}"),
    st.tuples(EXPR, EXPR).map(lambda t: f"b3 = {t[0]} + x; x = {t[1]}"),
    INSERTED,
    LATEX,
)


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    """The working folder of every check, with the cache pointed inside it: it must stay empty."""
    path = tmp_path_factory.mktemp("fuzz")
    with pytest.MonkeyPatch.context() as mp:
        mp.chdir(path)
        mp.setenv("EQAUDIT_CACHE", str(path / "cache"))
        with contextlib.redirect_stdout(io.StringIO()):
            assert main(["check", "lzk.def.b3", B3]) == 0  # the imports and the target, once, outside the timings
        yield path


@settings(max_examples=EXAMPLES, deadline=None, database=None, derandomize=True,
          suppress_health_check=list(HealthCheck))
@given(formula=FORMULAS)
def test_check_exits_0_or_2_without_traceback_or_side_effect(folder, formula):
    out, err = io.StringIO(), io.StringIO()
    t = time.perf_counter()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main(["check", "lzk.def.b3", formula, "--budget", str(BUDGET)])
        except SystemExit as exc:  # the command line itself refused (a formula that begins with '-' needs '--')
            rc = exc.code
    seconds = time.perf_counter() - t
    assert rc in (0, 2), (formula, err.getvalue())
    assert "Traceback" not in err.getvalue() and "internal error" not in err.getvalue(), formula
    assert (rc == 0) == bool(out.getvalue()) and (rc == 2) == ("eqaudit: " in err.getvalue())
    assert list(folder.iterdir()) == [], (formula, list(folder.iterdir()))
    assert seconds < BUDGET + 2, (formula, seconds)
