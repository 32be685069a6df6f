"""report/index.html as written by ``eqaudit audit``, opened from disk in headless Chromium.

Needs Debian's ``chromium`` (``.ci/run`` installs it); without it these tests fail, they are
never skipped.
"""
from __future__ import annotations

import json
import os

import pytest

from eqaudit.cli import main
from eqaudit_chromium import CHROMIUM, Browser, shoot

MARK_BACKGROUND = "rgb(255, 226, 122)"  # --mark in eqaudit/webpage_assets/report.css


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    assert main(["audit", "-q", "--out", str(out)]) == 0
    return out, json.loads((out / "audit.json").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def page(report):
    assert os.access(CHROMIUM, os.X_OK), f"{CHROMIUM} is missing: apt-get install chromium (.ci/run does)"
    out, _ = report
    with Browser() as b:
        b.url = (out / "index.html").as_uri()
        b.open(b.url)
        yield b


def test_no_request_leaves_the_file(page):
    urls = [e["params"]["request"]["url"] for e in page.events if e["method"] == "Network.requestWillBeSent"]
    assert urls == [page.url]
    assert not [e for e in page.events if e["method"] == "Network.loadingFailed"]


def test_every_claim_card_and_finding_is_present(page, report):
    _, doc = report
    ids = [c["id"] for c in doc["claims"]]
    found = page.js(f"""{json.dumps(ids)}.filter(id => {{ const e = document.getElementById(id);
                        return e && e.matches("article.claim"); }}).length""")
    assert found == len(ids) == page.js('document.querySelectorAll("article.claim").length') > 0
    assert page.js('document.querySelectorAll("article.finding").length') == len(doc["findings"]) > 0
    assert page.js('document.querySelector("#findings").compareDocumentPosition(document.querySelector("#claims"))'
                   ) & 4  # the findings come first


def test_every_formula_renders_as_mathml(page):
    page.js('document.querySelectorAll("details").forEach(d => d.open = true)')
    stats = page.js("""(() => { const m = Array.from(document.querySelectorAll("math"));
        return {n: m.length, mathml: m.filter(e => e instanceof MathMLElement).length,
                errors: document.querySelectorAll("merror").length,
                empty: m.filter(e => { const r = e.getBoundingClientRect(); return !(r.width > 0 && r.height > 0); })
                        .map(e => e.closest("article") && e.closest("article").id)}; })()""")
    assert stats["n"] > 1000 and stats["mathml"] == stats["n"]
    assert stats["errors"] == 0 and stats["empty"] == []
    # whatever latex2mathml rejects is shown verbatim with a note, never dropped
    assert page.js('document.querySelectorAll("pre.verbatim").length') == page.js(
        'Array.from(document.querySelectorAll("pre.verbatim + p.note")).length')


def test_b3_card_marks_r8_printed_r9_derived(page, tmp_path):
    marks = page.js("""(() => { const c = document.getElementById("lzk.def.b3");
        const sides = c.querySelectorAll(".sides > section, .beforeafter > div");
        return Array.from(sides).map(s => Array.from(s.querySelectorAll(".eq-diff")).map(e => {
            const r = e.getBoundingClientRect();
            return [e.textContent, r.width > 0 && r.height > 0, getComputedStyle(e).backgroundColor]; })); })()""")
    assert marks == [[["r8", True, MARK_BACKGROUND]], [["r9", True, MARK_BACKGROUND]],
                     [["r8", True, MARK_BACKGROUND]], [["r9", True, MARK_BACKGROUND]]]
    symbols = page.js("""Array.from(document.querySelectorAll('#lzk\\\\.def\\\\.b3 table.cx-symbols th'))
                         .map(e => e.textContent)""")
    assert "r8" in symbols and "b3" in symbols
    for png in shoot(page, tmp_path):
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000


def test_a_filter_hides_what_it_should(page, report):
    _, doc = report

    def choose(**values):
        return page.js(f"""(() => {{ const v = {json.dumps(values)};
            document.querySelectorAll("select[data-filter]").forEach(s => {{
                s.value = v[s.dataset.filter] || ""; s.dispatchEvent(new Event("change")); }});
            const shown = Array.from(document.querySelectorAll("article.claim")).filter(e => e.offsetParent !== null);
            return shown.map(e => [e.id, e.dataset.verdict]); }})()""")

    shown = choose(verdict="discrepancy")
    assert len(shown) == doc["counts"]["discrepancy"] and {v for _, v in shown} == {"discrepancy"}
    shown = choose(paper="lzk", verdict="confirmed")
    want = [c["id"] for c in doc["claims"] if c["id"].startswith("lzk.") and c["verdict"] == "confirmed"]
    assert [i for i, _ in shown] == want
    assert page.js('document.getElementById("th1.eq14").offsetParent') is None
    assert len(choose()) == len(doc["claims"])


def test_without_javascript_filters_are_hidden_and_all_cards_shown(report):
    out, doc = report
    with Browser() as b:
        b.call("Emulation.setScriptExecutionDisabled", session=True, value=True)
        b.open((out / "index.html").as_uri())
        assert b.js('getComputedStyle(document.getElementById("filters")).display') == "none"
        assert b.js('Array.from(document.querySelectorAll("article.claim")).filter(e => e.offsetParent).length'
                    ) == len(doc["claims"])
