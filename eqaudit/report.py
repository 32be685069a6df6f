"""Report writers: ``index.html`` (the web page, :mod:`eqaudit.webpage`), ``audit.md`` (for
GitHub) and ``audit.json`` (for tools).

All are pure functions of the results: no timings, dates or versions, so the same inputs give
the same bytes.  In audit.md prose is never inside math, math uses GitHub's ``$`…`$`` and
```` ```math ```` forms, and every formula is a display block.
"""
from __future__ import annotations

import json
import re
from collections import Counter
from pathlib import Path

from .mathml import is_prose, is_symbol
from .result import CX_LABELS, VERDICTS, Result

BADGE = {"confirmed": "✅ confirmed", "confirmed_numerically": "🔢 confirmed numerically",
         "confirmed_up_to": "≈ confirmed up to", "discrepancy": "❌ discrepancy", "unverifiable": "❔ unverifiable",
         "error": "⚠️ cannot be read"}


def counts(results: list[Result]) -> dict[str, int]:
    c = Counter(r.verdict for r in results)
    return {v: c.get(v, 0) for v in VERDICTS}


def to_json(results: list[Result], findings: list[dict] = ()) -> str:
    from .findings import counts_by_cause
    doc = {"format": "eqaudit-report/2", "counts": counts(results), "counts_by_cause": counts_by_cause(list(findings)),
           "findings": list(findings), "claims": [r.to_json() for r in results]}
    return json.dumps(doc, indent=2, ensure_ascii=False, sort_keys=False) + "\n"


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


INLINE_MAX = 80  # a longer formula in prose becomes a display block (in a table cell: a pointer to one)


def md_text(text: str, cell: bool = False) -> str:
    """Prose with inline ``$…$`` math in GitHub's ``$`…`$`` form (backticks keep ``_``, ``*`` literal);
    a formula longer than :data:`INLINE_MAX` as a display block, or in a table ``cell`` as a pointer."""
    def math(m):
        latex = m.group(1).strip()
        if len(latex) <= INLINE_MAX and "\\\\" not in latex:
            return f"$`{latex}`$"
        return "(the formula in the claim's section)" if cell else f"\n\n```math\n{latex}\n```\n\n"
    return re.sub(r"\$([^$]+)\$", math, text)


def _md_symbol(name: str) -> str:
    """A counterexample's coordinate: math when it is a symbol's name, else plain words."""
    return f"$`{name}`$" if is_symbol(name) else name


def md_formula(latex: str) -> list[str]:
    """A formula as a GitHub ```` ```math ```` display block; prose as a quotation, never as math."""
    if is_prose(latex):
        return ["> " + md_text(latex).replace("\n", " ")]
    return ["```math", latex.strip(), "```"]


def to_markdown(results: list[Result], findings: list[dict] = ()) -> str:
    from .webpage import CAUSE_LABEL
    out = ["# eqaudit report", ""]
    c = counts(results)
    causes = Counter(f["cause"] for f in findings)
    out.append(f"**{len(findings)} finding(s)**" + (": " if causes else ".") +
               ", ".join(f"{n} {CAUSE_LABEL.get(k, k)}" for k, n in causes.items()) + ("." if causes else ""))
    out.append("")
    out.append(f"**{len(results)} claims**: " +
               ", ".join(f"{n} {v.replace('_', ' ')}" for v, n in c.items() if n) + ".")
    if findings:
        out += ["", "## Findings", ""]
        for f in findings:
            links = ", ".join(f"[`{cid}`](#{_anchor(cid)})" for cid in f["claims"])
            out.append(f"- **{f['id']}** ({CAUSE_LABEL.get(f['cause'], f['cause'])}): "
                       f"{md_text(f['summary'], cell=True)} Claims: {links}")
    out += ["", "## Claims", "", "| claim | printed as | verdict | summary |", "|---|---|---|---|"]
    for r in results:
        out.append(f"| [`{r.id}`](#{_anchor(r.id)}) | {_cell(r.equation)} | {BADGE[r.verdict]} | "
                   f"{_cell(md_text(r.summary, cell=True))} |")
    for src in sorted({r.source for r in results}):
        out += ["", f"## {src}"]
        section = None
        for r in (r for r in results if r.source == src):
            if r.section != section:
                section = r.section
                out += ["", f"### {section}"]
            out += _claim_md(r)
    return "\n".join(out) + "\n"


