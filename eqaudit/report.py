"""Report writers: ``audit.md`` (side by side, for people) and ``audit.json`` (for tools).

Both are pure functions of the results: no timings, dates or versions, so the same
inputs give the same bytes.
"""
from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

from .result import VERDICTS, Result

BADGE = {"confirmed": "✅ confirmed", "confirmed_numerically": "🔢 confirmed numerically",
         "confirmed_up_to": "≈ confirmed up to", "discrepancy": "❌ discrepancy", "unverifiable": "❔ unverifiable"}


def counts(results: list[Result]) -> dict[str, int]:
    c = Counter(r.verdict for r in results)
    return {v: c.get(v, 0) for v in VERDICTS}


def to_json(results: list[Result]) -> str:
    doc = {"format": "eqaudit-report/1", "counts": counts(results), "claims": [r.to_json() for r in results]}
    return json.dumps(doc, indent=2, ensure_ascii=False, sort_keys=False) + "\n"


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def to_markdown(results: list[Result]) -> str:
    out = ["# eqaudit report", ""]
    c = counts(results)
    out.append(f"{len(results)} claims: " + ", ".join(f"{n} {v.replace('_', ' ')}" for v, n in c.items() if n) + ".")
    out += ["", "| claim | printed as | verdict | summary |", "|---|---|---|---|"]
    for r in results:
        out.append(f"| [`{r.id}`](#{_anchor(r.id)}) | {_cell(r.equation)} | {BADGE[r.verdict]} | {_cell(r.summary)} |")
    sources = sorted({r.source for r in results})
    for src in sources:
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
           (f" {r.up_to}" if r.up_to else ""), "", r.summary, ""]
    out += ["| | |", "|---|---|"]
    if r.printed:
        out.append(f"| printed (verbatim) | `{_cell(r.printed)}` |")
    if r.published and r.published != r.printed:
        out.append(f"| published (as transcribed) | ${_cell(r.published)}$ |")
    if r.derived:
        out.append(f"| derived | ${_cell(r.derived)}$ |")
    if r.hypotheses:
        out.append(f"| hypotheses | {_cell('; '.join(r.hypotheses))} |")
    if r.proof:
        out.append(f"| symbolic proof | {_cell(r.proof)} |")
    if r.points:
        out.append(f"| numeric check | {r.points} random admissible points, {r.digits} digits agree required |")
    if r.latex_parser:
        out.append(f"| SymPy LaTeX parser | {_cell(r.latex_parser)} |")
    if r.transcription:
        out.append(f"| transcription | {_cell(r.transcription)} |")
    if r.counterexample:
        cx = r.counterexample
        pt = ", ".join(f"{k} = {v}" for k, v in cx.get("point", {}).items())
        out.append(f"| counterexample | at {pt} |")
        for k in ("coefficient", "model", "published", "note"):
            if k in cx:
                out.append(f"| {k} value | {cx[k]} |" if k in ("model", "published") else f"| {k} | {_cell(str(cx[k]))} |")
    if r.repairs_tried:
        none = f"none of {r.repairs_tried} single edits repairs it"
        out.append(f"| repairs | {_cell('; '.join(r.repairs)) if r.repairs else none} |")
    for n in r.notes:
        out.append(f"| note | {_cell(n)} |")
    return out


def write(results: list[Result], folder: Path) -> tuple[Path, Path]:
    folder.mkdir(parents=True, exist_ok=True)
    md, js = folder / "audit.md", folder / "audit.json"
    md.write_text(to_markdown(results), encoding="utf-8")
    js.write_text(to_json(results), encoding="utf-8")
    return md, js
