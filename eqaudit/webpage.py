"""``report/index.html``: the audit as one self-contained web page.

Findings first (one card per root cause with its claims), then one card per claim (anchor: the
claim id) with the printed and the derived formula side by side as MathML, the sub-expressions
where they differ marked (from the MathML trees, :mod:`eqaudit.mathml`), each repair as a
before/after with the edited term marked, the counterexample in the claim's own symbols (the
model's parameters below), the hypotheses, the transcription note and the quoted seed passage.
No network access when opened (styles and script inline, a Content-Security-Policy forbids
any fetch); the filters need JavaScript and are hidden without it.  Like the other reports it is
a pure function of the results.
"""
from __future__ import annotations

import hashlib
import html
import json
import re
from collections import Counter
from importlib import resources
from pathlib import Path

from . import mathml
from .mathml import Converter
from .result import CX_LABELS, VERDICTS, Result
from .unicodemath import latex_to_unicode

CAUSE_LABEL = {"misprint": "misprint", "transcription": "transcription", "error": "error in the paper",
               "hidden_assumption": "hidden assumption", "inherited": "inherited"}
VERDICT_LABEL = {"confirmed": "confirmed", "confirmed_numerically": "confirmed numerically",
                 "confirmed_up_to": "confirmed up to", "discrepancy": "discrepancy", "unverifiable": "unverifiable",
                 "error": "cannot be read"}
_ASSET = Path(__file__).with_name("webpage_assets")
_MARKED = ("discrepancy", "confirmed_up_to")  # verdicts whose formulas are diffed
LINE = 55  # a display formula wider than this many characters (half a card) is broken into lines


def _e(text) -> str:
    return html.escape(str(text), quote=True)


def paper(claim_id: str) -> str:
    """The paper a claim belongs to: the first part of its id (``lzk``, ``th1``)."""
    return claim_id.split(".", 1)[0]


