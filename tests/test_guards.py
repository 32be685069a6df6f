"""Load-time guard rails: each wiring mistake of a user's module is one clear message naming the fix."""
from __future__ import annotations

import textwrap


from eqaudit.cli import main
from eqaudit.guards import TAUTOLOGY_NOTE
from eqaudit.registry import load_module
from eqaudit.verdict import judge

HEAD = """
import sympy as sp
from eqaudit import Claim, Scene, Target, rational, symbols
a, b, c = symbols("a b c")
def draw(rng):
    return {a: rational(rng, 1, 2), b: rational(rng, 1, 2)}
"""
GOOD_SCENE = "SCENE = Scene('s', (a, b), {a: a, b: b, c: sp.sqrt(a**2 + b**2)}, draw)\n"


def module(tmp_path, body: str, scene: str = GOOD_SCENE):
    p = tmp_path / "mine.py"
    p.write_text(HEAD + scene + textwrap.dedent(body))
    return str(p)


def claim(target: str, formula: str = "c^2 = a^2 + b^2") -> str:
    return (f"CLAIMS = [Claim(id='m.c', source='x', label='(1)', section='s', latex='c^2=a^2+b^2', "
            f"formula={formula!r}, target={target})]\n")


def error_of(path, capsys) -> str:
    assert main(["list", path]) == 2
    return capsys.readouterr().err


def unreadable_of(path, tmp_path, capsys) -> str:
    """A formula that cannot be read: named at load time with its fix, then in the report as an `error` claim
    that counts (and fails `--strict`)."""
    import json
    out = tmp_path / "report"
    assert main(["audit", path, "--out", str(out), "-q", "--no-cache", "-j", "1", "--strict"]) == 1
    doc = json.loads((out / "audit.json").read_text())
    assert [c["verdict"] for c in doc["claims"]] == ["error"] and doc["counts"]["error"] == 1
    return capsys.readouterr().err


def test_scene_missing_a_parameter(tmp_path, capsys):
    path = module(tmp_path, claim("lambda: Target(derived=sp.Eq(c**2, a**2 + b**2), scene=SCENE)"),
                  scene="SCENE = Scene('s', (a, b), {c: sp.sqrt(a**2 + b**2)}, draw)\n")
    err = error_of(path, capsys)
    assert "miss the parameter(s) a, b" in err and "add {a: a, b: b}" in err and "Traceback" not in err


def test_target_that_is_not_a_function(tmp_path, capsys):
    path = module(tmp_path, claim("Target(derived=sp.Eq(c**2, a**2 + b**2), scene=SCENE)"))
    err = error_of(path, capsys)
    assert "target must be a function returning a Target, not a Target" in err and "lambda: Target(" in err


def test_unknown_name_names_the_claim_and_the_fix(tmp_path, capsys):
    path = module(tmp_path, claim("lambda: Target(derived=sp.Eq(c**2, a**2 + b**2), scene=SCENE)",
                                  formula="c^2 = a^2 + d^2"))
    err = unreadable_of(path, tmp_path, capsys)
    assert "claim m.c, its formula: unknown name 'd'" in err and "scene's values" in err


def test_tautology_rests_on_the_model(tmp_path, capsys):
    # the "derivation" is the transcription typed again: the symbolic step must not count
    path = module(tmp_path, claim("lambda: Target(derived=sp.Eq(c**2, a**2 + b**2), scene=SCENE)"))
    (c,) = load_module(path)
    assert "literally the transcription" in capsys.readouterr().err
    assert TAUTOLOGY_NOTE in c.notes and c.target().derived == []
    r = judge(c)
    assert r.verdict == "confirmed" and "forward model substituted" in r.proof


def test_tautology_cannot_confirm_a_wrong_model(tmp_path, capsys):
    wrong = "SCENE = Scene('s', (a, b), {a: a, b: b, c: a + b}, draw)\n"
    path = module(tmp_path, claim("lambda: Target(derived=sp.Eq(c**2, a**2 + b**2), scene=SCENE)"), scene=wrong)
    (c,) = load_module(path)
    assert judge(c).verdict == "discrepancy"


def test_helper_module_next_to_the_claims_is_importable(tmp_path):
    (tmp_path / "mymodel.py").write_text("def hyp(a, b):\n    return (a**2 + b**2)**0.5\n")
    path = module(tmp_path, "import mymodel\n" + claim(
        "lambda: Target(derived=sp.Eq(c, sp.sqrt(a**2 + b**2)), scene=SCENE)"))
    assert [c.id for c in load_module(path)] == ["m.c"]


def test_syntax_error_points_at_the_column(tmp_path, capsys):
    path = module(tmp_path, claim("lambda: Target(derived=sp.Eq(c**2, a**2 + b**2), scene=SCENE)",
                                  formula="c^2 = (a^2 + b^2"))
    err = unreadable_of(path, tmp_path, capsys)
    assert "claim m.c, its formula: syntax error" in err and "^" in err and "scene's values" not in err
