"""Findings: one per root cause, however many discrepancies it explains.

A claim names its root cause with ``Claim(finding=Finding(...))``, or inherits it from the
earlier wrong claim it follows from (``inherited_from``); a discrepancy that names neither is
a finding of its own (a ``misprint`` when an edit repairs it, else an ``error``).  Counts by
cause keep the papers' errors apart from the garbles of the seed text.
"""
from __future__ import annotations

from collections import Counter

from .claim import CAUSES, Claim, Finding
from .result import Result


def _root(result: Result, by_id: dict[str, Result], claims: dict[str, Claim]) -> str:
    """The finding id of a discrepancy: its own, or (through ``inherited_from``) its source's."""
    seen, r = set(), result
    while r.inherited_from and r.inherited_from in by_id and r.inherited_from not in seen:
        seen.add(r.id)
        c = claims.get(r.id)
        if c is not None and c.finding is not None:
            return c.finding.id
        r = by_id[r.inherited_from]
    c = claims.get(r.id)
    return c.finding.id if c is not None and c.finding is not None else r.id


def collect(results: list[Result], claims: list[Claim]) -> list[dict]:
    """The findings behind the discrepancies of ``results``, in the order their first claim appears.

    Each is ``{"id", "summary", "cause", "assumption", "claims"}``.  Sets ``finding`` on every
    discrepancy result to the id of its root cause.
    """
    by_id = {r.id: r for r in results}
    claim_of = {c.id: c for c in claims}
    declared: dict[str, Finding] = {c.finding.id: c.finding for c in claims if c.finding is not None}
    out: dict[str, dict] = {}
    for r in results:
        if r.verdict != "discrepancy":
            continue
        fid = _root(r, by_id, claim_of)
        r.finding = fid
        if fid not in out:
            f = declared.get(fid)
            out[fid] = {"id": fid, "summary": f.summary if f else r.summary,
                        "cause": f.cause if f else r.cause, "assumption": f.assumption if f else "", "claims": []}
        out[fid]["claims"].append(r.id)
    return list(out.values())


def counts_by_cause(findings: list[dict]) -> dict[str, int]:
    """Findings per cause, every cause listed."""
    c = Counter(f["cause"] for f in findings)
    return {k: c.get(k, 0) for k in CAUSES}


def markdown_table(findings: list[dict]) -> str:
    """The findings as the README's Markdown table (one row per root cause, its claims listed)."""
    rows = ["| finding | cause | claims | what is wrong |", "|---|---|---|---|"]
    for f in findings:
        what = f["summary"] + (f" (unstated: {f['assumption']})" if f["assumption"] else "")
        claims = ", ".join(f"`{c}`" for c in f["claims"])
        rows.append(f"| `{f['id']}` | {f['cause'].replace('_', ' ')} | {claims} | {what.replace('|', '∣')} |")
    return "\n".join(rows) + "\n"


def main(argv: list[str] | None = None) -> int:
    """``python -m eqaudit.findings [report/audit.json]``: print the findings table of a report."""
    import json
    import sys
    from pathlib import Path
    path = Path((argv if argv is not None else sys.argv[1:] or ["report/audit.json"])[0])
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        print(f"eqaudit.findings: cannot read {path}: {exc}", file=sys.stderr)
        return 2
    print(markdown_table(doc.get("findings", [])), end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