class _Page:
    """The HTML of the page's parts (cards, formulas, prose with math) through one converter."""

    def __init__(self, conv: Converter):
        self.conv = conv

    # -- formulas -------------------------------------------------------------------------
    def inline(self, text: str) -> str:
        """Prose with inline ``$…$`` math, escaped, the math as inline MathML."""
        out, last = [], 0
        for m in mathml.INLINE.finditer(text):
            out.append(_e(text[last:m.start()]))
            x = m.group(1)
            out.append(self.conv.html(x, display=False) if self.conv.converts(x) else f"<code>{_e(x)}</code>")
            last = m.end()
        out.append(_e(text[last:]))
        return "".join(out)

    def block(self, tree) -> str:
        return "".join(mathml.to_html(line) for line in mathml.break_lines(tree, LINE))

    def formula(self, latex: str, tree, what: str) -> str:
        """A display formula (``tree`` if marked), or the text quoted (prose) or verbatim (no MathML)."""
        if not latex:
            return '<p class="none">—</p>'
        if mathml.is_prose(latex):
            return f'<blockquote class="prose">{self.inline(latex)}</blockquote>'
        if not self.conv.converts(latex):
            return (f'<pre class="verbatim">{_e(latex)}</pre><p class="note">The {what} LaTeX does not convert '
                    "to MathML (latex2mathml rejects it); shown verbatim.</p>")
        if tree is None and not self.conv.wide(latex, LINE):
            return f'<div class="formula">{self.conv.html(latex)}</div>'
        return f'<div class="formula">{self.block(tree if tree is not None else self.conv.tree(latex))}</div>'

    def trees(self, r: Result):
        """(printed, published, derived) trees of a discrepancy (None otherwise) with the places
        they differ marked: the tree diff of transcription and derivation where it is local, and in
        the printed formula the same subtrees, or the term the first repair edits."""
        if r.verdict not in _MARKED:
            return None, None, None
        printed, published, derived = (self.conv.tree(s) if s and not mathml.is_prose(s) else None
                                       for s in (r.printed, r.published, r.derived))
        if published is None or derived is None:
            return printed, published, derived
        in_pub, in_der = mathml.diff(published, derived)
        local = not (mathml.marks_most(published, in_pub) or mathml.marks_most(derived, in_der))
        if local:
            mathml.mark(in_pub)
            mathml.mark(in_der)
        edit = _edit(r.repairs[0]) if r.repairs else None
        term = self.conv.tree(edit[0], display=False) if edit else None
        if printed is not None and r.printed == r.published:
            printed = published
        elif printed is not None and term is not None and mathml.find_term(printed, term) is not None:
            mathml.mark_run(mathml.find_term(printed, term))
        elif printed is not None and local:
            mathml.mark_like(printed, in_pub, published)
        return printed, published, derived

    # -- one repair as before/after -------------------------------------------------------
    def repair(self, text: str, published_latex: str) -> str:
        edit = _edit(text)
        before = after = None
        if edit is not None and published_latex and not mathml.is_prose(published_latex):
            old, new = edit
            before, after = self.conv.tree(published_latex), self.conv.tree(published_latex)
            term = self.conv.tree(old, display=False)
            where_b = mathml.find_term(before, term) if (before is not None and term is not None) else None
            if where_b is None:
                before = after = None
            else:
                mathml.mark_run(where_b)
                where_a = mathml.find_term(after, term)
                mathml.replace_term(after, where_a, None if new is None else self.conv.tree(new, display=False))
        out = f'<li><p>{self.inline(text)}</p>'
        if before is not None:
            out += ('<div class="beforeafter"><div><h5>before</h5>' + self.block(before) + "</div>"
                    '<div><h5>after</h5>' + self.block(after) + "</div></div>")
        return out + "</li>"

    # -- a claim card ---------------------------------------------------------------------
    def card(self, r: Result, seeds: dict[str, list[str]]) -> str:
        printed, published, derived = self.trees(r)
        badge = f'<span class="badge v-{r.verdict}">{_e(VERDICT_LABEL.get(r.verdict, r.verdict))}'
        badge += (f" ({_e(r.up_to)})" if r.up_to else "") + "</span>"
        if r.cause:
            badge += f' <span class="badge c-{r.cause}">{_e(CAUSE_LABEL.get(r.cause, r.cause))}</span>'
        if r.finding:
            badge += f' <a class="finding-link" href="#finding-{_e(r.finding)}">finding {_e(r.finding)}</a>'
        attrs = (f'id="{_e(r.id)}" class="card claim" data-paper="{_e(paper(r.id))}" data-section="{_e(r.section)}" '
                 f'data-verdict="{_e(r.verdict)}" data-cause="{_e(r.cause)}"')
        out = [f"<article {attrs}>",
               f'<header><h4><a href="#{_e(r.id)}">{_e(latex_to_unicode(r.equation))}</a></h4>'
               f'<code class="cid">{_e(r.id)}</code>'
               f' <span class="section">{_e(r.section)}</span> {badge}</header>',
               f'<p class="summary">{self.inline(r.summary)}</p>',
               '<div class="sides"><section><h5>printed</h5>' + self.formula(r.printed, printed, "printed") +
               "</section><section><h5>derived from the model</h5>" + self.formula(r.derived, derived, "derived") +
               "</section></div>"]
        if r.verdict in _MARKED and r.published and r.published != r.printed and not mathml.is_prose(r.published):
            out.append('<details><summary>as transcribed (what the engine reads)</summary>' +
                       self.formula(r.published, published, "transcribed") + "</details>")
        if r.repairs:
            out.append('<h5>repair</h5><ul class="repairs">' +
                       "".join(self.repair(t, r.published) for t in r.repairs) + "</ul>")
        elif r.repairs_tried:
            out.append(f'<p class="repairs-none">None of {r.repairs_tried} single edits repairs it.</p>')
        if r.counterexample:
            out.append(self.counterexample(r.counterexample))
        out.append(self.facts(r))
        for reading in r.readings:
            verdict = _e(reading.get("verdict", ""))
            out.append(f'<p class="reading">reading <b>{_e(reading.get("name", ""))}</b>: '
                       f'<span class="badge v-{verdict}">{verdict}</span> {self.inline(reading.get("summary", ""))}</p>')
        out.append(self.seed(r, seeds))
        out.append("</article>")
        return "\n".join(out)

    def symbol(self, name: str) -> str:
        """A counterexample's coordinate: inline math when it is a symbol's name, else plain words."""
        if not mathml.is_symbol(name):
            return _e(name)
        m = re.fullmatch(r"([A-Za-z]+?)(\d+)('*)", name)  # plain names (r8, a1') get their index as a subscript
        return self.inline("$" + (f"{m.group(1)}{m.group(3)}_{{{m.group(2)}}}" if m else name) + "$")

    def counterexample(self, cx: dict) -> str:
        """The claim's symbols and both values as tables, the model's parameters and the standing
        assumptions the point satisfies below them."""
        out = ['<div class="cx"><h5>counterexample</h5>']
        if cx.get("symbols"):
            out.append('<table class="cx-symbols"><caption>the claim\'s symbols</caption>' + "".join(
                f"<tr><th>{self.symbol(k)}</th><td>{_e(v)}</td></tr>" for k, v in cx["symbols"].items()) + "</table>")
        vals = [(CX_LABELS.get(k, k), cx[k]) for k in ("model", "published", "left", "right", "coefficient", "note")
                if k in cx]
        if vals:
            out.append('<table class="cx-values">' + "".join(
                f"<tr><th>{_e(k)}</th><td>{self.inline(str(v))}</td></tr>" for k, v in vals) + "</table>")
        if cx.get("point"):
            out.append('<p class="cx-model">model parameters: ' + ", ".join(
                f'<span>{self.symbol(k)} = {_e(v)}</span>' for k, v in cx["point"].items()) + "</p>")
        if cx.get("assumptions"):
            a = cx["assumptions"]
            out.append('<p class="assumptions">satisfies: ' +
                       "; ".join(self.inline(str(x)) for x in (a if isinstance(a, list) else [a])) + "</p>")
        return "".join(out) + "</div>"

    def facts(self, r: Result) -> str:
        rows = []
        if r.hypotheses:
            rows.append(("hypotheses", "<ul>" + "".join(f"<li>{self.inline(h)}</li>" for h in r.hypotheses) + "</ul>"))
        if r.proof:
            rows.append(("symbolic proof", self.inline(r.proof)))
        if r.points:
            rows.append(("numeric check", f"{r.points} random admissible points, {r.digits} digits agree required"))
        if r.transcription:
            rows.append(("transcription", self.inline(r.transcription)))
        if r.inherited_from:
            rows.append(("inherited from", f'<a href="#{_e(r.inherited_from)}">{_e(r.inherited_from)}</a>'))
        if r.latex_parser:
            rows.append(("SymPy LaTeX parser", self.inline(r.latex_parser)))
        rows += [("note", self.inline(n)) for n in r.notes]
        if not rows:
            return ""
        return '<dl class="facts">' + "".join(f"<dt>{k}</dt><dd>{v}</dd>" for k, v in rows) + "</dl>"

    def seed(self, r: Result, seeds: dict[str, list[str]]) -> str:
        lines = _quote(r, seeds)
        if not lines:
            return ""
        first, last = r.seed_lines[0], r.seed_lines[-1]
        quoted = "\n".join(f'<span class="ln">{n}</span>{_e(text)}' for n, text in lines)
        where = f"line {first}" if first == last else f"lines {first}–{last}"
        return (f'<figure class="seed"><figcaption>seed <code>{_e(r.source)}</code>, {where}</figcaption>'
                f"<pre>{quoted}</pre></figure>")

    # -- the findings ---------------------------------------------------------------------
    def finding(self, f: dict, by_id: dict[str, Result]) -> str:
        claims = "".join(
            f'<li><a href="#{_e(c)}"><code>{_e(c)}</code></a> '
            f'{_e(latex_to_unicode(by_id[c].equation)) if c in by_id else ""}</li>'
            for c in f.get("claims", []))
        cause = f.get("cause", "")
        extra = (f'<p class="assumption">unstated assumption: {self.inline(f["assumption"])}</p>'
                 if f.get("assumption") else "")
        return (f'<article id="finding-{_e(f["id"])}" class="card finding" data-paper="{_e(paper(f["id"]))}" '
                f'data-cause="{_e(cause)}"><header><h4>{_e(f["id"])}</h4> '
                f'<span class="badge c-{_e(cause)}">{_e(CAUSE_LABEL.get(cause, cause))}</span> '
                f'<span class="n">{len(f.get("claims", []))} claim(s)</span></header>'
                f'<div><p class="summary">{self.inline(f.get("summary", ""))}</p>{extra}</div>'
                f'<ul class="claims">{claims}</ul></article>')


