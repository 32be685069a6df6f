"""A formula is data, never code: the plain syntax's parser, its limits, and user errors as exit 2 (issue 11)."""
from __future__ import annotations

import json
import time
from pathlib import Path

import pytest
import sympy as sp

from eqaudit.cli import main
from eqaudit.formula import (
    MAX_DEPTH, MAX_DIGITS, MAX_EXPONENT, MAX_LENGTH, MAX_LITERAL_DIGITS, MAX_NODES, FormulaError, Namespace, RealCbrt,
    parse, symbols,
)

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = str(ROOT / "examples" / "pythagoras.py")
B3 = "b3 = -(r3*Tx + r6*Ty + r9*Tz + Zc)"  # lzk.def.b3 with the paper's r8 corrected: confirmed
NS = Namespace(symbols("b_3 r_3 r_6 r_9 T_x T_y T_z Z_c a'_1 k'"))
b3, r3, r6, r9, Tx, Ty, Tz, Zc, a1p, kp = NS.symbols


def fullwidth(name: str) -> str:
    """The fullwidth spelling of an ASCII identifier; Python's NFKC folds it back to the ASCII name."""
    return "".join(chr(ord(c) + 0xFEE0) for c in name)


def exploit(filename: str) -> str:
    """The shape of formula that ran a shell command through the old parser (issue 11): attribute access
    spelled in fullwidth letters builds the text of a call to os.system one character at a time (str.translate
    maps 'r' to any code point) and hands it to sin(), which SymPy sympified with eval."""
    index = [c.__name__ for c in object.__subclasses__()].index("_wrap_close")
    code = f"().__class__.__base__.__subclasses__()[{index}].__init__.__globals__['system']('touch {filename}')"
    chars = "+".join(f"r3.{fullwidth('name')}[0].{fullwidth('translate')}({{114: ({ord(c)}).{fullwidth('p')}}})"
                     for c in code)
    return f"b3 = sin({chars})"


def error(text: str, bare: bool = True) -> FormulaError:
    with pytest.raises(FormulaError) as info:
        parse(text, NS, bare=bare)
    return info.value


def check(capsys, *args) -> tuple[int, str, str]:
    rc = main(["check", *args])
    out, err = capsys.readouterr()
    return rc, out, err