def _anchor(claim_id: str) -> str:
    return "claim-" + "".join(ch if ch.isalnum() else "-" for ch in claim_id)


def _claim_md(r: Result) -> list[str]:
    out = ["", f'<a id="{_anchor(r.id)}"></a>', f"#### `{r.id}` {r.equation} — {BADGE[r.verdict]}" +
           (f" {r.up_to}" if r.up_to else ""), "", md_text(r.summary)]
    transcribed = r.published if r.published != r.printed else ""
    for title, latex in (("printed", r.printed), ("published (as transcribed)", transcribed), ("derived", r.derived)):
        if latex:
            out += ["", f"**{title}**", ""] + md_formula(latex)
    cx = r.counterexample
    if cx:
        out += ["", "**counterexample**", ""]
        if cx.get("symbols"):
            out += ["| symbol | value |", "|---|---|"]
            out += [f"| {_md_symbol(k)} | {_cell(str(v))} |" for k, v in cx["symbols"].items()]
            out.append("")
        if cx.get("point"):
            out.append("model parameters: " + ", ".join(f"{_md_symbol(k)} = {v}" for k, v in cx["point"].items()))
        if cx.get("assumptions"):
            a = cx["assumptions"]
            out.append("")
            out.append("satisfies: " + "; ".join(md_text(str(x)) for x in (a if isinstance(a, list) else [a])))
    rows = []
    if r.hypotheses:
        rows.append(("hypotheses", "; ".join(r.hypotheses)))
    if r.proof:
        rows.append(("symbolic proof", r.proof))
    if r.points:
        rows.append(("numeric check", f"{r.points} random admissible points, {r.digits} digits agree required"))
    if r.latex_parser:
        rows.append(("SymPy LaTeX parser", r.latex_parser))
    if r.transcription:
        rows.append(("transcription", r.transcription))
    if r.inherited_from:
        rows.append(("inherited from", f"[`{r.inherited_from}`](#{_anchor(r.inherited_from)})"))
    if cx:
        rows += [(CX_LABELS.get(k, k), str(cx[k])) for k in ("coefficient", "model", "published", "left", "right", "note")
                 if k in cx]
    if r.repairs_tried:
        none = f"none of {r.repairs_tried} single edits repairs it"
        rows.append(("repairs", "; ".join(r.repairs) if r.repairs else none))
    rows += [("reading " + x.get("name", ""), f"{x.get('verdict', '')}: {x.get('summary', '')}") for x in r.readings]
    rows += [("note", n) for n in r.notes]
    if rows:
        out += ["", "| | |", "|---|---|"] + [f"| {k} | {_cell(md_text(v, cell=True))} |" for k, v in rows]
    return out


def write(results: list[Result], folder: Path, findings: list[dict] = (), memo: bool = True,
          formulas: dict | None = None) -> tuple[Path, Path]:
    folder.mkdir(parents=True, exist_ok=True)
    md, js = folder / "audit.md", folder / "audit.json"
    md.write_text(to_markdown(results, findings), encoding="utf-8")
    js.write_text(to_json(results, findings), encoding="utf-8")
    write_html(results, folder, findings, memo, formulas)
    return md, js


def prepare(result: Result) -> dict:
    """The MathML of the formulas the web page shows for ``result`` (the audit's workers run this
    as they finish a claim, so the page's conversions happen in parallel with the judging)."""
    from .mathml import Converter
    from .webpage import formulas
    return Converter(None).converted(formulas(result))


def write_html(results: list[Result], folder: Path, findings: list[dict] = (), memo: bool = True,
               formulas: dict | None = None) -> Path:
    """``folder/index.html``; with ``memo`` the MathML conversions are kept next to the result cache;
    ``formulas`` are conversions done already (by :func:`prepare`)."""
    from .cache import ResultCache
    from .mathml import Converter
    from .webpage import to_html
    conv = Converter(ResultCache(Converter.memo_name()).folder if memo else None)
    if formulas:
        conv.memo.update(formulas)
        conv.dirty.add("formulas")
    page = folder / "index.html"
    from .run import default_jobs
    page.write_text(to_html(results, list(findings), conv, default_jobs()), encoding="utf-8")
    conv.save()
    return page