def _edit(text: str) -> tuple[str, str | None] | None:
    """(edited term, new term or None for a deletion) in LaTeX, from a repair's description."""
    rules = [
        (r"replace \$[^$]+\$ by \$[^$]+\$", lambda a, b: b),
        (r"multiply \$[^$]+\$ by \$[^$]+\$", lambda a, b: f"{_group(a)} {b}"),
        (r"divide \$[^$]+\$ by \$[^$]+\$", lambda a, b: _fraction(a, b)),
        (r"flip the sign of the term \$[^$]+\$", lambda a: a[2:] if a.startswith("- ") else f"- {a}"),
        (r"drop the term \$[^$]+\$", lambda a: None),
    ]
    for pattern, new in rules:
        m = re.search(pattern, text)
        if m:
            args = re.findall(r"\$([^$]+)\$", m.group(0))
            return args[0], new(*args)
    return None


def _group(latex: str) -> str:
    body = latex[2:] if latex.startswith("- ") else latex
    return latex if not re.search(r"[+-]", body) else f"\\left({latex}\\right)"


def _fraction(a: str, b: str) -> str:
    return f"- \\frac{{{a[2:]}}}{{{b}}}" if a.startswith("- ") else f"\\frac{{{a}}}{{{b}}}"


def _seeds(results: list[Result]) -> dict[str, list[str]]:
    out = {}
    folder = resources.files("eqaudit.claims").joinpath("seeds")
    for src in sorted({r.source for r in results if r.seed_lines}):
        try:
            out[src] = folder.joinpath(src).read_text(encoding="utf-8").splitlines()
        except (OSError, FileNotFoundError):
            pass
    return out