def test_the_code_execution_attempt_runs_nothing(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    payload = exploit("pwned")
    rc, out, err = check(capsys, "lzk.def.b3", payload)
    assert rc == 2 and not (tmp_path / "pwned").exists() and list(tmp_path.iterdir()) == []
    assert "U+FF4E FULLWIDTH LATIN SMALL LETTER N" in err and "Traceback" not in err
    assert err.splitlines()[-1].index("^") - 2 == payload.index("ｎ")  # the marker sits under the first one


def test_no_user_text_reaches_eval_or_sympify(monkeypatch):
    """Parsing every built-in transcription and a user formula never calls eval, exec or SymPy's string parser."""
    import builtins

    from eqaudit.registry import builtin_claims
    from eqaudit.claim import PropertyTarget
    import sympy.parsing.sympy_parser as sympy_parser

    def refuse(*args, **kwargs):
        raise AssertionError("user text evaluated as code")

    claims = [(c, c.target()) for c in builtin_claims()]
    for name in ("eval", "exec"):
        monkeypatch.setattr(builtins, name, refuse)
    monkeypatch.setattr(sympy_parser, "parse_expr", refuse)
    monkeypatch.setattr(sympy_parser, "eval_expr", refuse)
    read = 0
    for c, t in claims:
        if c.formula and not isinstance(t, PropertyTarget):
            assert parse(c.formula, t.namespace)
            read += 1
    assert read > 200
    assert parse("b3 = sin(r3)^2 + cbrt(r6) - atan2(r9, Tx)", NS)[0].rhs == \
        sp.sin(r3) ** 2 + RealCbrt(r6) - sp.atan2(r9, Tx)


@pytest.mark.parametrize("text, message, at", [
    ("b3 = (r3).__class__", "attribute access ('.')", "(r3)"),
    ("b3 = r3[0]", "subscripts", "r3[0]"),
    ("b3 = lambda: r3", "lambda", "lambda"),
    ("b3 = [r3, r6]", "a list outside Matrix", "["),
    ("b3 = [r3 for r3 in Tx]", "comprehensions", "["),
    ('b3 = sin("r3")', "strings", '"r3"'),
    ("b3 = __import__(r3)", "'__import__' is not a function", "__import__"),
    ("b3 = Tx(r3)", "'Tx' is not a function", "Tx("),
    ("b3 = sin(**r3)", "takes no keyword arguments", "r3)"),
    ("b3 = r3 if r6 else r9", "if/else", "r3 if"),
    ("b3 = r3 // r6", "operator not in the plain syntax", "// r6"),
    ("b3 = r3 == r6", "'==' is a comparison", "== r6"),
    ("b3 == r3", "'==' is a comparison", "== r3"),
    ("b3 = r3 < r6", "comparisons", "< r6"),
    ("b3 = 0x10", "'0x10' not in the plain syntax", "0x10"),
    ("b3 = sin", "'sin' is a function", "sin"),
    ("b3 = sin(r3, r6)", "sin() takes 1 argument, not 2", "sin("),
    ("b3 = {r3}", "braces", "{"),
    ("b3 = r3 = r6", "more than one '='", "= r6"),
    ("b3 = r3; 2 = r6", "a definition after ';' is 'name = expression'", "2 ="),
])
def test_only_the_plain_syntax_is_admitted(text, message, at):
    exc = error(text)
    assert message in str(exc) and exc.position == text.index(at)


@pytest.mark.parametrize("text, at", [
    ("b3 = -(r3*Tx + * r9)", "* r9"),  # was the space before '*'
    ("b3 = r3*(Zc))", "))"),  # was past the end
    ("b3 = [r6)]", ")]"),  # was at '6'
    ("b3 = r3 +", None),  # incomplete: right after the last character
])
def test_error_markers_sit_under_the_offending_character(text, at):
    exc = error(text)
    assert exc.position == (text.index(at) + (1 if at == "))" else 0) if at else len(text))
    line = str(exc).splitlines()
    assert line[-1].index("^") - 2 == exc.position and line[-2] == "  " + text


def test_typographic_characters_read_as_ascii():
    ascii_ = parse("b3 = -(r3*Tx + r6*Ty + r9*Tz + Zc) + a1'*k'^2 - r3^2/r6", NS)
    typographic = parse("b3 = −(r3×Tx + r6·Ty + r9*Tz + Zc) + a1′*k′² − r3²/r6", NS)
    assert typographic == ascii_
    assert parse("b3 = r3⁻¹ + r6¹²", NS)[0].rhs == 1 / r3 + r6 ** 12
    assert parse("b3 = k″ + k‴", Namespace(symbols("b_3 k'' k'''")))[0].rhs == sum(symbols("k'' k'''"))


@pytest.mark.parametrize("text, char", [
    ("θ = 1", "θ"), ("b3 = r3 + ｂ3", "ｂ"), ("b3 = r3\u00a0+ r6", "\u00a0"), ("b3 = r3 − r6 ≠ 0", "≠"),
    ("b3 = r3\x00", "\x00"), ("b3 = r3²⁻¹", "⁻"),
])
def test_any_other_non_ascii_character_is_an_error_at_its_column(text, char):
    assert error(text).position == text.index(char)


def test_a_wide_character_keeps_the_marker_aligned():
    lines = str(error("b3 = 中 + r3")).splitlines()
    assert lines[-1] == "       ^" and lines[-2] == "  b3 = 中 + r3"  # the pad is the column count of the line


def test_latex_only_for_text_with_a_command():
    exc = error("b3 = r3 \\, Tx")  # a stray \, in a plain formula: an error at the backslash, not LaTeX
    assert "backslash" in str(exc) and exc.position == 8
    assert parse(r"b_3 = - \left(r_3 T_x + r_6 T_y + r_9 T_z + Z_c\right)", NS) == parse(B3, NS)


def test_latex_errors_carry_positions_and_names():
    exc = error(r"b_3 = \frac{r_3}{")
    assert exc.position == len(r"b_3 = \frac{r_3}{") and "LaTeX parser" in str(exc)
    exc = error(r"b_3 = \alpha")
    assert "unknown name 'alpha'" in str(exc) and exc.position == 6
    assert "does not parse as a whole" in str(error(r"b_3 = \sin(r_3) +* T_x"))  # the parser alone stops at +
    assert "Integral" in str(error(r"b_3 = \int r_3 dx"))
    assert "limit 'exponent'" in str(error(r"b_3 = 10^{10^{10}} \cdot r_3"))


def test_a_bare_expression_only_where_the_claim_is_one():
    assert "needs '='" in str(error("b3", bare=False))
    assert parse("b3", NS, bare=True) == [sp.Eq(b3, 0)]


@pytest.mark.parametrize("text, limit", [
    ("b3 = 10^(10^10)", "exponent"),
    ("b3 = 2^(10^8)", "exponent"),
    ("b3 = r3^(10^10)", "exponent"),
    (f"b3 = r3^{MAX_EXPONENT + 1}", "exponent"),
    (f"b3 = r3^(1/{MAX_EXPONENT + 1})", "exponent"),
    (f"b3 = (r3^{MAX_EXPONENT})^2", "exponent"),
    (f"b3 = r3^{MAX_EXPONENT} * r3", "exponent"),
    (f"b3 = 10^{MAX_DIGITS - 1} * 10^{MAX_DIGITS - 1}", "digits"),
    (f"b3 = 10^{MAX_DIGITS}", "digits"),
    ("b3 = 1" + "0" * MAX_LITERAL_DIGITS, "literal"),
    ("b3 = " + "-" * (MAX_DEPTH + 1) + "r3", "depth"),
    ("b3 = " + "-" * 3000 + "r3", "depth"),
    ("b3 = Matrix([" + "-1," * (MAX_NODES // 2) + "])", "nodes"),
    ("b3 = " + " " * MAX_LENGTH + "r3", "length"),
])
def test_limits_end_quickly_naming_the_limit(text, limit):
    t = time.perf_counter()
    assert f"limit '{limit}'" in str(error(text))
    assert time.perf_counter() - t < 2


def test_within_the_limits_a_formula_is_read_exactly():
    assert parse(f"b3 = r3^{MAX_EXPONENT} + 2^{MAX_EXPONENT}", NS)[0].rhs == r3 ** MAX_EXPONENT + 2 ** MAX_EXPONENT
    assert parse(f"b3 = 10^{MAX_DIGITS - 1}", NS)[0].rhs == 10 ** (MAX_DIGITS - 1)
    assert parse("b3 = 0.059*r3 + 1e-3", NS)[0].rhs == sp.Float("0.059") * r3 + sp.Float("1e-3")


@pytest.mark.parametrize("formula, limit", [
    ("b3 = 10^(10^10)", "limit 'exponent'"), ("b3 = 2^(10^8)", "limit 'exponent'"),
    ("b3 = r3^(10^10)", "limit 'exponent'"), ("b3 = exp(exp(exp(exp(r3*100))))", "limit 'memory'"),
])
def test_the_issues_hangs_and_crashes_are_usage_errors(capsys, formula, limit):
    t = time.perf_counter()
    rc, out, err = check(capsys, "lzk.def.b3", formula, "--budget", "30")
    assert rc == 2 and limit in err and "Traceback" not in err and "internal error" not in err
    assert time.perf_counter() - t < 30


def test_the_budget_bounds_a_check(capsys):
    slow = "b3 = exp(exp(exp(r3*30)))"  # within the limits, but each value needs ~e^(e^15) bits: minutes
    assert check(capsys, "lzk.def.b3", B3)[0] == 0  # the claims loaded (the budget does not time that)
    t = time.perf_counter()
    rc, out, err = check(capsys, "lzk.def.b3", slow, "--budget", "0.5")
    assert rc == 2 and out == "" and "budget of 0.5 s" in err and "limit 'budget'" in err
    assert time.perf_counter() - t < 4
    rc, out, err = check(capsys, "lzk.def.b3", B3, "--budget", "100")
    assert rc == 0 and out.splitlines()[0].endswith(": confirmed")


@pytest.mark.parametrize("args", [["check", "lzk.def.b3", B3, "--budget", "0"], ["check", "lzk.def.b3", B3, "--budget", "x"],
                                  ["audit", "-j", "0"], ["audit", "-j", "-3"], ["audit", "-j", "two"]])
def test_bad_numbers_on_the_command_line(capsys, args):
    with pytest.raises(SystemExit) as info:
        main(args)
    assert info.value.code == 2 and "Traceback" not in capsys.readouterr().err


@pytest.mark.parametrize("formula, message", [
    ("b3", "needs '='"), ("b3 == r3", "'=='"), ("θ = 1", "U+03B8"), ("b3 = r3 \\, Tx", "backslash"),
    (r"b_3 = \alpha", "unknown name 'alpha'"), ("b3 = −(r3*Tx + r6*Ty + r9*Tz + Zc) + (", "never closed"),
])
def test_user_errors_of_the_issue_exit_2(capsys, formula, message):
    rc, out, err = check(capsys, "lzk.def.b3", formula)
    assert rc == 2 and message in err and "Traceback" not in err


def test_a_pasted_unicode_minus_is_read(capsys):
    rc, out, err = check(capsys, "lzk.def.b3", B3.replace("-", "−"))
    assert rc == 0 and out.splitlines()[0].endswith(": confirmed")


@pytest.fixture
def no_audit(monkeypatch):
    import eqaudit.run

    def audit(*args):
        raise AssertionError("the audit started before --out was checked")
    monkeypatch.setattr(eqaudit.run, "audit", audit)


def test_out_is_checked_before_the_audit(tmp_path, capsys, no_audit):
    a_file = tmp_path / "file"
    a_file.write_text("x")
    for out in (a_file, a_file / "report", Path("/proc/1/eqaudit-report")):
        assert main(["audit", EXAMPLE, "--out", str(out), "-q"]) == 2
        err = capsys.readouterr().err
        assert f"--out {out}: cannot write the report there" in err and "Traceback" not in err


def test_codegen_out_that_cannot_hold_files(tmp_path, capsys):
    a_file = tmp_path / "file"
    a_file.write_text("x")
    for out in (a_file, a_file / "generated"):
        assert main(["codegen", "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert f"--out {out}: cannot write the solvers there" in err and "internal error" not in err
    assert a_file.read_text() == "x"


def test_an_unreadable_claim_is_reported_counted_and_fails_strict(tmp_path, monkeypatch, capsys):
    """A claim whose transcription cannot be read stays in the report with verdict error (it used to vanish)."""
    import dataclasses

    import eqaudit.cli
    from eqaudit.registry import load_module
    good, typo = load_module(EXAMPLE)
    broken = dataclasses.replace(typo, id="demo.broken", formula="c^2 = a^2 + * b^2")
    monkeypatch.setattr(eqaudit.cli, "_claims", lambda modules: [good, broken])
    args = ["audit", "--out", str(tmp_path), "--no-cache", "-q", "-j", "1"]
    assert main(args) == 0
    assert main([*args, "--strict"]) == 1
    capsys.readouterr()
    doc = json.loads((tmp_path / "audit.json").read_text())
    assert [c["id"] for c in doc["claims"]] == ["demo.pythagoras", "demo.broken"]
    assert doc["counts"]["error"] == 1 and doc["counts"]["confirmed"] == 1
    assert doc["claims"][1]["verdict"] == "error"
    assert doc["claims"][1]["summary"] == "Cannot read the formula: syntax error (column 13)."


def test_a_users_formula_has_the_shape_of_the_claim(capsys):
    assert "names a number, not a matrix" in str(error("b3 = r3 + x; x = Matrix([r3, r6])"))
    rc, out, err = check(capsys, "lzk.def.b3", "b3 = Matrix([r3, r6])")
    assert rc == 2 and "the claim is a scalar equation; this formula is a 2×1 matrix equation" in err


@pytest.mark.parametrize("text", ["b3 = 1/0", "b3 = r3/0 + 1", "b3 = 0^-1", "b3 = log(0)", r"b_3 = \frac{r_3}{0}",
                                  r"b_3 = \infty"])
def test_an_infinite_value_is_an_error(text):
    assert "infinite or undefined" in str(error(text))


@pytest.mark.parametrize("text", ["b3 = sqrt(-1)", "b3 = log(-25577, 1019)", "b3 = (-4)^(1/2) + r3", r"b_3 = \sqrt{-4}"])
def test_a_constant_that_is_not_real_is_an_error(text):
    assert "not real" in str(error(text))  # found by the fuzz: the imaginary unit was an internal error


def test_latex_pi_is_the_constant():
    assert parse(r"b_3 = \pi r_3", NS) == [sp.Eq(b3, sp.pi * r3)]


def test_a_long_sum_is_not_deep():
    terms = ["r3", "-r6*Tx", "r9/Ty", "Tz^2"] * 300  # 1200 terms: one level of the depth limit, not 1200
    assert parse("b3 = " + " + ".join(terms), NS)[0].rhs == 300 * (r3 - r6 * Tx + r9 / Ty + Tz ** 2)


def test_a_budget_swallowed_by_a_finaliser_is_raised_again_and_not_reported(monkeypatch):
    """Where Python cannot raise the alarm (a __del__), it is not reported; the repeated alarm ends the work."""
    import gc
    import sys

    from eqaudit.run import BudgetExceeded, time_limit
    reported = []
    monkeypatch.setattr(sys, "unraisablehook", reported.append)

    class Slow:
        def __del__(self):
            t = time.perf_counter()
            while time.perf_counter() - t < 0.3:  # the first alarm fires in here and is swallowed
                pass

    with pytest.raises(BudgetExceeded):
        with time_limit(0.1):
            Slow()
            gc.collect()
            time.sleep(5)
    assert reported == [] and sys.unraisablehook == reported.append


def test_a_power_of_the_real_cube_root_prints(capsys):
    assert sp.latex(RealCbrt(r3) ** 2) == r"\left(\sqrt[3]{r_{3}}\right)^{2}"  # found by the fuzz: was a TypeError
    rc, out, err = check(capsys, "lzk.def.b3", "b3 = cbrt(r3)^2")
    assert rc == 0 and "discrepancy" in out.splitlines()[0]


def test_the_fast_latex_parse_is_sympys_parse():
    """SLL prediction first (eqaudit.formula._two_stage), SymPy's LL parse where SLL does not read
    the whole text: the same trees as ``parse_latex`` for every claim whose print is parsed."""
    from sympy.parsing.latex import parse_latex

    from eqaudit.formula import _two_stage
    from eqaudit.registry import builtin_claims
    texts = [c.latex for c in builtin_claims() if c.latex and c.try_latex_parser]
    texts += [r"Z_k' = k' Z_k", r"x = a +* b", r"\frac{a}{b} c = d", r"a_{1} \cdot b'_{2}"]
    fast = 0
    for text in texts:
        first = _two_stage(text)
        fast += first is not None
        try:
            full = parse_latex(text)
        except Exception:
            assert first is None  # SymPy's parser refuses it: so does the first stage
            continue
        assert first is None or first == full, text
    assert fast > len(texts) // 2  # the first stage decides most of them
