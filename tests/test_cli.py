"""The eqaudit command: outputs, errors, exit codes, determinism."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from eqaudit.cli import main

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = str(ROOT / "examples" / "pythagoras.py")


def run(*args, env=None):
    """The command in a fresh interpreter: (exit status, stdout, stderr)."""
    p = subprocess.run([sys.executable, "-m", "eqaudit.cli", *args], capture_output=True, text=True,
                       env={**os.environ, **(env or {})}, cwd=ROOT)
    return p.returncode, p.stdout, p.stderr


def test_audit_user_module_writes_both_reports(tmp_path, capsys):
    assert main(["audit", EXAMPLE, "--out", str(tmp_path)]) == 0
    out, err = capsys.readouterr()
    assert "demo.typo" in out and "discrepancy" in out and "[2/2]" in err
    doc = json.loads((tmp_path / "audit.json").read_text())
    assert doc["counts"]["confirmed"] == 1 and doc["counts"]["discrepancy"] == 1
    claim = doc["claims"][1]
    for key in ("id", "source", "equation", "verdict", "published", "derived", "repairs", "summary"):
        assert key in claim
    assert claim["repairs"] == ["change the exponent of $b$ from 3 to 2"]
    assert "demo.typo" in (tmp_path / "audit.md").read_text()


def test_strict_fails_on_a_discrepancy(tmp_path):
    assert main(["audit", EXAMPLE, "--out", str(tmp_path), "--strict", "-q"]) == 1


def test_check_a_users_formula(capsys):
    assert main(["check", "demo.typo", "c^2 = a^2 + b^2", "--module", EXAMPLE]) == 0
    assert "confirmed" in capsys.readouterr().out


def test_check_reports_a_discrepancy_with_repair(capsys):
    assert main(["check", "lzk.def.b3", "b3 = -(r3*Tx + r6*Ty + r8*Tz + Zc)"]) == 0
    out = capsys.readouterr().out
    assert "discrepancy" in out and "repair: replace $r_{8}$ by $r_{9}$" in out and "counterexample" in out


def test_check_redirects_an_unverifiable_claim_to_its_target(capsys):
    assert main(["check", "lzk.ref5.eq29", "theta = -2*atan(x)"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("lzk.theta") and ": discrepancy" in out and "repair: flip the sign of" in out


def test_unparsable_formula_points_at_the_position(capsys):
    assert main(["check", "lzk.theta", "theta = 2*atan(x"]) == 2
    err = capsys.readouterr().err
    assert "syntax error" in err and "^" in err and "Traceback" not in err


def test_unknown_name_suggests_the_nearest(capsys):
    assert main(["check", "lzk.theorem2.1", "Zk = k*Zk"]) == 2
    assert "unknown name 'k'; did you mean k'" in capsys.readouterr().err


def test_unknown_claim_lists_the_nearest_ids(capsys):
    assert main(["check", "lzk.thm", "x = 1"]) == 2
    assert "nearest: lzk.theta" in capsys.readouterr().err


def test_missing_module_is_a_usage_error(capsys):
    assert main(["audit", "no/such/module.py"]) == 2
    assert "no such file" in capsys.readouterr().err


def test_module_without_claims(tmp_path, capsys):
    bad = tmp_path / "empty.py"
    bad.write_text("x = 1\n")
    assert main(["audit", str(bad)]) == 2
    assert "must define CLAIMS" in capsys.readouterr().err


def test_module_with_a_syntax_error(tmp_path, capsys):
    bad = tmp_path / "broken.py"
    bad.write_text("CLAIMS = [\n")
    assert main(["audit", str(bad)]) == 2
    assert "syntax error" in capsys.readouterr().err


def test_bad_option_is_a_usage_error():
    code, _, err = run("audit", "--no-such-option")
    assert code == 2 and "usage:" in err and "Traceback" not in err


def test_check_a_statement_without_formula_target(capsys):
    assert main(["check", "lzk.theorem2.1.hyp2", "x = 1"]) == 2
    assert "statement, not a formula" in capsys.readouterr().err


def test_cached_run_gives_the_same_report(tmp_path):
    env = {"EQAUDIT_CACHE": str(tmp_path / "cache")}
    first = run("audit", "-q", "--only", "lzk.def", "--out", str(tmp_path / "a"), env=env)
    second = run("audit", "-q", "--only", "lzk.def", "--out", str(tmp_path / "b"), env=env)
    assert first[0] == second[0] == 0 and "from the cache" in second[1] and "from the cache" not in first[1]
    assert (tmp_path / "a" / "audit.json").read_bytes() == (tmp_path / "b" / "audit.json").read_bytes()


@pytest.mark.parametrize("only", [("lzk.def",), ("lzk.def", "th1.eq1")])  # one unit per claim; one per paper
def test_parallel_and_serial_audits_agree(tmp_path, only):
    selection = [x for prefix in only for x in ("--only", prefix)]
    for jobs in ("1", "2"):
        assert run("audit", "-q", "--no-cache", "-j", jobs, *selection, "--out", str(tmp_path / jobs))[0] == 0
    assert (tmp_path / "1" / "audit.md").read_bytes() == (tmp_path / "2" / "audit.md").read_bytes()


def test_report_is_byte_identical_across_processes(tmp_path):
    outs = []
    for seed in ("1", "2"):
        folder = tmp_path / seed
        code, _, _ = run("audit", "-q", "--no-cache", "--only", "lzk.", "--out", str(folder), env={"PYTHONHASHSEED": seed})
        assert code == 0
        outs.append(((folder / "audit.md").read_bytes(), (folder / "audit.json").read_bytes()))
    assert outs[0] == outs[1]


@pytest.mark.parametrize("command", [["list"], ["show", "lzk.eq18"]])
def test_list_and_show(capsys, command):
    assert main(command) == 0
    out = capsys.readouterr().out
    assert "lzk.eq18" in out or "(18)" in out
