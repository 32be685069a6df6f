"""Every code block of docs/writing-claims.md runs: the module it builds, its sessions, its commands."""
from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path


from eqaudit.cli import main

GUIDE = Path(__file__).resolve().parents[1] / "docs" / "writing-claims.md"
BLOCK = re.compile(r"^```(\w+)([^\n]*)\n(.*?)^```", re.MULTILINE | re.DOTALL)


def blocks() -> list[tuple[str, str, str]]:
    """(language, info, code) of every fenced block, in order."""
    return [(m.group(1), m.group(2).strip(), m.group(3)) for m in BLOCK.finditer(GUIDE.read_text())]


def test_every_block_is_of_a_kind_the_test_runs():
    kinds = {(lang, info.split("=")[0]) for lang, info, _ in blocks()}
    assert kinds <= {("python", ""), ("python", "session"), ("python", "file"), ("console", "")}
    assert sum(lang == "python" and not info for lang, info, _ in blocks()) >= 8


def test_the_guide_runs(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    all_blocks = blocks()
    (tmp_path / "mine.py").write_text("\n\n".join(code for lang, info, code in all_blocks if lang == "python" and not info))
    namespace: dict = {}
    for lang, info, code in all_blocks:
        if lang == "python" and info.startswith("file="):
            (tmp_path / info.removeprefix("file=")).write_text(code)
        elif lang == "python" and info == "session":
            exec(compile(code, f"{GUIDE.name} session", "exec"), namespace)
        elif lang == "console":
            for line in code.splitlines():
                if not line.startswith("$ "):
                    continue
                args = shlex.split(line[2:])
                if args[0] == "eqaudit":
                    assert main(args[1:]) == 0, line
                else:
                    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), *sys.path])}
                    p = subprocess.run([sys.executable, *args[1:]], capture_output=True, text=True, env=env)
                    assert p.returncode == 0, p.stdout + p.stderr
    out = capsys.readouterr()
    assert "the verdict rests on the model" not in out.err  # the guide's own targets are all derived
    assert "target must be a function returning a Target, not a Target" in out.err
    assert "rot.quaternion" in out.out and "unverifiable" in out.out


def test_readme_links_the_guide():
    readme = (GUIDE.parents[1] / "README.md").read_text()
    assert "docs/writing-claims.md" in readme
