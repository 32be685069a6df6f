"""`eqaudit extract`: numbered displays and stated results of the seeds and of a .tex source."""
from __future__ import annotations

from pathlib import Path

from eqaudit.cli import main
from eqaudit.extract import extract, transcribe
from eqaudit.registry import load_module
from eqaudit.verdict import judge

SEEDS = Path(__file__).resolve().parents[1] / "claims" / "seeds"
LZK = SEEDS / "000_12f33fbe4c2ed754.txt"
TH = SEEDS / "001_0e42c9827a20e409.txt"

TEX = r"""\documentclass{article}
\begin{document}
\section{Model}
The law of cosines:
\begin{equation}
c^2 = a^2 + b^2 - 2 a b \cos\theta \label{eq:cos}
\end{equation}
\begin{align}
x &= \frac{a}{b} \\
y &= a b \nonumber \\
z &= a + b \tag{7a}
\end{align}
\begin{equation*} w = 1 \end{equation*}
\begin{theorem}[Pythagoras] If $\theta = \pi/2$ then $c^2 = a^2 + b^2$. \end{theorem}
\end{document}
"""


def test_every_numbered_display_of_the_turntable_paper():
    items = extract(LZK, transcriptions=False)
    labels = [i.label for i in items if i.kind == "equation"]
    assert sorted(labels, key=lambda s: int(s.strip("()"))) == [f"({k})" for k in range(1, 35)]
    eq18 = next(i for i in items if i.label == "(18)")
    assert eq18.lines == (211, 222) and eq18.latex.startswith(r"[c_{1}(a_{2}b_{3} + a_{3}b_{2})")
    assert [(i.label, i.lines[0]) for i in items if i.kind == "statement"] == [("Assumption 1", 85), ("Theorem 2.1", 103)]


def test_the_series_is_split_where_the_numbering_restarts():
    items = extract(TH, transcriptions=False)
    assert sorted({i.part for i in items}) == [0, 1, 2]
    statements = {(i.part, i.label) for i in items if i.kind == "statement"}
    assert statements == {(1, "Theorem I"), (1, "Theorem II"), (1, "Theorem III"), (2, "Lemma I"), (2, "Lemma II")}
    part2 = min(i.lines[0] for i in items if i.part == 1)
    assert 420 < part2 < 480  # after Part I's references, before Part II's first display


def test_tex_numbering_tags_and_theorems(tmp_path):
    p = tmp_path / "paper.tex"
    p.write_text(TEX)
    items = extract(p)
    assert [(i.kind, i.label, i.lines[0]) for i in items] == [
        ("equation", "(1)", 6), ("equation", "(2)", 9), ("equation", "(7a)", 11), ("statement", "Theorem 1", 14)]
    assert items[0].latex == r"c^2 = a^2 + b^2 - 2 a b \cos\theta" and items[0].section == "Model"
    assert items[1].transcription == "x = a/b"


def test_transcription_where_the_parser_copes():
    assert transcribe(r"x = \tan\frac{\theta}{2}") == "x = tan(theta/2)"
    assert transcribe(r"z_1 a_3 - c_3 = z_2 b_3 - c_3") == "a3*z1 - c3 = b3*z2 - c3"
    assert transcribe(r"R = \begin{bmatrix} 1 \end{bmatrix}") is None
    assert transcribe(r"P = R^T(Z_k E - T)") is None  # a transpose, not a power


def test_write_stubs_that_audit_as_unverifiable(tmp_path, capsys):
    p = tmp_path / "paper.tex"
    p.write_text(TEX)
    module = tmp_path / "paper_claims.py"
    assert main(["extract", str(p), "--write", str(module)]) == 0
    claims = load_module(str(module))
    assert [c.id for c in claims] == ["paper_claims.eq1", "paper_claims.eq2", "paper_claims.eq7a",
                                      "paper_claims.theorem1"]
    assert claims[0].latex == r"c^2 = a^2 + b^2 - 2 a b \cos\theta" and claims[0].seed_lines == (6, 6)
    assert {judge(c).verdict for c in claims} == {"unverifiable"}
    assert main(["extract", str(p), "--write", str(module)]) == 2


def test_printed_listing(capsys):
    assert main(["extract", str(LZK)]) == 0
    out = capsys.readouterr().out
    assert "(19)" in out and r"printed:     x = \sqrt[3]{" in out
    assert out.rstrip().endswith("34 numbered displays (14 transcribed by the LaTeX parser), 2 stated results")


def test_missing_file_is_a_usage_error(capsys):
    assert main(["extract", "no/such/paper.txt"]) == 2
    assert "no such file" in capsys.readouterr().err
