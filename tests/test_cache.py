"""The result cache is always right: its key covers every source a verdict depends on, and it trusts no entry
that is not a result of the claim it is stored under (issue 11)."""
from __future__ import annotations

import dataclasses
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from eqaudit import cache as cache_mod
from eqaudit.cache import ResultCache, loaded_sources, source_hash, validate
from eqaudit.cli import main
from eqaudit.result import Result

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "pythagoras.py"


def result(claim_id: str = "demo.x", **kw) -> Result:
    base = dict(id=claim_id, source="s", equation="(1)", section="S", verdict="confirmed", published="p",
                printed="p", derived="d", summary="Agrees.", points=24, digits=35, repairs=["r"],
                counterexample={"point": {"c": "1"}}, seed_lines=[3, 4], readings=[{"name": "n"}])
    return Result(**{**base, **kw})


def result_folders(cache: Path) -> list[Path]:
    """The folders of result entries (one per source hash; other parts of eqaudit keep their own beside them)."""
    return [p for p in cache.iterdir() if re.fullmatch("[0-9a-f]{32}", p.name)]


def test_a_valid_entry_is_used():
    r = result()
    assert validate(json.loads(json.dumps(r.to_json())), "demo.x") == r


@pytest.mark.parametrize("field, value", [
    ("points", "24"), ("points", True), ("points", 2.5), ("summary", 3), ("summary", None), ("repairs", "r"),
    ("repairs", [1]), ("counterexample", []), ("up_to", 0), ("seed_lines", ["3"]), ("readings", ["n"]),
    ("verdict", "great"), ("id", "demo.y"),
])
def test_an_entry_of_the_wrong_shape_is_recomputed(field, value):
    entry = result().to_json()
    entry[field] = value
    assert validate(entry, "demo.x") is None


def test_every_result_field_type_is_checked():
    """Each declared type of Result is understood: a value of another type is refused for every field."""
    entry = result().to_json()
    for f in dataclasses.fields(Result):
        for wrong in (object(), 1.5, [object()]):
            assert validate({**entry, f.name: wrong}, "demo.x") is None, f.name
    assert validate({k: v for k, v in entry.items() if k != "notes"}, "demo.x") is None
    assert validate({**entry, "extra": 1}, "demo.x") is None
    assert validate([entry], "demo.x") is None


@pytest.mark.parametrize("content", [b'{"id": "demo.x", "verd', b"\x00\xff\xfe binary", b"[" * 100_000, b""])
def test_truncated_binary_or_deep_files_are_recomputed(tmp_path, content):
    c = ResultCache("k" * 32, str(tmp_path))
    c.put(result())
    assert c.get("demo.x") == result()
    c._path("demo.x").write_bytes(content)
    assert c.get("demo.x") is None


def test_another_claims_result_is_not_served(tmp_path, monkeypatch, capsys):
    """The issue's case: an entry holding another claim's result listed one claim twice and dropped the other."""
    monkeypatch.setenv("EQAUDIT_CACHE", str(tmp_path / "cache"))
    args = ["audit", str(EXAMPLE), "--out", str(tmp_path / "out"), "-q", "-j", "1"]
    assert main(args) == 0
    first = (tmp_path / "out" / "audit.json").read_text()
    entries = {json.loads(p.read_text())["id"]: p for f in result_folders(tmp_path / "cache") for p in f.glob("*.json")}
    assert set(entries) == {"demo.pythagoras", "demo.typo"}
    entries["demo.pythagoras"].write_text(entries["demo.typo"].read_text())
    assert main(args) == 0
    capsys.readouterr()
    assert (tmp_path / "out" / "audit.json").read_text() == first
    claims = json.loads(first)["claims"]
    assert [(c["id"], c["verdict"]) for c in claims] == [("demo.pythagoras", "confirmed"), ("demo.typo", "discrepancy")]


def test_the_key_covers_the_library_versions(monkeypatch):
    key = source_hash()
    real = cache_mod.metadata.version
    monkeypatch.setattr(cache_mod.metadata, "version", lambda name: "0.0" if name == "mpmath" else real(name))
    assert source_hash() != key


def test_loaded_sources_are_the_modules_outside_the_installed_libraries(tmp_path, monkeypatch):
    import json as stdlib_module

    import sympy

    import eqaudit.formula
    helper = tmp_path / "eqaudit_test_helper.py"
    helper.write_text("K = 1\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    __import__("eqaudit_test_helper")
    try:
        files = loaded_sources()
        assert helper.resolve() in files and Path(eqaudit.formula.__file__).resolve() in files
        assert Path(stdlib_module.__file__).resolve() not in files and Path(sympy.__file__).resolve() not in files
        key = source_hash()
        helper.write_text("K = 2\n")
        assert source_hash() != key
    finally:
        del sys.modules["eqaudit_test_helper"]


MODULE = '''"""Claims whose model lives in a helper module beside them."""
import sympy as sp

from eqaudit import Claim, Target
from model import SCENE, a, b, c

CLAIMS = [Claim(id="demo.helper", source="test", label="(1)", section="S", latex="c^2 = a^2 + b^2",
                formula="c^2 = a^2 + b^2", target=lambda: Target(derived=sp.Eq(c**2, a**2 + b**2), scene=SCENE))]
'''
MODEL = '''import random

from eqaudit import Scene, rational, symbols

SCALE = {scale}
a, b, c, t = symbols("a b c t")
SCENE = Scene("triangle", (c, t), {{c: c, t: t, a: SCALE * c * (1 - t**2) / (1 + t**2), b: c * 2 * t / (1 + t**2)}},
              lambda rng: {{c: rational(rng, 1, 5), t: rational(rng, 0.1, 2)}})
'''


def audit(folder: Path, *extra: str) -> str:
    """The verdict of demo.helper from a fresh ``eqaudit audit`` process (a fresh import of the helper)."""
    p = subprocess.run([sys.executable, "-m", "eqaudit.cli", "audit", str(folder / "claims.py"), "--out",
                        str(folder / "out"), "-q", "-j", "1", *extra], capture_output=True, text=True,
                       env={**os.environ, "EQAUDIT_CACHE": str(folder / "cache")})
    assert p.returncode == 0, p.stderr
    return json.loads((folder / "out" / "audit.json").read_text())["claims"][0]["verdict"]


def test_editing_a_helper_module_invalidates_the_cache(tmp_path):
    """The issue's stale cache: the claims module imports a helper; the helper's edit changes the model."""
    (tmp_path / "claims.py").write_text(MODULE)
    (tmp_path / "model.py").write_text(MODEL.format(scale=1))
    before = audit(tmp_path)
    assert before.startswith("confirmed")
    assert len(result_folders(tmp_path / "cache")) == 1
    (tmp_path / "model.py").write_text(MODEL.format(scale=2))  # the legs no longer make a right triangle
    assert audit(tmp_path) == "discrepancy" == audit(tmp_path, "--no-cache")
    assert len(result_folders(tmp_path / "cache")) == 2