def _hash(data) -> str:
    return hashlib.sha256(json.dumps(data, ensure_ascii=False, sort_keys=True).encode()).hexdigest()


def _quote(r: Result, seeds: dict[str, list[str]]) -> list[tuple[int, str]]:
    """The seed lines ``r.seed_lines`` names, as (line number, text)."""
    lines = seeds.get(r.source)
    if not r.seed_lines or not lines:
        return []
    first, last = r.seed_lines[0], r.seed_lines[-1]
    return [(n, lines[n - 1]) for n in range(first, min(last, len(lines)) + 1)]


def _options(name: str, values: list[str], label=lambda v: v) -> str:
    opts = "".join(f'<option value="{_e(v)}">{_e(label(v))}</option>' for v in values)
    return f'<label>{name} <select data-filter="{name}"><option value="">all</option>{opts}</select></label>'


def formulas(r: Result) -> list[str]:
    """The LaTeX strings of ``r`` that the page shows as MathML (the printed, the derived, and the
    published transcription where the two are diffed)."""
    return [x for x in (r.printed, r.derived, r.published if r.verdict in _MARKED else "")
            if x and not mathml.is_prose(x)]


def to_html(results: list[Result], findings: list[dict], conv: Converter, jobs: int = 1) -> str:
    """The page (``jobs`` processes convert the formulas the memo does not hold yet)."""
    page = _Page(conv)
    seeds = _seeds(results)
    keys = {r.id: _hash([repr(r), _quote(r, seeds)]) for r in results}  # repr: every field, cheaply
    conv.prefetch([x for r in results if keys[r.id] not in conv.fragments for x in formulas(r)], jobs)
    by_id = {r.id: r for r in results}
    verdicts, causes = Counter(r.verdict for r in results), Counter(f.get("cause", "") for f in findings)
    head = ", ".join(f'<span class="badge c-{k}">{n} {_e(CAUSE_LABEL.get(k, k))}</span>'
                     for k, n in causes.items() if n)
    vhead = ", ".join(f'<span class="badge v-{v}">{verdicts[v]} {_e(VERDICT_LABEL[v])}</span>'
                      for v in VERDICTS if verdicts[v])
    filters = ('<form id="filters" hidden>' +
               _options("paper", sorted({paper(r.id) for r in results})) +
               _options("section", list(dict.fromkeys(r.section for r in results))) +
               _options("verdict", [v for v in VERDICTS if verdicts[v]], lambda v: VERDICT_LABEL[v]) +
               _options("cause", [c for c in CAUSE_LABEL if any(r.cause == c for r in results)],
                        lambda c: CAUSE_LABEL[c]) +
               ' <output id="shown"></output></form>')
    body = [f"<header class=\"top\"><h1>eqaudit report</h1>"
            f'<p class="counts"><b>{len(findings)} finding(s)</b>' + (f": {head}" if head else "") + "</p>"
            f'<p class="counts"><b>{len(results)} claims</b>: {vhead}</p>{filters}</header>',
            '<main><section id="findings"><h2>Findings</h2>']
    body += [conv.fragment(_hash([f, [by_id[c].equation for c in f.get("claims", []) if c in by_id]]),
                           lambda: page.finding(f, by_id)) for f in findings]
    if not findings:
        body.append('<p class="none">No discrepancy, so no finding.</p>')
    body.append('</section><section id="claims"><h2>Claims</h2>')
    current = None
    for r in results:
        if (paper(r.id), r.section) != current:
            if current is not None:
                body.append("</section>")
            current = (paper(r.id), r.section)
            body.append(f'<section class="group" data-paper="{_e(current[0])}"><h3><code>{_e(current[0])}</code> '
                        f"{_e(r.section)}</h3>")
        body.append(conv.fragment(keys[r.id], lambda: page.card(r, seeds)))
    if current is not None:
        body.append("</section>")
    body.append("</section></main>")
    css = (_ASSET / "report.css").read_text(encoding="utf-8")
    js = (_ASSET / "report.js").read_text(encoding="utf-8")
    csp = "default-src 'none'; style-src 'unsafe-inline'; script-src 'unsafe-inline'"
    return ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f'<meta http-equiv="Content-Security-Policy" content="{csp}">'
            '<meta name="viewport" content="width=device-width, initial-scale=1">'
            f"<title>eqaudit report</title><style>{css}</style></head><body>\n" + "\n".join(body) +
            f"\n<script>{js}</script></body></html>\n")
