"""`eqaudit coverage`: per paper, the numbered equations and stated results without a claim."""
from __future__ import annotations

import textwrap

from eqaudit.cli import main
from eqaudit.coverage import builtin_papers, labels_of, measure, module_papers, statement_key


def test_label_forms():
    assert labels_of("(65)-(66)") == ["(65)", "(66)"]
    assert labels_of("(22), (23)") == ["(22)", "(23)"]
    assert labels_of("Theorem 2.1, hypothesis 3") == []
    assert statement_key("Theorem II, R") == {"theorem 2"} == statement_key("th2.theorem2.R".replace(".", " "))


def test_the_seeds_coverage_matches_their_claims():
    papers = {p.name: p for p in builtin_papers()}
    assert list(papers) == ["lzk", "th1", "th2", "th3"]
    assert [p.part for p in papers.values()] == [None, 0, 1, 2]
    for p in papers.values():
        cov = measure(p)
        named = {lab for c in p.claims for lab in labels_of(c.label)}
        in_text = {e.label for e in cov.equations}
        # every equation a claim names is either covered or reported as not found in the text
        assert set(cov.claimed) == named & in_text | {lab for lab in cov.claimed if lab not in named}
        assert set(cov.foreign) == named - in_text
        assert {e.label for e in cov.missing} == in_text - set(cov.claimed) - set(cov.definitions)
        for lab, ids in cov.claimed.items():
            assert all(lab in labels_of(next(c for c in p.claims if c.id == i).label) or
                       next(c for c in p.claims if c.id == i).seed_lines for i in ids)
    lzk = measure(papers["lzk"])
    assert len(lzk.equations) == 34 and not lzk.missing
    assert [s.label for s in lzk.missing_statements] == ["Assumption 1"]
    assert set(measure(papers["th2"]).stated) == {"Theorem I", "Theorem II", "Theorem III"}


def test_module_with_seed_and_definitions(tmp_path, capsys):
    (tmp_path / "paper.txt").write_text(textwrap.dedent("""\
        # 1 Triangles

        $$c^2 = a^2 + b^2 \\tag{1}$$

        where

        $$x = \\tan\\frac{\\theta}{2} \\tag{2}$$

        $$c^2 = a^2 + b^2 - 2ab\\cos\\theta \\tag{3}$$

        **Theorem 1** The angle opposite the longest side is the largest.
        """))
    (tmp_path / "mine.py").write_text(textwrap.dedent("""\
        import sympy as sp
        from eqaudit import Claim, Scene, Target, rational, symbols
        SEED = "paper.txt"
        DEFINITIONS = {"(2)": "introduces x"}
        a, b, c = symbols("a b c")
        SCENE = Scene("s", (a, b), {a: a, b: b, c: sp.sqrt(a**2 + b**2)},
                      lambda rng: {a: rational(rng, 1, 2), b: rational(rng, 1, 2)})
        CLAIMS = [Claim(id="tri.eq1", source="paper.txt", label="(1)", section="1", latex="c^2 = a^2 + b^2",
                        formula="c^2 = a^2 + b^2", target=lambda: Target(derived=sp.Eq(c, SCENE.values[c]), scene=SCENE))]
        """))
    (p,) = module_papers(str(tmp_path / "mine.py"))
    cov = measure(p)
    assert cov.claimed == {"(1)": ["tri.eq1"]} and cov.definitions == {"(2)": "introduces x"}
    assert [e.label for e in cov.missing] == ["(3)"] and [s.label for s in cov.missing_statements] == ["Theorem 1"]
    assert main(["coverage", str(tmp_path / "mine.py")]) == 0
    out = capsys.readouterr().out
    assert "3 in the text, 1 with a claim (1 claims name them), 1 marked as definitions, 1 without a claim" in out
    assert "without a claim: (3) (line 9)" in out and "without a claim: Theorem 1 (line 11)" in out


def test_cli_prints_every_paper(capsys):
    assert main(["coverage"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("lzk  (000_12f33fbe4c2ed754.txt")
    assert "numbered equations: 34 in the text, 34 with a claim" in out
    assert all(f"\n\n{name}  (001_0e42c9827a20e409.txt" in out for name in ("th1", "th2", "th3"))
