"""The web page, audit.md for GitHub, and the terminal's Unicode: from real verdicts of the papers."""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections import Counter

import pytest

from eqaudit import mathml
from eqaudit.cli import WIDTH, _summary_table, main
from eqaudit.mathml import Converter
from eqaudit.report import INLINE_MAX, md_text, to_markdown
from eqaudit.result import VERDICTS
from eqaudit.unicodemath import latex_to_unicode, text_to_unicode
from eqaudit.webpage import to_html

# b3 (Li, Zang, Klette, Theorem 2.1), a statement in words, a matrix, long matrix formulas
SAMPLE = ["lzk.def.b3", "lzk.sensor", "lzk.sensor.xv1", "th2.theorem1.count", "th2.eq14"]


@pytest.fixture(scope="module")
def sample(results):
    return [results[i] for i in SAMPLE]


def _card(page: str, claim_id: str) -> ET.Element:
    m = re.search(rf'<article id="{re.escape(claim_id)}".*?</article>', page, re.S)
    assert m, claim_id
    return ET.fromstring(m.group(0).replace("&nbsp;", " "))


def _marked(el: ET.Element) -> list[str]:
    return ["".join(e.itertext()) for e in el.iter() if e.get("class") == mathml.MARK]


def test_tree_diff_marks_only_the_misprinted_index():
    conv = Converter()
    pub = conv.tree(r"b_{3} = - T_{x} r_{3} - T_{y} r_{6} - T_{z} r_{8} - Z_{c}")
    der = conv.tree(r"b_{3} = - T_{x} r_{3} - T_{y} r_{6} - T_{z} r_{9} - Z_{c}")
    a, b = mathml.diff(pub, der)
    assert ["".join(e.itertext()) for e in a] == ["r8"] and ["".join(e.itertext()) for e in b] == ["r9"]
    assert a[0].tag == "msub"                                    # the whole symbol r₈, not just its index
    printed = conv.tree(r"b_3 = b_3' = -(r_3T_x + r_6T_y + r_8T_z + Z_c)")
    assert mathml.mark_like(printed, a, pub) == 1 and _marked(printed) == ["r8"]


def test_tree_diff_aligns_an_inserted_term():
    conv = Converter()
    a, b = mathml.diff(conv.tree("x = a + b"), conv.tree("x = a + c^{2} + b"))
    assert a == [] and sorted("".join(e.itertext()) for e in b) == ["+", "c2"]


def test_b3_card_highlights_r8_printed_r9_derived_and_the_repair(sample, results):
    page = to_html(sample, [], Converter())
    card = _card(page, "lzk.def.b3")
    printed, derived = card.findall(".//div[@class='sides']/section")
    assert _marked(printed) == ["r8"] and _marked(derived) == ["r9"]
    before, after = card.findall(".//div[@class='beforeafter']/div")
    assert _marked(before) == ["r8"] and _marked(after) == ["r9"]
    assert "".join(after.itertext()).replace(" ", "").endswith("b3=−Txr3−Tyr6−Tzr9−Zc")
    assert results["lzk.def.b3"].repairs == ["replace $r_{8}$ by $r_{9}$"]


def test_cards_carry_anchor_filters_and_no_network(sample):
    page = to_html(sample, [], Converter())
    for r in sample:
        card = _card(page, r.id)
        assert card.get("data-verdict") == r.verdict and card.get("data-paper") == r.id.split(".")[0]
    assert "default-src 'none'" in page                       # the browser may fetch nothing
    assert not re.search(r"(src|href)=\"(https?:)?//", page)
    assert '<form id="filters" hidden>' in page                # without JavaScript the filters stay hidden


def test_prose_is_quoted_not_math_and_matrices_are_tables(sample):
    page = to_html(sample, [], Converter())
    words = _card(page, "th2.theorem1.count")
    assert words.find(".//math") is None and words.find(".//blockquote") is not None
    assert _card(page, "lzk.sensor").find(".//mtable") is not None


def test_long_formula_is_broken_into_lines():
    conv = Converter()
    terms = " + ".join(f"a_{{{i}}} x^{{{i}}}" for i in range(40))
    lines = mathml.break_lines(conv.tree(f"p = {terms}"), 90)
    assert len(lines) >= mathml.width(conv.tree(f"p = {terms}")) // 90 >= 2
    assert all(mathml.width(line) <= 100 for line in lines)
    text = "".join("".join(line.itertext()) for line in lines)
    assert text == "".join(conv.tree(f"p = {terms}").itertext())        # nothing lost, nothing added


