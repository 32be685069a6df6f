"""generated/ is a pure function of the derivations and templates, and compiles warning-free."""
from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest
import sympy

from eqaudit.codegen.bindings import CFLAGS, build
from eqaudit.codegen.generate import GENERATED, LIB, render


@pytest.fixture(scope="module")
def rendered():
    return render()


def test_committed_tree_is_up_to_date(rendered):
    for name, text in rendered.items():
        assert (GENERATED / name).read_text() == text, f"generated/{name} is stale: run `eqaudit codegen`"


def test_check_in_a_fresh_process_reports_exactly_the_drift(rendered, tmp_path):
    """`eqaudit codegen --check` in another process (another hash seed) regenerates every file
    byte-identically: its diff against a copy with one edited line is that line and nothing else."""
    for name, text in rendered.items():
        (tmp_path / name).write_text(text)
    c = tmp_path / f"{LIB}.c"
    c.write_text(c.read_text().replace("EQ_DEGENERATE_RTOL * scale", "0.0 * scale"))
    env = dict(os.environ, PYTHONHASHSEED="12345")
    proc = subprocess.run([sys.executable, "-m", "eqaudit.cli", "codegen", "--check", "--out", str(tmp_path)],
                          capture_output=True, text=True, env=env)
    assert proc.returncode == 1 and "stale" in proc.stderr
    changed = [ln for ln in proc.stdout.splitlines() if ln[:1] in "+-" and ln[:3] not in ("+++", "---")]
    assert changed == ["-        if (!(hypot(num, den) > 0.0 * scale))",
                       "+        if (!(hypot(num, den) > EQ_DEGENERATE_RTOL * scale))"], proc.stdout


def test_no_version_stamps_and_do_not_edit_banner(rendered):
    for name, text in rendered.items():
        assert "do not edit" in text.lower()[:400], name
        assert sympy.__version__ not in text and time.strftime("%Y-%m") not in text, name


def test_compiles_with_strict_flags_and_example_runs(tmp_path):
    lib = build(GENERATED, tmp_path)
    assert lib.exists() and set(CFLAGS) >= {"-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror"}
    proc = subprocess.run(["make", "-s", "-C", str(GENERATED), f"BUILD={tmp_path}", "run"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "rc = 1" in proc.stdout and not proc.stderr


def test_header_documents_every_error_code_and_no_allocation(rendered):
    h = rendered[f"{LIB}.h"]
    for code in ("EQ_ERR_NONFINITE", "EQ_ERR_DEGENERATE", "EQ_ERR_NO_SOLUTION", "EQ_ERR_ARGUMENT"):
        assert f"#define {code}" in h
    src = rendered[f"{LIB}.c"]
    assert "alloc" not in src
    globals_ = [ln for ln in src.splitlines() if ln[:1].isalpha() and "(" not in ln and ln.rstrip().endswith(";")]
    assert globals_ == [], globals_      # file-scope variables (no function declarator)


@pytest.mark.parametrize("flag", ["-ffast-math", "-ffinite-math-only", "-fassociative-math"])
def test_refuses_to_compile_without_ieee_arithmetic(flag, tmp_path):
    """The NaN tests and error-free sums need IEEE 754 semantics: #error instead of silent wrong answers."""
    extra = ["-fno-signed-zeros", "-fno-trapping-math"] if flag == "-fassociative-math" else []
    proc = subprocess.run(["gcc", "-std=c99", "-O2", flag, *extra, "-c", str(GENERATED / f"{LIB}.c"),
                           "-o", str(tmp_path / "x.o")], capture_output=True, text=True)
    assert proc.returncode != 0 and "needs IEEE 754 arithmetic" in proc.stderr


def test_entry_points_are_restrict_qualified(rendered):
    """Arrays passed to one call must not overlap, and the prototypes say so (issue 12)."""
    header = rendered[f"{LIB}.h"]
    protos = [ln for ln in header.splitlines()
              if ln.startswith(("int eq_", "void eq_")) and "*" in ln and "eq_finite" not in ln]
    assert protos and all("EQ_RESTRICT" in ln for ln in protos)
    assert "must not overlap" in header
