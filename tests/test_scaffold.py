"""`eqaudit new`: the module it writes audits cleanly and its own test pins the verdicts."""
from __future__ import annotations

import subprocess
import sys

from eqaudit.cli import main
from eqaudit.registry import load_module
from eqaudit.verdict import judge


def test_new_module_audits_at_once(tmp_path, capsys):
    assert main(["new", "smith2024", "--dir", str(tmp_path)]) == 0
    module = tmp_path / "smith2024.py"
    assert main(["audit", str(module), "--out", str(tmp_path / "report"), "-j", "1", "-q", "--no-cache"]) == 0
    out = capsys.readouterr().out
    assert "1 confirmed, 1 discrepancy" in out
    typo = judge(next(c for c in load_module(str(module)) if c.id == "smith2024.typo"))
    assert typo.repairs and "sign" in typo.repairs[0]


def test_the_written_test_passes(tmp_path):
    assert main(["new", "jones", "--dir", str(tmp_path)]) == 0
    p = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(tmp_path / "test_jones.py")],
                       capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "1 passed" in p.stdout


def test_bad_name_and_existing_files_are_usage_errors(tmp_path, capsys):
    assert main(["new", "2fast", "--dir", str(tmp_path)]) == 2
    assert "not a module name" in capsys.readouterr().err
    assert main(["new", "twice", "--dir", str(tmp_path)]) == 0
    assert main(["new", "twice", "--dir", str(tmp_path)]) == 2
    assert "--force" in capsys.readouterr().err
    assert main(["new", "twice", "--dir", str(tmp_path), "--force"]) == 0