def test_unconvertible_latex_is_shown_verbatim():
    conv = Converter()
    assert conv.tree(r"\frac{a}{") is None and not conv.converts(r"\frac{a}{")


def test_audit_md_has_no_prose_in_math_and_no_linebreak_inline(sample):
    md = to_markdown(sample, [{"id": "lzk.b3-index", "summary": "r_8 for r_9", "cause": "misprint",
                               "assumption": "", "claims": ["lzk.def.b3"]}])
    outside_blocks = re.sub(r"```math\n.*?\n```", "", md, flags=re.S)
    inline = re.findall(r"\$`(.*?)`\$", outside_blocks)
    assert inline and not any("\\\\" in x or mathml.is_prose(x) for x in inline)
    assert not re.search(r"(?<!`)\$(?!`)[^$\n]+(?<!`)\$(?!`)", outside_blocks)   # no bare $…$ left
    assert md.index("## Findings") < md.index("## Claims") and "1 misprint" in md
    assert all(len(x) <= INLINE_MAX for x in inline)
    blocks = re.findall(r"```math\n(.*?)\n```", md, flags=re.S)
    longest = max((x for r in sample for x in (r.printed, r.published, r.derived) if not mathml.is_prose(x)), key=len)
    assert len(longest) > 500 and longest.strip() in blocks      # the longest formula is a display block
    assert "1 consistent solution(s)" not in "".join(blocks)


def test_md_text_uses_githubs_inline_form():
    assert md_text("replace $r_{8}$ by $r_{9}$") == "replace $`r_{8}`$ by $`r_{9}`$"


def test_unicode_for_the_terminal():
    assert latex_to_unicode(r"b_{3} = - T_{x} r_{3} - T_{z} r_{9}") == "b₃ = - Tₓ r₃ - T_z r₉"
    assert latex_to_unicode(r"x_{v} = \frac{- c_{x} + d'_{x} x_{b}}{s_{x}}") == "xᵥ = (- cₓ + d'ₓ x_b)/sₓ"
    assert latex_to_unicode(r"\sqrt{a^{2} + \theta^{2}}") == "√(a² + θ²)"
    assert text_to_unicode("repair: replace $r_{8}$ by $r_{9}$.") == "repair: replace r₈ by r₉."


def test_summary_leads_with_findings_fits_100_columns(sample):
    findings = [{"id": "lzk.b3-index", "summary": "r_8 printed for $r_{9}$", "cause": "misprint",
                 "assumption": "", "claims": ["lzk.def.b3"]}]
    text = _summary_table(sample, findings)
    lines = text.splitlines()
    by_verdict = Counter(r.verdict for r in sample)
    assert lines[0] == "1 findings: 1 misprint"
    assert lines[1] == f"{len(sample)} claims: " + ", ".join(f"{by_verdict[v]} {v}" for v in VERDICTS if by_verdict[v])
    assert "r₉" in lines[2] and "lzk.def.b3" in lines[3]
    assert all(len(line) <= WIDTH for line in lines) and "$" not in text
    at = next(i for i, line in enumerate(lines) if line.startswith("lzk.def.b3 "))
    column = lines[at].index("Disagrees")
    assert lines[at + 1][:column].isspace() and "replace r₈ by r₉" in lines[at] + lines[at + 1]


def test_version_and_list_columns(capsys):
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0 and re.fullmatch(r"eqaudit \d+\.\d+\.\d+\n", capsys.readouterr().out)
    assert main(["list"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert all(len(line) <= WIDTH for line in lines)
    row = next(line for line in lines if line.startswith("lzk.sensor "))
    assert re.fullmatch(r"lzk\.sensor +Section 2, display 1 {2,}2 Orthogonal Coordinates", row)


@pytest.mark.parametrize("query, hint", [
    ("lzk.def.b9", "by prefix: lzk.def.b1, lzk.def.b2, lzk.def.b3"),
    ("lzk.deff.b3", "nearest: lzk.def.b3"),
    ("zzz", "claim ids start with lzk., th1., th2., th3."),
])
def test_unknown_id_names_the_nearest(query, hint, capsys):
    assert main(["show", query]) == 2
    assert hint in capsys.readouterr().err
