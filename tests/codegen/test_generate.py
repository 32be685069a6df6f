"""generated/ is a pure function of the derivations and templates, and compiles warning-free."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from eqaudit.codegen.bindings import CFLAGS, build
from eqaudit.codegen.generate import GENERATED, LIB, check, render


def test_committed_tree_is_up_to_date():
    assert check() == "", "generated/ is stale: run `eqaudit codegen`"


def test_regeneration_is_byte_identical_across_processes(tmp_path):
    """A fresh process (another hash seed) writes exactly the committed bytes."""
    env = dict(os.environ, PYTHONHASHSEED="12345")
    proc = subprocess.run([sys.executable, "-m", "eqaudit.cli", "codegen", "--out", str(tmp_path)],
                          capture_output=True, text=True, env=env)
    assert proc.returncode == 0, proc.stderr
    for name in render():
        assert (tmp_path / name).read_bytes() == (GENERATED / name).read_bytes(), name


def test_check_reports_drift(tmp_path):
    for name, text in render().items():
        (tmp_path / name).write_text(text)
    assert check(tmp_path) == ""
    c = tmp_path / f"{LIB}.c"
    c.write_text(c.read_text().replace("EQ_DEGENERATE_RTOL * scale", "0.0 * scale"))
    diff = check(tmp_path)
    assert "-        if (!(hypot(num, den) > 0.0 * scale))" in diff
    proc = subprocess.run([sys.executable, "-m", "eqaudit.cli", "codegen", "--check", "--out", str(tmp_path)],
                          capture_output=True, text=True)
    assert proc.returncode == 1 and "stale" in proc.stderr


def test_no_version_stamps_and_do_not_edit_banner():
    import time

    import sympy
    for name, text in render().items():
        assert "do not edit" in text.lower()[:400], name
        assert sympy.__version__ not in text and time.strftime("%Y-%m") not in text, name


def test_compiles_with_strict_flags_and_example_runs(tmp_path):
    lib = build(GENERATED, tmp_path)
    assert lib.exists() and set(CFLAGS) >= {"-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror"}
    proc = subprocess.run(["make", "-s", "-C", str(GENERATED), f"BUILD={tmp_path}", "run"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "rc = 1" in proc.stdout and not proc.stderr


def test_header_documents_every_error_code():
    h = render()[f"{LIB}.h"]
    for code in ("EQ_ERR_NONFINITE", "EQ_ERR_DEGENERATE", "EQ_ERR_NO_SOLUTION", "EQ_ERR_ARGUMENT"):
        assert f"#define {code}" in h
    assert "malloc" not in render()[f"{LIB}.c"]
